"""Theory figure: Theorem 4.2 on the circle testbed, where its assumptions hold by construction and
the residual ‖Q̂₁ − T^π₀ Q̂₁‖₂,ν is exact: the residual against n on a log-log scale per α = 1/b, with
one sampled next state (the thesis' loss) beside the one-sample population floor, and with the exact
expectation (sampling.next_state = expectation), each beside the bound's exponent −1/(1+2α).

The full figure reads the recorded study (docs/results/circle, experiments/scripts/circle_rate_study.py)
through `check rate --resume`, which takes every run from the folder and makes none; the quick one
makes two small sweeps of b = 2."""
import importlib.util
import json
import math
import os

from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIG = "experiments/configs/checks/circle.toml"
COLOURS = {2: "#1f4e96", 3: "#c8443a", 4: "#2a8a4a"}


def study():
    spec = importlib.util.spec_from_file_location("circle_rate_study", os.path.join(ROOT, "experiments", "scripts", "circle_rate_study.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def recorded(cells):
    """The recorded cells with one draw or the exact expectation, each by its dual name, from the dual's
    folder or the low-rank one (_lr), whichever reaches the larger n: {name: (cell, n_max, folder, run name)}."""
    out = {}
    for name, cell in sorted(cells.items()):
        folder = os.path.join(ROOT, "docs", "results", "circle", name)
        if cell["draws"] == 8 or not os.path.exists(os.path.join(folder, "manifest.json")):
            continue
        with open(os.path.join(folder, "manifest.json")) as f:
            n_max = int(json.load(f)["options"]["n_max"])
        base = name[:-3] if name.endswith("_lr") else name
        if n_max >= 400 and (base not in out or n_max > out[base][1]):
            out[base] = (cell, n_max, folder, name)
    return out


def runs(quick):
    if quick:
        small = ("domain.reward_terms=50", "api.iterations=1")
        flags = ("--c-rule", "lambda", "--n-min", "100", "--n-max", "400", "--reps", "3")
        return {"b2_q2_d1": RunSpec("circle_rate.d1.quick", ("check", "rate"), CONFIG, sets=small, flags=flags,
                                    describe="apibrm check rate circle.toml --c-rule lambda --n-max 400 --reps 3"),
                "b2_q2_ex": RunSpec("circle_rate.ex.quick", ("check", "rate"), CONFIG,
                                    sets=small + ("sampling.next_state=expectation", "svr.epsilon=1e-5"), flags=flags,
                                    describe="the same with sampling.next_state=expectation"),
                "floor": RunSpec("circle_floor.quick", ("check", "truth"), CONFIG, sets=("domain.reward_terms=50",),
                                 flags=("--floor-n", "400", "--floor-grid", "64,8"), threads=False,
                                 describe="apibrm check truth circle.toml --floor-n 400 --floor-grid 64,8")}
    cells = study().cells()
    out = {}
    for name, (cell, n_max, folder, run) in recorded(cells).items():
        out[name] = RunSpec(f"circle_rate.{run}.n{n_max}", ("check", "rate"), CONFIG, sets=tuple(cell["sets"]) + ("api.iterations=1",),
                            flags=("--c-rule", "lambda", "--n-min", "100", "--n-max", str(n_max), "--reps", "20", "--resume", folder),
                            describe="check rate --resume docs/results/circle/CELL for each recorded cell, the dual's or the low-rank one "
                                     "reaching the larger n (its runs, none made)")
    out["floor"] = RunSpec("circle_floor.409600", ("check", "truth"), CONFIG, flags=("--floor-n", "409600", "--floor-grid", "400,16"),
                           threads=False, describe="apibrm check truth circle.toml --floor-n 409600 --floor-grid 400,16")
    return out


def means(folder):
    t = folder.table("rate.csv")
    ns = sorted(set(t["n"]))
    return ns, [sum(t["bellman_residual_l2"][i] for i in t.where(n=n)) / len(t.where(n=n)) for n in ns]


def draw(runs, figure):
    fig, axes = new_figure(figure, 1, 2)
    cells = study().cells()
    series = {}
    for ax, reading, title in ((axes[0][0], "d1", "one sampled next state (the thesis' loss)"),
                               (axes[0][1], "ex", "the exact expectation of the next state")):
        for name in sorted(k for k in runs if k != "floor" and k.split("_")[2] == reading):
            cell = cells[name]
            ns, ms = means(runs[name])
            b, marker = cell["b"], "o" if cell["where"] == "inside" else "^"
            ax.plot(ns, ms, marker + "-", color=COLOURS[b], ms=4, lw=1,
                    label=f"α = 1/{b}, Q^π {cell['where']} H (q = {cell['q']:g})")
            exponent = -1.0 / (1.0 + 2.0 / b)
            if cell["where"] == "inside":
                ax.plot(ns, [ms[0] * (n / ns[0]) ** exponent for n in ns], ":", color=COLOURS[b], lw=1,
                        label=f"n^(−1/(1+2α)) = n^({exponent:.2f}) from n = {int(ns[0])}")
            series[name] = ms
        if reading == "d1":
            floor = runs["floor"].table("floor.csv")
            one = floor.where(next_state_law="one sample")[0]
            level = floor["floor_residual_l2"][one]
            ax.axhline(level, color=COLOURS[2], ls="--", lw=1,
                       label=f"population floor {level:.3f} (b = 2, q = 2, λ of n = {int(floor['n'][one])})")
            series["floor"] = [level]
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("samples n")
        ax.set_ylabel("‖Q̂₁ − T^π₀ Q̂₁‖₂,ν (exact)")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=6.5)
        ax.grid(alpha=0.3, which="both")
    return fig, series


FIGURE = Figure(
    number="circle", stem="theory_circle", title="Theorem 4.2 on the circle testbed, under both readings of the loss",
    caption="Theorem 4.2: with λ_n = (1/(n‖Q^π‖²_H))^(1/(1+2α)) the Bellman residual of the BRMε solution is at most "
            "c(δ) n^(−1/(1+2α)).",
    thesis_line=6388,
    shows="the exact residual of API-BRMε's first evaluation on the circle (Assumptions 4.1-4.5 hold) against n for α = ½, ⅓, ¼ "
          "and Q^π at the edge of or inside H: with one sampled next state it levels off at the one-sample population floor; "
          "with the exact expectation it falls faster than the bound's n^(−1/(1+2α)) (dotted).",
    runs=runs,
    draw=draw,
    headline=False,
)
