"""After a full `apibrm figures`: the headline figures copied to docs/figures/, a thumbnail of every
figure in paper_figures/thumbnails/, and paper_figures/README.md written from the figure table
(figures.py --publish). readme_text() is also what tests/paper_figures_test.py compares the
committed README with, so the README cannot drift from the scripts."""
import os
import shutil

HEADER = """# paper_figures

Every Chapter 5 figure of the thesis and the figures of the theory checks, redrawn from this
project's own runs. One small script per figure (`fig5_6_pendulum_policies.py`, `theory_rate.py`),
each reading only the CSV and JSON files that runs write; the shared parts are in `figlib/`.

```sh
./build/release/apibrm figures            # every figure, making its 35 runs (63 min on 2 cores, measured)
./build/release/apibrm figures --quick    # small runs, 53 s: what the test suite draws
./build/release/apibrm figures --only 5.6,5.7 --out /tmp/figs
./build/release/apibrm figures --list     # the figures, their runs, and whether each run is current
```

Measured in a clean clone on the 2-core machine, `time ./build/release/apibrm figures`: the 28 runs of
commit 07f8768 took 52.6 min (89 CPU min); the 5 bootstrapped-terminal runs added after it took 10.0
min more in the same clone, which kept the 28 as current; the reference controllers of Figs. 5.6 and
5.11, added last, take 11 s and 2 s. The longest runs are the cart-pole under
the absorbing bias form (555 s), the riding bicycle's comparison with online LSPI (516 s) and the
balancing bicycle's (375 s).

The figures go to `paper_figures/out/` (PNG and PDF), with a sidecar `<figure>.json` naming the run
folders read, their config hashes, the SHA-256 of every file read and of every plotted series. A run
is made again when its folder is missing or stale: another `config_hash` than its request resolves
to (`apibrm config`), another apibrm version, or another request. The representative run is seed 1;
bands and intervals are over the seeds of docs/RESULTS.md. Where a reading of the thesis changes a
result, the figure shows both: the value and policy maps under the default and the absorbing bias
form side by side, the performance curves also under the bootstrapped terminal (docs/DEVIATIONS.md
F5). Each run's making time is in `runs/full/KEY.made.json`, summed by `--list`. After a full run,
`/usr/bin/python3 paper_figures/figures.py --bin build/release/apibrm --publish` copies the headline
figures to docs/figures/, refreshes the thumbnails below and rewrites this file.

A "-" in the thumbnail column: the figure has not been drawn from its full runs yet.

| figure | thumbnail | runs (config, seeds) | what it shows against the thesis' figure |
|---|---|---|---|
"""


def readme_text(figures):
    rows = []
    for f in figures:
        thumb = f"thumbnails/{f.stem}.png"
        image = f"![{f.stem}]({thumb})" if os.path.exists(os.path.join(os.path.dirname(os.path.dirname(__file__)), thumb)) else "-"
        runs = "<br>".join(dict.fromkeys(spec.describe or spec.key for spec in f.runs(False).values()))  # each description once
        name = f"Fig. {f.number}" if f.number[0].isdigit() else f.number
        rows.append(f"| {name}: `{f.stem}` | {image} | {runs} | {f.shows} |")
    return HEADER + "\n".join(rows) + "\n"


def publish(figures, out_dir, source, every_figure):
    """Thumbnails (and headline copies) of `figures`, the selected ones; the README lists every_figure,
    so that --only publishes some thumbnails without dropping the other figures' rows."""
    import matplotlib.image

    here = os.path.join(source, "paper_figures")
    os.makedirs(os.path.join(here, "thumbnails"), exist_ok=True)
    os.makedirs(os.path.join(source, "docs", "figures"), exist_ok=True)
    missing = []
    for f in figures:
        png = os.path.join(out_dir, f.stem + ".png")
        if not os.path.exists(png):
            missing.append(f.stem)  # not drawn from full runs yet: no thumbnail, and the README says so
            continue
        matplotlib.image.thumbnail(png, os.path.join(here, "thumbnails", f.stem + ".png"), scale=0.25)
        if f.headline:
            shutil.copyfile(png, os.path.join(source, "docs", "figures", f.stem + ".png"))
            shutil.copyfile(os.path.join(out_dir, f.stem + ".json"), os.path.join(source, "docs", "figures", f.stem + ".json"))
    readme = os.path.join(here, "README.md")
    with open(readme + ".tmp", "w") as out:
        out.write(readme_text(every_figure))
        out.flush()
        os.fsync(out.fileno())
    os.replace(readme + ".tmp", readme)
    return missing
