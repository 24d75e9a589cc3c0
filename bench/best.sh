# Sourced by the benchmark scripts. best N CMD…: the best-of-N wall time of CMD, in ms.
best() {
  local runs=$1 best=""
  shift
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
# best_us N CMD…: the best-of-N wall time of CMD and, apart, its best CPU time (user + system,
# from bash's `times`, to 1 ms), both in microseconds: "WALL CPU". On a shared machine the CPU
# time moves less than the wall time, which includes waiting for a core.
best_us() {
  local runs=$1 wall="" cpu="" before after
  shift
  before=$(mktemp) after=$(mktemp)
  for _ in $(seq "$runs"); do
    local t0 t1 us
    t0=$(date +%s%N)
    # `times` here, in this shell: it counts the children this shell has waited for, and
    # nothing but CMD ends between the two.
    times > "$before"
    "$@" >/dev/null 2>&1
    times > "$after"
    t1=$(date +%s%N)
    us=$(( (t1 - t0) / 1000 ))
    if [ -z "$wall" ] || [ "$us" -lt "$wall" ]; then wall=$us; fi
    us=$(( $(children_cpu_us "$after") - $(children_cpu_us "$before") ))
    if [ -z "$cpu" ] || [ "$us" -lt "$cpu" ]; then cpu=$us; fi
  done
  rm -f "$before" "$after"
  echo "$wall $cpu"
}
# children_cpu_us FILE: the children's user + system time in the output of `times` in FILE, in
# microseconds.
children_cpu_us() {
  local line
  line=$(tail -1 "$1")
  [[ $line =~ ^([0-9]+)m([0-9]+)\.([0-9]{3})s\ ([0-9]+)m([0-9]+)\.([0-9]{3})s$ ]] || {
    echo "children_cpu_us: cannot read '$line'" >&2
    return 1
  }
  local r=("${BASH_REMATCH[@]}")
  echo $(( ((10#${r[1]} + 10#${r[4]}) * 60 + 10#${r[2]} + 10#${r[5]}) * 1000000 + (10#${r[3]} + 10#${r[6]}) * 1000 ))
}
