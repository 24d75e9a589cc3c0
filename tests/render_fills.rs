//! `fill`, `filldraw` and `unfill` of 2-D paths: the area a fill covers in the PNG and in the
//! PDF (drawn by pdftoppm when it is installed), the fitting of filled areas, the nonzero
//! winding rule, and the errors of bad arguments to them and to the shapes and
//! `intersectionpoints`.

use std::path::PathBuf;
use std::process::Command;
use tiny_skia::Pixmap;

#[path = "support/pictures.rs"]
mod pictures;
use pictures::{area_over_box, error_of, run};

const DISC: &str = "size(200); fill(unitcircle, black);";

#[test]
fn a_filled_unit_circle_covers_a_quarter_pi_of_its_box_in_the_png() {
    let pm = run(DISC).picture().render().unwrap();
    let r = area_over_box(&pm);
    let want = std::f64::consts::FRAC_PI_4;
    assert!((r / want - 1.0).abs() < 0.01, "{r} vs {want}");
    // The square of the same size covers all of its box (the measure is not always π/4).
    let square = run("size(200); fill(unitsquare, black);")
        .picture()
        .render()
        .unwrap();
    assert!((area_over_box(&square) - 1.0).abs() < 0.01);
}

#[test]
fn a_filled_unit_circle_covers_a_quarter_pi_of_its_box_in_the_pdf() {
    let installed = Command::new("pdftoppm")
        .arg("-v")
        .output()
        .is_ok_and(|o| o.status.success() || !o.stderr.is_empty());
    if !installed {
        println!(
            "a_filled_unit_circle_covers_a_quarter_pi_of_its_box_in_the_pdf: NOT RUN: no pdftoppm"
        );
        return;
    }
    let d: PathBuf = std::env::temp_dir().join(format!("dq-fills-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let pdf = d.join("disc.pdf");
    std::fs::write(&pdf, run(DISC).picture().to_pdf().unwrap()).unwrap();
    let status = Command::new("pdftoppm")
        .args(["-png", "-r", "144", "-singlefile"])
        .arg(&pdf)
        .arg(d.join("disc"))
        .status()
        .unwrap();
    assert!(status.success());
    let pm = Pixmap::load_png(d.join("disc.png")).unwrap();
    let r = area_over_box(&pm);
    let want = std::f64::consts::FRAC_PI_4;
    assert!((r / want - 1.0).abs() < 0.01, "{r} vs {want}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_svg_fills_the_outline_with_the_pen_colour() {
    let svg = run("fill(unitcircle, red);").picture().to_svg().unwrap();
    let filled = svg
        .lines()
        .filter(|l| l.starts_with("<path") && l.contains("fill=\"#ff0000\""))
        .count();
    assert_eq!(filled, 1, "{svg}");
}

/// A fill counts in the picture's extent as its outline drawn does: alone, and beyond a
/// line drawn along its bottom side.
#[test]
fn fitting_includes_filled_areas() {
    let size = |code: &str| {
        let pm = run(code).picture().render().unwrap();
        (pm.width(), pm.height())
    };
    let filled = size("size(200); fill(box((0,0),(4,1)), black);");
    let drawn = size("size(200); draw(box((0,0),(4,1)), black);");
    assert_eq!(filled.0, drawn.0);
    assert!(filled.1.abs_diff(drawn.1) <= 2, "{filled:?} vs {drawn:?}");
    let (w, h) = size("size(200); draw((0,0)--(4,0)); fill(box((0,0),(4,4)), gray(0.5));");
    assert!(w.abs_diff(h) <= 4, "{w} × {h}");
}

/// Nonzero winding, asy's default: a path around the centre twice fills its inner loop,
/// and a square inside a clockwise square (winding 0 inside) stays white.
#[test]
fn fills_follow_the_nonzero_winding_rule() {
    let white_centre = |code: &str| {
        let pm = run(code).picture().render().unwrap();
        let p = pm.pixel(pm.width() / 2, pm.height() / 2).unwrap();
        p.red() > 200
    };
    assert!(!white_centre("size(100); fill(box((-2,-2),(2,2)), black);"));
    // One path: counterclockwise outside, then clockwise inside, so the hole is left.
    let opposite = "size(100); fill((-2,-2)--(2,-2)--(2,2)--(-2,2)--(-2,-2)--(-1,-1)--(-1,1)--(1,1)--(1,-1)--(-1,-1)--cycle, black);";
    assert!(white_centre(opposite), "opposite windings cancel");
    let same = "size(100); fill((-2,-2)--(2,-2)--(2,2)--(-2,2)--(-2,-2)--(-1,-1)--(1,-1)--(1,1)--(-1,1)--(-1,-1)--cycle, black);";
    assert!(!white_centre(same), "the same winding twice is inside");
}

#[test]
fn filldraw_fills_then_draws_and_unfill_clears() {
    let code =
        "size(100); filldraw(unitcircle, red, blue+linewidth(4)); unfill(circle((0,0), 0.5));";
    let pm = run(code).picture().render().unwrap();
    let at = |x: u32, y: u32| {
        let p = pm.pixel(x, y).unwrap().demultiply();
        (p.red(), p.green(), p.blue())
    };
    let (w, h) = (pm.width(), pm.height());
    assert_eq!(at(w / 2, h / 2), (255, 255, 255), "unfilled centre");
    let ring = at(w / 2 + w * 3 / 8, h / 2);
    assert!(ring.0 > 200 && ring.2 < 60, "red between: {ring:?}");
    let top = (0..h).find(|&y| at(w / 2, y) != (255, 255, 255)).unwrap();
    let edge = at(w / 2, top + 3);
    assert!(
        edge.2 > 200 && edge.0 < 60,
        "the blue outline on top: {edge:?}"
    );
}

#[test]
fn bad_arguments_are_spanned_errors() {
    let open = error_of("fill((0,0)--(1,0)--(1,1));");
    assert!(
        open.contains("not cyclic") && open.contains("--cycle"),
        "{open}"
    );
    assert!(open.contains("picture.asy:1"), "spanned: {open}");
    let unfill = error_of("unfill((0,0)--(1,1));");
    assert!(
        unfill.contains("unfill") && unfill.contains("--cycle"),
        "{unfill}"
    );
    for (code, words) in [
        ("circle((0,0), inf - inf);", "radius"),
        ("circle((0,0), inf);", "radius"),
        ("ellipse((inf - inf, 0), 1, 2);", "ellipse"),
        ("arc((0,0), 1, 0, inf);", "angle"),
        ("arc((0,0), (0,0), (1,0));", "centre"),
        ("polygon(0);", "between 1 and"),
        ("polygon(-3);", "between 1 and"),
        ("box((0,0), (inf,1));", "box"),
        ("path e; intersectionpoints(e, unitcircle);", "empty"),
        (
            "intersectionpoints((0,0)--(inf,1), unitcircle);",
            "intersectionpoints",
        ),
        ("fill(box((0,0),(1,1)), rgb(2,0,0));", "rgb"),
        // A circle traced 31 times meets itself all along: stopped, not a hang.
        (
            "path g = unitcircle; for (int i = 0; i < 30; ++i) g = g--unitcircle; \
             intersectionpoints(g, unitcircle);",
            "share a curved piece",
        ),
    ] {
        let e = error_of(code);
        assert!(e.contains(words), "{code}: {e}");
    }
}
