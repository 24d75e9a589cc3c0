//! The kinematics helpers: `frame(Q)` and its drawing, `drawscrew(M)` and `draw(Q, g)`,
//! checked against the same geometry computed another way (the quaternion rotation and
//! translation of Q, the screw axis and pitch derived by hand) and in pixels.

use dq::algebra::{DualQuat, Vec3};
use dq::render::{ArrowSpec, Join, LabelAlign, Path3, Pen};
use dq::{Interpreter, Value};
use tiny_skia::Pixmap;

fn run(src: &str) -> Interpreter {
    let mut it = Interpreter::new();
    it.capture_output();
    if let Err(d) = it.run("k.dq", src) {
        panic!("{src}\n{}", it.render(&d, false));
    }
    it
}

fn error_of(src: &str) -> String {
    let mut it = Interpreter::new();
    it.capture_output();
    match it.run("k.dq", src) {
        Ok(()) => panic!("expected an error from {src}"),
        Err(d) => it.render(&d, false),
    }
}

fn triple(it: &mut Interpreter, expr: &str) -> Vec3 {
    match it.eval(expr) {
        Ok(Value::Triple(v)) => v,
        other => panic!("{expr}: {other:?}"),
    }
}

fn dualquat(it: &mut Interpreter, expr: &str) -> DualQuat {
    match it.eval(expr) {
        Ok(Value::DualQuat(q)) => q,
        other => panic!("{expr}: {other:?}"),
    }
}

const MOTION: &str = "dualquat Q = translator(1, X) * motor(dual(pi/2, 0.5), line(O, Z));";

#[test]
fn a_frames_arrow_ends_are_the_motion_applied_to_the_unit_points() {
    let mut it = run(MOTION);
    let q = dualquat(&mut it, "Q");
    // Another way: p ↦ q p q* + t, t = vec(2 q° q*), with the quaternion rotation.
    let t = (q.qo * q.q.conj()).vector() * 2.0;
    for (name, p) in [
        ("O", Vec3::ZERO),
        ("X", Vec3::X),
        ("Y", Vec3::Y),
        ("Z", Vec3::Z),
    ] {
        let got = triple(&mut it, &format!("frame(Q) * {name}"));
        let want = q.q.rotate(p).unwrap() + t;
        assert!((got - want).norm() < 1e-14, "{name}: {got:?} vs {want:?}");
    }
    // By hand: a quarter turn about Oz (X → Y, Y → −X), up 0.5, then 1 along X.
    let hand = [
        ("O", Vec3::new(1.0, 0.0, 0.5)),
        ("X", Vec3::new(1.0, 1.0, 0.5)),
        ("Y", Vec3::new(0.0, 0.0, 0.5)),
        ("Z", Vec3::new(1.0, 0.0, 1.5)),
    ];
    for (name, want) in hand {
        let got = triple(&mut it, &format!("frame(Q) * {name}"));
        assert!((got - want).norm() < 1e-15, "{name}: {got:?}");
    }
    // A non-unit Q is the same motion (as transform(Q, p) takes it).
    let got = triple(&mut it, "frame(3 * Q) * (0.2, -1, 4)");
    let want = triple(&mut it, "transform(Q, (0.2, -1, 4))");
    assert!((got - want).norm() < 1e-14);
}

/// The mean pixel position of the pixels that `is` picks.
fn centroid(pm: &Pixmap, is: impl Fn(u8, u8, u8) -> bool) -> (f64, f64, usize) {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0);
    for y in 0..pm.height() {
        for x in 0..pm.width() {
            let c = pm.pixel(x, y).unwrap().demultiply();
            if is(c.red(), c.green(), c.blue()) {
                sx += x as f64;
                sy += y as f64;
                n += 1;
            }
        }
    }
    (sx / n.max(1) as f64, sy / n.max(1) as f64, n)
}

#[test]
fn a_drawn_frame_points_its_red_green_and_blue_arrows_along_the_moved_axes() {
    // Seen from above (x right, y up on the page): a quarter turn about Oz sends the x arrow
    // up the page and the y arrow to the left; z points at the viewer.
    let mut it = run(
        "import three; size(200, 200); currentprojection = orthographic((0, 0, 10), up=Y);
         draw(frame(motor(dual(pi/2, 0), line(O, Z))), 1, linewidth(2));",
    );
    let pm = it.picture().render().unwrap();
    let red = centroid(&pm, |r, g, b| r > 200 && g < 80 && b < 80);
    let green = centroid(&pm, |r, g, b| g > 80 && r < 60 && b < 60);
    let blue = centroid(&pm, |r, g, b| b > 150 && r < 100 && g < 100);
    assert!(
        red.2 > 50 && green.2 > 50 && blue.2 > 0,
        "{red:?} {green:?} {blue:?}"
    );
    // The blue arrow is seen end on, at the origin (the bottom right corner): red is above
    // it, green left of it.
    assert!(
        red.1 < blue.1 - 100.0 && (red.0 - blue.0).abs() < 15.0,
        "{red:?} {blue:?}"
    );
    assert!(
        green.0 < blue.0 - 100.0 && (green.1 - blue.1).abs() < 15.0,
        "{green:?} {blue:?}"
    );
}

fn segment(a: Vec3, b: Vec3) -> Path3 {
    Path3::from_nodes(vec![a, b], Join::Straight)
}

#[test]
fn drawscrew_draws_the_axis_and_pitch_derived_by_hand() {
    // A turn of π/2 about the vertical line through (1, 0, 0) with a slide of 1: the axis is
    // that line, the pitch 1/(π/2) = 0.637 to three digits.
    let setup = "import three; size(200, 200); currentprojection = orthographic(0, -10, 0);";
    let mut it = run(&format!(
        "{setup} drawscrew(motor(dual(pi/2, 1), line((1, 0, 0), Z)), 2);"
    ));
    let mut by_hand = it.picture().clone();
    by_hand.clear();
    let (a, b) = (Vec3::new(1.0, 0.0, -1.0), Vec3::new(1.0, 0.0, 1.0));
    by_hand.draw_path3(&segment(a, b), &Pen::default(), ArrowSpec::end());
    by_hand.label3_aligned(
        "$h = 0.637$",
        b,
        LabelAlign::Toward(Vec3::Z),
        &Pen::default(),
    );
    assert_eq!(it.picture().to_png().unwrap(), by_hand.to_png().unwrap());

    // Centred at the axis point nearest `near`, of the given length; a pure translation has
    // an infinite pitch.
    let mut it = run(&format!(
        "{setup} drawscrew(translator(3, Z), length=1, near=(0, 0, 5), p=red);"
    ));
    let mut by_hand = it.picture().clone();
    by_hand.clear();
    let red = it.eval("red").unwrap();
    let Value::Pen(red) = red else { panic!() };
    let (a, b) = (Vec3::new(0.0, 0.0, 4.5), Vec3::new(0.0, 0.0, 5.5));
    by_hand.draw_path3(&segment(a, b), &red, ArrowSpec::end());
    by_hand.label3_aligned("$h = \\infty$", b, LabelAlign::Toward(Vec3::Z), &red);
    assert_eq!(it.picture().to_png().unwrap(), by_hand.to_png().unwrap());
}

/// The share of pixels that differ by more than a little between two pictures of one size.
fn differing(a: &Pixmap, b: &Pixmap) -> f64 {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let n = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(p, q)| {
            let d = |x: u8, y: u8| (x as i32 - y as i32).abs();
            d(p.red(), q.red()) + d(p.green(), q.green()) + d(p.blue(), q.blue()) > 60
        })
        .count();
    n as f64 / a.pixels().len() as f64
}

#[test]
fn a_carried_path_is_the_path_through_the_moved_points() {
    let setup = format!("import three; size(200, 200); {MOTION}");
    let mut carried = run(&format!(
        "{setup} draw(Q, (0, 0, 0) -- (1, 0, 0) -- (1, 1, 0), red + linewidth(2));"
    ));
    // The moved nodes by hand (as in the frame test): O → (1, 0, 0.5), X → (1, 1, 0.5),
    // X + Y → (0, 1, 0.5).
    let mut by_hand = run(&format!(
        "{setup} draw((1, 0, 0.5) -- (1, 1, 0.5) -- (0, 1, 0.5), red + linewidth(2));"
    ));
    let (a, b) = (
        carried.picture().render().unwrap(),
        by_hand.picture().render().unwrap(),
    );
    let d = differing(&a, &b);
    assert!(d < 0.001, "{d}");
    // It is not the path where it was.
    let mut unmoved = run(&format!(
        "{setup} draw((0, 0, 0) -- (1, 0, 0) -- (1, 1, 0), red + linewidth(2));"
    ));
    let c = unmoved.picture().render().unwrap();
    assert!((c.width(), c.height()) != (a.width(), a.height()) || differing(&a, &c) > 0.01);
}

#[test]
fn bad_motions_and_sizes_are_errors_with_their_reason() {
    let e = error_of("frame(dualquat(quat(0), quat(1)));");
    assert!(e.contains("zero real part"), "{e}");
    let e = error_of("import three; draw(frame(translator(1, X)), 0);");
    assert!(e.contains("the frame's size 0 is not a positive"), "{e}");
    let e = error_of("import three; drawscrew(translator(1, X), length=-1);");
    assert!(e.contains("the length -1 is not a positive"), "{e}");
    let e = error_of("import three; draw(dualquat(quat(0), quat(0)), O -- X);");
    assert!(e.contains("draw: ") && e.contains("zero real part"), "{e}");
    let e = error_of("import three; drawscrew(dualquat(quat(0), quat(1)));");
    assert!(e.contains("zero principal part"), "{e}");
}

#[test]
fn the_identity_has_its_axis_drawn_as_oz_labelled_identity() {
    let setup = "import three; size(200, 200); currentprojection = orthographic(0, -10, 0);";
    let mut it = run(&format!("{setup} drawscrew(dualquat(quat(1), quat(0)));"));
    let mut by_hand = it.picture().clone();
    by_hand.clear();
    let (a, b) = (Vec3::new(0.0, 0.0, -1.0), Vec3::new(0.0, 0.0, 1.0));
    by_hand.draw_path3(&segment(a, b), &Pen::default(), ArrowSpec::end());
    by_hand.label3_aligned("identity", b, LabelAlign::Toward(Vec3::Z), &Pen::default());
    assert_eq!(it.picture().to_png().unwrap(), by_hand.to_png().unwrap());
}

#[test]
fn frame_the_function_and_frame_the_legend_type_live_side_by_side() {
    let mut it =
        run("import graph; frame f = legend(); transform3 t = frame(rotor(pi/2, line(O, Z)));");
    let p = triple(&mut it, "t * X");
    assert!((p.x.abs() < 1e-15) && (p.y - 1.0).abs() < 1e-15, "{p:?}");
}
