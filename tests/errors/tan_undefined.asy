// Tan at an odd multiple of 90 degrees has no value.
write(Tan(45));
write(Tan(270));
