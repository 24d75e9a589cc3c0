real[][] a = {{1, 2}};
write(solve(a, new real[] {1}));
