//! `clip(g)` of a 2-D picture, as Asymptote's: what is drawn before it kept only inside g
//! (nonzero winding), later drawing not clipped, the picture's bounds cut to g's box; in the
//! PNG, and in the PDF and SVG as drawn by pdftoppm and rsvg-convert when they are installed.

use std::path::PathBuf;
use std::process::Command;
use tiny_skia::Pixmap;

#[path = "support/pictures.rs"]
mod pictures;
use pictures::{area_over_box, error_of, ink, run};

/// A square much larger than the unit circle, filled black, clipped to the circle.
const CLIPPED: &str = "size(200); fill(box((-3,-3),(3,3)), black); clip(unitcircle);";

#[test]
fn a_square_clipped_to_the_unit_circle_is_a_disc_the_picture_fits() {
    let pm = run(CLIPPED).picture().render().unwrap();
    let r = area_over_box(&pm);
    let want = std::f64::consts::FRAC_PI_4;
    assert!((r / want - 1.0).abs() < 0.01, "{r} vs {want}");
    // The bounds are cut to the circle's box: the disc fills the 200 bp picture (2 px a bp)
    // but for the margins, as a disc filled alone does.
    let alone = run("size(200); fill(unitcircle, black);")
        .picture()
        .render()
        .unwrap();
    assert_eq!((pm.width(), pm.height()), (alone.width(), alone.height()));
    let ink = ink(&pm);
    let widest = ink
        .iter()
        .map(|r| r.iter().sum::<f64>())
        .fold(0.0, f64::max);
    assert!(widest > 0.95 * pm.width() as f64, "{widest}");
}

#[test]
fn what_is_drawn_after_a_clip_is_not_clipped() {
    // The bounds are the circle's box and then the later square's: (-1,-1)..(2,2).
    let pm = run(&format!("{CLIPPED} fill(box((1,1),(2,2)), black);"))
        .picture()
        .render()
        .unwrap();
    let ink = ink(&pm);
    let (w, h) = (pm.width() as usize, pm.height() as usize);
    assert_eq!(w, h);
    // A unit is w/3 px; user (x, y) → pixel (w (x + 1)/3, h (2 − y)/3), up to the margins.
    let at = |x: f64, y: f64| {
        ink[((2.0 - y) / 3.0 * h as f64) as usize][((x + 1.0) / 3.0 * w as f64) as usize]
    };
    assert!(at(1.5, 1.5) > 0.99, "the later square is drawn whole");
    assert!(at(0.0, 0.0) > 0.99, "the disc's centre");
    assert!(
        at(0.9, 0.9) < 0.01,
        "the clipped square's corner is cut away"
    );
    assert!(at(-0.9, 0.9) < 0.01);
}

#[test]
fn a_clip_keeps_the_nonzero_inside_of_a_star() {
    // The pentagram through every second vertex of a pentagon winds twice around its centre:
    // nonzero keeps the centre (even-odd would cut it out).
    let pm = run("size(200); fill(box((-2,-2),(2,2)), black);
         pair v(int k) { return dir(90 + 144 * k); }
         clip(v(0)--v(1)--v(2)--v(3)--v(4)--cycle);")
    .picture()
    .render()
    .unwrap();
    let ink = ink(&pm);
    let (w, h) = (pm.width() as usize, pm.height() as usize);
    assert!(ink[h / 2][w / 2] > 0.99, "the centre is kept");
    // The star's area over its box: ten triangles (O, a tip, the next inner vertex), the
    // inner vertices at radius sin 18°/sin 126° (where two chords cross), each triangle's
    // angle at O 36°; the box is 2 cos 18° wide and 1 + cos 36° tall.
    let deg = |a: f64| a.to_radians();
    let inner = deg(18.0).sin() / deg(126.0).sin();
    let area = 10.0 * 0.5 * inner * deg(36.0).sin();
    let boxed = 2.0 * deg(18.0).cos() * (1.0 + deg(36.0).cos());
    let want = area / boxed;
    let total: f64 = ink.iter().flatten().sum();
    let inked = |v: &dyn Fn(usize) -> f64, n: usize| (0..n).filter(|&i| v(i) > 0.5).count() as f64;
    let cols = inked(&|x| (0..h).map(|y| ink[y][x]).fold(0.0, f64::max), w);
    let rows = inked(&|y| ink[y].iter().cloned().fold(0.0, f64::max), h);
    let star = total / (cols * rows);
    assert!((star / want - 1.0).abs() < 0.02, "{star} vs {want}");
}

#[test]
fn a_clip_far_larger_than_the_page_cuts_nothing_it_does_not_reach() {
    // The clip's polygon reaches millions of pixels off the page; the fill stays whole.
    let pm = run("size(200); fill(unitsquare, black); clip(circle((0.5, 0.5), 1e5));")
        .picture()
        .render()
        .unwrap();
    assert!((area_over_box(&pm) - 1.0).abs() < 0.01);
    // And one reaching far off the page on one side still cuts on the other.
    let pm = run("size(200); fill(box((0,0),(2,1)), black); clip((1,-1e6)--(1e6,-1e6)--(1e6,1e6)--(1,1e6)--cycle);")
        .picture()
        .render()
        .unwrap();
    // Only (1,0)..(2,1) is left, a square picture.
    assert_eq!(pm.width(), pm.height());
    assert!((area_over_box(&pm) - 1.0).abs() < 0.02);
}

fn installed(tool: &str, flag: &str) -> bool {
    Command::new(tool)
        .arg(flag)
        .output()
        .is_ok_and(|o| o.status.success() || !o.stderr.is_empty())
}

fn scratch() -> PathBuf {
    let d = std::env::temp_dir().join(format!("dq-clip-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn the_pdf_clips_as_the_png_does() {
    if !installed("pdftoppm", "-v") {
        println!("the_pdf_clips_as_the_png_does: NOT RUN: no pdftoppm");
        return;
    }
    let d = scratch().join("pdf");
    std::fs::create_dir_all(&d).unwrap();
    let pdf = d.join("clip.pdf");
    let mut it = run(&format!("{CLIPPED} fill(box((1,1),(2,2)), black);"));
    std::fs::write(&pdf, it.picture().to_pdf().unwrap()).unwrap();
    let status = Command::new("pdftoppm")
        .args(["-png", "-r", "144", "-singlefile"])
        .arg(&pdf)
        .arg(d.join("clip"))
        .status()
        .unwrap();
    assert!(status.success());
    let from_pdf = Pixmap::load_png(d.join("clip.png")).unwrap();
    let png = it.picture().render().unwrap();
    assert_eq!(
        (from_pdf.width(), from_pdf.height()),
        (png.width(), png.height())
    );
    let (a, b) = (ink(&from_pdf), ink(&png));
    let sum = |v: &Vec<Vec<f64>>| v.iter().flatten().sum::<f64>();
    assert!(
        (sum(&a) / sum(&b) - 1.0).abs() < 0.01,
        "{} vs {}",
        sum(&a),
        sum(&b)
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_svg_puts_what_came_before_in_a_clipped_group() {
    let svg = run(&format!("{CLIPPED} fill(box((1,1),(2,2)), red);"))
        .picture()
        .to_svg()
        .unwrap();
    let group = svg
        .find(r#"<g clip-path="url(#clip1)">"#)
        .expect("a clipped group");
    let end = svg.find("</g>").unwrap();
    let black = svg.find(r##"fill="#000000""##).unwrap();
    let red = svg.find(r##"fill="#ff0000""##).unwrap();
    assert!(group < black && black < end && end < red, "{svg}");
    if !installed("rsvg-convert", "--version") {
        println!("the_svg_puts_what_came_before_in_a_clipped_group: NOT DRAWN: no rsvg-convert");
        return;
    }
    let d = scratch().join("svg");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("c.svg"), run(CLIPPED).picture().to_svg().unwrap()).unwrap();
    let status = Command::new("rsvg-convert")
        .args(["-z", "2", "-o"])
        .arg(d.join("c.png"))
        .arg(d.join("c.svg"))
        .status()
        .unwrap();
    assert!(status.success());
    let r = area_over_box(&Pixmap::load_png(d.join("c.png")).unwrap());
    let want = std::f64::consts::FRAC_PI_4;
    assert!((r / want - 1.0).abs() < 0.01, "{r} vs {want}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn clips_that_cannot_be_are_errors() {
    let e = error_of("draw((0,0)--(1,1)); clip((0,0)--(1,0)--(1,1));");
    assert!(e.contains("clip: the path is not cyclic"), "{e}");
    let e = error_of("import three; draw(O--X); clip(unitcircle);");
    assert!(e.contains("clip: the picture has 3-D items"), "{e}");
    // 3-D drawn after a clip: the output says why it cannot be made.
    let mut it = run("import three; fill(unitcircle, black); clip(unitcircle); draw(O--X);");
    let e = it.picture().render().unwrap_err().message;
    assert!(e.contains("clip cuts 2-D pictures only"), "{e}");
}
