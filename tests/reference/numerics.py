#!/usr/bin/env python3
"""60-digit references for tests/numerics.rs (run: python3 tests/reference/numerics.py).

Every input is an f64 (a Python float), taken exactly; mpmath 1.3 then computes the exact
mathematical result at 60 significant digits, printed as the nearest f64 (repr) for the Rust
test to compare within a few ulps. Nothing here uses the DQ code: the formulas are the
textbook ones (complex powers for rotations about one axis, 1/sqrt(1-a^2), q*/|q|^2, the
standard rotation matrix).
"""
import mpmath as mp

mp.mp.dps = 60


def f(x):
    """The nearest f64 of an mpmath value, as a Rust literal."""
    v = float(x)
    r = repr(v)
    if r in ("inf", "-inf", "nan"):
        raise ValueError(f"not finite: {x}")
    if "e" not in r and "." not in r:
        r += ".0"
    return r


def emit(name, values):
    print(f"const {name}: [f64; {len(values)}] = [{', '.join(f(v) for v in values)}];")


def quat_mul(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    )


def mpq(q):
    return tuple(mp.mpf(c) for c in q)


def norm(q):
    return mp.sqrt(sum(c * c for c in q))


def rotation_matrix(q):
    w, x, y, z = q
    n2 = w * w + x * x + y * y + z * z
    return [
        (w * w + x * x - y * y - z * z) / n2, 2 * (x * y - w * z) / n2, 2 * (x * z + w * y) / n2,
        2 * (x * y + w * z) / n2, (w * w - x * x + y * y - z * z) / n2, 2 * (y * z - w * x) / n2,
        2 * (x * z - w * y) / n2, 2 * (y * z + w * x) / n2, (w * w - x * x - y * y + z * z) / n2,
    ]


# ----- 1. small rotations -----
# rotor(1e-14, line(O, Z)) is (1, 0, 0, s) + 0ε with s = sin(0.5e-14) = 0.5e-14 in f64 (the
# Rust test checks these components). Its powers are those of the complex number 1 + s i.
s = mp.mpf(0.5 * 1e-14)
phi = mp.atan(s)  # half the turn of the given (slightly non-unit) rotor
r = mp.sqrt(1 + s * s)
print("// rotor(1e-14, line(O, Z)): screw_angle, then the w and z of its powers 1e6 and 1e6 + 0.5")
emit("SMALL_TURN_ANGLE", [2 * phi])
for name, t in (("SMALL_TURN_POW_INT", mp.mpf(10) ** 6), ("SMALL_TURN_POW_HALF", mp.mpf(10) ** 6 + mp.mpf(0.5))):
    emit(name, [r ** t * mp.cos(t * phi), r ** t * mp.sin(t * phi)])
# rotor(1e-14, line((1,2,0), Z)) is (1, 0, 0, s) + (0, 2s, -s, 0)ε: its square root turns by
# half about the same line, λ^t = r^t (cos tφ + sin tφ k), λ°^t = r^t sin tφ (2, -1, 0).
t = mp.mpf(0.5)
emit("OFFSET_TURN_SQRT", [r ** t * mp.cos(t * phi), r ** t * mp.sin(t * phi), 2 * r ** t * mp.sin(t * phi)])

# ----- 2. asin and acos of a dual number near |a| = 1: the derivative 1/sqrt(1 - a^2) -----
ASIN_POINTS = [1 - 1e-10, -(1 - 3e-12), 1 - 2.0 ** -53, 1 - 2.0 ** -30, 0.5, -0.999999]
print("// asin(dual(a, 1)).b at", ", ".join(repr(a) for a in ASIN_POINTS))
emit("ASIN_DERIVATIVE", [1 / mp.sqrt(1 - mp.mpf(a) ** 2) for a in ASIN_POINTS])
emit("ASIN_VALUE", [mp.asin(mp.mpf(a)) for a in ASIN_POINTS])
emit("ACOS_VALUE", [mp.acos(mp.mpf(a)) for a in ASIN_POINTS])

# ----- 3. norms, unit, inverse, matrix, rotate from 1e-300 to 1e300 -----
UNIT_TINY = (3e-160, 4e-160, 0.0, 0.0)
q = mpq(UNIT_TINY)
print("// unit(quat(3e-160, 4e-160, 0, 0))")
emit("UNIT_TINY", [c / norm(q) for c in q])
print("// abs(quat(1e300, 1e300, 0, 0)), abs(quat(1e-300, -2e-300, 3e-300, 4e-300))")
emit("NORM_HUGE_TINY", [norm(mpq((1e300, 1e300, 0.0, 0.0))), norm(mpq((1e-300, -2e-300, 3e-300, 4e-300)))])
print("// unit(quat(1e-300, -2e-300, 3e-300, 4e-300)), unit(quat(1e300, -2e300, 3e300, 4e300))")
for name, raw in (("UNIT_1E_M300", (1e-300, -2e-300, 3e-300, 4e-300)), ("UNIT_1E300", (1e300, -2e300, 3e300, 4e300))):
    q = mpq(raw)
    emit(name, [c / norm(q) for c in q])
print("// inverse(quat(1e-160, 2e-160, -3e-160, 4e-160)), inverse(quat(1e200, 1e200, 1e200, -1e200))")
for name, raw in (("INVERSE_TINY", (1e-160, 2e-160, -3e-160, 4e-160)), ("INVERSE_HUGE", (1e200, 1e200, 1e200, -1e200))):
    q = mpq(raw)
    n2 = sum(c * c for c in q)
    emit(name, [q[0] / n2, -q[1] / n2, -q[2] / n2, -q[3] / n2])
print("// matrix(quat(1e-200, 2e-200, 3e-200, 4e-200)), row by row")
emit("MATRIX_TINY", rotation_matrix(mpq((1e-200, 2e-200, 3e-200, 4e-200))))
print("// rotate(quat(1e300, 2e300, -1e300, 5e299), (1, 2, 3)): vec(q p q^-1)")
q = mpq((1e300, 2e300, -1e300, 5e299))
qinv = (q[0], -q[1], -q[2], -q[3])
rotated = quat_mul(quat_mul(q, (0, 1, 2, 3)), qinv)
n2 = sum(c * c for c in q)
emit("ROTATE_HUGE", [c / n2 for c in rotated[1:]])
print("// abs((1e300, 1e300, 1e300)), unit((1e-310, 2e-310, 2e-310)) (subnormal coordinates)")
emit("TRIPLE_NORM_HUGE", [norm(mpq((1e300, 1e300, 1e300)))])
v = mpq((1e-310, 2e-310, 2e-310))
emit("TRIPLE_UNIT_SUBNORMAL", [c / norm(v) for c in v])
# The dual norm |Q| = |q| + ((q, q°)/|q|)ε and the full normalisation of a dual quaternion
# whose parts are around 1e300 and 1e-160.
q, qo = mpq((1e300, 1e300, 0.0, 0.0)), mpq((1e300, 0.0, 0.0, 0.0))
print("// abs(dualquat(quat(1e300, 1e300, 0, 0), quat(1e300, 0, 0, 0)))")
emit("DQ_ABS_HUGE", [norm(q), sum(a * b for a, b in zip(q, qo)) / norm(q)])
q, qo = mpq((3e-160, 4e-160, 0.0, 0.0)), mpq((1e-160, 0.0, 2e-160, 0.0))
n = norm(q)
u = [c / n for c in q]
k = sum(a * b for a, b in zip(u, qo)) / n
print("// unit(dualquat(quat(3e-160, 4e-160, 0, 0), quat(1e-160, 0, 2e-160, 0))): q then q°")
emit("DQ_UNIT_TINY", u + [b / n - a * k for a, b in zip(u, qo)])

# ----- 4. integer powers of a dual number with exponents beyond 2^53 -----
# dual(a, 1)^n = a^n + n a^(n-1) ε for a = -(1 - 2^-53), n = -(2^62 + 1) (odd: negative).
a, n = mp.mpf(-(1 - 2.0 ** -53)), -(2 ** 62 + 1)
print("// dual(-(1 - 2^-53), 1)^-(2^62 + 1)")
emit("DUAL_POWI_HUGE", [a ** n, n * a ** (n - 1)])

# ----- 5. sinc'(x)/x = (x cos x - sin x)/x^3, for the unit test in src/algebra/screw.rs -----
SINC_POINTS = [1e-8, 0.05, 0.1, 0.5, 1.0, 1.4, 1.49, 1.5, 2.0, 3.0]
print("// (x cos x - sin x)/x^3 at", ", ".join(repr(x) for x in SINC_POINTS))
emit("SINC_PRIME_OVER_X", [(mp.mpf(x) * mp.cos(x) - mp.sin(x)) / mp.mpf(x) ** 3 for x in SINC_POINTS])
