include "include_cycle_b.asy";
write("a");
