//! graph3's ticked axes in pixels: ticks where the projected tick values put them, as long
//! as `Size` says and on the side the tick style says, labels beyond them, the axis label
//! past the tick labels, and the errors of bad arguments. (The tick values and label texts
//! against asy's choices are the unit tests of `render::axes_ticks`.)

use dq::Interpreter;
use tiny_skia::Pixmap;

fn render(code: &str) -> Pixmap {
    let mut dq = Interpreter::new();
    dq.capture_output();
    if let Err(d) = dq.run("t.asy", code) {
        panic!("{}", dq.render(&d, false));
    }
    Pixmap::decode_png(&dq.png().expect("render")).expect("decode")
}

fn error_of(code: &str) -> String {
    let mut dq = Interpreter::new();
    dq.capture_output();
    match dq.run("t.asy", code) {
        Ok(()) => panic!("expected an error from {code}"),
        Err(d) => dq.render(&d, false),
    }
}

fn rgb(pm: &Pixmap, x: u32, y: u32) -> (u8, u8, u8) {
    let p = pm.pixel(x, y).unwrap().demultiply();
    (p.red(), p.green(), p.blue())
}

fn red(c: (u8, u8, u8)) -> bool {
    c.0 > 150 && c.1 < 100 && c.2 < 100
}

fn blue(c: (u8, u8, u8)) -> bool {
    c.2 > 150 && c.0 < 100 && c.1 < 100
}

fn black(c: (u8, u8, u8)) -> bool {
    c.0 < 80 && c.1 < 80 && c.2 < 80
}

/// The pixels matching `f`, as (x, y).
fn pixels(pm: &Pixmap, f: impl Fn((u8, u8, u8)) -> bool) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for y in 0..pm.height() {
        for x in 0..pm.width() {
            if f(rgb(pm, x, y)) {
                out.push((x, y));
            }
        }
    }
    out
}

/// Runs of consecutive rows holding matching pixels: (mean row, min x, max x) each.
fn row_groups(px: &[(u32, u32)]) -> Vec<(f64, u32, u32)> {
    let mut rows: Vec<u32> = px.iter().map(|p| p.1).collect();
    rows.sort_unstable();
    rows.dedup();
    let mut groups: Vec<Vec<u32>> = Vec::new();
    for r in rows {
        match groups.last_mut() {
            Some(g) if *g.last().unwrap() + 1 == r => g.push(r),
            _ => groups.push(vec![r]),
        }
    }
    groups
        .iter()
        .map(|g| {
            let in_group: Vec<&(u32, u32)> = px.iter().filter(|p| g.contains(&p.1)).collect();
            let mean = g.iter().map(|&r| f64::from(r)).sum::<f64>() / g.len() as f64;
            let x0 = in_group.iter().map(|p| p.0).min().unwrap();
            let x1 = in_group.iter().map(|p| p.0).max().unwrap();
            (mean + 0.5, x0, x1 + 1)
        })
        .collect()
}

/// 1 cm at DQ's 2 pixels per bp.
const CM_PX: f64 = 2.0 * 72.0 / 2.54;
/// asy's Ticksize (2 mm) in pixels.
const BIG_TICK_PX: f64 = 2.0 * 72.0 / 25.4 * 2.0;

/// A z axis seen from +x: y runs to the right of the page, so graph3's tick direction
/// (−y, away from the view's x–z plane) is to the left.
fn z_axis(ticks: &str) -> Pixmap {
    render(&format!(
        "import graph3; unitsize(1cm); currentprojection = orthographic(1, 0, 0);\n\
         zaxis3(zmin=0, zmax=4, p=black+1bp, ticks={ticks});"
    ))
}

/// The axis' column: the one with the most black pixels.
fn axis_column(pm: &Pixmap) -> f64 {
    let px = pixels(pm, black);
    let mut count = vec![0usize; pm.width() as usize];
    for p in &px {
        count[p.0 as usize] += 1;
    }
    let best = (0..count.len()).max_by_key(|&i| count[i]).unwrap();
    best as f64 + 0.5
}

#[test]
fn out_ticks_are_at_the_projected_values_on_the_label_side() {
    let pm = z_axis("OutTicks(\"%\", Step=1, pTick=red+1bp)");
    let ticks = row_groups(&pixels(&pm, red));
    assert_eq!(ticks.len(), 5, "{ticks:?}");
    // One tick a centimetre, from z = 4 (top) down to z = 0.
    for w in ticks.windows(2) {
        assert!((w[1].0 - w[0].0 - CM_PX).abs() < 1.0, "{ticks:?}");
    }
    let axis = axis_column(&pm);
    for &(_, x0, x1) in &ticks {
        // From the axis leftwards, Ticksize long (the pen's round caps add a little).
        assert!((f64::from(x1) - axis).abs() <= 2.0, "{ticks:?} axis {axis}");
        let len = f64::from(x1 - x0);
        assert!((len - BIG_TICK_PX).abs() <= 3.0, "{len} vs {BIG_TICK_PX}");
    }
}

#[test]
fn in_ticks_point_away_from_the_labels_and_in_out_ticks_both_ways() {
    let axis_in = {
        let pm = z_axis("InTicks(\"%\", Step=2, Size=10, pTick=red+1bp)");
        let ticks = row_groups(&pixels(&pm, red));
        assert_eq!(ticks.len(), 3, "{ticks:?}");
        let axis = axis_column(&pm);
        for &(_, x0, x1) in &ticks {
            assert!((f64::from(x0) - axis).abs() <= 2.0, "{ticks:?} axis {axis}");
            assert!((f64::from(x1 - x0) - 20.0).abs() <= 3.0, "{ticks:?}");
        }
        axis
    };
    let pm = z_axis("InOutTicks(\"%\", Step=2, Size=10, pTick=red+1bp)");
    let ticks = row_groups(&pixels(&pm, red));
    assert_eq!(ticks.len(), 3, "{ticks:?}");
    let axis = axis_column(&pm);
    assert!((axis - axis_in).abs() < 30.0);
    for &(_, x0, x1) in &ticks {
        let (left, right) = (axis - f64::from(x0), f64::from(x1) - axis);
        assert!(
            (left - 20.0).abs() <= 3.0 && (right - 20.0).abs() <= 3.0,
            "{ticks:?}"
        );
    }
}

#[test]
fn labels_sit_beyond_the_ticks_and_the_axis_label_past_them() {
    let pm = render(
        "import graph3; unitsize(1cm); currentprojection = orthographic(1, 0, 0);\n\
         zaxis3(Label(\"$z$\", blue), zmin=0, zmax=4, p=red+1bp, ticks=OutTicks(Step=1));",
    );
    let axis = {
        let px = pixels(&pm, red);
        let mut count = vec![0usize; pm.width() as usize];
        px.iter().for_each(|p| count[p.0 as usize] += 1);
        (0..count.len()).max_by_key(|&i| count[i]).unwrap() as f64
    };
    // The tick labels (in the axis pen) are left of the ticks' ends.
    let labels: Vec<(u32, u32)> = pixels(&pm, red)
        .into_iter()
        .filter(|p| f64::from(p.0) < axis - BIG_TICK_PX - 1.0)
        .collect();
    let groups = row_groups(&labels);
    assert_eq!(groups.len(), 5, "one label a tick: {groups:?}");
    let leftmost = labels.iter().map(|p| p.0).min().unwrap();
    // The axis label is past them all, at the top end.
    let z = pixels(&pm, blue);
    assert!(!z.is_empty());
    let z_right = z.iter().map(|p| p.0).max().unwrap();
    assert!(
        z_right <= leftmost,
        "z label to {z_right}, tick labels from {leftmost}"
    );
    let z_rows: Vec<u32> = z.iter().map(|p| p.1).collect();
    let top_label = groups[0].0;
    assert!(
        z_rows
            .iter()
            .any(|&r| (f64::from(r) - top_label).abs() < 12.0),
        "z label at rows {:?}, top tick label at {top_label}",
        (z_rows.iter().min(), z_rows.iter().max())
    );
}

#[test]
fn axes3_between_two_triples_draws_each_axis_between_their_coordinates() {
    let pm = render(
        "import graph3; unitsize(1cm); currentprojection = orthographic(1, 0, 0);\n\
         axes3(\"\", \"\", \"\", (0, -1, -2), (0, 3, 1), red+1bp);",
    );
    let px = pixels(&pm, red);
    let (x0, x1) = (
        px.iter().map(|p| p.0).min().unwrap(),
        px.iter().map(|p| p.0).max().unwrap(),
    );
    let (y0, y1) = (
        px.iter().map(|p| p.1).min().unwrap(),
        px.iter().map(|p| p.1).max().unwrap(),
    );
    // y from -1 to 3 across the page, z from -2 to 1 up it (plus the pen's width).
    assert!(
        (f64::from(x1 - x0 + 1) - 4.0 * CM_PX).abs() <= 3.0,
        "{x0}..{x1}"
    );
    assert!(
        (f64::from(y1 - y0 + 1) - 3.0 * CM_PX).abs() <= 3.0,
        "{y0}..{y1}"
    );
}

#[test]
fn bad_tick_arguments_are_errors_that_say_why() {
    let e = error_of("import graph3; xaxis3(xmin=0, xmax=1, ticks=Ticks3(2));");
    assert!(e.contains("sign = 2") && e.contains("-1 (InTicks)"), "{e}");
    let e = error_of("import graph3; xaxis3(xmin=0, xmax=1, ticks=OutTicks(Step=-1));");
    assert!(e.contains("Step = -1") && e.contains("at least 0"), "{e}");
    let e = error_of("import graph3; xaxis3(xmin=0, xmax=1, ticks=InTicks(Step=1e-9));");
    assert!(e.contains("at most 10000"), "{e}");
    let e = error_of("import graph3; yaxis3(ymin=0, ymax=1, ticks=InOutTicks(extend=true));");
    assert!(
        e.contains("extend=true") && e.contains("not supported"),
        "{e}"
    );
    let e = error_of("import graph3; zaxis3(zmin=0, zmax=1, ticks=OutTicks(N=-1));");
    assert!(e.contains("N = -1"), "{e}");
    // A hundred million minor ticks would exhaust the memory.
    let e = error_of("import graph3; zaxis3(zmin=0, zmax=1, ticks=OutTicks(N=10000, n=10000));");
    assert!(e.contains("minor ticks; at most 10000"), "{e}");
    let e = error_of("import graph3; zaxis3(zmin=0, zmax=1, ticks=OutTicks(Size=inf));");
    assert!(e.contains("Size = inf"), "{e}");
}

#[test]
fn ticks_at_given_values_are_where_the_values_are() {
    let pm = z_axis("OutTicks(\"%\", new real[] {0, 0.5, 2, 9}, pTick=red+1bp)");
    let ticks = row_groups(&pixels(&pm, red));
    // 9 is off the axis; from the top: 2, 0.5, 0.
    assert_eq!(ticks.len(), 3, "{ticks:?}");
    assert!(
        (ticks[1].0 - ticks[0].0 - 1.5 * CM_PX).abs() < 1.0,
        "{ticks:?}"
    );
    assert!(
        (ticks[2].0 - ticks[1].0 - 0.5 * CM_PX).abs() < 1.0,
        "{ticks:?}"
    );
}
