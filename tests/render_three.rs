//! Asymptote's three/graph3 calls in DQ: their numbers (against three.asy's and graph3's
//! own output, printed by Asymptote 2.85, or against DQ's quaternion rotation) and the
//! pictures they make (pixel checks).

use dq::algebra::Vec3;
use dq::{Interpreter, Value};
use tiny_skia::Pixmap;

fn run(src: &str) -> Interpreter {
    let mut it = Interpreter::new();
    it.capture_output();
    if let Err(d) = it.run("t.dq", src) {
        panic!("{}", it.render(&d, false));
    }
    it
}

fn triple(it: &mut Interpreter, expr: &str) -> Vec3 {
    match it.eval(expr) {
        Ok(Value::Triple(v)) => v,
        other => panic!("{expr}: {other:?}"),
    }
}

fn near(a: Vec3, b: Vec3, tol: f64) -> bool {
    (a - b).norm() <= tol
}

fn error_of(src: &str) -> String {
    let mut it = Interpreter::new();
    it.capture_output();
    match it.run("t.dq", src) {
        Ok(()) => panic!("expected an error from {src}"),
        Err(d) => it.render(&d, false),
    }
}

#[test]
fn rotate_of_a_real_angle_is_a_transform3_and_quat_rotate_still_works() {
    let mut it = run("");
    // asy: rotate(30, X) * Z = (0,-0.5,0.866025403784439)
    let v = triple(&mut it, "rotate(30, X) * Z");
    assert!(near(v, Vec3::new(0.0, -0.5, 0.75f64.sqrt()), 1e-15));
    let v = triple(&mut it, "rotate(v=X, angle=30) * Z");
    assert!(near(v, Vec3::new(0.0, -0.5, 0.75f64.sqrt()), 1e-15));
    // The same rotation through DQ's quaternion: q = cos 15° + sin 15° i.
    let q = triple(&mut it, "rotate(quat(Cos(15), Sin(15) * X), Z)");
    assert!(near(v, q, 1e-15));
    // Composition: first the right-hand side.
    let v = triple(&mut it, "shift(1, 2, 3) * rotate(90, Z) * X");
    assert!(near(v, Vec3::new(1.0, 3.0, 3.0), 1e-15));
    // asy: rotate(45, (1,0,0), (1,1,0)) * O = (0.292893218813452,0,0.707106781186547)
    let v = triple(&mut it, "rotate(45, (1,0,0), (1,1,0)) * O");
    assert!(near(
        v,
        Vec3::new(
            1.0 - std::f64::consts::FRAC_1_SQRT_2,
            0.0,
            std::f64::consts::FRAC_1_SQRT_2
        ),
        1e-15
    ));
    // asy: scale(1,2,3)*(1,1,1) = (1,2,3), scale3(2)*(1,1,1) = (2,2,2)
    assert_eq!(
        triple(&mut it, "scale(1,2,3) * (1,1,1)"),
        Vec3::new(1.0, 2.0, 3.0)
    );
    assert_eq!(
        triple(&mut it, "scale3(2) * (1,1,1)"),
        Vec3::new(2.0, 2.0, 2.0)
    );
    // A path moves with all its points.
    let v = triple(&mut it, "point(shift(v=Z) * (O--X), 1)");
    assert_eq!(v, Vec3::new(1.0, 0.0, 1.0));
}

#[test]
fn circle_and_arc_have_three_asy_node_times() {
    let mut it = run("");
    // asy: circle(O, 1, X): 4 segments, point 0 = (0,1,0), point 1 = (0,0,1),
    // point 0.5 = (0,0.707106781186547,0.707106781186547)
    assert_eq!(it.eval("length(circle(O, 1, X))").unwrap(), Value::Int(4));
    assert!(near(
        triple(&mut it, "point(circle(O, 1, X), 0)"),
        Vec3::Y,
        1e-15
    ));
    assert!(near(
        triple(&mut it, "point(circle(O, 1, X), 1)"),
        Vec3::Z,
        1e-15
    ));
    let h = 0.5f64.sqrt();
    assert!(near(
        triple(&mut it, "point(circle(O, 1, X), 0.5)"),
        Vec3::new(0.0, h, h),
        1e-15
    ));
    // asy: circle((1,2,3), 2, (1,1,1)): point 0 = (-0.414213562373095,3.41421356237309,3),
    // point 1.5 = (1.42264973081037,0.422649730810374,4.15470053837925)
    assert!(near(
        triple(&mut it, "point(circle((1,2,3), 2, (1,1,1)), 0)"),
        Vec3::new(-0.414213562373095, 3.41421356237309, 3.0),
        1e-13
    ));
    assert!(near(
        triple(&mut it, "point(circle((1,2,3), 2, (1,1,1)), 1.5)"),
        Vec3::new(1.42264973081037, 0.422649730810374, 4.15470053837925),
        1e-13
    ));
    // asy: Arc(O, X, Y): length 400, point 200.5 = (0.705717018101517,0.708493818153626,
    // 6.12323399573677e-17), relpoint 0.5 = (0.707106781186549,0.707106781186546, …)
    assert_eq!(it.eval("length(Arc(O, X, Y))").unwrap(), Value::Int(400));
    assert!(near(
        triple(&mut it, "point(Arc(O, X, Y), 200.5)"),
        Vec3::new(0.705717018101517, 0.708493818153626, 6.12323399573677e-17),
        1e-14
    ));
    assert!(near(
        triple(&mut it, "relpoint(Arc(O, X, Y), 0.5)"),
        Vec3::new(h, h, 6.12323399573677e-17),
        1e-12
    ));
    // asy: Arc(O, X, Y, direction=CW): point 100 = (0.38268343236509,-0.923879532511287, …)
    assert!(near(
        triple(&mut it, "point(Arc(O, X, Y, direction=CW), 100)"),
        Vec3::new(0.38268343236509, -0.923879532511287, 6.12323399573677e-17),
        1e-13
    ));
    // The ends are v1 and v2, about any centre and radius.
    let e = triple(
        &mut it,
        "point(Arc(c=(1,1,1), v1=(3,1,1), v2=(1,1,3), normal=-Y), 400)",
    );
    assert!(near(e, Vec3::new(1.0, 1.0, 3.0), 1e-14));
    // The direction at a corner is the mean of the two sides; along an arc, the tangent.
    let d = triple(&mut it, "dir(O--X--(1,3,0), 1)");
    assert!(near(d, Vec3::new(1.0, 1.0, 0.0) * 0.5f64.sqrt(), 1e-15));
    let d = triple(&mut it, "dir(Arc(O, X, Y), 200)");
    assert!(near(d, Vec3::new(-1.0, 1.0, 0.0) * 0.5f64.sqrt(), 1e-9));
    // asy: relpoint((0,0,0)--(1,0,0)--(1,3,0), 0.5) = (1,1,0); point(…--cycle, -0.5) = (0.5,1.5,0)
    assert!(near(
        triple(&mut it, "relpoint(O--X--(1,3,0), 0.5)"),
        Vec3::new(1.0, 1.0, 0.0),
        1e-12
    ));
    assert_eq!(
        triple(&mut it, "point(O--X--(1,3,0)--cycle, -0.5)"),
        Vec3::new(0.5, 1.5, 0.0)
    );
}

#[test]
fn unsupported_and_bad_input_say_so() {
    let e = error_of("picture p; xaxis3(pic=p, xmin=0, xmax=1);");
    assert!(e.contains("currentpicture only"), "{e}");
    let e = error_of("yaxis3(L=\"y\", ymin=0, ymax=inf);");
    assert!(
        e.contains("must be finite") && e.contains("not supported by DQ"),
        "{e}"
    );
    // Declared values of the new types start as Asymptote's defaults.
    let mut it = run("Label L; transform3 t; position q; axis a; ticks3 k; picture p;");
    assert_eq!(triple(&mut it, "t * (1,2,3)"), Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(it.eval("p.keepAspect").unwrap(), Value::Bool(true));
    let e = error_of("xaxis3(L=\"x\", axis=Bounds(), xmin=0, xmax=1);");
    assert!(
        e.contains("`Bounds`") && e.contains("not supported by DQ"),
        "{e}"
    );
    let e = error_of("draw(surface(circle(O, 1, Z)), nu=0, nv=1);");
    assert!(e.contains("at least 1"), "{e}");
    let e = error_of("path3 c = circle(O, inf, Z);");
    assert!(e.contains("the radius inf"), "{e}");
    let e = error_of("write(point(O--X, inf));");
    assert!(e.contains("not finite"), "{e}");
    let e = error_of("path3 a = Arc(O, X, -X);");
    assert!(e.contains("give the normal"), "{e}");
    let e = error_of("transform3 t = rotate(10, O);");
    assert!(e.contains("zero vector"), "{e}");
    let e = error_of("surface s = surface(O--X--Y);");
    assert!(e.contains("cycle"), "{e}");
    let e = error_of("surface s = surface(O--X--Y--Z--cycle);");
    assert!(e.contains("not planar"), "{e}");
    let e = error_of("surface s = surface(O--(2,0,0)--(2,2,0)--(1,0.2,0)--(0,2,0)--cycle);");
    assert!(e.contains("not convex"), "{e}");
}

fn pixmap(it: &mut Interpreter) -> Pixmap {
    let png = it.png().expect("render");
    Pixmap::decode_png(&png).expect("decode")
}

fn rgb(pm: &Pixmap, x: u32, y: u32) -> (u8, u8, u8) {
    let p = pm.pixel(x, y).unwrap().demultiply();
    (p.red(), p.green(), p.blue())
}

/// The bounding box (x0, y0, x1, y1) of the pixels matching `f`.
fn ink(pm: &Pixmap, f: impl Fn((u8, u8, u8)) -> bool) -> Option<(u32, u32, u32, u32)> {
    let mut b: Option<(u32, u32, u32, u32)> = None;
    for y in 0..pm.height() {
        for x in 0..pm.width() {
            if f(rgb(pm, x, y)) {
                b = Some(match b {
                    None => (x, y, x, y),
                    Some((a, c, d, e)) => (a.min(x), c.min(y), d.max(x), e.max(y)),
                });
            }
        }
    }
    b
}

#[test]
fn a_path_label_sits_right_of_the_path_by_default() {
    // Seen from above with x to the right, a path along +x has its right side below it.
    let src = "currentprojection = orthographic((0,0,10), up=Y);\n\
               unitsize(100);\n\
               draw(g=(-1,0,0)--(1,0,0), p=3bp+blue, L=Label(\"$x$\", p=red));";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let red = ink(&pm, |c| c.0 > 150 && c.1 < 100 && c.2 < 100).expect("a red label");
    let line = ink(&pm, |c| c.2 > 150 && c.0 < 100).expect("a blue line");
    // The label is below the line, near the middle.
    assert!(red.1 > line.3, "label {red:?} line {line:?}");
    let mid = (red.0 + red.2) / 2;
    assert!((mid as i64 - pm.width() as i64 / 2).abs() < 10, "{red:?}");
    // With align=N it goes above.
    let src = src.replace("p=red", "align=N, p=red");
    let mut it = run(&src);
    let pm = pixmap(&mut it);
    let red = ink(&pm, |c| c.0 > 150 && c.1 < 100 && c.2 < 100).expect("a red label");
    let line = ink(&pm, |c| c.2 > 150 && c.0 < 100).expect("a blue line");
    assert!(red.3 < line.1, "label {red:?} line {line:?}");
}

#[test]
fn label_size_follows_defaultpen_and_dot_width_is_its_diameter() {
    let label = |pre: &str| {
        let src = format!(
            "{pre}currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
             draw(O--X, white); label(\"$H$\", O, p=red);"
        );
        let mut it = run(&src);
        let pm = pixmap(&mut it);
        let b = ink(&pm, |c| c.0 > 150 && c.1 < 120).expect("label");
        b.3 - b.1
    };
    let big = label("");
    let small = label("defaultpen(fontsize(10));\n");
    // 12 bp against 10 bp: the glyph height scales by 10/12.
    let ratio = small as f64 / big as f64;
    assert!((ratio - 10.0 / 12.0).abs() < 0.12, "{small} / {big}");
    let dot = |pen: &str| {
        let src = format!(
            "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
             draw(O--X, white); dot((0.5,0,0), p={pen});"
        );
        let mut it = run(&src);
        let pm = pixmap(&mut it);
        let b = ink(&pm, |c| c.0 > 150 && c.1 < 100).expect("dot");
        (b.2 - b.0 + 1) as f64 / it.picture().px_per_bp()
    };
    // An explicit 10 bp width is 10 bp across; the default is 6 × 0.5 bp = 3 bp.
    assert!((dot("10bp+red") - 10.0).abs() <= 1.0);
    assert!((dot("red") - 3.0).abs() <= 1.0);
}

#[test]
fn render_moves_the_view_to_the_centre_of_the_scene() {
    // With render set the default perspective(5, 4, 2) looks at the centre of the scene from
    // the centre + (5, 4, 2): the same picture as that projection given explicitly.
    let scene = "unitsize(50);\ndraw((0,0,2)--(0,0,4)--(1,0,4), red);\ndot((0,1,2), blue);\n";
    let mut it = run(&format!("render = 10;\n{scene}"));
    let v = it.picture().view();
    assert_eq!(v.target, Vec3::new(0.5, 0.5, 3.0));
    assert_eq!(v.camera, Vec3::new(5.5, 4.5, 5.0));
    let rendered = it.png().unwrap();
    let mut it = run(&format!(
        "currentprojection = perspective((5.5, 4.5, 5), target=(0.5, 0.5, 3));\n{scene}"
    ));
    // render = 10 is also 10 pixels per bp.
    it.picture_mut().set_resolution(10.0).unwrap();
    assert_eq!(rendered, it.png().unwrap());
    // Without render (or with render = 0) the projection is as given.
    let mut it = run(scene);
    assert_eq!(it.picture().view().target, Vec3::ZERO);
    assert_ne!(rendered, it.png().unwrap());
    let mut it = run(&format!("render = 0;\n{scene}"));
    assert_eq!(it.picture().view().target, Vec3::ZERO);
}

#[test]
fn planar_surface_fills_a_disc() {
    let src = "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
               draw(s=surface(circle(c=O, r=1, normal=Z)), nu=1, nv=1, \
               surfacepen=red, meshpen=invisible, light=nolight);";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let (w, h) = (pm.width(), pm.height());
    // Centre filled, the corners of the bounding square not.
    let c = rgb(&pm, w / 2, h / 2);
    assert!(c.0 > 240 && c.1 < 20 && c.2 < 20, "{c:?}");
    let white = |c: (u8, u8, u8)| c.0 > 240 && c.1 > 240 && c.2 > 240;
    assert!(white(rgb(&pm, 6, 6)));
    assert!(white(rgb(&pm, w - 6, h - 6)));
    // 200 bp across, px_per_bp pixels a bp.
    let k = it.picture().px_per_bp();
    let b = ink(&pm, |c| c.0 > 200 && c.1 < 60).unwrap();
    assert!(((b.2 - b.0) as f64 / k - 200.0).abs() <= 2.0, "{b:?}");
}

#[test]
fn graph3_axes_take_their_parameters() {
    // An x axis placed at y = 1, z = 0, seen from above: a red horizontal line above O.
    let src = "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
               dot(O, blue);\n\
               xaxis3(pic=currentpicture, L=Label(\"$x$\", position=EndPoint), \
               axis=YZEquals(1, 0), xmin=-1, xmax=1, p=2bp+red, ticks=NoTicks3, \
               arrow=Arrow3(size=5), above=false);";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let red = ink(&pm, |c| c.0 > 150 && c.1 < 100 && c.2 < 100).unwrap();
    let blue = ink(&pm, |c| c.2 > 150 && c.0 < 100).unwrap();
    assert!(red.3 < blue.1, "axis {red:?} above the dot {blue:?}");
    // DQ's own xaxis3 keeps working.
    run("xaxis3(\"$x$\", 0, 1.3, gray(0.5), Arrow3);");
}

#[test]
fn arrow_in_the_middle_of_an_arc() {
    let src = "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
               draw(Arc(O, X, -X, normal=Z), p=0.25bp+red, arrow=Arrow3(size=12, position=Relative(0.5)));";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    // The head (solid red) sits at the top of the half circle, not at its end (-1, 0).
    let solid = ink(&pm, |c| c.0 > 200 && c.1 < 40 && c.2 < 40).unwrap();
    let cx = pm.width() as i64 / 2;
    assert!(
        ((solid.0 + solid.2) as i64 / 2 - cx).abs() < 12,
        "{solid:?}"
    );
    assert!(solid.3 < pm.height() / 2, "{solid:?}");
}

#[test]
fn keep_aspect_false_stretches_to_the_size() {
    let size = |keep: &str| {
        let src = format!(
            "size(200, 100);\ncurrentpicture.keepAspect = {keep};\n\
             currentprojection = orthographic((0,0,10), up=Y);\n\
             draw(scale(1, 1, 1) * ((0,0,0)--(1,0,0)--(1,1,0)--(0,1,0)--cycle), 2bp+red);"
        );
        let mut it = run(&src);
        let pm = pixmap(&mut it);
        let b = ink(&pm, |c| c.0 > 150 && c.1 < 100).unwrap();
        (b.2 - b.0, b.3 - b.1)
    };
    let (w, h) = size("true");
    assert!(
        (w as i64 - h as i64).abs() <= 2,
        "a square stays square: {w} × {h}"
    );
    let (w, h) = size("false");
    assert!(
        w > 180 && h > 80 && w > h + 80,
        "stretched to 200 × 100: {w} × {h}"
    );
}

#[test]
fn transform3_writes_its_rows_and_unitsize_is_in_bp() {
    let mut it = run("write(shift(1, 2, 3) * scale3(2));");
    assert_eq!(
        it.take_output(),
        "{{2,0,0,1},{0,2,0,2},{0,0,2,3},{0,0,0,1}}\n"
    );
    // unitsize(3cm): one unit is 3 cm = 85.04 bp, px_per_bp pixels a bp.
    let src = "unitsize(3cm);\ncurrentprojection = orthographic((0,0,10), up=Y);\n\
               draw((0,0,0)--(1,0,0), 2bp+red);";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let k = it.picture().px_per_bp();
    let b = ink(&pm, |c| c.0 > 150 && c.1 < 100).unwrap();
    assert!(
        ((b.2 - b.0) as f64 / k - 3.0 * 72.0 / 2.54).abs() <= 3.0,
        "{b:?}"
    );
}

#[test]
fn a_filled_cycle_has_its_outline_as_mesh() {
    let src = "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
               draw(s=surface((0,0,0)--(1,0,0)--(1,1,0)--(0,1,0)--cycle), nu=1, nv=1, \
               surfacepen=white, meshpen=2bp+blue, light=nolight);";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let (w, h) = (pm.width(), pm.height());
    let blue = |c: (u8, u8, u8)| c.2 > 150 && c.0 < 100;
    // The edge is drawn (3 bp down: the margin and half its width), no diagonal or spoke
    // through the middle.
    let k = it.picture().px_per_bp() as u32;
    assert!(blue(rgb(&pm, w / 2, 3 * k)), "top edge");
    assert!(!blue(rgb(&pm, w / 2, h / 2)), "no spoke at the centre");
    assert!(!blue(rgb(&pm, w / 4, h / 4)), "no diagonal");
}

#[test]
fn dot_labels_default_east_in_the_dot_pen() {
    let src = "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
               draw((0,0,0)--(0,1,0), 2bp+blue);\n\
               dot((0,0.5,0), p=4bp+red, L=Label(\"$P$\"));";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let red = ink(&pm, |c| c.0 > 150 && c.1 < 100 && c.2 < 100).unwrap();
    let line = ink(&pm, |c| c.2 > 150 && c.0 < 100).unwrap();
    let dot_x = (line.0 + line.2) / 2;
    // The red ink is the dot and, east of it, the label; nothing west of the dot.
    assert!(
        red.2 > dot_x + 8,
        "label east of the dot: {red:?}, dot at {dot_x}"
    );
    assert!(
        red.0 + 4 >= dot_x,
        "nothing west of the dot: {red:?}, dot at {dot_x}"
    );
}

#[test]
fn joined_paths_keep_their_explicit_parts() {
    let mut it = run("");
    // The arc's nodes and controls stay as they are when a segment is joined on.
    let a = triple(&mut it, "point(Arc(O, X, Y), 200.5)");
    let b = triple(&mut it, "point(Arc(O, X, Y) -- (0,2,0), 200.5)");
    assert_eq!(a, b);
    let b = triple(&mut it, "point(Arc(O, X, Y) .. (0,2,0) .. (1,3,0), 200.5)");
    assert_eq!(a, b);
    assert_eq!(
        triple(&mut it, "point(Arc(O, X, Y) -- (0,2,0), 401)"),
        Vec3::new(0.0, 2.0, 0.0)
    );
    // A Label drawn with label() keeps its own alignment and pen.
    let src = "currentprojection = orthographic((0,0,10), up=Y);\nunitsize(100);\n\
               draw((-0.5,0,0)--(0.5,0,0), 3bp+green);\n\
               label(Label(\"$H$\", align=N, p=red), O, S, blue);";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let red = ink(&pm, |c| c.0 > 150 && c.1 < 100 && c.2 < 100).expect("red");
    assert!(
        ink(&pm, |c| c.2 > 150 && c.0 < 100 && c.1 < 100).is_none(),
        "no blue"
    );
    let line = ink(&pm, |c| c.1 > 100 && c.0 < 80 && c.2 < 80).expect("green");
    assert!(red.3 < line.1, "above the point: {red:?} {line:?}");
}

#[test]
fn a_2d_path_label_sits_right_of_the_path_too() {
    let src = "unitsize(1);\ndraw((0,0)--(100,0), p=3bp+blue, L=Label(\"$x$\", p=red));\n\
               draw((0,0)--(0,1), white);";
    let mut it = run(src);
    let pm = pixmap(&mut it);
    let red = ink(&pm, |c| c.0 > 150 && c.1 < 100 && c.2 < 100).expect("a red label");
    let line = ink(&pm, |c| c.2 > 150 && c.0 < 100).expect("a blue line");
    assert!(red.1 > line.3, "label {red:?} below the line {line:?}");
    let mid = (red.0 + red.2) / 2;
    let line_mid = (line.0 + line.2) / 2;
    assert!((mid as i64 - line_mid as i64).abs() < 6, "{red:?} {line:?}");
}

#[test]
fn an_invisible_label_pen_hides_the_label_where_nullpen_means_unset() {
    // Red labels on a green line: with `p=invisible` no red is drawn; the default pen of a
    // Label (nullpen) takes the Label's colour from the call instead.
    let red = |(r, g, b): (u8, u8, u8)| r > 200 && g < 80 && b < 80;
    let base = "size(200); draw((0,0,0)--(1,0,0), green); ";
    let mut hidden = run(&format!(
        "{base}label(Label(\"WWWW\", p=invisible), (0.5,0,0), red); dot((0,0,0), red+invisible);"
    ));
    assert_eq!(ink(&pixmap(&mut hidden), red), None);
    let mut shown = run(&format!("{base}label(Label(\"WWWW\"), (0.5,0,0), red);"));
    assert!(ink(&pixmap(&mut shown), red).is_some());
}

#[test]
fn a_graph3_axis_without_its_ends_says_dq_lacks_the_bounds_form() {
    let e = error_of("xaxis3(Label(\"$x$\", position=EndPoint));");
    assert!(e.contains("`xaxis3` without xmin and xmax"), "{e}");
    let e = error_of("zaxis3(L=\"z\", axis=XYZero, p=blue);");
    assert!(e.contains("`zaxis3` without zmin and zmax"), "{e}");
    // DQ's own form keeps its range, and graph3's with both ends draws.
    run("xaxis3(\"x\"); yaxis3(L=\"y\", ymin=-1, ymax=1);");
}
