#!/usr/bin/env bash
# Times DQ against CPython (and the native Rust loop) on the benchmark programs.
# Usage: bench/run.sh [runs]   (builds what it needs: cargo build --release --bin dq --example screw_native)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
dq=target/release/dq
native=target/release/examples/screw_native
[ -x "$dq" ] && [ -x "$native" ] || cargo build --release --bin dq --example screw_native
# The interpreter itself, not a version manager's shell shim in front of it (pyenv's costs
# more than the benchmark).
python=$(python3 -c 'import sys; print(sys.executable)')

source bench/best.sh

empty=$(mktemp --suffix=.dq)
trap 'rm -f "$empty"' EXIT
echo 'int x = 0;' > "$empty"
dq0=$(best "$runs" "$dq" "$empty")
py0=$(best "$runs" "$python" -c pass)

echo "$("$python" --version), $(uptime | sed 's/.*load/load/')"
printf '%-8s %12s %12s %8s   %12s %12s %8s\n' "" "DQ" "CPython" ratio "DQ net" "CPython net" ratio
for b in fib screw; do
  d=$(best "$runs" "$dq" "bench/$b.dq")
  p=$(best "$runs" "$python" "bench/$b.py")
  dn=$((d - dq0)); pn=$((p - py0))
  printf '%-8s %9s ms %9s ms %7.1fx   %9s ms %9s ms %7.1fx\n' "$b" "$d" "$p" \
    "$(echo "$p / ($d + 0.001)" | bc -l)" "$dn" "$pn" "$(echo "$pn / ($dn + 0.001)" | bc -l)"
done
echo "(whole-process wall times, best of $runs; 'net' subtracts each interpreter's start-up:"
echo " DQ on a one-line script ${dq0} ms, CPython's 'python3 -c pass' ${py0} ms)"
# The native loop prints its own timing (of the loop alone) on stderr.
for _ in $(seq "$runs"); do "$native" 2>&1 >/dev/null; done | sort -t: -k2 -n | head -1 |
  sed 's/^/screw loop in native Rust, best: /'
