"""Fig. 5.12: the cart-pole's score and balancing time along online learning."""
from figlib import online, performance
from figlib.registry import Figure

FIGURE = Figure(
    number="5.12", stem="fig5_12_cart_pole_performance", title="cart-pole, score and balancing along online learning",
    caption="Cart pole: (left) average score of online API−BRMε with KP = 10 over a grid of initial states using Method-2; "
            "(right) average balancing time over the same grid of initial states using Method-2",
    thesis_line=8286,
    shows="the score and the balancing steps (cap 3000 = 60 s) of the greedy policy along online learning, mean and 95 % "
          "band over 10 seeds under the default readings and 5 under each other reading (the absorbing bias form, the "
          "bootstrapped terminal), with online LSPI and Q-learning with experience replay on the same seeds "
          "(docs/RESULTS.md §5-6).",
    runs=lambda quick: online.runs("cart_pole_online", quick, performance.PERFORMANCE_READINGS),
    draw=lambda runs, f: performance.draw(runs, f),
)
