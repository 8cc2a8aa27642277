#!/usr/bin/python3
"""experiments/scripts/run_cost.py: its parser reads the progress line `apibrm run` draws (a real
3-second cart-pole run, so a change of the line's format fails here), and its power fit recovers a
known law w = 2·t^1.5 from synthetic progress text.

usage: run_cost_test.py --bin build/release/apibrm
"""
import argparse
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "experiments", "scripts"))
from run_cost import power_fit, progress_points  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    a = ap.parse_args()
    text = "".join(f"\r\033[K[####      ]  40% t {t:g}/500 s  samples {10 * t:g}  |S| 3  |E| 4  {2 * t ** 1.5:.0f} s"
                   for t in range(20, 201, 2))
    points = progress_points(text)
    assert len(points) == 91 and points[0][1:] == (20.0, 500.0, 200, 7), points[0]
    coef, b, worst = power_fit(points)
    assert abs(b - 1.5) < 0.01 and abs(coef - 2) < 0.05 and worst < 0.01, (coef, b, worst)
    script = os.path.join(ROOT, "experiments", "scripts", "run_cost.py")
    out = subprocess.run([sys.executable, script, "--bin", a.bin, "--config", os.path.join(ROOT, "experiments", "configs", "cart_pole_online.toml"),
                          "--set", "evaluation.every=0", "--budget", "4"], capture_output=True, text=True)
    assert out.returncode == 0 and "stopped at" in out.stdout and "of 500 s" in out.stdout, out.stdout + out.stderr
    print("run_cost_test.py: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
