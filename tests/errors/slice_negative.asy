// A slice may not start below 0 (Asymptote: "invalid negative index in slice").
int[] a = {0, 1, 2};
write(a[1:]);
write(a[-1:2]);
