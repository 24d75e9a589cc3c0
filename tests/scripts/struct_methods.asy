// Methods with `this`, constructors (`operator init`), fields visible unqualified.
struct Interval {
  real lo = 0, hi = 1;
  void operator init(real lo, real hi) {
    this.lo = lo;
    this.hi = hi;
  }
  real width() { return hi - lo; }
  bool contains(real x) { return lo <= x && x <= hi; }
  void shift(real d) { lo += d; hi = hi + d; }
  Interval hull(Interval o) { return Interval(min(lo, o.lo), max(hi, o.hi)); }
  real scaled(real k = 2) { return k * this.width(); }
}
Interval i = Interval(0.5, 2);
write(i.hi - i.lo);
write(i.width());
write(i.contains(1), i.contains(3));
i.shift(1);
write(i.lo, i.hi);
Interval d;
write(d.lo, d.hi, d.width());
Interval h = i.hull(Interval(-1, 0));
write(h.lo, h.hi);
write(h.scaled(), h.scaled(3));

// Overloaded constructors and methods.
struct V {
  real x, y;
  void operator init(real x, real y) { this.x = x; this.y = y; }
  void operator init(real s) { x = s; y = s; }
  real dot(V o) { return x * o.x + y * o.y; }
  real dot(real k) { return k * (x + y); }
}
V a = V(1, 2), b = V(3);
write(a.dot(b), a.dot(10));

// A closure inside a method reads the fields through `this`.
struct Counter {
  int n;
  int step = 1;
  int next() { int bump() { n += step; return n; } return bump(); }
}
Counter c;
c.step = 5;
c.next();
write(c.next(), c.n);

// Methods of a struct declared in a function.
real area(real w, real h) {
  struct Rect { real w, h; real area() { return w * h; } }
  Rect r;
  r.w = w;
  r.h = h;
  return r.area();
}
write(area(3, 4));

// A method calls another by its name alone: `width()` is `this.width()`.
struct Span {
  real lo = 0, hi = 1;
  real width() { return hi - lo; }
  real half() { return width() / 2; }
  real mid() { return lo + half(); }
  bool wider(Span o) { return width() > o.width(); }
}
Span s;
s.hi = 5;
write(s.half(), s.mid());
write(s.wider(new Span));
