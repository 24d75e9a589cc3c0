//! Asymptote's configuration forms, lowered to DQ: `write(…, suffix=none)`, the settings lines
//! `settings.X = v;` and `prc = v;`, and `import` of Asymptote's standard modules.

use super::calls::ArgVal;
use super::ir::{Ex, ExKind, St, StKind};
use super::scope::Meaning;
use super::{err, ex, Checker};
use crate::syntax::ast::{self, Expr, ExprKind, Ident, Span};
use crate::types::Type;
use crate::value::Value;

/// Modules whose content DQ has built in, or that have no effect on what DQ draws or prints:
/// `import` of them is accepted and does nothing. `unicode` and `fontsize` only set up TeX,
/// which DQ does not use, for text DQ handles anyway.
const BUILT_IN_MODULES: &[&str] = &[
    "three", "graph3", "graph", "math", "plain", "settings", "unicode", "fontsize", "dq",
    // The palettes, palette(f, …) and the surface colouring (see stdlib::palette).
    "palette",
];

/// `import sizeNN;`: Asymptote's LaTeX base sizes.
const SIZE_MODULES: &[(&str, i64)] = &[("size10", 10), ("size11", 11), ("size12", 12)];

/// Asymptote's other standard modules: an import of one says that DQ lacks it.
const ASY_MODULES: &[&str] = &[
    "CAD",
    "animate",
    "animation",
    "annotate",
    "babel",
    "bezulate",
    "binarytree",
    "bsp",
    "colormap",
    "contour",
    "contour3",
    "drawtree",
    "embed",
    "external",
    "feynman",
    "flowchart",
    "geometry",
    "graph_settings",
    "graph_splinetype",
    "grid3",
    "interpolate",
    "labelpath",
    "labelpath3",
    "lmfit",
    "map",
    "markers",
    "metapost",
    "obj",
    "ode",
    "patterns",
    "rational",
    "rationalSimplex",
    "roundedpath",
    "simplex",
    "slide",
    "slopefield",
    "smoothcontour3",
    "solids",
    "stats",
    "syzygy",
    "texcolors",
    "trembling",
    "tree",
    "tube",
    "x11colors",
];

impl<'s> Checker<'s> {
    /// Whether `name` means nothing in scope, so that an Asymptote form may claim it.
    fn unbound(&self, name: &str) -> bool {
        self.lookup(name).is_empty()
    }

    /// Whether `name` means the library's own global (the prelude's), not a script's.
    fn prelude_name(&self, name: &str) -> bool {
        let scopes = &self.session.scopes;
        scopes.iter().rposition(|s| s.names.contains_key(name)) == Some(0)
    }

    /// `import NAME;` of a module: Asymptote's standard ones are accepted (a note for
    /// `sizeNN`), or named as missing; any other name is unknown.
    pub(super) fn import_module(&mut self, id: &Ident, span: Span, out: &mut Vec<St>) {
        let name = &*id.name;
        if BUILT_IN_MODULES.contains(&name) {
            return;
        }
        if let Some((_, size)) = SIZE_MODULES.iter().find(|(m, _)| *m == name) {
            let value = ex(ExKind::Const(Value::Int(*size)), span);
            if let Some(call) = self.setting_call("size", value, span) {
                out.push(St {
                    kind: StKind::Expr(call),
                    span,
                });
            }
            return;
        }
        let d = if ASY_MODULES.contains(&name) {
            err(
                id.span,
                format!("Asymptote module `{name}` is not available in DQ"),
            )
            .with_note(format!(
                "DQ has the drawing of three, graph3 and graph built in; it accepts `import` of {}",
                BUILT_IN_MODULES
                    .iter()
                    .filter(|m| **m != "dq")
                    .copied()
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        } else {
            err(id.span, format!("unknown module `{name}`"))
                .with_note("drawing is always available; to run a file write `import \"file.dq\";`")
        };
        self.diags.push(d);
    }

    /// The call of the hidden built-in that carries out a settings line at run time.
    fn setting_call(&mut self, name: &str, value: Ex, span: Span) -> Option<Ex> {
        let id = self.session.library.id("__asy_setting")?;
        let name = ex(ExKind::Const(Value::string(name)), span);
        Some(ex(
            ExKind::CallBuiltin {
                id,
                args: vec![name, value],
            },
            span,
        ))
    }

    /// `settings.NAME = value;`, or `prc = value;`, as a statement: Asymptote's settings
    /// lines, when `settings` (`prc`) names nothing in scope. `None` when `e` is not one.
    pub(super) fn settings_line(&mut self, e: &Expr) -> Option<Ex> {
        let ExprKind::Assign {
            op: None,
            target,
            value,
        } = &e.kind
        else {
            return None;
        };
        let (field, qualified) = match &target.kind {
            ExprKind::Field { target: t, field } => match &t.kind {
                ExprKind::Name(s) if &*s.name == "settings" && self.unbound("settings") => {
                    (field, true)
                }
                _ => return None,
            },
            ExprKind::Name(id) if &*id.name == "prc" && self.unbound("prc") => (id, false),
            _ => return None,
        };
        let name = &*field.name;
        // `settings.render` is the `render` the drawing library declares (not a variable of
        // the script's that happens to be called so).
        if name == "render" && !self.unbound("render") && !self.prelude_name("render") {
            self.diags.push(err(
                field.span,
                "`settings.render` sets the drawing library's `render`, but this script declares a `render` of its own",
            ).with_note("rename the script's variable, or assign `render` itself"));
            return Some(ex(ExKind::Const(Value::Void), e.span));
        }
        if name == "render" && self.prelude_name("render") {
            let plain = Expr {
                kind: ExprKind::Assign {
                    op: None,
                    target: Box::new(Expr {
                        kind: ExprKind::Name(field.clone()),
                        span: target.span,
                    }),
                    value: value.clone(),
                },
                span: e.span,
            };
            return Some(self.expr(&plain, None).0);
        }
        let Some((_, ty)) = self
            .session
            .library
            .asy_settings
            .iter()
            .find(|(n, _)| *n == name)
        else {
            let known: Vec<String> = self
                .session
                .library
                .asy_settings
                .iter()
                .map(|(n, _)| format!("settings.{n}"))
                .collect();
            self.diags.push(
                err(
                    field.span,
                    format!("the Asymptote setting `settings.{name}` is not supported by DQ"),
                )
                .with_note(format!("DQ accepts {}, and prc", known.join(", "))),
            );
            return Some(ex(ExKind::Const(Value::Void), e.span));
        };
        let ty = Type::from_name(ty).unwrap_or(Type::Error);
        let (x, xt) = self.expr(value, Some(&ty));
        let x = self.coerce(x, &xt, &ty, value.span, "to this setting");
        let x = self.coerce(x, &ty, &Type::Any, value.span, "to this setting");
        let written = if qualified {
            format!("settings.{name}")
        } else {
            name.to_string()
        };
        self.setting_call(&written, x, e.span)
    }

    /// `write(…, suffix=none)` and `suffix=endl`, when `write` is the library's: the other
    /// arguments, and whether the line ends without a newline. `None` when the call is no
    /// such (then it is checked as any call).
    pub(super) fn write_suffix(
        &mut self,
        callee: &Expr,
        args: &[ast::Arg],
    ) -> Option<(Vec<ast::Arg>, bool)> {
        let ExprKind::Name(id) = &callee.kind else {
            return None;
        };
        if &*id.name != "write" {
            return None;
        }
        let at = args
            .iter()
            .position(|a| a.name.as_ref().is_some_and(|n| &*n.name == "suffix"))?;
        // The library's `write`s only: a script's own `write` may have a `suffix` of its own.
        let builtin_only = self
            .lookup("write")
            .iter()
            .flatten()
            .all(|b| matches!(&b.meaning, Meaning::Builtin { .. }));
        if !builtin_only {
            return None;
        }
        let mut rest = args.to_vec();
        let suffix = rest.remove(at);
        if let Some(again) = rest
            .iter()
            .find(|a| a.name.as_ref().is_some_and(|n| &*n.name == "suffix"))
        {
            let span = again.name.as_ref().map_or(again.value.span, |n| n.span);
            self.diags.push(
                err(span, "`suffix` is given twice")
                    .with_secondary(suffix.value.span, "first here"),
            );
            rest.retain(|a| a.name.as_ref().is_none_or(|n| &*n.name != "suffix"));
        }
        let no_newline = match &suffix.value.kind {
            ExprKind::Name(s) if &*s.name == "endl" => false,
            ExprKind::Name(s) if &*s.name == "none" => true,
            _ => {
                self.diags.push(err(
                    suffix.value.span,
                    "`suffix` takes `none` (no newline) or `endl` (a newline), as in Asymptote",
                ));
                false
            }
        };
        Some((rest, no_newline))
    }
}

/// The argument `suffix=none` leaves for `write`: a `void`, a value no script can pass, which
/// tells `write` to end without a newline.
pub(super) fn no_newline_arg(span: Span) -> (Option<Ident>, ArgVal, Span) {
    (
        None,
        ArgVal::Ready(ex(ExKind::Const(Value::Void), span), Type::Any),
        span,
    )
}
