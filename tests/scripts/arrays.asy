// Asymptote's array functions; the expected output is asy 2.85's.
int[] a = {3, 1, 2};
write(reverse(a));
int[] b = copy(a);
b[0] = 9;
write(a[0], b[0]);
int[][] m = {{1,2},{3,4}};
int[][] mc = copy(m);
mc[0][0] = 7;
write(m[0][0]);
write(concat(a, b));
write(concat(a, b, a));
real[] s = {1, 2, 2, 5};
write(search(s, 0.5), search(s, 1), search(s, 2), search(s, 3), search(s, 5), search(s, 7));
bool[] t = {false, true, true, false, true};
write(find(t), find(t, 2), find(t, 4), find(t, -1), find(t, -3));
write(array(3, 1.5));
real sq(int i) { return i*i; }
write(sequence(sq, 4));
real half(real x) { return x/2; }
write(map(half, s));
write(sort(new int[] {3,1,2}));
write(sort(new string[] {"b","a","c"}));
bool gt(int x, int y) { return x > y; }
write(sort(new int[] {3,1,2}, gt));
write(max(a), min(a), max(s), min(s));
write(max(2, 3), min(2.5, 1));
write(max(new string[] {"b","a"}));
s = new real[] {0, 1};
write(map(sin, s));
real[] r = {0.5};
int isq(int i) { return i * i; }
write(sequence(isq, 3));
write(sort(new real[] {2.5, -1, 0}));
write(search(new int[] {}, 3));
write(search(new string[] {"a", "c"}, "b"));
bool longer(string x, string y) { return length(x) < length(y); }
write(sort(new string[] {"ccc", "a", "bb", "d"}, longer));
string[][] w = array(2, new string[] {"x"});
w[0][0] = "y";
write(w[1][0]);
write(min(new string[] {"b", "a"}));
write(reverse(new int[] {}).length);
// Named arguments bind T as positional ones do.
write(map(f=half, new real[] {4}));
write(sort(less=gt, new int[] {1, 3, 2}));
real[] zs = {0};
write(map(f=sin, zs));
