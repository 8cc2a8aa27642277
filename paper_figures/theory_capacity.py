"""Theory figure: the effective dimension of the Gram matrices and the capacity α (`apibrm check capacity`)."""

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
    dims = runs["capacity"].table("capacity_dimension.csv")
    fig, axes = new_figure(figure, 1, 2)
    series = {}
    colours = {"base": "#1f4e96", "bellman": "#c8443a"}
    ax = axes[0][0]
    for kernel, colour in colours.items():
        f = fits.where(kernel=kernel)[0]
        sizes = sorted({int(dims["sample_points"][r]) for r in dims.where(kernel=kernel)})
        for points in sizes:
            rows = [r for r in dims.where(kernel=kernel) if int(dims["sample_points"][r]) == points]
            lam = [dims["dimension_lambda"][r] for r in rows]
            full = points == int(fits["size"][f])
            label = (f"{kernel}, n = {points}: α = {fits['alpha'][f]:.3f} [{fits['alpha_ci_low'][f]:.3f}, {fits['alpha_ci_high'][f]:.3f}]"
                     if full else f"{kernel}, n = {points}")
            ax.loglog(lam, [dims["effective_dimension"][r] for r in rows], "o-" if full else ".--", color=colour,
                      alpha=1.0 if full else 0.5, label=label)
            series[f"{kernel}_{points}"] = [dims["effective_dimension"][r] for r in rows]
        ax.text(0.02, 0.04 if kernel == "base" else 0.11, f"{kernel}: α over n/16, n/4, n = {fits['alpha_sixteenth'][f]:.3f}, "
                f"{fits['alpha_quarter'][f]:.3f}, {fits['alpha'][f]:.3f}: {fits['capacity_verdict'][f]}", transform=ax.transAxes, fontsize=7, color=colour)
    ax.set_xlabel("λ (each sample's range: log n/n to 10 log n/n)")
    ax.set_ylabel("effective dimension N(λ) = tr K(K + nλ)⁻¹")
    ax.set_title("the slope of N(λ) is α", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    ax = axes[0][1]
    for kernel, colour in colours.items():
        rows = spectrum.where(kernel=kernel)
        keep = [(spectrum["i"][r], spectrum["eigenvalue"][r]) for r in rows if spectrum["eigenvalue"][r] > 0]
        ax.loglog([a for a, _ in keep], [b for _, b in keep], ".", color=colour, label=f"{kernel} kernel")
    ax.set_xlabel("index i")
    ax.set_ylabel("eigenvalue μ_i of K/n (pivoted Cholesky factor)")
    ax.set_title(f"n = {int(fits['size'][fits.where(kernel='base')[0]])}", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return fig, series


FIGURE = Figure(
    number="capacity", stem="theory_capacity", title="Effective dimension and the capacity exponent α",
    caption="Assumption 4.3 (Function Space Capacity), the capacity condition of the rate theorems: the eigenvalues of the kernel's integral operator "
            "decay as i^(−1/α), equivalently the effective dimension grows as N(λ) ∝ λ^(−α).",
    thesis_line=6343,
    shows="the effective dimension N(λ) of the base kernel's and the Bellman kernel's Gram matrix on pendulum data over the check's "
          "range for n, n/4 and n/16 points, α with its block-jackknife interval and the verdict, and the factor's spectrum.",
    runs=runs,
    draw=draw,
)
