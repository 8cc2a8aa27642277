"""Fig. 5.11: slices of the cart-pole's greedy policy along online learning."""
from figlib import online, policies, reference
from figlib.registry import Figure

FIGURE = Figure(
    number="5.11", stem="fig5_11_cart_pole_policies", title="cart-pole, slices of the policies along online learning",
    caption="Cart pole: slices of representative subsequences of policy found by online API−BRMε using Method-2",
    thesis_line=8261,
    shows="the greedy force over (θ, dθ/dt) at x = dx/dt = 0 of online API-BRMε's seed 1 at the snapshot times of "
          "experiments/configs/cart_pole_online.toml and at the end, under the default readings (top) and the absorbing "
          "bias form (bottom); last column: the reference controller's policy (the LQR of the linearised cart-pole, apibrm reference) on the same grid.",
    runs=lambda quick: {**online.runs("cart_pole_online", quick), "reference": reference.run("cart_pole_online", quick)},
    draw=lambda runs, f: policies.draw(runs, f, "theta", "theta_dot", ["−10 N", "+10 N"]),
)
