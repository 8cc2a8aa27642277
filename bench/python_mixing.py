#!/usr/bin/env python3
"""The Python module's call overhead: apibrm.mixing on a 10^6-step path against `apibrm check mixing`
on the same path (a CSV the CLI reads), in the same run. Both use the same estimator, options and
threads; the CLI's time includes reading its CSV, the Python call's the NumPy -> Eigen view
(a float64 1-D array is read in place). Prints the medians and their ratio (README, "The Python module").
    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_mixing.py --bin build/release/apibrm
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "python"))
from ar1_mixing import ar1_path  # noqa: E402  (the example's path: one AR(1) simulator)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="the apibrm binary")
    ap.add_argument("--n", type=int, default=1000000)
    ap.add_argument("--bootstrap", type=int, default=200, help="the CLI's default")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args()
    import apibrm

    path = ar1_path(args.n, 0.8, 1)
    with tempfile.TemporaryDirectory() as work:
        csv = os.path.join(work, "path.csv")
        np.savetxt(csv, path, fmt="%.17g", header="x", comments="")
        cli, py = [], []
        for r in range(args.repeats):
            out = os.path.join(work, f"m{r}")
            t0 = time.perf_counter()
            subprocess.run([args.bin, "check", "mixing", "--input", csv, "--bootstrap", str(args.bootstrap), "--threads",
                            str(args.threads), "--out", out], check=True, capture_output=True)
            cli.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            est = apibrm.mixing(path, bootstrap=args.bootstrap, threads=args.threads)
            py.append(time.perf_counter() - t0)
            with open(os.path.join(out, "mixing.csv")) as f:
                first = f.read().splitlines()[1].split(",")
            if first[1] != "%.12g" % est["beta_hat"][0]:
                sys.exit(f"python_mixing: the CLI's beta_hat(1) {first[1]} is not the module's {est['beta_hat'][0]:.12g}")
    c, p = statistics.median(cli), statistics.median(py)
    print(f"mixing on a {args.n}-step AR(1) path, bootstrap {args.bootstrap}, threads {args.threads or 'all'}, "
          f"median of {args.repeats}:")
    print(f"  apibrm check mixing (CLI, reads the CSV)   {c:8.3f} s")
    print(f"  apibrm.mixing (Python, NumPy array)        {p:8.3f} s")
    print(f"  ratio Python / CLI                         {p / c:8.3f}")


if __name__ == "__main__":
    main()
