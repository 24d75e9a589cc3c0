#!/usr/bin/env bash
# Times DQ against Asymptote drawing the same helicoid figure to PNG, whole process.
# Usage: bench/asy/run.sh [runs]   (Asymptote for the comparison only: apt-get install asymptote)
# Environment: DQ=path/to/dq (default target/release/dq), ASY_RENDER=n (default 0).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
runs=${1:-3}
render=${ASY_RENDER:-0}
if ! command -v asy >/dev/null 2>&1; then
  echo "bench/asy: skipped, asy is not installed (apt-get install asymptote, for the comparison only)"
  exit 0
fi
dq=${DQ:-target/release/dq}
[ -x "$dq" ] || cargo build --release --bin dq
dq=$(cd "$(dirname "$dq")" && pwd)/$(basename "$dq")

# Outputs (PNGs, asy's temporaries) go to a scratch directory, not the repository.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
dq_cmd=("$dq" "$root/examples/helicoid.dq" -o "$tmp/helicoid_dq.png")
asy_cmd=(asy -f png -render="$render" -noV -o helicoid_asy "$root/bench/asy/helicoid.asy")

source "$root/bench/best.sh"

# The correctness check: both print the final L, P1 and P2; compare the numbers as doubles.
"${dq_cmd[@]}" >dq.out
"${asy_cmd[@]}" >asy.out 2>asy.err || { cat asy.err >&2; exit 1; }
nums() { grep -oE -- '-?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?' "$1"; }
check=$(paste <(nums dq.out) <(nums asy.out) | awk '
  { n++; d = $1 - $2; if (d < 0) d = -d; if (d > max) max = d; if ($1 + 0 != $2 + 0) ne++ }
  END { if (n == 0) print "no numbers"; else if (ne == 0) print "all " n " numbers equal";
        else printf "%d of %d numbers differ, max |diff| %g\n", ne, n, max }')
[ "$(nums dq.out | wc -l)" -eq "$(nums asy.out | wc -l)" ] || check="different output shapes"

d=$(best "$runs" "${dq_cmd[@]}")
a=$(best "$runs" "${asy_cmd[@]}")
printf '%-28s %10s %10s %8s\n' benchmark DQ Asymptote ratio
printf '%-28s %8s ms %8s ms %7.1fx\n' "helicoid figure to PNG" "$d" "$a" "$(echo "$a / ($d + 0.001)" | bc -l)"
echo "(whole-process wall times, best of $runs; $(asy --version 2>&1 | head -1 | cut -d' ' -f1-3), -render=$render)"
echo "final L, P1, P2: $check"
sed 's/^/  dq:  /' dq.out
sed 's/^/  asy: /' asy.out
