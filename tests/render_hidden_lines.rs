//! Hidden lines in the vector formats: an SVG (and so a PDF, which paints the same shapes)
//! of a 3-D scene keeps exactly the visible parts of its curves. Each case reads the red
//! strokes back out of the SVG and measures them: against the same curve drawn alone in the
//! same frame (white dots at the corners of a box round the scene fix the fit), against the
//! exact crossing point, and, for a torus and a sphere, point by point against visibility
//! found another way (a ray cast to the camera through the surface's triangles; the facing
//! hemisphere).

use dq::algebra::{Vec2, Vec3};
use dq::render::*;
use std::f64::consts::PI;

const RED: &str = "#ff0000";

fn red_pen() -> Pen {
    Pen::color(named_color("red").unwrap()).combine(&Pen::width(1.0))
}

fn grey() -> Pen {
    Pen::color(named_color("lightgray").unwrap())
}

/// The corners of the box round every scene, drawn as white dots to fix the fit.
fn corners() -> Vec<Vec3> {
    (0..8)
        .map(|k| {
            let c = |b: usize| if k & b == 0 { -1.6 } else { 1.6 };
            Vec3::new(c(1), c(2), c(4))
        })
        .collect()
}

fn frame_in(projection: Projection) -> Picture {
    let mut pic = Picture::new();
    pic.set_size(200.0, 200.0);
    pic.projection = projection;
    let white = Pen::color(named_color("white").unwrap());
    for p in corners() {
        pic.dot3(p, &white);
    }
    pic
}

fn polyline(pts: &[Vec3]) -> Path3 {
    Path3::from_nodes(pts.to_vec(), Join::Straight)
}

/// The value of attribute `name` in an SVG element.
fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

/// The polylines stroked in `colour`, in document order, with each one's line number.
fn strokes(svg: &str, colour: &str) -> Vec<(usize, Vec<Vec2>)> {
    svg.lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("<path") && attr(l, "stroke") == Some(colour))
        .filter(|(_, l)| attr(l, "fill") == Some("none"))
        .map(|(n, l)| (n, path_points(attr(l, "d").unwrap())))
        .collect()
}

/// The points of SVG path data made of M, L (and a closing Z).
fn path_points(d: &str) -> Vec<Vec2> {
    d.trim_end_matches('Z')
        .split(['M', 'L'])
        .filter(|s| !s.is_empty())
        .map(|s| {
            let v: Vec<f64> = s.split(' ').map(|x| x.parse().unwrap()).collect();
            Vec2::new(v[0], v[1])
        })
        .collect()
}

fn length(lines: &[(usize, Vec<Vec2>)]) -> f64 {
    lines
        .iter()
        .flat_map(|(_, l)| l.windows(2).map(|w| (w[1] - w[0]).norm()))
        .sum()
}

/// The SVG of `curves` drawn in red over `surface` (or before it), from `camera`.
fn scene(
    camera: Vec3,
    surface: Option<(&Surface, &Pen)>,
    curves: &[Vec<Vec3>],
    first: bool,
) -> String {
    scene_in(Projection::orthographic(camera), surface, curves, first)
}

/// [`scene`] in any projection.
fn scene_in(
    projection: Projection,
    surface: Option<(&Surface, &Pen)>,
    curves: &[Vec<Vec3>],
    first: bool,
) -> String {
    let mut pic = frame_in(projection);
    let draw_curves = |pic: &mut Picture| {
        for c in curves {
            pic.draw_path3(&polyline(c), &red_pen(), ArrowSpec::NONE);
        }
    };
    if first {
        draw_curves(&mut pic);
    }
    if let Some((s, pen)) = surface {
        pic.draw_surface(s, pen, None, false);
    }
    if !first {
        draw_curves(&mut pic);
    }
    pic.to_svg().unwrap()
}

/// The fraction of the length of `curves` drawn alone that the scene keeps.
fn kept(camera: Vec3, surface: &Surface, curves: &[Vec<Vec3>], first: bool) -> f64 {
    let whole = length(&strokes(&scene(camera, None, curves, false), RED));
    assert!(whole > 20.0, "the curves are {whole} px long");
    let svg = scene(camera, Some((surface, &grey())), curves, first);
    length(&strokes(&svg, RED)) / whole
}

fn cylinder() -> Surface {
    Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x.cos(), uv.x.sin(), uv.y)),
        Vec2::new(0.0, -1.0),
        Vec2::new(2.0 * PI, 1.0),
        48,
        8,
    )
    .unwrap()
}

fn ruling(t: f64) -> Vec<Vec3> {
    (0..=40)
        .map(|i| Vec3::new(t.cos(), t.sin(), -1.0 + i as f64 / 20.0))
        .collect()
}

const CAMERA: Vec3 = Vec3::new(0.0, -8.0, 0.0);

#[test]
fn a_ruling_on_the_front_of_an_opaque_cylinder_is_kept_whole() {
    for camera in [CAMERA, Vec3::new(2.0, -6.0, 3.0)] {
        for t in [-PI / 2.0, -PI / 2.0 + 0.6, -PI / 2.0 - 1.0] {
            for first in [false, true] {
                let k = kept(camera, &cylinder(), &[ruling(t)], first);
                eprintln!("front ruling at {t:.2} from {camera:?}, first {first}: {k:.4} kept");
                assert!(
                    (k - 1.0).abs() < 1e-3,
                    "t = {t}, first = {first}: {k:.4} kept"
                );
            }
        }
    }
}

#[test]
fn a_ruling_on_the_back_of_an_opaque_cylinder_is_removed() {
    for t in [PI / 2.0, PI / 2.0 + 0.6, PI / 2.0 - 1.0] {
        let k = kept(CAMERA, &cylinder(), &[ruling(t)], false);
        eprintln!("back ruling at {t:.2}: {:.4} removed", 1.0 - k);
        assert!(k < 1e-3, "t = {t}: {k:.4} kept");
    }
}

#[test]
fn in_perspective_a_front_ruling_is_kept_and_a_back_one_removed() {
    // The depth made affine (w = d - d²/z) keeps planes planar: the same cuts as in an
    // orthographic view, with the eye close enough for the perspective to be strong. Level
    // with the cylinder's middle, no sight line reaches its back through an open end.
    let view = Projection::perspective(Vec3::new(1.0, -4.0, 0.0));
    let kept_in = |t: f64| {
        let r = [ruling(t)];
        let whole = length(&strokes(&scene_in(view, None, &r, false), RED));
        let svg = scene_in(view, Some((&cylinder(), &grey())), &r, false);
        length(&strokes(&svg, RED)) / whole
    };
    for t in [-PI / 2.0, -PI / 2.0 + 0.5] {
        let k = kept_in(t);
        eprintln!("perspective, front ruling at {t:.2}: {k:.4} kept");
        assert!((k - 1.0).abs() < 1e-3, "t = {t}: {k:.4}");
    }
    for t in [PI / 2.0, PI / 2.0 + 0.5] {
        let k = kept_in(t);
        eprintln!("perspective, back ruling at {t:.2}: {k:.4} kept");
        assert!(k < 1e-3, "t = {t}: {k:.4}");
    }
}

#[test]
fn a_ruling_on_the_silhouette_is_kept() {
    for t in [0.0, PI] {
        let k = kept(CAMERA, &cylinder(), &[ruling(t)], false);
        eprintln!("edge-on ruling at {t:.2}: {k:.4} kept");
        assert!(k > 0.999, "t = {t}: {k:.4} kept");
    }
}

#[test]
fn a_line_through_a_plane_is_cut_where_it_passes_through() {
    let camera = Vec3::new(1.0, -6.0, 2.0);
    let plane = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, 0.0, uv.y)),
        Vec2::new(-1.0, -1.0),
        Vec2::new(1.0, 1.0),
        4,
        4,
    )
    .unwrap();
    // From y = -0.8 (in front) to 0.8 (behind) through the plane y = 0 at its middle: in
    // an orthographic view the two halves project to the same length.
    let line: Vec<Vec3> = (0..=20)
        .map(|i| {
            let s = -0.8 + 1.6 * i as f64 / 20.0;
            Vec3::new(0.3 * s, s, 0.3 * s)
        })
        .collect();
    for first in [false, true] {
        let k = kept(camera, &plane, std::slice::from_ref(&line), first);
        eprintln!("line through plane, first {first}: {k:.5} kept");
        assert!((k - 0.5).abs() < 1e-3, "first = {first}: {k:.5} kept");
    }
}

/// The translucent fills of an SVG (polygons), each with its line number.
fn translucent_fills(svg: &str) -> Vec<(usize, Vec<Vec2>)> {
    svg.lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("<path") && attr(l, "fill-opacity").is_some())
        .map(|(n, l)| (n, path_points(attr(l, "d").unwrap())))
        .collect()
}

fn inside(poly: &[Vec2], p: Vec2) -> bool {
    let mut wind = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            wind = !wind;
        }
    }
    wind
}

/// Of the red strokes' segments that lie under a translucent fill (by their middles), the
/// numbers painted before every fill over them and after every fill over them.
fn under_and_over(svg: &str) -> (usize, usize, usize) {
    let fills = translucent_fills(svg);
    let (mut under, mut over, mut n) = (0, 0, 0);
    for (line, pts) in strokes(svg, RED) {
        for w in pts.windows(2) {
            let m = (w[0] + w[1]) * 0.5;
            let covering: Vec<usize> = fills
                .iter()
                .filter(|(_, f)| inside(f, m))
                .map(|(k, _)| *k)
                .collect();
            if covering.is_empty() {
                continue;
            }
            n += 1;
            under += covering.iter().all(|&k| line < k) as usize;
            over += covering.iter().all(|&k| line > k) as usize;
        }
    }
    (under, over, n)
}

#[test]
fn a_translucent_surface_is_painted_over_a_curve_behind_it_and_under_one_on_or_before_it() {
    let camera = Vec3::new(0.3, -6.0, 0.5);
    let plane = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, -0.5, uv.y)),
        Vec2::new(-1.2, -1.2),
        Vec2::new(1.2, 1.2),
        6,
        6,
    )
    .unwrap();
    let half = Pen::color(named_color("white").unwrap()).combine(&Pen::opacity(0.5));
    let at_y = |y: f64| -> Vec<Vec3> {
        (0..=30)
            .map(|i| Vec3::new(-1.0 + i as f64 / 15.0, y, 0.4 * (i as f64 / 5.0).sin()))
            .collect()
    };
    for first in [false, true] {
        // Behind: all of it under the faces. On the plane, and in front: all over them.
        for (y, behind) in [(0.5, true), (-0.5, false), (-1.0, false)] {
            let svg = scene(camera, Some((&plane, &half)), &[at_y(y)], first);
            let (under, over, n) = under_and_over(&svg);
            eprintln!("curve at y = {y}, first {first}: of {n} pieces {under} under, {over} over");
            assert!(n > 20, "{n} pieces under the plane");
            assert_eq!(
                if behind { under } else { over },
                n,
                "y = {y}, first = {first}"
            );
        }
    }
}

/// A camera's right and up directions, as the renderer's frame has them.
fn camera_axes(camera: Vec3) -> (Vec3, Vec3, Vec3) {
    let forward = (-camera).try_unit().unwrap();
    let right = forward.cross(Vec3::Z).try_unit().unwrap();
    (right, right.cross(forward), forward)
}

/// Where a 3-D point lands in the SVG, from the white corner dots (an orthographic view:
/// px = s·(p·right) + ox, py = oy − s·(p·up)).
fn to_svg(svg: &str, camera: Vec3) -> impl Fn(Vec3) -> Vec2 {
    let dots: Vec<Vec2> = svg
        .lines()
        .filter(|l| l.starts_with("<circle") && attr(l, "fill") == Some("#ffffff"))
        .map(|l| {
            Vec2::new(
                attr(l, "cx").unwrap().parse().unwrap(),
                attr(l, "cy").unwrap().parse().unwrap(),
            )
        })
        .collect();
    assert_eq!(dots.len(), 8);
    let (right, up, _) = camera_axes(camera);
    let flat: Vec<Vec2> = corners()
        .iter()
        .map(|c| Vec2::new(c.dot(right), -c.dot(up)))
        .collect();
    // The dots are painted far to near, not in the corners' order: match their boxes.
    let bounds = |v: &[Vec2]| {
        v.iter().fold(
            [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
            |b, p| [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)],
        )
    };
    let (d, f) = (bounds(&dots), bounds(&flat));
    let s = (d[2] - d[0]) / (f[2] - f[0]);
    let sy = (d[3] - d[1]) / (f[3] - f[1]);
    assert!((s / sy - 1.0).abs() < 1e-3, "an orthographic fit: {s} {sy}");
    let o = Vec2::new(d[0], d[1]) - Vec2::new(f[0], f[1]) * s;
    move |p: Vec3| o + Vec2::new(p.dot(right), -p.dot(up)) * s
}

/// Whether a stroke passes within `r` of `p` in direction `dir` (give or take 15°): a curve
/// that crosses another where one is hidden does not count as drawing the other.
fn drawn_at(lines: &[(usize, Vec<Vec2>)], p: Vec2, dir: Vec2, r: f64) -> bool {
    lines.iter().any(|(_, l)| {
        l.windows(2).any(|w| {
            let (a, b) = (w[0], w[1]);
            let ab = b - a;
            if ab.dot(ab) == 0.0 {
                return false;
            }
            let t = ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
            let near = (p - (a + ab * t)).norm() < r;
            near && ab.cross(dir).abs() <= 0.26 * ab.norm() * dir.norm()
        })
    })
}

/// Compares, sample by sample, what the SVG keeps of a curve with `visible`, leaving out
/// samples within two of a change of visibility (where a faceted surface and the true one
/// differ by a hair). `alone` is the curves drawn alone, whose corner dots all show, to
/// find where points land. Returns the fraction that agree.
fn agreement(
    svg: &str,
    alone: &str,
    camera: Vec3,
    samples: &[Vec3],
    visible: impl Fn(Vec3) -> bool,
) -> f64 {
    let visible = &visible;
    let at = to_svg(alone, camera);
    let red = strokes(svg, RED);
    let truth: Vec<bool> = samples.iter().map(|&p| visible(p)).collect();
    let (mut agree, mut n) = (0, 0);
    for i in 2..samples.len().saturating_sub(2) {
        if truth[i - 2..=i + 2].iter().any(|&v| v != truth[i]) {
            continue;
        }
        n += 1;
        let dir = at(samples[i + 1]) - at(samples[i - 1]);
        // The strokes pass through the samples (to the SVG's hundredth of a pixel).
        let drawn = drawn_at(&red, at(samples[i]), dir, 0.05);
        if drawn == truth[i] {
            agree += 1;
        }
    }
    assert!(n > samples.len() / 2, "{n} samples compared");
    agree as f64 / n as f64
}

/// How far behind a face a curve may be and still show: a thousandth of the scene's
/// diagonal (the corner dots bound the scene).
fn tolerance() -> f64 {
    let c = corners();
    1e-3 * (c[7] - c[0]).norm()
}

/// The triangles of a surface's grid quads, split as the renderer splits them (a fan from
/// each quad's first corner).
fn triangles(s: &Surface) -> Vec<[Vec3; 3]> {
    let mut tris = Vec::new();
    for i in 0..s.nu {
        for j in 0..s.nv {
            let q = [
                s.at(i, j).unwrap(),
                s.at(i + 1, j).unwrap(),
                s.at(i + 1, j + 1).unwrap(),
                s.at(i, j + 1).unwrap(),
            ];
            tris.push([q[0], q[1], q[2]]);
            tris.push([q[0], q[2], q[3]]);
        }
    }
    tris
}

/// Möller–Trumbore: whether the ray from `o` along `d` meets the triangle beyond `t_min`.
fn ray_hits(o: Vec3, d: Vec3, t: [Vec3; 3], t_min: f64) -> bool {
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-14 {
        return false;
    }
    let s = o - t[0];
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = d.dot(q) / det;
    let dist = e2.dot(q) / det;
    (0.0..=1.0).contains(&u) && v >= 0.0 && u + v <= 1.0 && dist > t_min
}

#[test]
fn a_helix_round_a_torus_keeps_exactly_what_a_ray_to_the_camera_sees() {
    let (big, small) = (1.0, 0.4);
    let (nu, nv) = (64, 32);
    let torus = Surface::from_fn::<()>(
        |uv| {
            let r = big + small * uv.y.cos();
            Ok(Vec3::new(
                r * uv.x.cos(),
                r * uv.x.sin(),
                small * uv.y.sin(),
            ))
        },
        Vec2::new(0.0, 0.0),
        Vec2::new(2.0 * PI, 2.0 * PI),
        nu,
        nv,
    )
    .unwrap();
    // Eight turns round the tube while going once round the ring, just off the surface.
    let n = 3000;
    let helix: Vec<Vec3> = (0..=n)
        .map(|i| {
            let u = 2.0 * PI * i as f64 / n as f64;
            let v = 8.0 * u;
            let r = big + 1.01 * small * v.cos();
            Vec3::new(r * u.cos(), r * u.sin(), 1.01 * small * v.sin())
        })
        .collect();
    let camera = Vec3::new(2.0, -5.0, 3.5);
    let alone = scene(camera, None, std::slice::from_ref(&helix), false);
    let tris = triangles(&torus);
    let towards_camera = -camera_axes(camera).2;
    let tol = tolerance();
    let seen = |p: Vec3| !tris.iter().any(|&t| ray_hits(p, towards_camera, t, tol));
    let hidden = helix.iter().filter(|&&p| !seen(p)).count() as f64 / helix.len() as f64;
    assert!(hidden > 0.3 && hidden < 0.7, "{hidden} of it is hidden");
    // Turn by turn (windings bunch up where the tube is seen edge on, and a sample would
    // be matched with the next winding's stroke), then the whole helix at once.
    let turns: Vec<Vec<Vec3>> = (0..8)
        .map(|k| helix[k * n / 8..=(k + 1) * n / 8].to_vec())
        .collect();
    let mut each = 0.0;
    for (k, turn) in turns.iter().enumerate() {
        let svg = scene(
            camera,
            Some((&torus, &grey())),
            std::slice::from_ref(turn),
            false,
        );
        each += length(&strokes(&svg, RED));
        let a = agreement(&svg, &alone, camera, turn, seen);
        eprintln!("helix round a torus, turn {k}: {a:.4} of samples agree");
        assert!(a > 0.999, "turn {k}: {a}");
    }
    let whole = scene(
        camera,
        Some((&torus, &grey())),
        std::slice::from_ref(&helix),
        false,
    );
    let together = length(&strokes(&whole, RED));
    assert!((together / each - 1.0).abs() < 1e-3, "{together} vs {each}");
    eprintln!("helix round a torus: {hidden:.3} of it hidden");
}

#[test]
fn circles_on_a_sphere_keep_exactly_their_front_halves() {
    let sphere = Surface::from_fn::<()>(
        |uv| {
            Ok(Vec3::new(
                uv.y.cos() * uv.x.cos(),
                uv.y.cos() * uv.x.sin(),
                uv.y.sin(),
            ))
        },
        Vec2::new(0.0, -PI / 2.0),
        Vec2::new(2.0 * PI, PI / 2.0),
        48,
        24,
    )
    .unwrap();
    // Latitudes and meridians, on the sphere (the faces are chords inside it).
    let mut circles: Vec<Vec<Vec3>> = Vec::new();
    for lat in [-1.0f64, -0.5, 0.0, 0.4, 0.9] {
        circles.push(
            (0..=200)
                .map(|i| {
                    let u = 2.0 * PI * i as f64 / 200.0;
                    Vec3::new(lat.cos() * u.cos(), lat.cos() * u.sin(), lat.sin())
                })
                .collect(),
        );
    }
    for lon in [0.3f64, 1.3, 2.5] {
        circles.push(
            (0..=200)
                .map(|i| {
                    let v = 2.0 * PI * i as f64 / 200.0;
                    Vec3::new(v.cos() * lon.cos(), v.cos() * lon.sin(), v.sin())
                })
                .collect(),
        );
    }
    let camera = Vec3::new(3.0, -4.0, 2.0);
    let svg = scene(camera, Some((&sphere, &grey())), &circles, true);
    let alone = scene(camera, None, &circles, true);
    // The faceted sphere's outline lies inside the true one by a hair, which a circle
    // running almost along the outline follows for a few degrees: a ray cast through its
    // faces is the oracle; the facing hemisphere (p · forward < 0) agrees but for that.
    let (tris, tol) = (triangles(&sphere), tolerance());
    let forward = camera_axes(camera).2;
    let by_ray = |p: Vec3| !tris.iter().any(|&t| ray_hits(p, -forward, t, tol));
    let mut all = Vec::new();
    for c in &circles {
        // Each circle alone, so that the samples do not run from one circle into the next.
        let one = scene(
            camera,
            Some((&sphere, &grey())),
            std::slice::from_ref(c),
            true,
        );
        let a = agreement(&one, &alone, camera, c, by_ray);
        let facing = agreement(&one, &alone, camera, c, |p| p.dot(forward) < 0.0);
        all.push((a, facing));
    }
    eprintln!("circles on a sphere: agreement (ray, facing) {all:?}");
    assert!(all.iter().all(|&(a, f)| a > 0.999 && f > 0.95), "{all:?}");
    // All together, as drawn, they keep what each keeps alone.
    let each: f64 = circles
        .iter()
        .map(|c| {
            let one = scene(
                camera,
                Some((&sphere, &grey())),
                std::slice::from_ref(c),
                true,
            );
            length(&strokes(&one, RED))
        })
        .sum();
    let together = length(&strokes(&svg, RED));
    assert!((together / each - 1.0).abs() < 1e-3, "{together} vs {each}");
}

#[test]
fn something_near_the_eye_does_not_let_a_hidden_line_through() {
    // The tolerance is a thousandth of the scene's size in space; the depth of a perspective
    // view runs without bound near the eye, and a dot there once made it a whole unit.
    let view = Projection::perspective(Vec3::new(0.01, 0.02, 10.0));
    let square = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, uv.y, 0.0)),
        Vec2::new(-1.0, -1.0),
        Vec2::new(1.0, 1.0),
        2,
        2,
    )
    .unwrap();
    let behind = vec![Vec3::new(-0.5, 0.3, -1.0), Vec3::new(0.5, 0.3, -1.0)];
    for near_the_eye in [false, true] {
        let mut pic = Picture::new();
        pic.set_size(200.0, 200.0);
        pic.projection = view;
        pic.draw_surface(&square, &grey(), None, false);
        pic.draw_path3(&polyline(&behind), &red_pen(), ArrowSpec::NONE);
        if near_the_eye {
            let blue = Pen::color(named_color("blue").unwrap());
            pic.dot3(Vec3::new(0.0095, 0.0205, 9.9), &blue);
        }
        let svg = pic.to_svg().unwrap();
        assert!(
            strokes(&svg, RED).is_empty(),
            "near the eye: {near_the_eye}"
        );
    }
}
