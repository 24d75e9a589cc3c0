// 2-D arrays as matrices; the expected output is asy 2.85's.
real[][] a = {{2, 1}, {1, 3}};
write(determinant(a));
write(inverse(a));
write(solve(a, new real[] {1, 2}));
write(solve(a, new real[][] {{1, 0}, {2, 1}}));
write(identity(3));
write(transpose(new real[][] {{1, 2, 3}, {4, 5, 6}}));
write(determinant(new real[][] {{1, 2}, {2, 4}}));
real[][] p = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
write(determinant(p));
write(inverse(p));
