// aSin outside [-1, 1].
write(aSin(1.5));
