//! Syntactic pre-scans the checker needs before it walks a function body.

use crate::syntax::ast::{
    Expr, ExprKind, FunctionDef, Param, Stmt, StmtKind, StructDef, TypeExpr, TypeExprKind,
};
use std::collections::HashSet;
use std::rc::Rc;

/// The names mentioned anywhere inside functions nested in this body. A variable of the body
/// with such a name may be captured, so it lives in a cell (an over-approximation that is
/// always safe: a cell behaves like a plain slot).
pub fn names_in_nested_functions(params: &[Param], body: &[Stmt]) -> HashSet<Rc<str>> {
    let mut out = HashSet::new();
    let mut w = Walker {
        out: &mut out,
        inside: false,
    };
    for p in params {
        if let Some(d) = &p.default {
            w.expr(d);
        }
    }
    for s in body {
        w.stmt(s);
    }
    out
}

struct Walker<'a> {
    out: &'a mut HashSet<Rc<str>>,
    /// Inside a nested function: every name counts.
    inside: bool,
}

impl Walker<'_> {
    fn function(&mut self, f: &FunctionDef) {
        let was = std::mem::replace(&mut self.inside, true);
        if let Some(n) = &f.name {
            self.out.insert(n.name.clone());
        }
        self.ty(&f.ret);
        for p in &f.params {
            self.ty(&p.ty);
            if let Some(d) = &p.default {
                self.expr(d);
            }
        }
        for s in &f.body {
            self.stmt(s);
        }
        self.inside = was;
    }

    /// A struct's body runs as a function (the one that makes an instance); its type name,
    /// named inside a nested function, refers to that function.
    fn struct_def(&mut self, d: &StructDef) {
        let was = std::mem::replace(&mut self.inside, true);
        self.out.insert(d.name.name.clone());
        for s in &d.body {
            self.stmt(s);
        }
        self.inside = was;
    }

    /// The names a type mentions: a struct's, inside a nested function, is a use of it.
    fn ty(&mut self, t: &TypeExpr) {
        if !self.inside {
            return;
        }
        match &t.kind {
            TypeExprKind::Named(id) => {
                self.out.insert(id.name.clone());
            }
            TypeExprKind::Array(inner) => self.ty(inner),
            TypeExprKind::Function { ret, params } => {
                self.ty(ret);
                params.iter().for_each(|p| self.ty(p));
            }
        }
    }

    fn stmt(&mut self, s: &Stmt) {
        match &s.kind {
            StmtKind::Empty
            | StmtKind::Break
            | StmtKind::Continue
            | StmtKind::Typedef { .. }
            | StmtKind::Import(_)
            | StmtKind::Include { .. } => {}
            StmtKind::Expr(e) => self.expr(e),
            StmtKind::Struct(d) => self.struct_def(d),
            StmtKind::Static(s) => self.stmt(s),
            StmtKind::VarDecl { vars, ty } => {
                if let Some(t) = ty {
                    self.ty(t);
                }
                for v in vars {
                    if self.inside {
                        self.out.insert(v.name.name.clone());
                    }
                    if let Some(e) = &v.init {
                        self.expr(e);
                    }
                }
            }
            StmtKind::Function(f) => {
                // The nested function's own name is captured by itself when it recurses.
                self.function(f)
            }
            StmtKind::Block(b) => b.iter().for_each(|s| self.stmt(s)),
            StmtKind::If {
                cond,
                then,
                otherwise,
            } => {
                self.expr(cond);
                self.stmt(then);
                if let Some(o) = otherwise {
                    self.stmt(o);
                }
            }
            StmtKind::While { cond, body } | StmtKind::DoWhile { body, cond } => {
                self.expr(cond);
                self.stmt(body);
            }
            StmtKind::For {
                init,
                cond,
                step,
                body,
            } => {
                if let Some(i) = init {
                    self.stmt(i);
                }
                if let Some(c) = cond {
                    self.expr(c);
                }
                step.iter().for_each(|e| self.expr(e));
                self.stmt(body);
            }
            StmtKind::ForEach {
                iterable,
                body,
                var,
                ..
            } => {
                if self.inside {
                    self.out.insert(var.name.clone());
                }
                self.expr(iterable);
                self.stmt(body);
            }
            StmtKind::Return(e) => {
                if let Some(e) = e {
                    self.expr(e);
                }
            }
        }
    }

    fn expr(&mut self, e: &Expr) {
        // An explicit stack: expressions may be very deep (a 100,000-term sum).
        let mut stack = vec![e];
        while let Some(e) = stack.pop() {
            match &e.kind {
                ExprKind::Name(id) => {
                    if self.inside {
                        self.out.insert(id.name.clone());
                    }
                }
                ExprKind::Int(_)
                | ExprKind::Real(_)
                | ExprKind::Str(_)
                | ExprKind::Bool(_)
                | ExprKind::Cycle
                | ExprKind::Error => {}
                ExprKind::Tuple(xs) | ExprKind::ArrayLit(xs) => stack.extend(xs),
                ExprKind::NewArray { sizes, init, .. } => {
                    stack.extend(sizes);
                    if let Some(i) = init {
                        stack.extend(i);
                    }
                }
                ExprKind::Lambda(f) => self.function(f),
                ExprKind::New(t) => self.ty(t),
                ExprKind::Unary(_, x) | ExprKind::IncDec { target: x, .. } => stack.push(x),
                ExprKind::Binary(_, a, b)
                | ExprKind::Assign {
                    target: a,
                    value: b,
                    ..
                } => {
                    stack.push(a);
                    stack.push(b);
                }
                ExprKind::Index { target, index } => {
                    stack.push(target);
                    stack.push(index);
                }
                ExprKind::Slice { target, start, end } => {
                    stack.push(target);
                    stack.extend(start.as_deref());
                    stack.extend(end.as_deref());
                }
                ExprKind::Ternary {
                    cond,
                    then,
                    otherwise,
                } => {
                    stack.push(cond);
                    stack.push(then);
                    stack.push(otherwise);
                }
                ExprKind::Call { callee, args } => {
                    stack.push(callee);
                    stack.extend(args.iter().map(|a| &a.value));
                }
                ExprKind::Cast { ty, args, .. } => {
                    // `(f)(x)` with `f` no type is a call of `f`: its name counts.
                    if let (true, TypeExprKind::Named(id)) = (self.inside, &ty.kind) {
                        self.out.insert(id.name.clone());
                    }
                    stack.extend(args.iter().map(|a| &a.value));
                }
                ExprKind::Field { target, field } => {
                    // A method's name: its variable may be captured.
                    if self.inside {
                        self.out.insert(field.name.clone());
                    }
                    stack.push(target)
                }
            }
        }
    }
}

/// Whether a loop body contains a `break` that leaves this loop (not one of a nested loop).
pub fn contains_break(s: &Stmt) -> bool {
    match &s.kind {
        StmtKind::Break => true,
        StmtKind::Block(b) => b.iter().any(contains_break),
        StmtKind::If {
            then, otherwise, ..
        } => contains_break(then) || otherwise.as_deref().is_some_and(contains_break),
        _ => false,
    }
}
