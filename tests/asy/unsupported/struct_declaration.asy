// A struct with a constructor, in the library's style: DQ's structs have fields only, no
// `operator init` (yet).
struct Interval {
  real lo, hi;

  void operator init(real lo, real hi) {
    this.lo = lo;
    this.hi = hi;
  }
}

Interval i = Interval(0.5, 2);
write(i.hi - i.lo);
