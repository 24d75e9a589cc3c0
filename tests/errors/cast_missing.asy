// DQ never narrows, not even in a cast: there is no cast from real to int.
real x = 2.7;
write((int) x);
write((pen)(1, 2));
