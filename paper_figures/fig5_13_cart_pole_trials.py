"""Fig. 5.13: states and actions of the cart-pole's learning trials under Method-3 (online growth)."""
from figlib import trials
from figlib.registry import Figure
from figlib.runs import seed1_run


def runs(quick):
    return {"growth": seed1_run("cart_pole_growth", quick,
                                 ("online.steps=1500", "evaluation.every=500", "evaluation.runs=1", "evaluation.max_steps=300"))}


FIGURE = Figure(
    number="5.13", stem="fig5_13_cart_pole_trials", title="cart-pole, trials of Method-3 (online growth) from (0, 0, 0, 0)",
    caption="Cart pole: States and actions in representative subsequences of learning trials. Each trial lasts 10s max "
            "considered as the minimum balancing to reach. Using Method-3 (online growth) with a fixed initial state "
            "S0 = (0,0,0,0) API−BRMε learns a local optimal policy in a few episodes (20s of simulation time).",
    thesis_line=8379,
    shows="θ, dθ/dt, x, dx/dt and the force of every learning transition of experiments/configs/cart_pole_growth.toml, "
          "seed 1, over the first 30 s.",
    runs=runs,
    draw=lambda runs, f: trials.draw(runs, f, "growth", ["theta", "theta_dot", "x", "x_dot"], ["−10 N", "+10 N"], 30,
                                     "Method-3, seed 1"),
)
