//! graph's 2-D axes in pixels: tick marks where the scaled tick value puts them (linear and
//! logarithmic), axes across what is drawn, and the errors of bad arguments. (graph()'s nodes
//! against asy's are `tests/scripts/graphs.asy`; the tick spacing and label texts against
//! asy's are the unit tests of `render::graph_axis`.)

use dq::Interpreter;
use tiny_skia::Pixmap;

fn render(code: &str) -> Pixmap {
    let mut dq = Interpreter::new();
    dq.capture_output();
    if let Err(d) = dq.run("g.asy", code) {
        panic!("{code}\n{}", dq.render(&d, false));
    }
    dq.picture().render().unwrap()
}

fn error_of(code: &str) -> String {
    let mut dq = Interpreter::new();
    dq.capture_output();
    match dq.run("g.asy", code) {
        Ok(()) => match dq.picture().render() {
            Ok(_) => panic!("no error from {code}"),
            Err(e) => e.to_string(),
        },
        Err(d) => dq.render(&d, false),
    }
}

fn dark(pm: &Pixmap, x: u32, y: u32) -> bool {
    let p = pm.pixel(x, y).unwrap().demultiply();
    (p.red() as u32 + p.green() as u32 + p.blue() as u32) < 384
}

/// The row with the most dark pixels (the x axis) and its first and last dark column.
fn axis_row(pm: &Pixmap) -> (u32, u32, u32) {
    let count = |y: u32| (0..pm.width()).filter(|&x| dark(pm, x, y)).count();
    let y = (0..pm.height()).max_by_key(|&y| count(y)).unwrap();
    let xs: Vec<u32> = (0..pm.width()).filter(|&x| dark(pm, x, y)).collect();
    (y, xs[0], *xs.last().unwrap())
}

/// The centres of the runs of dark pixels in row y.
fn runs(pm: &Pixmap, y: u32) -> Vec<f64> {
    let mut out = Vec::new();
    let mut start = None;
    for x in 0..=pm.width() {
        let d = x < pm.width() && dark(pm, x, y);
        match (d, start) {
            (true, None) => start = Some(x),
            (false, Some(s)) => {
                out.push((s + x - 1) as f64 / 2.0);
                start = None;
            }
            _ => {}
        }
    }
    out
}

#[test]
fn ticks_are_at_the_pixels_of_their_values() {
    // An axis from 0 to 4 (drawn nothing else across), ticks every 1 pointing down, no
    // labels: the tick at v is at v/4 of the way along the axis' ink.
    let pm = render(
        "import graph; size(400, 100, IgnoreAspect); draw((0,1)--(4,2), white);\n\
         xaxis(YZero, RightTicks(\"%\", Step=1));",
    );
    let (y, left, right) = axis_row(&pm);
    // The ticks are 2 mm (5.67 bp, 11 px) long: 6 px below the axis they are alone.
    let found = runs(&pm, y + 6);
    let span = right as f64 - left as f64;
    let want: Vec<f64> = (0..=4)
        .map(|v| left as f64 + span * v as f64 / 4.0)
        .collect();
    assert_eq!(found.len(), 5, "{found:?}");
    for (f, w) in found.iter().zip(&want) {
        // Within a pixel, less the round caps (half the 1-pixel line) at the ends.
        assert!(
            (f - w).abs() <= 1.0,
            "tick at {f}, expected {w} ({found:?})"
        );
    }
    // Nothing above the axis: RightTicks point down only.
    assert!(runs(&pm, y - 6).is_empty());
}

#[test]
fn minor_ticks_halve_the_steps_and_ticks_go_both_ways() {
    let pm = render(
        "import graph; size(400, 100, IgnoreAspect); draw((0,1)--(2,2), white);\n\
         xaxis(YZero, Ticks(\"%\", Step=1, step=0.5));",
    );
    let (y, left, right) = axis_row(&pm);
    let span = right as f64 - left as f64;
    // Minor ticks are 1 mm (2.8 bp, 5.7 px) each way: 4 px off the axis all five show.
    for row in [y - 4, y + 4] {
        let found = runs(&pm, row);
        assert_eq!(found.len(), 5, "{found:?}");
        for (k, f) in found.iter().enumerate() {
            let w = left as f64 + span * k as f64 / 4.0;
            assert!((f - w).abs() <= 1.0, "tick at {f}, expected {w}");
        }
    }
    // 8 px off the axis only the major ticks (0, 1, 2) reach.
    assert_eq!(runs(&pm, y + 8).len(), 3);
}

#[test]
fn log_ticks_are_at_the_logarithms_of_their_values() {
    // x from 1 to 1000 on a log scale: majors at 1, 10, 100, 1000 evenly spaced, and the
    // minor tick of 2 at log10(2) of the first decade.
    let pm = render(
        "import graph; size(300, 100, IgnoreAspect); scale(Log, Linear);\n\
         draw(graph(new real[] {1, 1000}, new real[] {1, 2}), white);\n\
         xaxis(YZero, RightTicks(\"%\"));",
    );
    let (y, left, right) = axis_row(&pm);
    let span = right as f64 - left as f64;
    let majors = runs(&pm, y + 8);
    assert_eq!(majors.len(), 4, "{majors:?}");
    for (k, f) in majors.iter().enumerate() {
        let w = left as f64 + span * k as f64 / 3.0;
        assert!((f - w).abs() <= 1.0, "major at {f}, expected {w}");
    }
    let all = runs(&pm, y + 3);
    // 4 majors and 8 minors in each of the 3 decades.
    assert_eq!(all.len(), 4 + 3 * 8, "{all:?}");
    let two = left as f64 + span * 2f64.log10() / 3.0;
    assert!((all[1] - two).abs() <= 1.0, "{} vs {two}", all[1]);
}

#[test]
fn an_axis_without_limits_spans_what_is_drawn() {
    // The curve spans x from -1 to 3; the axis' ink (without ticks) is as wide as the
    // curve's bounding box, 4 units.
    let pm = render(
        "import graph; size(400, 100, IgnoreAspect); draw((-1,1)--(3,2), white);\n\
         xaxis(YZero); draw((-1,0.5)--(3,0.5), white);",
    );
    let (_, left, right) = axis_row(&pm);
    let whole = (right - left) as f64;
    // The picture is most of its 800 pixels wide (less margins and the curve's caps).
    assert!(whole > 700.0, "{whole}");
    // With limits it spans them: half of it.
    let pm = render(
        "import graph; size(400, 100, IgnoreAspect); draw((-1,1)--(3,2), white);\n\
         xaxis(YZero, xmin=0, xmax=2);",
    );
    let (_, left, right) = axis_row(&pm);
    let half = (right - left) as f64;
    assert!((half / whole - 0.5).abs() < 0.01, "{half} of {whole}");
}

#[test]
fn bad_arguments_are_errors_that_say_why() {
    for (code, words) in [
        (
            "import graph; real f(real x) {return x;} graph(f, 0, 1, 0);",
            "between 1 and",
        ),
        (
            "import graph; real f(real x) {return sqrt(-1) + x;} graph(f, 0, 1, 2);",
            "sqrt",
        ),
        (
            "import graph; graph(new real[] {1, 2}, new real[] {1});",
            "same length",
        ),
        (
            "import graph; scale(Log, Linear); real f(real x) {return x;} graph(f, -1, 1);",
            "logarithmic",
        ),
        (
            "import graph; scale(Linear, Log); real f(real x) {return x;} graph(f, -1, 1);",
            "f(-1) = -1",
        ),
        ("import graph; xaxis(YZZero);", "graph3 axis"),
        ("import graph; xaxis(Ticks(extend=true));", "extend"),
        ("import graph; xaxis(Ticks(Step=-1));", "Step"),
        ("import graph; xaxis(Ticks(N=-2));", "N = -2"),
        ("import graph; xlimits(0, 1, Crop);", "Crop"),
        (
            "import graph; scale(Log, Log); xaxis(xmin=-1, xmax=1);",
            "logarithmic",
        ),
        ("import graph; picture p; xaxis(p);", "currentpicture"),
    ] {
        let e = error_of(code);
        assert!(e.contains(words), "{code}: {e}");
    }
}

/// The pixels of a colour (within 60 of it in each channel).
fn count_colour(pm: &Pixmap, rgb: (u8, u8, u8)) -> usize {
    let near = |a: u8, b: u8| (a as i32 - b as i32).abs() < 60;
    (0..pm.height())
        .flat_map(|y| (0..pm.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let p = pm.pixel(x, y).unwrap().demultiply();
            near(p.red(), rgb.0) && near(p.green(), rgb.1) && near(p.blue(), rgb.2)
        })
        .count()
}

#[test]
fn markers_are_drawn_at_every_node_at_their_size_in_bp() {
    // Five filled discs 8 bp across (16 px at 2 px per bp) at the nodes of a graph, on an
    // invisible line: about 5 × π × 8² px² of red.
    let pm = render(
        "import graph; size(300, 100, IgnoreAspect);\n\
         draw(graph(new real[] {0, 1, 2, 3, 4}, new real[] {0, 1, 0, 1, 0}), invisible,\n\
              marker=marker(scale(4)*unitcircle, red, Fill));",
    );
    let red = count_colour(&pm, (255, 0, 0)) as f64;
    let want = 5.0 * std::f64::consts::PI * 64.0;
    assert!((red / want - 1.0).abs() < 0.1, "{red} vs {want}");
    // The same marks are the same size in a picture twice as wide (bp, not user units).
    let wide = render(
        "import graph; size(600, 100, IgnoreAspect);\n\
         draw(graph(new real[] {0, 1, 2, 3, 4}, new real[] {0, 1, 0, 1, 0}), invisible,\n\
              marker=marker(scale(4)*unitcircle, red, Fill));",
    );
    let red2 = count_colour(&wide, (255, 0, 0)) as f64;
    assert!((red2 / red - 1.0).abs() < 0.05, "{red2} vs {red}");
}

#[test]
fn a_legend_shows_each_entry_in_its_pen_beside_the_picture() {
    let code = "import graph; size(200, 100, IgnoreAspect);\n\
         draw((0,0)--(1,1), blue+2bp, legend=\"up\");\n\
         draw((0,1)--(1,0), red+2bp, legend=\"down\");\n";
    let plain = render(code);
    let with = render(&format!("{code}add(legend(), point(E), 20E, UnFill);"));
    // The legend stands right of the drawing: the picture is as high, and the drawing is
    // narrower to leave it room.
    assert_eq!(with.height(), plain.height());
    let right_half = |pm: &Pixmap, rgb| {
        let mut n = 0;
        for y in 0..pm.height() {
            for x in pm.width() / 2..pm.width() {
                let p = pm.pixel(x, y).unwrap().demultiply();
                let near = |a: u8, b: u8| (a as i32 - b as i32).abs() < 60;
                let (r, g, b): (u8, u8, u8) = rgb;
                if near(p.red(), r) && near(p.green(), g) && near(p.blue(), b) {
                    n += 1;
                }
            }
        }
        n
    };
    // Its lines (50 bp, 100 px) and labels in each entry's colour, in the right half.
    assert!(
        right_half(&with, (0, 0, 255)) >= 100,
        "{}",
        right_half(&with, (0, 0, 255))
    );
    assert!(right_half(&with, (255, 0, 0)) >= 100);
    // An empty legend (nothing drawn with legend=) adds nothing.
    let none =
        render("import graph; size(200, 100); draw((0,0)--(1,1)); add(legend(), point(E), 20E);");
    let alone = render("import graph; size(200, 100); draw((0,0)--(1,1));");
    assert_eq!(
        (none.width(), none.height()),
        (alone.width(), alone.height())
    );
}

#[test]
fn legend_and_marker_arguments_are_checked() {
    for (code, words) in [
        ("import graph; legend(perline=0);", "perline"),
        ("import graph; marker(unitcircle, UnFill);", "UnFill"),
        ("import graph; add(legend(), (0,0), (1e5, 0));", "10000 bp"),
        ("import graph; point(E);", "nothing is drawn"),
    ] {
        let e = error_of(code);
        assert!(e.contains(words), "{code}: {e}");
    }
}

/// The dark rows (their indices) of a picture, each with how many dark pixels it has.
fn dark_rows(pm: &Pixmap) -> Vec<(u32, usize)> {
    (0..pm.height())
        .map(|y| (y, (0..pm.width()).filter(|&x| dark(pm, x, y)).count()))
        .filter(|&(_, n)| n > 0)
        .collect()
}

#[test]
fn bottom_top_draws_two_axes_and_yequals_one_where_asked() {
    // BottomTop: a line along the bottom and one along the top of what is drawn.
    let pm = render(
        "import graph; size(200, 100, IgnoreAspect); draw((0,0)--(1,1), white);\n\
         xaxis(BottomTop);",
    );
    let full: Vec<u32> = dark_rows(&pm)
        .into_iter()
        .filter(|&(_, n)| n > 300)
        .map(|(y, _)| y)
        .collect();
    assert!(full.len() >= 2, "{full:?}");
    let (top, bottom) = (full[0], *full.last().unwrap());
    assert!(bottom - top > 150, "{top} {bottom}");
    // yequals(0.5) (and xaxis(YEquals(0.5))): one line half way up.
    for code in ["yequals(0.5);", "xaxis(YEquals(0.5));"] {
        let pm = render(&format!(
            "import graph; size(200, 100, IgnoreAspect); draw((0,0)--(1,1), white); {code}"
        ));
        let rows: Vec<u32> = dark_rows(&pm)
            .into_iter()
            .filter(|&(_, n)| n > 300)
            .map(|(y, _)| y)
            .collect();
        let mid = pm.height() as f64 / 2.0;
        assert!(
            rows.iter().all(|&y| (y as f64 - mid).abs() <= 2.0) && !rows.is_empty(),
            "{code}: {rows:?} of {}",
            pm.height()
        );
    }
}

#[test]
fn xlimits_set_the_span_of_an_axis_without_limits() {
    let width = |code: &str| {
        let pm = render(&format!(
            "import graph; size(400, 100, IgnoreAspect); draw((-1,1)--(3,2), white); {code}"
        ));
        let (_, left, right) = axis_row(&pm);
        (right - left) as f64
    };
    let whole = width("xaxis();");
    let limited = width("xlimits(0, 2); xaxis();");
    assert!((limited / whole - 0.5).abs() < 0.01, "{limited} of {whole}");
    // An infinite end keeps what is drawn: 1 to 3 of -1 to 3.
    let half_open = width("xlimits(1, inf); xaxis();");
    assert!(
        (half_open / whole - 0.5).abs() < 0.01,
        "{half_open} of {whole}"
    );
}

#[test]
fn a_step_that_makes_too_many_ticks_is_an_error_not_a_hang() {
    let e = error_of("import graph; size(100); draw((0,0)--(1,1)); xaxis(Ticks(Step=1e-9));");
    assert!(
        e.contains("Step = 1e-9") && e.contains("at most 10000"),
        "{e}"
    );
    let e = error_of("import graph; size(100); draw((0,0)--(1,1)); xaxis(Ticks(step=1e-12));");
    assert!(e.contains("step = 1e-12"), "{e}");
    // Huge coordinates still give an axis.
    render("import graph; size(100); draw((1e15,0)--(1e15+1,1)); xaxis(Ticks);");
}

#[test]
fn with_both_limits_a_step_too_fine_is_an_error_at_the_call() {
    let e = error_of("import graph;\nxaxis(xmin=0, xmax=1, Ticks(Step=1e-9));");
    assert!(e.contains("g.asy:2") && e.contains("at most 10000"), "{e}");
}

#[test]
fn dot_marks_are_discs_of_the_dot_size() {
    // dot(red + 4bp) marks: discs 4 bp (8 px) across at the five nodes.
    let pm = render(
        "import graph; size(300, 100, IgnoreAspect);\n\
         draw(graph(new real[] {0, 1, 2, 3, 4}, new real[] {0, 1, 0, 1, 0}), invisible,\n\
              marker=dot(red + 4bp));",
    );
    let red = count_colour(&pm, (255, 0, 0)) as f64;
    let want = 5.0 * std::f64::consts::PI * 16.0;
    assert!((red / want - 1.0).abs() < 0.15, "{red} vs {want}");
}

#[test]
fn a_legend_entry_drawn_with_a_marker_shows_the_marker() {
    // The curve is invisible and its marks are off to the left; the legend on the right
    // holds one green disc 6 bp (12 px) across, on the entry's line.
    let pm = render(
        "import graph; size(200, 100, IgnoreAspect);\n\
         draw((0,0)--(1,1), invisible, legend=\"data\",\n\
              marker=marker(scale(3)*unitcircle, green, Fill));\n\
         add(legend(), point(E), 20E);",
    );
    let mut green = 0;
    for y in 0..pm.height() {
        for x in pm.width() / 2..pm.width() {
            let p = pm.pixel(x, y).unwrap().demultiply();
            if p.green() > 200 && p.red() < 60 && p.blue() < 60 {
                green += 1;
            }
        }
    }
    let disc = std::f64::consts::PI * 36.0;
    assert!((green as f64 / disc - 1.0).abs() < 0.2, "{green} vs {disc}");
}

#[test]
fn ticks_at_given_values_are_where_the_values_are() {
    // Ticks(new real[] {0, 1, 3}) on an axis from 0 to 4, and minor ones at 0.5 and 3.5.
    let pm = render(
        "import graph; size(400, 100, IgnoreAspect); draw((0,1)--(4,2), white);\n\
         xaxis(YZero, RightTicks(\"%\", new real[] {0, 1, 3}, new real[] {0.5, 3.5}));",
    );
    let (y, left, right) = axis_row(&pm);
    let span = right as f64 - left as f64;
    let at = |v: f64| left as f64 + span * v / 4.0;
    let majors = runs(&pm, y + 8);
    assert_eq!(majors.len(), 3, "{majors:?}");
    for (f, v) in majors.iter().zip([0.0, 1.0, 3.0]) {
        assert!((f - at(v)).abs() <= 1.0, "{f} vs {}", at(v));
    }
    let all = runs(&pm, y + 3);
    assert_eq!(all.len(), 5, "{all:?}");
    assert!(
        (all[1] - at(0.5)).abs() <= 1.0 && (all[4] - at(3.5)).abs() <= 1.0,
        "{all:?}"
    );
    // A value that is not finite is refused.
    let e = error_of("import graph; xaxis(Ticks(new real[] {0, inf}));");
    assert!(e.contains("not a finite number"), "{e}");
}
