//! The well-formed program generator: a program built from a stream of decisions, every
//! choice type-correct by construction.

#[derive(Clone, Copy, Debug, PartialEq)]
enum Ty {
    Bool,
    Int,
    Real,
    Dual,
    Quat,
    DualQuat,
}

impl Ty {
    fn name(self) -> &'static str {
        match self {
            Ty::Bool => "bool",
            Ty::Int => "int",
            Ty::Real => "real",
            Ty::Dual => "dual",
            Ty::Quat => "quat",
            Ty::DualQuat => "dualquat",
        }
    }
    const VALUES: [Ty; 6] = [
        Ty::Bool,
        Ty::Int,
        Ty::Real,
        Ty::Dual,
        Ty::Quat,
        Ty::DualQuat,
    ];
    const NUMBERS: [Ty; 5] = [Ty::Int, Ty::Real, Ty::Dual, Ty::Quat, Ty::DualQuat];
    /// The types that widen implicitly to this one (one step).
    fn narrower(self) -> &'static [Ty] {
        match self {
            Ty::Bool | Ty::Int => &[],
            Ty::Real => &[Ty::Int],
            Ty::Dual | Ty::Quat => &[Ty::Real],
            Ty::DualQuat => &[Ty::Dual, Ty::Quat],
        }
    }
}

#[derive(Clone, Debug)]
struct Var {
    name: String,
    ty: Ty,
    array: bool,
}

#[derive(Clone, Debug)]
struct Func {
    name: String,
    /// `None` for a void function.
    ret: Option<Ty>,
    params: Vec<Ty>,
}

/// Builds a program from a stream of decisions; when they run out, every choice is 0, which
/// always leads to a short, finite program.
pub struct Gen<'a> {
    choices: &'a [u32],
    at: usize,
    vars: Vec<Var>,
    funcs: Vec<Func>,
    fresh: usize,
    out: String,
    /// Inside how many loops the statement being made is (for `break` and `continue`).
    loops: u32,
    /// The result type of the function being made, if one is (for early `return`s).
    returning: Option<Option<Ty>>,
}

impl<'a> Gen<'a> {
    pub fn new(choices: &'a [u32]) -> Self {
        Gen {
            choices,
            at: 0,
            vars: Vec::new(),
            funcs: Vec::new(),
            fresh: 0,
            out: String::new(),
            loops: 0,
            returning: None,
        }
    }

    fn pick(&mut self, n: usize) -> usize {
        let c = self.choices.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        c as usize % n.max(1)
    }

    fn fresh(&mut self, prefix: &str) -> String {
        self.fresh += 1;
        format!("{prefix}{}", self.fresh)
    }

    fn real_literal(&mut self) -> String {
        const LITS: [&str; 8] = ["0", "1", "2.5", "0.125", "3", "1e3", "0.5", "100"];
        LITS[self.pick(LITS.len())].to_string()
    }

    fn int_literal(&mut self) -> String {
        const LITS: [&str; 7] = ["0", "1", "2", "3", "7", "10", "1000"];
        LITS[self.pick(LITS.len())].to_string()
    }

    fn var_of(&mut self, ty: Ty, array: bool) -> Option<String> {
        let names: Vec<String> = self
            .vars
            .iter()
            .filter(|v| v.ty == ty && v.array == array)
            .map(|v| v.name.clone())
            .collect();
        if names.is_empty() {
            None
        } else {
            Some(names[self.pick(names.len())].clone())
        }
    }

    /// An expression of type `ty` (possibly of a narrower type that widens to it).
    fn expr(&mut self, ty: Ty, depth: u32) -> String {
        if depth == 0 {
            return self.leaf(ty);
        }
        let d = depth - 1;
        match self.pick(9) {
            0 | 1 => self.leaf(ty),
            2 => {
                let narrower = ty.narrower();
                if narrower.is_empty() {
                    self.leaf(ty)
                } else {
                    let t = narrower[self.pick(narrower.len())];
                    self.expr(t, d)
                }
            }
            3 => {
                // A call of an earlier function returning this type.
                let fs: Vec<Func> = self
                    .funcs
                    .iter()
                    .filter(|f| f.ret == Some(ty))
                    .cloned()
                    .collect();
                if fs.is_empty() {
                    return self.leaf(ty);
                }
                let f = fs[self.pick(fs.len())].clone();
                let args: Vec<String> = f.params.iter().map(|&p| self.expr(p, d)).collect();
                format!("{}({})", f.name, args.join(", "))
            }
            4 => {
                // An element of an array of this type.
                match self.var_of(ty, true) {
                    Some(a) => {
                        let i = self.expr(Ty::Int, d.min(1));
                        format!("{a}[{i}]")
                    }
                    None => self.leaf(ty),
                }
            }
            5 => {
                let c = self.expr(Ty::Bool, d);
                let a = self.exact(ty, d);
                let b = self.exact(ty, d);
                format!("({c} ? {a} : {b})")
            }
            6 => {
                // An assignment as an expression.
                match self.var_of(ty, false) {
                    Some(v) => {
                        let e = self.expr(ty, d);
                        format!("({v} = {e})")
                    }
                    None => self.leaf(ty),
                }
            }
            _ => self.operation(ty, d, false),
        }
    }

    /// An expression of exactly type `ty` (for overloaded built-ins and `?:` branches, where
    /// a narrower argument could be ambiguous).
    fn exact(&mut self, ty: Ty, depth: u32) -> String {
        if depth == 0 {
            return self.leaf(ty);
        }
        match self.pick(3) {
            0 => self.leaf(ty),
            _ => self.operation(ty, depth - 1, true),
        }
    }

    /// An operation giving `ty`; with `exact`, its type is `ty` itself, not a narrower one
    /// (an operator's first operand is then exact too: `2.5 + 0` is a real, not a quat).
    fn operation(&mut self, ty: Ty, d: u32, exact: bool) -> String {
        match ty {
            Ty::Bool => match self.pick(5) {
                0 => {
                    let t = [Ty::Int, Ty::Real][self.pick(2)];
                    let op = ["<", "<=", ">", ">=", "==", "!="][self.pick(6)];
                    format!("({} {op} {})", self.expr(t, d), self.expr(t, d))
                }
                1 => format!("({} && {})", self.expr(ty, d), self.expr(ty, d)),
                2 => format!("({} || {})", self.expr(ty, d), self.expr(ty, d)),
                3 => format!("!{}", self.expr(ty, d)),
                _ => {
                    let t = Ty::NUMBERS[self.pick(5)];
                    format!("({} == {})", self.expr(t, d), self.expr(t, d))
                }
            },
            Ty::Int => {
                let op = ["+", "-", "*", "#", "%"][self.pick(5)];
                if self.pick(6) == 0 {
                    if let Some(a) = self.var_of_any_array() {
                        return format!("{a}.length");
                    }
                }
                if self.pick(6) == 0 {
                    return format!("-({})", self.expr(ty, d));
                }
                if self.pick(8) == 0 {
                    return format!("floor({})", self.exact(Ty::Real, d));
                }
                format!("({} {op} {})", self.expr(ty, d), self.expr(ty, d))
            }
            Ty::Real => match self.pick(6) {
                0 => format!("sin({})", self.exact(ty, d)),
                1 => format!("sqrt({})", self.exact(ty, d)),
                2 => {
                    let t = [Ty::Dual, Ty::Quat][self.pick(2)];
                    format!("abs({})", self.exact(t, d))
                }
                3 => format!("-({})", self.first(ty, d, exact)),
                4 if self.pick(2) == 0 => match self.var_of(Ty::Quat, false) {
                    Some(q) => format!("{q}.{}", ["w", "x", "y", "z"][self.pick(4)]),
                    None => self.real_literal(),
                },
                _ => {
                    let op = ["+", "-", "*", "/"][self.pick(4)];
                    format!("({} {op} {})", self.first(ty, d, exact), self.expr(ty, d))
                }
            },
            Ty::Dual => match self.pick(5) {
                0 => format!(
                    "dual({}, {})",
                    self.expr(Ty::Real, d),
                    self.expr(Ty::Real, d)
                ),
                1 => format!("conj({})", self.exact(ty, d)),
                2 => format!("exp({})", self.exact(ty, d)),
                _ => {
                    let op = ["+", "-", "*"][self.pick(3)];
                    format!("({} {op} {})", self.first(ty, d, exact), self.expr(ty, d))
                }
            },
            Ty::Quat => match self.pick(5) {
                0 => format!(
                    "quat({}, {}, {}, {})",
                    self.expr(Ty::Real, d),
                    self.expr(Ty::Real, d),
                    self.expr(Ty::Real, d),
                    self.expr(Ty::Real, d)
                ),
                1 => format!("conj({})", self.exact(ty, d)),
                2 => format!("exp({})", self.exact(ty, d)),
                _ => {
                    let op = ["+", "-", "*"][self.pick(3)];
                    format!("({} {op} {})", self.first(ty, d, exact), self.expr(ty, d))
                }
            },
            Ty::DualQuat => match self.pick(5) {
                0 => format!(
                    "dualquat({}, {})",
                    self.expr(Ty::Quat, d),
                    self.expr(Ty::Quat, d)
                ),
                1 => format!("dagger({})", self.exact(ty, d)),
                2 => format!("motor({}, {})", self.exact(Ty::Dual, d), self.exact(ty, d)),
                3 if self.pick(3) == 0 => format!("-({})", self.first(ty, d, exact)),
                4 if self.pick(3) == 0 => format!(
                    "point(({}, {}, {}))",
                    self.expr(Ty::Real, d),
                    self.expr(Ty::Real, d),
                    self.expr(Ty::Real, d)
                ),
                _ => {
                    let op = ["+", "-", "*"][self.pick(3)];
                    format!("({} {op} {})", self.first(ty, d, exact), self.expr(ty, d))
                }
            },
        }
    }

    /// The first operand of an operation giving `ty`.
    fn first(&mut self, ty: Ty, d: u32, exact: bool) -> String {
        if exact {
            self.exact(ty, d)
        } else {
            self.expr(ty, d)
        }
    }

    fn var_of_any_array(&mut self) -> Option<String> {
        let names: Vec<String> = self
            .vars
            .iter()
            .filter(|v| v.array)
            .map(|v| v.name.clone())
            .collect();
        if names.is_empty() {
            None
        } else {
            Some(names[self.pick(names.len())].clone())
        }
    }

    fn leaf(&mut self, ty: Ty) -> String {
        if self.pick(2) == 0 {
            if let Some(v) = self.var_of(ty, false) {
                return v;
            }
        }
        match ty {
            Ty::Bool => ["true", "false"][self.pick(2)].to_string(),
            Ty::Int => self.int_literal(),
            Ty::Real => self.real_literal(),
            Ty::Dual => format!("dual({}, {})", self.real_literal(), self.real_literal()),
            Ty::Quat => format!(
                "quat({}, {}, {}, {})",
                self.real_literal(),
                self.real_literal(),
                self.real_literal(),
                self.real_literal()
            ),
            Ty::DualQuat => match self.pick(3) {
                0 => "point((1, 2, 3))".to_string(),
                1 => "line((0, 0, 0), (0, 0, 1))".to_string(),
                _ => format!("dualquat({}, {})", self.leaf(Ty::Quat), self.leaf(Ty::Quat)),
            },
        }
    }

    fn line(&mut self, indent: usize, text: &str) {
        for _ in 0..indent {
            self.out.push_str("  ");
        }
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn statements(&mut self, n: usize, indent: usize, depth: u32) {
        for _ in 0..n {
            self.statement(indent, depth);
        }
    }

    fn block(&mut self, indent: usize, depth: u32) {
        let mark = self.vars.len();
        let n = 1 + self.pick(3);
        self.statements(n, indent + 1, depth.saturating_sub(1));
        self.vars.truncate(mark);
    }

    fn statement(&mut self, indent: usize, depth: u32) {
        let choice = if depth == 0 {
            self.pick(4)
        } else {
            self.pick(19)
        };
        match choice {
            0 | 1 => {
                let ty = Ty::VALUES[self.pick(6)];
                let e = self.expr(ty, 3);
                let name = self.fresh("v");
                self.line(indent, &format!("{} {name} = {e};", ty.name()));
                self.vars.push(Var {
                    name,
                    ty,
                    array: false,
                });
            }
            2 => {
                let ty = Ty::VALUES[self.pick(6)];
                match self.var_of(ty, false) {
                    Some(v) => {
                        let e = self.expr(ty, 3);
                        self.line(indent, &format!("{v} = {e};"));
                    }
                    None => {
                        let e = self.expr(ty, 2);
                        self.line(indent, &format!("write({e});"));
                    }
                }
            }
            3 => {
                let ty = Ty::VALUES[self.pick(6)];
                let e = self.expr(ty, 2);
                self.line(indent, &format!("write({e});"));
            }
            4 => {
                // An array: declared, grown and indexed.
                let ty = Ty::NUMBERS[self.pick(5)];
                let n = self.pick(4);
                let items: Vec<String> = (0..n).map(|_| self.expr(ty, 1)).collect();
                let name = self.fresh("a");
                self.line(
                    indent,
                    &format!("{}[] {name} = {{{}}};", ty.name(), items.join(", ")),
                );
                let e = self.expr(ty, 1);
                self.line(indent, &format!("{name}.push({e});"));
                self.vars.push(Var {
                    name,
                    ty,
                    array: true,
                });
            }
            5 => {
                let c = self.expr(Ty::Bool, 2);
                self.line(indent, &format!("if ({c}) {{"));
                self.block(indent, depth);
                if self.pick(2) == 0 {
                    self.line(indent, "} else {");
                    self.block(indent, depth);
                }
                self.line(indent, "}");
            }
            6 => {
                let i = self.fresh("i");
                let k = 1 + self.pick(5);
                self.line(indent, &format!("for (int {i} = 0; {i} < {k}; ++{i}) {{"));
                self.vars.push(Var {
                    name: i,
                    ty: Ty::Int,
                    array: false,
                });
                self.loops += 1;
                self.block(indent, depth);
                self.loops -= 1;
                self.vars.pop();
                self.line(indent, "}");
            }
            7 => {
                let w = self.fresh("w");
                let k = 1 + self.pick(5);
                self.line(indent, &format!("int {w} = 0;"));
                self.line(indent, &format!("while ({w} < {k}) {{"));
                self.line(indent + 1, &format!("++{w};"));
                self.loops += 1;
                self.block(indent, depth);
                self.loops -= 1;
                self.line(indent, "}");
                self.vars.push(Var {
                    name: w,
                    ty: Ty::Int,
                    array: false,
                });
            }
            8 => {
                let ty = Ty::NUMBERS[self.pick(5)];
                if let Some(a) = self.var_of(ty, true) {
                    let i = self.fresh("k");
                    let e = self.expr(ty, 1);
                    self.line(
                        indent,
                        &format!(
                            "for (int {i} = 0; {i} < {a}.length; ++{i}) {a}[{i}] = {a}[{i}] * {e};"
                        ),
                    );
                } else {
                    self.line(indent, ";");
                }
            }
            10 => {
                // A compound assignment to a number variable, or a field of a quat one.
                let ty = [Ty::Int, Ty::Real][self.pick(2)];
                if let Some(v) = self.var_of(ty, false) {
                    let text = match self.pick(4) {
                        0 => format!("++{v};"),
                        1 => format!("{v}--;"),
                        _ => {
                            let op = ["+=", "-=", "*="][self.pick(3)];
                            format!("{v} {op} {};", self.expr(ty, 1))
                        }
                    };
                    self.line(indent, &text);
                } else if let Some(q) = self.var_of(Ty::Quat, false) {
                    // A field, then the whole value: a compound assignment of a boxed type.
                    let e = self.expr(Ty::Real, 1);
                    self.line(indent, &format!("{q}.x = {e}; {q} += {q};"));
                } else {
                    self.line(indent, ";");
                }
            }
            11 => {
                let d = self.fresh("d");
                let k = 1 + self.pick(4);
                self.line(indent, &format!("int {d} = 0;"));
                self.line(indent, "do {");
                self.line(indent + 1, &format!("++{d};"));
                self.loops += 1;
                self.block(indent, depth);
                self.loops -= 1;
                self.line(indent, &format!("}} while ({d} < {k});"));
            }
            12 => {
                let ty = Ty::NUMBERS[self.pick(5)];
                match self.var_of(ty, true) {
                    Some(a) => {
                        let x = self.fresh("x");
                        self.line(indent, &format!("for ({} {x} : {a}) {{", ty.name()));
                        self.vars.push(Var {
                            name: x,
                            ty,
                            array: false,
                        });
                        self.loops += 1;
                        self.block(indent, depth);
                        self.loops -= 1;
                        self.vars.pop();
                        self.line(indent, "}");
                    }
                    None => {
                        let name = self.fresh("a");
                        let k = self.pick(4);
                        self.line(
                            indent,
                            &format!("{}[] {name} = new {}[{k}];", ty.name(), ty.name()),
                        );
                        self.vars.push(Var {
                            name,
                            ty,
                            array: true,
                        });
                    }
                }
            }
            13 if self.loops > 0 => {
                let c = self.expr(Ty::Bool, 1);
                let jump = match (self.pick(3), self.returning) {
                    // A `return` from inside a loop.
                    (0, Some(Some(ty))) => format!("return {}", self.expr(ty, 1)),
                    (0, Some(None)) => "return".to_string(),
                    (1, _) => "break".to_string(),
                    _ => "continue".to_string(),
                };
                self.line(indent, &format!("if ({c}) {jump};"));
            }
            14 => {
                // Array methods and element updates.
                let ty = [Ty::Int, Ty::Real][self.pick(2)];
                match self.var_of(ty, true) {
                    Some(a) => match self.pick(4) {
                        0 | 3 => {
                            let i = self.expr(Ty::Int, 1);
                            let e = self.expr(ty, 1);
                            self.line(indent, &format!("{a}[{i}] += {e};"));
                        }
                        1 => self.line(indent, &format!("write({a}.pop());")),
                        _ => {
                            let b = self.var_of(ty, true).unwrap_or_else(|| a.clone());
                            self.line(indent, &format!("{a}.append({b});"));
                        }
                    },
                    None => {
                        let x = self.expr(Ty::Real, 1);
                        let y = self.expr(Ty::Real, 1);
                        self.line(indent, &format!("write(({x}, {y}), ({x}, {y}, {x}));"));
                    }
                }
            }
            15 if self.returning.is_some() => {
                let c = self.expr(Ty::Bool, 1);
                let returning = self.returning;
                match returning {
                    Some(Some(ty)) => {
                        let e = self.expr(ty, 2);
                        self.line(indent, &format!("if ({c}) return {e};"));
                    }
                    _ => self.line(indent, &format!("if ({c}) return;")),
                }
            }
            16 => {
                // A call for its effect.
                if self.funcs.is_empty() {
                    self.line(indent, ";");
                } else {
                    let n = self.funcs.len();
                    let k = self.pick(n);
                    let f = self.funcs[k].clone();
                    let args: Vec<String> = f.params.iter().map(|&p| self.expr(p, 1)).collect();
                    self.line(indent, &format!("{}({});", f.name, args.join(", ")));
                }
            }
            17 => {
                // A built-in as a function value.
                let f = ["sin", "cos", "sqrt"][self.pick(3)];
                let e = self.expr(Ty::Real, 1);
                let h = self.fresh("h");
                self.line(indent, &format!("RealFn {h} = {f}; write({h}({e}));"));
            }
            18 => {
                // The screw motion's shape: a product of dual quaternion variables, stored.
                match self.var_of(Ty::DualQuat, false) {
                    Some(v) => {
                        let a = self
                            .var_of(Ty::DualQuat, false)
                            .unwrap_or_else(|| v.clone());
                        let b = self
                            .var_of(Ty::DualQuat, false)
                            .unwrap_or_else(|| v.clone());
                        if self.pick(2) == 0 {
                            self.line(indent, &format!("{v} = {a} * {v} * {b};"));
                        } else {
                            self.line(indent, &format!("{v} = {a} * {b};"));
                        }
                    }
                    None => self.line(indent, ";"),
                }
            }
            _ => {
                let e = self.expr(Ty::Int, 2);
                self.line(indent, &format!("assert({e} == {e});"));
            }
        }
    }

    /// A function over its parameters only, at top level.
    fn function(&mut self) {
        // Mostly a number, sometimes a bool or nothing.
        let ret = match self.pick(7) {
            5 => Some(Ty::Bool),
            6 => None,
            n => Some(Ty::NUMBERS[n]),
        };
        let nparams = self.pick(3);
        let params: Vec<Ty> = (0..nparams).map(|_| Ty::VALUES[self.pick(6)]).collect();
        let name = self.fresh("f");
        let saved = std::mem::take(&mut self.vars);
        let saved_loops = std::mem::replace(&mut self.loops, 0);
        let mut decl = Vec::new();
        for &p in &params {
            let pname = self.fresh("p");
            decl.push(format!("{} {pname}", p.name()));
            self.vars.push(Var {
                name: pname,
                ty: p,
                array: false,
            });
        }
        let ret_name = ret.map_or("void", Ty::name);
        self.line(0, &format!("{ret_name} {name}({}) {{", decl.join(", ")));
        self.returning = Some(ret);
        if !self.vars.is_empty() && self.pick(3) == 0 {
            // A nested function capturing a parameter.
            let k = self.pick(self.vars.len());
            let p = self.vars[k].clone();
            let g = self.fresh("g");
            self.line(
                1,
                &format!("{} {g}() {{ return {}; }}", p.ty.name(), p.name),
            );
            self.line(1, &format!("write({g}(), {});", p.name));
        }
        // A local of an int call of one int argument (`int a = fib(n - 1);`).
        let int_of_int: Vec<Func> = self
            .funcs
            .iter()
            .filter(|f| f.ret == Some(Ty::Int) && f.params == [Ty::Int])
            .cloned()
            .collect();
        if !int_of_int.is_empty() && self.pick(2) == 0 {
            let f = int_of_int[self.pick(int_of_int.len())].clone();
            let arg = self.expr(Ty::Int, 1);
            let v = self.fresh("v");
            self.line(1, &format!("int {v} = {}({arg});", f.name));
            self.vars.push(Var {
                name: v,
                ty: Ty::Int,
                array: false,
            });
        }
        let n = self.pick(4);
        self.statements(n, 1, 2);
        if self.pick(3) == 0 {
            // A loop that may return early.
            let i = self.fresh("i");
            let k = 1 + self.pick(4);
            let c = self.expr(Ty::Bool, 1);
            let value = ret
                .map(|t| format!(" {}", self.expr(t, 1)))
                .unwrap_or_default();
            self.line(
                1,
                &format!("for (int {i} = 0; {i} < {k}; ++{i}) if ({c}) return{value};"),
            );
        }
        match ret {
            Some(ret) => {
                let e = self.expr(ret, 3);
                self.line(1, &format!("return {e};"));
            }
            None if self.pick(2) == 0 => self.line(1, "return;"),
            None => {}
        }
        self.returning = None;
        self.line(0, "}");
        self.vars = saved;
        self.loops = saved_loops;
        self.funcs.push(Func { name, ret, params });
    }

    pub fn program(mut self) -> String {
        self.line(0, "typedef real RealFn(real);");
        let n = 1 + self.pick(12);
        for _ in 0..n {
            if self.pick(4) == 0 {
                self.function();
            } else {
                self.statement(0, 2);
            }
        }
        self.struct_use();
        self.out
    }

    /// A struct at the end (its decisions after all others, so the program before it is the
    /// one the same decisions always made): an instance made, its fields written, updated and
    /// read, one shared through a second variable.
    fn struct_use(&mut self) {
        self.line(0, "struct Cell { real value = 1; int count; Cell next; }");
        let name = self.fresh("c");
        let e = self.expr(Ty::Real, 2);
        self.line(0, &format!("Cell {name} = new Cell;"));
        self.line(0, &format!("{name}.value = {e};"));
        let k = self.int_literal();
        self.line(0, &format!("{name}.count += {k};"));
        let shared = self.fresh("c");
        self.line(0, &format!("Cell {shared} = {name};"));
        self.line(0, &format!("{shared}.next = new Cell;"));
        self.line(
            0,
            &format!("write({name}.value * {name}.count + {name}.next.value);"),
        );
    }
}
