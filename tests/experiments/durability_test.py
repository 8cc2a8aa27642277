#!/usr/bin/env python3
"""The run-folder, checkpoint and input faults found by trying apibrm as a new user and as an
adversary would, one check each, named after its reproduction (docs/REFERENCE.md, "Durability"):
each gives the documented behaviour, where 76960ba lost data, accepted bad input or exited with
the wrong code.

Usage: durability_test.py --bin APIBRM --src SOURCE_DIR --work DIR
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time

FAILS = []
A = None


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + "durability: " + name + ("" if ok or not detail else ": " + detail), flush=True)
    if not ok:
        FAILS.append(name)


def apibrm(*args, env=None, stdout=subprocess.PIPE, cwd=None):
    e = dict(os.environ, APIBRM_NO_PROGRESS="1")
    e.update(env or {})
    p = subprocess.run([A.bin, *map(str, args)], env=e, stdout=stdout, stderr=subprocess.PIPE, text=True, cwd=cwd)
    return p.returncode, (p.stdout or ""), p.stderr


def one_line_exit2(rc, err):
    return rc == 2 and len(err.strip().splitlines()) == 1


def listing(folder):
    return sorted(os.listdir(folder)) if os.path.isdir(folder) else None


def config(name):
    return os.path.join(A.src, "experiments", "configs", name + ".toml")


# A short checkpointed pendulum run (a checkpoint every 200 of its 1500 steps).
SHORT = ["--set", "online.steps=1500", "--set", "evaluation.runs=2", "--set", "evaluation.max_steps=200", "--set",
         "output.trajectory_steps=200", "--set", "checkpoint.every_steps=200", "--threads", "1"]


def killed_after_first_checkpoint(out):
    """Runs SHORT into OUT, killed (SIGKILL) just after its first checkpoint is in place; the exit code."""
    for k in range(1, 200):
        rc, _, _ = apibrm("run", config("inverted_pendulum_online"), *SHORT, "--out", out, env={"APIBRM_TEST_CRASH_IO": str(k)})
        if os.path.exists(out + ".checkpoint"):
            return rc
    raise AssertionError("no checkpoint was written")


def trailing_slash_overwrite():
    apibrm("run", "--out", "good")
    before = listing("good")
    rc, out, err = apibrm("run", "--seed", "2", "--out", "good/", "--overwrite")
    seed = json.load(open("good/manifest.json"))["config"]["experiment"]["seed"]
    check("trailing_slash_overwrite: run --out good/ --overwrite replaces good with the new run",
          rc == 0 and listing("good") == before and seed == 2 and not [e for e in os.listdir(".") if e.startswith(".good")], err)


def trailing_slash_exists():
    rc, out, err = apibrm("run", "--out", "good/")
    check("trailing_slash_exists: run --out good/ on an existing good is refused before the run, nothing changed",
          one_line_exit2(rc, err) and "already exists" in err and "wall time" not in out, err)
    rc, out, err = apibrm("run", "--out", "fresh/")
    check("trailing_slash_new: run --out fresh/ writes fresh", rc == 0 and os.path.exists("fresh/manifest.json"), err)


def resume_trailing_slash():
    rc = killed_after_first_checkpoint("pend")
    rc2, _, err2 = apibrm("run", "--resume", "pend/")
    check("resume_trailing_slash: run --resume pend/ continues the run in pend",
          rc == -signal.SIGKILL and rc2 == 0 and os.path.exists("pend/manifest.json") and not os.path.exists("pend.checkpoint"),
          f"{rc} / {rc2} {err2}")


def overwrite_atomic():
    # The kill between removing the old folder and renaming the new one in: a crash at every operation
    # is fault_test.py's replace case; here, the exchange itself: old or new, never neither.
    apibrm("run", "--seed", "2", "--out", "atom")
    n = None
    for k in range(1, 60):
        rc, _, _ = apibrm("run", "--out", "atom", "--overwrite", env={"APIBRM_TEST_CRASH_IO": str(k)})
        if not os.path.exists("atom/manifest.json"):
            n = k
            break
        if rc == 0:
            break
    check("overwrite_atomic: --overwrite killed at any operation leaves atom (old or new), never neither", n is None, f"at operation {n}")


def damaged_checkpoint_body():
    killed_after_first_checkpoint("dmg")
    b = bytearray(open("dmg.checkpoint", "rb").read())
    b[len(b) // 2] ^= 0x10
    open("dmg.checkpoint", "wb").write(bytes(b))
    rc, _, err = apibrm("run", "--resume", "dmg")
    check("damaged_checkpoint_body: a flipped byte in the body is exit 2 naming the file (checksum), nothing written",
          one_line_exit2(rc, err) and "dmg.checkpoint: damaged checkpoint (checksum mismatch)" in err and not os.path.exists("dmg"), err)


def stdout_full_disk():
    rc, _, err = apibrm("simulate", "chain_walk", "--state", "1", "--actions", ",".join(["1"] * 2000), stdout=open("/dev/full", "w"))
    check("stdout_full_disk: simulate > a full disk exits 2 saying the output is incomplete",
          rc == 2 and "standard output: write failed" in err, f"{rc} {err}")
    rc, _, err = apibrm("config", config("chain_walk_8"), stdout=open("/dev/full", "w"))
    check("config_dev_full: config CFG > /dev/full exits 2", rc == 2 and "standard output" in err, f"{rc} {err}")


def unwritable_out_first():
    # APIBRM_TEST_NAN_AT_STEP=1 would stop the run at its first step (exit 1): exit 2 shows the folder came first.
    for out, why in (("/proc/apibrm-nowhere/run", "a place that cannot be made"), ("/sys/apibrm-run", "a read-only place")):
        rc, _, err = apibrm("run", config("chain_walk_8_online"), "--out", out, env={"APIBRM_TEST_NAN_AT_STEP": "1"})
        check(f"unwritable_out: --out {out} ({why}) is refused before any computation", one_line_exit2(rc, err) and out.split("/")[1] in err, err)
    rc, _, err = apibrm("run", "--out", "ro/run", env={"APIBRM_TEST_NAN_AT_STEP": "1", "APIBRM_TEST_FAIL_IO": "mkdir:1"})
    check("unwritable_out: a folder that fails to be created is refused before any computation", one_line_exit2(rc, err) and "mkdir" in err, err)


def long_folder_name():
    name = "n" * 250
    rc, _, err = apibrm("run", "--out", name)
    check("long_folder_name: a legal 250-byte folder name is written (its temporary name fits NAME_MAX)",
          rc == 0 and os.path.exists(os.path.join(name, "manifest.json")), err)
    rc, _, err = apibrm("run", config("chain_walk_8_online"), "--set", "checkpoint.every_steps=100", "--out", "c" * 250,
                        env={"APIBRM_TEST_NAN_AT_STEP": "1"})
    check("long_folder_name: with checkpoints, a name whose NAME.checkpoint would not fit is refused first",
          one_line_exit2(rc, err) and "NAME_MAX" in err, err)
    rc, _, err = apibrm("run", "--out", "x" * 256)
    check("long_folder_name: a 256-byte name is refused naming NAME_MAX", one_line_exit2(rc, err) and "NAME_MAX" in err, err)


def sweep_out_bad():
    open("afile", "w").write("x")
    rc, _, err = apibrm("sweep", "--seeds", "1", "--out", "afile")
    check("sweep_out_file: sweep --out that is a file is exit 2", one_line_exit2(rc, err) and "afile" in err, err)
    rc, _, err = apibrm("sweep", "--seeds", "1", "--out", "/sys/apibrm-sweep")
    check("sweep_out_readonly: sweep --out on a read-only place is exit 2", one_line_exit2(rc, err), err)


def evaluate_folder():
    rc, _, err = apibrm("evaluate", "good")
    check("evaluate_dir: evaluate on a folder is exit 2 naming it", one_line_exit2(rc, err) and "good: a folder, not a file" in err, err)


def path_over_path_max():
    rc, _, err = apibrm("run", "--out", "a/" * 2100)
    check("path_over_path_max: an --out over PATH_MAX is exit 2", one_line_exit2(rc, err) and "PATH_MAX" in err, err)
    rc, _, err = apibrm("run", "/" + "b" * 5000 + ".toml")
    check("path_over_path_max: a CONFIG path over PATH_MAX is exit 2", one_line_exit2(rc, err), err)


def evaluation_runs_1e9():
    rc, _, err = apibrm("run", config("inverted_pendulum_online"), "--set", "evaluation.runs=1000000000", "--out", "e9")
    check("evaluation_runs_1e9: refused by its limit (exit 2), not bad_alloc", one_line_exit2(rc, err) and "evaluation.runs" in err, err)


def grid_counts_1e9():
    for key in ("evaluation.grid", "output.slice"):
        rc, _, err = apibrm("run", config("inverted_pendulum_online"), "--set", f"{key}_low=[0,0]", "--set", f"{key}_high=[1,1]",
                            "--set", f"{key}_counts=[1e9,1e9]", "--out", "g9")
        check(f"{key.split('.')[1]}_counts_1e9: [1e9, 1e9] is refused by the grid limit", one_line_exit2(rc, err) and f"{key}_counts" in err, err)


def grid_counts_alone():
    rc, _, err = apibrm("run", config("inverted_pendulum_online"), "--set", "evaluation.grid_counts=[3,3]", "--out", "gc")
    check("grid_counts_without_low: evaluation.grid_counts without grid_low is refused, not ignored",
          one_line_exit2(rc, err) and "evaluation.grid_counts: given without evaluation.grid_low" in err, err)


def seeds_strict():
    bad = []
    for s in ("1x", "1.9", "1e3", "-1", "1-2x", "2-1"):
        rc, _, err = apibrm("sweep", "--seeds", s, "--out", "seeds")
        if not one_line_exit2(rc, err) or os.path.exists("seeds"):
            bad.append(s)
        rc, _, err = apibrm("compare", "--seeds", s, "--out", "seeds")
        if not one_line_exit2(rc, err):
            bad.append("compare " + s)
    check("seeds_strict: --seeds 1x, 1.9, 1e3, -1, 1-2x, 2-1 are refused", not bad, str(bad))


def grid_dedupe():
    rc, _, err = apibrm("sweep", "--grid", "svr.C=1,1.0,1e0", "--seeds", "1", "--out", "dup")
    check("grid_dedupe: --grid svr.C=1,1.0,1e0 is refused (one value three times)",
          one_line_exit2(rc, err) and "same config" in err and not os.path.exists("dup"), err)


def config_directory():
    os.makedirs("cfgdir", exist_ok=True)
    for cmd in (("run", "cfgdir"), ("config", "cfgdir"), ("sweep", "cfgdir", "--out", "sw-cfgdir")):
        rc, _, err = apibrm(*cmd)
        check(f"config_directory: {cmd[0]} with a folder as CONFIG is exit 2", one_line_exit2(rc, err) and "cfgdir: a folder" in err, err)


def resume_not_a_run():
    os.makedirs("mine", exist_ok=True)
    open("mine/notes.txt", "w").write("mine")
    rc, _, err = apibrm("run", "--resume", "mine")
    check("resume_u: --resume on a folder that is not a run's is refused and the folder kept",
          one_line_exit2(rc, err) and os.path.exists("mine/notes.txt"), err)
    # Even with a valid checkpoint beside it, a folder that is not an output folder is never replaced.
    killed_after_first_checkpoint("mine2")
    os.makedirs("mine2", exist_ok=True)
    open("mine2/notes.txt", "w").write("mine")
    rc, _, err = apibrm("run", "--resume", "mine2")
    check("resume_u: with a checkpoint beside it, the folder that is not an output folder is kept",
          one_line_exit2(rc, err) and os.path.exists("mine2/notes.txt") and "not an apibrm output folder" in err, err)
    rc, _, err = apibrm("run", "--out", "mine", "--overwrite")
    check("overwrite_not_a_run: --overwrite never replaces a folder without manifest.json",
          one_line_exit2(rc, err) and listing("mine") == ["notes.txt"], err)


def name_escape():
    rc, _, err = apibrm("run", "--set", 'experiment.name="../../escape"')
    check("name_escape: experiment.name=\"../../escape\" is refused", one_line_exit2(rc, err) and "experiment.name" in err, err)
    rc, _, err = apibrm("sweep", "--set", 'experiment.name="a/b"', "--seeds", "1")
    check("name_escape: in a sweep too", one_line_exit2(rc, err) and "experiment.name" in err, err)


def sweep_csv_exact():
    args = ["sweep", config("chain_walk_8_online"), "--grid", "svr.C=1,10", "--seeds", "1-2", "--jobs", "2"]
    apibrm(*args, "--out", "sw-a")
    os.makedirs("sw-b", exist_ok=True)
    shutil.copy("sw-a/sweep.csv", "sw-b/sweep.csv")
    rc, out, err = apibrm(*args, "--out", "sw-b")
    check("sweep_csv_roundtrip: a sweep resumed from sweep.csv alone makes nothing and writes the same summary.csv",
          rc == 0 and "made 0 runs now" in out and open("sw-a/summary.csv").read() == open("sw-b/summary.csv").read(), err)


def stale_checkpoint_temps():
    open(".stale.checkpoint.tmp-999999999", "w").write("x" * 1000)
    os.makedirs(".stale.tmp-999999998")
    rc, _, err = apibrm("run", config("chain_walk_8_online"), "--set", "checkpoint.every_steps=100", "--out", "stale")
    check("stale_checkpoint_temps: a run removes its folder's and checkpoint's temporaries left by dead processes",
          rc == 0 and not [e for e in os.listdir(".") if e.startswith(".stale.")], err)


def sigterm_final_checkpoint():
    short = ["--set", "online.steps=3000", "--set", "evaluation.runs=2", "--set", "evaluation.max_steps=200", "--set",
             "output.trajectory_steps=200", "--set", "checkpoint.every_steps=100000", "--threads", "1"]
    apibrm("run", config("inverted_pendulum_online"), *short, "--out", "term-ref")
    for sig in (signal.SIGTERM, signal.SIGINT):
        out = "term-" + sig.name
        p = subprocess.Popen([A.bin, "run", config("inverted_pendulum_online"), *short, "--out", out], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True, env=dict(os.environ, APIBRM_NO_PROGRESS="1"))
        for _ in range(500):  # until its first policy periods have run (the evaluation grid is built by then)
            time.sleep(0.01)
            if os.path.exists("." + out + ".tmp-" + str(p.pid)):
                break
        time.sleep(0.3)
        p.send_signal(sig)
        err = p.communicate()[1]
        rc2, _, err2 = apibrm("run", "--resume", out)
        same = all(open(os.path.join(out, f)).read() == open(os.path.join("term-ref", f)).read()
                   for f in os.listdir("term-ref") if f not in ("manifest.json", "learning_curve.csv"))
        check(f"sigterm_final_checkpoint: {sig.name} writes a final checkpoint (no checkpoint was due), exits {128 + sig}; "
              "--resume ends in the uninterrupted run's files",
              p.returncode == 128 + sig and "after writing its final checkpoint" in err and rc2 == 0 and same, f"{p.returncode} {err} {err2}")


def failed_checkpoint_write():
    rc, _, err = apibrm("run", config("chain_walk_8_online"), "--set", "checkpoint.every_steps=250", "--out", "ckfail",
                        env={"APIBRM_TEST_FAIL_IO": "fsync:3"})
    check("failed_checkpoint_write: one failed checkpoint write is reported and the run finishes",
          rc == 0 and "not written" in err and os.path.exists("ckfail/manifest.json"), err)


def fsync_checked():
    rc, _, err = apibrm("run", "--out", "fs", env={"APIBRM_TEST_FAIL_IO": "fsync:2"})
    check("fsync_checked: a failed fsync of a result file is exit 2 and nothing is written",
          one_line_exit2(rc, err) and "fsync failed" in err and not os.path.exists("fs"), err)
    rc, _, err = apibrm("run", "--out", "cl", env={"APIBRM_TEST_FAIL_IO": "close:2"})
    check("close_checked: a failed close likewise", one_line_exit2(rc, err) and "close failed" in err and not os.path.exists("cl"), err)


def sweep_failed_exit():
    rc, _, err = apibrm("sweep", "--set", 'experiment.algorithm="lspi"', "--grid", "lspi.basis=auto,bogus", "--seeds", "1", "--out", "sf")
    check("sweep_failed_exit: a sweep with a failed run exits 3 and says so", rc == 3 and "1 run failed" in err, f"{rc} {err}")
    rc, _, err = apibrm("sweep", "--grid", "svr.C=1,10", "--seeds", "1", "--out", "sok")
    check("sweep_failed_exit: a sweep whose runs all finished exits 0", rc == 0, err)


def main():
    global A
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", required=True)
    ap.add_argument("--work", required=True)
    A = ap.parse_args()
    A.bin, A.src = os.path.abspath(A.bin), os.path.abspath(A.src)
    shutil.rmtree(A.work, ignore_errors=True)
    os.makedirs(A.work)
    os.chdir(A.work)
    for case in (trailing_slash_overwrite, trailing_slash_exists, resume_trailing_slash, overwrite_atomic, damaged_checkpoint_body,
                 stdout_full_disk, unwritable_out_first, long_folder_name, sweep_out_bad, evaluate_folder, path_over_path_max,
                 evaluation_runs_1e9, grid_counts_1e9, grid_counts_alone, seeds_strict, grid_dedupe, config_directory,
                 resume_not_a_run, name_escape, sweep_csv_exact, stale_checkpoint_temps, sigterm_final_checkpoint,
                 failed_checkpoint_write, fsync_checked, sweep_failed_exit):
        case()
    sys.exit(1 if FAILS else 0)


if __name__ == "__main__":
    main()
