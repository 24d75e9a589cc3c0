// Declaring a name again in its scope makes a new variable, as in Asymptote (these lines
// print the same under asy 2.85).
int x = 1;
int getx() { return x; }
int x = 2;                 // a new x: getx keeps the old one
write(getx());
write(x);
real x = 2.5;              // of another type, too
write(x);
// A function declared again with the same parameter types replaces the old one from here
// on; g, checked before, keeps calling the old f.
real f(real a) { return a; }
real g(real a) { return f(a); }
real f(real a) { return 10a; }
write(f(1));
write(g(1));
// In a function body and in a loop body; the initialiser still sees the old variable.
void h() {
  int y = 1;
  int gety() { return y; }
  int y = 3;
  write(y, gety());
}
h();
for (int i = 0; i < 2; ++i) { int z = i; int z = z + 5; write(z); }
// Different parameter types still overload.
real f(int n) { return -n; }
write(f(2), f(2.0));
// Unreferenced, of the same type: the new variable starts from the old value.
int c = 1;
int c = c + 1;
int c = 10c;
write(c);
