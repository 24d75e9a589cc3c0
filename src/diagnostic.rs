//! One error type for every stage (lexing, parsing, checking, running, I/O), reported through
//! ariadne with byte spans.

use crate::syntax::ast::{FileId, Span};
use ariadne::{Config, IndexType, Label, Report, ReportKind};
use std::fmt;
use std::rc::Rc;

/// The stage that found an error; it decides the heading and the exit status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Lexical,
    Syntax,
    Type,
    Runtime,
    /// A usage or I/O error (exit status 2).
    Io,
}

impl Phase {
    pub fn heading(self) -> &'static str {
        match self {
            Phase::Lexical => "lexical error",
            Phase::Syntax => "syntax error",
            Phase::Type => "type error",
            Phase::Runtime => "runtime error",
            Phase::Io => "I/O error",
        }
    }
}

/// An error with a primary span, a message, optional secondary labels (such as the call sites
/// of a runtime error) and notes (such as "did you mean").
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub phase: Phase,
    pub message: String,
    /// `None` only for errors that belong to no source text (a missing file).
    pub span: Option<Span>,
    /// The text shown at the caret; defaults to the message.
    pub label: Option<String>,
    pub secondary: Vec<(Span, String)>,
    pub notes: Vec<String>,
}

impl Diagnostic {
    pub fn new(phase: Phase, span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            phase,
            message: message.into(),
            span: Some(span),
            label: None,
            secondary: Vec::new(),
            notes: Vec::new(),
        }
    }
    /// An error with no place in the source (I/O, usage).
    pub fn unplaced(phase: Phase, message: impl Into<String>) -> Self {
        Diagnostic {
            phase,
            message: message.into(),
            span: None,
            label: None,
            secondary: Vec::new(),
            notes: Vec::new(),
        }
    }
    pub fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }
    pub fn with_secondary(mut self, span: Span, label: impl Into<String>) -> Self {
        self.secondary.push((span, label.into()));
        self
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.phase.heading(), self.message)
    }
}

impl std::error::Error for Diagnostic {}

/// One source file known to the interpreter.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: Rc<str>,
}

/// Every source the interpreter has read, indexed by [`FileId`].
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<Rc<str>>) -> FileId {
        self.files.push(SourceFile {
            name: name.into(),
            text: text.into(),
        });
        (self.files.len() - 1) as FileId
    }
    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id as usize)
    }
    pub fn name(&self, id: FileId) -> &str {
        self.get(id).map_or("<unknown>", |f| f.name.as_str())
    }
    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, id: FileId, offset: u32) -> (usize, usize) {
        let Some(file) = self.get(id) else {
            return (0, 0);
        };
        let offset = (offset as usize).min(file.text.len());
        let before = file.text.get(..offset).unwrap_or("");
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        (line, col)
    }

    /// A place on a line too long to show whole (a generated 100,000-term sum): the message,
    /// the place and an excerpt around it, instead of ariadne's full line. False if the line
    /// is short enough for the ordinary report.
    fn render_long_line(&self, d: &Diagnostic, span: Span, out: &mut Vec<u8>) -> bool {
        const LONGEST_SHOWN: usize = 300;
        const AROUND: usize = 40;
        let Some(file) = self.get(span.file) else {
            return false;
        };
        let start = (span.start as usize).min(file.text.len());
        if !file.text.is_char_boundary(start) {
            return false; // not a place in the text; the ordinary report copes
        }
        let line_start = file.text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = file.text[start..]
            .find('\n')
            .map_or(file.text.len(), |i| start + i);
        let line = &file.text[line_start..line_end];
        let chars = line.chars().count();
        if chars <= LONGEST_SHOWN {
            return false;
        }
        let (row, col) = self.line_col(span.file, span.start);
        let before: Vec<char> = file.text[line_start..start].chars().collect();
        let from = before.len().saturating_sub(AROUND);
        let lead: String = before[from..].iter().collect();
        let tail: String = file.text[start..line_end].chars().take(AROUND).collect();
        let mut text = format!(
            "Error: {}: {}\n  at {}:{row}:{col} (a line of {chars} characters; an excerpt)\n",
            d.phase.heading(),
            d.message,
            self.name(span.file)
        );
        let dots = if from > 0 { "…" } else { "" };
        text.push_str(&format!("  | {dots}{lead}{tail}…\n"));
        let caret = dots.chars().count() + lead.chars().count();
        let label = d.label.as_deref().unwrap_or("");
        text.push_str(&format!("  | {}^ {label}\n", " ".repeat(caret)));
        for note in &d.notes {
            text.push_str(&format!("  note: {note}\n"));
        }
        out.extend_from_slice(text.as_bytes());
        true
    }

    /// Renders diagnostics as ariadne reports; `color` adds ANSI colours.
    pub fn render(&self, diagnostics: &[Diagnostic], color: bool) -> String {
        let mut out = Vec::new();
        for d in diagnostics {
            self.render_one(d, color, &mut out);
        }
        String::from_utf8_lossy(&out).into_owned()
    }

    fn render_one(&self, d: &Diagnostic, color: bool, out: &mut Vec<u8>) {
        let Some(span) = d.span.filter(|s| self.get(s.file).is_some()) else {
            out.extend_from_slice(
                format!("error: {}: {}\n", d.phase.heading(), d.message).as_bytes(),
            );
            for note in &d.notes {
                out.extend_from_slice(format!("  note: {note}\n").as_bytes());
            }
            return;
        };
        if self.render_long_line(d, span, out) {
            return;
        }
        let id = |s: Span| self.name(s.file).to_string();
        let clamp = |s: Span| {
            let len = self.get(s.file).map_or(0, |f| f.text.len());
            let start = (s.start as usize).min(len);
            let end = (s.end as usize).clamp(start, len);
            (id(s), start..end)
        };
        let config = Config::default()
            .with_index_type(IndexType::Byte)
            .with_color(color);
        let mut report = Report::build(ReportKind::Error, clamp(span))
            .with_config(config)
            .with_message(format!("{}: {}", d.phase.heading(), d.message))
            .with_label(
                Label::new(clamp(span))
                    .with_message(d.label.clone().unwrap_or_else(|| d.message.clone())),
            );
        for (i, (s, text)) in d.secondary.iter().enumerate() {
            report = report.with_label(
                Label::new(clamp(*s))
                    .with_message(text)
                    .with_order(i as i32 + 1),
            );
        }
        for note in &d.notes {
            report = report.with_note(note);
        }
        let cache = ariadne::sources(
            self.files
                .iter()
                .map(|f| (f.name.clone(), f.text.to_string())),
        );
        // Writing into a Vec cannot fail.
        let _ = report.finish().write(cache, &mut *out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_place_on_a_very_long_line_gets_an_excerpt_with_a_caret() {
        let mut map = SourceMap::default();
        let text = format!("int x = {}oops{};\n", "a".repeat(500), "b".repeat(500));
        let file = map.add("f.dq", text.as_str());
        let start = 8 + 500;
        let d = Diagnostic::new(
            Phase::Type,
            Span::new(file, start, start + 4),
            "unknown name",
        );
        let out = map.render(&[d], false);
        assert!(out.len() < 400, "{out}");
        assert!(
            out.contains("at f.dq:1:509 (a line of 1013 characters"),
            "{out}"
        );
        let lines: Vec<&str> = out.lines().collect();
        let excerpt = lines[2].chars().collect::<Vec<char>>();
        let caret = lines[3].chars().position(|c| c == '^').unwrap();
        assert_eq!(excerpt[caret..caret + 4].iter().collect::<String>(), "oops");
        // A short line keeps the ordinary report, with the whole line.
        let short = map.add("g.dq", "int x = oops;\n");
        let d = Diagnostic::new(Phase::Type, Span::new(short, 8, 12), "unknown name");
        assert!(map.render(&[d], false).contains("int x = oops;"));
    }
}
