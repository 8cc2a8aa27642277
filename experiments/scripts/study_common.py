"""What the studies share (low_rank_agreement.py, solver_study.py, coverage_table.py,
replication_spread.py): their command line, the recorded tables that a study continues from and
copies back, and reading a table of a command with a clear error."""
import argparse
import csv
import os
import tempfile
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def study_parser(doc, setups, work, results, table_help):
    """--bin, --setups, --jobs, --threads, --work, --results, --table, --smoke, --update, --check."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "apibrm"))
    ap.add_argument("--setups", default=",".join(setups))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--threads", type=int, default=0, help="threads of each run (0: the cores divided by --jobs)")
    ap.add_argument("--work", default=work)
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results", results))
    ap.add_argument("--table", action="store_true", help=table_help)
    ap.add_argument("--smoke", action="store_true", help="the small version of every set-up (the test suite's)")
    ap.add_argument("--update", metavar="RESULTS.md", help="write the table into its block of RESULTS.md and run nothing")
    ap.add_argument("--check", metavar="RESULTS.md", help="exit 1 when that block is not the recorded tables'")
    return ap


def tables_block(args, name, table):
    """--update / --check: the block NAME of the file from table(); true when one of them was given."""
    if not (args.update or args.check):
        return False
    write_block(args.update or args.check, name, table(), check=bool(args.check))
    return True


def continue_from(work, results):
    """A fresh work folder starts from the recorded sweep.csv, so that the sweep makes only the missing runs."""
    os.makedirs(work, exist_ok=True)
    if not os.path.exists(os.path.join(work, "sweep.csv")) and os.path.exists(os.path.join(results, "sweep.csv")):
        shutil.copyfile(os.path.join(results, "sweep.csv"), os.path.join(work, "sweep.csv"))


def record(src, dst, tables):
    """Copies the tables from a sweep's folder to the recorded one, each atomically."""
    os.makedirs(dst, exist_ok=True)
    for t in tables:
        if os.path.exists(os.path.join(src, t)):
            shutil.copyfile(os.path.join(src, t), os.path.join(dst, t) + ".tmp")
            os.replace(os.path.join(dst, t) + ".tmp", os.path.join(dst, t))


def run_setups(script, names, setups, run):
    """run(name) for each of the comma-separated names, each checked against setups first."""
    for name in names.split(","):
        if name not in setups:
            raise SystemExit(f"{script}: --setups {name}: must be one of {', '.join(setups)}")
    for name in names.split(","):
        run(name)


def write_block(path, name, text, check=False):
    """Replaces the lines between <!-- NAME:begin --> and <!-- NAME:end --> in path by text (written
    atomically); with check, exits 1 when they are not text already."""
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    with open(path) as f:
        doc = f.read()
    if begin not in doc or end not in doc:
        raise SystemExit(f"{path}: no {begin} ... {end} block")
    head, rest = doc.split(begin, 1)
    new = head + begin + "\n" + text.rstrip("\n") + "\n" + end + rest.split(end, 1)[1]
    if check:
        if new != doc:
            raise SystemExit(f"{path}: the {name} block is not the recorded tables' (regenerate with --update {path})")
        print(f"{path}: the {name} block agrees with the recorded tables")
        return
    with open(path + ".tmp", "w") as f:
        f.write(new)
    os.replace(path + ".tmp", path)
    print(f"{path}: {name} block updated")


def read_command_table(script, path, column, what):
    """The rows of the CSV at path, or exit 2 with one line naming the file when it cannot be read or
    is not a `what` (it has no rows or no `column`)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        print(f"{script}: {path}: {e.strerror}", file=sys.stderr)
        sys.exit(2)
    if not rows or column not in rows[0]:
        print(f"{script}: {path}: not a {what}", file=sys.stderr)
        sys.exit(2)
    return rows


def write_atomic(path, text):
    """text written to path whole: a temporary file in its folder, fsync'd, renamed over it."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=os.path.dirname(path), delete=False) as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(f.name, path)
