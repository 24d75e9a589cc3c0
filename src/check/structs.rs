//! User-defined structs: the declaration (its fields and the function that makes an instance
//! with their defaults), `new Name`, and reading and writing fields by slot.

use super::ir::{BinOp, Ex, ExKind, FunctionIr, St, StKind};
use super::scope::{place_of, Binding, Meaning};
use super::{err, ex, scan, Checker, FnCtx};
use crate::syntax::ast::{self, Span, StmtKind, StructDef};
use crate::types::{StructType, Type};
use crate::value::Value;
use std::collections::HashMap;
use std::rc::Rc;

/// What the checker knows of a struct: its fields in slot order.
#[derive(Clone, Debug)]
pub(crate) struct StructInfo {
    pub(super) fields: Vec<(Rc<str>, Type)>,
}

impl<'s> Checker<'s> {
    /// `struct Name { fields }`: binds `Name` as a type, and makes the function that builds an
    /// instance (run by `new Name` and by `Name x;`), which declares the fields in order as
    /// its locals, so that a default may use the fields above it, and then gathers them.
    pub(super) fn struct_decl(&mut self, def: &Rc<StructDef>, out: &mut Vec<St>) {
        let name = &def.name;
        let span = def.span;
        let id = self.session.structs.len() as u32;
        let st = Rc::new(StructType {
            id,
            name: name.name.clone(),
        });
        self.session.structs.push(StructInfo { fields: Vec::new() });
        let ty = Type::Struct(st.clone());
        let maker_ty = Type::function(ty.clone(), vec![]);
        let level = self.level();
        let boxed = self.in_cell(&name.name);
        self.check_redeclaration(name, None);
        let slot = self.alloc_slot(&maker_ty);
        self.bind(
            name,
            Binding {
                meaning: Meaning::Struct { level, slot, boxed },
                ty: ty.clone(),
            },
        );
        let place = place_of(level, slot, boxed);
        let maker = self.struct_maker(def, &st);
        // An empty cell first, so that a default may make an instance of this struct.
        out.push(St {
            kind: StKind::Declare(place, ex(ExKind::Const(Value::Void), span)),
            span,
        });
        out.push(St {
            kind: StKind::Expr(ex(ExKind::Store(place, Box::new(maker)), span)),
            span,
        });
    }

    /// The closure that makes an instance of `st` from the field declarations of `def`.
    fn struct_maker(&mut self, def: &StructDef, st: &Rc<StructType>) -> Ex {
        let span = def.span;
        let file = span.file;
        if !self.session.function_sources.contains(&file) {
            self.session.function_sources.push(file);
        }
        let own = Type::Struct(st.clone());
        self.fns.push(FnCtx {
            next_slot: 0,
            frame_size: 0,
            ret: own.clone(),
            captures: Vec::new(),
            capture_map: HashMap::new(),
            boxed_names: scan::names_in_nested_functions(&[], &def.body),
            loop_depth: 0,
        });
        self.push_scope();
        let mut body = Vec::new();
        let mut loads = Vec::new();
        for s in &def.body {
            let StmtKind::VarDecl { ty, vars } = &s.kind else {
                if !matches!(s.kind, StmtKind::Empty) {
                    self.diags.push(
                        err(s.span, "a struct body here holds field declarations only").with_note(
                            "DQ's structs have fields with defaults (`real x = 1;`); methods, \
                                 constructors and static members are not available yet",
                        ),
                    );
                }
                continue;
            };
            let declared = ty.as_ref().map(|t| self.resolve_type(t));
            for v in vars {
                let (init, fty) = match (&declared, &v.init) {
                    (Some(t), Some(e)) => {
                        let (x, xt) = self.expr(e, Some(t));
                        (
                            self.coerce(x, &xt, t, e.span, "as the field's default"),
                            t.clone(),
                        )
                    }
                    // A field of the struct's own type starts null, as in Asymptote: a new
                    // instance for it would need another, without end.
                    (Some(t), None) if *t == own => {
                        (ex(ExKind::Const(Value::Null), v.name.span), t.clone())
                    }
                    (Some(t), None) => (self.default_value(t, v.name.span), t.clone()),
                    (None, Some(e)) => self.expr(e, None),
                    (None, None) => (ex(ExKind::Const(Value::Void), s.span), Type::Error),
                };
                if fty == Type::Void {
                    self.diags
                        .push(err(v.name.span, "a field cannot have type void"));
                }
                let place = self.declare_var(&v.name, fty.clone());
                body.push(St {
                    kind: StKind::Declare(place, init),
                    span: s.span,
                });
                loads.push(ex(ExKind::Load(place), v.name.span));
                self.session.structs[st.id as usize]
                    .fields
                    .push((v.name.name.clone(), fty));
            }
        }
        let make = ex(
            ExKind::MakeStruct {
                ty: st.clone(),
                fields: loads,
            },
            span,
        );
        body.push(St {
            kind: StKind::Return(Some(make)),
            span,
        });
        self.pop_scope();
        let f = self.fns.pop().expect("pushed above");
        let func = Rc::new(FunctionIr {
            name: format!("new {}", st.name).into(),
            span,
            ret: own,
            arity: 0,
            defaults: Vec::new(),
            boxed_params: Vec::new(),
            frame_size: f.frame_size as usize,
            body,
        });
        ex(
            ExKind::MakeClosure {
                func,
                captures: f.captures,
            },
            span,
        )
    }

    /// A new instance of `st` with its defaults: the call of its maker, found in scope (a
    /// struct type can only be named where its declaration is visible).
    pub(super) fn new_instance(&mut self, st: &Rc<StructType>, span: Span) -> Ex {
        let maker =
            self.lookup(&st.name)
                .into_iter()
                .flatten()
                .find_map(|b| match (&b.meaning, &b.ty) {
                    (Meaning::Struct { level, slot, boxed }, Type::Struct(t)) if t.id == st.id => {
                        Some((*level, *slot, *boxed))
                    }
                    _ => None,
                });
        let Some((level, slot, boxed)) = maker else {
            self.diags.push(err(
                span,
                format!(
                    "`{}` is not in scope here, so no instance can be made",
                    st.name
                ),
            ));
            return ex(ExKind::Const(Value::Null), span);
        };
        let place = self.resolve_place(level, slot, boxed, span);
        ex(
            ExKind::CallValue {
                callee: Box::new(ex(ExKind::Load(place), span)),
                args: Vec::new(),
                ret: Type::Struct(st.clone()),
            },
            span,
        )
    }

    /// `new T`: an instance of a struct.
    pub(super) fn new_expr(&mut self, t: &ast::TypeExpr, span: Span) -> (Ex, Type) {
        match self.resolve_type(t) {
            Type::Struct(st) => (self.new_instance(&st, span), Type::Struct(st)),
            Type::Error => (ex(ExKind::Const(Value::Void), span), Type::Error),
            other => {
                self.diags.push(
                    err(t.span, format!("`new {other}`: {other} is not a struct"))
                        .with_note("`new` makes a struct instance (`new Name`), an array (`new real[n]`) or a function (`new real(real x) {…}`)"),
                );
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }

    /// The slot and type of field `field` of `st`, or the error that it has none.
    pub(super) fn struct_field(
        &mut self,
        st: &StructType,
        field: &ast::Ident,
    ) -> Option<(u32, Type)> {
        let fields = &self.session.structs[st.id as usize].fields;
        if let Some(i) = fields.iter().position(|(n, _)| *n == field.name) {
            return Some((i as u32, fields[i].1.clone()));
        }
        let names = fields.iter().map(|(n, _)| &**n);
        let suggestion = crate::suggest::closest(&field.name, names).map(str::to_string);
        let mut d = err(
            field.span,
            format!("{} has no field `{}`", st.name, field.name),
        );
        d = match suggestion {
            Some(s) => d.with_note(format!("did you mean `{s}`?")),
            None if fields.is_empty() => d.with_note(format!("{} has no fields", st.name)),
            None => {
                let list: Vec<String> = fields.iter().map(|(n, _)| format!("`{n}`")).collect();
                d.with_note(format!("the fields of {} are {}", st.name, list.join(", ")))
            }
        };
        self.diags.push(d);
        None
    }

    /// `object.field = value` or `object.field op= value` on a struct instance.
    pub(super) fn assign_struct_field(
        &mut self,
        op: Option<ast::BinaryOp>,
        (object, st): (Ex, Rc<StructType>),
        field: &ast::Ident,
        value: &ast::Expr,
        span: Span,
    ) -> (Ex, Type) {
        let Some((slot, ft)) = self.struct_field(&st, field) else {
            let _ = self.expr(value, None);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        };
        let name = field.name.clone();
        let object = Box::new(object);
        match op {
            None => {
                let (v, vt) = self.expr(value, Some(&ft));
                let v = self.coerce(v, &vt, &ft, value.span, "in this assignment");
                (
                    ex(
                        ExKind::StoreStructField {
                            object,
                            slot,
                            name,
                            value: Box::new(v),
                        },
                        span,
                    ),
                    ft,
                )
            }
            Some(op) => {
                let (bop, v): (BinOp, Ex) = self.compound(op, &ft, value, span);
                (
                    ex(
                        ExKind::UpdateStructField {
                            object,
                            slot,
                            name,
                            op: bop,
                            value: Box::new(v),
                            yield_old: false,
                        },
                        span,
                    ),
                    ft,
                )
            }
        }
    }
}
