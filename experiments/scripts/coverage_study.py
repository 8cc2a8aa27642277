#!/usr/bin/python3
"""README's coverage study (`apibrm check coverage` at n = 10^3, 10^4, 10^5, 200 replications), run as
cells that a later session or machine continues.

A cell is one (estimator, case, n): one `check coverage --case` run, whose coverage.csv rows are
those of the whole study's run (each case draws its replications from its own streams, seeded by the
case's index, n and the replication). A finished cell is copied atomically to
RESULTS/<estimator>/<case>_n<N>.csv with its seconds and the repository's commit in RESULTS/cells.csv; a cell already there is not
run again, so the study continues from what was committed. The cheap cells run first (n ascending,
the list's order within an n, the cases named by --last after all others). The cells of REDUCED
run fewer replications, a cost stated where the table is shown; the cells of SKIPPED are not run,
for the reason given with each, which --status prints. The cells of CHUNKED run as chunks of a few
replications (`check coverage --first-replication R0 --reps K --replications`), each chunk's
replications.csv kept in RESULTS/chunks/ with its seconds in RESULTS/chunks.csv, so that a cell
longer than a sitting continues from its last chunk; when every chunk is there, `check coverage
--merge-replications` gives the cell's rows, those of one run over all its replications.

  --hours H      start no cell after H hours (a running one finishes); 0: no limit
  --status       print each cell (done with its seconds, or missing) and exit
  --merge FILE   write the done cells as one coverage.csv (the study's order) and exit, for
                 coverage_table.py; it names the missing cells on stderr

usage: coverage_study.py [--bin build/release/apibrm] [--results docs/results/coverage/study_seed4]
                         [--seed 4] [--n 1000,10000,100000] [--reps 200] [--estimator all]
                         [--case NAME] [--last PATTERN] [--hours 0] [--status | --merge FILE]
"""
import argparse
import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

from study_common import write_atomic

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CELLS = "cells.csv"
STUDY = "study.json"
# Cells whose --reps replications cost more than a session, run with fewer: (estimator, text in the
# case's name, from this n, replications). Measured on 2 cores: a Fourier b = 2 replication at
# n = 10^5 takes 161 s on one thread and 1.5 GB (the factor stops at its 2000 pivots), a circle (x; a)
# one at 10^4 about 90 s; 200 of each would be 4-5 hours per case and n. 50 replications give a
# coverage of 0.95 a Wilson interval of about +-0.06. The replications kept are the first 50 of the
# 200 (each replication's stream is its own).
REDUCED = [("capacity", "circle (x; a) periodic", 10000, 50), ("capacity", "", 100000, 50)]
# Cells not run, and why: (estimator, case, n, reason). Their coverage is known before they run.
SKIPPED = [("capacity", "circle (x; a) periodic b = 2", 100000,
            "the factor's 2000 pivots leave the j^-2 tail of the periodic b = 2 kernel out, and the interval is widened by the "
            "truncation bound: at n = 10^4 its mean width is 0.080 against 0.00056 for b = 3 (2 replications, seed 4), so it "
            "holds alpha by construction, at 10^5 more so; 50 replications would take about 2.5 hours")]
# Cells run in chunks of this many replications (the cores, so that a chunk keeps both busy): a
# replication of the circle's b = 3 case at n = 10^5 takes several minutes, the cell hours (one
# run of it stopped unfinished after 85 minutes on 2 cores, 2026-12-25).
CHUNKED = {("capacity", "circle (x; a) periodic b = 3", 100000): 2}
CHUNKS = "chunks.csv"


def parse():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "apibrm"))
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results", "coverage", "study_seed4"))
    ap.add_argument("--seed", type=int, default=4)
    ap.add_argument("--n", default="1000,10000,100000")
    ap.add_argument("--reps", type=int, default=200)
    ap.add_argument("--estimator", default="all")
    ap.add_argument("--case", default="")
    ap.add_argument("--last", default="circle (x; a) periodic", help="cases containing this text run after all others")
    ap.add_argument("--hours", type=float, default=0.0)
    ap.add_argument("--status", action="store_true")
    ap.add_argument("--merge", metavar="FILE")
    return ap.parse_args()


def fail(message):
    print(f"coverage_study.py: {message}", file=sys.stderr)
    sys.exit(2)


def cases(a):
    """(estimator, case, min n, max n) from `check coverage --list`."""
    out = subprocess.run([a.bin, "check", "coverage", "--list", "--estimator", a.estimator], capture_output=True, text=True)
    if out.returncode != 0:
        fail(f"{a.bin} check coverage --list: {out.stderr.strip()}")
    rows = [line.split("\t") for line in out.stdout.splitlines() if line]
    return [(e, c, int(lo), int(hi)) for e, c, lo, hi in rows if not a.case or c == a.case]


def cells_of(a):
    """The study's cells in the order they run: n ascending, the --last cases after all others."""
    sizes = sorted(int(s) for s in a.n.split(","))
    listed = cases(a)
    if not listed:
        fail(f"--case {a.case}: no case of {a.estimator} has that name")
    skipped = {cell for cell, why in skipped_of(a, listed)}
    cells = [(e, c, n) for n in sizes for e, c, lo, hi in listed if lo <= n <= hi and (e, c, n) not in skipped]
    return [x for x in cells if a.last not in x[1]] + [x for x in cells if a.last in x[1]]


def skipped_of(a, listed):
    """The cells of SKIPPED that this study (its estimators, cases and sizes) would have run, with why."""
    sizes = {int(s) for s in a.n.split(",")}
    names = {(e, c) for e, c, lo, hi in listed}
    return [((e, c, n), why) for e, c, n, why in SKIPPED if (e, c) in names and n in sizes]


def reps_of(a, cell):
    estimator, case, n = cell
    for e, text, lo, reps in REDUCED:
        if estimator == e and text in case and n >= lo:
            return min(reps, a.reps)
    return a.reps


def cell_path(results, cell):
    estimator, case, n = cell
    slug = re.sub(r"[^A-Za-z0-9.=-]+", "_", case).strip("_")
    return os.path.join(results, estimator, f"{slug}_n{n}.csv")


def check_study(a):
    """The folder's study.json (seed, reps) written once; a folder of another seed or reps is refused."""
    os.makedirs(a.results, exist_ok=True)
    path = os.path.join(a.results, STUDY)
    mine = {"seed": a.seed, "reps": a.reps, "reduced": [list(r) for r in REDUCED if r[3] < a.reps],
            "skipped": [[e, c, n] for e, c, n, why in SKIPPED]}
    if os.path.exists(path):
        with open(path) as f:
            theirs = json.load(f)
        if theirs != mine:
            fail(f"{a.results}: a study of {theirs}, not {mine} (choose another --results)")
        return
    write_atomic(path, json.dumps(mine) + "\n")


def cells_table(results):
    """cells.csv: (estimator, case, n) -> (seconds, the commit of the build that ran it, when known)."""
    path = os.path.join(results, CELLS)
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        return {(r["estimator"], r["case"], int(r["n"])): (float(r["seconds"]), r.get("commit") or "") for r in csv.DictReader(f)}


def record_cell(results, cell, seconds, commit):
    table = cells_table(results)
    table[cell] = (seconds, commit)
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["estimator", "case", "n", "seconds", "commit"])
    for (e, c, n), (secs, sha) in sorted(table.items()):
        w.writerow([e, c, n, f"{secs:.1f}", sha])
    write_atomic(os.path.join(results, CELLS), out.getvalue())


def head_commit():
    """The repository's commit, with -dirty for local changes outside docs/results (where the study
    itself writes): the build --bin is assumed to be of it."""
    sha = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=10", "HEAD"], capture_output=True, text=True)
    if sha.returncode != 0:
        return ""
    clean = subprocess.run(["git", "-C", ROOT, "diff", "--quiet", "HEAD", "--", ".", ":(exclude)docs/results"]).returncode == 0
    return sha.stdout.strip() + ("" if clean else "-dirty")


def chunk_path(results, cell, first):
    return os.path.join(results, "chunks", os.path.basename(cell_path(results, cell))[:-4], f"first-{first:04d}.replications.csv")


def chunks_table(results):
    """{(estimator, case, n, first): (reps, seconds, commit)} of the chunks done."""
    path = os.path.join(results, CHUNKS)
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        return {(r["estimator"], r["case"], int(r["n"]), int(r["first"])): (int(r["reps"]), float(r["seconds"]), r["commit"])
                for r in csv.DictReader(f)}


def record_chunk(results, cell, first, reps, seconds, commit):
    table = chunks_table(results)
    table[cell + (first,)] = (reps, seconds, commit)
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["estimator", "case", "n", "first", "reps", "seconds", "commit"])
    for key, (k, secs, sha) in sorted(table.items()):
        w.writerow(list(key) + [k, f"{secs:.1f}", sha])
    write_atomic(os.path.join(results, CHUNKS), out.getvalue())


def chunk_starts(a, cell):
    size = CHUNKED[cell]
    return [(r0, min(size, reps_of(a, cell) - r0)) for r0 in range(0, reps_of(a, cell), size)]


def run_chunked(a, cell, deadline):
    """The chunks of a CHUNKED cell not yet done, until the deadline; then, with all of them, the
    cell's rows merged from them. False when the deadline stopped it."""
    estimator, case, n = cell
    for r0, k in chunk_starts(a, cell):
        if os.path.exists(chunk_path(a.results, cell, r0)):
            continue
        if deadline and time.monotonic() > deadline:
            return False
        work = tempfile.mkdtemp(prefix="coverage_chunk_")
        try:
            cmd = [a.bin, "check", "coverage", "--estimator", estimator, "--case", case, "--n", str(n), "--reps", str(k),
                   "--first-replication", str(r0), "--replications", "--seed", str(a.seed), "--out", os.path.join(work, "out")]
            start = time.monotonic()
            done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                fail(f"{estimator} '{case}' n = {n}, replications {r0}-{r0 + k - 1}: {done.stderr.strip()}")
            with open(os.path.join(work, "out", "replications.csv")) as f:
                write_atomic(chunk_path(a.results, cell, r0), f.read())
            record_chunk(a.results, cell, r0, k, time.monotonic() - start, a.commit)
            print(f"coverage_study.py: {estimator} '{case}' n = {n}: replications {r0}-{r0 + k - 1} done", flush=True)
        finally:
            shutil.rmtree(work, ignore_errors=True)
    merge_chunks(a, cell)
    return True


def merge_chunks(a, cell):
    files = [chunk_path(a.results, cell, r0) for r0, _ in chunk_starts(a, cell)]
    work = tempfile.mkdtemp(prefix="coverage_merge_")
    try:
        done = subprocess.run([a.bin, "check", "coverage", "--merge-replications", ",".join(files), "--out", os.path.join(work, "out")],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            fail(f"merging the chunks of {cell}: {done.stderr.strip()}")
        with open(os.path.join(work, "out", "coverage.csv")) as f:
            write_atomic(cell_path(a.results, cell), f.read())
    finally:
        shutil.rmtree(work, ignore_errors=True)
    seconds = sum(v[1] for key, v in chunks_table(a.results).items() if key[:3] == cell)
    record_cell(a.results, cell, seconds, a.commit)


def run_cell(a, cell):
    estimator, case, n = cell
    work = tempfile.mkdtemp(prefix="coverage_cell_")
    try:
        cmd = [a.bin, "check", "coverage", "--estimator", estimator, "--case", case, "--n", str(n), "--reps", str(reps_of(a, cell)),
               "--seed", str(a.seed), "--out", os.path.join(work, "out")]
        start = time.monotonic()
        done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            fail(f"{estimator} '{case}' n = {n}: {done.stderr.strip()}")
        with open(os.path.join(work, "out", "coverage.csv")) as f:
            write_atomic(cell_path(a.results, cell), f.read())
        record_cell(a.results, cell, time.monotonic() - start, a.commit)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def merge(a, cells, target):
    header, rows, missing = None, [], []
    for cell in cells:
        path = cell_path(a.results, cell)
        if not os.path.exists(path):
            missing.append(cell)
            continue
        with open(path) as f:
            lines = f.read().splitlines()
        header = header or lines[0]
        rows += lines[1:]
    if header is None:
        fail(f"{a.results}: no cell is done")
    write_atomic(os.path.abspath(target), "\n".join([header] + rows) + "\n")
    for e, c, n in missing:
        print(f"coverage_study.py: missing: {e} '{c}' n = {n}", file=sys.stderr)
    print(f"coverage_study.py: wrote {target} ({len(cells) - len(missing)} of {len(cells)} cells)")


def main():
    a = parse()
    cells = cells_of(a)
    if a.merge:
        return merge(a, cells, a.merge)
    seconds = {cell: v[0] for cell, v in cells_table(a.results).items()}
    if a.status:
        for cell in cells:
            state = f"done in {seconds[cell]:.0f} s" if cell in seconds and os.path.exists(cell_path(a.results, cell)) else "missing"
            if state == "missing" and cell in CHUNKED:
                have = [k for r0, k in chunk_starts(a, cell) if os.path.exists(chunk_path(a.results, cell, r0))]
                state += f" ({sum(have)} of {reps_of(a, cell)} replications done in chunks of {CHUNKED[cell]})"
            print(f"{cell[0]}\t{cell[1]}\t{cell[2]}\t{state}")
        for (e, c, n), why in skipped_of(a, cases(a)):
            print(f"{e}\t{c}\t{n}\tskipped: {why}")
        return 0
    check_study(a)
    a.commit = head_commit()
    start = time.monotonic()
    for cell in cells:
        if os.path.exists(cell_path(a.results, cell)):
            continue
        if a.hours > 0 and time.monotonic() - start > 3600 * a.hours:
            print(f"coverage_study.py: --hours {a.hours} reached; the rest is left for the next run")
            return 0
        print(f"coverage_study.py: {cell[0]} '{cell[1]}' n = {cell[2]} ...", flush=True)
        if cell in CHUNKED:
            if not run_chunked(a, cell, start + 3600 * a.hours if a.hours > 0 else 0):
                print(f"coverage_study.py: --hours {a.hours} reached between chunks; the rest is left for the next run")
                return 0
            continue
        run_cell(a, cell)
    print("coverage_study.py: every cell is done")
    return 0


if __name__ == "__main__":
    sys.exit(main())
