#!/usr/bin/env python3
"""The fault-injection suite (docs/REFERENCE.md, "Durability"), after SQLite's discipline: every
file operation of a short run, of a checkpointed run and of a sweep's table writes is made to fail
(APIBRM_TEST_FAIL_IO=any:K) and, separately, the process is killed just before it
(APIBRM_TEST_CRASH_IO=K), for every K. After each, the target holds either its old state or the
complete new one, the exit code is the documented one (0, 2, or killed), and a resume or re-run
gives the uninterrupted run's files. Then: damaged checkpoints (single-byte flips and truncations
through the command line; every flip in memory is tests/experiments/run_checkpoint_test.cc), a
sweep that keeps a damaged checkpoint aside and restarts its run, and SIGKILL at random moments of
a checkpointed run followed by --resume.

Usage: fault_test.py --bin APIBRM --src SOURCE_DIR --work DIR [--stride N] [--kills N]
"""
import argparse
import csv
import io
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

FAILS = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + "fault: " + name + ("" if ok or not detail else ": " + detail), flush=True)
    if not ok:
        FAILS.append(name)


def run(binary, args, env=None, cwd=None):
    e = dict(os.environ, APIBRM_NO_PROGRESS="1")
    e.update(env or {})
    p = subprocess.run([binary] + args, env=e, cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stderr


def untimed(path):
    """A file's content without what changes between identical runs (the timing fields)."""
    name = os.path.basename(path)
    text = open(path, encoding="utf-8").read()
    if name.endswith(".json"):
        j = json.loads(text)
        for k in ("timings", "peak_memory_kb"):
            j.pop(k, None)
        return json.dumps(j, sort_keys=True)
    if name.endswith(".csv"):
        rows = list(csv.reader(io.StringIO(text)))
        if rows and "wall_s" in rows[0]:
            drop = {i for i, h in enumerate(rows[0]) if h in ("wall_s", "peak_memory_kb")}
            rows = [[c for i, c in enumerate(r) if i not in drop] for r in rows]
        return rows
    return text


def state(folder):
    """{relative path: untimed content} of a folder, or None when it does not exist."""
    if not os.path.isdir(folder):
        return None
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, folder)] = untimed(p)
    return out


def operations(binary, args, cwd):
    rc, err = run(binary, args, {"APIBRM_TEST_COUNT_IO": "1"}, cwd)
    assert rc == 0, err
    return int(err.strip().splitlines()[-1].split(":")[-1])


def hidden_left(parent, name):
    return [e for e in os.listdir(parent) if e.startswith("." + name + ".")]


def replace_case(a, work):
    """apibrm run --overwrite over an existing run folder: old or complete new, whatever fails."""
    base = os.path.join(work, "replace")
    os.makedirs(base)
    run(a.bin, ["run", "--seed", "2", "--out", os.path.join(base, "old")])
    run(a.bin, ["run", "--seed", "1", "--out", os.path.join(base, "new")])
    old, new = state(os.path.join(base, "old")), state(os.path.join(base, "new"))
    target = os.path.join(base, "good")
    args = ["run", "--seed", "1", "--out", target, "--overwrite"]
    n = operations(a.bin, ["run", "--seed", "1", "--out", os.path.join(base, "count")], base)
    bad = []
    for k in range(1, n + 2, a.stride):
        for mode, env in (("fail", {"APIBRM_TEST_FAIL_IO": f"any:{k}"}), ("crash", {"APIBRM_TEST_CRASH_IO": str(k)})):
            shutil.rmtree(target, ignore_errors=True)
            shutil.copytree(os.path.join(base, "old"), target)
            rc, err = run(a.bin, args, env)
            now = state(target)
            documented = rc in (0, 2) if mode == "fail" else rc in (0, -signal.SIGKILL)
            # Exit 2 leaves the old folder, but when the rename was made and the folder's sync failed: then the
            # new one is in place and the error says so.
            unsynced = rc == 2 and "in place, but not synced" in err
            if not documented or now not in (old, new) or (rc == 0 and now != new) or (rc == 2 and now != (new if unsynced else old)):
                bad.append(f"{mode} at {k}: exit {rc}, target {'old' if now == old else 'new' if now == new else 'neither'}: {err.strip()}")
    check(f"run --overwrite: each of its {n} file operations failed or killed leaves the old folder or the complete new one",
          not bad, "; ".join(bad[:3]))
    rc, err = run(a.bin, args)
    check("and the next run removes what the killed ones left (hidden temporaries of dead processes)",
          rc == 0 and not hidden_left(base, "good") and state(target) == new, str(hidden_left(base, "good")))


def online_args(a, out):
    return ["run", os.path.join(a.src, "experiments", "configs", "chain_walk_8_online.toml"), "--set", "checkpoint.every_steps=250",
            "--out", out]


def finish(a, out):
    """Resume from OUT.checkpoint when there is one, else run again: the run's files."""
    if os.path.exists(os.path.join(out, "manifest.json")):
        return 0, ""
    if os.path.exists(out + ".checkpoint"):
        return run(a.bin, ["run", "--resume", out])
    return run(a.bin, online_args(a, out))


def checkpoint_case(a, work):
    """A checkpointed online run: a failed checkpoint write is retried, a kill at any operation resumes."""
    base = os.path.join(work, "checkpoint")
    os.makedirs(base)
    ref = os.path.join(base, "reference")
    run(a.bin, online_args(a, ref))
    whole = state(ref)
    n = operations(a.bin, online_args(a, os.path.join(base, "count")), base)
    bad = []
    for k in range(1, n + 2, a.stride):
        for mode, env in (("fail", {"APIBRM_TEST_FAIL_IO": f"any:{k}"}), ("crash", {"APIBRM_TEST_CRASH_IO": str(k)})):
            out = os.path.join(base, f"{mode}-{k}")
            rc, err = run(a.bin, online_args(a, out), env)
            documented = rc in (0, 2) if mode == "fail" else rc in (0, -signal.SIGKILL)
            now = state(out)
            if not documented or (now is not None and now != whole) or (rc == 0 and now != whole):
                bad.append(f"{mode} at {k}: exit {rc}, folder {'absent' if now is None else 'wrong'}: {err.strip()}")
                continue
            if mode == "fail" and rc == 0 and "checkpoint at step" not in err and "checkpoint" in err:
                bad.append(f"fail at {k}: unexplained stderr {err.strip()}")
            rc2, err2 = finish(a, out)
            if rc2 != 0 or state(out) != whole:
                bad.append(f"{mode} at {k}, then resumed: exit {rc2}: {err2.strip()}")
            shutil.rmtree(out, ignore_errors=True)
            for f in (out + ".checkpoint",):
                if os.path.exists(f):
                    os.remove(f)
    check(f"checkpointed run: each of its {n} file operations failed (the run goes on) or killed (it resumes) ends in the "
          "uninterrupted run's files", not bad, "; ".join(bad[:3]))
    # A failed periodic checkpoint write is reported and the run finishes.
    out = os.path.join(base, "full-disk")
    rc, err = run(a.bin, online_args(a, out), {"APIBRM_TEST_FAIL_IO": "write:1"})
    check("a failed checkpoint write is reported, retried at the next, and the run finishes",
          rc == 0 and "checkpoint at step 250 not written" in err and state(out) == whole, err.strip())


def sweep_args(out):
    # One run: the sweep's own writes (sweep.json, the tables before and after it) are what is faulted.
    return ["sweep", "--seeds", "1", "--jobs", "1", "--out", out]


def sweep_tables(out):
    return {f: untimed(os.path.join(out, f)) for f in ("sweep.csv", "summary.csv") if os.path.exists(os.path.join(out, f))}


def well_formed(path):
    if not os.path.exists(path):
        return True
    rows = list(csv.reader(open(path, encoding="utf-8")))
    return len(rows) >= 1 and all(len(r) == len(rows[0]) for r in rows)


def sweep_case(a, work):
    """The sweep's own writes (sweep.json, sweep.csv, summary.csv, failure records) under every fault."""
    base = os.path.join(work, "sweep")
    os.makedirs(base)
    ref = os.path.join(base, "reference")
    run(a.bin, sweep_args(ref))
    whole = sweep_tables(ref)
    n = operations(a.bin, sweep_args(os.path.join(base, "count")), base)
    bad = []
    for k in range(1, n + 2, a.stride):
        for mode, env in (("fail", {"APIBRM_TEST_FAIL_IO": f"any:{k}"}), ("crash", {"APIBRM_TEST_CRASH_IO": str(k)})):
            out = os.path.join(base, f"{mode}-{k}")
            rc, err = run(a.bin, sweep_args(out), env)
            documented = rc in (0, 2) if mode == "fail" else rc in (0, -signal.SIGKILL)
            formed = all(well_formed(os.path.join(out, f)) for f in ("sweep.csv", "summary.csv"))
            if mode == "crash":
                time.sleep(0.05)  # the killed sweep's runs die with it (PR_SET_PDEATHSIG)
            rc2, err2 = run(a.bin, sweep_args(out))
            if not documented or not formed or rc2 != 0 or sweep_tables(out) != whole:
                bad.append(f"{mode} at {k}: exit {rc} ({err.strip()}), tables {'whole' if formed else 'cut'}, re-run exit {rc2} {err2.strip()}")
            shutil.rmtree(out, ignore_errors=True)
    check(f"sweep: each of its {n} file operations failed or killed leaves whole tables, and the re-run completes them",
          not bad, "; ".join(bad[:3]))


def flip(path, at, mask=0x01):
    b = bytearray(open(path, "rb").read())
    b[at] ^= mask
    open(path, "wb").write(bytes(b))


def first_checkpoint(a, args, out):
    """The first K at which a crash leaves OUT.checkpoint: the run killed just after its first checkpoint."""
    for k in range(1, 200):
        run(a.bin, args, {"APIBRM_TEST_CRASH_IO": str(k)})
        if os.path.exists(out + ".checkpoint"):
            return k - 1
    raise AssertionError("no checkpoint was written")


def damaged_case(a, work):
    """A damaged checkpoint: refused with exit 2 naming it; a sweep keeps it aside and restarts the run."""
    base = os.path.join(work, "damaged")
    os.makedirs(base)
    cut = os.path.join(base, "cut")
    # Killed just after its first checkpoint was renamed into place and its folder synced.
    n_first = first_checkpoint(a, online_args(a, cut), cut)
    good = open(cut + ".checkpoint", "rb").read()
    size = len(good)
    bad = []
    for at in sorted({0, 5, 24, 25, 30, size // 3, size // 2, size - 5, size - 1}):
        flip(cut + ".checkpoint", at)
        rc, err = run(a.bin, ["run", "--resume", cut])
        if rc != 2 or "cut.checkpoint" not in err or len(err.strip().splitlines()) != 1 or os.path.exists(cut):
            bad.append(f"flip at {at}: exit {rc}: {err.strip()}")
        open(cut + ".checkpoint", "wb").write(good)
    for length in (0, 10, 30, size // 2, size - 1):
        open(cut + ".checkpoint", "wb").write(good[:length])
        rc, err = run(a.bin, ["run", "--resume", cut])
        if rc != 2 or "cut.checkpoint" not in err:
            bad.append(f"cut at {length}: exit {rc}: {err.strip()}")
    check("run --resume on a flipped or cut checkpoint: exit 2 naming it, nothing written", not bad, "; ".join(bad[:3]))
    # The sweep: the run of seed-1 was killed after a checkpoint that is then damaged.
    ref = os.path.join(base, "sweep-reference")
    sweep = ["sweep", os.path.join(a.src, "experiments", "configs", "chain_walk_8_online.toml"), "--set", "checkpoint.every_steps=250",
             "--seeds", "1", "--jobs", "1"]
    run(a.bin, sweep + ["--out", ref])
    out = os.path.join(base, "sweep")
    folder = os.path.join(out, "screen", "base", "seed-1")
    os.makedirs(os.path.dirname(folder))
    run(a.bin, online_args(a, folder)[:-2] + ["--seed", "1", "--out", folder], {"APIBRM_TEST_CRASH_IO": str(n_first + 1)})
    flip(folder + ".checkpoint", size // 2)
    rc, err = run(a.bin, sweep + ["--out", out])
    check("a sweep keeps a damaged checkpoint aside and restarts its run from the beginning",
          rc == 0 and "damaged checkpoint" in err and "starts again from the beginning" in err and
          os.path.exists(folder + ".checkpoint.damaged") and sweep_tables(out) == sweep_tables(ref) and
          state(folder) == state(os.path.join(ref, "screen", "base", "seed-1")), err.strip())


def kill_case(a, work):
    """SIGKILL at random moments of a checkpointed pendulum run, then --resume: the uninterrupted run's files."""
    base = os.path.join(work, "kill")
    os.makedirs(base)
    cfg = os.path.join(a.src, "experiments", "configs", "inverted_pendulum_online.toml")
    short = ["--set", "online.steps=1000", "--set", "evaluation.runs=2", "--set", "evaluation.max_steps=200", "--set",
             "output.trajectory_steps=200", "--set", "checkpoint.every_steps=200", "--threads", "1"]
    ref = os.path.join(base, "reference")
    t0 = time.time()
    run(a.bin, ["run", cfg] + short + ["--out", ref])
    wall = time.time() - t0
    whole = state(ref)
    rng = random.Random(41)
    bad = []
    for i in range(a.kills):
        out = os.path.join(base, f"k{i}")
        e = dict(os.environ, APIBRM_NO_PROGRESS="1")
        p = subprocess.Popen([a.bin, "run", cfg] + short + ["--out", out], env=e, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.0, wall))
        p.kill()
        p.wait()
        rc, err = (0, "") if os.path.exists(os.path.join(out, "manifest.json")) else \
            run(a.bin, ["run", "--resume", out]) if os.path.exists(out + ".checkpoint") else run(a.bin, ["run", cfg] + short + ["--out", out])
        if rc != 0 or state(out) != whole:
            bad.append(f"kill {i}: exit {rc}: {err.strip()}")
    check(f"{a.kills} SIGKILLs at random moments, each resumed: the uninterrupted run's files", not bad, "; ".join(bad[:3]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--stride", type=int, default=1, help="every this many K (1: every operation)")
    ap.add_argument("--kills", type=int, default=5, help="random SIGKILLs of the pendulum run")
    ap.add_argument("--only", default="", help="comma list of cases: replace, checkpoint, sweep, damaged, kill")
    a = ap.parse_args()
    a.bin, a.src = os.path.abspath(a.bin), os.path.abspath(a.src)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    cases = {"replace": replace_case, "checkpoint": checkpoint_case, "sweep": sweep_case, "damaged": damaged_case, "kill": kill_case}
    for name, case in cases.items():
        if not a.only or name in a.only.split(","):
            case(a, os.path.abspath(a.work))
    sys.exit(1 if FAILS else 0)


if __name__ == "__main__":
    main()
