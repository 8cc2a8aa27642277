#!/usr/bin/env bash
# Smoke version of one §5.6–5.9 config (the test suite runs every one): the full config with fewer
# transitions, a short evaluation and trajectory, and snapshots at 1 s and 5 s. Checks the files of
# README "Output files", the manifest, and that the same seed gives byte-identical CSVs with 2
# threads and with 1.
# Usage: smoke_run.sh APIBRM CONFIG WORKDIR
set -u
bin=$1 config=$2 work=$3
name=$(basename "$config" .toml)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
smoke=(--set online.steps=200 --set online.explore_end_step=100 --set online.growth_period=50
       --set evaluation.runs=2 --set evaluation.max_steps=50 --set evaluation.every=100
       --set output.trajectory_steps=100 --set 'output.snapshot_times=[1,5]')
fail=0
check() { if eval "$2"; then echo "ok   $name: $1"; else echo "FAIL $name: $1"; fail=1; fi; }
"$bin" run "$config" "${smoke[@]}" --threads 2 --out a > summary.txt 2> err.txt; rc=$?
check "exits 0" '[ $rc -eq 0 ]'
check "stderr empty" '[ ! -s err.txt ]'
check "summary has a result line" 'grep -q "^  result: score" summary.txt'
for f in learning_curve.csv manifest.json q_grid.csv v_grid.csv evaluation.csv trials.csv trajectory.csv policy_grid_1.csv; do
  check "writes $f" '[ -s a/$f ]'
done
check "final policy snapshot" '[ $(ls a/policy_grid_*.csv | wc -l) -ge 2 ]'
check "trials: one row per transition" '[ $(( $(wc -l < a/trials.csv) - 1 )) -eq 200 ]'
check "learning curve: a score at the end" 'tail -1 a/learning_curve.csv | cut -d, -f3 | grep -q "[0-9]"'
check "manifest: seed and support fraction" 'grep -q "\"seed\": 1" a/manifest.json && grep -q "support_fraction_last" a/manifest.json'
"$bin" run "$config" "${smoke[@]}" --threads 1 --out b > /dev/null 2>&1
same=1
for f in a/*.csv; do
  g="b/$(basename "$f")"
  if [ "$(basename "$f")" = learning_curve.csv ]; then  # wall_s (column 7) is a timing
    cmp -s <(cut -d, -f7 --complement "$f") <(cut -d, -f7 --complement "$g") || same=0
  else
    cmp -s "$f" "$g" || same=0
  fi
done
check "same seed, 2 threads and 1: identical CSV files (learning_curve.csv but its wall_s column)" '[ $same -eq 1 ]'
exit $fail
