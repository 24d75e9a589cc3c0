//! The standard library: one table of built-ins, each with its signature (as DQ source), a
//! one-line doc and its implementation. The checker, the evaluator, the REPL's `:help` and
//! completion, and the reference in `docs/` all read this table.

mod algebra;
mod animate;
mod arrays;
mod arrows;
pub mod asy_settings;
mod convert;
mod core;
mod draw;
mod formatting;
mod geometry;
mod graph;
mod kinematics;
mod matrices;
mod palette;
mod planar;
mod strings;
mod talk;
mod three;

pub use talk::{dual_parameter, quat_to_point, TalkModule};

pub use crate::runtime::{Builtin, BuiltinFn, Constant, Entry, Library};
pub use crate::signature::{DefaultArg, ParamSig, Signature, RECEIVER};
use crate::types::Type;
use crate::value::Value;
use std::rc::Rc;

/// The whole library, made once: the interpreter hands it to the checker and the machine.
pub fn library() -> &'static Library {
    // Values hold `Rc`s, so the table is per thread; it is built once and lives for the
    // thread's lifetime.
    thread_local! {
        static LIBRARY: &'static Library = Box::leak(Box::new(Library {
            entries: build_builtins(),
            constants: build_constants(),
            asy_settings: asy_settings::SETTINGS,
        }));
    }
    LIBRARY.with(|l| *l)
}

/// The built-ins of the table, in id order.
pub fn builtins() -> &'static [Entry] {
    &library().entries
}

/// The library's sections, in the order of the reference.
fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    let mut out = core::sections();
    out.extend(arrays::sections());
    out.extend(matrices::sections());
    out.extend(formatting::sections());
    out.extend(algebra::sections());
    out.extend(draw::sections());
    out.extend(geometry::sections());
    out.extend(planar::sections());
    out.extend(graph::sections());
    out.extend(arrows::sections());
    out.extend(three::sections());
    out.extend(kinematics::sections());
    out.extend(palette::sections());
    out.extend(strings::sections());
    out.extend(asy_settings::sections());
    out.extend(animate::sections());
    // LIBRARY-SECTIONS
    // The talk's library last: bound only by its import.
    out.extend(talk::sections());
    out.retain(|(_, t)| !t.is_empty());
    out
}

fn build_builtins() -> Vec<Entry> {
    let mut out = Vec::new();
    for (section, table) in sections() {
        for b in table {
            let sig = parse_signature(b.sig)
                .unwrap_or_else(|e| panic!("bad built-in signature {:?}: {e}", b.sig));
            out.push(Entry {
                section,
                sig: Rc::new(sig),
                doc: b.doc,
                imp: b.imp,
                module: TalkModule::of_section(section),
            });
        }
    }
    out
}

/// The id of a built-in by its exact name (for the library's internal helpers).
pub fn builtin_id(name: &str) -> Option<u32> {
    library().id(name)
}

/// The library reference in Markdown, generated from the table (docs/library.md).
pub fn reference_markdown() -> String {
    use std::fmt::Write;
    let mut out = String::from(
        "# The DQ library\n\nGenerated from the interpreter's table of built-ins (`cargo test` checks it is current;\n`UPDATE_DOCS=1 cargo test --lib reference` rewrites it). In the REPL, `:help NAME` shows the same.\n",
    );
    let mut section = "";
    for e in builtins() {
        if e.sig.name.starts_with("__") {
            continue;
        }
        if e.section != section {
            section = e.section;
            let _ = write!(out, "\n## {section}\n\n");
            if let Some(m) = e.module {
                let _ = write!(
                    out,
                    "Bound only by `import \".../{}\" as NAME;` (see asymptote.md); `dual`, `quat`, `dualquat` stand for the library's `Dual`, `Quaternion`, `DualQuaternion`.\n\n",
                    m.file_name()
                );
            }
            out.push_str("| signature | |\n|---|---|\n");
        }
        let _ = writeln!(out, "| `{}` | {} |", e.sig, e.doc.replace('|', "\\|"));
    }
    out.push_str("\n## Constants\n\n| name | type | |\n|---|---|---|\n");
    for (c, ty) in constants() {
        let _ = writeln!(out, "| `{}` | `{ty}` | {} |", c.name, c.doc);
    }
    out
}

/// The prelude's constants, with their types parsed.
pub fn constants() -> &'static [(Constant, Type)] {
    &library().constants
}

fn build_constants() -> Vec<(Constant, Type)> {
    {
        let mut all = core::constants();
        all.extend(draw::constants());
        all.extend(geometry::constants());
        all.extend(arrows::constants());
        all.extend(three::constants());
        all.extend(graph::constants());
        all.extend(animate::constants());
        // LIBRARY-CONSTANTS
        all.into_iter()
            .map(|c| {
                let ty = parse_type(&mut Tokens::new(c.ty))
                    .unwrap_or_else(|e| panic!("bad constant type {:?}: {e}", c.ty));
                (c, ty)
            })
            .collect()
    }
}

/// A minimal tokenizer for signature text (a controlled, internal format). It runs over every
/// signature of the table at start-up, so it scans bytes and keeps the token `peek` found.
struct Tokens<'a> {
    rest: &'a str,
    peeked: Option<Option<&'a str>>,
}

/// Whether `c` continues a name (or starts one).
fn is_name_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The length of the name at the start of `s`: ASCII by bytes, anything else by chars.
fn name_len(s: &str) -> usize {
    let bytes = s.as_bytes();
    let mut i = 0;
    while let Some(&b) = bytes.get(i) {
        if b.is_ascii_alphanumeric() || b == b'_' {
            i += 1;
        } else if b.is_ascii() {
            break;
        } else {
            match s[i..].chars().next() {
                Some(c) if is_name_char(c) => i += c.len_utf8(),
                _ => break,
            }
        }
    }
    i
}

/// The length of the number at the start of `s`: digits, a point, an exponent with its sign.
fn number_len(s: &str) -> usize {
    let bytes = s.as_bytes();
    let mut prev = b' ';
    bytes
        .iter()
        .enumerate()
        .find(|&(i, &c)| {
            let ok = c.is_ascii_digit()
                || c == b'.'
                || c == b'e'
                || c == b'E'
                || (i == 0 && c == b'-')
                || ((c == b'-' || c == b'+') && (prev == b'e' || prev == b'E'));
            prev = c;
            !ok
        })
        .map_or(s.len(), |(i, _)| i)
}

impl<'a> Tokens<'a> {
    fn new(s: &'a str) -> Self {
        Tokens {
            rest: s,
            peeked: None,
        }
    }
    fn next(&mut self) -> Option<&'a str> {
        match self.peeked.take() {
            Some(tok) => tok,
            None => self.scan(),
        }
    }
    fn peek(&mut self) -> Option<&'a str> {
        if self.peeked.is_none() {
            self.peeked = Some(self.scan());
        }
        self.peeked.flatten()
    }
    fn scan(&mut self) -> Option<&'a str> {
        self.rest = self.rest.trim_start();
        let s = self.rest;
        let first = s.chars().next()?;
        // graph's defaults `-infinity` and `operator --` are one token each.
        let whole = ["-infinity", "operator --", "operator .."]
            .into_iter()
            .find(|w| s.starts_with(w));
        let len = if let Some(w) = whole {
            w.len()
        } else if first == '"' {
            s[1..].find('"').map_or(s.len(), |i| i + 2)
        } else if first.is_ascii_digit()
            || first == '-'
            || (first == '.' && s[1..].starts_with(|c: char| c.is_ascii_digit()))
        {
            number_len(s)
        } else if is_name_char(first) {
            name_len(s)
        } else if s.starts_with("[]") {
            2
        } else if s.starts_with("...") {
            3
        } else {
            first.len_utf8()
        };
        let (tok, rest) = s.split_at(len);
        self.rest = rest;
        Some(tok)
    }
    fn expect(&mut self, t: &str) -> Result<(), String> {
        match self.next() {
            Some(x) if x == t => Ok(()),
            other => Err(format!("expected {t:?}, found {other:?}")),
        }
    }
}

fn parse_type(t: &mut Tokens) -> Result<Type, String> {
    let name = t.next().ok_or("expected a type")?;
    let mut ty = if name == "any" {
        Type::Any
    } else if name == "T" {
        Type::Var
    } else {
        Type::from_name(name).ok_or_else(|| format!("unknown type {name}"))?
    };
    // `T[]`, and the function type `R(P, Q)` as `Type`'s display writes it (a built-in that
    // returns a `ScrewMotion` shows as `dualquat(dualquat) name(…)`).
    loop {
        match t.peek() {
            Some("[]") => {
                t.next();
                ty = Type::array(ty);
            }
            Some("(") => {
                t.next();
                let mut params = Vec::new();
                if t.peek() == Some(")") {
                    t.next();
                } else {
                    loop {
                        params.push(parse_type(t)?);
                        match t.next() {
                            Some(",") => {}
                            Some(")") => break,
                            other => return Err(format!("expected , or ), found {other:?}")),
                        }
                    }
                }
                ty = Type::function(ty, params);
            }
            _ => return Ok(ty),
        }
    }
}

/// Parses `ret name(T a, T b = default, R f(T), ...)`, or a method `ret type.name(…)`.
pub fn parse_signature(s: &str) -> Result<Signature, String> {
    let mut t = Tokens::new(s);
    let ret = parse_type(&mut t)?;
    let mut name: Rc<str> = t.next().ok_or("expected a name")?.into();
    let mut params = Vec::new();
    let mut receiver = None;
    if t.peek() == Some(".") {
        t.next();
        let ty = Type::from_name(&name).ok_or_else(|| format!("unknown type {name}"))?;
        name = t.next().ok_or("expected a method name")?.into();
        params.push(ParamSig {
            name: RECEIVER.into(),
            ty: ty.clone(),
            default: DefaultArg::Required,
        });
        receiver = Some(ty);
    }
    t.expect("(")?;
    let mut variadic = false;
    if t.peek() == Some(")") {
        t.next();
    } else {
        loop {
            if t.peek() == Some("...") {
                t.next();
                variadic = true;
                t.expect(")")?;
                break;
            }
            let mut ty = parse_type(&mut t)?;
            let pname: Rc<str> = t.next().ok_or("expected a parameter name")?.into();
            if t.peek() == Some("(") {
                t.next();
                let mut ps = Vec::new();
                if t.peek() == Some(")") {
                    t.next();
                } else {
                    loop {
                        ps.push(parse_type(&mut t)?);
                        match t.next() {
                            Some(",") => {}
                            Some(")") => break,
                            other => return Err(format!("expected , or ), found {other:?}")),
                        }
                    }
                }
                ty = Type::function(ty, ps);
            }
            let default = if t.peek() == Some("=") {
                t.next();
                parse_default(t.next().ok_or("expected a default")?)?
            } else {
                DefaultArg::Required
            };
            params.push(ParamSig {
                name: pname,
                ty,
                default,
            });
            match t.next() {
                Some(",") => {}
                Some(")") => break,
                other => return Err(format!("expected , or ), found {other:?}")),
            }
        }
    }
    if let Some(extra) = t.next() {
        return Err(format!("unexpected {extra:?}"));
    }
    Ok(Signature {
        name,
        ret,
        params,
        variadic,
        receiver,
    })
}

fn parse_default(tok: &str) -> Result<DefaultArg, String> {
    if let Some(s) = tok.strip_prefix('"') {
        return Ok(DefaultArg::Value(Value::string(s.trim_end_matches('"'))));
    }
    if tok == "true" || tok == "false" {
        return Ok(DefaultArg::Value(Value::Bool(tok == "true")));
    }
    if tok == "-infinity" {
        return Ok(DefaultArg::Value(Value::Real(f64::NEG_INFINITY)));
    }
    if tok.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '.') {
        if let Ok(n) = tok.parse::<i64>() {
            return Ok(DefaultArg::Value(Value::Int(n)));
        }
        return tok
            .parse::<f64>()
            .map(|x| DefaultArg::Value(Value::Real(x)))
            .map_err(|e| e.to_string());
    }
    Ok(DefaultArg::Name(tok.into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_in_docs_is_current() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/library.md");
        let fresh = reference_markdown();
        if std::env::var_os("UPDATE_DOCS").is_some() {
            std::fs::write(path, &fresh).expect("write docs/library.md");
        }
        let committed = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            committed == fresh,
            "docs/library.md is stale: run `UPDATE_DOCS=1 cargo test --lib reference`"
        );
    }

    #[test]
    fn every_builtin_signature_parses() {
        // Each signature of the table parses and reads back the same from its display (what
        // `:help`, the errors and the reference show).
        let mut bad = Vec::new();
        let mut count = 0;
        for (_, table) in sections() {
            for b in table {
                count += 1;
                match parse_signature(b.sig) {
                    Err(e) => bad.push(format!("{}: {e}", b.sig)),
                    Ok(sig) => match parse_signature(&sig.to_string()) {
                        Ok(again) if again == sig => {}
                        other => bad.push(format!("{} reads back as {other:?}", b.sig)),
                    },
                }
            }
        }
        assert!(bad.is_empty(), "{}", bad.join("\n"));
        assert_eq!(count, builtins().len());
        assert!(!constants().is_empty());
    }

    /// An argument of type `ty` for a call, declaring what it needs in `program`.
    fn argument_of(ty: &Type, n: usize, program: &mut String) -> String {
        match ty {
            Type::Any => "1".to_string(),
            Type::Cycle => "cycle".to_string(),
            Type::Function(f) => {
                let params: Vec<String> = f
                    .params
                    .iter()
                    .enumerate()
                    .map(|(i, t)| format!("{t} p{i}"))
                    .collect();
                let body = match f.ret {
                    Type::Void => String::new(),
                    ref r => format!("{r} r; return r;"),
                };
                program.push_str(&format!(
                    "{} h{n}({}) {{ {body} }}\n",
                    f.ret,
                    params.join(", ")
                ));
                format!("h{n}")
            }
            t => {
                program.push_str(&format!("{t} a{n};\n"));
                format!("a{n}")
            }
        }
    }

    #[test]
    fn every_builtin_is_callable_with_its_arity() {
        calls_of_every_builtin(None);
    }

    #[test]
    fn every_builtin_of_the_talk_s_library_is_callable_once_imported() {
        for m in TalkModule::ALL {
            calls_of_every_builtin(Some(m));
        }
    }

    /// A call of each built-in of the prelude (or of a file of the talk's library, after its
    /// import) with arguments of its parameter types (the required ones, then all), whose
    /// value has its return type, checks.
    fn calls_of_every_builtin(module: Option<TalkModule>) {
        let mut program = match module {
            Some(m) => format!("import \"struct/{}\" as lib;\n", m.file_name()),
            None => String::new(),
        };
        let mut n = 0;
        let entries = builtins()
            .iter()
            .filter(|e| !e.sig.name.starts_with("__") && e.module == module);
        for entry in entries {
            // A generic built-in called as it is for `T` = int.
            let concrete = Signature {
                ret: entry.sig.ret.substitute_var(&Type::Int),
                params: entry
                    .sig
                    .params
                    .iter()
                    .map(|p| ParamSig {
                        ty: p.ty.substitute_var(&Type::Int),
                        ..p.clone()
                    })
                    .collect(),
                ..(*entry.sig).clone()
            };
            let sig = &concrete;
            let args: Vec<String> = sig
                .params
                .iter()
                .map(|p| {
                    n += 1;
                    argument_of(&p.ty, n, &mut program)
                })
                .collect();
            // The shortest prefix holding every required parameter (graph's `xequals(pic, L,
            // x, …)` has one after defaulted ones, as in Asymptote).
            let required = sig
                .params
                .iter()
                .rposition(|p| p.default == DefaultArg::Required)
                .map_or(0, |i| i + 1);
            let mut arities = vec![required, args.len()];
            // A function-typed result is declared through a typedef.
            let ret = match &sig.ret {
                Type::Function(f) => {
                    n += 1;
                    let params: Vec<String> = f.params.iter().map(|t| t.to_string()).collect();
                    program.push_str(&format!("typedef {} F{n}({});\n", f.ret, params.join(", ")));
                    format!("F{n}")
                }
                t => t.to_string(),
            };
            arities.dedup();
            if sig.variadic {
                arities.push(args.len() + 2);
            }
            for arity in arities {
                let mut given: Vec<String> = args.iter().take(arity).cloned().collect();
                given.resize(arity, "1".to_string());
                let call = match sig.receiver {
                    // A method: called on its first argument.
                    Some(_) => format!("{}.{}({})", given[0], sig.name, given[1..].join(", ")),
                    None => format!("{}({})", sig.name, given.join(", ")),
                };
                n += 1;
                match sig.ret {
                    Type::Void => program.push_str(&format!("{call};\n")),
                    _ => program.push_str(&format!("{ret} r{n} = {call};\n")),
                }
            }
        }
        let mut dq = crate::Interpreter::new();
        if let Err(d) = dq.check("calls.dq", &program) {
            panic!("{}\n{program}", dq.render(&d, false));
        }
    }

    #[test]
    fn signatures_round_trip_through_display() {
        let s = parse_signature("bool approx_equal(real x, real y, real tol = 1e-10)").unwrap();
        assert_eq!(
            s.to_string(),
            "bool approx_equal(real x, real y, real tol = 1e-10)"
        );
        let s = parse_signature(
            "surface surface(triple f(pair), pair a, pair b, int nu = 20, int nv = nu)",
        )
        .unwrap();
        assert_eq!(
            s.params[0].ty,
            Type::function(Type::Triple, vec![Type::Pair])
        );
        assert_eq!(s.params[4].default, DefaultArg::Name("nu".into()));
        let s = parse_signature("void write(...)").unwrap();
        assert!(s.variadic);
        assert_eq!(s.to_string(), "void write(...)");
    }
}
