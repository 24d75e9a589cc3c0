#!/usr/bin/env bash
# Issue 13's speed targets, each program beside its twins in Lua 5.4, CPython and C (gcc -O2).
# Usage: bench/targets.sh [runs]   (best of runs, default 5; builds target/release/dq if missing)
# Every twin must print what the DQ script prints: the script stops at the first difference.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
dq=target/release/dq
[ -x "$dq" ] || cargo build --release --bin dq
if ! command -v lua5.4 >/dev/null; then
  echo "lua5.4 is missing: installing Debian's package (apt-get install -y lua5.4)" >&2
  apt-get install -y lua5.4 >/dev/null
fi
lua=$(command -v lua5.4)
# The interpreter itself, not a version manager's shim in front of it (see README.md).
python=$(python3 -c 'import sys; print(sys.executable)')
source bench/best.sh

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'int main(void) { return 0; }\n' > "$tmp/empty.c" && gcc -O2 -o "$tmp/empty" "$tmp/empty.c"
echo 'int x = 0;' > "$tmp/empty.dq"
"$python" bench/gen_check.py 10000 > "$tmp/check10k.dq"

# same_output NAME CMD…: fails unless CMD prints what the DQ script NAME.dq printed.
same_output() {
  local name=$1 got
  shift
  got=$("$@")
  if [ "$got" != "$(cat "$tmp/$name.out")" ]; then
    echo "$name: '$*' printed '$got', DQ printed '$(cat "$tmp/$name.out")'" >&2
    exit 1
  fi
}

# Start-up, subtracted from each language's times below: DQ on a one-line script, Lua and
# CPython on an empty program, an empty C program.
dq0=$(best_us "$runs" "$dq" "$tmp/empty.dq")
lua0=$(best_us "$runs" "$lua" -e '')
py0=$(best_us "$runs" "$python" -c pass)
c0=$(best_us "$runs" "$tmp/empty")

ms() { awk -v us="$1" 'BEGIN { printf "%.1f", us / 1000 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / (b > 0 ? b : 1) }'; }
# verdict X OP LIMIT: whether X meets its target, X OP LIMIT (OP is <, <= or >=).
verdict() {
  awk -v x="$1" -v op="$2" -v lim="$3" 'BEGIN {
    ok = op == "<" ? x < lim : op == "<=" ? x <= lim : x >= lim
    printf "(target %s %s: %s)", op, lim, ok ? "met" : "not met" }'
}
# row NAME KIND LIMIT: times NAME.dq and the twins that exist, prints whole and net ms. KIND
# names the target's ratio: lua (DQ/Lua <= LIMIT), c (DQ/C <= LIMIT), py (CPython/DQ >= LIMIT).
row() {
  local name=$1 kind=$2 limit=$3 d l="" p="" c="" cells="" r
  "$dq" "bench/$name.dq" > "$tmp/$name.out"
  d=$(best_us "$runs" "$dq" "bench/$name.dq")
  if [ -f "bench/$name.lua" ]; then same_output "$name" "$lua" "bench/$name.lua"; l=$(best_us "$runs" "$lua" "bench/$name.lua"); fi
  if [ -f "bench/$name.py" ]; then same_output "$name" "$python" "bench/$name.py"; p=$(best_us "$runs" "$python" "bench/$name.py"); fi
  if [ -f "bench/$name.c" ]; then
    gcc -O2 -o "$tmp/$name" "bench/$name.c" -lm
    same_output "$name" "$tmp/$name"; c=$(best_us "$runs" "$tmp/$name")
  fi
  for pair in "$d:$dq0" "$l:$lua0" "$p:$py0" "$c:$c0"; do
    local t=${pair%%:*} t0=${pair##*:}
    if [ -n "$t" ]; then cells+=" $(ms "$t") / $(ms $((t - t0))) |"; else cells+=" — |"; fi
  done
  case $kind in
    lua) r=$(ratio $((d - dq0)) $((l - lua0))); r="DQ/Lua $r $(verdict "$r" "<=" "$limit")" ;;
    c) r=$(ratio $((d - dq0)) $((c - c0))); r="DQ/C $r $(verdict "$r" "<=" "$limit")" ;;
    py) r=$(ratio $((p - py0)) $((d - dq0))); r="CPython/DQ $r $(verdict "$r" ">=" "$limit")" ;;
  esac
  echo "| $name |$cells $r |"
}

echo "best of $runs, $(uptime | sed 's/.*load/load/'); $("$lua" -v 2>&1 | cut -d' ' -f1-2), $("$python" --version), $(gcc --version | head -1)"
echo "times in ms, whole process / net of that language's start-up (a Markdown table):"
echo "| benchmark | DQ | Lua 5.4 | CPython | C, gcc -O2 | ratio of net times |"
echo "|---|---:|---:|---:|---:|---|"
row fib32 lua 1
row fib32_if lua 1
# Not in the issue's list, but it asks the same speed of every way of writing a function:
row fib32_local lua 1
row fib32_closure lua 1
row screw2m c 3
row kepler py 3
row arrays py 3

# The generated program must check and run (it prints one number); then checking alone is timed.
"$dq" check "$tmp/check10k.dq"
"$dq" "$tmp/check10k.dq" >/dev/null
chk=$(best_us "$runs" "$dq" check "$tmp/check10k.dq")
echo "start-up: DQ on a one-line script $(ms "$dq0") ms $(verdict "$(ms "$dq0")" "<" 5); Lua $(ms "$lua0"), CPython $(ms "$py0"), C $(ms "$c0")"
echo "checking $(wc -l < "$tmp/check10k.dq") generated lines (bench/gen_check.py), dq check: $(ms "$chk") ms whole, $(ms $((chk - dq0))) ms net $(verdict "$(ms $((chk - dq0)))" "<" 100)"
echo "load after: $(uptime | sed 's/.*load average: //')"
