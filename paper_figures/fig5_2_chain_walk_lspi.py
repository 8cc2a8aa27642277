"""Fig. 5.2: the 8-state chain walk solved by LSPI (Lagoudakis & Parr), from this project's LSPI on
the thesis' data (1, s, s² per action)."""
from figlib import chain_walk
from figlib.registry import Figure

FIGURE = Figure(
    number="5.2", stem="fig5_2_chain_walk_lspi", title="8-state chain walk, offline LSPI",
    caption="Chain walk (8-states) solved with LSPI (from [48]): Upper: state value function Qπ(s,π(s)) of the learned "
            "policy (LSPI - solid line; exact- dotted line). The values for action L are marked with o and for action R "
            "with x. Lower: Final policy (R action - dark/red shade; L action - light/blue shade; LSPI - top stripe; exact "
            "- bottom stripe)",
    thesis_line=7993,
    shows="LSPI (basis 1, s, s² per action, λ = 0.01) on the thesis' 1000 samples (50 episodes × 20 random actions), seed 1: "
          "Q̂ per action against the exact Q of its greedy policy, and the policy stripes; the thesis' figure is copied "
          "from Lagoudakis & Parr, this one is our run.",
    runs=chain_walk.runs,
    draw=lambda runs, f: chain_walk.draw(runs, f, "lspi", "LSPI"),
)
