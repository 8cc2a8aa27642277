"""Fig. 5.20: states and actions of the car on the hill's learning trials under Method-3 (online growth)."""
from figlib import trials
from figlib.registry import Figure
from figlib.runs import seed1_run


def runs(quick):
    return {"growth": seed1_run("car_on_hill_growth", quick,
                                 ("online.steps=400", "evaluation.every=200", "evaluation.runs=1"))}


FIGURE = Figure(
    number="5.20", stem="fig5_20_car_trials_growth", title="car on the hill, trials of Method-3 (online growth)",
    caption="Car on the Hill: States and actions in representative subsequences of learning trials. Each trial lasts 8s "
            "max (80 steps) considered sufficient to reach the goal. Using Method-3 (online-growth) with small "
            "perturbations of a fixed initial state S0 = (−0.5,0) API−BRMε may learn a local optimal policy in a few "
            "episodes (30s of simulation time).",
    thesis_line=8475,
    shows="p, dp/dt and the acceleration of every learning transition of experiments/configs/car_on_hill_growth.toml "
          "(trials of at most 80 steps from near (−0.5, 0)), seed 1, over the first 30 s.",
    runs=runs,
    draw=lambda runs, f: trials.draw(runs, f, "growth", ["p", "p_dot"], ["−a_m", "+a_m"], 30, "Method-3, seed 1"),
)
