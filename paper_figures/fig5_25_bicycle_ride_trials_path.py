"""Fig. 5.25: the bicycle riding to the goal: Method-3 trials (upper) and the (x_b, y_b) path (lower)."""
from figlib import bicycle, online
from figlib.registry import Figure


def runs(quick):
    return {"growth": bicycle.growth_run("bicycle_ride_growth", quick),
            "online": online.runs("bicycle_ride_online", quick)["defaults"]}


FIGURE = Figure(
    number="5.25", stem="fig5_25_bicycle_ride_trials_path", title="bicycle riding, trials and the path to the goal",
    caption="Bike balancing and riding: (Upper A) States and actions in representative subsequences of learning trials. "
            "Each trial lasts 50s max (5000 steps) considered sufficient reach the goal. Using Method-3 (online-growth) "
            "with small perturbations of a fixed initial state S0 = (0,0,0,0,π/2) API−BRMε may learn a local optimal "
            "policy in a few episodes (50s of simulation time). (Lower) sketch of the trajectory (B zoom, C overall) in "
            "the time interval (0,500s) for the bicycle on the (xb,yb) plane controlled by the final policy",
    thesis_line=8739,
    shows="A: the first 50 s of experiments/configs/bicycle_ride_growth.toml (seed 1); B, C: the (x_b, y_b) path of the "
          "final policy of the 50 s Method-2 run (seed 1), acting on ψ_goal, with the goal at (1000, 0).",
    runs=runs,
    draw=lambda runs, f: bicycle.draw(runs, f, goal=(1000.0, 0.0)),
)
