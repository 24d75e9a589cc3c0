//! User-defined structs: the declaration (its fields and the function that makes an instance
//! with their defaults), `new Name`, and reading and writing fields by slot.

use super::calls::ArgVal;
use super::ir::{BinOp, Ex, ExKind, FunctionIr, St, StKind};
use super::scope::{place_of, Binding, Meaning};
use super::{err, ex, scan, Checker, FnCtx};
use crate::signature::{DefaultArg, ParamSig, Signature};
use crate::syntax::ast::{self, Span, StmtKind, StructDef};
use crate::syntax::structs::CONSTRUCTOR;
use crate::types::{StructType, Type};
use crate::value::Value;
use std::collections::HashMap;
use std::rc::Rc;

/// What the checker knows of a struct: its fields in slot order, and its methods.
#[derive(Clone, Debug)]
pub(crate) struct StructInfo {
    pub(super) fields: Vec<(Rc<str>, Type)>,
    pub(super) methods: Vec<Method>,
    /// The `static` members, by name.
    pub(super) statics: Vec<(Rc<str>, Binding)>,
}

/// A method: a function of the struct's declaring scope whose first parameter is `this`.
#[derive(Clone, Debug)]
pub(super) struct Method {
    name: Rc<str>,
    /// With `this` first.
    sig: Rc<Signature>,
    level: usize,
    slot: u32,
    boxed: bool,
}

/// The struct a function body belongs to: a method's, or (`constructor`) an `operator init`.
pub(super) struct Receiver {
    pub(super) st: Rc<StructType>,
    pub(super) constructor: bool,
}

impl Receiver {
    pub(super) fn ty(&self) -> Type {
        Type::Struct(self.st.clone())
    }
}

impl<'s> Checker<'s> {
    /// `struct Name { fields }`: binds `Name` as a type, and makes the function that builds an
    /// instance (run by `new Name` and by `Name x;`), which declares the fields in order as
    /// its locals, so that a default may use the fields above it, and then gathers them.
    pub(super) fn struct_decl(&mut self, def: &Rc<StructDef>, out: &mut Vec<St>) {
        let name = &def.name;
        let span = def.span;
        if Type::from_name(&name.name).is_some() {
            self.diags.push(err(
                name.span,
                format!(
                    "`{}` is a built-in type; a struct needs a name of its own",
                    name.name
                ),
            ));
        }
        let id = self.session.structs.len() as u32;
        let st = Rc::new(StructType {
            id,
            name: name.name.clone(),
        });
        self.session.structs.push(StructInfo {
            fields: Vec::new(),
            methods: Vec::new(),
            statics: Vec::new(),
        });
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
        self.struct_statics(def, &st, out);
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
        self.struct_functions(def, &st, out);
    }

    /// The methods and constructors of a struct: every signature first (a method may call one
    /// declared below it), then the bodies, each a closure in a variable of the declaring scope.
    fn struct_functions(&mut self, def: &StructDef, st: &Rc<StructType>, out: &mut Vec<St>) {
        let own = Type::Struct(st.clone());
        let mut bodies = Vec::new();
        for s in &def.body {
            let StmtKind::Function(f) = &s.kind else {
                continue;
            };
            let Some(name) = &f.name else { continue };
            let constructor = &*name.name == CONSTRUCTOR;
            if !constructor && name.name.starts_with("operator") {
                self.diags.push(
                    err(name.span, "an operator is defined outside the struct")
                        .with_note("move it after the struct: `V operator +(V a, V b) { … }`"),
                );
                continue;
            }
            let mut sig = self.signature_of(f, name.name.clone());
            let level = self.level();
            let (sig, ty) = if constructor {
                if sig.ret != Type::Void {
                    self.diags
                        .push(err(f.ret.span, "`operator init` must be declared void"));
                }
                sig.ret = own.clone();
                sig.name = st.name.clone();
                let ty = sig.function_type();
                (Rc::new(sig), ty)
            } else {
                let this = ParamSig {
                    name: "this".into(),
                    ty: own.clone(),
                    default: DefaultArg::Required,
                };
                sig.params.insert(0, this);
                let ty = sig.function_type();
                (Rc::new(sig), ty)
            };
            let boxed = self.in_cell(if constructor { &st.name } else { &name.name });
            let slot = self.alloc_slot(&ty);
            if constructor {
                // `Name(args)` calls it: a function of the struct's name.
                let ident = ast::Ident {
                    name: st.name.clone(),
                    span: name.span,
                };
                let meaning = Meaning::Function {
                    level,
                    slot,
                    boxed,
                    sig: sig.clone(),
                };
                self.bind(&ident, Binding { meaning, ty });
            } else {
                let same = |m: &Method| {
                    m.name == name.name
                        && m.sig
                            .params
                            .iter()
                            .map(|p| &p.ty)
                            .eq(sig.params.iter().map(|p| &p.ty))
                };
                if self.session.structs[st.id as usize]
                    .methods
                    .iter()
                    .any(same)
                {
                    self.diags.push(err(
                        name.span,
                        format!(
                            "`{}` is already a method of {} with these parameter types",
                            name.name, st.name
                        ),
                    ));
                }
                self.session.structs[st.id as usize].methods.push(Method {
                    name: name.name.clone(),
                    sig: sig.clone(),
                    level,
                    slot,
                    boxed,
                });
            }
            bodies.push((f.clone(), sig, place_of(level, slot, boxed), constructor));
        }
        for (f, sig, place, constructor) in bodies {
            let receiver = Receiver {
                st: st.clone(),
                constructor,
            };
            // The body declares the parameters written; the receiver adds `this`.
            let mut written = (*sig).clone();
            if !constructor {
                written.params.remove(0);
            }
            let closure = self.function_body_as(&f, &written, Some(&receiver));
            out.push(St {
                kind: StKind::Declare(place, ex(ExKind::Const(Value::Void), f.span)),
                span: f.span,
            });
            out.push(St {
                kind: StKind::Expr(ex(ExKind::Store(place, Box::new(closure)), f.span)),
                span: f.span,
            });
        }
    }

    /// Binds the fields and methods of `st` in the innermost scope, for a method's body.
    pub(super) fn bind_fields(&mut self, st: &Rc<StructType>, span: Span) {
        let mut names: Vec<Rc<str>> = self.session.structs[st.id as usize]
            .methods
            .iter()
            .map(|m| m.name.clone())
            .collect();
        names.sort();
        names.dedup();
        for name in names {
            let meaning = Meaning::Method { st: st.clone() };
            let ty = Type::Error;
            self.bind(&ast::Ident { name, span }, Binding { meaning, ty });
        }
        let fields = self.session.structs[st.id as usize].fields.clone();
        for (slot, (name, ty)) in fields.into_iter().enumerate() {
            let meaning = Meaning::Field {
                st: st.clone(),
                slot: slot as u32,
            };
            self.bind(&ast::Ident { name, span }, Binding { meaning, ty });
        }
    }

    /// `this`, in a method or constructor.
    pub(super) fn this_value(&mut self, span: Span) -> Ex {
        let found = self
            .lookup("this")
            .into_iter()
            .flatten()
            .find_map(|b| match b.meaning {
                Meaning::Var { level, slot, boxed } => Some((level, slot, boxed)),
                _ => None,
            });
        match found {
            Some((level, slot, boxed)) => {
                let p = self.resolve_place(level, slot, boxed, span);
                ex(ExKind::Load(p), span)
            }
            None => {
                self.diags.push(err(
                    span,
                    "internal error: a field outside its struct's methods",
                ));
                ex(ExKind::Const(Value::Null), span)
            }
        }
    }

    /// A field named alone in a method: `this.field`.
    pub(super) fn field_of_this(&mut self, st: &StructType, slot: u32, span: Span) -> Ex {
        let name = self.session.structs[st.id as usize]
            .fields
            .get(slot as usize)
            .map_or_else(|| Rc::from("?"), |f| f.0.clone());
        let object = Box::new(self.this_value(span));
        ex(ExKind::StructField { object, slot, name }, span)
    }

    /// `object.name(args)` on a struct instance: a method (overloaded by the rules of any
    /// call), or a field holding a function.
    pub(super) fn struct_method_call(
        &mut self,
        object: Ex,
        st: Rc<StructType>,
        object_span: Span,
        field: &ast::Ident,
        args: &[ast::Arg],
        span: Span,
    ) -> (Ex, Type) {
        let info = &self.session.structs[st.id as usize];
        let methods: Vec<Method> = info
            .methods
            .iter()
            .filter(|m| m.name == field.name)
            .cloned()
            .collect();
        let function_field = info
            .fields
            .iter()
            .position(|(n, t)| *n == field.name && matches!(t, Type::Function(_)));
        if let (true, Some(slot)) = (methods.is_empty(), function_field) {
            let ft = info.fields[slot].1.clone();
            let value = ex(
                ExKind::StructField {
                    object: Box::new(object),
                    slot: slot as u32,
                    name: field.name.clone(),
                },
                field.span,
            );
            return self.call_function_value(value, ft, field.span, args, span);
        }
        if methods.is_empty() {
            let names = info.methods.iter().map(|m| &*m.name);
            let suggestion = crate::suggest::closest(&field.name, names).map(str::to_string);
            let mut d = err(
                field.span,
                format!("{} has no method `{}`", st.name, field.name),
            );
            if let Some(s) = suggestion {
                d = d.with_note(format!("did you mean `{s}`?"));
            }
            self.diags.push(d);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        if !self.struct_in_scope(&st) {
            self.diags.push(err(
                field.span,
                format!(
                    "the methods of {0} are called only where {0} is in scope",
                    st.name
                ),
            ));
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        let cands: Vec<(Binding, Rc<Signature>)> = methods
            .iter()
            .map(|m| {
                let meaning = Meaning::Function {
                    level: m.level,
                    slot: m.slot,
                    boxed: m.boxed,
                    sig: m.sig.clone(),
                };
                let ty = m.sig.function_type();
                (Binding { meaning, ty }, m.sig.clone())
            })
            .collect();
        let receiver = ArgVal::Ready(object, Type::Struct(st.clone()));
        let mut checked: Vec<(Option<ast::Ident>, ArgVal, Span)> =
            vec![(None, receiver, object_span)];
        for a in args {
            let v = self.check_arg(a);
            checked.push((a.name.clone(), v, a.value.span));
        }
        match self.try_overloads(&cands, &checked) {
            Some(r) => self.finish_call(r, checked, span),
            None => {
                let name = format!("{}.{}", st.name, field.name);
                self.no_match(&name, field.span, &cands, &checked);
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }

    /// The struct whose method `name` is, when the innermost binding of `name` is one (in the
    /// body of a method).
    pub(super) fn method_named(&self, name: &str) -> Option<Rc<StructType>> {
        let groups = self.lookup(name);
        groups.first()?.iter().find_map(|b| match &b.meaning {
            Meaning::Method { st } => Some(st.clone()),
            _ => None,
        })
    }

    /// Whether the declaration of `st` is visible here (and so its methods' variables).
    fn struct_in_scope(&self, st: &StructType) -> bool {
        self.lookup(&st.name).into_iter().flatten().any(|b| {
            matches!((&b.meaning, &b.ty), (Meaning::Struct { .. }, Type::Struct(t)) if t.id == st.id)
        })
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
            this_return: None,
        });
        self.push_scope();
        self.bind_statics(st);
        let mut body = Vec::new();
        let mut loads = Vec::new();
        for s in &def.body {
            let StmtKind::VarDecl { ty, vars } = &s.kind else {
                if !matches!(
                    s.kind,
                    StmtKind::Empty | StmtKind::Function(_) | StmtKind::Static(_)
                ) {
                    self.diags.push(
                        err(
                            s.span,
                            "a struct's body holds fields, methods and `operator init` only",
                        )
                        .with_note("a statement belongs in a method or in `operator init`"),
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

/// Static members: variables and functions of the struct itself, declared in the struct's
/// declaring scope under qualified names (`Name.x`).
impl<'s> Checker<'s> {
    /// Checks the `static` members of `def` where the struct is declared, each in a scope of
    /// its own that is then taken out: their names are the struct's, not the scope's.
    fn struct_statics(&mut self, def: &StructDef, st: &StructType, out: &mut Vec<St>) {
        for s in &def.body {
            let StmtKind::Static(inner) = &s.kind else {
                continue;
            };
            if !matches!(inner.kind, StmtKind::VarDecl { .. } | StmtKind::Function(_)) {
                self.diags.push(err(
                    inner.span,
                    "`static` applies to a variable or a function declaration",
                ));
                continue;
            }
            self.push_scope();
            self.bind_statics(st);
            self.stmt(inner, out);
            // Not `pop_scope`: the slots stay taken, as the struct's for good.
            let scope = self.session.scopes.pop().unwrap_or_default();
            let info = &mut self.session.structs[st.id as usize];
            for (name, bindings) in scope.names {
                for b in bindings {
                    if !matches!(b.meaning, Meaning::Field { .. })
                        && !info
                            .statics
                            .iter()
                            .any(|(n, old)| *n == name && same_binding(old, &b))
                    {
                        info.statics.push((name.clone(), b));
                    }
                }
            }
        }
    }

    /// Binds the static members of `st` in the innermost scope (for the struct's own code).
    pub(super) fn bind_statics(&mut self, st: &StructType) {
        let statics = self.session.structs[st.id as usize].statics.clone();
        for (name, b) in statics {
            // The binding's own span is not used: lookups give its meaning.
            let span = Span::new(0, 0, 0);
            self.bind(&ast::Ident { name, span }, b);
        }
    }

    /// The struct that `e` names, when it is a struct's name (as in `Name.x`).
    pub(super) fn struct_named(&self, e: &ast::Expr) -> Option<Rc<StructType>> {
        let ast::ExprKind::Name(id) = &e.kind else {
            return None;
        };
        // The innermost scope that has the name decides (its constructors are there too).
        let groups = self.lookup(&id.name);
        groups.first()?.iter().find_map(|b| match b {
            Binding {
                meaning: Meaning::Struct { .. },
                ty: Type::Struct(st),
            } => Some(st.clone()),
            _ => None,
        })
    }

    /// The static members of `st` named `field`, or the error that there is none.
    fn statics_named(&mut self, st: &StructType, field: &ast::Ident) -> Vec<Binding> {
        let info = &self.session.structs[st.id as usize];
        let found: Vec<Binding> = info
            .statics
            .iter()
            .filter(|(n, _)| *n == field.name)
            .map(|(_, b)| b.clone())
            .collect();
        if found.is_empty() {
            let names = info.statics.iter().map(|(n, _)| &**n);
            let suggestion = crate::suggest::closest(&field.name, names).map(str::to_string);
            let mut d = err(
                field.span,
                format!("{} has no static member `{}`", st.name, field.name),
            );
            d = match suggestion {
                Some(s) => d.with_note(format!("did you mean `{s}`?")),
                None => d.with_note(format!(
                    "`{}.name` reads a `static` member; a field is read from an instance",
                    st.name
                )),
            };
            self.diags.push(d);
        }
        found
    }

    /// `Name.x`: a static variable, or a static function as a value.
    pub(super) fn static_member(
        &mut self,
        st: &StructType,
        field: &ast::Ident,
        span: Span,
    ) -> (Ex, Type) {
        let found = self.statics_named(st, field);
        match found.as_slice() {
            [] => (ex(ExKind::Const(Value::Void), span), Type::Error),
            [b] => (self.function_value(b, span), b.ty.clone()),
            _ => {
                self.diags.push(err(
                    field.span,
                    format!(
                        "`{}.{}` has {} overloads; which one is meant here is unclear",
                        st.name,
                        field.name,
                        found.len()
                    ),
                ));
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }

    /// `Name.f(args)`: a call of a static function, overloaded as any call.
    pub(super) fn static_call(
        &mut self,
        st: &StructType,
        field: &ast::Ident,
        args: &[ast::Arg],
        span: Span,
    ) -> (Ex, Type) {
        let found = self.statics_named(st, field);
        if found.is_empty() {
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        }
        let cands: Vec<(Binding, Rc<Signature>)> = found
            .into_iter()
            .filter_map(|b| match &b.meaning {
                Meaning::Function { sig, .. } => Some((b.clone(), sig.clone())),
                _ => None,
            })
            .collect();
        let checked: Vec<(Option<ast::Ident>, ArgVal, Span)> = args
            .iter()
            .map(|a| (a.name.clone(), self.check_arg(a), a.value.span))
            .collect();
        if cands.is_empty() {
            let (f, ft) = self.static_member(st, field, field.span);
            return self.call_value_checked(f, ft, field.span, checked, span);
        }
        match self.try_overloads(&cands, &checked) {
            Some(r) => self.finish_call(r, checked, span),
            None => {
                let name = format!("{}.{}", st.name, field.name);
                self.no_match(&name, field.span, &cands, &checked);
                (ex(ExKind::Const(Value::Void), span), Type::Error)
            }
        }
    }

    /// `Name.x = value` or `Name.x op= value` on a static variable.
    pub(super) fn assign_static(
        &mut self,
        op: Option<ast::BinaryOp>,
        st: &StructType,
        field: &ast::Ident,
        value: &ast::Expr,
        span: Span,
    ) -> (Ex, Type) {
        let found = self.statics_named(st, field);
        let var = found.iter().find_map(|b| match b.meaning {
            Meaning::Var { level, slot, boxed } => Some((level, slot, boxed, b.ty.clone())),
            _ => None,
        });
        let Some((level, slot, boxed, ty)) = var else {
            if !found.is_empty() {
                self.diags.push(err(
                    field.span,
                    format!(
                        "`{}.{}` is a function and cannot be assigned",
                        st.name, field.name
                    ),
                ));
            }
            let _ = self.expr(value, None);
            return (ex(ExKind::Const(Value::Void), span), Type::Error);
        };
        let place = self.resolve_place(level, slot, boxed, field.span);
        match op {
            None => {
                let (v, vt) = self.expr(value, Some(&ty));
                let v = self.coerce(v, &vt, &ty, value.span, "in this assignment");
                (ex(ExKind::Store(place, Box::new(v)), span), ty)
            }
            Some(op) => {
                let (bop, v) = self.compound(op, &ty, value, span);
                let update = ExKind::Update {
                    place,
                    op: bop,
                    value: Box::new(v),
                    yield_old: false,
                };
                (ex(update, span), ty)
            }
        }
    }
}

/// Whether two bindings are one declaration (a redeclared static replaces the old).
fn same_binding(a: &Binding, b: &Binding) -> bool {
    match (&a.meaning, &b.meaning) {
        (Meaning::Var { slot: x, .. }, Meaning::Var { slot: y, .. }) => x == y,
        (Meaning::Function { slot: x, .. }, Meaning::Function { slot: y, .. }) => x == y,
        _ => false,
    }
}
