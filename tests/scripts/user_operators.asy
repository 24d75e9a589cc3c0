// User-defined operators on structs and on built-in types, and casts.
struct V {
  real x, y;
  void operator init(real x, real y) { this.x = x; this.y = y; }
}
V operator +(V a, V b) { return V(a.x + b.x, a.y + b.y); }
V operator -(V a, V b) { return V(a.x - b.x, a.y - b.y); }
V operator -(V a) { return V(-a.x, -a.y); }
V operator *(real k, V a) { return V(k * a.x, k * a.y); }
V operator *(V a, real k) { return k * a; }
real operator *(V a, V b) { return a.x * b.x + a.y * b.y; }
V operator /(V a, real k) { return V(a.x / k, a.y / k); }
V operator ^(V a, int n) { V r = V(1, 1); for (int i = 0; i < n; ++i) r = V(r.x * a.x, r.y * a.y); return r; }
bool operator ==(V a, V b) { return a.x == b.x && a.y == b.y; }
bool operator !=(V a, V b) { return !(a == b); }
bool operator <(V a, V b) { return a * a < b * b; }
bool operator <=(V a, V b) { return a * a <= b * b; }
bool operator >(V a, V b) { return b < a; }
bool operator >=(V a, V b) { return b <= a; }
string str(V v) { return "(" + string(v.x) + "," + string(v.y) + ")"; }

V a = V(1, 2), b = V(3, 4);
write(str(a + b) + " " + str(a - b) + " " + str(-a));
write(str(2 * a) + " " + str(a * 3) + " " + str(b / 2) + " " + str(a ^ 3));
write(a * b);
write(a == V(1, 2), a != V(1, 2), a == b);
write(a < b, a <= b, a > b, a >= b);
write(str(a + 2 * b - -a));

// An operator for built-in types.
triple operator *(triple a, triple b) { return (a.x * b.x, a.y * b.y, a.z * b.z); }
write((1, 2, 3) * (4, 5, 6));

// Implicit and explicit casts.
V operator cast(pair p) { return V(p.x, p.y); }
pair operator cast(V v) { return (v.x, v.y); }
real operator ecast(V v) { return sqrt(v * v); }
V c = (3, 4);
write(str(c));
pair p = c;
write(p);
write((real) c);
V d = c + V(1, 1);
write(str(d));

// Compound assignment on a struct uses the user's operator: `a += b` is `a = a + b`.
struct U { real x; }
U operator +(U a, U b) { U r; r.x = a.x + b.x; return r; }
U operator *(U a, real k) { U r; r.x = a.x * k; return r; }
U u; u.x = 1;
U shared = u;
u += u;
write(u.x, shared.x);
U[] us = {u};
us[0] *= 3;
write(us[0].x);
struct Holder { U v; }
Holder h; h.v.x = 5;
h.v += u;
write(h.v.x);
