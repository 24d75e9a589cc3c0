//! The talk's library's operators on Dual, Quaternion and DualQuaternion, as hidden
//! built-ins (`__talk_add`, …) that the checker calls for `+ - * / ^` once the library is
//! imported (see `check/talk.rs`).

use super::arith::*;
use crate::algebra::{Dual, DualQuat, Quat, Vec3};
use crate::runtime::{RtError, Runtime};
use crate::stdlib::convert::{FromValue, IntoResult};
use crate::stdlib::core::builtin;
use crate::stdlib::Builtin;
use crate::value::Value;

pub(super) fn dual_operators() -> Vec<Builtin> {
    vec![
        builtin!("dual __talk_pow(dual z, int n)", "", |z: Dual, n: i64| {
            dual_powi(z, n)
        }),
        builtin!("dual __talk_pow(dual z, real x)", "", |z: Dual, x: f64| {
            dual_powf(z, x)
        }),
        builtin!(
            "dual __talk_add(dual z1, dual z2)",
            "",
            |x: Dual, y: Dual| d_add(x, y)
        ),
        builtin!("dual __talk_add(dual z, real a)", "", |z: Dual, a: f64| {
            Dual::new(z.a + a, z.b)
        }),
        builtin!("dual __talk_add(real a, dual z)", "", |a: f64, z: Dual| {
            Dual::new(z.a + a, z.b)
        }),
        builtin!(
            "dual __talk_sub(dual z1, dual z2)",
            "",
            |x: Dual, y: Dual| d_sub(x, y)
        ),
        builtin!("dual __talk_sub(dual z, real a)", "", |z: Dual, a: f64| {
            Dual::new(z.a - a, z.b)
        }),
        builtin!("dual __talk_sub(real a, dual z)", "", |a: f64, z: Dual| {
            Dual::new(a - z.a, -z.b)
        }),
        builtin!(
            "dual __talk_mul(dual z1, dual z2)",
            "",
            |x: Dual, y: Dual| d_mul(x, y)
        ),
        builtin!("dual __talk_mul(dual z, real x)", "", |z: Dual, x: f64| {
            d_scale(z, x)
        }),
        builtin!("dual __talk_mul(real x, dual z)", "", |x: f64, z: Dual| {
            d_scale(z, x)
        }),
        builtin!(
            "dual __talk_div(dual z1, dual z2)",
            "",
            |x: Dual, y: Dual| divided(y.a, || Dual::new(
                x.a / y.a,
                (x.b * y.a - x.a * y.b) / (y.a * y.a)
            ))
        ),
        builtin!("dual __talk_div(dual z, real x)", "", |z: Dual, x: f64| {
            divided(x, || Dual::new(z.a / x, z.b / x))
        }),
    ]
}

pub(super) fn quaternion_operators() -> Vec<Builtin> {
    vec![
        builtin!(
            "quat __talk_add(quat q, triple v)",
            "",
            |q: Quat, v: Vec3| with_vec(q.w, q.vector() + v)
        ),
        builtin!(
            "quat __talk_add(triple v, quat q)",
            "",
            |v: Vec3, q: Quat| with_vec(q.w, q.vector() + v)
        ),
        builtin!("quat __talk_add(quat q, real a)", "", |q: Quat, a: f64| {
            with_vec(q.w + a, q.vector())
        }),
        builtin!("quat __talk_add(real a, quat q)", "", |a: f64, q: Quat| {
            with_vec(q.w + a, q.vector())
        }),
        builtin!(
            "quat __talk_add(quat q1, quat q2)",
            "",
            |p: Quat, q: Quat| q_add(p, q)
        ),
        builtin!(
            "quat __talk_sub(quat q, triple v)",
            "",
            |q: Quat, v: Vec3| with_vec(q.w, q.vector() - v)
        ),
        builtin!(
            "quat __talk_sub(triple v, quat q)",
            "",
            |v: Vec3, q: Quat| with_vec(-q.w, v - q.vector())
        ),
        builtin!("quat __talk_sub(quat q, real a)", "", |q: Quat, a: f64| {
            with_vec(q.w - a, q.vector())
        }),
        builtin!("quat __talk_sub(real a, quat q)", "", |a: f64, q: Quat| {
            with_vec(a - q.w, -q.vector())
        }),
        builtin!(
            "quat __talk_sub(quat q1, quat q2)",
            "",
            |p: Quat, q: Quat| with_vec(p.w - q.w, p.vector() - q.vector())
        ),
        builtin!("quat __talk_mul(real a, quat q)", "", |a: f64, q: Quat| {
            q_scale(a, q)
        }),
        builtin!("quat __talk_mul(quat q, real a)", "", |q: Quat, a: f64| {
            q_scale(a, q)
        }),
        builtin!(
            "quat __talk_mul(quat q1, quat q2)",
            "",
            |p: Quat, q: Quat| q_mul(p, q)
        ),
        builtin!("quat __talk_div(quat q, real x)", "", |q: Quat, x: f64| {
            divided(x, || q_div(q, x))
        }),
        builtin!(
            "quat __talk_div(quat q1, quat q2)",
            "",
            |p: Quat, q: Quat| {
                let n = q_abs2(q);
                divided(n, || q_mul(p, q_div(q_conj(q), n)))
            }
        ),
    ]
}

pub(super) fn dualquaternion_operators() -> Vec<Builtin> {
    vec![
        builtin!(
            "dualquat __talk_add(dualquat Q, dualquat P)",
            "",
            |q: DualQuat, p: DualQuat| dq_add(q, p)
        ),
        builtin!(
            "dualquat __talk_add(dualquat Q, dual d)",
            "",
            |q: DualQuat, d: Dual| dual_plus(d, q)
        ),
        builtin!(
            "dualquat __talk_add(dual d, dualquat Q)",
            "",
            |d: Dual, q: DualQuat| dual_plus(d, q)
        ),
        builtin!(
            "dualquat __talk_sub(dualquat Q, dualquat P)",
            "",
            |q: DualQuat, p: DualQuat| { DualQuat::new(q_sub(q.q, p.q), q_sub(q.qo, p.qo)) }
        ),
        builtin!(
            "dualquat __talk_sub(dualquat Q, dual d)",
            "",
            |q: DualQuat, d: Dual| { q.with_q0(d_sub(q0(q), d)) }
        ),
        builtin!(
            "dualquat __talk_sub(dual d, dualquat Q)",
            "",
            |d: Dual, q: DualQuat| {
                DualQuat::new(q_neg(q.q), q_neg(q.qo)).with_q0(d_sub(d, q0(q)))
            }
        ),
        builtin!(
            "dualquat __talk_mul(dualquat Q, real a)",
            "",
            |q: DualQuat, a: f64| dq_scale(a, q)
        ),
        builtin!(
            "dualquat __talk_mul(real a, dualquat Q)",
            "",
            |a: f64, q: DualQuat| dq_scale(a, q)
        ),
        builtin!(
            "dualquat __talk_mul(dualquat Q, dual d)",
            "",
            |q: DualQuat, d: Dual| dual_times(d, q)
        ),
        builtin!(
            "dualquat __talk_mul(dual d, dualquat Q)",
            "",
            |d: Dual, q: DualQuat| dual_times(d, q)
        ),
        builtin!(
            "dualquat __talk_mul(dualquat Q, dualquat P)",
            "",
            |q: DualQuat, p: DualQuat| dq_mul(q, p)
        ),
        builtin!(
            "dualquat __talk_div(dualquat Q, real a)",
            "",
            |q: DualQuat, a: f64| divided(a, || DualQuat::new(q_div(q.q, a), q_div(q.qo, a)))
        ),
        builtin!(
            "dualquat __talk_div(dualquat Q, dual d)",
            "",
            |q: DualQuat, d: Dual| divided(d.a, || dual_times(
                Dual::new(1.0 / d.a, -d.b / (d.a * d.a)),
                q
            ))
        ),
    ]
}
