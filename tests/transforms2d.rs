//! 2-D transforms: the errors of bad arguments and of products that do not exist, and a
//! transformed path drawn where the transform puts it. (Their values against asy's are
//! `tests/scripts/transforms2d.asy`.)

use dq::Interpreter;

fn outcome(code: &str) -> Result<String, String> {
    let mut dq = Interpreter::new();
    dq.capture_output();
    match dq.run("t.asy", code) {
        Ok(()) => Ok(dq.take_output()),
        Err(d) => Err(dq.render(&d, false)),
    }
}

#[test]
fn bad_arguments_are_spanned_errors() {
    for (code, words) in [
        ("reflect((1,1), (1,1));", "same point"),
        ("inverse(scale(0));", "singular"),
        ("inverse(scale(1, 0) * rotate(30));", "singular"),
        ("rotate(inf);", "angle"),
        ("rotate(30, (inf - inf, 0));", "rotate"),
        ("shift(inf, 0);", "shift"),
        ("scale(inf - inf);", "factor"),
        ("slant(inf);", "slant"),
        ("xscale(inf);", "xscale"),
    ] {
        let e = outcome(code).expect_err(code);
        assert!(e.contains(words) && e.contains("t.asy:1"), "{code}: {e}");
    }
}

#[test]
fn products_that_do_not_exist_are_type_errors() {
    for code in [
        "transform t = shift(1, 2); path3 g = (0,0,0)--(1,1,1); t * g;",
        "transform t = shift(1, 2); (1,2) * t;",
        "transform t = shift(1, 2); transform3 u = shift(X); t * u;",
    ] {
        let e = outcome(code).expect_err(code);
        assert!(e.contains("does not apply"), "{code}: {e}");
    }
}

/// `transform` and `transform3` are different types, as in asy.
#[test]
fn a_transform_is_not_a_transform3() {
    let e = outcome("transform3 u = shift(1, 2);").expect_err("a transform is no transform3");
    assert!(e.contains("transform"), "{e}");
    assert_eq!(
        outcome("transform t; write(t); write(shift((1,2)) * (1,1));").unwrap(),
        "(0,0,1,0,0,1)\n(2,3)\n"
    );
}

/// A circle moved and scaled by a transform is drawn where `circle(c, r)` is: the two
/// pictures are the same image.
#[test]
fn a_transformed_circle_is_drawn_as_the_circle_it_is() {
    let png = |code: &str| {
        let mut dq = Interpreter::new();
        dq.capture_output();
        dq.run("t.asy", code).unwrap();
        dq.png().unwrap()
    };
    let moved = png("size(100); draw((0,0)--(4,0)); fill(shift(3,1) * scale(0.5) * unitcircle);");
    let made = png("size(100); draw((0,0)--(4,0)); fill(circle((3,1), 0.5));");
    assert_eq!(moved, made);
    let other = png("size(100); draw((0,0)--(4,0)); fill(circle((1,1), 0.5));");
    assert_ne!(moved, other);
}

#[test]
fn a_transforms_fields_are_read_only_and_named_in_the_errors() {
    let e = outcome("transform t = shift(1, 2); t.x = 5;").unwrap_err();
    assert!(
        e.contains("transform has no assignable field `x`") && e.contains("(read only)"),
        "{e}"
    );
    let e = outcome("transform t = shift(1, 2); write(t.q);").unwrap_err();
    assert!(
        e.contains("transform has no field `q`") && e.contains(".xx, .xy"),
        "{e}"
    );
    // A field of a transform3 is not a transform's.
    let e = outcome("import three; transform3 t = shift(X); write(t.x);").unwrap_err();
    assert!(e.contains("transform3 has no field `x`"), "{e}");
    assert_eq!(
        outcome("write(shift(1, 2).y, rotate(90).xy);").unwrap(),
        "2 -1\n"
    );
}
