"""Fig. 5.23: the bicycle balancing: Method-3 trials (upper) and the (x_b, y_b) path (lower)."""
from figlib import bicycle, online
from figlib.registry import Figure


def runs(quick):
    return {"growth": bicycle.growth_run("bicycle_balance_growth", quick),
            "online": online.runs("bicycle_balance_online", quick)["defaults"]}


FIGURE = Figure(
    number="5.23", stem="fig5_23_bicycle_balance_trials_path", title="bicycle balancing, trials and the path of the bicycle",
    caption="Bike balancing: (Upper A) States and actions in representative subsequences of learning trials. Each trial "
            "lasts 50s max (5000 steps) considered sufficient reach the goal. Using Method-3 (online-growth) with small "
            "perturbations of a fixed initial state S0 = (0,0,0,0,π/2) API−BRMε may learn a local optimal policy in a few "
            "episodes (50s of simulation time). (Lower) sketch of the trajectory (B zoom, C overall) in the time interval "
            "(0,500s) for the bicycle on the (xb,yb) plane controlled by the final policy",
    thesis_line=8709,
    shows="A: ω, dω/dt, θ, dθ/dt and the action of experiments/configs/bicycle_balance_growth.toml's first 50 s (seed 1); "
          "B, C: the (x_b, y_b) path of the final policy of the 50 s Method-2 run (seed 1) from (0, 0, 0, 0, π/2), until it "
          "falls or 500 s.",
    runs=runs,
    draw=lambda runs, f: bicycle.draw(runs, f),
)
