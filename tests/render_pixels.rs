//! Pixel-level properties of rendered pictures that hold whatever the drawing style.

use dq::algebra::{Vec2, Vec3};
use dq::render::*;
use std::collections::HashSet;
use tiny_skia::Pixmap;

fn rgb_at(pm: &Pixmap, x: u32, y: u32) -> (u8, u8, u8) {
    let p = pm.pixel(x, y).unwrap().demultiply();
    (p.red(), p.green(), p.blue())
}

fn centre(pm: &Pixmap) -> (u8, u8, u8) {
    rgb_at(pm, pm.width() / 2, pm.height() / 2)
}

/// A flat square patch at height z, side 2, centred on the z axis.
fn patch(z: f64) -> Surface {
    Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, uv.y, z)),
        Vec2::new(-1.0, -1.0),
        Vec2::new(1.0, 1.0),
        4,
        4,
    )
    .unwrap()
}

fn red() -> Pen {
    Pen::color(named_color("red").unwrap())
}
fn blue() -> Pen {
    Pen::color(named_color("blue").unwrap())
}

fn is_reddish(c: (u8, u8, u8)) -> bool {
    c.0 > 150 && c.2 < 100
}
fn is_bluish(c: (u8, u8, u8)) -> bool {
    c.2 > 150 && c.0 < 100
}

#[test]
fn nearer_surface_hides_farther_in_both_orders_and_views() {
    for kind in [ProjectionKind::Orthographic, ProjectionKind::Perspective] {
        for camera_z in [10.0, -10.0] {
            for red_first in [true, false] {
                let mut pic = Picture::new();
                pic.set_size(200.0, 200.0);
                pic.projection = Projection {
                    kind,
                    camera: Vec3::new(0.0, 0.0, camera_z),
                    up: Vec3::Y,
                    target: Vec3::ZERO,
                };
                // Red at z = +0.5, blue at z = -0.5; unlit so colours are exact.
                let draws = [(patch(0.5), red()), (patch(-0.5), blue())];
                let order: Vec<usize> = if red_first { vec![0, 1] } else { vec![1, 0] };
                for i in order {
                    pic.draw_surface(&draws[i].0, &draws[i].1, None, false);
                }
                let pm = pic.render().unwrap();
                let c = centre(&pm);
                if camera_z > 0.0 {
                    assert!(
                        is_reddish(c),
                        "{kind:?} from +z, red_first={red_first}: {c:?}"
                    );
                } else {
                    assert!(
                        is_bluish(c),
                        "{kind:?} from -z, red_first={red_first}: {c:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn nearer_surface_hides_a_curve_behind_it_and_not_one_in_front() {
    for camera_z in [10.0, -10.0] {
        for curve_first in [true, false] {
            let mut pic = Picture::new();
            pic.set_size(200.0, 200.0);
            pic.projection =
                Projection::orthographic(Vec3::new(0.0, 0.0, camera_z)).with_up(Vec3::Y);
            let thick_green = Pen::color(named_color("green").unwrap()) + Pen::width(6.0);
            let curve = Path3::from_nodes(
                vec![Vec3::new(-0.8, 0.0, 1.0), Vec3::new(0.8, 0.0, 1.0)],
                Join::Straight,
            );
            if curve_first {
                pic.draw_path3(&curve, &thick_green, ArrowSpec::NONE);
            }
            pic.draw_surface(&patch(0.0), &blue(), None, false);
            if !curve_first {
                pic.draw_path3(&curve, &thick_green, ArrowSpec::NONE);
            }
            let c = centre(&pic.render().unwrap());
            if camera_z > 0.0 {
                assert!(c.1 > 150 && c.2 < 100, "curve in front must show: {c:?}");
            } else {
                assert!(is_bluish(c), "curve behind must be hidden: {c:?}");
            }
        }
    }
}

fn mirror_difference(pm: &Pixmap) -> f64 {
    let (w, h) = (pm.width(), pm.height());
    let mut total = 0.0;
    for y in 0..h {
        for x in 0..w {
            let a = rgb_at(pm, x, y);
            let b = rgb_at(pm, w - 1 - x, y);
            total += (a.0 as f64 - b.0 as f64).abs()
                + (a.1 as f64 - b.1 as f64).abs()
                + (a.2 as f64 - b.2 as f64).abs();
        }
    }
    total / (w * h) as f64
}

#[test]
fn symmetric_scene_renders_symmetric() {
    let mut pic = Picture::new();
    pic.set_size(240.0, 240.0);
    // Camera on the y-z plane looking at the origin: the scene is symmetric under x -> -x.
    pic.projection = Projection::perspective(Vec3::new(0.0, -6.0, 3.0));
    let s = Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x, uv.y, 0.5 * (uv.x * uv.x - uv.y * uv.y))),
        Vec2::new(-1.0, -1.0),
        Vec2::new(1.0, 1.0),
        16,
        16,
    )
    .unwrap();
    pic.draw_surface(
        &s,
        &Pen::color(named_color("lightgray").unwrap()),
        Some(&Pen::default()),
        false,
    );
    let circle = Path3::from_nodes(
        vec![
            Vec3::new(1.2, 0.0, 0.0),
            Vec3::new(0.0, 1.2, 0.0),
            Vec3::new(-1.2, 0.0, 0.0),
            Vec3::new(0.0, -1.2, 0.0),
        ],
        Join::Smooth,
    )
    .close(Join::Smooth);
    pic.draw_path3(&circle, &(red() + Pen::width(1.5)), ArrowSpec::NONE);
    pic.dot3(Vec3::new(0.0, 0.0, 1.0), &blue());
    let pm = pic.render().unwrap();
    let d = mirror_difference(&pm);
    assert!(d < 4.0, "mean mirror difference {d}");
    // And an asymmetric scene is detected as such (the test has teeth).
    let mut asym = pic.clone();
    // A pen's explicit width is the dot's diameter (Asymptote's dotsize).
    asym.dot3(Vec3::new(1.0, 0.0, 0.0), &(blue() + Pen::width(48.0)));
    assert!(mirror_difference(&asym.render().unwrap()) > d + 0.5);
}

#[test]
fn size_fits_keeping_aspect() {
    for (w, h) in [(400.0, 400.0), (300.0, 120.0), (120.0, 300.0)] {
        let mut pic = Picture::new();
        pic.set_size(w, h);
        // A wide 2-D picture: 4 × 1 units.
        let rect = Path2::from_nodes(
            vec![
                Vec2::new(0.0, 0.0),
                Vec2::new(4.0, 0.0),
                Vec2::new(4.0, 1.0),
                Vec2::new(0.0, 1.0),
            ],
            Join::Straight,
        )
        .close(Join::Straight);
        pic.draw_path2(&rect, &Pen::default(), ArrowSpec::NONE);
        let pm = pic.render().unwrap();
        // The size asked for is in bp; the image has px_per_bp pixels a bp.
        let k = pic.px_per_bp();
        let (pw, ph) = (pm.width() as f64 / k, pm.height() as f64 / k);
        assert!(pw <= w && ph <= h, "{pw}x{ph} within {w}x{h}");
        assert!(pw == w || ph == h, "{pw}x{ph} touches {w}x{h}");
        // Aspect roughly 4:1 (margins and line width aside).
        assert!((pw / ph - 4.0).abs() < 0.6 || ph == h, "{pw}x{ph}");
        let png = pic.to_png().unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
    // 3-D too.
    let mut pic = Picture::new();
    pic.set_size(300.0, 200.0);
    pic.draw_path3(
        &Path3::from_nodes(
            vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 1.0)],
            Join::Smooth,
        ),
        &Pen::default(),
        ArrowSpec::end(),
    );
    let pm = pic.render().unwrap();
    let k = pic.px_per_bp() as u32;
    assert!(pm.width() <= 300 * k && pm.height() <= 200 * k);
    assert!(pm.width() == 300 * k || pm.height() == 200 * k);
}

/// Ink pixels (darker than mid-grey): (count, mean y, min x, max x).
fn ink(pm: &Pixmap) -> Vec<(u32, u32)> {
    let mut v = Vec::new();
    for y in 0..pm.height() {
        for x in 0..pm.width() {
            let c = rgb_at(pm, x, y);
            if (c.0 as u32 + c.1 as u32 + c.2 as u32) < 3 * 128 {
                v.push((x, y));
            }
        }
    }
    v
}

fn label_picture(s: &str) -> Pixmap {
    let mut pic = Picture::new();
    pic.set_unitsize(1.0);
    pic.label2(s, Vec2::ZERO, Vec2::ZERO, &Pen::font_size(40.0));
    pic.render().unwrap()
}

#[test]
fn tex_subscript_sits_lower_than_plain_text() {
    let tex = label_picture("$P_0$");
    let plain = label_picture("P0");
    // Find the ink of the right half (the "0") relative to the top of the "P".
    let lowest = |pm: &Pixmap| ink(pm).iter().map(|p| p.1).max().unwrap() as i64;
    let highest = |pm: &Pixmap| ink(pm).iter().map(|p| p.1).min().unwrap() as i64;
    // In "P0" the 0 and P share the baseline; in "$P_0$" the 0 hangs below it.
    let (t_top, t_bot) = (highest(&tex), lowest(&tex));
    let (p_top, p_bot) = (highest(&plain), lowest(&plain));
    let tex_extent = t_bot - t_top;
    let plain_extent = p_bot - p_top;
    assert!(
        tex_extent > plain_extent + 3,
        "subscript extends below: {tex_extent} vs {plain_extent}"
    );
    // The right-most ink column's average height is lower (larger y) than the left-most's.
    let col_mean = |pm: &Pixmap, right: bool| {
        let v = ink(pm);
        let xs: Vec<u32> = v.iter().map(|p| p.0).collect();
        let (lo, hi) = (*xs.iter().min().unwrap(), *xs.iter().max().unwrap());
        let cut = lo + (hi - lo) * 3 / 4;
        let sel: Vec<f64> = v
            .iter()
            .filter(|p| {
                if right {
                    p.0 >= cut
                } else {
                    p.0 < lo + (hi - lo) / 4
                }
            })
            .map(|p| p.1 as f64)
            .collect();
        sel.iter().sum::<f64>() / sel.len() as f64
    };
    assert!(col_mean(&tex, true) > col_mean(&tex, false) + 5.0);
    assert!((col_mean(&plain, true) - col_mean(&plain, false)).abs() < 5.0);
}

#[test]
fn tex_greek_is_one_letter_italic_in_math_upright_in_text() {
    let a = label_picture(r"$\theta$");
    // Outside `$…$` LaTeX would stop ("Missing $ inserted"); DQ sets the letter, upright.
    let b = label_picture(r"\theta");
    assert!(
        b.width() < a.width() * 3 / 2,
        "one glyph, not six letters: {} vs {}",
        a.width(),
        b.width()
    );
    assert!(!ink(&a).is_empty());
    assert_ne!(ink(&a), ink(&b));
    let c = label_picture(r"$\omega$");
    assert_ne!(ink(&a), ink(&c));
}

/// Distinct colours (channels quantised to 1/64) among pixels well inside the ink, that
/// is, with no background pixel within two pixels (anti-aliased silhouettes excluded).
fn distinct_interior_colours(pm: &Pixmap) -> usize {
    let mut counts = std::collections::HashMap::new();
    let (w, h) = (pm.width() as i64, pm.height() as i64);
    let white = |x: i64, y: i64| {
        x < 0
            || y < 0
            || x >= w
            || y >= h
            || rgb_at(pm, x as u32, y as u32).0 > 250 && rgb_at(pm, x as u32, y as u32).2 > 250
    };
    for y in 0..h {
        for x in 0..w {
            if (-2..=2).any(|dy| (-2..=2).any(|dx| white(x + dx, y + dy))) {
                continue;
            }
            let c = rgb_at(pm, x as u32, y as u32);
            *counts
                .entry((c.0 >> 2, c.1 >> 2, c.2 >> 2))
                .or_insert(0usize) += 1;
        }
    }
    counts.values().filter(|&&n| n >= 10).count()
}

fn helicoid(nu: usize, nv: usize) -> Surface {
    Surface::from_fn::<()>(
        |uv| Ok(Vec3::new(uv.x * uv.y.cos(), uv.x * uv.y.sin(), 0.3 * uv.y)),
        Vec2::new(-1.0, 0.0),
        Vec2::new(1.0, 2.0 * std::f64::consts::PI),
        nu,
        nv,
    )
    .unwrap()
}

#[test]
fn lit_surfaces_are_shaded_unlit_are_flat() {
    let mut lit = Picture::new();
    lit.set_size(200.0, 200.0);
    lit.draw_surface(
        &helicoid(10, 40),
        &Pen::color(named_color("lightgray").unwrap()),
        None,
        true,
    );
    let n_lit = distinct_interior_colours(&lit.render().unwrap());
    assert!(n_lit >= 15, "lit helicoid shows {n_lit} shades");
    let mut flat = Picture::new();
    flat.set_size(200.0, 200.0);
    flat.draw_surface(
        &helicoid(10, 40),
        &Pen::color(named_color("lightgray").unwrap()),
        None,
        false,
    );
    let n_flat = distinct_interior_colours(&flat.render().unwrap());
    assert_eq!(n_flat, 1, "unlit shows one shade");
    // A sphere too.
    let sphere = Surface::from_fn::<()>(
        |uv| {
            Ok(Vec3::new(
                uv.y.cos() * uv.x.cos(),
                uv.y.cos() * uv.x.sin(),
                uv.y.sin(),
            ))
        },
        Vec2::new(0.0, -1.5),
        Vec2::new(6.3, 1.5),
        24,
        12,
    )
    .unwrap();
    let mut sp = Picture::new();
    sp.set_size(150.0, 150.0);
    sp.draw_surface(
        &sphere,
        &Pen::color(named_color("white").unwrap()),
        None,
        true,
    );
    let pm = sp.render().unwrap();
    let y = pm.height() / 2;
    let shades: HashSet<(u8, u8, u8)> = (0..pm.width()).map(|x| rgb_at(&pm, x, y)).collect();
    assert!(shades.len() > 10, "{}", shades.len());
    assert!(distinct_interior_colours(&pm) > 10);
}

#[test]
fn transparent_surface_lets_the_back_show_through() {
    let mut pic = Picture::new();
    pic.set_size(200.0, 200.0);
    pic.projection = Projection::orthographic(Vec3::new(0.0, 0.0, 10.0)).with_up(Vec3::Y);
    pic.draw_surface(&patch(0.5), &(red() + Pen::opacity(0.5)), None, false);
    pic.draw_surface(&patch(-0.5), &blue(), None, false);
    let c = centre(&pic.render().unwrap());
    assert!(c.0 > 80 && c.2 > 80 && c.1 < 60, "{c:?}");
}

#[test]
fn degenerate_input_is_an_error_naming_the_item_not_a_panic() {
    let mut pic = Picture::new();
    assert!(pic.is_empty());
    // An empty picture renders (to one pixel).
    let pm = pic.render().unwrap();
    assert!(pm.width() >= 1);
    let nan = f64::NAN;
    // Each fault alone, after a good item, is refused with its item and its place.
    let good = |pic: &mut Picture| {
        pic.draw_path3(
            &Path3::from_nodes(vec![Vec3::ZERO, Vec3::X], Join::Straight),
            &Pen::default(),
            ArrowSpec::NONE,
        )
    };
    let refused = |add: &dyn Fn(&mut Picture), words: &[&str]| {
        let mut pic = Picture::new();
        good(&mut pic);
        add(&mut pic);
        let err = pic.render().expect_err(words[0]);
        let svg = pic.to_svg().expect_err(words[0]);
        let pdf = pic.to_pdf().expect_err(words[0]);
        assert_eq!(err, svg);
        assert_eq!(err, pdf);
        assert_eq!(err.failure, Failure::Picture);
        for w in words {
            assert!(err.message.contains(w), "{:?} lacks {w:?}", err.message);
        }
    };
    refused(
        &|p| {
            p.draw_path3(
                &Path3::from_nodes(
                    vec![Vec3::X, Vec3::Y, Vec3::new(f64::INFINITY, 1.0, 0.0)],
                    Join::Smooth,
                ),
                &Pen::default(),
                ArrowSpec::both(),
            )
        },
        &[
            "2nd 3-D item drawn (a path)",
            "point 3 of the path's 3 is infinite",
        ],
    );
    refused(
        &|p| {
            p.draw_path2(
                &Path2::from_nodes(vec![Vec2::new(nan, nan)], Join::Straight),
                &Pen::default(),
                ArrowSpec::end(),
            )
        },
        &["1st 2-D item drawn (a path)", "is NaN: (NaN, NaN)"],
    );
    refused(
        &|p| p.dot3(Vec3::new(nan, 1.0, 1.0), &Pen::default()),
        &["(a dot)", "(NaN, 1, 1) is NaN"],
    );
    refused(
        &|p| p.label3("x", Vec3::new(1e300, 0.0, 0.0), Vec2::ZERO, &Pen::default()),
        &["(a label)", "too far out"],
    );
    refused(
        &|p| {
            p.draw_surface(
                &Surface {
                    nu: 3,
                    nv: 3,
                    points: vec![Vec3::ZERO; 5],
                    ..Surface::default()
                },
                &Pen::default(),
                None,
                true,
            )
        },
        &["(a surface)", "5 points for a grid of 4 × 4"],
    );
    refused(
        &|p| p.dot2(Vec2::ZERO, &Pen::width(1e9)),
        &["(a dot)", "line width of 1e9 bp"],
    );
    refused(
        &|p| p.label2("x", Vec2::ZERO, Vec2::ZERO, &Pen::font_size(-3.0)),
        &["(a label)", "font size of -3 bp"],
    );
    // A projection with a NaN camera.
    refused(
        &|p| p.projection = Projection::perspective(Vec3::new(nan, 1.0, 1.0)),
        &["projection's camera (NaN, 1, 1) is NaN"],
    );
    // Sizes outside 8 to 10,000 pixels.
    for (w, h) in [(0.0, -5.0), (nan, 1e12), (400.0, 10_001.0)] {
        refused(
            &|p| p.set_size(w, h),
            &["cannot fit a picture", "from 8 to 10000"],
        );
    }
    // Degenerate but drawable: a one-point path, coincident smooth nodes, a zero width.
    pic.draw_path3(
        &Path3::point(Vec3::ZERO),
        &Pen::width(0.0),
        ArrowSpec::end(),
    );
    pic.draw_path3(
        &Path3::from_nodes(vec![Vec3::ZERO, Vec3::ZERO], Join::Smooth),
        &Pen::default(),
        ArrowSpec::end(),
    );
    let _ = pic.render().unwrap();
    // Points behind a perspective camera are skipped while some are in front...
    pic.draw_path3(
        &Path3::from_nodes(
            vec![Vec3::new(10.0, 8.0, 4.0), Vec3::new(20.0, 16.0, 8.0)],
            Join::Straight,
        ),
        &Pen::default(),
        ArrowSpec::NONE,
    );
    let _ = pic.render().unwrap();
    // ... and when none is, that is the error.
    let mut behind = Picture::new();
    behind.draw_path3(
        &Path3::from_nodes(
            vec![Vec3::new(10.0, 8.0, 4.0), Vec3::new(20.0, 16.0, 8.0)],
            Join::Straight,
        ),
        &Pen::default(),
        ArrowSpec::NONE,
    );
    behind.dot3(Vec3::new(5.0, 4.0, 2.0), &Pen::default());
    let err = behind.render().unwrap_err();
    assert!(
        err.message.contains("behind the camera at (5, 4, 2)"),
        "{err}"
    );
    // Seen orthographically, the same points are in front.
    behind.projection = Projection::orthographic(Vec3::new(5.0, 4.0, 2.0));
    let _ = behind.render().unwrap();
    pic.draw_path2(
        &Path2::from_nodes(vec![Vec2::ZERO, Vec2::new(1.0, 1.0)], Join::Straight),
        &Pen::default(),
        ArrowSpec::NONE,
    );
    pic.set_unitsize(1e9);
    let err = pic.render().unwrap_err();
    assert!(err.message.contains("too large"), "{err}");
    pic.clear();
    assert!(pic.is_empty());
    // Nullpen draws nothing.
    pic.draw_path2(
        &Path2::from_nodes(vec![Vec2::ZERO, Vec2::new(1.0, 1.0)], Join::Straight),
        &Pen::null(),
        ArrowSpec::NONE,
    );
    assert!(pic.is_empty());
}

#[test]
fn arrows_labels_dots_and_dashes_leave_ink() {
    let mut pic = Picture::new();
    pic.set_size(300.0, 300.0);
    pic.axes3(
        ["$x$", "$y$", "$z$"],
        Vec3::ZERO,
        Vec3::new(1.0, 1.0, 1.0),
        &Pen::default(),
        ArrowSpec::end(),
    );
    pic.draw_path3(
        &Path3::from_nodes(vec![Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0)], Join::Straight),
        &Pen::line(LineType::Dashed),
        ArrowSpec::NONE,
    );
    pic.dot3(Vec3::new(1.0, 1.0, 1.0), &red());
    pic.label2(
        "$\\alpha$",
        Vec2::new(0.0, 0.0),
        Vec2::new(1.0, 1.0),
        &Pen::default(),
    );
    let pm = pic.render().unwrap();
    assert!(ink(&pm).len() > 100);
}

/// Writes sample pictures for eyeballing (`cargo test --test render_pixels -- --ignored`).
#[test]
#[ignore]
fn write_samples() {
    let dir = std::env::temp_dir().join("dq-render-samples");
    std::fs::create_dir_all(&dir).unwrap();
    label_picture("$P_0$ and P0, $\\theta^2_{ij}$, $\\mathbf{v}\\times w'$, $90^\\circ$")
        .save_png(dir.join("label.png"))
        .unwrap();
    let mut pic = Picture::new();
    pic.draw_surface(
        &helicoid(30, 100),
        &Pen::color(named_color("lightgray").unwrap()),
        Some(&(Pen::color(named_color("gray").unwrap()) + Pen::width(0.25))),
        true,
    );
    for k in 0..80 {
        let t = k as f64 / 80.0 * 2.0 * std::f64::consts::PI;
        let p = Path3::from_nodes(
            vec![
                Vec3::new(-t.cos(), -t.sin(), 0.3 * t),
                Vec3::new(t.cos(), t.sin(), 0.3 * t),
            ],
            Join::Straight,
        );
        pic.draw_path3(
            &p,
            &Pen::color(named_color("heavyblue").unwrap()),
            ArrowSpec::NONE,
        );
    }
    pic.axes3(
        ["$x$", "$y$", "$z$"],
        Vec3::ZERO,
        Vec3::new(1.5, 1.5, 2.5),
        &Pen::default(),
        ArrowSpec::end(),
    );
    pic.label3(
        "$\\omega_1$",
        Vec3::new(0.0, 0.0, 2.0),
        Vec2::new(1.0, 0.0),
        &Pen::default(),
    );
    let mut two = Picture::new();
    two.set_size(300.0, 200.0);
    let g = Path2::from_nodes(
        vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(2.0, 0.0),
            Vec2::new(3.0, 1.0),
        ],
        Join::Smooth,
    );
    two.draw_path2(&g, &(red() + Pen::width(1.0)), ArrowSpec::end());
    two.draw_path2(&g, &Pen::line(LineType::Dashed), ArrowSpec::NONE);
    two.draw_path2(
        &Path2::from_nodes(
            vec![Vec2::new(0.0, -0.3), Vec2::new(3.0, -0.3)],
            Join::Straight,
        ),
        &(Pen::line(LineType::Dotted) + Pen::width(2.0)),
        ArrowSpec::both(),
    );
    for (i, &n) in g.nodes.iter().enumerate() {
        two.dot2(n, &blue());
        two.label2(
            &format!("$z_{i}$"),
            n,
            Vec2::new(0.0, if i % 2 == 0 { -1.0 } else { 1.0 }),
            &Pen::default(),
        );
    }
    two.render().unwrap().save_png(dir.join("two.png")).unwrap();
    let mut plain = Picture::new();
    plain.set_size(300.0, 300.0);
    plain.draw_surface(
        &helicoid(30, 100),
        &Pen::color(named_color("lightgray").unwrap()),
        None,
        true,
    );
    plain
        .render()
        .unwrap()
        .save_png(dir.join("plain.png"))
        .unwrap();
    let t0 = std::time::Instant::now();
    let pm = pic.render().unwrap();
    println!("helicoid 3000 quads + 80 curves: {:?}", t0.elapsed());
    pm.save_png(dir.join("helicoid.png")).unwrap();
}

#[test]
fn nearer_curve_hides_farther_curve_and_2d_draws_over_3d() {
    for camera_z in [10.0, -10.0] {
        for red_first in [true, false] {
            let mut pic = Picture::new();
            pic.set_size(100.0, 100.0);
            pic.projection =
                Projection::orthographic(Vec3::new(0.0, 0.0, camera_z)).with_up(Vec3::Y);
            let a = Path3::from_nodes(
                vec![Vec3::new(-1.0, 0.0, 0.5), Vec3::new(1.0, 0.0, 0.5)],
                Join::Straight,
            );
            let b = Path3::from_nodes(
                vec![Vec3::new(0.0, -1.0, -0.5), Vec3::new(0.0, 1.0, -0.5)],
                Join::Straight,
            );
            let (r, bl) = (red() + Pen::width(8.0), blue() + Pen::width(8.0));
            if red_first {
                pic.draw_path3(&a, &r, ArrowSpec::NONE);
                pic.draw_path3(&b, &bl, ArrowSpec::NONE);
            } else {
                pic.draw_path3(&b, &bl, ArrowSpec::NONE);
                pic.draw_path3(&a, &r, ArrowSpec::NONE);
            }
            let c = centre(&pic.render().unwrap());
            if camera_z > 0.0 {
                assert!(is_reddish(c), "{c:?}");
            } else {
                assert!(is_bluish(c), "{c:?}");
            }
        }
    }
    // 2-D content is drawn over the projected 3-D content.
    let mut pic = Picture::new();
    pic.set_size(100.0, 100.0);
    pic.projection = Projection::orthographic(Vec3::new(0.0, 0.0, 10.0)).with_up(Vec3::Y);
    pic.dot2(Vec2::ZERO, &(red() + Pen::width(4.0)));
    pic.draw_surface(&patch(0.0), &blue(), None, false);
    assert!(is_reddish(centre(&pic.render().unwrap())));
}
