// transpose needs a rectangular matrix.
real[][] m = {{1, 2}, {3}};
write(transpose(m));
