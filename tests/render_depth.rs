//! Per-pixel visibility in the PNG: what is nearer hides what is farther, whatever the
//! drawing order. Each case is measured against the same curve drawn alone in the same frame
//! (white dots at the corners of a box round the scene fix the fit), counting the curve's
//! pixels that show in the scene.

use dq::algebra::{Vec2, Vec3};
use dq::render::*;
use std::f64::consts::PI;
use tiny_skia::Pixmap;

fn rgb(pm: &Pixmap, i: usize) -> (u8, u8, u8) {
    let p = pm.pixels()[i].demultiply();
    (p.red(), p.green(), p.blue())
}

fn is_red(c: (u8, u8, u8)) -> bool {
    c.0 > 150 && c.1 < 100 && c.2 < 100
}

fn red_pen() -> Pen {
    Pen::color(named_color("red").unwrap()).combine(&Pen::width(1.5))
}

/// The open cylinder of radius 1 round the z axis, z from -1 to 1.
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

/// A picture seen from `camera` whose fit is fixed by white dots round the scene.
fn frame(camera: Vec3) -> Picture {
    let mut pic = Picture::new();
    pic.set_size(200.0, 200.0);
    pic.projection = Projection::orthographic(camera);
    let white = Pen::color(named_color("white").unwrap());
    for k in 0..8 {
        let c = |b: usize| if k & b == 0 { -1.6 } else { 1.6 };
        pic.dot3(Vec3::new(c(1), c(2), c(4)), &white);
    }
    pic
}

fn polyline(pts: Vec<Vec3>) -> Path3 {
    Path3::from_nodes(pts, Join::Straight)
}

/// The red pixels of `curves` drawn alone from `camera`.
fn alone(camera: Vec3, curves: &[Vec<Vec3>]) -> Vec<bool> {
    let mut pic = frame(camera);
    for c in curves {
        pic.draw_path3(&polyline(c.clone()), &red_pen(), ArrowSpec::NONE);
    }
    let pm = pic.render().unwrap();
    (0..pm.pixels().len())
        .map(|i| is_red(rgb(&pm, i)))
        .collect()
}

/// Of the pixels in `mask`, the fraction that are red in `pm`.
fn red_fraction(pm: &Pixmap, mask: &[bool]) -> f64 {
    let n = mask.iter().filter(|&&m| m).count();
    assert!(n > 50, "the curve has {n} pixels");
    let red = (0..mask.len())
        .filter(|&i| mask[i] && is_red(rgb(pm, i)))
        .count();
    red as f64 / n as f64
}

/// The scene: `surface` (opaque, unlit grey) with the curves drawn after it (or before it).
fn scene(camera: Vec3, surface: &Surface, curves: &[Vec<Vec3>], curves_first: bool) -> Pixmap {
    let mut pic = frame(camera);
    let grey = Pen::color(named_color("lightgray").unwrap());
    let draw_curves = |pic: &mut Picture| {
        for c in curves {
            pic.draw_path3(&polyline(c.clone()), &red_pen(), ArrowSpec::NONE);
        }
    };
    if curves_first {
        draw_curves(&mut pic);
    }
    pic.draw_surface(surface, &grey, None, false);
    if !curves_first {
        draw_curves(&mut pic);
    }
    pic.render().unwrap()
}

/// A ruling of the cylinder at angle t, as a polyline of many points.
fn ruling(t: f64) -> Vec<Vec3> {
    (0..=40)
        .map(|i| Vec3::new(t.cos(), t.sin(), -1.0 + i as f64 / 20.0))
        .collect()
}

/// The camera looks along +y, level with the cylinder's middle (its open ends edge-on).
const CAMERA: Vec3 = Vec3::new(0.0, -8.0, 0.0);

#[test]
fn a_ruling_on_the_front_of_an_opaque_cylinder_is_all_visible() {
    // Straight on and seen obliquely (0.6 rad round from the nearest line).
    // Level with the cylinder and from above it (where its inside shows through its top).
    for camera in [CAMERA, Vec3::new(2.0, -6.0, 3.0)] {
        for t in [-PI / 2.0, -PI / 2.0 + 0.6, -PI / 2.0 - 1.0] {
            for first in [false, true] {
                let r = vec![ruling(t)];
                let pm = scene(camera, &cylinder(), &r, first);
                let seen = red_fraction(&pm, &alone(camera, &r));
                eprintln!(
                    "front ruling at {t:.2} from {camera:?}, first {first}: {seen:.3} visible"
                );
                assert!(seen >= 0.98, "t = {t}, first = {first}: {seen:.3} visible");
            }
        }
    }
}

#[test]
fn a_ruling_on_the_back_of_an_opaque_cylinder_is_all_hidden() {
    for t in [PI / 2.0, PI / 2.0 + 0.6] {
        let r = vec![ruling(t)];
        let seen = red_fraction(&scene(CAMERA, &cylinder(), &r, false), &alone(CAMERA, &r));
        eprintln!("back ruling at {t:.2}: {:.3} hidden", 1.0 - seen);
        assert!(seen <= 0.01, "t = {t}: {seen:.3} visible");
    }
}

#[test]
fn a_ruling_on_the_silhouette_is_visible() {
    // Edge-on: the surface there is seen grazing; the ruling lies on its outline.
    for t in [0.0, PI] {
        let r = vec![ruling(t)];
        let seen = red_fraction(&scene(CAMERA, &cylinder(), &r, false), &alone(CAMERA, &r));
        eprintln!("edge-on ruling at {t:.2}: {seen:.3} visible");
        assert!(seen >= 0.9, "t = {t}: {seen:.3} visible");
    }
}

#[test]
fn a_helix_on_the_cylinder_shows_its_front_and_hides_its_back() {
    // Two turns; the front is where y < 0 (towards the camera).
    let n = 400;
    let pts: Vec<Vec3> = (0..=n)
        .map(|i| {
            let t = 4.0 * PI * i as f64 / n as f64;
            Vec3::new(t.cos(), t.sin(), -0.9 + 1.8 * i as f64 / n as f64)
        })
        .collect();
    let side = |front: bool| -> Vec<Vec<Vec3>> {
        let mut pieces: Vec<Vec<Vec3>> = vec![Vec::new()];
        for p in &pts {
            if (p.y < 0.0) == front {
                pieces.last_mut().unwrap().push(*p);
            } else if !pieces.last().unwrap().is_empty() {
                pieces.push(Vec::new());
            }
        }
        pieces.retain(|p| p.len() >= 2);
        pieces
    };
    let (front, back) = (alone(CAMERA, &side(true)), alone(CAMERA, &side(false)));
    let back_only: Vec<bool> = (0..back.len()).map(|i| back[i] && !front[i]).collect();
    for first in [false, true] {
        let pm = scene(CAMERA, &cylinder(), std::slice::from_ref(&pts), first);
        let (seen, shown) = (red_fraction(&pm, &front), red_fraction(&pm, &back_only));
        eprintln!("helix, curves first {first}: front {seen:.3} visible, back {shown:.3} visible");
        assert!(seen >= 0.97, "front: {seen:.3} visible");
        assert!(shown <= 0.03, "back: {shown:.3} visible");
    }
}

#[test]
fn a_line_through_a_plane_is_hidden_exactly_behind_it() {
    let camera = Vec3::new(1.0, -6.0, 2.0);
    let plane = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, 0.0, uv.y)),
        Vec2::new(-1.0, -1.0),
        Vec2::new(1.0, 1.0),
        4,
        4,
    )
    .unwrap();
    let along = |a: f64, b: f64| -> Vec<Vec3> {
        (0..=20)
            .map(|i| {
                let s = a + (b - a) * i as f64 / 20.0;
                Vec3::new(0.3 * s, s, 0.3 * s)
            })
            .collect()
    };
    // The back measured from a line's width behind the crossing, where the cut of the ink
    // (square across the line) and the front's round cap differ.
    let (front, back) = (
        alone(camera, &[along(-0.8, 0.0)]),
        alone(camera, &[along(0.08, 0.8)]),
    );
    let back_only: Vec<bool> = (0..back.len()).map(|i| back[i] && !front[i]).collect();
    for first in [false, true] {
        let pm = scene(camera, &plane, &[along(-0.8, 0.8)], first);
        let (seen, shown) = (red_fraction(&pm, &front), red_fraction(&pm, &back_only));
        eprintln!("line through plane, first {first}: front {seen:.3}, back {shown:.3} visible");
        assert!(seen >= 0.97, "front: {seen:.3} visible");
        assert!(shown <= 0.01, "back: {shown:.3} visible");
    }
}

#[test]
fn a_translucent_surface_shows_a_line_behind_it_dimmed() {
    let camera = Vec3::new(0.0, -6.0, 0.0);
    let plane = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, -0.5, uv.y)),
        Vec2::new(-1.2, -1.2),
        Vec2::new(1.2, 1.2),
        4,
        4,
    )
    .unwrap();
    let line = vec![Vec3::new(-1.0, 0.5, 0.0), Vec3::new(1.0, 0.5, 0.0)];
    let mask = alone(camera, std::slice::from_ref(&line));
    for first in [false, true] {
        let mut pic = frame(camera);
        let white_half = Pen::color(named_color("white").unwrap()).combine(&Pen::opacity(0.5));
        if first {
            pic.draw_path3(&polyline(line.clone()), &red_pen(), ArrowSpec::NONE);
        }
        pic.draw_surface(&plane, &white_half, None, false);
        if !first {
            pic.draw_path3(&polyline(line.clone()), &red_pen(), ArrowSpec::NONE);
        }
        let pm = pic.render().unwrap();
        // Red under half white: (255, 128, 128) give or take anti-aliasing.
        let on: Vec<(u8, u8, u8)> = (0..mask.len())
            .filter(|&i| mask[i])
            .map(|i| rgb(&pm, i))
            .collect();
        let dimmed = on
            .iter()
            .filter(|c| c.0 > 230 && (100..=160).contains(&c.1) && (100..=160).contains(&c.2))
            .count() as f64
            / on.len() as f64;
        eprintln!("translucent over line, first {first}: {dimmed:.3} dimmed");
        assert!(dimmed >= 0.95, "first = {first}: {dimmed:.3} dimmed");
    }
}

#[test]
fn two_surfaces_cutting_through_each_other_meet_along_their_intersection() {
    // z = x/2 in red and z = -x/2 in blue, a face each (their centres at the same depth,
    // which no order of whole faces gets right): seen from above, red is nearer where x > 0.
    let plane = |k: f64| {
        Surface::from_fn::<()>(
            move |uv| Ok(Vec3::new(uv.x, uv.y, k * uv.x)),
            Vec2::new(-1.0, -1.0),
            Vec2::new(1.0, 1.0),
            1,
            1,
        )
        .unwrap()
    };
    let red = Pen::color(named_color("red").unwrap());
    let blue = Pen::color(named_color("blue").unwrap());
    let mut sides = Vec::new();
    for red_first in [true, false] {
        let mut pic = Picture::new();
        pic.set_size(200.0, 200.0);
        pic.projection = Projection::orthographic(Vec3::new(0.0, 0.0, 10.0));
        let draws = [(plane(0.5), &red), (plane(-0.5), &blue)];
        for i in if red_first { [0, 1] } else { [1, 0] } {
            pic.draw_surface(&draws[i].0, draws[i].1, None, false);
        }
        let pm = pic.render().unwrap();
        let (w, h) = (pm.width() as usize, pm.height() as usize);
        let at = |x: usize| rgb(&pm, (h / 2) * w + x);
        let (left, right) = (at(w / 4), at(3 * w / 4));
        sides.push((left, right));
    }
    let (l, r) = sides[0];
    assert!(is_red(l) != is_red(r), "one side each: {l:?} {r:?}");
    assert!(l.2 > 200 || r.2 > 200, "blue shows: {l:?} {r:?}");
    assert_eq!(sides[0], sides[1], "whatever the order");
}

#[test]
fn a_dot_on_the_front_of_the_cylinder_shows_and_one_behind_it_does_not() {
    for (at, shows) in [
        (Vec3::new(0.0, -1.0, 0.3), true),
        (Vec3::new(0.0, 1.0, 0.3), false),
    ] {
        for first in [false, true] {
            let mut pic = frame(CAMERA);
            let grey = Pen::color(named_color("lightgray").unwrap());
            let dot = Pen::color(named_color("red").unwrap()).combine(&Pen::width(8.0));
            if first {
                pic.dot3(at, &dot);
            }
            pic.draw_surface(&cylinder(), &grey, None, false);
            if !first {
                pic.dot3(at, &dot);
            }
            let pm = pic.render().unwrap();
            let red = (0..pm.pixels().len())
                .filter(|&i| is_red(rgb(&pm, i)))
                .count();
            assert_eq!(red > 50, shows, "{at:?}, first = {first}: {red} red pixels");
        }
    }
}

#[test]
fn a_curve_on_a_translucent_surface_is_not_dimmed_by_it() {
    // A curve lying in the plane y = -0.5 of a half-opaque white surface: on it, not behind
    // it, whichever is drawn first (the painter's order of centroids put it under some faces).
    let camera = Vec3::new(0.4, -6.0, 0.8);
    let plane = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, -0.5, uv.y)),
        Vec2::new(-1.2, -1.2),
        Vec2::new(1.2, 1.2),
        6,
        6,
    )
    .unwrap();
    let curve: Vec<Vec3> = (0..=60)
        .map(|i| {
            let x = -1.0 + i as f64 / 30.0;
            Vec3::new(x, -0.5, 0.6 * (3.0 * x).sin())
        })
        .collect();
    let mask = alone(camera, std::slice::from_ref(&curve));
    for first in [false, true] {
        let mut pic = frame(camera);
        let white_half = Pen::color(named_color("white").unwrap()).combine(&Pen::opacity(0.5));
        if first {
            pic.draw_path3(&polyline(curve.clone()), &red_pen(), ArrowSpec::NONE);
        }
        pic.draw_surface(&plane, &white_half, None, false);
        if !first {
            pic.draw_path3(&polyline(curve.clone()), &red_pen(), ArrowSpec::NONE);
        }
        let seen = red_fraction(&pic.render().unwrap(), &mask);
        eprintln!("curve on a translucent plane, first {first}: {seen:.3} undimmed");
        assert!(seen >= 0.995, "first = {first}: {seen:.3} undimmed");
    }
}
