"""Fig. 5.10: slices of the cart-pole's Q̂ and V̂ after online API-BRMε (Method-2)."""
from figlib import online, surfaces
from figlib.registry import Figure

FIGURE = Figure(
    number="5.10", stem="fig5_10_cart_pole_q_v", title="cart-pole, slices of Q̂ and V̂ of online API-BRMε",
    caption="Cart pole: slices of approximate suboptimal Q and V value function found by online API−BRMε using Method-2",
    thesis_line=8230,
    shows="Q̂ for the two forces and V̂ over (θ, dθ/dt) at x = dx/dt = 0 at the end of online learning "
          "(experiments/configs/cart_pole_online.toml, seed 1); top row under the default readings, bottom row under the "
          "absorbing bias form (svr.bias_coefficient = absorbing).",
    runs=lambda quick: online.runs("cart_pole_online", quick),
    draw=lambda runs, f: surfaces.draw(runs, f, "theta", "theta_dot"),
)
