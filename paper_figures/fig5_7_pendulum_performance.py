"""Fig. 5.7: the inverted pendulum's score and balancing time along online learning."""
from figlib import online, performance
from figlib.registry import Figure

FIGURE = Figure(
    number="5.7", stem="fig5_7_pendulum_performance", title="inverted pendulum, score and balancing along online learning",
    caption="Inverted pendulum: (left) average score of online API−BRMε with KP = 10 over a grid of initial states; "
            "(right) average balancing time over the same grid of initial states using Method-2",
    thesis_line=8148,
    shows="the score and the balancing steps (cap 3000, i.e. 300 s) of the greedy policy every 100 s, mean and 95 % "
          "band over 10 seeds under the default readings and 5 under each other reading (the absorbing bias form, the "
          "bootstrapped terminal), with online LSPI and Q-learning with experience replay on the same seeds "
          "(docs/RESULTS.md §5-6).",
    runs=lambda quick: online.runs("inverted_pendulum_online", quick, performance.PERFORMANCE_READINGS),
    draw=lambda runs, f: performance.draw(runs, f),
    headline=True,
)
