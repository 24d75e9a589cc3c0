#!/usr/bin/env bash
# Times DQ against CPython (and the native Rust loop) on the benchmark programs.
# Usage: bench/run.sh [runs]   (needs a release build: cargo build --release --examples)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
dq=target/release/dq
native=target/release/examples/screw_native
[ -x "$dq" ] && [ -x "$native" ] || cargo build --release --bin dq --example screw_native

# Best-of-N wall time of a command, in milliseconds.
best() {
  local best=""
  for _ in $(seq "$runs"); do
    local t0 t1 ms
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s%N)
    ms=$(( (t1 - t0) / 1000000 ))
    if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
  done
  echo "$best"
}

printf '%-28s %10s %10s %8s\n' benchmark DQ CPython ratio
for b in fib screw; do
  d=$(best "$dq" "bench/$b.dq")
  p=$(best python3 "bench/$b.py")
  printf '%-28s %8s ms %8s ms %7.1fx\n' "$b" "$d" "$p" "$(echo "$p / ($d + 0.001)" | bc -l)"
done
# The native loop prints its own timing (of the loop alone) on stderr.
"$native" 2>&1 >/dev/null | sed 's/^/screw loop, /'
echo "(whole-process wall times, best of $runs; the native line times the loop alone)"
