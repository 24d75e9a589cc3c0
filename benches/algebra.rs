//! The dual-quaternion product and moving a point, beside nalgebra's.

use criterion::{criterion_group, criterion_main, Criterion};
use dq::algebra::geometry::{line, motor, transform, transform_unit};
use dq::algebra::{Dual, DualQuat, Vec3};
use nalgebra as na;
use std::hint::black_box;

fn motors() -> (DualQuat, DualQuat) {
    let a = motor(
        Dual::new(0.7, 1.3),
        line(Vec3::new(1.0, -2.0, 0.5), Vec3::new(0.3, 1.0, -0.4)).unwrap(),
    )
    .unwrap();
    let b = motor(
        Dual::new(-2.1, 0.4),
        line(Vec3::new(-0.5, 0.2, 3.0), Vec3::new(1.0, 0.1, 0.9)).unwrap(),
    )
    .unwrap();
    (a, b)
}

fn to_na(m: DualQuat) -> na::UnitDualQuaternion<f64> {
    na::UnitDualQuaternion::new_unchecked(na::DualQuaternion::from_real_and_dual(
        na::Quaternion::new(m.q.w, m.q.x, m.q.y, m.q.z),
        na::Quaternion::new(m.qo.w, m.qo.x, m.qo.y, m.qo.z),
    ))
}

fn bench(c: &mut Criterion) {
    let (a, b) = motors();
    let (na_a, na_b) = (to_na(a), to_na(b));
    let iso = na_a.to_isometry();
    let p = Vec3::new(0.3, -1.2, 2.5);
    let np = na::Point3::new(p.x, p.y, p.z);

    let mut g = c.benchmark_group("dualquat_product");
    g.bench_function("dq", |bn| bn.iter(|| black_box(a) * black_box(b)));
    g.bench_function("nalgebra", |bn| {
        bn.iter(|| black_box(na_a) * black_box(na_b))
    });
    g.finish();

    let mut g = c.benchmark_group("transform_point");
    g.bench_function("dq_transform", |bn| {
        bn.iter(|| transform(black_box(a), black_box(p)))
    });
    g.bench_function("dq_transform_unit", |bn| {
        bn.iter(|| transform_unit(black_box(a), black_box(p)))
    });
    g.bench_function("nalgebra_isometry", |bn| {
        bn.iter(|| black_box(iso).transform_point(&black_box(np)))
    });
    g.bench_function("nalgebra_unit_dual_quaternion", |bn| {
        bn.iter(|| black_box(na_a).transform_point(&black_box(np)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
