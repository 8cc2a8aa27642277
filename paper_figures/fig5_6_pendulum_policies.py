"""Fig. 5.6: snapshots of the inverted pendulum's greedy policy along online learning."""
from figlib import online, policies, reference
from figlib.registry import Figure

FIGURE = Figure(
    number="5.6", stem="fig5_6_pendulum_policies", title="inverted pendulum, policies along online learning",
    caption="(The caption is not in the thesis' text; line 8129:) \"fig. 5.6 shows a subsequence of policies found during "
            "representative run taken after simulation times t = 10s,50s,200s,1000s.\"",
    thesis_line=8129,
    shows="the greedy action over (θ, dθ/dt) of online API-BRMε's seed 1 after 10, 50 and 200 s and at the end (1000 s; "
          "--quick: 210 s), under the default readings (top) and the absorbing bias form (bottom); last column: the reference controller's policy (grid value iteration on 121 × 121 nodes, apibrm reference) on the same grid.",
    runs=lambda quick: {**online.runs("inverted_pendulum_online", quick), "reference": reference.run("inverted_pendulum_online", quick)},
    draw=lambda runs, f: policies.draw(runs, f, "theta", "theta_dot", ["−50 N", "0 N", "+50 N"]),
    headline=True,
)
