//! The screw benchmark's loop written directly in Rust over DQ's algebra core: the native
//! baseline that `bench/screw.dq` is compared with (see bench/README.md).

use dq::algebra::{geometry, Dual, Vec3};
use std::time::Instant;

fn main() -> Result<(), dq::algebra::AlgebraError> {
    let axis = geometry::line(Vec3::new(1.0, 0.0, 0.0), Vec3::Z)?;
    let m = geometry::motor(
        Dual::new(std::f64::consts::PI / 40.0, std::f64::consts::PI / 80.0),
        axis,
    )?;
    let md = m.dagger();
    let mut p = geometry::point(Vec3::new(2.0, 0.0, 0.0));
    let start = Instant::now();
    for _ in 0..200_000 {
        p = std::hint::black_box(m) * p * md;
    }
    let elapsed = start.elapsed();
    let q = geometry::to_point(p)?;
    println!("({},{},{})", q.x, q.y, q.z);
    eprintln!("native loop: {:.3} ms", elapsed.as_secs_f64() * 1e3);
    Ok(())
}
