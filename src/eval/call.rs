//! Calls: built-ins, host functions and closures; arguments into their slots, frames, and
//! bodies run for a boxed or a plain result.

use super::*;

impl Machine {
    pub(super) fn call_builtin(&mut self, id: u32, args: &[Value]) -> Result<Value, RtError> {
        let table = crate::stdlib::builtins();
        if let Some(entry) = table.get(id as usize) {
            self.charge_arguments(args)?;
            return (entry.imp)(self, args);
        }
        let native = self
            .natives
            .get(id as usize - table.len())
            .cloned()
            .ok_or_else(|| RtError::new("internal error: unknown built-in"))?;
        native(args).map_err(RtError::new)
    }

    #[inline(always)]
    pub(super) fn enter(&mut self, span: Span) -> Result<(), RtError> {
        self.depth += 1;
        if self.depth > self.limits.max_call_depth {
            self.depth -= 1;
            return Err(RtError::new(format!(
                "recursion too deep: more than {} nested calls",
                self.limits.max_call_depth
            ))
            .at(span));
        }
        self.tick().map_err(|e| e.at(span))
    }

    /// The closure a call expression calls. A named function is a variable: it is read in
    /// place, and the call keeps its own reference in case the body reassigns the variable.
    #[inline(always)]
    pub(super) fn callee(&mut self, callee: &Ex) -> Result<Rc<Closure>, RtError> {
        if let ExKind::Load(p) = &callee.kind {
            if let Some(Value::Function(c)) = self.peek(*p) {
                return Ok(c.clone());
            }
        }
        match self.eval(callee)? {
            Value::Function(c) => Ok(c),
            _ => Err(RtError::new("this function variable holds no function yet").at(callee.span)),
        }
    }

    /// A call of a function value, with argument expressions evaluated in the caller's frame.
    pub(super) fn call_expr(
        &mut self,
        callee: &Ex,
        args: &[Option<Ex>],
        span: Span,
    ) -> Result<Value, RtError> {
        let closure = self.callee(callee)?;
        self.call_with_exprs(&closure, args, span)
    }

    /// A call whose result the checker typed `int`, `real` or `dualquat`: a user function's
    /// result comes back as the plain number, not through a `Value`.
    pub(super) fn call_plain<T: Plain>(
        &mut self,
        callee: &Ex,
        args: &[Option<Ex>],
        span: Span,
    ) -> Result<T, RtError> {
        let closure = self.callee(callee)?;
        let result = match &*closure {
            Closure::User { func, captures } => {
                let new_base = self.push_args(args)?;
                return self.invoke(func, captures, new_base, span, Self::run_body_plain::<T>);
            }
            _ => self.call_with_exprs(&closure, args, span)?,
        };
        T::from_value(result).ok_or_else(|| {
            RtError::new(format!(
                "internal error: a {} call returned another type",
                T::NAME
            ))
            .at(span)
        })
    }

    pub(super) fn call_with_exprs(
        &mut self,
        closure: &Closure,
        args: &[Option<Ex>],
        span: Span,
    ) -> Result<Value, RtError> {
        match closure {
            Closure::User { func, captures } => {
                let new_base = self.push_args(args)?;
                self.invoke(func, captures, new_base, span, Self::run_body)
            }
            Closure::Builtin { id, .. } => {
                let mut vals = Vec::with_capacity(args.len());
                for a in args.iter().flatten() {
                    vals.push(self.eval(a)?);
                }
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
            Closure::Partial { id, bound, .. } => {
                let mut vals = bound.to_vec();
                for a in args.iter().flatten() {
                    vals.push(self.eval(a)?);
                }
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
        }
    }

    /// Evaluates a user function's arguments onto the stack (a missing one, to be defaulted,
    /// as `Void`); returns where they start. On an error the stack is as before.
    #[inline(always)]
    pub(super) fn push_args(&mut self, args: &[Option<Ex>]) -> Result<usize, RtError> {
        let new_base = self.stack.len();
        for a in args {
            if let Err(err) = self.push_arg(a) {
                self.stack.truncate(new_base);
                return Err(err);
            }
        }
        Ok(new_base)
    }

    /// Pushes one argument. An int, the common case, is computed unboxed and written straight
    /// into its slot; anything else goes through [`Machine::push_value`], out of line, so
    /// that the int case stays small.
    #[inline(always)]
    pub(super) fn push_arg(&mut self, a: &Option<Ex>) -> Result<(), RtError> {
        match a {
            Some(
                e @ Ex {
                    kind: ExKind::Unboxed(Unboxed::Int, op, ..),
                    ..
                },
            ) if !op.is_comparison() => {
                let n = self.eval_int_here(e)?;
                self.stack.push_int(n);
                Ok(())
            }
            _ => self.push_value(a),
        }
    }

    #[inline(never)]
    pub(super) fn push_value(&mut self, a: &Option<Ex>) -> Result<(), RtError> {
        let v = match a {
            Some(e) => self.eval_value(e)?,
            None => Value::Void,
        };
        self.stack.push(v);
        Ok(())
    }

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
            Closure::User { func, captures } => {
                let new_base = self.stack.len();
                for a in args {
                    self.stack.push(a.clone());
                }
                self.invoke(func, captures, new_base, span, Self::run_body)
            }
            Closure::Builtin { id, .. } => self.call_builtin(*id, args).map_err(|e| e.at(span)),
            Closure::Partial { id, bound, .. } => {
                let vals: Vec<Value> = bound.iter().chain(args).cloned().collect();
                self.call_builtin(*id, &vals).map_err(|e| e.at(span))
            }
        }
    }

    /// Runs a user function whose arguments are on the stack from `new_base`, its body by
    /// `body` ([`Machine::run_body`], or [`Machine::run_body_plain`] for a plain number).
    #[inline(always)]
    pub(super) fn invoke<R>(
        &mut self,
        func: &Rc<FunctionIr>,
        captures: &Rc<[Cell]>,
        new_base: usize,
        span: Span,
        body: fn(&mut Self, &FunctionIr) -> Result<R, RtError>,
    ) -> Result<R, RtError> {
        if let Err(err) = self.enter(span) {
            self.stack.truncate(new_base);
            return Err(err);
        }
        let frame_end = new_base + func.frame_size.max(func.arity);
        self.stack.extend_to(frame_end);
        let saved_base = std::mem::replace(&mut self.base, new_base);
        // A function that captures nothing reads no captures: it runs with the caller's.
        let saved_captures =
            (!captures.is_empty()).then(|| std::mem::replace(&mut self.captures, captures.clone()));
        let mut result = if self.low_on_stack() {
            self.grow(|m| body(m, func))
        } else {
            body(self, func)
        };
        self.base = saved_base;
        if let Some(c) = saved_captures {
            self.captures = c;
        }
        self.stack.truncate(new_base);
        self.depth -= 1;
        if let Err(err) = &mut result {
            err.trace.push(span);
        }
        result
    }

    /// Fills defaulted parameters and moves captured ones into cells.
    #[inline(always)]
    pub(super) fn prepare_frame(&mut self, func: &FunctionIr) -> Result<(), RtError> {
        for (i, d) in &func.defaults {
            if matches!(self.stack.get(self.base + i), Some(Value::Void)) {
                let v = self.eval(d)?;
                self.stack[self.base + i] = v;
            }
        }
        for &p in &func.boxed_params {
            let slot = self.base + p as usize;
            let v = std::mem::take(&mut self.stack[slot]);
            self.stack[slot] = Value::Cell(Rc::new(RefCell::new(v)));
        }
        Ok(())
    }

    /// A body that is a single `return e;` (then no statement machinery is needed).
    #[inline(always)]
    pub(super) fn single_return(func: &FunctionIr) -> Option<&Ex> {
        match &func.body[..] {
            [St {
                kind: StKind::Return(Some(e)),
                ..
            }] => Some(e),
            _ => None,
        }
    }

    #[inline(always)]
    pub(super) fn run_body(&mut self, func: &FunctionIr) -> Result<Value, RtError> {
        // An int function's result is computed unboxed, wherever it is used.
        if matches!(func.ret, Type::Int) {
            return self.run_body_plain::<i64>(func).map(Value::Int);
        }
        self.prepare_frame(func)?;
        if let Some(e) = Self::single_return(func) {
            return self.eval_value(e);
        }
        match self.exec_block(&func.body)? {
            Flow::Return(v) => Ok(v),
            _ => Ok(Value::Void),
        }
    }

    /// [`Machine::run_body`] for a function the checker typed `int`, `real` or `dualquat`.
    #[inline(always)]
    pub(super) fn run_body_plain<T: Plain>(&mut self, func: &FunctionIr) -> Result<T, RtError> {
        self.prepare_frame(func)?;
        if let Some(e) = Self::single_return(func) {
            return T::eval(self, e);
        }
        let returned = match self.exec_block(&func.body)? {
            Flow::Return(v) => T::from_value(v),
            _ => None,
        };
        returned.ok_or_else(|| {
            RtError::new(format!(
                "internal error: a {} function returned another type",
                T::NAME
            ))
        })
    }
}

/// A result type the evaluator computes unboxed.
pub(super) trait Plain: Sized {
    const NAME: &'static str;
    fn eval(m: &mut Machine, e: &Ex) -> Result<Self, RtError>;
    fn from_value(v: Value) -> Option<Self>;
}

impl Plain for i64 {
    const NAME: &'static str = "int";
    #[inline(always)]
    fn eval(m: &mut Machine, e: &Ex) -> Result<i64, RtError> {
        m.eval_int_here(e)
    }
    fn from_value(v: Value) -> Option<i64> {
        v.as_int()
    }
}

impl Plain for f64 {
    const NAME: &'static str = "real";
    #[inline(always)]
    fn eval(m: &mut Machine, e: &Ex) -> Result<f64, RtError> {
        m.eval_real(e)
    }
    fn from_value(v: Value) -> Option<f64> {
        match v {
            Value::Real(x) => Some(x),
            _ => None,
        }
    }
}

impl Plain for DualQuat {
    const NAME: &'static str = "dualquat";
    #[inline(always)]
    fn eval(m: &mut Machine, e: &Ex) -> Result<DualQuat, RtError> {
        m.eval_dualquat_here(e)
    }
    fn from_value(v: Value) -> Option<DualQuat> {
        match v {
            Value::DualQuat(x) => Some(x),
            _ => None,
        }
    }
}
