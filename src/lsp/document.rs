//! What the server knows of one open script: its declarations (each with the text hover shows
//! and the range where its name is visible), found by walking the parser's tree, and the words
//! and calls around a cursor.

use crate::syntax::ast::{FunctionDef, Program, Stmt, StmtKind, TypeExpr};
use std::rc::Rc;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeclKind {
    Variable,
    Function,
    Parameter,
    Typedef,
    Struct,
}

/// A name the script declares.
#[derive(Clone, Debug)]
pub struct Decl {
    pub name: Rc<str>,
    pub kind: DeclKind,
    /// The name's bytes at the declaration.
    pub at: (usize, usize),
    /// The declaration as written: `real f(real x, real y = 2)`, `dual Θ`.
    pub text: String,
    /// The declared type as written (variables and parameters).
    pub ty: Option<String>,
    /// A function's parameters as written, for signature help.
    pub params: Vec<String>,
    /// Where the name is visible.
    pub scope: (usize, usize),
    /// Whether it is declared at the top level of its file.
    pub top_level: bool,
    /// The struct it is a member of (a field or method declared in its body).
    pub member_of: Option<Rc<str>>,
}

/// Every declaration of a program, outermost first.
pub fn declarations(program: &Program, source: &str) -> Vec<Decl> {
    let mut out = Vec::new();
    let whole = (0, source.len());
    for s in &program.stmts {
        walk(s, source, whole, true, &mut out);
    }
    out
}

fn slice(source: &str, start: u32, end: u32) -> String {
    source
        .get(start as usize..end as usize)
        .unwrap_or("")
        .to_string()
}

fn type_text(source: &str, ty: Option<&TypeExpr>) -> String {
    ty.map_or_else(
        || "var".to_string(),
        |t| slice(source, t.span.start, t.span.end),
    )
}

/// `ret name(params)` of a definition: its text up to the parenthesis that closes the
/// parameters.
fn header(def: &FunctionDef, source: &str) -> String {
    let text = slice(source, def.span.start, def.span.end);
    let mut depth = 0usize;
    for (i, c) in text.char_indices() {
        match c {
            '(' => depth += 1,
            ')' if depth == 1 => {
                return text[..=i].split_whitespace().collect::<Vec<_>>().join(" ")
            }
            ')' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    text.lines().next().unwrap_or("").trim().to_string()
}

fn walk(s: &Stmt, source: &str, scope: (usize, usize), top: bool, out: &mut Vec<Decl>) {
    let own = (s.span.start as usize, s.span.end as usize);
    match &s.kind {
        StmtKind::VarDecl { ty, vars } => {
            let ty = type_text(source, ty.as_ref());
            for v in vars {
                out.push(Decl {
                    name: v.name.name.clone(),
                    kind: DeclKind::Variable,
                    at: (v.name.span.start as usize, v.name.span.end as usize),
                    text: format!("{ty} {}", v.name.name),
                    ty: Some(ty.clone()),
                    params: Vec::new(),
                    scope: (v.name.span.start as usize, scope.1),
                    top_level: top,
                    member_of: None,
                });
            }
        }
        StmtKind::Function(def) => function(def, source, scope, top, out),
        StmtKind::Typedef { name, .. } => out.push(Decl {
            name: name.name.clone(),
            kind: DeclKind::Typedef,
            at: (name.span.start as usize, name.span.end as usize),
            text: slice(source, s.span.start, s.span.end),
            ty: None,
            params: Vec::new(),
            scope,
            top_level: top,
            member_of: None,
        }),
        StmtKind::Struct(def) => {
            let own = (def.span.start as usize, def.span.end as usize);
            out.push(Decl {
                name: def.name.name.clone(),
                kind: DeclKind::Struct,
                at: (def.name.span.start as usize, def.name.span.end as usize),
                text: format!("struct {}", def.name.name),
                ty: None,
                params: Vec::new(),
                scope,
                top_level: top,
                member_of: None,
            });
            let first = out.len();
            for t in &def.body {
                walk(t, source, own, false, out);
            }
            // The body's own declarations (not those inside its methods) are its members.
            let direct: Vec<(usize, usize)> = def
                .body
                .iter()
                .map(|t| (t.span.start as usize, t.span.end as usize))
                .collect();
            for d in &mut out[first..] {
                let declared_directly = direct.iter().any(|&(a, b)| a <= d.at.0 && d.at.1 <= b)
                    && matches!(d.kind, DeclKind::Variable | DeclKind::Function)
                    && d.scope.1 == own.1;
                if declared_directly {
                    d.member_of = Some(def.name.name.clone());
                }
            }
        }
        StmtKind::Block(stmts) => {
            for t in stmts {
                walk(t, source, own, false, out);
            }
        }
        StmtKind::If {
            then, otherwise, ..
        } => {
            walk(then, source, own, false, out);
            if let Some(o) = otherwise {
                walk(o, source, own, false, out);
            }
        }
        StmtKind::While { body, .. } | StmtKind::DoWhile { body, .. } => {
            walk(body, source, own, false, out)
        }
        StmtKind::For { init, body, .. } => {
            if let Some(i) = init {
                walk(i, source, own, false, out);
            }
            walk(body, source, own, false, out);
        }
        StmtKind::ForEach { ty, var, body, .. } => {
            let ty = type_text(source, ty.as_ref());
            out.push(Decl {
                name: var.name.clone(),
                kind: DeclKind::Variable,
                at: (var.span.start as usize, var.span.end as usize),
                text: format!("{ty} {}", var.name),
                ty: Some(ty),
                params: Vec::new(),
                scope: own,
                top_level: false,
                member_of: None,
            });
            walk(body, source, own, false, out);
        }
        _ => {}
    }
}

fn function(
    def: &FunctionDef,
    source: &str,
    scope: (usize, usize),
    top: bool,
    out: &mut Vec<Decl>,
) {
    let own = (def.span.start as usize, def.span.end as usize);
    let params: Vec<String> = def
        .params
        .iter()
        .map(|p| slice(source, p.span.start, p.span.end))
        .collect();
    if let Some(name) = &def.name {
        out.push(Decl {
            name: name.name.clone(),
            kind: DeclKind::Function,
            at: (name.span.start as usize, name.span.end as usize),
            text: header(def, source),
            ty: None,
            params: params.clone(),
            scope,
            top_level: top,
            member_of: None,
        });
    }
    for (p, text) in def.params.iter().zip(params) {
        out.push(Decl {
            name: p.name.name.clone(),
            kind: DeclKind::Parameter,
            at: (p.name.span.start as usize, p.name.span.end as usize),
            text,
            ty: Some(slice(source, p.ty.span.start, p.ty.span.end)),
            params: Vec::new(),
            scope: own,
            top_level: false,
            member_of: None,
        });
    }
    for s in &def.body {
        walk(s, source, own, false, out);
    }
}

/// The declaration `name` at `offset` refers to: the innermost visible one, the latest before
/// the use (a function is visible in all its scope, as DQ lets a call precede it).
pub fn resolve<'a>(decls: &'a [Decl], name: &str, offset: usize) -> Option<&'a Decl> {
    decls
        .iter()
        .filter(|d| &*d.name == name && d.scope.0 <= offset && offset <= d.scope.1)
        .filter(|d| {
            matches!(
                d.kind,
                DeclKind::Function | DeclKind::Typedef | DeclKind::Struct
            ) || d.at.0 <= offset
        })
        .min_by_key(|d| (d.scope.1 - d.scope.0, std::cmp::Reverse(d.at.0)))
}

fn is_name_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The identifier at (or just before) `offset`: its start and end.
pub fn word_at(text: &str, offset: usize) -> Option<(usize, usize)> {
    let offset = offset.min(text.len());
    let start = text[..offset]
        .char_indices()
        .rev()
        .take_while(|&(_, c)| is_name_char(c))
        .last()
        .map_or(offset, |(i, _)| i);
    let end = offset
        + text[offset..]
            .char_indices()
            .find(|&(_, c)| !is_name_char(c))
            .map_or(text.len() - offset, |(i, _)| i);
    (start < end && !text[start..].starts_with(|c: char| c.is_ascii_digit()))
        .then_some((start, end))
}

/// The call the cursor is in: the callee's name and which argument (0-based) it is at,
/// found by scanning back to the unclosed `(`.
pub fn call_at(text: &str, offset: usize) -> Option<(String, usize)> {
    let before = &text[..offset.min(text.len())];
    let mut depth = 0usize;
    let mut commas = 0;
    for (i, c) in before.char_indices().rev() {
        match c {
            ')' | ']' | '}' => depth += 1,
            '(' | '[' | '{' if depth > 0 => depth -= 1,
            '(' => {
                let (s, e) = word_at(before, i)?;
                return (e == i).then(|| (before[s..e].to_string(), commas));
            }
            '[' | '{' | ';' => return None,
            ',' if depth == 0 => commas += 1,
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decls(src: &str) -> Vec<Decl> {
        let (program, diags) = crate::syntax::parse_program(src, 0);
        assert!(diags.is_empty(), "{diags:?}");
        declarations(&program, src)
    }

    #[test]
    fn uses_resolve_to_the_innermost_declaration_before_them() {
        let src = "real x = 1;\nreal f(real x, int n = 2) {\n  real y = x;\n  return y;\n}\nwrite(f(x));\n";
        let d = decls(src);
        let f = resolve(&d, "f", src.rfind("f(x)").unwrap()).unwrap();
        assert_eq!(f.kind, DeclKind::Function);
        assert_eq!(f.text, "real f(real x, int n = 2)");
        assert_eq!(f.params, vec!["real x", "int n = 2"]);
        // Inside f, x is the parameter; after it, the global.
        let inner = resolve(&d, "x", src.find("= x;").unwrap() + 2).unwrap();
        assert_eq!(inner.kind, DeclKind::Parameter);
        let outer = resolve(&d, "x", src.rfind("(x)").unwrap() + 1).unwrap();
        assert_eq!((outer.kind, outer.at.0), (DeclKind::Variable, 5));
        // y is not visible after the function.
        assert!(resolve(&d, "y", src.len() - 2).is_none());
    }

    #[test]
    fn a_struct_s_fields_and_methods_are_its_members_and_its_locals_are_not() {
        let src =
            "struct P {\n  real x = 1;\n  real norm() { real s = x * x; return s; }\n}\nP p;\n";
        let d = decls(src);
        let members: Vec<&str> = d
            .iter()
            .filter(|d| d.member_of.as_deref() == Some("P"))
            .map(|d| &*d.name)
            .collect();
        assert_eq!(members, vec!["x", "norm"]);
        let p = resolve(&d, "P", src.len() - 3).unwrap();
        assert_eq!((p.kind, p.text.as_str()), (DeclKind::Struct, "struct P"));
    }

    #[test]
    fn words_and_calls_around_the_cursor() {
        let t = "write(motor(Θ, A), 2";
        assert_eq!(word_at(t, 8), Some((6, 11)));
        assert_eq!(word_at(t, 11), Some((6, 11)));
        assert_eq!(word_at("2x", 1), None);
        assert_eq!(call_at(t, t.len()), Some(("write".to_string(), 1)));
        assert_eq!(call_at(t, 12), Some(("motor".to_string(), 0)));
        assert_eq!(
            call_at(t, t.find('A').unwrap()),
            Some(("motor".to_string(), 1))
        );
        assert_eq!(call_at("x = {1, 2", 9), None);
        assert_eq!(call_at("f(a[1, 2", 8), None);
    }
}
