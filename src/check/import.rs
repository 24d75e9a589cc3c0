//! `import`: modules by name and files by path, each file checked once, cycles reported;
//! `include`: a file's text checked where the `include` stands, each time.

use super::ir::{St, StKind};
use super::{err, Checker};
use crate::syntax::ast::{self, Span};
use std::path::{Path, PathBuf};

impl<'s> Checker<'s> {
    pub(super) fn import(&mut self, imp: &ast::Import, span: Span, out: &mut Vec<St>) {
        match imp {
            ast::Import::Module(id) => self.import_module(id, span, out),
            ast::Import::File {
                path,
                span: pspan,
                alias,
            } => {
                if let Some(alias) = alias {
                    if !self.session.import_aliases.contains(&alias.name) {
                        self.session.import_aliases.push(alias.name.clone());
                    }
                }
                if self.level() != 0 || self.session.scopes.len() != 2 {
                    self.diags
                        .push(err(span, "`import` is only allowed at the top level"));
                    return;
                }
                // The talk's library is recognised by its file name, whether or not the file
                // is there: DQ implements it natively.
                if let Some(module) = crate::runtime::TalkModule::from_path(path) {
                    self.import_talk(module);
                    return;
                }
                let (full, key) = self.relative_file(path, *pspan);
                if self.import_stack.contains(&key) {
                    self.diags.push(err(
                        *pspan,
                        format!("import cycle: `{path}` is already being imported (directly or through other files)"),
                    ));
                    return;
                }
                if self.session.imported.contains(&key) {
                    return;
                }
                let text = match self.session.files.read_source(&full) {
                    Ok(t) => t,
                    Err(e) => {
                        self.diags.push(err(
                            *pspan,
                            format!("cannot import `{}`: {e}", full.display()),
                        ));
                        return;
                    }
                };
                let file = self
                    .session
                    .sources
                    .add(full.display().to_string(), text.as_str());
                self.session.file_paths.insert(file, full.clone());
                let (program, syntax) = crate::syntax::parse_program(&text, file);
                if !syntax.is_empty() {
                    self.diags.extend(syntax);
                    return;
                }
                self.session.imported.insert(key.clone());
                self.import_stack.push(key);
                let mut body = Vec::new();
                for s in &program.stmts {
                    self.top_level_stmt(s, &mut body);
                }
                self.import_stack.pop();
                out.push(St {
                    kind: StKind::Block(body),
                    span,
                });
            }
        }
    }

    /// The file `path` names, relative to the file of `at`, and its canonical name (what
    /// cycles and repeated imports are recognised by).
    fn relative_file(&self, path: &str, at: Span) -> (PathBuf, PathBuf) {
        let base = self
            .session
            .file_paths
            .get(&at.file)
            .and_then(|p| p.parent().map(Path::to_path_buf));
        let full = base.unwrap_or_default().join(path);
        let key = std::fs::canonicalize(&full).unwrap_or_else(|_| full.clone());
        (full, key)
    }

    /// `include "file";`: the statements of the file, checked in the including scope as if
    /// its text stood here. Only at the top level of a file, like `import`: there every
    /// statement's captured names are found as it is checked (a function body is scanned for
    /// them before it is checked, so text arriving in the middle would be missed).
    pub(super) fn include(&mut self, path: &str, pspan: Span, span: Span, out: &mut Vec<St>) {
        if self.level() != 0 || self.session.scopes.len() != 2 {
            self.diags
                .push(err(span, "`include` is only allowed at the top level"));
            return;
        }
        let (mut full, mut key) = self.relative_file(path, pspan);
        // As Asymptote: `include "config";` is config.asy when there is no file `config`.
        if full.extension().is_none() && !full.exists() {
            (full, key) = self.relative_file(&format!("{path}.asy"), pspan);
        }
        if self.import_stack.contains(&key) {
            self.diags.push(err(
                pspan,
                format!("include cycle: `{path}` is already being included or imported (directly or through other files)"),
            ));
            return;
        }
        let text = match self.session.files.read_source(&full) {
            Ok(t) => t,
            Err(e) => {
                self.diags.push(err(
                    pspan,
                    format!("cannot include `{}`: {e}", full.display()),
                ));
                return;
            }
        };
        // A file may be included many times, and include others many times: the text
        // checked in all is bounded like one source, so that doubling at each level stops.
        let limit = self.session.files.max_source();
        self.included_bytes = self.included_bytes.saturating_add(text.len());
        if self.included_bytes > limit {
            self.diags.push(err(
                pspan,
                format!(
                    "the included text together is larger than the limit of {} for a source (raise it with --max-source)",
                    crate::guard::human_bytes(limit)
                ),
            ));
            return;
        }
        let file = self
            .session
            .sources
            .add(full.display().to_string(), text.as_str());
        self.session.file_paths.insert(file, full);
        let (program, syntax) = crate::syntax::parse_program(&text, file);
        if !syntax.is_empty() {
            self.diags.extend(syntax);
            return;
        }
        self.import_stack.push(key);
        for s in &program.stmts {
            self.top_level_stmt(s, out);
        }
        self.import_stack.pop();
    }
}
