// User-defined structs: fields with defaults, new, reference semantics, null.
struct Node { int v = 3; Node next; }
Node n;
write(n.v);
write(n.next == null);
Node m = n;          // shares the instance
m.v = 5;
write(n.v);
write(m == n);
Node k = new Node;
write(k == n);
write(k != n);
k.v += 2;
k.v *= 10;
write(k.v);
write(++k.v);
write(++k.v);
write(k.v);

// Defaults may use variables in scope and the fields above them.
real scale = 2;
struct P { real x = scale; real y = x * 3; pair z = (x, y); string s = "p"; }
P p;
write(p.x);
write(p.y);
write(p.z);
write(p.s + "!");
scale = 10;
P p2;
write(p2.y);
write(p.y);

// Arrays of structs.
Node[] a = new Node[2];
write(a.length);
a[0] = k;
a[1] = new Node;
a[1].v = 7;
write(a[0].v + a[1].v);
Node[] b;
b.push(k);
b[0].v = 100;
write(k.v);
Node[] c = {n, k, n};
write(c[2].v);

// Parameters and results share the instance.
Node make(int v) { Node r; r.v = v; return r; }
write(make(9).v);
void bump(Node x) { x.v += 1; }
Node w = make(41);
bump(w);
write(w.v);

// A linked list through the self-typed field.
Node head = null;
for (int i = 1; i <= 4; ++i) {
  Node cell = new Node;
  cell.v = i * i;
  cell.next = head;
  head = cell;
}
int sum = 0;
for (Node it = head; it != null; it = it.next) sum += it.v;
write(sum);
write(head.next.next.v);

// Captured by closures.
Node counter = new Node;
counter.v = 0;
int tick() { counter.v += 1; return counter.v; }
tick(); tick();
write(tick());
write(counter.v);

// A struct declared in a function, used by a nested one.
int inner() {
  struct Acc { int total = 1; }
  Acc acc;
  void add(int d) { Acc other; other.total = d; acc.total += other.total; }
  add(4);
  add(5);
  return acc.total;
}
write(inner());

// A struct in a block, and one field of another struct type.
{
  struct Box { P corner; int id = 7; }
  Box bx;
  write(bx.corner.x + bx.id);
  bx.corner.x = 1.5;
  write(bx.corner.x);
}

// Null compares and assigns.
Node z = null;
write(z == null);
z = n;
write(z == null);
write(null == z);
