#!/usr/bin/python3
"""The tables and plots of the grid search (docs/RESULTS.md §7) from the recorded sweeps.

For each set-up of parameter_study.py it reads the recorded tables docs/results/sweeps/SETUP/
(sweep.json, sweep.csv, summary.csv, selection.csv), and beside them the printed cell under the
same reading (the readings matrix, docs/results/readings/READING/CONFIG.seeds.csv, seeds 1-10),
the reference controller (readings/reference/) and the best baseline on the same seeds by score
(docs/results/comparisons/CONFIG.comparison.csv). It prints one Markdown section per set-up and
draws its plot (the claim's metric over the grid, screening means) into docs/figures/sweeps/SETUP.png.

usage: sweep_tables.py [--setups pendulum,...] [--results docs/results] [--figures docs/figures/sweeps] [--no-plots]
                       [--update docs/RESULTS.md | --check docs/RESULTS.md]
"""
import argparse
import csv
import json
import math
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from parameter_study import SETUPS  # noqa: E402

sys.path.insert(0, os.path.join(ROOT, "paper_figures"))
from figlib.stats import t975  # noqa: E402  (the one Python copy of the t quantiles)


def timeout_text(timeouts, planned):
    """The timeouts the runs were killed at, from their error ("timeout: killed after 1800 s"), or
    the set-up's planned one when none timed out."""
    killed = sorted({int(r["error"].split("after ")[1].split()[0]) for r in timeouts if "after " in r["error"]})
    return " and ".join(str(k) for k in killed) if killed else str(planned)


def mean_ci(values):
    values = [v for v in values if v is not None]
    if not values:
        return None
    m = statistics.fmean(values)
    if len(values) < 2:
        return m, float("nan"), len(values)
    return m, t975(len(values) - 1) * statistics.stdev(values) / math.sqrt(len(values)), len(values)


def text(est, digits=3):
    if est is None:
        return "-"
    m, h, n = est
    if math.isnan(h):
        return f"{m:.{digits}g} (n = {n})"
    return f"{m:.{digits}g} ± {h:.2g} (n = {n})"


def number(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else None


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def reading_of(name):
    """The readings-matrix reading with the set-up's switches (the printed cell's runs)."""
    return "bias_absorbing" if name.endswith("_absorbing") else "defaults"


def base_metric(u):
    return u["metric"].split("/")[0]


def tie_metric(u):
    """The first tie-breaker when it is not the score (which has its own column), else None."""
    parts = u["metric"].split("/")
    return parts[1] if len(parts) > 1 and parts[1] != "score" else None


SYMBOL = {"kernel.sigma": "σ", "svr.C": "C", "svr.epsilon": "ε"}


def cell_label(row, keys):
    return ", ".join(f"{SYMBOL.get(k, k)} = {row[k]}" for k in keys)


def printed_values(u):
    """The config's own σ, C and ε (the thesis' printed cell)."""
    import tomllib
    with open(os.path.join(ROOT, "experiments", "configs", u["config"] + ".toml"), "rb") as f:
        c = tomllib.load(f)
    return float(c["kernel"]["sigma"]), float(c["svr"]["C"]), float(c["svr"]["epsilon"])


def printed_cell(u):
    sigma, c, eps = printed_values(u)
    return f"σ = {sigma:g}, C = {c:g}, ε = {eps:g}"


def section(name, results):
    u = SETUPS[name]
    folder = os.path.join(results, "sweeps", name)
    request = json.load(open(os.path.join(folder, "sweep.json")))
    runs = read_csv(os.path.join(folder, "sweep.csv"))
    keys = [a["key"] for a in request["grid"]]
    metric = base_metric(u)
    config = os.path.basename(u["config"])
    screen = [r for r in runs if r["phase"] == "screen"]
    done = [r for r in screen if r["status"] == "ok"]
    timeouts = [r for r in screen if r["status"] == "timeout"]
    skipped = [r for r in screen if r["status"] == "skipped"]
    lost = f"; {len(skipped)} not made, a run of their cell having timed out: --skip-failed-cells" if skipped else ""
    wall = sum(float(r["wall_s"]) for r in runs if r["wall_s"])
    cells = {tuple(r[k] for k in keys) for r in screen}
    reading = "the absorbing bias form (svr.bias_coefficient = absorbing), the other readings at their defaults" \
        if reading_of(name) == "bias_absorbing" else "the default readings (DEVIATIONS: bias (1 − γ)b, terminal absorbing, σ a weight, per-transition samples, greedy next state)"
    out = [f"### {name}: `{u['config']}`" + (f" with {' '.join(u['sets'])}" if u["sets"] else ""), "", f"Reading: {reading}.", "",
           "Grid: " + "; ".join(f"{a['key']} ∈ {{{', '.join(a['values'])}}}" for a in request["grid"]) +
           f" ({len(cells)} cells); screening seeds {request['seeds'][0]}-{request['seeds'][-1]}, "
           f"{len(done)} of {len(screen)} runs finished ({len(timeouts)} timed out at {timeout_text(timeouts, u['timeout'])} s{lost}); "
           f"{wall / 3600:.1f} CPU hours" + (" so far" if any(r["status"] == "pending" for r in runs) else ", confirmation included") +
           f". Metric: {u['metric']} (ties in that order); sparsity: "
           f"support_fraction_last < {u['sparsity']:g}.", ""]
    score = metric != "score"  # a score column beside another metric
    tie = tie_metric(u)  # and one for the first tie-breaker (what chose the cell when the metric ties)

    def extra(rs):
        return (f"{text(mean_ci([number(r, tie) for r in rs]))} | " if tie else "") + \
            (f"{text(mean_ci([number(r, 'score') for r in rs]))} | " if score else "")
    blank = ("| " if tie else "") + ("| " if score else "")
    out += ["| selection | cell | " + metric + ", screening | " + metric + ", confirmation | " + (f"{tie}, confirmation | " if tie else "") +
            ("score, confirmation | " if score else "") + "support fraction, confirmation |",
            "|---|---|---|---|" + ("---|" if tie else "") + ("---|" if score else "") + "---|"]
    for sel in read_csv(os.path.join(folder, "selection.csv")):
        if sel["role"] != "metric":
            continue
        label = "the claim's metric" if "," not in sel["selection"] else "under the sparsity claim"
        if not sel["cell"]:
            out.append(f"| {label} | no eligible cell | | | " + blank + "|")
            continue
        cell_conf = [r for r in runs if r["phase"] == "confirm" and r["folder"].split("/")[1] == sel["cell"]]
        conf = [r for r in cell_conf if r["status"] == "ok"]
        lost_conf = [r for r in cell_conf if r["status"] in ("failed", "timeout")]
        note = f" ({len(lost_conf)} of {len(cell_conf)} seeds timed out or failed: seed " + \
            ", ".join(r["seed"] for r in lost_conf) + ")" if lost_conf else ""
        row = next(r for r in runs if r["folder"].split("/")[1] == sel["cell"])
        scr = [number(r, metric) for r in screen if r["folder"].split("/")[1] == sel["cell"]]
        out.append(f"| {label} | {cell_label(row, keys)} | {statistics.fmean(scr):.3g} | {text(mean_ci([number(r, metric) for r in conf]))}{note} | "
                   + extra(conf) + f"{text(mean_ci([number(r, 'support_fraction_last') for r in conf]))} |")
    printed = read_csv(os.path.join(results, "readings", reading_of(name), config + ".seeds.csv"))
    out.append(f"| printed cell, {reading_of(name)} (seeds 1-10) | {printed_cell(u)} | | {text(mean_ci([number(r, metric) for r in printed]))} | "
               + extra(printed) + f"{text(mean_ci([number(r, 'support_fraction_last') for r in printed]))} |")
    ref = read_csv(os.path.join(results, "readings", "reference", config + ".seeds.csv"))
    out.append(f"| reference controller (seeds 1-10) | | | {text(mean_ci([number(r, metric) for r in ref]))} | " + extra(ref) + " |")
    comp = read_csv(os.path.join(results, "comparisons", config + ".comparison.csv"))
    best = None
    for a in sorted({r["algorithm"] for r in comp} - {"api_brm"}):
        est = mean_ci([number(r, "score") for r in comp if r["algorithm"] == a])
        if est and (best is None or est[0] > best[1][0]):
            best = (a, est)
    if best:
        out.append(f"| best baseline by score: {best[0]} | | | " + ("| " if tie else "") + (f"| {text(best[1])} | |" if score else f"{text(best[1])} | |"))
    return "\n".join(out) + "\n", (name, folder, keys, plotted_metric(u, folder))


def plotted_metric(u, folder):
    """The claim's metric, or the first of its tie-breakers (in the selection's order) that varies
    over the finished cells of the screening when those before it have one value everywhere (the
    bicycle: survived 0 in every cell), with the plot's label."""
    chain = u["metric"].split("/")
    rows = [r for r in read_csv(os.path.join(folder, "summary.csv")) if r["phase"] == "screen" and r["ok"] == r["runs"]]
    constant = []
    for m in chain:
        values = {number(r, m + "_mean") for r in rows} - {None}
        if len(values) != 1 or m == chain[-1]:
            same = ", ".join(f"{c} is {v:g}" for c, v in constant)
            return m, m + (f" ({same} in every cell)" if same else "")
        constant.append((m, values.pop()))


def plot(name, folder, keys, plotted, figures):
    """The screening mean of the metric against σ, one panel per ε, one line per C; a hollow marker
    is a cell above the sparsity bound, a star the printed cell, a ring each selected cell; a cell with
    a failed, timed-out or unmade screening run is left out (it cannot be selected either)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    u = SETUPS[name]
    metric, label = plotted
    printed, starred = printed_values(u), False
    rows = [r for r in read_csv(os.path.join(folder, "summary.csv")) if r["phase"] == "screen"]
    chosen = {s["cell"] for s in read_csv(os.path.join(folder, "selection.csv")) if s["cell"]}
    sigma_key, c_key, eps_key = keys
    eps_values = sorted({float(r[eps_key]) for r in rows})
    c_values = sorted({float(r[c_key]) for r in rows})
    styles = [("o", "-"), ("s", "--"), ("^", ":")]
    fig, axes = plt.subplots(1, len(eps_values), figsize=(3.7 * len(eps_values), 3.4), sharey=True, squeeze=False)
    for ax, eps in zip(axes[0], eps_values):
        for i, ((marker, line), c) in enumerate(zip(styles, c_values)):
            pts = sorted((float(r[sigma_key]), number(r, metric + "_mean"), number(r, "support_fraction_last_mean"), r)
                         for r in rows if float(r[eps_key]) == eps and float(r[c_key]) == c and number(r, metric + "_mean") is not None
                         and r["ok"] == r["runs"])  # cells with every screening run finished
            if not pts:
                continue
            color = f"C{i}"  # the same colour for a C in every panel
            ax.plot([p[0] for p in pts], [p[1] for p in pts], line, color=color, label=f"C = {c:g}", alpha=0.8)
            for x, y, sv, r in pts:
                sparse = sv is not None and sv < u["sparsity"]
                ax.plot([x], [y], marker, color=color, markerfacecolor=color if sparse else "white", markersize=6)
                cell = "+".join(f"{k}={r[k]}" for k in keys)
                if cell in chosen:
                    ax.plot([x], [y], "o", markersize=14, markerfacecolor="none", markeredgecolor="black")
                if all(abs(a - b) < 1e-12 for a, b in zip((x, c, eps), printed)):
                    ax.plot([x], [y], "*", color="black", markersize=11)
                    starred = True
        ax.set_xscale("log", base=2)
        xs = sorted({float(r[sigma_key]) for r in rows})
        ax.set_xticks(xs, [f"{x:g}" for x in xs])
        ax.set_title(f"ε = {eps:g}", fontsize=10)
        ax.set_xlabel("σ")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(f"{metric}\n(screening mean, seeds 1-3;\ncells with every run finished)")
    axes[0][-1].legend(fontsize=8)
    fig.suptitle(f"Grid search, {name}: {label}.\nHollow: support fraction ≥ {u['sparsity']:g}; "
                 + ("star: printed cell" if starred else f"the printed cell ({printed_cell(u)}) is not on the grid")
                 + "; ring: selected", fontsize=9)
    fig.tight_layout()
    os.makedirs(figures, exist_ok=True)
    path = os.path.join(figures, f"{name}.png")
    fig.savefig(path + ".tmp.png", dpi=110)
    os.replace(path + ".tmp.png", path)
    plt.close(fig)
    return path


BEGIN, END = "<!-- sweep-tables:begin -->", "<!-- sweep-tables:end -->"


def tables(args, draw):
    parts = []
    for name in args.setups.split(","):
        if not os.path.exists(os.path.join(args.results, "sweeps", name, "sweep.json")):
            parts.append(f"### {name}: not recorded yet\n")
            continue
        md, spec = section(name, args.results)
        parts.append(md)
        if draw:
            plot(*spec, args.figures)
        parts.append(f"![{name}: the claim's metric over the grid](figures/sweeps/{name}.png)\n")
    return "\n".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--setups", default=",".join(SETUPS))
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs", "figures", "sweeps"))
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--update", metavar="RESULTS.md", help="write the tables between the sweep-tables markers")
    ap.add_argument("--check", metavar="RESULTS.md", help="exit 1 unless the tables between the markers are the recorded data's")
    args = ap.parse_args()
    text = tables(args, draw=not (args.no_plots or args.check))
    target = args.update or args.check
    if not target:
        print(text)
        return
    doc = open(target).read()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"sweep_tables.py: {target} has no {BEGIN} ... {END} block")
    head, rest = doc.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    if args.check:
        if body.strip() != text.strip():
            sys.exit(f"sweep_tables.py: {target}: the grid-search tables are not the recorded data's (run with --update)")
        print(f"sweep_tables.py: {target} matches the recorded sweeps")
        return
    with open(target + ".tmp", "w") as f:
        f.write(head + BEGIN + "\n" + text.strip() + "\n" + END + tail)
    os.replace(target + ".tmp", target)


if __name__ == "__main__":
    main()
