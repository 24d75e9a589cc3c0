//! Methods of the built-in types other than arrays: `x.name(…)` where the table of built-ins
//! (or the host) has an entry `R T.name(…)` for the type `T` of `x`. The receiver is the
//! call's first argument; the others are matched as any built-in's, named and defaulted.

use super::calls::ArgVal;
use super::ir::{Ex, ExKind};
use super::scope::{Binding, Meaning};
use super::{err, ex, Checker};
use crate::syntax::ast::{self, Span};
use crate::types::Type;
use crate::value::Value;
use std::rc::Rc;

impl<'s> Checker<'s> {
    /// `receiver.field(args)` for a receiver of type `ty` (not an array).
    pub(super) fn method_call(
        &mut self,
        receiver: Ex,
        ty: Type,
        receiver_span: Span,
        field: &ast::Ident,
        args: &[ast::Arg],
        span: Span,
    ) -> (Ex, Type) {
        if ty == Type::Error {
            return (receiver, Type::Error);
        }
        let methods = self.session.methods(&ty, Some(&field.name));
        if methods.is_empty() {
            let all = self.session.methods(&ty, None);
            let mut names: Vec<String> = all.iter().map(|(_, s)| format!(".{}", s.name)).collect();
            names.dedup();
            let note = if names.is_empty() {
                format!("{ty} has no methods")
            } else {
                format!("the methods of {ty}: {}", names.join(", "))
            };
            self.diags.push(
                err(field.span, format!("{ty} has no method `{}`", field.name)).with_note(note),
            );
            return (receiver, Type::Error);
        }
        let mut checked: Vec<(Option<ast::Ident>, ArgVal, Span)> =
            vec![(None, ArgVal::Ready(receiver, ty.clone()), receiver_span)];
        checked.extend(
            args.iter()
                .map(|a| (a.name.clone(), self.check_arg(a), a.value.span)),
        );
        let cands: Vec<(Binding, Rc<crate::stdlib::Signature>)> = methods
            .into_iter()
            .map(|(id, sig)| {
                let binding = Binding {
                    ty: sig.function_type(),
                    meaning: Meaning::Builtin {
                        id,
                        sig: sig.clone(),
                    },
                };
                (binding, sig)
            })
            .collect();
        if let Some(chosen) = self.try_overloads(&cands, &checked) {
            return self.finish_call(chosen, checked, span);
        }
        let name = format!("{ty}.{}", field.name);
        self.no_match(&name, field.span, &cands, &checked);
        (ex(ExKind::Const(Value::Void), span), Type::Error)
    }
}
