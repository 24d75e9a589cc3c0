//! The text of `:help`, `:help NAME` and `:vars`.

use super::command::COMMANDS;
use crate::stdlib;
use crate::types::Type;
use crate::Interpreter;
use std::fmt::Write;

/// `:help` with no name.
pub fn overview() -> String {
    let mut out = String::from(
        "DQ computes with dual numbers, quaternions and dual quaternions, and draws the screw\n\
         motions they describe. Type a declaration or a statement and it runs; type an\n\
         expression and its value is shown. Names you declare stay until you redeclare them.\n\n\
         Commands (any unique prefix works, e.g. :q):\n",
    );
    let width = COMMANDS
        .iter()
        .map(|(c, a, _)| c.len() + a.len())
        .max()
        .unwrap_or(0)
        + 3;
    for (c, a, what) in COMMANDS {
        let usage = if a.is_empty() {
            format!(":{c}")
        } else {
            format!(":{c} {a}")
        };
        let _ = writeln!(out, "  {usage:<width$} {what}");
    }
    out.push_str(
        "\nExamples:\n  \
         dual(1,2)*dual(3,4)                     // 3+10ε\n  \
         dual Θ = dual(pi/4, 1);                 // turn π/4, slide 1\n  \
         dualquat M = motor(Θ, line(O, Z));      // the screw about the z axis\n  \
         write(transform_line(M, line(O, X)));\n  \
         :help motor\n\n\
         Keys: Tab completes names, Up/Down walk the history, Ctrl-C drops the input,\n\
         Ctrl-D leaves. An unfinished input (an open bracket, a statement without `;`)\n\
         continues on the next line after `...> `.\n",
    );
    out
}

/// `:help NAME`: every overload of a function with its doc, or a constant's type and doc, or
/// what a variable of the session holds.
pub fn about(interp: &Interpreter, name: &str) -> String {
    let name = name.trim();
    if let Some(cmd) = name.strip_prefix(':') {
        if let Some((c, a, what)) = COMMANDS.iter().find(|(c, _, _)| *c == cmd) {
            let usage = if a.is_empty() {
                format!(":{c}")
            } else {
                format!(":{c} {a}")
            };
            return format!("{usage}\n    {what}\n");
        }
    }
    let mut out = String::new();
    let session = interp.session();
    if Type::NAMES.contains(&name) {
        let _ = writeln!(out, "`{name}` is a built-in type.");
        if let Some(ty) = Type::from_name(name) {
            let methods = session.methods(&ty, None);
            if !methods.is_empty() {
                let _ = writeln!(out, "Its methods:");
            }
            for (sig, doc) in methods.iter().map(|(id, sig)| (sig, method_doc(*id))) {
                let _ = writeln!(out, "{sig}\n    {doc}");
            }
        }
    }
    // Methods by their name (`add`) or with their type (`animation.add`).
    for (id, sig) in session.all_methods() {
        let qualified = sig
            .receiver
            .as_ref()
            .is_some_and(|r| name.strip_prefix(&r.to_string()) == Some(&format!(".{}", sig.name)));
        if *sig.name == *name || qualified {
            let _ = writeln!(out, "{sig}\n    {}", method_doc(id));
        }
    }
    let sigs = session.signatures(name);
    for (sig, id) in session.signatures_with_ids(name) {
        let _ = writeln!(out, "{sig}");
        let doc = id
            .and_then(|id| stdlib::builtins().get(id as usize))
            .map_or("defined in this session", |e| e.doc);
        let _ = writeln!(out, "    {doc}");
    }
    // The talk's library: its names, also before its import binds them.
    for m in stdlib::TalkModule::ALL {
        if m.type_name().0 == name {
            let _ = writeln!(
                out,
                "`{name}` is the talk's library's name for {}, bound by `import \".../{}\"`.",
                m.type_name().1,
                m.file_name()
            );
        }
    }
    for e in stdlib::builtins() {
        if let Some(m) = e.module {
            if &*e.sig.name == name
                && !name.starts_with("__")
                && !sigs.iter().any(|s| **s == *e.sig)
            {
                let _ = writeln!(out, "{}", e.sig);
                let _ = writeln!(
                    out,
                    "    {} (after `import \".../{}\"`)",
                    e.doc,
                    m.file_name()
                );
            }
        }
    }
    let user_var = session.user_globals().iter().any(|(n, _)| &**n == name);
    if user_var {
        if let Some((_, ty)) = session.lookup_global(name) {
            let _ = writeln!(out, "{ty} {name}");
            let value = interp
                .global(name)
                .map_or_else(|| "no value".to_string(), |v| short(&v.to_string()));
            let _ = writeln!(out, "    a variable of this session, now {value}");
        }
    } else if let Some((c, ty)) = stdlib::constants().iter().find(|(c, _)| c.name == name) {
        let _ = writeln!(out, "{ty} {name}");
        let _ = writeln!(out, "    {}", c.doc);
    }
    if out.is_empty() {
        if crate::syntax::keywords().contains(&name) {
            return format!("`{name}` is a keyword of the language.\n");
        }
        out = format!("nothing is called `{name}`");
        if let Some(s) = suggest(interp, name) {
            let _ = write!(out, "; did you mean `{s}`?");
        }
        out.push('\n');
    }
    out
}

/// The doc of a method: the table's, or the host's.
fn method_doc(id: u32) -> &'static str {
    stdlib::builtins()
        .get(id as usize)
        .map_or("a method the host defined", |e| e.doc)
}

/// The closest visible name, if it is close enough to be a likely misspelling.
fn suggest(interp: &Interpreter, name: &str) -> Option<String> {
    let names = interp.session().visible_names();
    let shown = names.iter().map(|n| &**n).filter(|n| !n.starts_with("__"));
    crate::suggest::closest(name, shown).map(str::to_string)
}

/// Long values are cut so a listing stays readable.
pub fn short(s: &str) -> String {
    const MAX: usize = 200;
    match s.char_indices().nth(MAX) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

/// `:vars`: the user's variables with type and value, then their functions.
pub fn vars(interp: &Interpreter) -> String {
    let session = interp.session();
    let mut out = String::new();
    for (name, slot) in &session.user_globals() {
        let ty = session
            .global_types
            .get(*slot as usize)
            .map_or_else(|| "?".to_string(), |t| t.to_string());
        let value = interp
            .global(name)
            .map_or_else(|| "no value".to_string(), |v| short(&v.to_string()));
        let _ = writeln!(out, "{ty} {name} = {value}");
    }
    let mut functions = Vec::new();
    for name in session.visible_names() {
        for sig in session.signatures(&name) {
            if !stdlib::builtins().iter().any(|e| *e.sig == *sig) {
                functions.push(sig.to_string());
            }
        }
    }
    for f in &functions {
        let _ = writeln!(out, "{f}");
    }
    if out.is_empty() {
        out.push_str("no variables or functions yet\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn help_shows_every_overload_with_its_doc() {
        let interp = Interpreter::new();
        let h = about(&interp, "motor");
        assert!(h.contains("dualquat motor(dual Theta, dualquat A)"), "{h}");
        let entry = stdlib::builtins()
            .iter()
            .find(|e| &*e.sig.name == "motor")
            .unwrap();
        assert!(h.contains(entry.doc), "{h}");
    }

    #[test]
    fn help_shows_the_talk_s_library_before_and_after_its_import() {
        let mut interp = Interpreter::new();
        let before = about(&interp, "Dual");
        assert!(
            before.contains("name for dual, bound by `import \".../dual.asy\"`"),
            "{before}"
        );
        assert!(before.contains("dual Dual(real a, real b)\n"), "{before}");
        assert!(
            before.contains("(after `import \".../dual.asy\"`)"),
            "{before}"
        );
        interp.run("<t>", "import \"dual.asy\";").unwrap();
        let after = about(&interp, "Dual");
        assert!(after.contains("dual Dual(real a, real b)\n"), "{after}");
        assert!(!after.contains("(after `import"), "{after}");
        interp.run("<t>", "import \"dualquaternion.asy\";").unwrap();
        let conj = about(&interp, "conj");
        assert!(
            conj.contains("dualquat conj(dualquat Q)\n    Both conjugates"),
            "{conj}"
        );
        assert!(!conj.contains("The quaternion conjugate Q*"), "{conj}");
    }

    #[test]
    fn help_knows_constants_keywords_types_and_misspellings() {
        let interp = Interpreter::new();
        assert!(about(&interp, "pi").starts_with("real pi\n"));
        assert!(about(&interp, "for").contains("keyword"));
        assert!(about(&interp, "dualquat").starts_with("`dualquat` is a built-in type.\n"));
        assert!(about(&interp, "int").starts_with("`int` is a built-in type.\n"));
        assert!(about(&interp, "motr").contains("did you mean `motor`?"));
        assert!(about(&interp, ":vars").starts_with(":vars\n"));
    }

    #[test]
    fn help_lists_the_methods_of_a_type_and_finds_a_method_by_name() {
        let interp = Interpreter::new();
        let ty = about(&interp, "picture");
        assert!(ty.contains("Its methods:\nvoid picture.erase()\n"), "{ty}");
        assert!(ty.contains("bool picture.empty()\n"), "{ty}");
        for name in ["empty", "picture.empty"] {
            let h = about(&interp, name);
            assert!(h.starts_with("bool picture.empty()\n    Whether"), "{h}");
        }
        assert!(about(&interp, "pair.empty").starts_with("nothing is called"));
    }

    #[test]
    fn the_session_s_own_names_are_described() {
        let mut interp = Interpreter::new();
        interp
            .run("<t>", "real twice(real x) { return 2x; } real k = 3;")
            .unwrap();
        assert!(about(&interp, "twice").contains("real twice(real x)\n    defined in this session"));
        assert!(about(&interp, "k").contains("real k\n    a variable of this session, now 3"));
        let v = vars(&interp);
        assert!(v.contains("real k = 3"), "{v}");
        assert!(v.contains("real twice(real x)"), "{v}");
        assert_eq!(vars(&Interpreter::new()), "no variables or functions yet\n");
    }

    #[test]
    fn the_overview_lists_the_commands() {
        let o = overview();
        for (c, _, _) in COMMANDS {
            assert!(o.contains(&format!(":{c}")), "{c}");
        }
    }

    #[test]
    fn long_values_are_cut() {
        assert_eq!(short("abc"), "abc");
        assert_eq!(short(&"é".repeat(300)).chars().count(), 201);
    }
}
