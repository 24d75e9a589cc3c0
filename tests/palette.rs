//! The palette module: the palettes against Asymptote 2.85's (`import palette;`, the
//! colours it writes), `palette(f, …)`, and a surface coloured by a function of its points,
//! `s.colors(palette(s.map(f), …))`, blended across each face (pixel checks).

use dq::render::Rgb;
use dq::{Interpreter, Value};
use tiny_skia::Pixmap;

fn run(src: &str) -> Interpreter {
    let mut it = Interpreter::new();
    it.capture_output();
    if let Err(d) = it.run("p.asy", src) {
        panic!("{src}\n{}", it.render(&d, false));
    }
    it
}

fn error_of(src: &str) -> String {
    let mut it = Interpreter::new();
    it.capture_output();
    match it.run("p.asy", src) {
        Ok(()) => panic!("expected an error from {src}"),
        Err(d) => it.render(&d, false),
    }
}

fn colors(it: &mut Interpreter, expr: &str) -> Vec<Rgb> {
    let Ok(Value::Array(a)) = it.eval(expr) else {
        panic!("{expr} is no array")
    };
    let out = a
        .borrow()
        .iter()
        .map(|p| match p {
            Value::Pen(p) => p.rgb(),
            other => panic!("{other:?}"),
        })
        .collect();
    out
}

fn rgb(r: f64, g: f64, b: f64) -> Rgb {
    Rgb { r, g, b }
}

#[test]
fn the_palettes_are_asymptotes() {
    let mut it = run("import palette;");
    // asy 2.85: `pen[] r = Rainbow(10); for (pen q : r) write(colors(q));`
    let want = [
        (1.0, 0.0, 1.0),
        (0.5, 0.0, 1.0),
        (0.0, 0.0, 1.0),
        (0.0, 0.5, 1.0),
        (0.0, 1.0, 1.0),
        (0.0, 1.0, 0.5),
        (0.0, 1.0, 0.0),
        (0.5, 1.0, 0.0),
        (1.0, 1.0, 0.0),
        (1.0, 0.5, 0.0),
        (1.0, 0.0, 0.0),
    ];
    let got = colors(&mut it, "Rainbow(10)");
    assert_eq!(got, want.map(|(r, g, b)| rgb(r, g, b)).to_vec());
    // Wheel(10): 12 pens, [3] = (0.5, 0, 1), [11] = (1, 0.5, 0).
    let w = colors(&mut it, "Wheel(10)");
    assert_eq!(
        (w.len(), w[3], w[11]),
        (12, rgb(0.5, 0.0, 1.0), rgb(1.0, 0.5, 0.0))
    );
    // Gradient(3, red, blue, green): 6 pens, [1] = (0.5, 0, 0.5), [4] = (0, 0.5, 0.5); the
    // pens may come as an array.
    for call in [
        "Gradient(3, red, blue, green)",
        "Gradient(3, new pen[] {red, blue, green})",
    ] {
        let g = colors(&mut it, call);
        assert_eq!(
            (g.len(), g[1], g[4]),
            (6, rgb(0.5, 0.0, 0.5), rgb(0.0, 0.5, 0.5)),
            "{call}"
        );
    }
    // The default lengths: 32766, 32766, 256, 256.
    for (call, n) in [
        ("Rainbow()", 32766),
        ("Wheel()", 32766),
        ("Grayscale()", 256),
        ("Gradient(red, blue)", 256),
    ] {
        assert_eq!(colors(&mut it, call).len(), n, "{call}");
    }
    // palette(new real[] {0, 0.12, 0.13, 1, 0.5}, Grayscale(5)): grey 0, 0, 0.25, 1, 0.5.
    let p = colors(
        &mut it,
        "palette(new real[] {0, 0.12, 0.13, 1, 0.5}, Grayscale(5))",
    );
    let grey = |x: f64| rgb(x, x, x);
    assert_eq!(
        p,
        vec![grey(0.0), grey(0.0), grey(0.25), grey(1.0), grey(0.5)]
    );
}

#[test]
fn map_gives_each_faces_corner_values_and_palette_their_pens() {
    let mut it = run("import three; import palette;
         surface s = surface(new triple(pair uv) { return (uv.x, uv.y, uv.x + 10uv.y); },
                             (0, 0), (2, 1), 2, 1);
         real[][] f = s.map(zpart);");
    // Faces (0, 0) and (1, 0); corners (i,j), (i+1,j), (i+1,j+1), (i,j+1); z = u + 10v.
    let Ok(Value::Array(f)) = it.eval("f") else {
        panic!()
    };
    let rows: Vec<Vec<f64>> = f
        .borrow()
        .iter()
        .map(|r| match r {
            Value::Array(r) => r.borrow().iter().map(|x| x.as_real().unwrap()).collect(),
            _ => panic!(),
        })
        .collect();
    assert_eq!(
        rows,
        vec![vec![0.0, 1.0, 11.0, 10.0], vec![1.0, 2.0, 12.0, 11.0]]
    );
    // Over [0, 12] with 13 greys, value x is grey x/12.
    let p = colors(&mut it, "palette(f, Grayscale(13))[1]");
    let grey = |x: f64| rgb(x / 12.0, x / 12.0, x / 12.0);
    let want = [1.0, 2.0, 12.0, 11.0].map(grey);
    for (g, w) in p.iter().zip(want) {
        assert!((g.r - w.r).abs() < 1e-15, "{p:?}");
    }
}

/// The grey level of a pixel (0 black, 1 white).
fn level(pm: &Pixmap, x: u32, y: u32) -> f64 {
    let c = pm.pixel(x, y).unwrap().demultiply();
    (c.red() as f64 + c.green() as f64 + c.blue() as f64) / 765.0
}

#[test]
fn a_coloured_face_blends_its_corner_colours_across_it() {
    // One flat face seen from above, black on its left edge and white on its right, no
    // light: the grey goes up linearly from left to right, as bilinear blending does.
    let mut it = run("import three; import palette; size(200, 200);
         currentprojection = orthographic((0, 0, 10), up=Y);
         surface s = surface(new triple(pair uv) { return (uv.x, uv.y, 0); }, (0, 0), (1, 1), 1, 1);
         s.colors(palette(s.map(xpart), new pen[] {black, white}));
         draw(s, nolight);");
    let pm = it.picture().render().unwrap();
    let (w, h) = (pm.width(), pm.height());
    let row = h / 2;
    for k in 1..10 {
        let x = w * k / 10;
        let want = k as f64 / 10.0;
        let got = level(&pm, x, row);
        // Within the pieces the face is drawn as (6 across: a step of 1/6 at most).
        assert!((got - want).abs() < 0.1, "at {k}/10: {got} vs {want}");
    }
    assert!(level(&pm, w / 20, row) < 0.15 && level(&pm, w - w / 20, row) > 0.85);
    // The same surface uncoloured is one grey.
    let mut plain = run(
        "import three; size(200, 200); currentprojection = orthographic((0, 0, 10), up=Y);
         draw(surface(new triple(pair uv) { return (uv.x, uv.y, 0); }, (0, 0), (1, 1), 1, 1), gray(0.5), nolight);",
    );
    let pm = plain.picture().render().unwrap();
    assert!((level(&pm, w / 10, row) - level(&pm, w * 9 / 10, row)).abs() < 0.01);
}

#[test]
fn a_coloured_surface_is_coloured_in_the_svg_and_the_pdf_too() {
    let src = "import three; import palette; size(100, 100);
         currentprojection = orthographic((0, 0, 10), up=Y);
         surface s = surface(new triple(pair uv) { return (uv.x, uv.y, 0); }, (0, 0), (1, 1), 2, 2);
         s.colors(palette(s.map(xpart), new pen[] {red, blue}));
         draw(s, nolight);";
    let mut it = run(src);
    let svg = it.picture().to_svg().unwrap();
    // 4 faces of 6 × 6 pieces, red at the left, blue at the right, mixtures between.
    assert_eq!(svg.matches("<path ").count(), 4 * 36, "{}", &svg[..300]);
    assert!(svg.contains("fill=\"#") && !svg.contains("fill=\"#e6e6e6\""));
    let pdf = it.picture().to_pdf().unwrap();
    assert!(pdf.starts_with(b"%PDF"));
}

#[test]
fn bad_palettes_and_colourings_are_errors_with_their_reason() {
    let surface = "import three; import palette;
        surface s = surface(new triple(pair uv) { return (uv.x, uv.y, 0); }, (0, 0), (1, 1), 2, 2);";
    let e = error_of(&format!(
        "{surface} s.colors(new pen[][] {{{{red, red, red, red}}}});"
    ));
    assert!(e.contains("1 colour lists for a surface of 4 faces"), "{e}");
    let e = error_of(&format!(
        "{surface} pen[] c = {{red, red}}; s.colors(new pen[][] {{c, c, c, c}});"
    ));
    assert!(e.contains("face 0 has 2 pens"), "{e}");
    let e = error_of("import palette; palette(new real[] {0, inf}, Grayscale());");
    assert!(e.contains("not finite"), "{e}");
    let e = error_of("import palette; Gradient(red);");
    assert!(e.contains("at least 2 colors"), "{e}");
    let e = error_of("import palette; Gradient(3, red, 2.5);");
    assert!(e.contains("Gradient takes pens"), "{e}");
    let e = error_of("import palette; Grayscale(1);");
    assert!(e.contains("NColors must be at least 2"), "{e}");
    let e = error_of("import palette; Rainbow(1000000000000);");
    assert!(e.contains("exceeds the limit"), "{e}");
}

#[test]
fn a_palette_bar_runs_from_min_to_max_along_its_longer_side() {
    // A vertical bar from black (bottom) to white (top), no labels: the grey at height t of
    // the bar is t (to the 256 strips it is painted as).
    let mut it = run("import palette; size(100, 400);
         palette(0, 1, (0, 0), (1, 10), Gradient(black, white), nullpen, labels=0);");
    let pm = it.picture().render().unwrap();
    let (w, h) = (pm.width(), pm.height());
    for k in 1..10 {
        let y = h - h * k / 10;
        let want = k as f64 / 10.0;
        let got = level(&pm, w / 2, y);
        assert!((got - want).abs() < 0.03, "at {k}/10: {got}");
    }
    // Horizontal when wider than tall: the grey grows to the right.
    let mut it = run("import palette; size(400, 100);
         palette(0, 1, (0, 0), (10, 1), Gradient(black, white), nullpen, labels=0);");
    let pm = it.picture().render().unwrap();
    let (w, h) = (pm.width(), pm.height());
    assert!(level(&pm, w / 10, h / 2) < 0.15 && level(&pm, w * 9 / 10, h / 2) > 0.85);
    // With labels and a title it runs, and bad ranges and boxes are errors.
    run("import palette; palette(\"$z$\", -1, 1, (0, 0), (0.1, 2), Rainbow());");
    let e = error_of("import palette; palette(1, 1, (0, 0), (1, 1), Rainbow());");
    assert!(e.contains("the first below the second"), "{e}");
    let e = error_of("import palette; palette(0, 1, (0, 0), (0, 1), Rainbow());");
    assert!(e.contains("must differ in x and in y"), "{e}");
    let e = error_of("import palette; palette(0, 1, (0, 0), (1, 1), new pen[]);");
    assert!(e.contains("has no pens"), "{e}");
}

#[test]
fn a_surface_is_coloured_wherever_it_is_held_but_not_where_it_was_drawn() {
    let src = |draws: &str| {
        format!(
            "import three; import palette; size(100, 100);
             currentprojection = orthographic((0, 0, 10), up=Y);
             surface s = surface(new triple(pair uv) {{ return (uv.x, uv.y, 0); }}, (0, 0), (1, 1), 1, 1);
             surface t = s;
             {draws}"
        )
    };
    let red_at_centre = |code: &str| {
        let mut it = run(code);
        let pm = it.picture().render().unwrap();
        let c = pm
            .pixel(pm.width() / 2, pm.height() / 2)
            .unwrap()
            .demultiply();
        c.red() > 200 && c.green() < 60 && c.blue() < 60
    };
    let colour = "s.colors(palette(s.map(xpart), new pen[] {red, red}));";
    // Coloured through s, drawn through t: red.
    assert!(red_at_centre(&src(&format!("{colour} draw(t, nolight);"))));
    // Drawn before it was coloured: the surface pen's grey.
    assert!(!red_at_centre(&src(&format!("draw(t, nolight); {colour}"))));
}

#[test]
fn a_coloured_surface_keeps_its_pens_opacity_and_its_light() {
    let centre = |draw: &str| {
        let mut it = run(&format!(
            "import three; import palette; size(100, 100);
             currentprojection = orthographic((1, 0.5, 10), up=Y);
             surface s = surface(new triple(pair uv) {{ return (uv.x, uv.y, 0.3uv.x); }}, (0, 0), (1, 1), 1, 1);
             s.colors(palette(s.map(xpart), new pen[] {{red, red}}));
             {draw}"
        ));
        let pm = it.picture().render().unwrap();
        let c = pm
            .pixel(pm.width() / 2, pm.height() / 2)
            .unwrap()
            .demultiply();
        (c.red(), c.green(), c.blue())
    };
    let flat = centre("draw(s, nolight);");
    assert_eq!(flat, (255, 0, 0));
    // Half transparent over the white page: pink.
    let (r, g, b) = centre("draw(s, opacity(0.5), nolight);");
    assert!(r > 250 && (120..=135).contains(&g) && g == b, "{r} {g} {b}");
    // Lit: a darker red, as the uncoloured faces are shaded.
    let (r, g, b) = centre("draw(s);");
    assert!(r < 250 && r > 50 && g == 0 && b == 0, "{r} {g} {b}");
}
