//! Kinematics helpers that no drawing package has in one call: the coordinate frame a motion
//! carries (`frame(Q)`, drawn as three arrows, red/green/blue for x/y/z as pytransform3d
//! draws them), the screw axis of a motion with its pitch (`drawscrew`), and a path carried
//! by a motion (`draw(Q, g)`).

use super::convert::{FromValue, IntoResult};
use super::core::builtin;
use super::draw::{checked, draw_path3, reserve};
use super::Builtin;
use crate::algebra::screw::screw_params;
use crate::algebra::{geometry as g, DualQuat, Vec2, Vec3};
use crate::render::label::LabelAlign;
use crate::render::{bounds, named_color, ArrowSpec, LabelSpec, Path3, Pen, Rgb, Transform3};
use crate::runtime::{RtError, Runtime};
use crate::value::Value;
use std::rc::Rc;

/// The colours of a frame's x, y and z arrows (asy's red, heavygreen and blue: pytransform3d's
/// r, g, b).
fn axis_colors() -> [Rgb; 3] {
    let named = |n: &str, fallback: Rgb| named_color(n).unwrap_or(fallback);
    [
        named(
            "red",
            Rgb {
                r: 1.0,
                g: 0.0,
                b: 0.0,
            },
        ),
        named(
            "heavygreen",
            Rgb {
                r: 0.0,
                g: 0.5,
                b: 0.0,
            },
        ),
        named(
            "blue",
            Rgb {
                r: 0.0,
                g: 0.0,
                b: 1.0,
            },
        ),
    ]
}

/// The rigid map of a motion as a `transform3`: [R t] of the 4×4 matrix of Q (which divides
/// by |q|², so a non-unit Q moves points as `transform(Q, p)` does).
fn frame_of(q: DualQuat) -> Result<Transform3, RtError> {
    if !q.is_finite() {
        return Err(RtError::new(format!(
            "frame: the dual quaternion {q} is not finite"
        )));
    }
    if q.q.norm() == 0.0 {
        return Err(RtError::new(format!(
            "frame: {q} has zero real part, so it is no motion (a motion is a unit dual quaternion)"
        )));
    }
    let m = g::to_matrix4(q);
    let t = Transform3 {
        linear: [
            [m[0][0], m[0][1], m[0][2]],
            [m[1][0], m[1][1], m[1][2]],
            [m[2][0], m[2][1], m[2][2]],
        ],
        shift: Vec3::new(m[0][3], m[1][3], m[2][3]),
    };
    checked("frame", bounds::point3(t.shift))?;
    Ok(t)
}

fn size_of(name: &str, what: &str, s: f64) -> Result<f64, RtError> {
    if s.is_finite() && s > 0.0 && s <= bounds::MAX_COORD {
        Ok(s)
    } else {
        Err(RtError::new(format!(
            "{name}: {what} {} is not a positive finite number",
            bounds::show(s)
        )))
    }
}

/// `draw(frame(Q), size)`: the images under t of O–size·X, O–size·Y and O–size·Z as arrows
/// in red, green and blue (the pen's width and line type, not its colour), and the label at
/// the origin: where its alignment says, or on the side away from the three arrows.
fn draw_frame(
    m: &mut dyn Runtime,
    t: &Transform3,
    size: f64,
    label: &LabelSpec,
    p: &Pen,
) -> Result<(), RtError> {
    let size = size_of("draw", "the frame's size", size)?;
    let o = t.apply(Vec3::ZERO);
    let units = [Vec3::X, Vec3::Y, Vec3::Z];
    for (axis, color) in units.iter().zip(axis_colors()) {
        let end = t.apply(*axis * size);
        let arrow = Path3::from_nodes(vec![o, end], crate::render::Join::Straight);
        draw_path3(m, &arrow, &p.combine(&Pen::color(color)), ArrowSpec::end())?;
    }
    if !label.text.is_empty() {
        let away = -(units
            .iter()
            .map(|&u| t.apply_linear(u))
            .fold(Vec3::ZERO, |a, b| a + b));
        let align = match label.align {
            Some(a) => LabelAlign::Page(a),
            None if away.norm() > 0.0 => LabelAlign::Toward(away / away.norm()),
            None => LabelAlign::Page(Vec2::new(-1.0, -1.0)),
        };
        let pen = label.pen_or(p);
        checked("draw", bounds::point3(o).and(bounds::pen(&pen)))?;
        reserve::<u8>(m, label.text.len())?;
        m.sync_picture();
        m.picture.label3_aligned(&label.text, o, align, &pen);
    }
    Ok(())
}

/// A number for a label: three significant digits, no trailing zeros.
pub(super) fn short(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&x.abs()) {
        return format!("{x:.2e}");
    }
    let digits = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// The pitch of a motion as its label says it: θ°/θ (a length a radian) for a turn, ∞ for a
/// pure translation; `None` for the identity.
fn pitch_text(theta: f64, slide: f64) -> Option<String> {
    if theta > 0.0 {
        Some(format!("$h = {}$", short(slide / theta)))
    } else if slide != 0.0 {
        Some("$h = \\infty$".into())
    } else {
        None
    }
}

/// `drawscrew(M, length, near, p)`: the segment of M's screw axis of the given length centred
/// at the axis point nearest `near`, an arrow along the axis direction (the turn is
/// right-handed about it), and the pitch at its tip.
fn draw_screw(
    m: &mut dyn Runtime,
    q: DualQuat,
    length: f64,
    near: Vec3,
    p: &Pen,
) -> Result<(), RtError> {
    let length = size_of("drawscrew", "the length", length)?;
    checked("drawscrew", bounds::point3(near))?;
    let (angle, axis) = screw_params(q).map_err(|e| RtError::new(e.to_string()))?;
    let dir = g::line_dir(axis);
    let through = g::line_point(axis).map_err(|e| RtError::new(e.to_string()))?;
    let centre = through + dir * (near - through).dot(dir);
    let (a, b) = (centre - dir * (length / 2.0), centre + dir * (length / 2.0));
    let segment = Path3::from_nodes(vec![a, b], crate::render::Join::Straight);
    draw_path3(m, &segment, p, ArrowSpec::end())?;
    let text = pitch_text(angle.a, angle.b).unwrap_or_else(|| "identity".into());
    checked("drawscrew", bounds::point3(b))?;
    m.sync_picture();
    m.picture
        .label3_aligned(&text, b, LabelAlign::Toward(dir), p);
    Ok(())
}

/// `draw(Q, g)`: the path moved by Q, through its Bézier points (exact for a rigid map).
fn draw_carried(
    m: &mut dyn Runtime,
    q: DualQuat,
    path: &Path3,
    p: &Pen,
    arrow: ArrowSpec,
) -> Result<(), RtError> {
    checked("draw", bounds::path3(path))?;
    let t = frame_of(q).map_err(|e| RtError::new(e.message.replacen("frame", "draw", 1)))?;
    draw_path3(m, &t.apply_path(path), p, arrow)
}

pub fn sections() -> Vec<(&'static str, Vec<Builtin>)> {
    vec![("Kinematics drawing", table())]
}

fn table() -> Vec<Builtin> {
    vec![
        builtin!("transform3 frame(dualquat Q)", "The rigid map of the motion Q as a transform3 (the pose of the frame Q carries): frame(Q) * p = transform(Q, p).", |q: DualQuat| {
            frame_of(q).map(|t| Value::Transform3(Rc::new(t)))
        }),
        builtin!("void draw(transform3 t, real size = 1, Label L = \"\", pen p = currentpen)", "Draw the coordinate frame t carries: arrows from t*O to t*(size X), t*(size Y), t*(size Z) in red, green and blue (p gives their width), and L at the origin (by default on the side away from the arrows).", m; |t: Transform3, size: f64, l: LabelSpec, p: Pen| draw_frame(m, &t, size, &l, &p)),
        builtin!("void drawscrew(dualquat M, real length = 2, triple near = O, pen p = currentpen)", "Draw the screw axis of the motion M: a segment of the given length centred at the axis point nearest `near`, an arrow along the axis (M turns right-handed about it), and the pitch h = θ°/θ at its tip (∞ for a translation).", m; |q: DualQuat, l: f64, near: Vec3, p: Pen| draw_screw(m, q, l, near, &p)),
        builtin!("void draw(dualquat Q, path3 g, pen p = currentpen, arrowbar arrow = None)", "Draw the path g carried by the motion Q (frame(Q) * g).", m; |q: DualQuat, path: Path3, p: Pen, a: ArrowSpec| draw_carried(m, q, &path, &p, a)),
    ]
}

#[cfg(test)]
mod tests {
    use super::{pitch_text, short};

    #[test]
    fn pitch_labels_have_three_significant_digits() {
        assert_eq!(short(1.0 / std::f64::consts::FRAC_PI_2), "0.637");
        assert_eq!(short(2.0), "2");
        assert_eq!(short(-12.345), "-12.3");
        assert_eq!(short(1234.6), "1235");
        assert_eq!(short(-0.0004), "-4.00e-4");
        assert_eq!(short(-0.00001), "-1.00e-5");
        assert_eq!(pitch_text(0.0, 0.0), None);
        assert_eq!(pitch_text(0.0, 2.0).as_deref(), Some("$h = \\infty$"));
        assert_eq!(pitch_text(2.0, -1.0).as_deref(), Some("$h = -0.5$"));
    }
}
