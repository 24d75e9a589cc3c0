//! The signature of a function: what the checker matches calls against, the REPL shows and
//! the reference lists. Beside [`crate::types`], one layer up: a default argument may be a
//! value.

use crate::types::Type;
use crate::value::Value;
use std::rc::Rc;

/// A parsed signature.
#[derive(Clone, Debug, PartialEq)]
pub struct Signature {
    pub name: Rc<str>,
    pub ret: Type,
    pub params: Vec<ParamSig>,
    /// Takes any number of further arguments of any type (`write`).
    pub variadic: bool,
    /// For a method of a built-in type (`void animation.add(…)`), the type it belongs to: then
    /// `params[0]` is the receiver, named [`RECEIVER`], and `x.name(…)` passes `x` there.
    pub receiver: Option<Type>,
}

/// The name of a method's receiver parameter (one no call can name).
pub const RECEIVER: &str = "#receiver";

#[derive(Clone, Debug, PartialEq)]
pub struct ParamSig {
    pub name: Rc<str>,
    pub ty: Type,
    pub default: DefaultArg,
}

#[derive(Clone, Debug, PartialEq)]
pub enum DefaultArg {
    Required,
    /// A literal value.
    Value(Value),
    /// The current value of a global (`currentpen`), or of an earlier parameter (`nv = nu`).
    Name(Rc<str>),
    /// A user function's default, evaluated by the callee.
    Callee,
}

impl Signature {
    pub fn function_type(&self) -> Type {
        Type::function(
            self.ret.clone(),
            self.params.iter().map(|p| p.ty.clone()).collect(),
        )
    }
}

impl std::fmt::Display for Signature {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.receiver {
            Some(r) => write!(f, "{} {r}.{}(", self.ret, self.name)?,
            None => write!(f, "{} {}(", self.ret, self.name)?,
        }
        let skip = usize::from(self.receiver.is_some());
        for (i, p) in self.params.iter().enumerate().skip(skip) {
            if i > skip {
                f.write_str(", ")?;
            }
            match &p.ty {
                // As declared: `triple f(pair)`.
                Type::Function(ft) => {
                    write!(f, "{} {}(", ft.ret, p.name)?;
                    for (i, t) in ft.params.iter().enumerate() {
                        if i > 0 {
                            f.write_str(", ")?;
                        }
                        write!(f, "{t}")?;
                    }
                    f.write_str(")")?;
                }
                t => write!(f, "{t} {}", p.name)?,
            }
            match &p.default {
                DefaultArg::Required => {}
                DefaultArg::Value(v) => write!(f, " = {}", DisplayLiteral(v))?,
                DefaultArg::Name(n) => write!(f, " = {n}")?,
                DefaultArg::Callee => f.write_str(" = …")?,
            }
        }
        if self.variadic {
            f.write_str(if self.params.len() == skip {
                "..."
            } else {
                ", ..."
            })?;
        }
        f.write_str(")")
    }
}

struct DisplayLiteral<'a>(&'a Value);
impl std::fmt::Display for DisplayLiteral<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.0 {
            Value::Str(s) => write!(f, "\"{s}\""),
            Value::Real(x) if *x == f64::NEG_INFINITY => f.write_str("-infinity"),
            v => write!(f, "{v}"),
        }
    }
}
