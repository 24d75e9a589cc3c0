// Slices a[i:j], a[i:], a[:j], a[:]: copies, the bounds cut to the array; the expected output is asy 2.85's.
int[] a = {0, 1, 2, 3, 4};
write(a[1:3]);
write(a[3:]);
write(a[:2]);
write(a[:]);
write(a[2:9]);
write(a[7:9].length);
write(a[2:2].length);
int[] b = a[0:2];
b[0] = 9;
write(a[0]);
real[][] m = {{1, 2}, {3, 4}, {5, 6}};
write(m[1:][0][1]);
bool c = true;
write(a[c ? 1 : 2 : 4]);
string[] s = {"x", "y", "z"};
write(s[1:][1]);
