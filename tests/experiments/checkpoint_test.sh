#!/usr/bin/env bash
# Kill and resume (experiments/run_checkpoint.h): a short bicycle run with a step checkpoint,
# killed with SIGKILL after its first checkpoint and continued with `apibrm run --resume`, writes
# the files of the uninterrupted run (learning_curve.csv but its wall_s column, manifest.json but
# its timings); the checkpoint is gone once the run is committed; a sweep killed in the middle of
# such a run resumes it from its checkpoint; --resume's bad uses exit 2.
# Usage: checkpoint_test.sh APIBRM SOURCE_DIR WORKDIR
set -u
bin=$1 src=$2 work=$3
cfg=$src/experiments/configs/bicycle_balance_online.toml
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export APIBRM_NO_PROGRESS=1
fail=0
check() { if eval "$2"; then echo "ok   checkpoint: $1"; else echo "FAIL checkpoint: $1"; fail=1; fi; }
short=(--set online.steps=1500 --set online.explore_end_step=1000 --set evaluation.runs=2 --set evaluation.max_steps=200
       --set output.trajectory_steps=200 --set evaluation.every=500 --set checkpoint.every_steps=300)
# Every file of $1 equals $2's, timings aside.
same_files() {
  local ok=1
  for f in "$1"/*; do
    n=$(basename "$f")
    case $n in
      learning_curve.csv) cmp -s <(cut -d, -f7 --complement "$f") <(cut -d, -f7 --complement "$2/$n") || ok=0 ;;
      manifest.json) python3 -c 'import json,sys
a,b=(json.load(open(p)) for p in sys.argv[1:])
[m.pop(k,None) for m in (a,b) for k in ("timings","peak_memory_kb")]
sys.exit(a!=b)' "$f" "$2/$n" || ok=0 ;;
      *) cmp -s "$f" "$2/$n" || ok=0 ;;
    esac
  done
  [ $ok -eq 1 ] && [ "$(ls "$1" | wc -l)" -eq "$(ls "$2" | wc -l)" ]
}

"$bin" run "$cfg" "${short[@]}" --threads 1 --out whole > whole.txt 2>&1
check "the uninterrupted run leaves no checkpoint" '[ -s whole/manifest.json ] && [ ! -e whole.checkpoint ]'

"$bin" run "$cfg" "${short[@]}" --threads 1 --out killed > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1000); do [ -e killed.checkpoint ] && break; sleep 0.01; done
kill -9 $pid; wait $pid 2>/dev/null
check "killed after its first checkpoint, before it finished" '[ -e killed.checkpoint ] && [ ! -e killed ]'
"$bin" run --resume killed --threads 2 > resumed.txt 2> resumed.err; rc=$?
check "--resume exits 0" '[ $rc -eq 0 ] && [ ! -s resumed.err ]'
check "the resumed run writes the uninterrupted run's files (timings aside)" 'same_files killed whole'
check "the checkpoint is removed once the run is committed" '[ ! -e killed.checkpoint ]'

# --resume's bad uses: one line, exit 2.
bad() { "$bin" run "$@" > /dev/null 2> bad.err; rc=$?; [ $rc -eq 2 ] && [ "$(wc -l < bad.err)" -eq 1 ]; }
check "--resume without a checkpoint" 'bad --resume nowhere && grep -q "no checkpoint" bad.err'
check "--resume of a finished run" 'bad --resume whole && grep -q "has finished" bad.err'
check "--resume with a config" 'bad "$cfg" --resume whole && grep -q -- "--resume" bad.err'
printf 'damaged' > damaged.checkpoint
check "a damaged checkpoint" 'bad --resume damaged && grep -q "damaged.checkpoint" bad.err'
check "checkpoint.every_steps out of range" 'bad "$cfg" --set checkpoint.every_steps=-1 --out neg && grep -q "checkpoint.every_steps" bad.err && [ ! -e neg ]'

# A sweep killed in the middle of a run continues that run from its checkpoint.
grid=(--grid 'svr.epsilon=0.01' --seeds 1 "${short[@]}" --jobs 1)
"$bin" sweep "$cfg" "${grid[@]}" --out swept > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1000); do [ -e "swept/screen/svr.epsilon=0.01/seed-1.checkpoint" ] && break; sleep 0.01; done
kill -9 $pid; wait $pid 2>/dev/null
sleep 0.2
"$bin" sweep "$cfg" "${grid[@]}" --out swept > swept.txt 2>&1
check "the re-run sweep resumes the killed run from its checkpoint" 'grep -q "made 1 runs now (0 failed, 1 resumed from checkpoints)" swept.txt'
check "and its run folder is the uninterrupted run's" 'same_files "swept/screen/svr.epsilon=0.01/seed-1" whole'
exit $fail
