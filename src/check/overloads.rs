//! Overload resolution: matching arguments to signatures, the cheapest candidate, and the
//! errors for ambiguous calls and calls nothing matches.

use super::calls::{ArgVal, Slot};
use super::scope::Binding;
use super::{err, Checker};
use crate::signature::{DefaultArg, Signature};
use crate::syntax::ast::{self, Span};
use crate::types::Type;
use std::rc::Rc;

/// The price of a match: DQ's widenings in the low 32 bits, and each use of the talk's
/// library's Quaternion-to-triple cast one unit of the high ones, so no number of widenings
/// adds up to a cast.
pub(super) type Cost = u64;

/// How many overloads one error lists (then "… and N more").
const MAX_LISTED_CANDIDATES: usize = 8;

/// How many parameter types an ambiguity error names.
const MAX_LISTED_TYPES: usize = 4;

/// A signature as an error lists it: cut short past a line's worth of parameters.
fn listed(sig: &Signature) -> String {
    const LONGEST: usize = 160;
    let text = sig.to_string();
    match text.char_indices().nth(LONGEST) {
        Some((i, _)) => format!("{} …)", &text[..i]),
        None => text,
    }
}

impl<'s> Checker<'s> {
    /// Picks the cheapest matching candidate; `None` if none matches. Reports ambiguity.
    #[allow(clippy::type_complexity)]
    pub(super) fn try_overloads(
        &mut self,
        cands: &[(Binding, Rc<Signature>)],
        args: &[(Option<ast::Ident>, ArgVal, Span)],
    ) -> Option<(Binding, Rc<Signature>, Vec<Slot>, Cost)> {
        let mut best: Option<(Binding, Rc<Signature>, Vec<Slot>, Cost)> = None;
        // The signatures that tie with `best`.
        let mut tied: Vec<Rc<Signature>> = Vec::new();
        for (b, sig) in cands {
            let talk = self.is_talk(b);
            let generic;
            let sig = if sig.params.iter().any(|p| p.ty.has_var()) {
                let Some(concrete) = self.instantiate(sig, args) else {
                    continue;
                };
                generic = concrete;
                &generic
            } else {
                sig
            };
            if let Some((order, cost)) = self.match_signature(sig, args, talk) {
                match &best {
                    Some((_, _, _, c)) if *c < cost => {}
                    Some((_, _, _, c)) if *c == cost => tied.push(sig.clone()),
                    _ => {
                        tied.clear();
                        best = Some((b.clone(), sig.clone(), order, cost));
                    }
                }
            }
        }
        let Some((_, sig, order, _)) = &best else {
            return None;
        };
        // Ties with the same parameter types are one declaration twice, an error already
        // reported where it was declared (and no tie at all is the common case).
        let same_types = |t: &Signature| {
            t.params.len() == sig.params.len()
                && t.params.iter().zip(&sig.params).all(|(a, b)| a.ty == b.ty)
        };
        // An argument that already failed fits every overload: that is no ambiguity.
        let failed_arg = args
            .iter()
            .any(|(_, a, _)| matches!(a, ArgVal::Ready(_, Type::Error)));
        if !failed_arg && !tied.iter().all(|t| same_types(t)) {
            // The first parameter whose type tells the tied overloads apart; none when they
            // differ only in a defaulted parameter.
            let telling = (0..sig.params.len()).find(|&i| {
                tied.iter()
                    .any(|t| t.params.get(i).is_some_and(|p| p.ty != sig.params[i].ty))
            });
            // The argument that goes to the telling parameter (for the best candidate).
            let arg = match telling.map(|i| order.get(i)) {
                Some(Some(Slot::Arg(ai))) => args.get(*ai),
                _ => None,
            };
            let span = arg.or(args.first()).map_or(Span::default(), |a| a.2);
            // The types the argument could go to: the first few (a script can tie thousands
            // of overloads, and one error must stay short).
            let mut targets: Vec<String> = Vec::new();
            let mut more_targets = false;
            for s in std::iter::once(sig).chain(&tied) {
                if let Some(p) = telling.and_then(|i| s.params.get(i)) {
                    let t = format!("`{}`", p.ty);
                    if !targets.contains(&t) {
                        if targets.len() == MAX_LISTED_TYPES {
                            more_targets = true;
                            break;
                        }
                        targets.push(t);
                    }
                }
            }
            if more_targets {
                targets.push("others".to_string());
            }
            let mut d = err(
                span,
                format!(
                    "the call of `{}` matches several overloads equally well",
                    sig.name
                ),
            )
            .with_label(match arg {
                Some((_, a, _)) => format!(
                    "this {} widens as well to {}",
                    Self::arg_type_name(a),
                    targets.join(" as to ")
                ),
                None => "the arguments fit each candidate below equally well".to_string(),
            });
            for s in std::iter::once(sig)
                .chain(&tied)
                .take(MAX_LISTED_CANDIDATES)
            {
                d = d.with_note(format!("candidate: {}", listed(s)));
            }
            if tied.len() + 1 > MAX_LISTED_CANDIDATES {
                d = d.with_note(format!(
                    "… and {} more",
                    tied.len() + 1 - MAX_LISTED_CANDIDATES
                ));
            }
            if let Some(i) = telling {
                let ty = &sig.params[i].ty;
                d = d.with_note(if sig.params.len() == 1 {
                    format!(
                        "convert the argument to the type you mean, e.g. `{}({ty}(...))`",
                        sig.name
                    )
                } else {
                    format!(
                        "convert argument {} to the type you mean, e.g. `{ty}(...)`",
                        i + 1
                    )
                });
            }
            self.diags.push(d);
        }
        best
    }

    /// The cost of passing an argument to a parameter: DQ's widenings (and the talk's
    /// library's cast of a Quaternion to a triple, once imported, ranked below them), or for a
    /// function of the talk's library the conversions `asy` makes.
    fn param_cost(&self, arg: &ArgVal, to: &Type, talk: Option<&Signature>) -> Option<Cost> {
        match talk {
            Some(sig) => self.talk_arg_cost(arg, to, &*sig.name == "write"),
            None => self
                .arg_cost(arg, to)
                .map(Cost::from)
                .or_else(|| match arg {
                    ArgVal::Ready(_, from) => self.talk_cast_cost(from, to),
                    ArgVal::Overloads(..) => None,
                }),
        }
    }

    /// Assigns arguments to parameters as Asymptote does: the named ones first, then the
    /// positional ones, in order, to the parameters still free (a positional one skips a
    /// defaulted parameter it cannot go to); returns which argument fills each parameter and
    /// the total widening cost. `talk`: the signature is of the talk's library.
    fn match_signature(
        &self,
        sig: &Signature,
        args: &[(Option<ast::Ident>, ArgVal, Span)],
        talk: bool,
    ) -> Option<(Vec<Slot>, Cost)> {
        let talk = talk.then_some(sig);
        let mut slots: Vec<Slot> = vec![Slot::Default; sig.params.len()];
        let mut extra = Vec::new();
        let mut cost: Cost = 0;
        for (ai, (name, a, _)) in args.iter().enumerate() {
            let Some(name) = name else { continue };
            let pi = sig.params.iter().position(|p| p.name == name.name)?;
            if slots[pi] != Slot::Default {
                return None;
            }
            cost = cost.saturating_add(self.param_cost(a, &sig.params[pi].ty, talk)?);
            slots[pi] = Slot::Arg(ai);
        }
        let mut pi = 0;
        for (ai, (name, a, _)) in args.iter().enumerate() {
            if name.is_some() {
                continue;
            }
            loop {
                let Some(p) = sig.params.get(pi) else {
                    if sig.variadic {
                        // As generic as a parameter of type `any`: a typed overload of the
                        // same name (the talk's `write(Dual)`) fits better.
                        cost = cost.saturating_add(8);
                        extra.push(ai);
                        break;
                    }
                    return None;
                };
                pi += 1;
                if slots[pi - 1] != Slot::Default {
                    continue; // taken by a named argument
                }
                if let Some(c) = self.param_cost(a, &p.ty, talk) {
                    slots[pi - 1] = Slot::Arg(ai);
                    cost = cost.saturating_add(c);
                    break;
                }
                if p.default == DefaultArg::Required {
                    return None;
                }
            }
        }
        for (s, p) in slots.iter().zip(&sig.params) {
            if *s == Slot::Default && p.default == DefaultArg::Required {
                return None;
            }
        }
        slots.extend(extra.into_iter().map(Slot::Arg));
        Some((slots, cost))
    }

    pub(super) fn no_match(
        &mut self,
        name: &str,
        span: Span,
        cands: &[(Binding, Rc<Signature>)],
        args: &[(Option<ast::Ident>, ArgVal, Span)],
    ) {
        if args
            .iter()
            .any(|(_, a, _)| matches!(a, ArgVal::Ready(_, Type::Error)))
        {
            return; // already reported
        }
        // A method's receiver is not one of the arguments the call writes.
        let methods = !cands.is_empty() && cands.iter().all(|(_, s)| s.receiver.is_some());
        let shown: Vec<String> = args
            .iter()
            .skip(usize::from(methods))
            .map(|(n, a, _)| match n {
                Some(n) => format!("{}={}", n.name, Self::arg_type_name(a)),
                None => Self::arg_type_name(a),
            })
            .collect();
        // Named arguments no candidate knows.
        for (n, _, s) in args {
            if let Some(n) = n {
                if !cands
                    .iter()
                    .any(|(_, sig)| sig.params.iter().any(|p| p.name == n.name))
                {
                    self.diags.push(err(
                        n.span.to(*s),
                        format!("`{name}` has no parameter named `{}`", n.name),
                    ));
                    return;
                }
            }
        }
        for (i, (n, _, s)) in args.iter().enumerate() {
            if let Some(n) = n {
                if args[..i]
                    .iter()
                    .any(|(m, _, _)| m.as_ref().is_some_and(|m| m.name == n.name))
                {
                    self.diags.push(err(
                        n.span.to(*s),
                        format!("the argument `{}` is given twice", n.name),
                    ));
                    return;
                }
            }
        }
        let mut d = if cands.len() == 1 {
            err(
                span,
                format!("`{name}` cannot be called with ({})", shown.join(", ")),
            )
        } else {
            err(
                span,
                format!("no overload of `{name}` takes ({})", shown.join(", ")),
            )
        };
        // With one candidate and matching counts, point at the first argument that fails.
        if let [(_, sig)] = cands {
            let positional: Vec<_> = args.iter().filter(|(n, _, _)| n.is_none()).collect();
            if positional.len() == sig.params.len() && positional.len() == args.len() {
                for ((_, a, s), p) in positional.iter().zip(&sig.params) {
                    if self.arg_cost(a, &p.ty).is_none() {
                        d = err(
                            *s,
                            format!(
                                "argument `{}` of `{name}` must be {}, found {}",
                                p.name,
                                p.ty,
                                Self::arg_type_name(a)
                            ),
                        )
                        .with_note(format!("`{name}` is declared as {}", listed(sig)));
                        if sig.params.iter().any(|p| p.ty.has_var()) {
                            d = d.with_note(super::generic::GENERIC_NOTE);
                        }
                        self.diags.push(d);
                        return;
                    }
                }
            }
        }
        for (_, sig) in cands.iter().take(MAX_LISTED_CANDIDATES) {
            d = d.with_note(format!("candidate: {}", listed(sig)));
        }
        if cands
            .iter()
            .any(|(_, s)| s.params.iter().any(|p| p.ty.has_var()))
        {
            d = d.with_note(super::generic::GENERIC_NOTE);
        }
        if cands.len() > MAX_LISTED_CANDIDATES {
            d = d.with_note(format!(
                "… and {} more",
                cands.len() - MAX_LISTED_CANDIDATES
            ));
        }
        self.diags.push(d);
    }
}
