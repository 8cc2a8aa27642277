"""Figs. 5.2 and 5.3 share their runs and layout: one comparison on the thesis' 8-state chain-walk
data (experiments/configs/chain_walk_8.toml), API-BRMε and LSPI on the same samples, seed 1 drawn,
the optimal-policy count over the seeds of docs/RESULTS.md §1 (20) written on the figure."""
from . import panels
from .runs import RunSpec
from .style import new_figure


def runs(quick):
    seeds = "1-3" if quick else "1-20"
    return {"compare": RunSpec(f"chain_walk_8.compare", ("compare",), "experiments/configs/chain_walk_8.toml",
                               flags=("--algorithms", "api_brm,lspi", "--seeds", seeds),
                               describe=f"apibrm compare chain_walk_8.toml --algorithms api_brm,lspi --seeds {seeds}")}


def draw(runs, figure, algorithm, method):
    compare = runs["compare"]
    fig, axes = new_figure(figure, 2, 1, gridspec_kw={"height_ratios": [4, 1]})
    table = compare.sub(f"runs/{algorithm}-seed1").table("q_values.csv")
    series = panels.chain_walk(axes[0][0], axes[1][0], table, method)
    rows = compare.table("comparison.csv")
    mine = rows.where(algorithm=algorithm)
    found = sum(1 for i in mine if rows["optimal"][i] == 1.0)
    axes[0][0].set_title(f"seed 1; over {len(mine)} seeds on the same data, {method} finds the optimal policy RRRRLLLL "
                         f"on {found}/{len(mine)}", fontsize=10)
    series["optimal_per_seed"] = [rows["optimal"][i] for i in mine]
    return fig, series
