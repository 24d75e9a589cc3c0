//! Arrow heads: Asymptote's arrowbars (plain_arrows.asy, three_arrows.asy) as values and
//! as functions of the head's size, angle and position.

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::draw::checked;
use super::{Builtin, Constant};
use crate::render::{bounds, Arrow, ArrowSpec, Position};
use crate::runtime::{RtError, Runtime};
use crate::value::Value;

/// Which heads an arrowbar draws and how they look.
#[derive(Clone, Copy)]
struct Bar {
    name: &'static str,
    kind: Arrow,
    arc: bool,
}

/// The arrowbars, 2-D and 3-D alike (DQ draws a 3-D path's heads as cones whichever is
/// given, a 2-D path's as flat heads).
const BARS: [Bar; 20] = {
    const fn bar(name: &'static str, kind: Arrow, arc: bool) -> Bar {
        Bar { name, kind, arc }
    }
    [
        bar("Arrow", Arrow::End, false),
        bar("EndArrow", Arrow::End, false),
        bar("BeginArrow", Arrow::Begin, false),
        bar("MidArrow", Arrow::Mid, false),
        bar("Arrows", Arrow::Both, false),
        bar("ArcArrow", Arrow::End, true),
        bar("EndArcArrow", Arrow::End, true),
        bar("BeginArcArrow", Arrow::Begin, true),
        bar("MidArcArrow", Arrow::Mid, true),
        bar("ArcArrows", Arrow::Both, true),
        bar("Arrow3", Arrow::End, false),
        bar("EndArrow3", Arrow::End, false),
        bar("BeginArrow3", Arrow::Begin, false),
        bar("MidArrow3", Arrow::Mid, false),
        bar("Arrows3", Arrow::Both, false),
        bar("ArcArrow3", Arrow::End, true),
        bar("EndArcArrow3", Arrow::End, true),
        bar("BeginArcArrow3", Arrow::Begin, true),
        bar("MidArcArrow3", Arrow::Mid, true),
        bar("ArcArrows3", Arrow::Both, true),
    ]
};

impl Bar {
    fn value(&self) -> Value {
        Value::Arrow(ArrowSpec {
            arc: self.arc,
            ..ArrowSpec::new(self.kind, 0.0)
        })
    }
    fn default_angle(&self) -> f64 {
        ArrowSpec {
            arc: self.arc,
            ..ArrowSpec::NONE
        }
        .head_angle()
    }
    fn doc(&self) -> &'static str {
        match (self.kind, self.arc) {
            (Arrow::End, false) => "A head at the end of the path (a cone in 3-D).",
            (Arrow::Begin, false) => "A head at the start, pointing back.",
            (Arrow::Mid, false) => "A head centred on the middle of the path's arc length.",
            (Arrow::Both, false) => "Heads at both ends.",
            (Arrow::End, true) => {
                "A smaller, wider head at the end (half the size, twice the angle)."
            }
            (Arrow::Begin, true) => "A smaller, wider head at the start, pointing back.",
            (Arrow::Mid, true) => "A smaller, wider head centred on the middle of the path.",
            (Arrow::Both, true) => "Smaller, wider heads at both ends.",
            (Arrow::None, _) => "No arrow head.",
        }
    }
    /// The arrowbar with a size (0: the pen's default), a half-angle in degrees and, for a
    /// head at one end, a position along the path.
    fn with(&self, size: f64, angle: f64, position: Option<Position>) -> Result<Value, RtError> {
        let name = self.name;
        let size = if size == 0.0 {
            0.0
        } else {
            checked(name, bounds::pen_size("an arrow head", size))?
        };
        if !(angle > 0.0 && angle < 90.0) {
            return Err(RtError::new(format!(
                "{name}: an angle of {} degrees: a head's half-angle must be above 0 and below 90",
                Value::Real(angle)
            )));
        }
        if let Some(p) = position.filter(|p| !p.t.is_finite()) {
            return Err(RtError::new(format!(
                "{name}: the position {p} is not a finite number"
            )));
        }
        // The defaults as the plain value has them, so that `Arrow() == Arrow`.
        let default_at = Position::relative(if self.kind == Arrow::Begin { 0.0 } else { 1.0 });
        Ok(Value::Arrow(ArrowSpec {
            kind: self.kind,
            size,
            angle: if angle == self.default_angle() {
                0.0
            } else {
                angle
            },
            position: position.filter(|&p| p != default_at),
            arc: self.arc,
        }))
    }
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Arrow heads", table())]
}

/// `Arrow(size, angle, position)` and the others; `BARS[i]` is the arrowbar of the name.
fn table() -> Vec<Builtin> {
    vec![
        builtin!("arrowbar Arrow(real size = 0, real angle = 15, position position = EndPoint)", "A head with its tip at position along the path (Relative(0.5) is the middle), size bp long (0: 15 line widths), of half-angle angle degrees; a cone on a 3-D path.", |s: f64, a: f64, p: Position| BARS[0].with(s, a, Some(p))),
        builtin!("arrowbar EndArrow(real size = 0, real angle = 15, position position = EndPoint)", "A head with its tip at position along the path (Relative(0.5) is the middle), size bp long (0: 15 line widths), of half-angle angle degrees; a cone on a 3-D path.", |s: f64, a: f64, p: Position| BARS[1].with(s, a, Some(p))),
        builtin!("arrowbar BeginArrow(real size = 0, real angle = 15, position position = BeginPoint)", "A head pointing back with its tip at position (the start), size bp long (0: 15 line widths), of half-angle angle degrees.", |s: f64, a: f64, p: Position| BARS[2].with(s, a, Some(p))),
        builtin!("arrowbar MidArrow(real size = 0, real angle = 15)", "A head centred on the middle of the path's arc length, size bp long (0: 15 line widths), of half-angle angle degrees.", |s: f64, a: f64| BARS[3].with(s, a, None)),
        builtin!("arrowbar Arrows(real size = 0, real angle = 15)", "Heads at both ends, size bp long (0: 15 line widths; at most a third of the path), of half-angle angle degrees.", |s: f64, a: f64| BARS[4].with(s, a, None)),
        builtin!("arrowbar ArcArrow(real size = 0, real angle = 30, position position = EndPoint)", "A small wide head with its tip at position along the path, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64, p: Position| BARS[5].with(s, a, Some(p))),
        builtin!("arrowbar EndArcArrow(real size = 0, real angle = 30, position position = EndPoint)", "A small wide head with its tip at position along the path, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64, p: Position| BARS[6].with(s, a, Some(p))),
        builtin!("arrowbar BeginArcArrow(real size = 0, real angle = 30, position position = BeginPoint)", "A small wide head pointing back with its tip at position (the start), size bp long (0: 7.5 line widths).", |s: f64, a: f64, p: Position| BARS[7].with(s, a, Some(p))),
        builtin!("arrowbar MidArcArrow(real size = 0, real angle = 30)", "A small wide head centred on the middle of the path, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64| BARS[8].with(s, a, None)),
        builtin!("arrowbar ArcArrows(real size = 0, real angle = 30)", "Small wide heads at both ends, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64| BARS[9].with(s, a, None)),
        builtin!("arrowbar Arrow3(real size = 0, real angle = 15, position position = EndPoint)", "A head with its tip at position along the path (Relative(0.5) is the middle), size bp long (0: 15 line widths), of half-angle angle degrees; a cone on a 3-D path.", |s: f64, a: f64, p: Position| BARS[10].with(s, a, Some(p))),
        builtin!("arrowbar EndArrow3(real size = 0, real angle = 15, position position = EndPoint)", "A head with its tip at position along the path (Relative(0.5) is the middle), size bp long (0: 15 line widths), of half-angle angle degrees; a cone on a 3-D path.", |s: f64, a: f64, p: Position| BARS[11].with(s, a, Some(p))),
        builtin!("arrowbar BeginArrow3(real size = 0, real angle = 15, position position = BeginPoint)", "A head pointing back with its tip at position (the start), size bp long (0: 15 line widths), of half-angle angle degrees.", |s: f64, a: f64, p: Position| BARS[12].with(s, a, Some(p))),
        builtin!("arrowbar MidArrow3(real size = 0, real angle = 15)", "A head centred on the middle of the path's arc length, size bp long (0: 15 line widths), of half-angle angle degrees.", |s: f64, a: f64| BARS[13].with(s, a, None)),
        builtin!("arrowbar Arrows3(real size = 0, real angle = 15)", "Heads at both ends, size bp long (0: 15 line widths; at most a third of the path), of half-angle angle degrees.", |s: f64, a: f64| BARS[14].with(s, a, None)),
        builtin!("arrowbar ArcArrow3(real size = 0, real angle = 30, position position = EndPoint)", "A small wide head with its tip at position along the path, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64, p: Position| BARS[15].with(s, a, Some(p))),
        builtin!("arrowbar EndArcArrow3(real size = 0, real angle = 30, position position = EndPoint)", "A small wide head with its tip at position along the path, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64, p: Position| BARS[16].with(s, a, Some(p))),
        builtin!("arrowbar BeginArcArrow3(real size = 0, real angle = 30, position position = BeginPoint)", "A small wide head pointing back with its tip at position (the start), size bp long (0: 7.5 line widths).", |s: f64, a: f64, p: Position| BARS[17].with(s, a, Some(p))),
        builtin!("arrowbar MidArcArrow3(real size = 0, real angle = 30)", "A small wide head centred on the middle of the path, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64| BARS[18].with(s, a, None)),
        builtin!("arrowbar ArcArrows3(real size = 0, real angle = 30)", "Small wide heads at both ends, size bp long (0: 7.5 line widths), of half-angle angle degrees.", |s: f64, a: f64| BARS[19].with(s, a, None)),
    ]
}

pub fn constants() -> Vec<Constant> {
    let mut out = vec![Constant {
        name: "None",
        ty: "arrowbar",
        doc: "No arrow head.",
        value: Value::Arrow(ArrowSpec::NONE),
    }];
    out.extend(BARS.iter().map(|bar| Constant {
        name: bar.name,
        ty: "arrowbar",
        doc: bar.doc(),
        value: bar.value(),
    }));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_function_makes_the_arrowbar_of_its_name() {
        let table = table();
        assert_eq!(table.len(), BARS.len());
        for (f, bar) in table.iter().zip(BARS) {
            assert!(
                f.sig.starts_with(&format!("arrowbar {}(", bar.name)),
                "{} is not {}",
                f.sig,
                bar.name
            );
            // With its defaults it is the plain value.
            let Value::Arrow(plain) = bar.value() else {
                unreachable!()
            };
            let with = bar
                .with(
                    0.0,
                    bar.default_angle(),
                    Some(Position::relative(if bar.kind == Arrow::Begin {
                        0.0
                    } else {
                        1.0
                    })),
                )
                .unwrap();
            assert_eq!(with, Value::Arrow(plain), "{}", bar.name);
        }
    }

    #[test]
    fn bad_sizes_and_angles_are_refused() {
        let arrow = BARS[0];
        for (size, angle) in [
            (-1.0, 15.0),
            (f64::NAN, 15.0),
            (1e9, 15.0),
            (5.0, 0.0),
            (5.0, 90.0),
        ] {
            assert!(arrow.with(size, angle, None).is_err(), "{size} {angle}");
        }
        let far = Position::relative(f64::INFINITY);
        assert!(arrow.with(5.0, 15.0, Some(far)).is_err());
    }
}
