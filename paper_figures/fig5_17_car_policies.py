"""Fig. 5.17: the car on the hill's greedy policy along online API-BRMε."""
from figlib import online, policies
from figlib.registry import Figure

FIGURE = Figure(
    number="5.17", stem="fig5_17_car_policies", title="car on the hill, policies along online API-BRMε",
    caption="Car on the Hill: representative subsequences of policy found by online API−BRMε using Method-2",
    thesis_line=8436,
    shows="the greedy acceleration over (p, dp/dt) of online API-BRMε's seed 1 at the snapshot times of "
          "experiments/configs/car_on_hill_online.toml and at the end, under the default readings (top) and the absorbing "
          "bias form (bottom); compare with Fig. 5.14's near-optimal policy and Fig. 5.15's LSPI.",
    runs=lambda quick: online.runs("car_on_hill_online", quick),
    draw=lambda runs, f: policies.draw(runs, f, "p", "p_dot", ["−a_m", "+a_m"]),
)
