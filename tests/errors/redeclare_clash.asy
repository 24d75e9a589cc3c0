// What declaring again does not allow: a function beside a variable of the same name in one
// scope (Asymptote allows it), and two parameters of one name.
int k = 1;
int k() { return 7; }
real area(real w, real w) { return w * w; }
