#!/usr/bin/env bash
# apibrm sweep: the local pool against MPI ranks on the same small grid (8 pendulum runs of about
# 5 s: C in {1, 10} x epsilon in {0.01, 0.1} x seeds 1-2, 6000 transitions, the final score only).
# Prints the wall time of each way and the ratios MPI / local for the same number of workers:
#   --jobs 1 against mpirun -np 2 (one worker), --jobs 2 against mpirun -np 3 (two workers).
# Every way writes the same sweep.csv (checked). Run it on an otherwise idle machine.
# Usage: bench/sweep_mpi.sh build/release/apibrm [WORKDIR]
set -eu
bin=$(readlink -f "$1")
work=${2:-$(mktemp -d)}
src=$(cd "$(dirname "$0")/.." && pwd)
cfg=$src/experiments/configs/inverted_pendulum_online.toml
grid=(--grid svr.C=1,10 --grid svr.epsilon=0.01,0.1 --seeds 1-2 --set online.steps=6000 --set evaluation.every=0 --threads 1)
export APIBRM_NO_PROGRESS=1
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none)
declare -A wall
for way in jobs1 np2 jobs2 np3; do
  rm -rf "$work/$way"
  start=$(python3 -c 'import time; print(time.time())')
  case $way in
    jobs1) "$bin" sweep "$cfg" "${grid[@]}" --jobs 1 --out "$work/$way" > /dev/null ;;
    jobs2) "$bin" sweep "$cfg" "${grid[@]}" --jobs 2 --out "$work/$way" > /dev/null ;;
    np2) "${mpi[@]}" -np 2 "$bin" sweep "$cfg" "${grid[@]}" --out "$work/$way" > /dev/null 2>&1 ;;
    np3) "${mpi[@]}" -np 3 "$bin" sweep "$cfg" "${grid[@]}" --out "$work/$way" > /dev/null 2>&1 ;;
  esac
  wall[$way]=$(python3 -c 'import sys, time; print(time.time() - float(sys.argv[1]))' "$start")
  runs=$(python3 -c 'import csv,sys; print(sum(float(r["wall_s"]) for r in csv.DictReader(open(sys.argv[1]))))' "$work/$way/sweep.csv")
  printf '%-6s wall %7.2f s   sum of the runs %7.2f s\n' "$way" "${wall[$way]}" "$runs"
  cmp -s <(cut -d, -f1-30 "$work/jobs1/sweep.csv") <(cut -d, -f1-30 "$work/$way/sweep.csv") || { echo "sweep.csv of $way differs"; exit 1; }
done
ratio() { python3 -c 'import sys; print(f"{float(sys.argv[1]) / float(sys.argv[2]):.3f}")' "$1" "$2"; }
echo "ratio mpirun -np 2 / --jobs 1: $(ratio "${wall[np2]}" "${wall[jobs1]}")"
echo "ratio mpirun -np 3 / --jobs 2: $(ratio "${wall[np3]}" "${wall[jobs2]}")"
echo "ratio --jobs 2 / --jobs 1:     $(ratio "${wall[jobs2]}" "${wall[jobs1]}")"
