// Static members: one variable or function of the struct, read as Name.x.
struct A {
  static int count = 2;
  static int twice(int x) { return 2 * x; }
  static int twice(real x) { return 3; }
  static int nextId() { count += 1; return count; }
  int m = count + 1;
  int id = nextId();
  int get() { return count * 10 + m; }
  void operator init(int m) { this.m = m; ++count; }
}
write(A.count);
A.count = 5;
A a;
write(a.m, a.id, a.get());
write(A.twice(3), A.twice(0.5));
A b = A(7);
write(A.count, b.get());
A.count += 1;
write(A.count);
write(A.nextId(), A.count);

// In a function, and read by a closure.
int f() {
  struct Tally { static int total; void add(int n) { total += n; } }
  Tally t;
  t.add(3);
  t.add(4);
  int read() { return Tally.total; }
  return read();
}
write(f());
write(f());
