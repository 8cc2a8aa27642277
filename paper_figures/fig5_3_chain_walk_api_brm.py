"""Fig. 5.3: the 8-state chain walk solved by offline API-BRMε (Method-1)."""
from figlib import chain_walk
from figlib.registry import Figure

FIGURE = Figure(
    number="5.3", stem="fig5_3_chain_walk_api_brm", title="8-state chain walk, offline API-BRMε (Method-1)",
    caption="(The caption is not in the thesis' text; line 8055:) \"we run API−BRMε using Method-1 (offline API−BRMε) "
            "collecting 1000 samples using random actions simulating 50 episodes of 20 steps and 4 PIs. Results are shown "
            "in fig. 5.3 confirming that the algorithm is able to find the correct solution.\"",
    thesis_line=8055,
    shows="offline API-BRMε (σ = 1, C = 1, ε = 0.01, K = 4, merged samples) on the same 1000 samples as Fig. 5.2, seed 1: "
          "Q̂ per action against the exact Q of its greedy policy, the policy stripes, and how often the optimal policy "
          "is found over the seeds of docs/RESULTS.md §1.",
    runs=chain_walk.runs,
    draw=lambda runs, f: chain_walk.draw(runs, f, "api_brm", "API-BRMε"),
    headline=True,
)
