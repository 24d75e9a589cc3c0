//! Functions and calls: a function's body compiled once, to a closure returning its result
//! plain when its type is `int`, `real`, `dualquat` or `bool`; arguments pushed onto the
//! value stack, frames entered and left, built-ins called with their argument values.

use super::census::made;
use super::operand::Plain;
use super::{Compiled, Compiler, Repr, ValFn};
use crate::algebra::DualQuat;
use crate::check::ir::{Ex, ExKind, FunctionIr, Place};
use crate::eval::{Cell, Closure, Machine, RtError};
use crate::syntax::ast::Span;
use crate::value::{UserCode, Value};
use std::rc::Rc;

/// A user function, compiled.
pub struct Code {
    pub(in crate::eval) func: Rc<FunctionIr>,
    /// The defaulted parameters with their defaults, run in the callee's frame.
    defaults: Vec<(usize, ValFn)>,
    /// Whether the frame needs preparing on entry (defaults to fill, parameters to box).
    prepare: bool,
    body: Body,
}

/// A function body, by the type of its result.
pub(in crate::eval) enum Body {
    Int(Compiled<i64>),
    Real(Compiled<f64>),
    DualQuat(Compiled<DualQuat>),
    Bool(Compiled<bool>),
    Value(ValFn),
}

impl Body {
    fn run_value(&self, m: &mut Machine) -> Result<Value, RtError> {
        match self {
            Body::Int(f) => f(m).map(Value::Int),
            Body::Real(f) => f(m).map(Value::Real),
            Body::DualQuat(f) => f(m).map(Value::DualQuat),
            Body::Bool(f) => f(m).map(Value::Bool),
            Body::Value(f) => f(m),
        }
    }
}

/// A result type a call returns: a plain one straight from a body of that type.
pub(super) trait Returns: Sized + 'static {
    const NAME: &'static str;
    fn run(body: &Body, m: &mut Machine) -> Result<Self, RtError>;
    fn from_result(v: Value) -> Option<Self>;
}

macro_rules! returns_plain {
    ($t:ty, $variant:ident, $name:literal) => {
        impl Returns for $t {
            const NAME: &'static str = $name;
            #[inline(always)]
            fn run(body: &Body, m: &mut Machine) -> Result<$t, RtError> {
                match body {
                    Body::$variant(f) => f(m),
                    other => {
                        let v = other.run_value(m)?;
                        <$t as Plain>::from_value(&v).ok_or_else(|| {
                            RtError::new(concat!(
                                "internal error: a ",
                                $name,
                                " function returned another type"
                            ))
                        })
                    }
                }
            }
            fn from_result(v: Value) -> Option<$t> {
                <$t as Plain>::from_value(&v)
            }
        }
    };
}
returns_plain!(i64, Int, "int");
returns_plain!(f64, Real, "real");
returns_plain!(DualQuat, DualQuat, "dualquat");
returns_plain!(bool, Bool, "bool");

impl Returns for Value {
    const NAME: &'static str = "value";
    #[inline(always)]
    fn run(body: &Body, m: &mut Machine) -> Result<Value, RtError> {
        body.run_value(m)
    }
    fn from_result(v: Value) -> Option<Value> {
        Some(v)
    }
}

/// Compiles a function: its defaults and its body, for the result type it declares.
pub(super) fn function(func: &Rc<FunctionIr>) -> Rc<UserCode> {
    let ret = Repr::of_type(&func.ret);
    let mut c = Compiler::new(ret);
    let defaults = func
        .defaults
        .iter()
        .map(|(i, d)| (*i, c.value(d)))
        .collect();
    made!("function");
    let body = match ret {
        Repr::Int => Body::Int(c.body(&func.body)),
        Repr::Real => Body::Real(c.body(&func.body)),
        Repr::DualQuat => Body::DualQuat(c.body(&func.body)),
        Repr::Bool => Body::Bool(c.body(&func.body)),
        Repr::Value => Body::Value(c.body(&func.body)),
    };
    let code = Code {
        func: func.clone(),
        prepare: !func.defaults.is_empty() || !func.boxed_params.is_empty(),
        defaults,
        body,
    };
    Rc::new(UserCode::new(func.name.clone(), code))
}

/// An argument of a call: pushed onto the value stack (an int written straight into its
/// slot), or left to its default.
enum Arg {
    Int(Compiled<i64>),
    Value(ValFn),
    Missing,
}

impl Compiler {
    fn argument(&mut self, a: &Option<Ex>) -> Arg {
        match a {
            Some(e) if Repr::of(e) == Repr::Int => Arg::Int(self.int(e)),
            Some(e) => Arg::Value(self.value(e)),
            None => Arg::Missing,
        }
    }

    /// The closure a call calls. A named function is a variable: it is read in place, and
    /// the call keeps its own reference in case the body reassigns the variable.
    fn callee(&mut self, callee: &Ex) -> Compiled<Rc<Closure>> {
        let span = callee.span;
        let no_function =
            move || RtError::new("this function variable holds no function yet").at(span);
        match &callee.kind {
            ExKind::Load(Place::Local(s)) => {
                let s = *s as usize;
                Box::new(move |m| match m.frames.stack.get(m.frames.base + s) {
                    Some(Value::Function(c)) => Ok(c.clone()),
                    _ => Err(no_function()),
                })
            }
            ExKind::Load(Place::Global(s)) => {
                let s = *s as usize;
                Box::new(move |m| match m.globals.get(s) {
                    Some(Value::Function(c)) => Ok(c.clone()),
                    _ => Err(no_function()),
                })
            }
            _ => {
                let f = self.value(callee);
                Box::new(move |m| match f(m)? {
                    Value::Function(c) => Ok(c),
                    _ => Err(no_function()),
                })
            }
        }
    }

    /// A call of one `int` argument, to be run inside another closure (see [`CallOneInt`]).
    pub(super) fn call_one_int(&mut self, e: &Ex) -> Option<CallOneInt> {
        let ExKind::CallValue { callee, args, .. } = &e.kind else {
            return None;
        };
        let [Some(arg)] = args.as_slice() else {
            return None;
        };
        if Repr::of(arg) != Repr::Int {
            return None;
        }
        let callee = self.callee(callee);
        let arg = self.int(arg);
        Some(CallOneInt {
            callee,
            arg,
            span: e.span,
        })
    }

    /// A call of a function value, its result of type `T` (a user function of that type
    /// returns it plain).
    pub(super) fn call<T: Returns>(
        &mut self,
        callee: &Ex,
        args: &[Option<Ex>],
        span: Span,
    ) -> Compiled<T> {
        let callee = self.callee(callee);
        let args: Vec<Arg> = args.iter().map(|a| self.argument(a)).collect();
        // The common call of one int argument, without the loop.
        let args = match <[Arg; 1]>::try_from(args) {
            Ok([Arg::Int(arg)]) => {
                made!("call one int");
                let call = CallOneInt { callee, arg, span };
                return Box::new(move |m| call.run(m));
            }
            Ok([other]) => vec![other],
            Err(args) => args,
        };
        made!("call");
        let present: Vec<bool> = args.iter().map(|a| !matches!(a, Arg::Missing)).collect();
        Box::new(move |m| {
            let closure = callee(m)?;
            let base = push_args(m, &args)?;
            match &*closure {
                Closure::User { code, captures } => invoke(m, code, captures, base, span, T::run),
                _ => call_other::<T>(m, &closure, &present, base, span),
            }
        })
    }

    /// A built-in called directly, with its argument values.
    pub(super) fn call_builtin(&mut self, id: u32, args: &[Ex], span: Span) -> ValFn {
        let mut args: Vec<ValFn> = args.iter().map(|a| self.value(a)).collect();
        // One argument or two, the common calls (`sin(x)`, `sqrt(x)`, `dot(u, v)`), are held
        // in place, without the argument buffer.
        if args.len() <= 2 {
            made!("call builtin of one or two");
            let second = if args.len() == 2 { args.pop() } else { None };
            let first = args.pop();
            return super::guarded(Box::new(move |m| {
                let result = match (&first, &second) {
                    (Some(a), Some(b)) => {
                        let pair = [a(m)?, b(m)?];
                        m.call_builtin(id, &pair)
                    }
                    (Some(a), None) => {
                        let one = a(m)?;
                        m.call_builtin(id, std::slice::from_ref(&one))
                    }
                    _ => m.call_builtin(id, &[]),
                };
                result.map_err(|err| err.at(span))
            }));
        }
        made!("call builtin");
        super::guarded(Box::new(move |m| {
            let mut buf = m.arg_pool.pop().unwrap_or_default();
            for a in &args {
                match a(m) {
                    Ok(v) => buf.push(v),
                    Err(err) => {
                        buf.clear();
                        m.arg_pool.push(buf);
                        return Err(err);
                    }
                }
            }
            let result = m.call_builtin(id, &buf);
            buf.clear();
            m.arg_pool.push(buf);
            result.map_err(|err| err.at(span))
        }))
    }
}

/// A call of one `int` argument (`fib(n - 1)`), its argument written straight into the
/// callee's slot. Its own closure, or inlined into the closure of a statement that uses it
/// (`int a = fib(n - 1);`), which saves a closure call a call.
pub(super) struct CallOneInt {
    callee: Compiled<Rc<Closure>>,
    arg: Compiled<i64>,
    span: Span,
}

impl CallOneInt {
    #[inline(always)]
    pub(super) fn run<T: Returns>(&self, m: &mut Machine) -> Result<T, RtError> {
        let closure = (self.callee)(m)?;
        let n = (self.arg)(m)?;
        let base = m.frames.stack.len();
        m.frames.stack.push_int(n);
        match &*closure {
            Closure::User { code, captures } => invoke(m, code, captures, base, self.span, T::run),
            _ => call_other::<T>(m, &closure, &[true], base, self.span),
        }
    }
}

/// Evaluates a call's arguments onto the stack (a missing one, to be defaulted, as `Void`);
/// returns where they start. On an error the stack is as before.
#[inline(always)]
fn push_args(m: &mut Machine, args: &[Arg]) -> Result<usize, RtError> {
    let base = m.frames.stack.len();
    for a in args {
        let pushed = match a {
            Arg::Int(f) => f(m).map(|n| m.frames.stack.push_int(n)),
            Arg::Value(f) => f(m).map(|v| m.frames.stack.push(v)),
            Arg::Missing => {
                m.frames.stack.push(Value::Void);
                Ok(())
            }
        };
        if let Err(err) = pushed {
            m.frames.stack.truncate(base);
            return Err(err);
        }
    }
    Ok(base)
}

/// A built-in (or a built-in with bound arguments) called through a function value, its
/// arguments already on the stack from `base` (`present` says which were given).
fn call_other<T: Returns>(
    m: &mut Machine,
    closure: &Closure,
    present: &[bool],
    base: usize,
    span: Span,
) -> Result<T, RtError> {
    let mut vals: Vec<Value> = match closure {
        Closure::Partial { bound, .. } => bound.to_vec(),
        _ => Vec::with_capacity(present.len()),
    };
    for (i, given) in present.iter().enumerate() {
        if *given {
            vals.push(std::mem::take(&mut m.frames.stack[base + i]));
        }
    }
    m.frames.stack.truncate(base);
    let result = match closure {
        Closure::Builtin { id, .. } | Closure::Partial { id, .. } => {
            m.call_builtin(*id, &vals).map_err(|e| e.at(span))?
        }
        Closure::User { .. } => {
            return Err(RtError::new(
                "internal error: a user function called as a built-in",
            ))
        }
    };
    T::from_result(result).ok_or_else(|| {
        RtError::new(format!(
            "internal error: a {} call returned another type",
            T::NAME
        ))
        .at(span)
    })
}

/// Runs a user function whose arguments are on the stack from `base`: enters its frame
/// (the depth limit, a step), fills its defaults, runs its body by `run`, leaves the frame.
#[inline(always)]
pub(in crate::eval) fn invoke<R>(
    m: &mut Machine,
    code: &UserCode,
    captures: &Rc<[Cell]>,
    base: usize,
    span: Span,
    run: fn(&Body, &mut Machine) -> Result<R, RtError>,
) -> Result<R, RtError> {
    // Only this compiler makes function code (see `crate::value::function`).
    let Some(code) = code.get::<Code>() else {
        m.frames.stack.truncate(base);
        return Err(RtError::new("internal error: a function of another evaluator").at(span));
    };
    if let Err(err) = m.enter(span) {
        m.frames.stack.truncate(base);
        return Err(err);
    }
    let func = &code.func;
    let frame_end = base + func.frame_size.max(func.arity);
    m.frames.stack.extend_to(frame_end);
    let saved_base = std::mem::replace(&mut m.frames.base, base);
    // A function that captures nothing reads no captures: it runs with the caller's.
    let saved_captures =
        (!captures.is_empty()).then(|| std::mem::replace(&mut m.frames.captures, captures.clone()));
    let mut result = if m.low_on_stack() {
        m.grow(|m| run_body(m, code, run))
    } else {
        run_body(m, code, run)
    };
    m.frames.base = saved_base;
    if let Some(c) = saved_captures {
        m.frames.captures = c;
    }
    m.frames.stack.truncate(base);
    m.frames.depth -= 1;
    if let Err(err) = &mut result {
        err.trace.push(span);
    }
    result
}

#[inline(always)]
fn run_body<R>(
    m: &mut Machine,
    code: &Code,
    run: fn(&Body, &mut Machine) -> Result<R, RtError>,
) -> Result<R, RtError> {
    if code.prepare {
        prepare_frame(m, code)?;
    }
    run(&code.body, m)
}

/// Fills defaulted parameters and moves captured ones into cells.
fn prepare_frame(m: &mut Machine, code: &Code) -> Result<(), RtError> {
    for (i, d) in &code.defaults {
        if matches!(m.frames.stack.get(m.frames.base + i), Some(Value::Void)) {
            let v = d(m)?;
            m.frames.stack[m.frames.base + i] = v;
        }
    }
    for &p in &code.func.boxed_params {
        let slot = m.frames.base + p as usize;
        let v = std::mem::take(&mut m.frames.stack[slot]);
        m.frames.stack[slot] = Value::Cell(Rc::new(std::cell::RefCell::new(v)));
    }
    Ok(())
}

impl Machine {
    /// Calls a function value with argument values (for built-ins such as `diff` and
    /// `surface` that call back into the script).
    pub(crate) fn call_value(
        &mut self,
        f: &Value,
        args: &[Value],
        span: Span,
    ) -> Result<Value, RtError> {
        let Value::Function(closure) = f else {
            return Err(RtError::new("this function variable holds no function yet").at(span));
        };
        match &**closure {
            Closure::User { code, captures } => {
                let base = self.frames.stack.len();
                for a in args {
                    self.frames.stack.push(a.clone());
                }
                invoke(self, code, captures, base, span, Value::run)
            }
            Closure::Builtin { id, .. } => self.call_builtin(*id, args).map_err(|e| e.at(span)),
            Closure::Partial { id, bound, .. } => {
                let vals: Vec<Value> = bound.iter().chain(args).cloned().collect();
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
        }
    }
}
