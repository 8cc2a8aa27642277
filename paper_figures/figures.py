#!/usr/bin/env python3
"""Every Chapter 5 figure and the theory figures, redrawn from this project's own runs.

usage: figures.py --bin build/release/apibrm [--quick] [--only 5.6,rate] [--out DIR] [--list | --publish]
(`apibrm figures` runs this with itself as --bin.)

The runs each figure needs (figlib/runs.py) are made when missing or stale, one progress line each;
then every figure is drawn from the runs' CSV and JSON files only: OUT/<stem>.png, .pdf and the
sidecar .json (figlib/sidecar.py). Quick runs and full runs live apart (OUT/runs/quick, OUT/runs/full).
Bad input (an unknown figure, no matplotlib, a failed run) is one line on stderr and exit 2.
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
sys.path.insert(0, HERE)


def fail(message, code=2):
    print(f"figures: {message}", file=sys.stderr)
    sys.exit(code)


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", required=True, help="the apibrm binary that makes the runs")
    p.add_argument("--out", default=os.path.join(HERE, "out"))
    p.add_argument("--quick", action="store_true", help="small runs (the test suite's)")
    p.add_argument("--only", default="", help="figure numbers or theory names, comma-separated")
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--list", action="store_true", help="the figures, their runs and whether each is current")
    p.add_argument("--publish", action="store_true",
                   help="after a full run: headline figures to docs/figures/, thumbnails, paper_figures/README.md")
    return p.parse_args()


def collect_runs(figures, quick):
    """{key: RunSpec} over the figures; the same key must be the same request."""
    specs = {}
    for f in figures:
        for spec in f.runs(quick).values():
            if spec.key in specs and specs[spec.key] != spec:
                fail(f"internal: two figures ask for run {spec.key} with different requests", 1)
            specs[spec.key] = spec
    return specs


def list_figures(figures, specs, store, quick):
    """Each figure's runs, whether each is current and how long it took to make; the total."""
    for f in figures:
        print(f"{f.number:16} {f.stem}")
        for name, spec in f.runs(quick).items():
            made = store.making_time(spec)
            took = f" (made in {made['seconds']:.0f} s, --threads {made['threads']})" if made else ""
            print(f"    {name:14} {spec.key}: {store.staleness(spec) or 'current'}{took}")
    times = [store.making_time(spec) for spec in specs.values()]
    known = [t["seconds"] for t in times if t]
    print(f"{len(specs)} runs; the {len(known)} with a making record took {sum(known) / 60:.1f} min to make")


def main():
    args = parse()
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        fail(f"{sys.executable} has no matplotlib (Debian: apt-get install python3-matplotlib)")
    from figlib import registry, runs as runlib, sidecar, style
    from figlib.tables import RunFolder

    try:
        figures = registry.select(registry.all_figures(), args.only)
    except ValueError as e:
        fail(str(e))
    mode = "quick" if args.quick else "full"
    if args.publish:
        from figlib import publish

        missing = publish.publish(figures, args.out, SOURCE, registry.all_figures())
        print(f"figures: published {len(figures) - len(missing)} thumbnails and paper_figures/README.md; "
              f"not drawn in {args.out}: {', '.join(missing) or 'none'}")
        return 0
    os.makedirs(args.out, exist_ok=True)
    try:
        store = runlib.RunStore(os.path.abspath(args.bin), SOURCE, os.path.join(args.out, "runs", mode), args.threads)
    except (runlib.RunError, OSError) as e:
        fail(str(e))
    specs = collect_runs(figures, args.quick)
    if args.list:
        list_figures(figures, specs, store, args.quick)
        return 0
    t0 = time.time()
    folders = {}
    try:
        for i, (key, spec) in enumerate(sorted(specs.items()), 1):
            folders[key] = store.ensure(spec, i, len(specs))
    except runlib.RunError as e:
        fail(str(e))
    for f in figures:
        runs = {name: RunFolder(spec.key, folders[spec.key].path) for name, spec in f.runs(args.quick).items()}
        fig, series = f.draw(runs, f)
        style.finish(fig, f, [spec.key for spec in f.runs(args.quick).values()], args.out, store.version)
        sidecar.write_sidecar(os.path.join(args.out, f.stem + ".json"), f, runs, series, args.out)
        print(f"figures: wrote {os.path.join(args.out, f.stem)}.png (.pdf, .json)", file=sys.stderr, flush=True)
    print(f"figures: {len(figures)} figures from {len(specs)} runs ({len(store.made)} made, "
          f"{len(specs) - len(store.made)} current) in {time.time() - t0:.0f} s, in {args.out}/", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
