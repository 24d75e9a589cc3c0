// `include` checks a file's text where it stands: each time, in this scope.
int count = 0;
include "lib/config.asy";   // declares `unit` and includes lib/step.asy (relative to lib/)
write(unit);
include "lib/step";         // no extension: lib/step.asy, as Asymptote
write(count);
