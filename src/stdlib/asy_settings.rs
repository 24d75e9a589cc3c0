//! Asymptote's settings and configuration lines: what DQ honours (`settings.outformat`), and
//! the one line on stderr that says which it ignores, and why.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::Builtin;
use crate::dialect::PictureFormat;
use crate::runtime::{RtError, Runtime};
use crate::value::Value;
use std::rc::Rc;

/// Why DQ has no use for a TeX setting.
const NO_TEX: &str = "DQ typesets labels itself, without TeX";

/// The settings the checker lowers to `__asy_setting`, with the type each takes (see
/// `Checker::asy_setting`): `prc` may also stand alone, as in Asymptote.
pub const SETTINGS: &[(&str, &str)] = &[
    ("outformat", "string"),
    ("tex", "string"),
    ("inlinetex", "bool"),
    ("prc", "bool"),
];

/// A setting's value as the note shows it: a string quoted.
fn shown(v: &Value) -> String {
    match v {
        Value::Str(s) => format!("\"{s}\""),
        v => v.to_string(),
    }
}

/// `settings.NAME = value;` or `prc = value;` (`written` as the script wrote it), and
/// `import sizeNN;` as the setting `size`.
fn setting(m: &mut dyn Runtime, written: &str, value: &Value) {
    let name = written.strip_prefix("settings.").unwrap_or(written);
    let assigned = format!("{written} = {}", shown(value));
    match (name, value) {
        ("outformat", Value::Str(f)) => {
            let format = match PictureFormat::from_extension(f) {
                Some(format) => {
                    m.asy.honoured(name);
                    format
                }
                None => {
                    m.asy_ignored(
                        name,
                        assigned,
                        "DQ writes PNG, SVG or PDF: the picture is PNG",
                    );
                    PictureFormat::Png
                }
            };
            m.asy.outformat = Some(format);
        }
        ("tex" | "inlinetex", _) => m.asy_ignored(name, assigned, NO_TEX),
        ("prc", _) => m.asy_ignored(name, assigned, "DQ draws 3D as flat pictures, not PRC"),
        ("size", size) => m.asy_ignored(
            name,
            format!("import size{}", shown(size)),
            "it sizes TeX's text; a label's size comes from defaultpen(fontsize(…)), in asy too",
        ),
        _ => {}
    }
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![(
        "Asymptote settings",
        vec![
            builtin!(
                "void texpreamble(string s)",
                "Accepted for Asymptote scripts and ignored (named in the run's one note on stderr): DQ typesets labels itself, without TeX.",
                m; |_s: Rc<str>| m.asy_ignored("texpreamble", "texpreamble(…)".to_string(), NO_TEX)
            ),
            builtin!(
                "void __asy_setting(string name, any value)",
                "An Asymptote settings line (the checker's lowering of `settings.X = v;`).",
                m; |name: Rc<str>, value: Value| setting(m, &name, &value)
            ),
        ],
    )]
}
