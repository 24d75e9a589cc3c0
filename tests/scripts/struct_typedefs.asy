// typedef names any type: a struct, an array of one, a function type.
struct Node { int v = 1; Node next; }
typedef Node N;
N a;
N b = new N;
b.next = a;
write(b.next.v);
write(a == b.next);
typedef N[] Ns;
Ns list = {a, b};
write(list.length);
typedef real F(N);
F twice = new real(N n) { return n.v * 2; };
write(twice(a));
real apply(F f, N n) { return f(n); }
write(apply(twice, b));
