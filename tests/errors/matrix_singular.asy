// A singular matrix has no inverse: a runtime error at the call, as in Asymptote.
real[][] a = {{1, 2}, {2, 4}};
write(determinant(a));
write(inverse(a));
