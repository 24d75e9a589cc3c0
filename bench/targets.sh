#!/usr/bin/env bash
# Issue 13's speed targets, each program beside its twins in Lua 5.4, CPython and C (gcc -O2).
# Usage: bench/targets.sh [runs [name…]]   (best of runs, default 5; builds the release dq if
# missing). Names pick rows: fib32 fib32_if fib32_local fib32_closure screw2m kepler arrays check.
# Every twin must print what the DQ script prints: the script stops at the first difference.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
shift || true
only=" $* "
# want NAME: whether NAME's row was asked for (every row when none was named).
want() { [ "$only" = "  " ] || [[ $only == *" $1 "* ]]; }
for name in "$@"; do
  case $name in
    fib32 | fib32_if | fib32_local | fib32_closure | screw2m | kepler | arrays | check) ;;
    *) echo "targets.sh: no row '$name' (see the usage at the top of bench/targets.sh)" >&2; exit 2 ;;
  esac
done
dq=${CARGO_TARGET_DIR:-target}/release/dq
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

ms() { awk -v us="$1" 'BEGIN { printf "%.1f", us / 1000 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / (b > 0 ? b : 1) }'; }
# verdict X OP LIMIT: whether X meets its target, X OP LIMIT (OP is <, <= or >=).
verdict() {
  awk -v x="$1" -v op="$2" -v lim="$3" 'BEGIN {
    ok = op == "<" ? x < lim : op == "<=" ? x <= lim : x >= lim
    printf "(target %s %s: %s)", op, lim, ok ? "met" : "not met" }'
}

# Start-up, subtracted from each language's times below: DQ on a one-line script, Lua and
# CPython on an empty program, an empty C program. Each is "WALL CPU" in µs.
read -r dq0 dq0_cpu <<< "$(best_us "$runs" "$dq" "$tmp/empty.dq")"
read -r lua0 lua0_cpu <<< "$(best_us "$runs" "$lua" -e '')"
read -r py0 py0_cpu <<< "$(best_us "$runs" "$python" -c pass)"
read -r c0 c0_cpu <<< "$(best_us "$runs" "$tmp/empty")"

# row NAME KIND LIMIT: times NAME.dq and the twins that exist; adds a line to the wall-time
# table and one to the CPU-time table. KIND names the target's ratio: lua (DQ/Lua <= LIMIT),
# c (DQ/C <= LIMIT), py (CPython/DQ >= LIMIT).
row() {
  local name=$1 kind=$2 limit=$3 d d_cpu l=0 l_cpu=0 p=0 p_cpu=0 c=0 c_cpu=0
  want "$name" || return 0
  "$dq" "bench/$name.dq" > "$tmp/$name.out"
  read -r d d_cpu <<< "$(best_us "$runs" "$dq" "bench/$name.dq")"
  if [ -f "bench/$name.lua" ]; then
    same_output "$name" "$lua" "bench/$name.lua"
    read -r l l_cpu <<< "$(best_us "$runs" "$lua" "bench/$name.lua")"
  fi
  if [ -f "bench/$name.py" ]; then
    same_output "$name" "$python" "bench/$name.py"
    read -r p p_cpu <<< "$(best_us "$runs" "$python" "bench/$name.py")"
  fi
  if [ -f "bench/$name.c" ]; then
    gcc -O2 -o "$tmp/$name" "bench/$name.c" -lm
    same_output "$name" "$tmp/$name"
    read -r c c_cpu <<< "$(best_us "$runs" "$tmp/$name")"
  fi
  table_line "$name" "$kind" "$limit" "$d $dq0 $l $lua0 $p $py0 $c $c0" >> "$tmp/wall.md"
  table_line "$name" "$kind" "$limit" "$d_cpu $dq0_cpu $l_cpu $lua0_cpu $p_cpu $py0_cpu $c_cpu $c0_cpu" >> "$tmp/cpu.md"
}
# table_line NAME KIND LIMIT "DQ DQ0 LUA LUA0 PY PY0 C C0": a Markdown table line, each cell the
# whole time / the time net of start-up (0: no such twin), then the target's ratio of net times.
table_line() {
  local name=$1 kind=$2 limit=$3 cells="" r
  local -a t
  read -r -a t <<< "$4"
  for k in 0 2 4 6; do
    if [ "${t[k]}" -gt 0 ]; then cells+=" $(ms "${t[k]}") / $(ms $((t[k] - t[k + 1]))) |"; else cells+=" — |"; fi
  done
  case $kind in
    lua) r=$(ratio $((t[0] - t[1])) $((t[2] - t[3]))); r="DQ/Lua $r $(verdict "$r" "<=" "$limit")" ;;
    c) r=$(ratio $((t[0] - t[1])) $((t[6] - t[7]))); r="DQ/C $r $(verdict "$r" "<=" "$limit")" ;;
    py) r=$(ratio $((t[4] - t[5])) $((t[0] - t[1]))); r="CPython/DQ $r $(verdict "$r" ">=" "$limit")" ;;
  esac
  echo "| $name |$cells $r |"
}

echo "best of $runs, $(uptime | sed 's/.*load/load/'); $("$lua" -v 2>&1 | cut -d' ' -f1-2), $("$python" --version), $(gcc --version | head -1)"
row fib32 lua 1
row fib32_if lua 1
# Not in the issue's list, but it asks the same speed of every way of writing a function:
row fib32_local lua 1
row fib32_closure lua 1
row screw2m c 3
row kepler py 3
row arrays py 3

# The generated program must check and run (it prints one number); then checking alone is timed.
if want check; then
  "$dq" check "$tmp/check10k.dq"
  "$dq" "$tmp/check10k.dq" >/dev/null
  read -r chk chk_cpu <<< "$(best_us "$runs" "$dq" check "$tmp/check10k.dq")"
fi
touch "$tmp/wall.md" "$tmp/cpu.md"

header="| benchmark | DQ | Lua 5.4 | CPython | C, gcc -O2 | ratio of net times |
|---|---:|---:|---:|---:|---|"
echo "Wall time in ms (the target's measure), whole process / net of that language's start-up:"
[ -s "$tmp/wall.md" ] && { echo "$header"; cat "$tmp/wall.md"; }
echo "start-up: DQ on a one-line script $(ms "$dq0") ms $(verdict "$(ms "$dq0")" "<" 5); Lua $(ms "$lua0"), CPython $(ms "$py0"), C $(ms "$c0")"
want check && echo "checking $(wc -l < "$tmp/check10k.dq") generated lines (bench/gen_check.py), dq check: $(ms "$chk") ms whole, $(ms $((chk - dq0))) ms net $(verdict "$(ms $((chk - dq0)))" "<" 100)"
echo
echo "CPU time (user + system, 1 ms resolution) in ms, whole / net; it moves less on a busy machine:"
[ -s "$tmp/cpu.md" ] && { echo "$header"; cat "$tmp/cpu.md"; }
echo "start-up: DQ $(ms "$dq0_cpu") ms; Lua $(ms "$lua0_cpu"), CPython $(ms "$py0_cpu"), C $(ms "$c0_cpu")"
want check && echo "checking: $(ms "$chk_cpu") ms whole, $(ms $((chk_cpu - dq0_cpu))) ms net"
echo "load after: $(uptime | sed 's/.*load average: //')"
