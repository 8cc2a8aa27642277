"""fit_offline, the Q-hat it returns, model.json both ways and run(), against `apibrm run` / `evaluate`."""
import contextlib
import os

import numpy as np
import pytest

from conftest import read_csv, read_json

PENDULUM = {
    "experiment": {"name": "pendulum_py", "seed": 3},
    "domain": {"name": "inverted_pendulum"},
    "sampling": {"episodes": 40, "steps": 10},
    "kernel": {"sigma": 0.5},
    "svr": {"C": 10.0, "epsilon": 0.01},
    "api": {"iterations": 3},
    "evaluation": {"grid_low": [-0.5, -0.5], "grid_high": [0.5, 0.5], "grid_counts": [2, 2], "runs": 2, "max_steps": 200},
    "output": {"trajectory_steps": 100, "slice_low": [-1.5, -4.0], "slice_high": [1.5, 4.0], "slice_counts": [5, 5]},
}


@contextlib.contextmanager
def pushd(path):
    cwd = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(cwd)


def pendulum_toml(path):
    lines = []
    for section, keys in PENDULUM.items():
        lines.append(f"[{section}]")
        for k, v in keys.items():
            lines.append(f"{k} = " + (f'"{v}"' if isinstance(v, str) else str(v)))
    path.write_text("\n".join(lines) + "\n")
    return path


def arrays_of(path, domain):
    rows = read_csv(path)
    names = domain.state_names
    return {
        "states": np.array([[float(r[n]) for n in names] for r in rows]),
        "actions": np.array([int(r["action"]) for r in rows]),
        "rewards": np.array([float(r["reward"]) for r in rows]),
        "next_states": np.array([[float(r["next_" + n]) for n in names] for r in rows]),
        "terminals": np.array([int(r["terminal"]) for r in rows]),
    }


def test_fit_offline_on_a_transitions_csv_writes_the_cli_s_model_json(apibrm, cli, tmp_path):
    cli("run", "--out", "first")
    cli("run", "--set", 'sampling.transitions="first/transitions.csv"', "--out", "second")
    # the same path text as the CLI's config records, so the same config and config_hash
    with pushd(tmp_path):
        q = apibrm.fit_offline("first/transitions.csv")
        q.save("python_model.json")
    assert (tmp_path / "python_model.json").read_bytes() == (tmp_path / "second/model.json").read_bytes()
    assert [it["n_support"] for it in q.iterations][-1] == read_json(tmp_path / "second/manifest.json")["results"]["n_support_last"]


def test_fit_offline_on_arrays_gives_the_cli_s_q_hat(apibrm, cli, tmp_path):
    cli("run", pendulum_toml(tmp_path / "p.toml"), "--out", "run")
    d = apibrm.make_domain("inverted_pendulum")
    data = arrays_of(tmp_path / "run/transitions.csv", d)
    q = apibrm.fit_offline(data, PENDULUM)
    saved = apibrm.QHat.load(str(tmp_path / "run/model.json"))
    grid = np.array([[t, w] for t in np.linspace(-0.5, 0.5, 7) for w in np.linspace(-2, 2, 5)])
    assert np.array_equal(q.values(grid), saved.values(grid))
    assert np.array_equal(q.greedy(grid), saved.greedy(grid))
    assert np.array_equal(q.support, saved.support) and np.array_equal(q.alpha, saved.alpha) and q.bias == saved.bias
    assert q.values(grid).shape == (35, 3) and q.values(grid[0]).shape == (3,)
    assert q.greedy(grid).dtype.kind == "i"
    # threads do not change a number
    assert np.array_equal(apibrm.fit_offline(data, PENDULUM, threads=1).values(grid), q.values(grid))


def test_a_python_model_round_trips_through_apibrm_evaluate(apibrm, cli, tmp_path):
    cli("run", pendulum_toml(tmp_path / "p.toml"), "--out", "run")
    d = apibrm.make_domain("inverted_pendulum")
    q = apibrm.fit_offline(arrays_of(tmp_path / "run/transitions.csv", d), PENDULUM)
    q.save(str(tmp_path / "py.json"))
    cli("evaluate", "py.json", "--out", "eval_py")
    cli("evaluate", "run/model.json", "--out", "eval_cli")
    assert (tmp_path / "eval_py/evaluation.csv").read_text() == (tmp_path / "eval_cli/evaluation.csv").read_text()
    assert (tmp_path / "eval_cli/evaluation.csv").read_text() == (tmp_path / "run/evaluation.csv").read_text()
    back = apibrm.QHat.load(str(tmp_path / "py.json"))
    assert np.array_equal(back.alpha, q.alpha) and back.config_hash == q.config_hash


def test_run_returns_the_manifest_s_results(apibrm, cli, tmp_path):
    cli("run", "--seed", 4, "--out", "cli")
    results = apibrm.run(None, seed=4, out=str(tmp_path / "py"))
    manifest = read_json(tmp_path / "cli/manifest.json")["results"]
    assert results == manifest
    for name in ("q_values.csv", "iterations.csv", "model.json", "transitions.csv"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text()
    with pytest.raises(ValueError, match="already exists"):
        apibrm.run(None, seed=4, out=str(tmp_path / "py"))
    assert apibrm.run({"api": {"iterations": 2}}, seed=4)["learned_policy"]


def test_bad_transitions_and_configs(apibrm, cli, tmp_path):
    d = apibrm.make_domain("inverted_pendulum")
    good = {"states": np.zeros((3, 2)), "actions": np.array([0, 1, 2]), "rewards": np.zeros(3), "next_states": np.zeros((3, 2))}
    with pytest.raises(ValueError, match="states: shape \\(3, 3\\), 2 columns"):
        apibrm.fit_offline({**good, "states": np.zeros((3, 3))}, PENDULUM)
    with pytest.raises(ValueError, match="actions: dtype float64, integers are needed"):
        apibrm.fit_offline({**good, "actions": np.array([0.0, 1.0, 2.0])}, PENDULUM)
    with pytest.raises(ValueError, match="actions: row 2 is 3"):
        apibrm.fit_offline({**good, "actions": np.array([0, 1, 3])}, PENDULUM)
    with pytest.raises(ValueError, match="next_states: row 1 has a NaN"):
        apibrm.fit_offline({**good, "next_states": np.array([[0, 0], [np.nan, 0], [0, 0]])}, PENDULUM)
    with pytest.raises(ValueError, match="unknown key 'reward'"):
        apibrm.fit_offline({**good, "reward": np.zeros(3)}, PENDULUM)
    with pytest.raises(ValueError, match="rewards: length 2, 3 is needed"):
        apibrm.fit_offline({**good, "rewards": np.zeros(2)}, PENDULUM)
    # a config error carries the command line's message
    with pytest.raises(ValueError) as e:
        apibrm.run({"svr": {"C": -1}})
    p = cli("run", "--set", "svr.C=-1", ok=False)
    assert p.returncode == 2 and str(e.value) in p.stderr
    with pytest.raises(ValueError, match="fit_offline learns API-BRM-epsilon"):
        apibrm.fit_offline(good, {**PENDULUM, "experiment": {"algorithm": "lspi"}})
    with pytest.raises(ValueError, match="svr.bogus"):
        apibrm.fit_offline(good, {**PENDULUM, "svr": {"bogus": 1}})
    with pytest.raises(FileNotFoundError, match="missing.csv: no such file"):
        apibrm.fit_offline(str(tmp_path / "missing.csv"), PENDULUM)


def test_a_baseline_s_model_loads_and_acts_as_apibrm_simulate_model(apibrm, cli, tmp_path):
    cli("run", pendulum_toml(tmp_path / "p.toml"), "--set", 'experiment.algorithm="lspi"', "--out", "lspi")
    q = apibrm.QHat.load(str(tmp_path / "lspi/linear_model.json"))
    assert q.algorithm == "lspi" and q.support is None
    p = cli("simulate", "inverted_pendulum", "--model", "lspi/linear_model.json", "--steps", 15, "--state", "0.1,0", "--seed", 2)
    rows = [line.split(",") for line in p.stdout.splitlines()[1:]]
    d, rng, s = q.domain, apibrm.Rng(2), np.array([0.1, 0.0])
    for row in rows[:-1]:
        a = int(q.greedy(s))
        assert int(row[3]) == a
        s = d.step(s, a, rng).next_state
    with pytest.raises(ValueError, match="only API-BRM-epsilon's kernel Q-hat"):
        q.save(str(tmp_path / "x.json"))


def test_evaluate_gives_apibrm_evaluate_s_score(apibrm, cli, tmp_path):
    cli("run", pendulum_toml(tmp_path / "p.toml"), "--out", "run")
    cli("evaluate", "run/model.json", "--set", "evaluation.runs=3", "--seed", 9, "--out", "e")
    expected = read_json(tmp_path / "e/manifest.json")["results"]
    q = apibrm.QHat.load(str(tmp_path / "run/model.json"))
    r = q.evaluate(seed=9, evaluation={"runs": 3})
    assert {k: r[k] for k in expected} == expected
    rows = read_csv(tmp_path / "e/evaluation.csv")
    assert len(rows) == len(r["per_state"]["mean_return"]) == r["evaluation_states"]
    # the run's own score, from the model's seed and evaluation point
    assert q.evaluate()["score"] == read_json(tmp_path / "run/manifest.json")["results"]["score"]
    assert q.evaluate(threads=1)["score"] == q.evaluate(threads=2)["score"]
    with pytest.raises(ValueError, match="evaluation.bogus"):
        q.evaluate(evaluation={"bogus": 1})
