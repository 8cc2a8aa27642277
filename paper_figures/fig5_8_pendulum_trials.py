"""Fig. 5.8: states and actions of the inverted pendulum's learning trials under Method-3 (online growth)."""
from figlib import trials
from figlib.registry import Figure
from figlib.runs import seed1_run


def runs(quick):
    return {"growth": seed1_run("inverted_pendulum_growth", quick,
                                 ("online.steps=1500", "evaluation.every=500", "evaluation.runs=1", "evaluation.max_steps=300"))}


FIGURE = Figure(
    number="5.8", stem="fig5_8_pendulum_trials", title="inverted pendulum, trials of Method-3 (online growth) from (0, 0)",
    caption="(The caption is not in the thesis' text; line 8143:) \"In fig. 5.8 we report states and actions in "
            "subsequences of learning trials. Each trial lasts 30s max considered as the minimum balancing to reach. Using "
            "Method-3 (online growth) with a fixed initial state S0 = (0,0) an optimal local approximation can be found in "
            "less then 30s of simulation time.\"",
    thesis_line=8143,
    shows="θ, dθ/dt and the force of every learning transition of experiments/configs/inverted_pendulum_growth.toml, seed 1, "
          "over the first 120 s (trials of at most 30 s from (0, 0), the data grown every 30 s).",
    runs=runs,
    draw=lambda runs, f: trials.draw(runs, f, "growth", ["theta", "theta_dot"], ["−50 N", "0 N", "+50 N"], 120,
                                     "Method-3, seed 1"),
)
