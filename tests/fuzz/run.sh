#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz/ (README "Fuzzing"), each for SECONDS, two at a time.
# Usage: tests/fuzz/run.sh [SECONDS] [TARGET ...]     (default 600 s and every target)
# Needs the fuzz preset's build: cmake --preset fuzz && cmake --build --preset fuzz
# Each target starts from its committed corpus, tests/fuzz/corpus/TARGET/ (read only); what it finds
# goes to build/fuzz/work/TARGET/ and a crashing input to build/fuzz/artifacts/TARGET/. The last
# lines print, per target, the executions, the seconds and whether it ended clean.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$root/build/fuzz/fuzz
seconds=${1:-600}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(config libsvm mixing_csv transitions_csv model linear_model fqi_model)
for t in "${targets[@]}"; do
  [ -x "$bin/${t}_fuzz" ] || { echo "run.sh: $bin/${t}_fuzz: not built (cmake --preset fuzz && cmake --build --preset fuzz)" >&2; exit 2; }
done
one() {
  local t=$1 work=$root/build/fuzz/work/$1 art=$root/build/fuzz/artifacts/$1/
  mkdir -p "$work" "$art"
  ASAN_OPTIONS=detect_leaks=1 "$bin/${t}_fuzz" "$work" "$root/tests/fuzz/corpus/$t" -max_total_time="$seconds" \
    -rss_limit_mb=4096 -timeout=30 -max_len=8192 -artifact_prefix="$art" -print_final_stats=1 \
    > "$root/build/fuzz/$t.log" 2>&1
  local rc=$? runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$root/build/fuzz/$t.log" | grep -o '[0-9]*$')
  printf '%-16s %12s runs  %5s s  %s\n' "$t" "${runs:-?}" "$seconds" "$([ $rc -eq 0 ] && echo clean || echo "FAILED (rc $rc, see build/fuzz/$t.log)")"
}
export -f one
export root bin seconds
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'one {}' | tee "$root/build/fuzz/summary.txt"
! grep -q FAILED "$root/build/fuzz/summary.txt"
