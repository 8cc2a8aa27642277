#!/usr/bin/env python3
"""`apibrm figures --quick` end to end, and the committed paper_figures/README.md, thumbnails and
headline figures against the figure table. Every figure of the registry is drawn as a PNG of at least
600 × 400 pixels, a PDF and a sidecar whose checksums match the run files it names; a second call
keeps every run (they are current) and redraws the same series; --publish --only keeps every README row; a changed request or config hash
makes a run stale; an unknown figure is one line on stderr and exit 2.

usage: paper_figures_test.py --bin build/release/apibrm --src SOURCE"""
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    p.add_argument("--src", required=True)
    args = p.parse_args()
    sys.path.insert(0, os.path.join(args.src, "paper_figures"))
    from figlib import publish, registry, sidecar

    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)
            print(f"FAIL: {what}", file=sys.stderr)

    out = tempfile.mkdtemp(prefix="paper_figures_test_")
    first = subprocess.run([args.bin, "figures", "--quick", "--out", out], capture_output=True, text=True)
    check(first.returncode == 0, f"apibrm figures --quick exits 0 (got {first.returncode}: {first.stderr[-2000:]})")
    figures = registry.all_figures()
    committed = open(os.path.join(args.src, "paper_figures", "README.md")).read()
    check(committed == publish.readme_text(figures),
          "paper_figures/README.md is what the figure table writes (figures.py --publish after a full run)")
    staged = tempfile.mkdtemp(prefix="paper_figures_publish_")  # --publish --only 5.3 into a copy: every row kept
    os.makedirs(os.path.join(staged, "paper_figures"))
    one = registry.select(figures, "5.3")
    publish.publish(one, out, staged, figures)
    check(open(os.path.join(staged, "paper_figures", "README.md")).read() == publish.readme_text(figures),
          "--publish --only 5.3 rewrites the README with every figure's row, not only the selected one")
    check(sorted(os.listdir(os.path.join(staged, "paper_figures", "thumbnails"))) == [one[0].stem + ".png"],
          "--publish --only 5.3 makes the selected figure's thumbnail only")
    shutil.rmtree(staged)
    for f in figures:
        if f.headline:
            check(os.path.exists(os.path.join(args.src, "docs", "figures", f.stem + ".png")), f"docs/figures/{f.stem}.png")
    expected = [f"5.{k}" for k in list(range(2, 9)) + list(range(10, 21)) + list(range(22, 26))] + \
        ["mixing", "rate", "concentrability", "capacity", "bound", "circle", "profiles"]
    check(sorted(f.number for f in figures) == sorted(expected), f"the registry has every figure: {[f.number for f in figures]}")
    for f in figures:
        png = os.path.join(out, f.stem + ".png")
        size = png_size(png) if os.path.exists(png) else None
        check(size is not None and size[0] >= 600 and size[1] >= 400, f"{f.stem}.png is a PNG of at least 600 x 400 ({size})")
        pdf = os.path.join(out, f.stem + ".pdf")
        check(os.path.exists(pdf) and open(pdf, "rb").read(5) == b"%PDF-", f"{f.stem}.pdf is a PDF")
        car = os.path.join(out, f.stem + ".json")
        if not os.path.exists(car):
            check(False, f"{f.stem}.json exists")
            continue
        problems = sidecar.verify_sidecar(car, out)
        check(not problems, f"{f.stem}.json matches its runs: {problems}")
        record = json.load(open(car))
        check((record["runs"] and all(r["files"] for r in record["runs"])) or record.get("recorded"), f"{f.stem}.json names the files it read")
    before = open(os.path.join(out, "fig5_3_chain_walk_api_brm.json")).read()
    again = subprocess.run([args.bin, "figures", "--quick", "--out", out, "--only", "5.3"], capture_output=True, text=True)
    check(again.returncode == 0 and "current, kept" in again.stderr and "running" not in again.stderr,
          f"a second call keeps the current runs: {again.stderr}")
    check(open(os.path.join(out, "fig5_3_chain_walk_api_brm.json")).read() == before, "the same runs give the same sidecar")
    runs = os.path.join(out, "runs", "quick")
    request = os.path.join(runs, "chain_walk_8.compare.request.json")
    r = json.load(open(request))
    r["flags"] = r["flags"] + ["--changed"]
    json.dump(r, open(request, "w"))
    manifest = os.path.join(runs, "pendulum_capacity.quick", "manifest.json")
    m = json.load(open(manifest))
    m["config_hash"] = "0000000000000000"
    json.dump(m, open(manifest, "w"))
    listing = subprocess.run([args.bin, "figures", "--quick", "--out", out, "--list"], capture_output=True, text=True)
    check("chain_walk_8.compare: made by another request" in listing.stdout, f"a changed request is stale: {listing.stdout}")
    check("pendulum_capacity.quick: config hash 0000000000000000" in listing.stdout, f"a changed config hash is stale: {listing.stdout}")
    check("chain_walk_bound: current (made in" in listing.stdout, "check bound's run is current (its request_config_hash)")
    made = [n for n in os.listdir(runs) if n.endswith(".made.json")]
    check(len(made) == len([n for n in os.listdir(runs) if n.endswith(".request.json")]) and
          all(json.load(open(os.path.join(runs, n)))["seconds"] >= 0 for n in made), f"every made run records its time: {made}")
    check(f"{len(made)} runs; the {len(made)} with a making record took" in listing.stdout, f"--list sums the times: {listing.stdout}")
    bad = subprocess.run([args.bin, "figures", "--quick", "--out", out, "--only", "9.9"], capture_output=True, text=True)
    check(bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "9.9" in bad.stderr,
          f"an unknown figure: exit 2 and one line ({bad.returncode}: {bad.stderr})")
    if not failures:
        shutil.rmtree(out)
        print(f"paper_figures_test: {len(figures)} figures drawn and checked")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
