// A slice of something that is not an array, and one whose bound is not an int.
int x = 3;
write(x[1:2]);
int[] a = {1};
write(a[0.5:]);
// A slice is a copy, not a place: it cannot be assigned to.
int[] b = {1, 2};
a[0:1] = b;
