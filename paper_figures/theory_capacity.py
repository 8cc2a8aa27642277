"""Theory figure: the eigenvalue decay of the Gram matrices and the fitted capacity α (`apibrm check capacity`)."""
import math

from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure


def runs(quick):
    sets = ("sampling.episodes=20",) if quick else ()
    return {"capacity": RunSpec("pendulum_capacity" + (".quick" if quick else ""), ("check", "capacity"),
                                "experiments/configs/checks/inverted_pendulum_rate.toml", sets,
                                describe="apibrm check capacity inverted_pendulum_rate.toml")}


def draw(runs, figure):
    spectrum, fits = runs["capacity"].table("capacity_spectrum.csv"), runs["capacity"].table("capacity_fit.csv")
    fig, axes = new_figure(figure, 1, 2)
    series = {}
    for ax, kernel in ((axes[0][0], "base"), (axes[0][1], "bellman")):
        rows = spectrum.where(kernel=kernel)
        i = [spectrum["i"][r] for r in rows]
        lam = [spectrum["eigenvalue"][r] for r in rows]
        keep = [(a, b) for a, b in zip(i, lam) if b > 0]
        ax.loglog([a for a, _ in keep], [b for _, b in keep], ".", color="#1f4e96", label="eigenvalues of K/n")
        f = fits.where(kernel=kernel)[0]
        first, last, b = int(fits["window_first"][f]), int(fits["window_last"][f]), fits["b"][f]
        window = [(a, v) for a, v in keep if first <= a <= last]
        if window:
            # the line of slope −b through the window's points in the least-squares sense (its intercept)
            c = sum(math.log(v) + b * math.log(a) for a, v in window) / len(window)
            xs = [a for a, _ in window]
            ax.loglog(xs, [math.exp(c) * x ** (-b) for x in xs], "-", color="#c8443a", lw=2,
                      label=f"fit λ_i ~ i^−{b:.2f} on i = {first}..{last}: α = 1/b = {fits['alpha'][f]:.3f} "
                            f"[{fits['alpha_ci_low'][f]:.3f}, {fits['alpha_ci_high'][f]:.3f}]")
        ax.set_xlabel("index i")
        ax.set_ylabel("eigenvalue λ_i")
        ax.set_title(f"{kernel} kernel, n = {int(fits['size'][f])}", fontsize=10)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, which="both")
        series[kernel] = lam
    return fig, series


FIGURE = Figure(
    number="capacity", stem="theory_capacity", title="Gram eigenvalue decay and the capacity exponent α",
    caption="Assumption 4.3 (Function Space Capacity), the capacity condition of the rate theorems: the eigenvalues of the kernel's integral operator "
            "decay as i^(−1/α).",
    thesis_line=6343,
    shows="the spectrum of the base kernel's and the Bellman kernel's Gram matrix on pendulum data, with the power law "
          "fitted over the documented window and α with its half-sample interval.",
    runs=runs,
    draw=draw,
)
