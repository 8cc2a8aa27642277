#!/usr/bin/python3
"""experiments/scripts/coverage_study.py, small: two cells (the residual case at n = 100 and 200,
3 replications) run and are recorded; run again it makes nothing; a cell's rows are those of the
same case in one `check coverage` run over both n; --merge writes them as one coverage.csv and
names a missing cell; a folder of another --reps is refused with exit 2; a SKIPPED cell is not among
the cells and is named with its reason; a CHUNKED cell run in chunks of 2 replications gives the
rows of one run, and after a lost chunk only that chunk runs again.

usage: coverage_study_test.py --bin build/release/apibrm --work DIR
"""
import argparse
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "experiments", "scripts", "coverage_study.py")


def study(a, *extra, reps=3, check=True):
    return subprocess.run([sys.executable, SCRIPT, "--bin", a.bin, "--results", os.path.join(a.work, "results"), "--seed", "5",
                           "--estimator", "residual", "--n", "100,200", "--reps", str(reps), *extra],
                          capture_output=True, text=True, check=check)


def check_chunks(a, coverage_study, whole):
    cell = ("residual", "chain walk Q1", 100)
    coverage_study.CHUNKED[cell] = 2
    results = os.path.join(a.work, "chunked")
    run = argparse.Namespace(bin=a.bin, results=results, seed=5, reps=3, commit="test")
    assert coverage_study.run_chunked(run, cell, 0)
    with open(coverage_study.cell_path(results, cell)) as f, open(os.path.join(whole, "coverage.csv")) as g:
        rows = g.read().splitlines()
        assert f.read().splitlines() == [rows[0]] + [r for r in rows[1:] if ",100," in r], "the chunks differ from one run"
    chunks = coverage_study.chunks_table(results)
    assert sorted(k[3] for k in chunks) == [0, 2] and [chunks[cell + (2,)][0]] == [1], chunks
    os.remove(coverage_study.chunk_path(results, cell, 2))
    os.remove(coverage_study.cell_path(results, cell))
    before = os.path.getmtime(coverage_study.chunk_path(results, cell, 0))
    assert coverage_study.run_chunked(run, cell, 0)
    assert os.path.getmtime(coverage_study.chunk_path(results, cell, 0)) == before, "a kept chunk ran again"
    assert os.path.exists(coverage_study.cell_path(results, cell))
    os.remove(coverage_study.chunk_path(results, cell, 2))
    assert not coverage_study.run_chunked(run, cell, 1.0), "a passed deadline started a chunk"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    out = study(a).stdout
    assert out.count(" ...") == 2 and "every cell is done" in out, out
    assert study(a).stdout.count(" ...") == 0, "a recorded cell ran again"
    status = study(a, "--status").stdout.splitlines()
    assert len(status) == 2 and all("done in" in s for s in status), status
    merged = os.path.join(a.work, "merged.csv")
    study(a, "--merge", merged)
    whole = os.path.join(a.work, "whole")
    subprocess.run([a.bin, "check", "coverage", "--estimator", "residual", "--n", "100,200", "--reps", "3", "--seed", "5",
                    "--out", whole], capture_output=True, check=True)
    with open(merged) as f, open(os.path.join(whole, "coverage.csv")) as g:
        assert f.read() == g.read(), "the cells differ from one run of the same case"
    os.remove(os.path.join(a.work, "results", "residual", "chain_walk_Q1_n200.csv"))
    r = study(a, "--merge", merged)
    assert "missing: residual 'chain walk Q1' n = 200" in r.stderr and "1 of 2 cells" in r.stdout, r.stderr + r.stdout
    sys.path.insert(0, os.path.dirname(SCRIPT))
    import coverage_study
    skip = argparse.Namespace(bin=a.bin, estimator="capacity", case="", n="10000,100000", last="circle (x; a) periodic")
    (cell, why), = coverage_study.skipped_of(skip, coverage_study.cases(skip))
    assert cell == ("capacity", "circle (x; a) periodic b = 2", 100000) and "truncation bound" in why, (cell, why)
    cells = coverage_study.cells_of(skip)
    assert cell not in cells and ("capacity", "circle (x; a) periodic b = 2", 10000) in cells, cells
    check_chunks(a, coverage_study, whole)
    r = study(a, reps=4, check=False)
    assert r.returncode == 2 and "'reps': 4" in r.stderr and "a study of {'seed': 5, 'reps': 3" in r.stderr, r.stderr
    print("coverage_study_test.py: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
