"""Theory figure: Theorem 4.3's error-propagation bound against the measured loss over K (`apibrm check bound`)."""
from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure


def runs(quick):
    return {"bound": RunSpec("chain_walk_bound", ("check", "bound"), "experiments/configs/chain_walk_8.toml",
                             flags=("--max-k", "10"), describe="apibrm check bound chain_walk_8.toml --max-k 10")}


def draw(runs, figure):
    t = runs["bound"].table("bound.csv")
    fig, axes = new_figure(figure, 1, 2)
    ax = axes[0][0]
    ax.plot(t["K"], t["loss"], "o-", color="#1f4e96", label="measured loss ‖Q* − Q^π_K‖₁,ρ (exact; 0 is drawn at 0)")
    ax.plot(t["K"], t["rhs_fms"], "s--", color="#c8443a", label="bound, Farahmand-Munos-Szepesvári form")
    ax.plot(t["K"], t["rhs_thesis"], "^:", color="#2a8a4a", label="bound, the thesis' printed form")
    ax.set_yscale("symlog", linthresh=1e-3)  # the loss reaches exactly 0 once the optimal policy is found
    ax.set_xlabel("policy iterations K")
    ax.set_ylabel("loss and bound (return units)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    ax = axes[0][1]
    ax.plot(t["K"], t["residual_part_fms"], "s--", color="#c8443a", label="residual part (FMS form)")
    ax.plot(t["K"], t["residual_part_thesis"], "^:", color="#2a8a4a", label="residual part (thesis form)")
    ax.plot(t["K"], t["horizon_part"], "k-", label="γ^K horizon part")
    ax.set_xlabel("policy iterations K")
    ax.set_ylabel("the bound's two parts")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return fig, {"loss": t["loss"], "rhs_fms": t["rhs_fms"], "rhs_thesis": t["rhs_thesis"]}


FIGURE = Figure(
    number="bound", stem="theory_bound", title="Theorem 4.3's bound against the measured loss on the chain walk",
    caption="Theorem 4.3 (error propagation): the loss of API after K iterations is bounded by the concentrability-"
            "weighted Bellman residuals plus a γ^K term.",
    thesis_line=6528,
    shows="the exact loss of API-BRMε's K-th policy on the 8-state chain walk against the bound in both forms, with the "
          "exact concentrability and residuals (`apibrm check bound`), and the bound's residual and horizon parts.",
    runs=runs,
    draw=draw,
)
