// An operator DQ does not let a script define: `--` (a path join) is DQ's own.
guide operator --(pair a, pair b) {
  return a .. b;
}

draw((0, 0) -- (1, 1));
