// After `(real)` a sign subtracts, as in Asymptote: this is `real - 1`.
write((real) -1);
