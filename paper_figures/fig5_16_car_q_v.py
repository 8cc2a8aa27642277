"""Fig. 5.16: the car on the hill's Q̂ and V̂ after online API-BRMε (Method-2)."""
from figlib import online, surfaces
from figlib.registry import Figure

FIGURE = Figure(
    number="5.16", stem="fig5_16_car_q_v", title="car on the hill, Q̂ and V̂ of online API-BRMε",
    caption="Car on the Hill: approximate suboptimal Q and V value function found by online API−BRMε using Method-2",
    thesis_line=8407,
    shows="Q̂ for the two accelerations and V̂ over (p, dp/dt) at the end of online learning "
          "(experiments/configs/car_on_hill_online.toml, seed 1); top row under the default readings, bottom row under "
          "the absorbing bias form.",
    runs=lambda quick: online.runs("car_on_hill_online", quick),
    draw=lambda runs, f: surfaces.draw(runs, f, "p", "p_dot"),
)
