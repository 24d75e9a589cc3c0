//! Statements: blocks, conditions, variable declarations, loops, `return`, typedefs, and the
//! missing-return analysis.

use super::ir::{Ex, ExKind, St, StKind};
use super::scope::{Binding, Meaning};
use super::{err, ex, scan, Checker};
use crate::syntax::ast::{Expr, ExprKind, Span, Stmt, StmtKind};
use crate::types::Type;
use crate::value::Value;
use std::rc::Rc;

impl<'s> Checker<'s> {
    fn block(&mut self, stmts: &[Stmt]) -> Vec<St> {
        self.push_scope();
        let mut out = Vec::new();
        for s in stmts {
            self.stmt(s, &mut out);
        }
        self.pop_scope();
        out
    }

    /// A statement in its own scope (the body of an `if` or a loop).
    fn sub_stmt(&mut self, s: &Stmt) -> Box<St> {
        let body = self.block(std::slice::from_ref(s));
        Box::new(match <[St; 1]>::try_from(body) {
            Ok([one]) => one,
            Err(body) => St {
                kind: StKind::Block(body),
                span: s.span,
            },
        })
    }

    pub(super) fn cond(&mut self, e: &Expr) -> Ex {
        let checked = self.expr(e, Some(&Type::Bool));
        self.condition_of(checked, e.span)
    }

    /// A checked expression used as a condition: it must be a bool.
    pub(super) fn condition_of(&mut self, (x, t): (Ex, Type), span: Span) -> Ex {
        if t != Type::Bool && t != Type::Error {
            self.diags
                .push(err(span, format!("a condition must be a bool, found {t}")));
        }
        x
    }

    pub(super) fn stmt(&mut self, s: &Stmt, out: &mut Vec<St>) {
        let span = s.span;
        if self.tick(span) {
            return;
        }
        let st = |kind| St { kind, span };
        match &s.kind {
            StmtKind::Empty => {}
            StmtKind::Expr(e) => {
                let x = match self.settings_line(e) {
                    Some(x) => x,
                    None => self.expr(e, None).0,
                };
                out.push(st(StKind::Expr(x)));
            }
            StmtKind::VarDecl { ty, vars } => {
                let declared = ty.as_ref().map(|t| self.resolve_type(t));
                for v in vars {
                    let (init, ty) = match (&declared, &v.init) {
                        (Some(t), Some(e)) => {
                            let (x, xt) = self.expr(e, Some(t));
                            (
                                self.coerce(x, &xt, t, e.span, "as the initial value"),
                                t.clone(),
                            )
                        }
                        (Some(t), None) => (self.default_value(t, v.name.span), t.clone()),
                        (None, Some(e)) => {
                            let t = self.expr(e, None);
                            if t.1 == Type::Void {
                                self.diags
                                    .push(err(e.span, "cannot declare a variable of type void"));
                            }
                            if t.1 == Type::Null {
                                self.diags.push(
                                    err(e.span, "`var` cannot infer a struct type from `null`")
                                        .with_note("name the type: `Node n = null;`"),
                                );
                            }
                            t
                        }
                        (None, None) => {
                            self.diags.push(err(
                                v.name.span,
                                "`var` needs an initial value to infer the type from",
                            ));
                            (ex(ExKind::Const(Value::Void), span), Type::Error)
                        }
                    };
                    if ty == Type::Void {
                        self.diags
                            .push(err(v.name.span, "a variable cannot have type void"));
                    }
                    // Declared again in this scope: a new variable, as in Asymptote.
                    let forgotten = self.forget_redeclared(&v.name, None);
                    let replaced = self.check_redeclaration(&v.name, None).or(forgotten);
                    let place = self.declare_var_replacing(&v.name, ty, replaced);
                    out.push(st(StKind::Declare(place, init)));
                }
            }
            StmtKind::Function(def) => self.function_decl(def, out),
            StmtKind::Block(body) => {
                let b = self.block(body);
                out.push(st(StKind::Block(b)));
            }
            StmtKind::If {
                cond,
                then,
                otherwise,
            } => {
                let c = self.cond(cond);
                let t = self.sub_stmt(then);
                let o = otherwise.as_ref().map(|o| self.sub_stmt(o));
                out.push(st(StKind::If(c, t, o)));
            }
            StmtKind::While { cond, body } => {
                let c = self.cond(cond);
                let b = self.loop_body(body);
                out.push(st(StKind::While(c, b)));
            }
            StmtKind::DoWhile { body, cond } => {
                let b = self.loop_body(body);
                let c = self.cond(cond);
                out.push(st(StKind::DoWhile(b, c)));
            }
            StmtKind::For {
                init,
                cond,
                step,
                body,
            } => {
                self.push_scope();
                let mut init_ir = Vec::new();
                if let Some(i) = init {
                    self.stmt(i, &mut init_ir);
                }
                let c = cond.as_ref().map(|c| self.cond(c));
                let step_ir = step.iter().map(|e| self.expr(e, None).0).collect();
                let b = self.loop_body(body);
                self.pop_scope();
                out.push(st(StKind::For {
                    init: init_ir,
                    cond: c,
                    step: step_ir,
                    body: b,
                }));
            }
            StmtKind::ForEach {
                ty,
                var,
                iterable,
                body,
            } => {
                let (arr, at) = self.expr(iterable, None);
                let elem = match &at {
                    Type::Array(e) => (**e).clone(),
                    Type::Error => Type::Error,
                    other => {
                        self.diags.push(err(
                            iterable.span,
                            format!("`for (… : x)` needs an array, found {other}"),
                        ));
                        Type::Error
                    }
                };
                let var_ty = match ty {
                    Some(t) => {
                        let t = self.resolve_type(t);
                        if elem.widening_cost(&t) != Some(0) {
                            self.diags.push(err(
                                var.span,
                                format!("the loop variable is {t} but the array holds {elem}"),
                            ));
                        }
                        t
                    }
                    None => elem,
                };
                self.push_scope();
                let place = self.declare_var(var, var_ty);
                let b = self.loop_body(body);
                self.pop_scope();
                out.push(st(StKind::ForEach {
                    var: place,
                    array: arr,
                    body: b,
                }));
            }
            StmtKind::Break | StmtKind::Continue => {
                if self.cur().loop_depth == 0 {
                    let what = if matches!(s.kind, StmtKind::Break) {
                        "break"
                    } else {
                        "continue"
                    };
                    self.diags
                        .push(err(span, format!("`{what}` outside a loop")));
                }
                out.push(st(if matches!(s.kind, StmtKind::Break) {
                    StKind::Break
                } else {
                    StKind::Continue
                }));
            }
            StmtKind::Return(e) => {
                if self.level() == 0 {
                    self.diags.push(err(span, "`return` outside a function"));
                }
                let ret = self.cur().ret.clone();
                if let Some(this) = self.cur().this_return {
                    if let Some(e) = e {
                        self.diags
                            .push(err(e.span, "a constructor returns no value"));
                    }
                    let this = ex(ExKind::Load(this), span);
                    out.push(st(StKind::Return(Some(this))));
                    return;
                }
                let value = match (e, &ret) {
                    (None, Type::Void) => None,
                    (None, t) => {
                        self.diags
                            .push(err(span, format!("this function must return a {t}")));
                        None
                    }
                    (Some(e), Type::Void) if self.level() > 0 => {
                        self.diags
                            .push(err(e.span, "a void function cannot return a value"));
                        None
                    }
                    (Some(e), t) => {
                        let (x, xt) = self.expr(e, Some(t));
                        Some(self.coerce(x, &xt, t, e.span, "as the return value"))
                    }
                };
                out.push(st(StKind::Return(value)));
            }
            StmtKind::Typedef { name, ty } => {
                let t = self.resolve_type(ty);
                self.check_redeclaration(name, None);
                self.bind(
                    name,
                    Binding {
                        meaning: Meaning::Type,
                        ty: t,
                    },
                );
            }
            StmtKind::Struct(def) => self.struct_decl(def, out),
            StmtKind::Static(_) => self.diags.push(
                err(span, "`static` outside a struct")
                    .with_note("a static member is declared in the body of its struct"),
            ),
            StmtKind::Import(imp) => self.import(imp, span, out),
            StmtKind::Include { path, span: pspan } => self.include(path, *pspan, span, out),
        }
    }

    fn loop_body(&mut self, body: &Stmt) -> Box<St> {
        self.cur().loop_depth += 1;
        let b = self.sub_stmt(body);
        self.cur().loop_depth -= 1;
        b
    }

    /// The zero value of a type, made fresh each time for arrays.
    pub(super) fn default_value(&mut self, t: &Type, span: Span) -> Ex {
        use crate::algebra::{Dual, DualQuat, Quat, Vec2, Vec3};
        let v = match t {
            Type::Bool => Value::Bool(false),
            Type::Int => Value::Int(0),
            Type::Real => Value::Real(0.0),
            Type::String => Value::string(""),
            Type::Pair => Value::Pair(Vec2::ZERO),
            Type::Triple => Value::Triple(Vec3::ZERO),
            Type::Dual => Value::Dual(Dual::new(0.0, 0.0)),
            Type::Quat => Value::Quat(Quat::new(0.0, 0.0, 0.0, 0.0)),
            Type::DualQuat => Value::DualQuat(DualQuat::new(
                Quat::new(0.0, 0.0, 0.0, 0.0),
                Quat::new(0.0, 0.0, 0.0, 0.0),
            )),
            Type::Struct(st) => return self.new_instance(st, span),
            Type::Array(_) => {
                return ex(
                    ExKind::NewArray {
                        sizes: vec![ex(ExKind::Const(Value::Int(0)), span)],
                        fill: Value::Void,
                    },
                    span,
                )
            }
            Type::Pen => Value::Pen(Rc::new(crate::render::Pen::default())),
            Type::Path => Value::Path(Rc::new(crate::render::Path2::default())),
            Type::Path3 => Value::Path3(Rc::new(crate::render::Path3::default())),
            Type::Light => Value::Light(true),
            Type::Label => Value::Label(Rc::new(crate::render::LabelSpec::default())),
            Type::Position => Value::Position(crate::render::Position::time(0.0)),
            // A picture of its own, which DQ does not draw on (see `PictureFlags::current`).
            Type::Picture => Value::Picture(crate::render::PictureFlags {
                current: false,
                ..Default::default()
            }),
            Type::Transform3 | Type::Transform => {
                Value::Transform3(Rc::new(crate::render::Transform3::IDENTITY))
            }
            Type::AxisPlacement => Value::Axis(crate::render::AxisPlacement {
                name: "YZZero",
                values: (0.0, 0.0),
            }),
            Type::Ticks3 => Value::Ticks3(crate::render::Ticks3(None)),
            Type::Ticks => Value::Ticks(Rc::new(crate::render::graph::TicksSpec::none())),
            Type::TickModifier => Value::TickModifier(crate::render::graph::TickModifier::None),
            Type::Interpolate => Value::Interpolate(crate::render::Join::Straight),
            Type::ScaleT => Value::ScaleT(crate::render::graph::ScaleKind::Linear),
            Type::Marker => Value::Marker(Rc::new(crate::render::graph_legend::MarkerSpec::none())),
            Type::FillType => Value::FillType(crate::render::graph_legend::FillType::NoFill),
            Type::Frame => Value::Frame(Rc::new(crate::render::graph_legend::LegendFrame::empty())),
            // A new one each time the declaration runs (a constant would be shared).
            Type::Animation => {
                let id = self.session.library.id("__new_animation");
                return match id {
                    Some(id) => ex(ExKind::CallBuiltin { id, args: vec![] }, span),
                    None => ex(ExKind::Const(Value::Void), span),
                };
            }
            Type::Arrow => Value::Arrow(crate::render::ArrowSpec::NONE),
            Type::Projection => {
                Value::Projection(Rc::new(crate::render::Picture::new().projection))
            }
            Type::Surface => Value::Surface(Rc::new(crate::render::Surface {
                nu: 0,
                nv: 0,
                points: vec![],
                colors: Default::default(),
            })),
            _ => Value::Void,
        };
        ex(ExKind::Const(v), span)
    }
}

/// Whether a statement list always ends in `return` (for the missing-return check). Decided
/// from the statements' shape alone: no call counts as never returning, whatever its callee
/// is named (DQ has no built-in that never returns; Asymptote does not exempt its `abort`).
pub(super) fn always_returns(stmts: &[Stmt]) -> bool {
    stmts.iter().any(stmt_returns)
}

fn stmt_returns(s: &Stmt) -> bool {
    match &s.kind {
        StmtKind::Return(_) => true,
        StmtKind::Block(b) => always_returns(b),
        StmtKind::If {
            then,
            otherwise: Some(o),
            ..
        } => stmt_returns(then) && stmt_returns(o),
        StmtKind::While { cond, body } => {
            matches!(cond.kind, ExprKind::Bool(true)) && !scan::contains_break(body)
        }
        StmtKind::For {
            cond: None, body, ..
        } => !scan::contains_break(body),
        _ => false,
    }
}
