// In a .asy script write prints -0 as asy does, but a zero made by digits rounding is 0.
write(-1e-17, digits=2);
write(-0.0);
digits(3);
write((-1e-9, 2));
