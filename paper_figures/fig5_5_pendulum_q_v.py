"""Fig. 5.5: the inverted pendulum's Q̂ and V̂ after online API-BRMε (Method-2)."""
from figlib import online, surfaces
from figlib.registry import Figure

FIGURE = Figure(
    number="5.5", stem="fig5_5_pendulum_q_v", title="inverted pendulum, Q̂ and V̂ of online API-BRMε",
    caption="Inverted pendulum: approximate suboptimal Q and V value function found by API−BRMε",
    thesis_line=8124,
    shows="Q̂(θ, dθ/dt, a) for the three forces and V̂ = max_a Q̂ on the state grid at the end of online learning (1000 s; --quick: 210 s) "
          "(experiments/configs/inverted_pendulum_online.toml, seed 1), as maps instead of the thesis' surfaces; top row "
          "under the default readings, bottom row under the absorbing bias form (svr.bias_coefficient = absorbing).",
    runs=lambda quick: online.runs("inverted_pendulum_online", quick),
    draw=lambda runs, f: surfaces.draw(runs, f, "theta", "theta_dot"),
)
