"""Theory figure: the concentrability coefficients c(m) against m (`apibrm check concentrability`)."""
from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure


def runs(quick):
    flags = ("--m-max", "10", "--trajectories", "500", "--nu-samples", "2000") if quick else \
        ("--m-max", "50", "--trajectories", "5000", "--nu-samples", "20000")
    return {"conc": RunSpec(f"pendulum_concentrability.{flags[1]}", ("check", "concentrability"),
                            "experiments/configs/checks/inverted_pendulum_rate.toml", flags=flags,
                            describe="apibrm check concentrability inverted_pendulum_rate.toml " + " ".join(flags))}


def draw(runs, figure):
    t = runs["conc"].table("concentrability.csv")
    fig, axes = new_figure(figure, 1, 2)
    series = {}
    for bins in sorted(set(t["bins"])):
        rows = t.where(bins=bins)
        ms = [t["m"][i] for i in rows]
        c = [t["c_hat"][i] for i in rows]
        axes[0][0].plot(ms, c, marker="o", ms=3, label=f"{int(bins)} bins per variable")
        axes[0][1].plot(ms, [t["uncovered_mass"][i] for i in rows], marker="o", ms=3, label=f"{int(bins)} bins per variable")
        series[f"bins{int(bins)}/c_hat"] = c
    axes[0][0].set_ylabel("ĉ(m) = ‖d(ρP^m)/dν‖₂,ν (a lower bound)")
    axes[0][1].set_ylabel("mass of ρP^m in cells ν does not reach")
    for ax in axes[0]:
        ax.set_xlabel("steps m under the policy")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0][0].set_yscale("log")
    return fig, series


FIGURE = Figure(
    number="concentrability", stem="theory_concentrability", title="concentrability coefficients on the inverted pendulum",
    caption="Definition 4.2 and the concentrability coefficients of Theorem 4.3: the future-state distributions ρP^m stay absolutely "
            "continuous with respect to the data distribution ν, with c(m) summable against γ^m.",
    thesis_line=6499,
    shows="histogram estimates of c(m) for the uniform behaviour on the pendulum, for several bin counts, and the mass "
          "of ρP^m that the data never covers (where c(m) is infinite).",
    runs=runs,
    draw=draw,
)
