"""The reference controller's run of a domain (`apibrm reference`: grid value iteration on the
pendulum and the car, LQR on the cart-pole), read by Fig. 5.14 and by the policy figures 5.6 and
5.11 beside the learned policies: policy_grid.csv is the greedy action on the same slice grid."""
from .online import budget
from .runs import RunSpec

# Nodes per state variable of grid value iteration (--quick, full); LQR takes none.
NODES = {"inverted_pendulum_online": ("41,41", "121,121"), "car_on_hill_online": ("41,41", "201,201")}


def run(config, quick):
    """The RunSpec of `apibrm reference experiments/configs/CONFIG.toml` with the figures' budgets."""
    nodes = NODES.get(config, (None, None))[0 if quick else 1]
    flags = ("--nodes", nodes) if nodes else ()
    key = config.replace("_online", "") + ".reference" + (f"_{nodes.replace(',', 'x')}" if nodes else "")
    return RunSpec(key, ("reference",), f"experiments/configs/{config}.toml", budget(config, quick), seed=1, flags=flags,
                   describe=f"apibrm reference {config}.toml" + (f" --nodes {nodes}" if nodes else ""))


def controller_name(folder):
    """The controller's kind as its manifest records it (grid_vi, lqr)."""
    return folder.manifest()["controller"]["kind"]
