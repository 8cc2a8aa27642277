"""Fig. 5.22: the bicycle balancing: the score and the balancing time along online API-BRMε."""
from figlib import online, performance
from figlib.registry import Figure

FIGURE = Figure(
    number="5.22", stem="fig5_22_bicycle_balance_performance", title="bicycle balancing, performance along online learning",
    caption="Bike balancing: performance of online API−BRMε with KP = 10 using Method-2",
    thesis_line=8675,
    shows="the score and the balancing steps (cap 5000 = 50 s) of the greedy policy every 10 s over the first 50 s of the "
          "thesis' 500 s (the full runs do not fit this machine: docs/REFERENCE.md), mean and 95 % band over 10 seeds "
          "(defaults) and 5 under each other reading (bias absorbing, terminal bootstrapped), with online LSPI and "
          "Q-learning on the same seeds.",
    runs=lambda quick: online.runs("bicycle_balance_online", quick, performance.PERFORMANCE_READINGS),
    draw=lambda runs, f: performance.draw(runs, f, second_label="balancing steps (cap 5000 = 50 s)"),
)
