//! One error type for every stage (lexing, parsing, checking, running, I/O), reported through
//! ariadne with byte spans.

use crate::span::{FileId, Span};
use ariadne::{Cache, Config, IndexType, Label, Report, ReportKind, Source};
use std::borrow::Cow;
use std::cell::OnceCell;
use std::collections::HashMap;
use std::fmt;
use std::ops::Range;
use std::rc::Rc;

/// How many diagnostics one rendering shows; a last line counts the rest.
pub const MAX_SHOWN: usize = 100;

/// The line that counts the diagnostics not shown, if there are any.
pub fn unshown_line(total: usize) -> Option<String> {
    let rest = total.checked_sub(MAX_SHOWN).filter(|&n| n > 0)?;
    let noun = if rest == 1 { "error" } else { "errors" };
    Some(format!(
        "… and {rest} more {noun} (only the first {MAX_SHOWN} are shown)"
    ))
}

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
        write!(
            f,
            "{}: {}",
            self.phase.heading(),
            escape_controls(&self.message)
        )
    }
}

/// Whether a character of a source or a message is shown escaped: the control characters
/// (but line feed and tab, and a carriage return before a line feed), which a terminal would
/// act on, and the invisible ones that break or reorder a line.
fn shown_escaped(c: char) -> bool {
    (c.is_control() && c != '\n' && c != '\t')
        || matches!(
            c,
            '\u{200E}' | '\u{200F}' | '\u{2028}' | '\u{2029}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}'
        )
}

/// A text with its [`shown_escaped`] characters written out as `\u{1b}`, and how far each
/// escape moved what follows it.
struct Escaped {
    text: String,
    /// For each escaped character, the original offset just after it and the total growth
    /// of the text up to there, in order.
    shifts: Vec<(usize, usize)>,
}

/// `None` if nothing in `text` needs escaping (the common case: no copy is made).
fn escape(text: &str) -> Option<Escaped> {
    let needs =
        |(i, c): (usize, char)| shown_escaped(c) && !(c == '\r' && text[i + 1..].starts_with('\n'));
    if !text.char_indices().any(needs) {
        return None;
    }
    let mut out = Escaped {
        text: String::with_capacity(text.len() + 16),
        shifts: Vec::new(),
    };
    let mut growth = 0;
    for (i, c) in text.char_indices() {
        if needs((i, c)) {
            let before = out.text.len();
            out.text.extend(c.escape_unicode());
            growth += out.text.len() - before - c.len_utf8();
            out.shifts.push((i + c.len_utf8(), growth));
        } else {
            out.text.push(c);
        }
    }
    Some(out)
}

/// Where an offset of the original text lands in its escaped form.
fn shifted(shifts: &[(usize, usize)], offset: usize) -> usize {
    let before = shifts.partition_point(|&(end, _)| end <= offset);
    offset + before.checked_sub(1).map_or(0, |i| shifts[i].1)
}

/// The most bytes of a message, label or note that are shown: a script chooses the text of
/// its `assert` messages and the length of its names, and a megabyte of it would be printed
/// whole (twice: as the message and as the label).
const LONGEST_TEXT: usize = 2000;

/// `text` with control characters escaped (`\u{1b}`, `\u{0}`), so that printing it cannot
/// drive the terminal, and cut after 2,000 bytes, saying how much was left out:
/// for messages, labels and notes, which may quote the source or a script's string.
pub fn escape_controls(text: &str) -> Cow<'_, str> {
    if text.len() > LONGEST_TEXT {
        let end = (0..=LONGEST_TEXT)
            .rev()
            .find(|&i| text.is_char_boundary(i))
            .unwrap_or(0);
        let head = &text[..end];
        let mut out = escape(head).map_or_else(|| head.to_string(), |e| e.text);
        out.push_str(&format!("… ({} more bytes)", text.len() - end));
        return Cow::Owned(out);
    }
    match escape(text) {
        None => Cow::Borrowed(text),
        Some(e) => Cow::Owned(e.text),
    }
}

/// The sources one rendering shows, each prepared for ariadne once (its lines indexed, its
/// control characters escaped) however many diagnostics point into it, and only if one does.
struct Excerpts<'m> {
    map: &'m SourceMap,
    prepared: HashMap<FileId, Prepared>,
}

struct Prepared {
    source: Source<Rc<str>>,
    shifts: Vec<(usize, usize)>,
}

impl Excerpts<'_> {
    fn prepare(&mut self, id: FileId) -> &Prepared {
        let map = self.map;
        self.prepared.entry(id).or_insert_with(|| {
            let text = map.get(id).map_or_else(|| Rc::from(""), |f| f.text.clone());
            match escape(&text) {
                None => Prepared {
                    source: Source::from(text),
                    shifts: Vec::new(),
                },
                Some(e) => Prepared {
                    source: Source::from(Rc::from(e.text)),
                    shifts: e.shifts,
                },
            }
        })
    }

    /// A span of a source as a byte range of the text shown, within the text.
    fn range(&mut self, s: Span) -> (FileId, Range<usize>) {
        let len = self.map.get(s.file).map_or(0, |f| f.text.len());
        let start = (s.start as usize).min(len);
        let end = (s.end as usize).clamp(start, len);
        let shifts = &self.prepare(s.file).shifts;
        (s.file, shifted(shifts, start)..shifted(shifts, end))
    }
}

impl Cache<FileId> for Excerpts<'_> {
    type Storage = Rc<str>;

    fn fetch(&mut self, id: &FileId) -> Result<&Source<Rc<str>>, impl fmt::Debug> {
        Ok::<_, std::convert::Infallible>(&self.prepare(*id).source)
    }

    fn display<'a>(&self, id: &'a FileId) -> Option<impl fmt::Display + 'a> {
        Some(escape_controls(self.map.name(*id)).into_owned())
    }
}

impl std::error::Error for Diagnostic {}

/// One source file known to the interpreter.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: Rc<str>,
    /// The byte offset of each line's start, made when first asked for.
    line_starts: OnceCell<Vec<u32>>,
}

/// Every source the interpreter has read and may still show, by [`FileId`]. A source that
/// nothing refers to any more can be forgotten; its id is not given out again.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    files: HashMap<FileId, SourceFile>,
    next: FileId,
}

impl SourceMap {
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<Rc<str>>) -> FileId {
        // Ids run out after 2^32 sources; then the oldest free one is taken.
        let mut id = self.next;
        while self.files.contains_key(&id) {
            id = id.wrapping_add(1);
        }
        self.next = id.wrapping_add(1);
        self.files.insert(
            id,
            SourceFile {
                name: name.into(),
                text: text.into(),
                line_starts: OnceCell::new(),
            },
        );
        id
    }
    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(&id)
    }
    /// Drops a source that nothing refers to any more (an input that ran without error and
    /// made no function, so that no code of it is left), so that a long session holds only
    /// what it needs. A span into a forgotten source shows no excerpt, never another's.
    pub fn forget(&mut self, id: FileId) {
        self.files.remove(&id);
    }
    /// How many sources are held.
    pub fn len(&self) -> usize {
        self.files.len()
    }
    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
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
        let starts = file.line_starts.get_or_init(|| {
            std::iter::once(0)
                .chain(file.text.match_indices('\n').map(|(i, _)| i as u32 + 1))
                .collect()
        });
        // Lines starting at or before the offset: the offset's line, counted from 1.
        let line = starts.partition_point(|&s| s as usize <= offset).max(1);
        let start = starts.get(line - 1).map_or(0, |&s| s as usize);
        let col = file
            .text
            .get(start..offset)
            .map_or(0, |l| l.chars().count())
            + 1;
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
        let lead = escape_controls(&lead);
        let tail: String = file.text[start..line_end].chars().take(AROUND).collect();
        let tail = escape_controls(&tail);
        let mut text = format!(
            "Error: {}: {}\n  at {}:{row}:{col} (a line of {chars} characters; an excerpt)\n",
            d.phase.heading(),
            escape_controls(&d.message),
            escape_controls(self.name(span.file))
        );
        let dots = if from > 0 { "…" } else { "" };
        text.push_str(&format!("  | {dots}{lead}{tail}…\n"));
        let caret = dots.chars().count() + lead.chars().count();
        let label = escape_controls(d.label.as_deref().unwrap_or(""));
        text.push_str(&format!("  | {}^ {label}\n", " ".repeat(caret)));
        for note in &d.notes {
            text.push_str(&format!("  note: {}\n", escape_controls(note)));
        }
        out.extend_from_slice(text.as_bytes());
        true
    }

    /// Renders diagnostics as ariadne reports; `color` adds ANSI colours. The first
    /// [`MAX_SHOWN`] are shown and the rest counted; every source they point into is prepared
    /// once for all of them.
    pub fn render(&self, diagnostics: &[Diagnostic], color: bool) -> String {
        let mut out = Vec::new();
        let mut excerpts = Excerpts {
            map: self,
            prepared: HashMap::new(),
        };
        for d in diagnostics.iter().take(MAX_SHOWN) {
            self.render_one(d, color, &mut excerpts, &mut out);
        }
        if let Some(line) = unshown_line(diagnostics.len()) {
            out.extend_from_slice(line.as_bytes());
            out.push(b'\n');
        }
        String::from_utf8_lossy(&out).into_owned()
    }

    fn render_one(
        &self,
        d: &Diagnostic,
        color: bool,
        excerpts: &mut Excerpts<'_>,
        out: &mut Vec<u8>,
    ) {
        let message = escape_controls(&d.message);
        let Some(span) = d.span.filter(|s| self.get(s.file).is_some()) else {
            out.extend_from_slice(format!("error: {}: {message}\n", d.phase.heading()).as_bytes());
            for note in &d.notes {
                out.extend_from_slice(format!("  note: {}\n", escape_controls(note)).as_bytes());
            }
            return;
        };
        if self.render_long_line(d, span, out) {
            return;
        }
        let config = Config::default()
            .with_index_type(IndexType::Byte)
            .with_color(color);
        let label = escape_controls(d.label.as_deref().unwrap_or(&d.message));
        let mut report = Report::build(ReportKind::Error, excerpts.range(span))
            .with_config(config)
            .with_message(format!("{}: {message}", d.phase.heading()))
            .with_label(Label::new(excerpts.range(span)).with_message(label));
        let shown = |(_, (s, _)): &(usize, &(Span, String))| self.get(s.file).is_some();
        for (i, (s, text)) in d.secondary.iter().enumerate().filter(shown) {
            report = report.with_label(
                Label::new(excerpts.range(*s))
                    .with_message(escape_controls(text))
                    .with_order(i as i32 + 1),
            );
        }
        for note in &d.notes {
            report = report.with_note(escape_controls(note));
        }
        // Writing into a Vec cannot fail.
        let _ = report.finish().write(&mut *excerpts, &mut *out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_move_the_offsets_after_them() {
        let e = escape("a\x1bb\0c\r\nd\re").expect("something to escape");
        assert_eq!(e.text, "a\\u{1b}b\\u{0}c\r\nd\\u{d}e");
        // Each original offset lands on its character, or on the `\` of its escape (ESC,
        // NUL and the lone carriage return; the one before a line feed stays).
        for (i, c) in "a\x1bb\0c\r\nd\re".char_indices() {
            let at = shifted(&e.shifts, i);
            let shown = e.text[at..].chars().next().unwrap();
            let expected = if [1, 3, 8].contains(&i) { '\\' } else { c };
            assert_eq!(shown, expected, "at {i}");
        }
        assert!(escape("plain text\twith a tab\n").is_none());
    }

    #[test]
    fn a_huge_message_is_cut_and_says_how_much_is_left_out() {
        let mut map = SourceMap::default();
        let file = map.add("assert.dq", "assert(false, s);\n");
        // A script's 10 MB assert message, with an escape near its start.
        let message = format!("assertion failed: \x1b{}", "é".repeat(5 << 20));
        let d = Diagnostic::new(Phase::Runtime, Span::new(file, 0, 16), message.as_str());
        let out = map.render(std::slice::from_ref(&d), false);
        assert!(
            out.len() < 3 * LONGEST_TEXT + 1000,
            "{} bytes shown",
            out.len()
        );
        assert!(out.contains("assertion failed: \\u{1b}éé"), "{out}");
        // Cut at a character's boundary: 2000 − 19 bytes of `é`, rounded down to 990 of them.
        let left = message.len() - (19 + 2 * 990);
        assert!(out.contains(&format!("é… ({left} more bytes)")), "{out}");
        assert!(d.to_string().len() < LONGEST_TEXT + 100);
        // Short texts are untouched.
        assert_eq!(escape_controls("short"), "short");
    }

    #[test]
    fn only_the_first_hundred_diagnostics_are_shown() {
        let mut map = SourceMap::default();
        let file = map.add("many.dq", "x;\n".repeat(150));
        let diags: Vec<Diagnostic> = (0..150)
            .map(|i| Diagnostic::new(Phase::Type, Span::new(file, 3 * i, 3 * i + 1), "bad"))
            .collect();
        let out = map.render(&diags, false);
        assert_eq!(out.matches("Error: type error: bad").count(), MAX_SHOWN);
        assert!(out.contains("many.dq:100:1"), "{out}");
        assert!(!out.contains("many.dq:101:1"), "{out}");
        assert!(out.ends_with("… and 50 more errors (only the first 100 are shown)\n"));
        assert_eq!(
            unshown_line(101).as_deref(),
            Some("… and 1 more error (only the first 100 are shown)")
        );
        assert_eq!(unshown_line(100), None);
    }

    #[test]
    fn a_forgotten_source_shows_no_excerpt_and_its_id_is_not_reused() {
        let mut map = SourceMap::default();
        let gone = map.add("gone.dq", "write(oops);");
        map.forget(gone);
        let kept = map.add("kept.dq", "write(1);");
        assert_ne!(gone, kept);
        let d = Diagnostic::new(Phase::Type, Span::new(gone, 6, 10), "unknown name `oops`")
            .with_secondary(Span::new(gone, 0, 5), "here");
        let out = map.render(&[d], false);
        assert_eq!(out, "error: type error: unknown name `oops`\n");
    }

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
