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
# best_us N CMD…: the same in microseconds (for the start-up and the checker, a few ms each).
best_us() {
  local runs=$1 best=""
  shift
  for _ in $(seq "$runs"); do
    local t0 t1 us
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s%N)
    us=$(( (t1 - t0) / 1000 ))
    if [ -z "$best" ] || [ "$us" -lt "$best" ]; then best=$us; fi
  done
  echo "$best"
}
