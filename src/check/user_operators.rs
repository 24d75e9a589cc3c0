//! User-defined operators: `T operator *(A a, B b)`, unary `-`, and the casts `operator cast`
//! (implicit) and `operator ecast` (explicit). Each is a function named `operator` and the
//! symbol (see `syntax::structs::operator_name`), chosen by the rules of any call.

use super::calls::ArgVal;
use super::ir::Ex;
use super::scope::{Binding, Meaning};
use super::Checker;
use crate::signature::Signature;
use crate::syntax::ast::{self, Span};
use crate::syntax::structs::operator_name;
use crate::types::Type;
use std::rc::Rc;

type Args = Vec<(Option<ast::Ident>, ArgVal, Span)>;

impl<'s> Checker<'s> {
    /// The user functions named `name` in scope, with their signatures.
    fn user_functions(&self, name: &str) -> Vec<(Binding, Rc<Signature>)> {
        self.lookup(name)
            .into_iter()
            .flatten()
            .filter_map(|b| match &b.meaning {
                Meaning::Function { sig, .. } => {
                    let sig = sig.clone();
                    Some((b, sig))
                }
                _ => None,
            })
            .collect()
    }

    /// `symbol` applied to `operands` through a user-defined operator, when one applies: an
    /// operand is a struct (no built-in operator takes one, but `==` of references), or one
    /// takes these operand types exactly (then it hides the built-in, as in Asymptote).
    pub(super) fn user_operator(
        &mut self,
        symbol: &str,
        operands: &[&(Ex, Type)],
        span: Span,
    ) -> Option<(Ex, Type)> {
        let cands = self.user_functions(&operator_name(symbol));
        if cands.is_empty() {
            return None;
        }
        let exact = cands.iter().any(|(_, sig)| {
            sig.params.len() == operands.len()
                && sig
                    .params
                    .iter()
                    .zip(operands)
                    .all(|(p, (_, t))| p.ty == *t)
        });
        let on_struct = operands.iter().any(|(_, t)| matches!(t, Type::Struct(_)));
        if !exact && !on_struct {
            return None;
        }
        let args: Args = operands
            .iter()
            .map(|(x, t)| (None, ArgVal::Ready(x.clone(), t.clone()), x.span))
            .collect();
        match self.try_overloads(&cands, &args) {
            Some(chosen) => Some(self.finish_call(chosen, args, span)),
            // No built-in takes a struct either: say which operators there are.
            None if on_struct && !matches!(symbol, "==" | "!=") => {
                let name = format!("operator {symbol}");
                self.no_match(&name, span, &cands, &args);
                Some((
                    super::ex(super::ir::ExKind::Const(crate::value::Value::Void), span),
                    Type::Error,
                ))
            }
            None => None,
        }
    }

    /// An implicit conversion by a user's `to operator cast(from x)`, when exactly one takes
    /// `from` to `to`; `Err` gives `x` back.
    pub(super) fn user_cast(&mut self, x: Ex, from: &Type, to: &Type) -> Result<Ex, Ex> {
        let cands: Vec<_> = self
            .user_functions(&operator_name("cast"))
            .into_iter()
            .filter(|(_, sig)| sig.ret == *to && sig.params.len() == 1 && sig.params[0].ty == *from)
            .collect();
        if cands.len() != 1 {
            return Err(x);
        }
        let span = x.span;
        let args: Args = vec![(None, ArgVal::Ready(x, from.clone()), span)];
        match self.try_overloads(&cands, &args) {
            Some(chosen) => Ok(self.finish_call(chosen, args, span).0),
            None => {
                let mut args = args;
                match args.swap_remove(0).1 {
                    ArgVal::Ready(x, _) => Err(x),
                    ArgVal::Overloads(..) => Err(super::ex(
                        super::ir::ExKind::Const(crate::value::Value::Void),
                        span,
                    )),
                }
            }
        }
    }

    /// `(to) x` by a user's `operator ecast` or `operator cast` whose result is `to`.
    pub(super) fn user_explicit_cast(
        &mut self,
        value: ArgVal,
        value_span: Span,
        to: &Type,
        span: Span,
    ) -> Result<(Ex, Type), Box<ArgVal>> {
        let mut cands = self.user_functions(&operator_name("ecast"));
        cands.extend(self.user_functions(&operator_name("cast")));
        cands.retain(|(_, sig)| sig.ret == *to && sig.params.len() == 1);
        if cands.is_empty() {
            return Err(Box::new(value));
        }
        let mut args: Args = vec![(None, value, value_span)];
        match self.try_overloads(&cands, &args) {
            Some(chosen) => Ok(self.finish_call(chosen, args, span)),
            None => Err(Box::new(args.swap_remove(0).1)),
        }
    }
}
