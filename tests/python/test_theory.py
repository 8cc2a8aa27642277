"""The theory checks from Python against `apibrm check ...` on the same input: identical printed numbers."""
import os

import numpy as np
import pytest

from conftest import g12, read_csv

RATE_TOML = "experiments/configs/checks/inverted_pendulum_rate.toml"


@pytest.fixture(scope="module")
def src():
    return os.environ.get("APIBRM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def ar1(n, phi, seed):
    rng = np.random.default_rng(seed)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    e = rng.standard_normal(n) * np.sqrt(1 - phi * phi)
    for t in range(1, n):
        x[t] = phi * x[t - 1] + e[t]
    return x


def write_path(path, columns, names):
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*columns):
            f.write(",".join(f"{v:.17g}" for v in row) + "\n")


def test_mixing_takes_the_episodes_of_a_run_s_transitions(apibrm, cli, tmp_path):
    cli("run", "--out", "run")
    table = read_csv(tmp_path / "run/transitions.csv")
    states = np.array([float(row["state"]) for row in table])
    episodes = [int(row["episode"]) for row in table]
    cli("check", "mixing", "--input", "run/transitions.csv", "--columns", "state", "--bootstrap", 0, "--max-lag", 4, "--out", "m")
    r = apibrm.mixing(states, max_lag=4, bootstrap=0, episodes=episodes)
    assert [row["beta_hat"] for row in read_csv(tmp_path / "m/mixing.csv")] == [g12(v) for v in r["beta_hat"]]
    assert r["segments"] == 50
    one = apibrm.mixing(states, max_lag=4, bootstrap=0)
    assert one["segments"] == 1 and one["beta_hat"][3] < r["beta_hat"][3]
    with pytest.raises(ValueError, match="episode labels"):
        apibrm.mixing(states, max_lag=4, bootstrap=0, episodes=episodes[:10])
    cli("check", "mixing", "--input", "run/transitions.csv", "--columns", "state", "--bootstrap", 50, "--max-lag", 4,
        "--test-rate", "0.8,0.12,1", "--out", "t")
    t = apibrm.mixing(states, max_lag=4, bootstrap=50, episodes=episodes, test_rate="0.8,0.12,1")
    fit = read_csv(tmp_path / "t/mixing_fit.csv")[0]
    assert fit["rate_test_p"] == g12(t["rate_test_p"]) and t["rate_test_p"] < 0.05  # beta(1) = 0.75 > 0.8 exp(-0.12)
    with pytest.raises(ValueError, match="test_rate"):
        apibrm.mixing(states, max_lag=4, bootstrap=0, test_rate="0.8,0.12,1")


@pytest.mark.parametrize("kind", ["ar1", "chain", "two_columns"])
def test_mixing_gives_check_mixing_s_tables(apibrm, cli, tmp_path, kind):
    if kind == "ar1":
        cols, names = [ar1(4000, 0.7, 1)], ["x"]
    elif kind == "chain":
        rng = np.random.default_rng(2)
        s = [0]
        for _ in range(3999):
            s.append(s[-1] if rng.random() < 0.8 else 1 - s[-1])
        cols, names = [np.array(s, dtype=float)], ["s"]
    else:
        cols, names = [ar1(3000, 0.5, 3), ar1(3000, 0.9, 4)], ["a", "b"]
    write_path(tmp_path / "path.csv", cols, names)
    cli("check", "mixing", "--input", "path.csv", "--bootstrap", 40, "--seed", 5, "--max-lag", 6, "--out", "m")
    path = cols[0] if len(cols) == 1 else np.column_stack(cols)
    r = apibrm.mixing(path, max_lag=6, bootstrap=40, seed=5)
    table = read_csv(tmp_path / "m/mixing.csv")
    assert [row["lag"] for row in table] == [str(a) for a in r["lag"]]
    for col in ("beta_hat", "ci_low", "ci_high", "beta_corrected"):
        assert [row[col] for row in table] == [g12(v) for v in r[col]], col
    fit = read_csv(tmp_path / "m/mixing_fit.csv")[0]
    for key in ("beta0", "beta1", "beta1_ci_low", "beta1_ci_high", "noise_floor"):
        assert fit[key] == ("" if r[key] is None else g12(r[key])), key
    for key in ("lags_used", "estimator", "bins", "n", "interval", "interval_kind", "memory"):
        assert fit[key] == str(r[key]), key
    if kind == "two_columns":  # a C-ordered array (copied) and a Fortran-ordered one (read in place) agree
        f = apibrm.mixing(np.asfortranarray(path), max_lag=6, bootstrap=40, seed=5)
        assert np.array_equal(f["beta_hat"], r["beta_hat"]) and np.array_equal(f["ci_high"], r["ci_high"])
        assert np.array_equal(apibrm.mixing(path, max_lag=6, bootstrap=40, seed=5, threads=1)["ci_low"], r["ci_low"])


def test_exact_beta(apibrm):
    assert apibrm.beta_ar1(0.8, 1)[0] == pytest.approx(0.386, abs=5e-4)
    P = np.array([[0.8, 0.2], [0.2, 0.8]])
    # a symmetric 2-state chain: beta(a) = |1 - 2p|^a / 2
    np.testing.assert_allclose(apibrm.beta_chain(P, 4), 0.5 * 0.6 ** np.arange(1, 5), rtol=1e-12)


def test_exact_residual_gives_run_s_iterations_table(apibrm, cli, tmp_path):
    cli("run", "--out", "r")
    last = read_csv(tmp_path / "r/iterations.csv")[-1]
    d = apibrm.make_domain("chain_walk")
    q = apibrm.QHat.load(str(tmp_path / "r/model.json"))
    names = d.action_names
    pi = np.zeros((len(last["policy_evaluated"]), d.num_actions))
    for s, letter in enumerate(last["policy_evaluated"]):
        pi[s, names.index(letter)] = 1.0
    r = apibrm.bellman_residual(d, q, policy=pi)
    assert g12(r["sup"]) == last["bellman_residual_sup"]
    table = q.values(np.arange(1, 9, dtype=float)[:, None])
    assert apibrm.bellman_residual(d, table, policy=pi)["sup"] == r["sup"]


def test_estimated_residual_and_rate_fit_give_check_rate_s(apibrm, cli, tmp_path, src):
    toml = os.path.join(src, RATE_TOML)
    cli("check", "rate", toml, "--n-min", 100, "--n-max", 200, "--reps", 2, "--points", 60, "--draws", 4, "--bootstrap", 200,
        "--out", "rate")
    rows = read_csv(tmp_path / "rate/rate.csv")
    d = apibrm.make_domain("inverted_pendulum")
    nu = apibrm.collect_transitions(d, 60, steps=300, seed=1 * 7919 + 17)
    residuals = []
    for row in rows:
        n, rep = int(row["n"]), int(row["rep"])
        seed = 1000 * n + rep + 1
        data = apibrm.collect_transitions(d, n, steps=300, seed=seed)
        q = apibrm.fit_offline(data, toml, seed=seed)
        e = apibrm.bellman_residual(d, q, policy="pi0", states=nu["states"], actions=nu["actions"], draws=4,
                                    seed=seed ^ 0x9e3779b97f4a7c15)
        assert e["l2"] == float(row["bellman_residual_l2"])  # rate.csv's numbers are exact
        assert e["l2_squared_half"] == float(row["bellman_residual_l2sq_half"])
        residuals.append(e["l2"])
    fit = {(r["quantity"], r["power"]): r for r in read_csv(tmp_path / "rate/rate_fit.csv")}[("bellman_residual_l2", "1")]
    s = apibrm.rate_fit([int(r["n"]) for r in rows], residuals, bootstrap=200, seed=7)
    assert (g12(s["slope"]), g12(s["ci_low"]), g12(s["ci_high"])) == (fit["slope"], fit["ci_low"], fit["ci_high"])


def test_capacity_gives_check_capacity_s_fit(apibrm, cli, tmp_path, src):
    toml = os.path.join(src, RATE_TOML)
    cli("check", "capacity", toml, "--n", 120, "--out", "cap")
    cli("check", "capacity", toml, "--n", 120, "--method", "window", "--replicates", 10, "--out", "win")
    d = apibrm.make_domain("inverted_pendulum")
    base, bellman = apibrm.capacity_grams(apibrm.collect_transitions(d, 120, steps=300, seed=1), toml)
    assert base.shape == (120, 120) and bellman.shape == (120, 120)
    for folder, method in (("cap", "effective-dimension"), ("win", "window")):
        fits = {r["kernel"]: r for r in read_csv(tmp_path / folder / "capacity_fit.csv")}
        for name, gram in (("base", base), ("bellman", bellman)):
            c = apibrm.capacity(gram, method=method, replicates=10, seed=1)
            row = fits[name]
            assert c["fit_method"] == method == row["fit_method"]
            assert (g12(c["alpha"]), g12(c["alpha_ci_low"]), g12(c["alpha_ci_high"])) == (row["alpha"], row["alpha_ci_low"], row["alpha_ci_high"])
            if method == "window":
                assert (str(c["window_first"]), str(c["window_last"]), g12(c["b"])) == (row["window_first"], row["window_last"], row["b"])
            else:
                assert (str(c["factor_rank"]), c["capacity_verdict"]) == (row["factor_rank"], row["capacity_verdict"])
        spectrum = [r for r in read_csv(tmp_path / folder / "capacity_spectrum.csv") if r["kernel"] == "base"]
        assert [r["eigenvalue"] for r in spectrum] == [g12(v) for v in apibrm.capacity(base, method=method, replicates=0)["spectrum"]]


def test_concentrability_gives_check_concentrability_s_table(apibrm, cli, tmp_path, src):
    toml = os.path.join(src, RATE_TOML)
    cli("check", "concentrability", toml, "--m-max", 2, "--trajectories", 300, "--nu-samples", 600, "--bins", "1,2,4",
        "--bootstrap", 30, "--out", "c")
    d = apibrm.make_domain("inverted_pendulum")
    nu = apibrm.uniform_transition_sample(d, 600, steps=300, seed=1 * 7919 + 29)
    mus = apibrm.propagate_distribution(d, "uniform", m_max=2, trajectories=300, seed=1 * 7919 + 31)
    r = apibrm.concentrability(mus, nu, bins=[1, 2, 4], bootstrap=30, nu_block=300, seed=1)
    table = read_csv(tmp_path / "c/concentrability.csv")
    assert [row["m"] for row in table] == [str(m) for m in r["m"]]
    assert [row["bins"] for row in table] == [str(b) for b in r["bins"]]
    assert [row["cells"] for row in table] == [str(c) for c in r["cells"]]
    for col in ("c_hat", "c_low", "c_high", "uncovered_mass", "mass"):
        assert [row[col] for row in table] == [g12(v) for v in r[col]], col


def test_theory_input_errors(apibrm):
    with pytest.raises(ValueError, match="path: shape \\(2, 3, 4\\)"):
        apibrm.mixing(np.zeros((2, 3, 4)))
    with pytest.raises(ValueError, match="path: dtype <U1"):
        apibrm.mixing(np.array(["a", "b"]))
    with pytest.raises(ValueError, match="path: row 1 has a NaN"):
        apibrm.mixing(np.array([0.0, np.nan] * 100))
    with pytest.raises(ValueError, match="--interval|interval"):
        apibrm.mixing(np.zeros(500), interval="normal")
    with pytest.raises(ValueError, match="P: row 0 is not a probability distribution"):
        apibrm.beta_chain(np.ones((2, 2)), 3)
    with pytest.raises(ValueError, match="phi = 1: must be in"):
        apibrm.beta_ar1(1.0)
    with pytest.raises(ValueError, match="rate_fit: no rows"):
        apibrm.rate_fit([], [])
    with pytest.raises(ValueError, match="gram: a square"):
        apibrm.capacity(np.zeros((4, 5)))
    with pytest.raises(ValueError, match="method = dense"):
        apibrm.capacity(np.eye(100), method="dense")
    with pytest.raises(ValueError, match="err: length 2, 3 is needed"):
        apibrm.rate_fit([1, 2, 3], [1.0, 2.0])
    d = apibrm.make_domain("inverted_pendulum")
    with pytest.raises(ValueError, match="states and actions"):
        apibrm.bellman_residual(d, None)
    with pytest.raises(ValueError, match="nu: a dict"):
        apibrm.concentrability({"features": np.zeros((3, 2)), "actions": np.zeros(3, dtype=int)}, [1, 2])
