"""Fig. 5.19: states and actions of the car on the hill's learning trials under Method-2 (online)."""
from figlib import online, trials
from figlib.online import seeds
from figlib.registry import Figure


def draw(runs, figure):
    return trials.draw({"run": seeds(runs["defaults"])[0]}, figure, "run", ["p", "p_dot"], ["−a_m", "+a_m"], 50,
                       "Method-2, seed 1")


FIGURE = Figure(
    number="5.19", stem="fig5_19_car_trials_online", title="car on the hill, trials of Method-2 (online)",
    caption="Car on the Hill: States and actions in representative subsequences of learning trials. Each trial lasts 3s "
            "max (30 steps) considered sufficient to reach the goal. Using Method-3 (online) with small perturbations of a "
            "fixed initial state S0 = (−0.5,0) API−BRMε may learn a local optimal policy in a few episodes (50s of "
            "simulation time).",
    thesis_line=8468,
    shows="p, dp/dt and the acceleration of every learning transition of online API-BRMε (Method-2, "
          "experiments/configs/car_on_hill_online.toml: trials of at most 30 steps), seed 1, over the first 50 s. The "
          "caption's \"Method-3 (online)\" is read as Method-2 (online without growth); Fig. 5.20 is Method-3.",
    runs=lambda quick: {"defaults": online.runs("car_on_hill_online", quick)["defaults"]},
    draw=draw,
)
