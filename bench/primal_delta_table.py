#!/usr/bin/python3
"""The primal against SMO as Delta -> epsilon (docs/REFERENCE.md, "apibrm svr in detail").

On the 5-D regression file of bench/perf_table.py (n samples, seed 1), `apibrm svr` solves the dual
by SMO at -e 1e-9 and the primal with the rescaled loss l_{eps,Delta}/(2(Delta - eps)) at each
Delta - eps of --gaps. Printed as a markdown table: the gap of the dual objective, the largest
difference of the predictions (svm-predict, LIBSVM's tool, on the training file from both models)
and the Newton steps. A gap that does not shrink monotonically is an error (exit 1).

usage: primal_delta_table.py --bin build/release/apibrm [--n 500] [--gaps 1e-1,1e-2,1e-3,1e-4]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from perf_table import regression_file  # noqa: E402

FLAGS = ["-s", "3", "-t", "2", "-c", "1", "-p", "0.1", "-g", "0.5"]
EPSILON = 0.1


def train(binary, data, model, extra):
    out = subprocess.run([binary, "svr", data] + FLAGS + extra + ["--model", model], check=True, capture_output=True,
                         text=True).stdout
    obj = float(re.search(r"obj = ([-+0-9.eE]+)", out).group(1))
    steps = int(re.search(r"#iter = (\d+)", out).group(1))
    return obj, steps


def predict(data, model, work):
    out = os.path.join(work, os.path.basename(model) + ".pred")
    subprocess.run(["svm-predict", data, model, out], check=True, capture_output=True)
    with open(out) as f:
        return [float(v) for v in f]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--gaps", default="1e-1,1e-2,1e-3,1e-4")
    args = ap.parse_args()
    gaps = [float(g) for g in args.gaps.split(",")]
    with tempfile.TemporaryDirectory() as work:
        data = os.path.join(work, "data.txt")
        regression_file(data, args.n)
        smo_obj, _ = train(args.bin, data, os.path.join(work, "smo.model"), ["-e", "1e-9"])
        smo_pred = predict(data, os.path.join(work, "smo.model"), work)
        rows = []
        for g in gaps:
            model = os.path.join(work, f"primal-{g:g}.model")
            obj, steps = train(args.bin, data, model, ["--primal", "--delta", repr(EPSILON + g)])
            pred = predict(data, model, work)
            rows.append((g, abs(obj - smo_obj), max(abs(a - b) for a, b in zip(pred, smo_pred)), steps))
    print(f"| Δ − ε | " + " | ".join(f"{g:g}" for g, *_ in rows) + " |")
    print("|---|" + "---|" * len(rows))
    print(f"| \\|obj − obj_SMO\\| (obj_SMO = {smo_obj:.6f}) | " + " | ".join(f"{o:.3g}" for _, o, _, _ in rows) + " |")
    print("| max \\|prediction − SMO's\\| | " + " | ".join(f"{p:.3g}" for _, _, p, _ in rows) + " |")
    print("| Newton steps (with the continuation) | " + " | ".join(str(s) for *_, s in rows) + " |")
    for a, b in zip(rows, rows[1:]):
        if not (b[1] < a[1] and b[2] < a[2]):
            sys.exit(f"primal_delta_table.py: the gap does not shrink from Δ − ε = {a[0]:g} to {b[0]:g}")


if __name__ == "__main__":
    main()
