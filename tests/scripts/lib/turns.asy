// An Asymptote-style library file, imported by its explicit name.
real quarter = pi/2;
quat turn(real angle, triple axis) { return rotation(angle, axis); }
