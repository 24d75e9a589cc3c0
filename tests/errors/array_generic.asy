// The type variable of a generic built-in is bound by the arguments: these do not agree.
int[] a = {1, 2};
string[] s = {"x"};
write(concat(a, s));
// An int[] variable does not widen to real[] (asy makes a real[]).
real[] r = {0.5};
write(concat(a, r));
// A generic built-in has no single type to be a value of.
int[][] m = {{1, 2}};
write(map(reverse, m));
// A comparison must take two elements.
bool less(int x, int y) { return x < y; }
write(sort(s, less));
