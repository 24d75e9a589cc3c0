//! graph3's axes as Asymptote draws them: `xaxis3(pic, L, axis, xmin, xmax, p, ticks,
//! arrow, above)` and the others, the placements (`YZZero`, `YZEquals(y, z)`, …), the
//! ticks (drawn by `axes_ticks.rs` once the scale is known) and where an axis label goes.

use super::axes_ticks::{AxisLabel3, AxisTicks3};
use super::graph::TicksSpec;
use super::label::{LabelAlign, LabelSpec, Position};
use super::pathtime::Measured;
use super::Item3;
use super::{ArrowSpec, Axis, Join, Path3, Pen, Picture};
use crate::algebra::Vec3;
use std::fmt;
use std::rc::Rc;

/// Where an axis runs: the values of the two other coordinates, in x, y, z order (for the
/// x axis y and z; for the y axis x and z; for the z axis x and y), as graph3's
/// `YZEquals(y, z)` and the others give them; the `…Zero` forms are both zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisPlacement {
    pub name: &'static str,
    pub values: (f64, f64),
}

impl fmt::Display for AxisPlacement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.name.ends_with("Zero") {
            return f.write_str(self.name);
        }
        let (mut a, mut b) = (String::new(), String::new());
        let _ = crate::algebra::format::write_real(&mut a, self.values.0);
        let _ = crate::algebra::format::write_real(&mut b, self.values.1);
        write!(f, "{}({a}, {b})", self.name)
    }
}

/// graph3's `ticks3`: `NoTicks3` (None), or `InTicks`/`OutTicks`/`InOutTicks`/`Ticks3(sign)`
/// with their arguments; the spec's sign is graph3's (-1 in, 1 out, 0 both).
#[derive(Clone, Debug, PartialEq)]
pub struct Ticks3(pub Option<Rc<TicksSpec>>);

impl fmt::Display for Ticks3 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match &self.0 {
            None => "NoTicks3",
            Some(t) if t.sign < 0 => "InTicks",
            Some(t) if t.sign > 0 => "OutTicks",
            Some(_) => "InOutTicks",
        })
    }
}

/// An axis as `xaxis3` and the others are asked for it.
pub struct AxisSpec<'a> {
    pub axis: Axis,
    pub label: &'a LabelSpec,
    pub placement: AxisPlacement,
    pub range: (f64, f64),
    pub pen: &'a Pen,
    pub arrow: ArrowSpec,
    pub ticks: &'a Ticks3,
}

impl Axis {
    fn unit(self) -> Vec3 {
        match self {
            Axis::X => Vec3::X,
            Axis::Y => Vec3::Y,
            Axis::Z => Vec3::Z,
        }
    }
    /// The two other axes in x, y, z order.
    fn others(self) -> (Vec3, Vec3) {
        match self {
            Axis::X => (Vec3::Y, Vec3::Z),
            Axis::Y => (Vec3::X, Vec3::Z),
            Axis::Z => (Vec3::X, Vec3::Y),
        }
    }
}

/// graph3's default label direction for an axis seen along `normal` (camera − target):
/// away from the axis along the other axis that looks more across it.
pub fn default_label_dir(axis: Axis, normal: Vec3) -> Vec3 {
    // graph3 passes (Y, Z, X) for x, (X, Z, Y) for y, (X, Y, Z) for z.
    let (first, second) = match axis {
        Axis::X => (Vec3::Y, Vec3::Z),
        Axis::Y => (Vec3::X, Vec3::Z),
        Axis::Z => (Vec3::X, Vec3::Y),
    };
    let u = normal.cross(axis.unit());
    if u.dot(first).abs() > u.dot(second).abs() {
        -first
    } else {
        -second
    }
}

impl Picture {
    /// The projection's normal (camera − target), which graph3's default directions use.
    fn normal(&self) -> Vec3 {
        let p = &self.projection;
        (p.camera - p.target).try_unit().unwrap_or(Vec3::Z)
    }
    /// graph3's `xaxis3` and the others: the axis from min to max where the placement puts
    /// it, with its label at the label's position (default the end), aligned as given or
    /// away from the axis ([`default_label_dir`] for the current projection).
    pub fn axis3_placed(&mut self, spec: &AxisSpec) {
        let dir = spec.axis.unit();
        let (o1, o2) = spec.axis.others();
        let base = o1 * spec.placement.values.0 + o2 * spec.placement.values.1;
        let a = base + dir * spec.range.0;
        let b = base + dir * spec.range.1;
        let path = Path3::from_nodes(vec![a, b], Join::Straight);
        self.draw_path3(&path, spec.pen, spec.arrow);
        let tick_dir = default_label_dir(spec.axis, self.normal());
        let label_at = if spec.label.text.is_empty() {
            None
        } else {
            let m = Measured::new3(&path);
            let t = spec
                .label
                .position
                .unwrap_or(Position::relative(1.0))
                .time_on(&m);
            m.point(t)
        };
        let pen = spec.label.pen_or(spec.pen);
        if let Some(ticks) = &spec.ticks.0 {
            // With the default alignment the label goes past the tick labels, which are
            // placed with the ticks once the scale is known.
            let label = match (label_at, spec.label.align) {
                (Some(at), None) if pen.visible() => {
                    self.note_unsupported_tex(&spec.label.text);
                    Some(AxisLabel3 {
                        text: spec.label.text.clone(),
                        at,
                        pen: self.resolved(&pen),
                    })
                }
                _ => None,
            };
            let moved = label.is_some();
            self.items3.push(Item3::Axis(Box::new(AxisTicks3 {
                axis: spec.axis,
                base,
                range: spec.range,
                dir: tick_dir,
                spec: ticks.clone(),
                pen: self.resolved(spec.pen),
                label,
            })));
            if moved {
                return;
            }
        }
        let Some(at) = label_at else { return };
        let align = match spec.label.align {
            Some(a) => LabelAlign::Page(a),
            None => LabelAlign::Toward(tick_dir),
        };
        self.label3_aligned(&spec.label.text, at, align, &pen);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_go_down_or_aside_for_the_default_view() {
        // Seen from (5, 4, 2) the x and y labels go below their axes, the z label along -y
        // (graph3's defaultdir worked by hand: n × X = (0, 2, -4), n × Y = (-2, 0, 5),
        // n × Z = (4, -5, 0)).
        let n = Vec3::new(5.0, 4.0, 2.0);
        assert_eq!(default_label_dir(Axis::X, n), -Vec3::Z);
        assert_eq!(default_label_dir(Axis::Y, n), -Vec3::Z);
        assert_eq!(default_label_dir(Axis::Z, n), -Vec3::Y);
        // Looking down z, the x label goes along -y.
        assert_eq!(default_label_dir(Axis::X, Vec3::Z), -Vec3::Y);
    }
}
