// A script with Asymptote's extension runs like a .dq file; it imports a .asy file by name.
import "lib/turns.asy";
write(approx_equal(rotate(turn(quarter, Z), X), Y));
write(quarter);
