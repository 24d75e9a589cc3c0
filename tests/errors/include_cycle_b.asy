include "include_cycle_a.asy";
write("b");
