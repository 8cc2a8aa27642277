"""Theory figure: the β-mixing estimators against the exact β(a) on five processes with known
coefficients (`apibrm check mixing-calibration`, calibration.csv)."""
from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure


def runs(quick):
    flags = ("--max-n", "10000", "--bootstrap", "20") if quick else ("--max-n", "100000", "--bootstrap", "200")
    return {"calibration": RunSpec(f"mixing_calibration.{flags[1]}", ("check", "mixing-calibration"), flags=flags + ("--seed", "1"),
                                   threads=False, describe="apibrm check mixing-calibration " + " ".join(flags))}


def draw(runs, figure):
    t = runs["calibration"].table("calibration.csv")
    processes = list(dict.fromkeys(t["process"]))
    n_max = max(t["n"])
    fig, axes = new_figure(figure, 2, 3)
    series = {}
    for k, name in enumerate(processes):
        ax = axes[k // 3][k % 3]
        rows = t.where(process=name, n=n_max)
        lags = [t["lag"][i] for i in rows]
        exact, est = [t["beta_exact"][i] for i in rows], [t["beta_corrected"][i] for i in rows]
        ax.plot(lags, exact, "k--", marker="s", ms=4, label="exact β(a)")
        # The interval is check mixing's default (the chain bootstrap, bias-corrected): drawn from ci_low to ci_high.
        ax.vlines(lags, [t["ci_low"][i] for i in rows], [t["ci_high"][i] for i in rows], color="#c8443a", lw=2, alpha=0.5,
                  label="95 % bootstrap interval")
        ax.plot(lags, est, "o", color="#c8443a", label=f"bias-corrected estimate ({t['estimator'][rows[0]]})")
        ax.set_title(f"{name}, n = {int(n_max)}", fontsize=9)
        ax.set_xlabel("lag a (steps)")
        ax.set_ylabel("β(a)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        series[f"{name}/beta_corrected"], series[f"{name}/beta_exact"] = est, exact
    ax = axes[1][2]
    for name in processes:
        ns = sorted(set(t["n"][i] for i in t.where(process=name)))
        errors = [max(abs(t["beta_hat"][i] - t["beta_exact"][i]) for i in t.where(process=name, n=n)) for n in ns]
        ax.loglog(ns, errors, marker="o", label=name)
        series[f"{name}/max_error"] = errors
    ax.set_xlabel("path length n (steps)")
    ax.set_ylabel("max over a = 1..10 of |β̂(a) − β(a)|")
    ax.set_title("the error against n", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    return fig, series


FIGURE = Figure(
    number="mixing", stem="theory_mixing_calibration", title="β-mixing estimates against the exact coefficients",
    caption="Assumption 4.2 (Data Sampling): the trajectory is β-mixing with an exponential rate: the estimators that the "
            "theory checks apply to learning trajectories, calibrated on processes whose β(a) is known.",
    thesis_line=6308,
    shows="the plug-in (finite chains) and bin-sweep extrapolated (AR(1)) estimates of β(a), a = 1..10, bias-corrected by the chain "
          "bootstrap, with its 95 % intervals (spreads on AR(1): DEVIATIONS T22) against the exact coefficients at the longest path, and "
          "the raw estimates' largest error against the path length.",
    runs=runs,
    draw=draw,
)
