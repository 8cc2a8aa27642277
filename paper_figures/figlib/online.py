"""The online (Method-2) comparisons behind the performance, policy, value and trial figures of a
continuous domain: one `apibrm compare` of API-BRMε and the online baselines under the default
readings, one of API-BRMε under the other bias form (svr.bias_coefficient = absorbing, the reading
that changes the pendulum's and the cart-pole's verdicts, docs/RESULTS.md §5) and, for the
performance figures, one under the other terminal treatment (api.terminal = bootstrap, the reading
that breaks the balancing tasks and the car's trajectory, RESULTS §5). Seed 1 is the representative
run; the bands use the seeds of docs/RESULTS.md (10 under the defaults, 5 under another reading, as
the readings matrix)."""
import os

from .runs import RunSpec

# The small versions (--quick): a short online budget and a light evaluation, per config.
QUICK = {
    "inverted_pendulum_online": ("online.steps=2100", "online.explore_end_step=800", "evaluation.every=700",
                                 "evaluation.runs=1", "evaluation.max_steps=300"),
    "cart_pole_online": ("online.steps=1500", "online.explore_end_step=1000", "evaluation.every=500", "evaluation.runs=1",
                         "evaluation.max_steps=300"),
    "car_on_hill_online": ("online.steps=600", "online.explore_end_step=400", "evaluation.every=200", "evaluation.runs=1"),
    "bicycle_balance_online": ("online.steps=600", "online.explore_end_step=300", "evaluation.every=300", "evaluation.runs=1",
                               "evaluation.max_steps=500"),
    "bicycle_ride_online": ("online.steps=600", "online.explore_end_step=300", "evaluation.every=300", "evaluation.runs=1",
                            "evaluation.max_steps=500"),
}
# The full versions where the shipped config is not what docs/RESULTS.md ran: the bicycle at the
# 50 s budget of its recorded rows (the 500 s runs do not fit this machine, REFERENCE.md), scored
# every 10 s instead of only at the end.
FULL = {
    "bicycle_balance_online": ("online.steps=5000", "online.explore_end_step=2000", "evaluation.every=1000"),
    "bicycle_ride_online": ("online.steps=5000", "online.explore_end_step=2000", "evaluation.every=1000"),
}
BASELINES = {"bicycle_ride_online": "api_brm,lspi"}  # linear Q-learning diverges there (RESULTS §6)


# The readings other than the defaults that a figure may draw: the --set that selects each.
READINGS = {"bias_absorbing": "svr.bias_coefficient=absorbing", "terminal_bootstrap": "api.terminal=bootstrap"}


def budget(config, quick):
    """The --set overrides of a config's runs: QUICK under --quick, else FULL (mostly none)."""
    return QUICK[config] if quick else FULL.get(config, ())


def runs(config, quick, readings=("bias_absorbing",)):
    """{"defaults": the comparison with the baselines, and one API-BRMε comparison per reading}."""
    sets = budget(config, quick)
    path = f"experiments/configs/{config}.toml"
    algorithms = BASELINES.get(config, "api_brm,lspi,q_learning")
    seeds, other_seeds = ("1-2", "1-2") if quick else ("1-10", "1-5")
    out = {"defaults": RunSpec(f"{config}.compare", ("compare",), path, sets, flags=("--algorithms", algorithms, "--seeds", seeds),
                               describe=f"apibrm compare {config}.toml --algorithms {algorithms} --seeds {seeds}")}
    for reading in readings:
        out[reading] = RunSpec(f"{config}.{reading}.compare", ("compare",), path, sets + (READINGS[reading],),
                               flags=("--algorithms", "api_brm", "--seeds", other_seeds),
                               describe=f"apibrm compare {config}.toml --set {READINGS[reading]} --seeds {other_seeds}")
    return out


def seeds(folder, algorithm="api_brm"):
    """The run folders of one algorithm inside a comparison, in seed order."""
    runs = os.path.join(folder.path, "runs")
    if not os.path.isdir(runs):
        raise FileNotFoundError(f"{folder.path}: not a comparison folder (no runs/)")
    subs = sorted((n for n in os.listdir(runs) if n.startswith(algorithm + "-seed")), key=lambda n: int(n.split("seed")[1]))
    return [folder.sub(f"runs/{n}") for n in subs]
