"""Fig. 5.14: the car on the hill: the hill's shape and a near-optimal policy (the reference
controller: value iteration on a grid of the car's state, `apibrm reference`)."""
import math

from figlib import panels, reference
from figlib.registry import Figure
from figlib.style import new_figure


def runs(quick):
    return {"reference": reference.run("car_on_hill_online", quick)}


def hill(p):
    """H(p) of thesis eq. (5.3)'s region (line 8265; as core/domains/car_on_hill)."""
    return p * p + p if p < 0 else p / math.sqrt(1 + 5 * p * p)


def draw(runs, figure):
    fig, axes = new_figure(figure, 1, 2)
    ps = [-1 + 2 * k / 400 for k in range(401)]
    hs = [hill(p) for p in ps]
    ax = axes[0][0]
    ax.plot(ps, hs, color="#333333")
    ax.plot([-0.5], [hill(-0.5)], "o", color="#c8443a", label="start of the trajectory (−0.5, 0)")
    ax.set_xlabel("position p (m)")
    ax.set_ylabel("height H(p) (m)")
    ax.set_title("the hill; the goal is p > 1 with |dp/dt| ≤ 3", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    table = runs["reference"].table("policy_grid.csv")
    panels.grid_map(axes[0][1], table, "greedy", "p", "p_dot", discrete_actions=2)
    panels.action_legend(axes[0][1], ["−4 (a = −a_m)", "+4 (a = +a_m)"])
    nodes = "×".join(str(int(round(len(set(table[c]))))) for c in ("p", "p_dot"))
    kind = reference.controller_name(runs["reference"])
    axes[0][1].set_title(f"near-optimal policy: {kind} (apibrm reference), drawn on a {nodes} grid", fontsize=10)
    return fig, {"hill": hs, "reference_policy": table["greedy"]}


FIGURE = Figure(
    number="5.14", stem="fig5_14_car_hill_reference", title="car on the hill, the hill and a near-optimal policy",
    caption="Car on the Hill: shape of the hill (left), near optimal policy π(p, ṗ) (black a =−am,white a =+am, grey "
            "equally good) from [19]",
    thesis_line=8390,
    shows="the hill H(p) (left) and the greedy policy of value iteration on a 201 × 201 grid of (p, dp/dt) with "
          "multilinear interpolation (apibrm reference; --quick: 41 × 41) (right), blue −a_m, red +a_m; ties are not "
          "shown apart.",
    runs=runs,
    draw=draw,
)
