#!/usr/bin/env bash
# apibrm sweep end to end (experiments/sweep.h): the same sweep.csv (timing columns aside) with
# --jobs 1 and --jobs 2 (and under mpirun -np 3 with "mpi"), run folders byte for byte what
# `apibrm run` writes, a killed sweep re-run makes only the missing runs, a recorded sweep.csv
# resumes without the run folders, failed and timed-out runs are recorded and do not stop the
# others, selection with held-out confirmation (all at once, or in --confirm-looks batches until the
# threshold is decided), and bad input (exit 2, nothing written).
# Usage: sweep_test.sh APIBRM SOURCE_DIR WORKDIR [mpi]
set -u
bin=$1 src=$2 work=$3 mode=${4:-local}
cfg=$src/experiments/configs/chain_walk_8.toml
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export APIBRM_NO_PROGRESS=1
fail=0
check() { if eval "$2"; then echo "ok   sweep: $1"; else echo "FAIL sweep: $1"; fail=1; fi; }
# sweep.csv without its last two columns (wall_s, peak_memory_kb: timings).
untimed() { python3 -c 'import csv,sys; [print(",".join(r[:-2])) for r in csv.reader(open(sys.argv[1]))]' "$1"; }
grid=(--grid 'svr.C=1,10,100' --seeds 1-2)

if [ "$mode" = mpi ]; then
  "$bin" sweep "$cfg" "${grid[@]}" --jobs 1 --out a > a.txt 2>&1
  mpirun --oversubscribe --allow-run-as-root -np 3 "$bin" sweep "$cfg" "${grid[@]}" --out m > m.txt 2>&1; rc=$?
  check "mpirun -np 3 exits 0" '[ $rc -eq 0 ]'
  check "mpirun -np 3 ran on 2 workers" 'grep -q "3 MPI ranks (2 workers)" m.txt'
  check "mpirun -np 3 gives the sweep.csv of --jobs 1" 'cmp -s <(untimed a/sweep.csv) <(untimed m/sweep.csv)'
  mpirun --oversubscribe --allow-run-as-root -np 3 "$bin" sweep "$cfg" "${grid[@]}" --out m > m2.txt 2>&1
  check "mpirun re-run makes nothing" 'grep -q "made 0 runs now" m2.txt'
  mpirun --oversubscribe --allow-run-as-root -np 2 "$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' \
    --seeds 1-3 --skip-failed-cells --out l > l.txt 2>&1
  check "mpirun: --skip-failed-cells skips the failed cell's other seeds" 'grep -q "made 4 runs now (1 failed; 2 skipped)" l.txt'
  mpirun --oversubscribe --allow-run-as-root -np 2 "$bin" sweep "$cfg" --grid 'svr.C=-1' --out bad > bad.txt 2>&1; rc=$?
  check "mpirun: a bad value stops every rank with exit 2" '[ $rc -eq 2 ] && [ ! -e bad ]'
  exit $fail
fi

"$bin" sweep "$cfg" "${grid[@]}" --jobs 1 --out a > a.txt 2> a.err; rc=$?
check "--jobs 1 exits 0 with empty stderr" '[ $rc -eq 0 ] && [ ! -s a.err ]'
check "6 runs made" 'grep -q "screening: 6 runs, 6 finished, 0 failed" a.txt && grep -q "made 6 runs now" a.txt'
check "sweep.csv: a row per run" '[ $(( $(wc -l < a/sweep.csv) - 1 )) -eq 6 ]'
check "sweep.csv: keys, seed, status and results" 'head -1 a/sweep.csv | grep -q "^phase,svr.C,seed,status,error,folder,config_hash,.*loss.*,wall_s,peak_memory_kb$"'
check "summary.csv: a row per cell" '[ $(( $(wc -l < a/summary.csv) - 1 )) -eq 3 ] && head -1 a/summary.csv | grep -q "loss_mean,loss_low,loss_high"'
"$bin" sweep "$cfg" "${grid[@]}" --jobs 2 --out b > b.txt 2>&1
check "--jobs 2 gives the same sweep.csv and summary.csv" 'cmp -s <(untimed a/sweep.csv) <(untimed b/sweep.csv) && cmp -s <(cut -d, -f1-5 a/summary.csv) <(cut -d, -f1-5 b/summary.csv)'

"$bin" run "$cfg" --set svr.C=10 --seed 2 --out direct > /dev/null 2>&1
same=1
for f in direct/*; do
  n=$(basename "$f")
  if [ "$n" = manifest.json ]; then
    python3 - "$f" "a/screen/svr.C=10/seed-2/$n" <<'EOF' || same=0
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for m in (a, b):
    m.pop("timings", None); m.pop("peak_memory_kb", None)
sys.exit(a != b)
EOF
  else
    cmp -s "$f" "a/screen/svr.C=10/seed-2/$n" || same=0
  fi
done
check "a run folder is byte for byte apibrm run's (manifest timings aside)" '[ $same -eq 1 ] && [ $(ls direct | wc -l) -eq $(ls "a/screen/svr.C=10/seed-2" | wc -l) ]'

"$bin" sweep "$cfg" "${grid[@]}" --out fresh-status --status > status.txt 2>&1
check "--status on a new folder: every run to make, nothing written" 'grep -q "screening: 6 runs, 0 finished, 0 failed, 6 to make" status.txt && [ ! -e fresh-status ]'
cp a/sweep.csv status-before.csv
"$bin" sweep "$cfg" "${grid[@]}" --out a --status > status.txt 2>&1
check "--status on a finished sweep: all made, the tables untouched" 'grep -q "screening: 6 runs, 6 finished, 0 failed$" status.txt && cmp -s a/sweep.csv status-before.csv'
"$bin" sweep "$cfg" "${grid[@]}" --out a > again.txt 2>&1
check "the same command again makes nothing" 'grep -q "made 0 runs now" again.txt && cmp -s <(untimed a/sweep.csv) <(untimed b/sweep.csv)'
rm -rf "a/screen/svr.C=100"
"$bin" sweep "$cfg" "${grid[@]}" --out a > gone.txt 2>&1
check "a recorded ok row counts as made without its folder" 'grep -q "made 0 runs now" gone.txt'
mkdir -p fresh && cp a/sweep.csv fresh/
"$bin" sweep "$cfg" "${grid[@]}" --out fresh > fresh.txt 2>&1
check "a recorded sweep.csv resumes on a machine without the run folders" 'grep -q "made 0 runs now" fresh.txt && cmp -s <(untimed a/sweep.csv) <(untimed fresh/sweep.csv)'

# Killed with SIGKILL after its first run, the sweep re-run makes exactly the runs not made.
slow=(--grid 'svr.C=1,10,100' --seeds 1-2 --set online.steps=3000)
"$bin" sweep "$src/experiments/configs/chain_walk_8_online.toml" "${slow[@]}" --jobs 1 --out k > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do [ -n "$(ls k/screen/*/seed-*/manifest.json 2>/dev/null)" ] && break; sleep 0.05; done
kill -9 $pid; wait $pid 2>/dev/null
done_before=$(ls k/screen/*/seed-*/manifest.json 2>/dev/null | wc -l)
sleep 0.3
check "no run survives a killed sweep" '! pgrep -f "apibrm run .*chain_walk_8_online.*--out $work/k/" > /dev/null'
"$bin" sweep "$src/experiments/configs/chain_walk_8_online.toml" "${slow[@]}" --jobs 2 --out k > k.txt 2>&1
check "killed after $done_before runs, the re-run makes the other $((6 - done_before))" '[ $done_before -ge 1 ] && grep -q "made $((6 - done_before)) runs now" k.txt'
"$bin" sweep "$src/experiments/configs/chain_walk_8_online.toml" "${slow[@]}" --jobs 2 --out k2 > /dev/null 2>&1
check "and its sweep.csv is an uninterrupted sweep's" 'cmp -s <(untimed k/sweep.csv) <(untimed k2/sweep.csv)'

# A run that fails (a baseline's bad basis is found only when it runs) is recorded; the others go on.
"$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1 --out f > f.txt 2>&1; rc=$?
check "a failed run does not stop the sweep, which exits 3" '[ $rc -eq 3 ] && grep -q "screening: 2 runs, 1 finished, 1 failed" f.txt'
check "sweep.csv records its status and error" 'grep -q "^screen,bogus,1,failed,\"exit 2: apibrm: lspi.basis" f/sweep.csv && [ -s f/screen/lspi.basis=bogus/seed-1.failed.json ]'
"$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1 --out f > f2.txt 2>&1
check "a failed run is kept, not retried" 'grep -q "made 0 runs now" f2.txt'
"$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1 --out f --retry-failed > f3.txt 2>&1
check "--retry-failed makes it again" 'grep -q "made 1 runs now (1 failed)" f3.txt'
# --skip-failed-cells: a cell with a failed screening run makes no more (it cannot be selected).
lost=(--set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1-3 --skip-failed-cells --jobs 1)
"$bin" sweep "$cfg" "${lost[@]}" --out l > l.txt 2>&1; rc=$?
check "--skip-failed-cells: the failed cell's other seeds are skipped" '[ $rc -eq 3 ] && grep -q "screening: 6 runs, 3 finished, 1 failed, 2 skipped (their cell had failed)" l.txt && grep -q "made 4 runs now (1 failed; 2 skipped)" l.txt'
check "--skip-failed-cells: sweep.csv says why" '[ $(grep -c "^screen,bogus,[23],skipped,not made: seed 1 of this cell failed (--skip-failed-cells)," l/sweep.csv) -eq 2 ] && [ ! -e l/screen/lspi.basis=bogus/seed-2 ] && [ ! -e l/screen/lspi.basis=bogus/seed-2.failed.json ]'
# With two jobs a cell's second seed waits for its first: the same runs are skipped.
"$bin" sweep "$cfg" "${lost[@]}" --jobs 2 --out l-two > l-two.txt 2>&1
check "--skip-failed-cells with --jobs 2: a cell's runs one at a time, the same sweep.csv" 'grep -q "made 4 runs now (1 failed; 2 skipped)" l-two.txt && cmp -s <(untimed l/sweep.csv) <(untimed l-two/sweep.csv)'
cp l/sweep.csv l-before.csv
"$bin" sweep "$cfg" "${lost[@]}" --out l > l2.txt 2>&1
check "--skip-failed-cells: re-run makes nothing and skips them again" 'grep -q "made 0 runs now (0 failed; 2 skipped)" l2.txt && cmp -s <(untimed l-before.csv) <(untimed l/sweep.csv)'
"$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1-3 --jobs 1 --out l > l3.txt 2>&1
check "without the flag a re-run makes the skipped runs" 'grep -q "made 2 runs now (2 failed)" l3.txt && [ $(grep -c ",skipped," l/sweep.csv) -eq 0 ]'
"$bin" sweep "$cfg" "${grid[@]}" --skip-failed-cells --jobs 2 --out nofail > /dev/null 2>&1
check "--skip-failed-cells changes nothing when no run fails" 'cmp -s <(untimed a/sweep.csv) <(untimed nofail/sweep.csv)'
mkdir -p f-fresh && cp f/sweep.csv f-fresh/
"$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1 --out f-fresh > f4.txt 2>&1
check "a recorded failure is kept on a machine without the run folders" 'grep -q "made 0 runs now" f4.txt && cmp -s <(untimed f/sweep.csv) <(untimed f-fresh/sweep.csv)'
"$bin" sweep "$cfg" --set 'experiment.algorithm="lspi"' --grid 'lspi.basis=auto,bogus' --seeds 1 --out f-fresh --retry-failed > f5.txt 2>&1
check "and --retry-failed makes it there too" 'grep -q "made 1 runs now (1 failed)" f5.txt'
"$bin" sweep "$src/experiments/configs/inverted_pendulum_online.toml" --seeds 1 --timeout 1 --out t > t.txt 2>&1
check "a run past --timeout is killed and recorded" 'grep -q "^screen,1,timeout,timeout: killed after 1 s" t/sweep.csv'

# Selection on the screening seeds, confirmation on others.
"$bin" sweep "$cfg" "${grid[@]}" --select 'loss:min' --select 'max_abs_q_error:min,n_support_last<=16' --select 'loss:min,support_fraction_last<0.5' --confirm-seeds 3-4 --out a > s.txt 2>&1; rc=$?
check "selection exits 0 and reuses the screening runs" '[ $rc -eq 0 ] && grep -q "made [24] runs now" s.txt'
check "selection.csv: metric and constraint rows with the confirmation" '[ $(( $(wc -l < a/selection.csv) - 1 )) -eq 5 ] && grep -q "^\"max_abs_q_error:min,n_support_last<=16\",constraint,n_support_last<=16,svr.C=[0-9]*,3,2,16,2,16,16,16,1,,,,,,,,$" a/selection.csv'
check "a constraint no cell meets is said so" 'grep -q "support_fraction_last<0.5: no cell has every screening run finished" s.txt'
check "confirmation runs on seeds 3-4 only" '[ -n "$(ls -d a/confirm/*/seed-3 a/confirm/*/seed-4)" ] && [ -z "$(ls -d a/confirm/*/seed-1 2>/dev/null)" ]'
check "the report gives the confirmation" 'grep -q "confirmation .*(2 seeds)" s.txt'

# Sequential confirmation: batches of 5, 10, 20 seeds while the interval holds the threshold.
seq=(--grid 'svr.C=1,10' --seeds 1-2 --select 'loss:min' --confirm-seeds 3-30 --confirm-looks 5,10,20)
"$bin" sweep "$cfg" "${seq[@]}" --threshold 0.5 --out q1 > q1.txt 2>&1
check "--confirm-looks: far from the threshold, decided at look 1 on its 5 seeds" '[ "$(ls q1/confirm/*/ | grep -c "^seed-[0-9]*$")" -eq 5 ] && grep -q "^loss:min,metric,loss,svr.C=1,.*,below,1,5," q1/selection.csv && grep -q "below at look 1, 5 seeds" q1.txt'
"$bin" sweep "$cfg" "${seq[@]}" --threshold 0.02 --out q2 > q2.txt 2>&1
check "--confirm-looks: near it, the second batch is made and decides" '[ "$(ls q2/confirm/*/ | grep -c "^seed-[0-9]*$")" -eq 10 ] && grep -q ",below,2,10," q2/selection.csv'
"$bin" sweep "$cfg" "${seq[@]}" --threshold 0.02 --out q2 > q3.txt 2>&1
check "--confirm-looks: the same command again makes nothing and decides the same" 'grep -q "made 0 runs now" q3.txt && grep -q "below at look 2, 10 seeds" q3.txt'
"$bin" sweep "$cfg" "${seq[@]}" --threshold 0.2 --correction betting --metric-range 0:3 --out q4 > q4.txt 2>&1
check "--confirm-looks: undecided at the cap says what the cap could detect" 'grep -q "undecided at the cap, look 3, 20 seeds" q4.txt && grep -q ",undecided,,20,0,[0-9.e-]*,[0-9.e-]*,[0-9.e+-]*,$" q4/selection.csv'

# Two sweeps on one folder: the second is refused while the first runs.
"$bin" sweep "$src/experiments/configs/chain_walk_8_online.toml" "${slow[@]}" --jobs 1 --out busy > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do [ -e busy/.sweep.lock ] && break; sleep 0.02; done
"$bin" sweep "$src/experiments/configs/chain_walk_8_online.toml" "${slow[@]}" --jobs 1 --out busy > /dev/null 2> busy.err; rc=$?
kill -9 $pid; wait $pid 2>/dev/null
check "a second sweep on a running sweep's folder exits 2" '[ $rc -eq 2 ] && grep -q "another apibrm sweep is running" busy.err'

# Bad input: one line on stderr, exit 2, nothing written.
bad() {
  "$bin" sweep "$cfg" "$@" --out bad > /dev/null 2> bad.err; rc=$?
  [ $rc -eq 2 ] && [ "$(wc -l < bad.err)" -eq 1 ] && [ ! -e bad ]
}
check "an unknown grid key" 'bad --grid "svr.nope=1,2" && grep -q "svr.nope" bad.err'
check "a value out of range" 'bad --grid "svr.C=1,-1" && grep -q "svr.C" bad.err'
check "a wrong type" 'bad --grid "svr.C=1,\"ten\"" && grep -q "svr.C" bad.err'
check "a malformed grid" 'bad --grid "svr.C" && grep -q -- "--grid" bad.err'
check "a checkpoint setting out of range" 'bad --grid "svr.C=1" --set checkpoint.every_s=-5 && grep -q "checkpoint.every_s" bad.err'
check "confirmation seeds among the screening seeds" 'bad --grid "svr.C=1" --seeds 1-2 --select loss:min --confirm-seeds 2-3 && grep -q -- "--confirm-seeds" bad.err'
check "a selection without confirmation seeds" 'bad --grid "svr.C=1" --select loss:min && grep -q -- "--select" bad.err'
check "a malformed selection" 'bad --grid "svr.C=1" --select "loss:up" --confirm-seeds 5 && grep -q -- "--select" bad.err'
check "--confirm-looks without --threshold" 'bad --grid "svr.C=1" --select loss:min --confirm-seeds 4-13 --confirm-looks 5,10 && grep -q -- "--threshold" bad.err'
check "--threshold without --confirm-looks" 'bad --grid "svr.C=1" --select loss:min --confirm-seeds 4-13 --threshold 0.1 && grep -q -- "--confirm-looks" bad.err'
check "looks that need more seeds than --confirm-seeds" 'bad --grid "svr.C=1" --select loss:min --confirm-seeds 4-13 --confirm-looks 5,20 --threshold 0.1 && grep -q "needs 20 seeds" bad.err'
check "looks that do not increase" 'bad --grid "svr.C=1" --select loss:min --confirm-seeds 4-13 --confirm-looks 5,5 --threshold 0.1 && grep -q "increasing" bad.err'
check "a malformed --metric-range" 'bad --grid "svr.C=1" --select loss:min --confirm-seeds 4-13 --confirm-looks 5,10 --threshold 0.1 --metric-range 1 && grep -q -- "--metric-range" bad.err'
check "an unknown --correction" 'bad --grid "svr.C=1" --select loss:min --confirm-seeds 4-13 --confirm-looks 5,10 --threshold 0.1 --correction holm && grep -q -- "--correction" bad.err'
exit $fail
