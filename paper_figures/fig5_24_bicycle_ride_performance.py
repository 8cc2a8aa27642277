"""Fig. 5.24: the bicycle riding to the goal: the score and the balancing time along online API-BRMε."""
from figlib import online, performance
from figlib.registry import Figure

FIGURE = Figure(
    number="5.24", stem="fig5_24_bicycle_ride_performance", title="bicycle riding, performance along online learning",
    caption="Bike balancing and riding: performance of online API−BRMε with KP = 10 using Method-2",
    thesis_line=8721,
    shows="the score and the balancing steps (cap 5000 = 50 s) every 10 s over the first 50 s of the thesis' 500 s, mean "
          "and 95 % band over 10 seeds (defaults) and 5 under each other reading (bias absorbing, terminal "
          "bootstrapped), with online LSPI (linear Q-learning diverges here, "
          "docs/RESULTS.md §6).",
    runs=lambda quick: online.runs("bicycle_ride_online", quick, performance.PERFORMANCE_READINGS),
    draw=lambda runs, f: performance.draw(runs, f, second_label="balancing steps (cap 5000 = 50 s)", baselines=("lspi",)),
)
