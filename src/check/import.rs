//! `import`: modules by name and files by path, each file checked once, cycles reported.

use super::ir::{St, StKind};
use super::{err, Checker};
use crate::syntax::ast::{self, Span};
use std::path::Path;

impl<'s> Checker<'s> {
    pub(super) fn import(&mut self, imp: &ast::Import, span: Span, out: &mut Vec<St>) {
        match imp {
            ast::Import::Module(id) => {
                const MODULES: &[&str] = &["three", "graph3", "graph", "math", "plain", "dq"];
                if !MODULES.contains(&&*id.name) {
                    self.diags.push(
                        err(id.span, format!("unknown module `{}`", id.name))
                            .with_note("drawing is always available; to run a file write `import \"file.dq\";`"),
                    );
                }
            }
            ast::Import::File { path, span: pspan } => {
                if self.level() != 0 || self.session.scopes.len() != 2 {
                    self.diags
                        .push(err(span, "`import` is only allowed at the top level"));
                    return;
                }
                let base = self
                    .session
                    .file_paths
                    .get(&pspan.file)
                    .and_then(|p| p.parent().map(Path::to_path_buf));
                let full = base.unwrap_or_default().join(&**path);
                let key = std::fs::canonicalize(&full).unwrap_or_else(|_| full.clone());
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
}
