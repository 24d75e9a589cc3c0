//! Function declarations and lambdas: their signatures, and their bodies checked in a new frame.

use super::ir::{Ex, ExKind, FunctionIr, Place, St, StKind};
use super::scope::{place_of, Binding, Meaning};
use super::statements::always_returns;
use super::structs::Receiver;
use super::{err, ex, scan, Checker, FnCtx};
use crate::signature::{DefaultArg, ParamSig, Signature};
use crate::syntax::ast;
use crate::types::Type;
use crate::value::Value;
use std::collections::HashMap;
use std::rc::Rc;

impl<'s> Checker<'s> {
    pub(super) fn signature_of(&mut self, def: &ast::FunctionDef, name: Rc<str>) -> Signature {
        let ret = self.resolve_type(&def.ret);
        let params = def
            .params
            .iter()
            .map(|p| ParamSig {
                name: p.name.name.clone(),
                ty: self.resolve_type(&p.ty),
                default: if p.default.is_some() {
                    DefaultArg::Callee
                } else {
                    DefaultArg::Required
                },
            })
            .collect();
        Signature {
            name,
            ret,
            params,
            variadic: false,
            receiver: None,
        }
    }

    pub(super) fn function_decl(&mut self, def: &Rc<ast::FunctionDef>, out: &mut Vec<St>) {
        let Some(name) = &def.name else { return };
        if &*name.name == crate::syntax::structs::CONSTRUCTOR {
            self.diags.push(
                err(name.span, "`operator init` outside a struct")
                    .with_note("a constructor is declared in the body of its struct"),
            );
            return;
        }
        if let Some(symbol) = name.name.strip_prefix("operator") {
            let n = def.params.len();
            let fits = match symbol {
                "cast" | "ecast" => n == 1,
                "-" => n == 1 || n == 2,
                _ => n == 2,
            };
            if !fits {
                let wanted = match symbol {
                    "cast" | "ecast" => "one parameter",
                    "-" => "one parameter (negation) or two",
                    _ => "two parameters",
                };
                self.diags.push(err(
                    name.span,
                    format!("`operator {symbol}` takes {wanted}, not {n}"),
                ));
            }
        }
        let sig = Rc::new(self.signature_of(def, name.name.clone()));
        let level = self.level();
        let boxed = self.in_cell(&name.name);
        self.forget_redeclared(name, Some(&sig));
        self.check_redeclaration(name, Some(&sig));
        let ty = sig.function_type();
        let slot = self.alloc_slot(&ty);
        self.bind(
            name,
            Binding {
                meaning: Meaning::Function {
                    level,
                    slot,
                    boxed,
                    sig: sig.clone(),
                },
                ty,
            },
        );
        let place = place_of(level, slot, boxed);
        let closure = self.function_body(def, &sig);
        // An empty cell first, so that a nested function can capture itself.
        out.push(St {
            kind: StKind::Declare(place, ex(ExKind::Const(Value::Void), def.span)),
            span: def.span,
        });
        out.push(St {
            kind: StKind::Expr(ex(ExKind::Store(place, Box::new(closure)), def.span)),
            span: def.span,
        });
    }

    /// Checks a function's body in a new frame; returns the expression that makes its closure.
    pub(super) fn function_body(&mut self, def: &ast::FunctionDef, sig: &Signature) -> Ex {
        self.function_body_as(def, sig, None)
    }

    /// [`Self::function_body`] of a function, a struct's method (`this` its first parameter,
    /// the fields in scope) or a struct's constructor (`this` a new instance it returns).
    pub(super) fn function_body_as(
        &mut self,
        def: &ast::FunctionDef,
        sig: &Signature,
        receiver: Option<&Receiver>,
    ) -> Ex {
        let file = def.span.file;
        if !self.session.function_sources.contains(&file) {
            self.session.function_sources.push(file);
        }
        let mut boxed_names = scan::names_in_nested_functions(&def.params, &def.body);
        if receiver.is_some() && !boxed_names.is_empty() {
            // A nested function that names a field reads it through `this`.
            boxed_names.insert("this".into());
        }
        self.fns.push(FnCtx {
            next_slot: 0,
            frame_size: 0,
            ret: sig.ret.clone(),
            captures: Vec::new(),
            capture_map: HashMap::new(),
            boxed_names,
            loop_depth: 0,
            this_return: None,
        });
        if let Some(r) = receiver {
            // The fields, outside the parameters: a parameter hides a field of its name.
            self.push_scope();
            self.bind_statics(&r.st);
            self.bind_fields(&r.st, def.span);
        }
        self.push_scope();
        let this = ast::Ident {
            name: "this".into(),
            span: def.span,
        };
        let mut boxed_params = Vec::new();
        let offset = match receiver {
            Some(r) if !r.constructor => {
                if let Place::LocalCell(slot) = self.declare_var(&this, r.ty()) {
                    boxed_params.push(slot);
                }
                1
            }
            _ => 0,
        };
        // Defaults are checked in the callee's frame before the parameters exist.
        let mut defaults = Vec::new();
        for (i, (p, ps)) in def.params.iter().zip(&sig.params).enumerate() {
            if let Some(d) = &p.default {
                let (x, t) = self.expr(d, Some(&ps.ty));
                defaults.push((
                    i + offset,
                    self.coerce(x, &t, &ps.ty, d.span, "as the default value"),
                ));
            }
        }
        for (p, ps) in def.params.iter().zip(&sig.params) {
            if let Place::LocalCell(slot) = self.declare_var(&p.name, ps.ty.clone()) {
                boxed_params.push(slot);
            }
        }
        let mut body = Vec::new();
        let constructed = match receiver {
            Some(r) if r.constructor => {
                let place = self.declare_var(&this, r.ty());
                let fresh = self.new_instance(&r.st, def.span);
                body.push(St {
                    kind: StKind::Declare(place, fresh),
                    span: def.span,
                });
                self.cur().this_return = Some(place);
                Some(place)
            }
            _ => None,
        };
        for s in &def.body {
            self.stmt(s, &mut body);
        }
        if let Some(place) = constructed {
            body.push(St {
                kind: StKind::Return(Some(ex(ExKind::Load(place), def.span))),
                span: def.span,
            });
        } else if sig.ret != Type::Void && sig.ret != Type::Error && !always_returns(&def.body) {
            let at = def.name.as_ref().map_or(def.span, |n| n.span);
            self.diags.push(
                err(at, {
                    let ret = sig.ret.to_string();
                    let article = if ret.starts_with(['a', 'e', 'i', 'o', 'u']) {
                        "an"
                    } else {
                        "a"
                    };
                    format!("`{}` may end without returning {article} {ret}", sig.name)
                })
                .with_note("add a `return` at the end of the function body"),
            );
        }
        self.pop_scope();
        if receiver.is_some() {
            self.pop_scope();
        }
        let f = self.fns.pop().expect("pushed above");
        let func = Rc::new(FunctionIr {
            name: sig.name.clone(),
            span: def.span,
            ret: sig.ret.clone(),
            arity: sig.params.len() + offset,
            defaults,
            boxed_params,
            frame_size: f.frame_size as usize,
            body,
        });
        ex(
            ExKind::MakeClosure {
                func,
                captures: f.captures,
            },
            def.span,
        )
    }
}
