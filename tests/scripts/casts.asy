// C-style casts: `(T)(e)` and `(T) e`, widening or the conversion named after the type.
real x = 3;
int n = 3;
write((real)n / 2);            // int to real
write((real)(1) / 4);
write((dual)(2), (dual) x);     // widening: 2+0ε
write((dualquat)(quat(1, 2, 3, 4)));
write((quat)(1, 2, 3));         // (T)(a, b, c) casts the triple: a pure quaternion
write((pair)(1, 2));
write((string)n + "!");         // string(n)
typedef real R;
write((R)n / 2);                // a typedef names the type too
write((real)n^2, (real)n * 2);  // the cast binds tighter than ^ and *
// Not casts: a parenthesised name that is no type, and a sign after `(x)`.
real f(real t) { return 2t; }
write((f)(3), (f)(3) + 1);
write((x) - 1, (x) + 1);
real twice(real t) {
  var g = f;
  real inner() { return (g)(t); }   // `g` is captured through the `(g)(…)` form
  return inner();
}
write(twice(5));
