//! Asymptote's 2-D shapes (plain_constants.asy, plain_arcs.asy, plain_markers.asy): the unit
//! circle of four Bézier arcs, circles and ellipses as it scaled and moved, arcs as subpaths
//! of it, boxes and regular polygons. Each follows the Asymptote source it names, so that
//! node positions and control points agree with asy's `write(path)`.

use super::path::{Cubic2, Join, Path2};
use crate::algebra::Vec2;

/// `unitcircle = E..N..W..S..cycle`, its controls solved once (as Asymptote's restricted
/// constant is) and kept explicit, so that the path is the same Bézier curve wherever used.
pub fn unit_circle() -> Path2 {
    let solved = Path2::from_nodes(
        vec![
            Vec2::new(1.0, 0.0),
            Vec2::new(0.0, 1.0),
            Vec2::new(-1.0, 0.0),
            Vec2::new(0.0, -1.0),
        ],
        Join::Smooth,
    )
    .close(Join::Smooth);
    Path2::from_cubics(&solved.to_cubics(), true)
}

/// Every point of a path (nodes and controls) mapped by `f`, its joins kept.
pub fn map_points(g: &Path2, f: impl Fn(Vec2) -> Vec2) -> Path2 {
    Path2 {
        nodes: g.nodes.iter().map(|&p| f(p)).collect(),
        joins: g.joins.clone(),
        cyclic: g.cyclic,
        controls: g
            .controls
            .iter()
            .map(|c| c.map(|[a, b]| [f(a), f(b)]))
            .collect(),
    }
}

/// `ellipse(c, a, b) = shift(c)*scale(a,b)*unitcircle`; `circle(c, r)` is `ellipse(c, r, r)`.
pub fn ellipse(c: Vec2, a: f64, b: f64) -> Path2 {
    map_points(&unit_circle(), |p| Vec2::new(c.x + a * p.x, c.y + b * p.y))
}

/// `box(a, b) = a--(b.x,a.y)--b--(a.x,b.y)--cycle`.
pub fn box_path(a: Vec2, b: Vec2) -> Path2 {
    Path2::from_nodes(
        vec![a, Vec2::new(b.x, a.y), b, Vec2::new(a.x, b.y)],
        Join::Straight,
    )
    .close(Join::Straight)
}

/// `polygon(n)`: the regular n-gon inscribed in the unit circle with a flat bottom side,
/// node i at angle 2π(i + ½)/n − π/2 (plain_markers.asy).
pub fn polygon(n: usize) -> Path2 {
    let nodes = (0..n)
        .map(|i| {
            let a =
                std::f64::consts::TAU * (i as f64 + 0.5) / n as f64 - 0.5 * std::f64::consts::PI;
            Vec2::new(a.cos(), a.sin())
        })
        .collect();
    Path2::from_nodes(nodes, Join::Straight).close(Join::Straight)
}

/// `arc(c, r, angle1, angle2, direction)` in degrees (`ccw`: counterclockwise); plain_arcs.asy's
/// 4-argument `arc` is counterclockwise when angle2 >= angle1, else clockwise.
pub fn arc(c: Vec2, r: f64, angle1: f64, angle2: f64, ccw: bool) -> Path2 {
    arc_toward(c, r, degrees_dir(angle1), degrees_dir(angle2), ccw)
}

/// plain_arcs.asy's `arc(c, z1, z2, direction)` with r = |z1 − c| and the directions of
/// z1 − c and z2 − c: the subpath of `unitcircle` between the times at which the rays toward
/// them cross it (so an arc lies on the same Bézier curve as `circle(c, r)`), scaled by r
/// and moved to c.
pub fn arc_toward(c: Vec2, r: f64, u1: Vec2, u2: Vec2, ccw: bool) -> Path2 {
    let unit = unit_circle();
    let cubics = unit.to_cubics();
    let n = cubics.len() as f64;
    let mut t1 = ray_time(&cubics, u1);
    let mut t2 = ray_time(&cubics, u2);
    if ccw {
        if t1 >= t2 {
            t1 -= n;
        }
    } else if t2 >= t1 {
        t2 -= n;
    }
    let sub = cyclic_subpath(&cubics, t1, t2);
    map_points(&Path2::from_cubics(&sub, false), |p| c + p * r)
}

/// Asymptote's `dir(angle)`: the unit vector at `angle` degrees.
fn degrees_dir(angle: f64) -> Vec2 {
    let a = angle.to_radians();
    Vec2::new(a.cos(), a.sin())
}

/// The first time (in [0, 4)) at which the unit circle's cubics cross the ray from the origin
/// toward `z`: in the quarter the ray's angle falls in, the time found by bisection on the
/// side of the ray the curve's point lies (the angle of a quarter arc grows with its time).
fn ray_time(cubics: &[Cubic2], z: Vec2) -> f64 {
    let angle = z.y.atan2(z.x).rem_euclid(std::f64::consts::TAU);
    let quarter = ((angle / std::f64::consts::FRAC_PI_2).floor() as usize).min(cubics.len() - 1);
    let c = &cubics[quarter];
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if z.cross(bezier(c, mid)) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    // A ray through a node: the node's own time, not the end of the quarter before it.
    if t >= 1.0 - 1e-15 {
        ((quarter + 1) % cubics.len()) as f64
    } else {
        quarter as f64 + t
    }
}

pub(crate) fn bezier(c: &Cubic2, t: f64) -> Vec2 {
    let s = 1.0 - t;
    c[0] * (s * s * s) + c[1] * (3.0 * s * s * t) + c[2] * (3.0 * s * t * t) + c[3] * (t * t * t)
}

/// The part of a cubic between parameters `a <= b` (de Casteljau, twice).
fn split(c: &Cubic2, a: f64, b: f64) -> Cubic2 {
    let left = |c: &Cubic2, t: f64| -> Cubic2 {
        let ab = c[0] + (c[1] - c[0]) * t;
        let bc = c[1] + (c[2] - c[1]) * t;
        let cd = c[2] + (c[3] - c[2]) * t;
        let abc = ab + (bc - ab) * t;
        let bcd = bc + (cd - bc) * t;
        [c[0], ab, abc, abc + (bcd - abc) * t]
    };
    let right = |c: &Cubic2, t: f64| -> Cubic2 {
        let ab = c[0] + (c[1] - c[0]) * t;
        let bc = c[1] + (c[2] - c[1]) * t;
        let cd = c[2] + (c[3] - c[2]) * t;
        let abc = ab + (bc - ab) * t;
        let bcd = bc + (cd - bc) * t;
        [abc + (bcd - abc) * t, bcd, cd, c[3]]
    };
    let head = left(c, b);
    if b <= 0.0 {
        return [c[0]; 4];
    }
    right(&head, (a / b).clamp(0.0, 1.0))
}

/// `subpath(g, t1, t2)` of a cyclic path of `cubics` (times taken modulo its length), as
/// Asymptote's: from t1 to t2 along the path, reversed when t2 < t1.
fn cyclic_subpath(cubics: &[Cubic2], t1: f64, t2: f64) -> Vec<Cubic2> {
    if t2 < t1 {
        let mut fwd = cyclic_subpath(cubics, t2, t1);
        fwd.reverse();
        return fwd.into_iter().map(|[a, b, c, d]| [d, c, b, a]).collect();
    }
    let n = cubics.len() as i64;
    let seg = |k: i64| &cubics[k.rem_euclid(n) as usize];
    let (k1, k2) = (t1.floor() as i64, t2.floor() as i64);
    let (f1, f2) = (t1 - k1 as f64, t2 - k2 as f64);
    if k1 == k2 {
        return vec![split(seg(k1), f1, f2)];
    }
    let mut out = vec![split(seg(k1), f1, 1.0)];
    for k in k1 + 1..k2 {
        out.push(*seg(k));
    }
    if f2 > 0.0 {
        out.push(split(seg(k2), 0.0, f2));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec2, b: Vec2) -> bool {
        (a - b).norm() < 1e-12
    }

    /// asy 2.85's `write(unitcircle)`: nodes E, N, W, S and the controls 0.552284749830793
    /// (= 4(√2 − 1)/3) along the tangents.
    #[test]
    fn unit_circle_is_asymptotes() {
        let k = 0.552284749830793;
        let c = unit_circle().to_cubics();
        assert_eq!(c.len(), 4);
        let expect = [
            [(1.0, 0.0), (1.0, k), (k, 1.0), (0.0, 1.0)],
            [(0.0, 1.0), (-k, 1.0), (-1.0, k), (-1.0, 0.0)],
            [(-1.0, 0.0), (-1.0, -k), (-k, -1.0), (0.0, -1.0)],
            [(0.0, -1.0), (k, -1.0), (1.0, -k), (1.0, 0.0)],
        ];
        for (got, want) in c.iter().zip(expect) {
            for (g, w) in got.iter().zip(want) {
                assert!(close(*g, Vec2::new(w.0, w.1)), "{g:?} vs {w:?}");
            }
        }
        assert!((k - 4.0 * (2f64.sqrt() - 1.0) / 3.0).abs() < 1e-15);
    }

    /// asy's `write(arc((0,0),2,30,-45))`: clockwise, from the unit circle's point on the ray
    /// at 30° (not 2·dir(30): the Bézier circle is not a true circle) to the node S·… at -45°.
    #[test]
    fn clockwise_arc_is_asymptotes() {
        let g = arc(Vec2::ZERO, 2.0, 30.0, -45.0, false);
        let c = g.to_cubics();
        assert_eq!(c.len(), 2);
        let want = [
            [
                (1.73233926126872, 1.00016653882125),
                (1.90256895123417, 0.705955538343079),
                (2.0, 0.364355889547265),
                (2.0, 0.0),
            ],
            [
                (2.0, 0.0),
                (2.0, -0.552284749830793),
                (1.7761423749154, -1.05228474983079),
                // asy prints (1.41421356237309,-1.41421356237309): the Bézier quarter is
                // exactly round at its middle.
                (std::f64::consts::SQRT_2, -std::f64::consts::SQRT_2),
            ],
        ];
        for (got, w) in c.iter().zip(want) {
            for (g, w) in got.iter().zip(w) {
                assert!((*g - Vec2::new(w.0, w.1)).norm() < 1e-11, "{g:?} vs {w:?}");
            }
        }
    }

    /// asy's `write(arc((0,0),1,0,90))`: exactly the first quarter of the unit circle.
    #[test]
    fn quarter_arc_is_the_first_segment() {
        let c = arc(Vec2::ZERO, 1.0, 0.0, 90.0, true).to_cubics();
        assert_eq!(c.len(), 1);
        for (g, w) in c[0].iter().zip(unit_circle().to_cubics()[0]) {
            assert!((*g - w).norm() < 1e-12);
        }
    }

    /// asy's `write(polygon(3))`: (0.866,-0.5)--(0,1)--(-0.866,-0.5)--cycle.
    #[test]
    fn triangle_is_asymptotes() {
        let g = polygon(3);
        let h = 3f64.sqrt() / 2.0;
        let want = [Vec2::new(h, -0.5), Vec2::new(0.0, 1.0), Vec2::new(-h, -0.5)];
        assert!(g.cyclic);
        for (a, b) in g.nodes.iter().zip(want) {
            assert!(close(*a, b));
        }
    }

    #[test]
    fn subpath_reversed_is_the_same_curve_backwards() {
        let c = unit_circle().to_cubics();
        let fwd = cyclic_subpath(&c, 0.5, 2.25);
        let back = cyclic_subpath(&c, 2.25, 0.5);
        assert_eq!(fwd.len(), 3);
        assert!(close(fwd[0][0], back.last().unwrap()[3]));
        assert!(close(bezier(&fwd[1], 0.3), bezier(&c[1], 0.3)));
        assert!(close(bezier(&fwd[2], 1.0), bezier(&c[2], 0.25)));
    }
}
