//! What the 2-D picture tests share: running a script through the library, its error text,
//! and how much of a PNG is ink.

#![allow(dead_code)] // each test file uses some of these

use dq::Interpreter;
use tiny_skia::Pixmap;

pub fn run(code: &str) -> Interpreter {
    let mut dq = Interpreter::new();
    dq.capture_output();
    if let Err(d) = dq.run("picture.asy", code) {
        panic!("{code}\n{}", dq.render(&d, false));
    }
    dq
}

pub fn error_of(code: &str) -> String {
    let mut dq = Interpreter::new();
    dq.capture_output();
    match dq.run("picture.asy", code) {
        Ok(()) => panic!("no error from {code}"),
        Err(d) => dq.render(&d, false),
    }
}

/// How much of each pixel is ink (0 white, 1 black), by its luminance.
pub fn ink(pm: &Pixmap) -> Vec<Vec<f64>> {
    (0..pm.height())
        .map(|y| {
            (0..pm.width())
                .map(|x| {
                    let p = pm.pixel(x, y).unwrap().demultiply();
                    let l = (p.red() as f64 + p.green() as f64 + p.blue() as f64) / 765.0;
                    1.0 - l
                })
                .collect()
        })
        .collect()
}

/// The inked area over the square on the shape's widest row and tallest column: π/4 for a
/// disc, 1 for a square, whatever the margins of the picture.
pub fn area_over_box(pm: &Pixmap) -> f64 {
    let ink = ink(pm);
    let total: f64 = ink.iter().flatten().sum();
    let width = ink
        .iter()
        .map(|row| row.iter().sum::<f64>())
        .fold(0.0, f64::max);
    let height = (0..ink[0].len())
        .map(|x| ink.iter().map(|row| row[x]).sum::<f64>())
        .fold(0.0, f64::max);
    total / (width * height)
}
