//! Hostile and careless pictures: pens, sizes and coordinates out of range are errors at the
//! call that draws them (never a panic inside tiny-skia), a picture with nothing to show says
//! why, and rendering stops with the run's time and memory limits.

use dq::{Interpreter, Limits};
use std::process::Command;
use std::time::{Duration, Instant};

// The memory limit bounds totals only when the allocator measures them.
#[global_allocator]
static ALLOC: dq::metered::Metered = dq::metered::Metered;

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dq-render-hostile-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

struct Run {
    status: Option<i32>,
    stderr: String,
}

/// `dq -e CODE -o DIR/out.png` in a fresh directory; the picture must not be written.
fn dq(name: &str, code: &str) -> Run {
    let d = scratch(name);
    let out = d.join("out.png");
    let o = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(["-e", code, "-o"])
        .arg(&out)
        .output()
        .expect("dq runs");
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!out.exists(), "{code}: a picture was written");
    assert_eq!(
        std::fs::read_dir(&d).unwrap().count(),
        0,
        "{code}: files left"
    );
    std::fs::remove_dir_all(&d).unwrap();
    Run {
        status: o.status.code(),
        stderr,
    }
}

/// The script fails with exit 1, a runtime error placed at `at` (`line:column`) and `words`.
fn refused(name: &str, code: &str, at: &str, words: &str) {
    let r = dq(name, code);
    assert_eq!(r.status, Some(1), "{code}: {}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{code}: {}", r.stderr);
    assert!(r.stderr.contains("runtime error"), "{code}: {}", r.stderr);
    assert!(
        r.stderr.contains(&format!("<command line>:{at}")),
        "{code}: not placed at {at}: {}",
        r.stderr
    );
    assert!(
        r.stderr.contains(words),
        "{code}: {words:?} missing: {}",
        r.stderr
    );
}

#[test]
fn the_widths_that_crashed_tiny_skia_are_errors_at_their_call() {
    refused(
        "dot",
        "dot((0,0), linewidth(1e9));",
        "1:12",
        "linewidth: a line width of 1e9 bp: widths are from 0 to 1000 bp",
    );
    refused(
        "line",
        "draw((0,0)--(1,1), linewidth(6e8));",
        "1:20",
        "line width of 6e8 bp",
    );
    // `pen + real` makes the pen; drawing with it is the error.
    refused(
        "plus",
        "pen p = red+1e9;\ndraw((0,0)--(1,1), p);",
        "1:9",
        "+: a line width of 1e9 bp",
    );
}

#[test]
fn bad_pens_are_refused_by_every_route() {
    // A NaN width from arithmetic, a negative one, one through the default pen.
    refused(
        "nan",
        "real x = 1e308 * 10; dot((0,0), red + (x - x));",
        "1:33",
        "line width of NaN bp",
    );
    refused(
        "negative",
        "dot((0,0), blue + (-1));",
        "1:1",
        "line width of -1 bp",
    );
    refused(
        "default",
        "currentpen = currentpen + 5000;\ndraw((0,0)--(1,1));",
        "1:14",
        "+: a line width of 5000 bp",
    );
    refused(
        "mesh",
        "triple f(pair p) { return (p.x, p.y, 0); }\n\
         draw(surface(f, (0,0), (1,1), 2, 2), lightgray, red + 2000);",
        "2:49",
        "+: a line width of 2000 bp",
    );
    refused(
        "negwidth",
        "pen p = linewidth(-0.5);",
        "1:9",
        "line width of -0.5 bp",
    );
    refused(
        "font",
        "pen p = fontsize(1e9);",
        "1:9",
        "font size of 1e9 bp",
    );
    refused(
        "fontzero",
        "pen p = fontsize(0);",
        "1:9",
        "font size of 0 bp",
    );
    refused(
        "arrow",
        "draw((0,0)--(1,1), Arrow(1e9));",
        "1:20",
        "arrow head of 1e9 bp",
    );
    refused(
        "arrowneg",
        "draw((0,0)--(1,1), Arrows(-2));",
        "1:20",
        "arrow head of -2 bp",
    );
}

#[test]
fn bad_sizes_are_refused_at_their_call() {
    refused("huge", "size(20000);", "1:1", "from 8 to 10000 bp");
    refused("tiny", "size(400, 3);", "1:1", "a picture 3 bp across");
    refused("unit", "unitsize(0);", "1:1", "0 bp per unit");
    refused("unitinf", "unitsize(1e308 * 10);", "1:1", "inf bp per unit");
}

#[test]
fn a_nan_or_far_point_is_an_error_naming_its_place() {
    refused(
        "nanpath",
        "real x = 1e308 * 10;\ndraw((0,0)--(1,1)--(x-x,1)--(2,2));",
        "2:1",
        "draw: point 3 of the path's 4 is NaN: (NaN, 1)",
    );
    refused(
        "farpath3",
        "draw((0,0,0)--(0,0,1e200));",
        "1:1",
        "point 2 of the path's 2 is too far out",
    );
    refused(
        "infdot",
        "dot((1e308 * 10, 0, 0));",
        "1:1",
        "dot: the point (inf, 0, 0) is infinite",
    );
    refused(
        "nansurface",
        "triple f(pair p) { return (p.x, p.y, p.x == 1 ? 1e308 * 10 - 1e308 * 10 : 0); }\n\
         draw(surface(f, (0,0), (1,1), 2, 2));",
        "2:1",
        "point (2, 0) of the surface's 3 × 3 grid is NaN",
    );
    refused(
        "label",
        "label(\"x\", (1e300, 0));",
        "1:1",
        "label: the point (1e300, 0) is too far out",
    );
    refused(
        "camera",
        "currentprojection = perspective(1e308 * 10, 0, 0);",
        "1:21",
        "perspective: the projection's camera (inf, 0, 0) is infinite",
    );
}

/// Runs `code` in the library and renders it; the rendering error.
fn render_error(code: &str) -> String {
    let mut dq = Interpreter::new();
    dq.run("t.dq", code).unwrap();
    let png = dq.png().expect_err(code);
    let svg = dq.picture().to_svg().expect_err(code);
    assert_eq!(png, svg);
    let pdf = dq.picture().to_pdf().expect_err(code);
    assert_eq!(png, pdf);
    assert_eq!(png.failure, dq::render::Failure::Picture);
    png.message
}

#[test]
fn a_picture_with_nothing_to_show_says_why() {
    // Everything in 3-D behind the perspective camera at (5, 4, 2).
    let e = render_error("draw((10,8,4)--(20,16,8)); dot((6,5,3));");
    assert!(e.contains("behind the camera at (5, 4, 2)"), "{e}");
    // The same from the command line: exit 1, as the script's fault.
    let r = dq("behind", "draw((10,8,4)--(20,16,8));");
    assert_eq!(r.status, Some(1), "{}", r.stderr);
    assert!(r.stderr.contains("behind the camera"), "{}", r.stderr);
    // Labels alone larger than the picture.
    let e = render_error("size(40); label(\"a label wider than forty pixels\", (0,0));");
    assert!(e.contains("cannot fit in 40 × 40 bp"), "{e}");
    // An image too large for its unit size.
    let e = render_error("unitsize(1e6); draw((0,0)--(1,1));");
    assert!(
        e.contains("too large") && e.contains("at most 10000 a side"),
        "{e}"
    );
    // The same pictures, drawable, render.
    let mut dq = Interpreter::new();
    dq.run(
        "ok.dq",
        "draw((10,8,4)--(20,16,8)); dot((0,0,0)); size(400); unitsize(100); draw((0,0)--(1,1));",
    )
    .unwrap();
    assert!(dq.png().is_ok());
}

#[test]
fn a_deeply_nested_label_renders_without_overflowing_the_stack() {
    let mut dq = Interpreter::new();
    dq.run(
        "t.dq",
        "string s = \"{\"; for (int i = 0; i < 20; ++i) s = s + s;\n\
         label(\"$\" + s + \"x^a^a^a$\", (0,0));",
    )
    .unwrap();
    assert!(dq.png().is_ok());
}

/// A picture that takes the renderer seconds: many copies of a fine surface.
const SLOW_PICTURE: &str = "triple f(pair p) { return (p.x, p.y, p.x * p.y); }\n\
     surface s = surface(f, (0, 0), (1, 1), 150, 150);\n\
     for (int i = 0; i < 40; ++i) draw(s, nolight);";

#[test]
fn rendering_stops_at_the_time_limit() {
    let mut dq = Interpreter::new();
    let limit = Duration::from_millis(1000);
    dq.set_limits(Limits {
        timeout: Some(limit),
        ..Limits::default()
    });
    dq.run("slow.dq", SLOW_PICTURE).unwrap();
    let start = Instant::now();
    let err = dq
        .png()
        .expect_err("the picture takes longer than the limit");
    let took = start.elapsed();
    assert!(err.message.contains("time limit"), "{err}");
    assert!(
        took >= limit && took < limit + Duration::from_secs(3),
        "took {took:?}"
    );
    // Written as SVG, the same, and no file is left.
    let d = scratch("svg");
    let start = Instant::now();
    let err = dq.write_picture(&d.join("slow.svg")).unwrap_err();
    assert!(err.message.contains("time limit"), "{err}");
    assert!(start.elapsed() < limit + Duration::from_secs(3));
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
    // And as PDF.
    let start = Instant::now();
    let err = dq.write_picture(&d.join("slow.pdf")).unwrap_err();
    assert!(err.message.contains("time limit"), "{err}");
    assert!(start.elapsed() < limit + Duration::from_secs(3));
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn an_interrupt_stops_rendering() {
    let mut dq = Interpreter::new();
    dq.run("slow.dq", SLOW_PICTURE).unwrap();
    let stop = dq.interrupt_handle();
    let start = Instant::now();
    let interrupter = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(300));
        stop.interrupt();
    });
    let err = dq.png().expect_err("interrupted");
    interrupter.join().unwrap();
    assert_eq!(err.message, "interrupted");
    assert!(
        start.elapsed() < Duration::from_secs(3),
        "{:?}",
        start.elapsed()
    );
}

#[test]
fn many_long_paths_end_at_the_memory_limit() {
    let mut dq = Interpreter::new();
    dq.set_limits(Limits {
        max_memory: Some(64 << 20),
        ..Limits::default()
    });
    let start = Instant::now();
    let err = dq
        .run(
            "paths.dq",
            "pair[] pts; for (int i = 0; i < 1000; ++i) pts.push((i, i % 7));\n\
             path g = graph(pts);\n\
             for (int k = 0; k < 100000; ++k) draw(g);",
        )
        .expect_err("10^5 paths of 1000 points take 1.6 GB");
    let text = dq.render(&err, false);
    assert!(text.contains("memory limit reached"), "{text}");
    assert!(text.contains("paths.dq:3:"), "placed at the draw: {text}");
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
}

#[test]
fn writing_a_pdf_ends_at_the_memory_limit_and_leaves_no_file() {
    let mut dq = Interpreter::new();
    dq.set_limits(Limits {
        max_memory: Some(40 << 20),
        ..Limits::default()
    });
    // 160,000 faces: the surface fits in the budget; drawing it, as PNG or PDF, does not.
    dq.run(
        "faces.dq",
        "triple f(pair p) { return (p.x, p.y, p.x * p.y); }\n\
         draw(surface(f, (0, 0), (1, 1), 400, 400), lightgray);",
    )
    .unwrap();
    let d = scratch("pdf-memory");
    let start = Instant::now();
    let err = dq.write_picture(&d.join("faces.pdf")).unwrap_err();
    assert!(err.message.contains("memory limit reached"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(10));
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
    let png = dq.write_picture(&d.join("faces.png")).unwrap_err();
    assert_eq!(png.message, err.message);
    std::fs::remove_dir_all(&d).unwrap();
}

/// Thin faces meeting at one point, in front of a curve that winds round it: each segment of
/// the curve lies under thousands of faces, which the cut of hidden lines weighs one by one.
const STAR_BEHIND_A_FAN: &str = "size(300, 300);\n\
     currentprojection = orthographic(0, 0.0001, 10);\n\
     triple disc(pair uv) { return (uv.x*cos(uv.y), uv.x*sin(uv.y), 0); }\n\
     for (int d = 0; d < 3; ++d) draw(surface(disc, (0, 0), (1, 2pi), 1, 2000), white, nolight);\n\
     path3 g = (0.01, 0, -0.5);\n\
     for (int k = 1; k < 6000; ++k) { real a = k * 2.39996; g = g -- (0.01*cos(a), 0.01*sin(a), -0.5); }\n\
     draw(g, red);";

#[test]
fn cutting_hidden_lines_stops_at_the_time_limit() {
    let mut dq = Interpreter::new();
    let limit = Duration::from_millis(500);
    dq.set_limits(Limits {
        timeout: Some(limit),
        ..Limits::default()
    });
    dq.run("star.dq", STAR_BEHIND_A_FAN).unwrap();
    let d = scratch("star");
    let start = Instant::now();
    let err = dq.write_picture(&d.join("star.svg")).unwrap_err();
    assert!(err.message.contains("time limit"), "{err}");
    assert!(
        start.elapsed() < limit + Duration::from_secs(3),
        "{:?}",
        start.elapsed()
    );
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
    std::fs::remove_dir_all(&d).unwrap();
}
