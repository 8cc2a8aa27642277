"""svr_fit against `apibrm svr` (LIBSVM's flags) and IncrementalSvr against svr_fit (incremental equals batch)."""
import numpy as np
import pytest


def data(n=60, seed=3):
    rng = np.random.default_rng(seed)
    x = rng.uniform(-2, 2, size=(n, 2))
    y = np.sin(x[:, 0]) * np.cos(x[:, 1]) + 0.05 * rng.standard_normal(n)
    return x, y


def write_libsvm(path, x, y, precomputed=False):
    with open(path, "w") as f:
        for i in range(len(y)):
            cells = [f"0:{i + 1}"] + [f"{j + 1}:{v:.17g}" for j, v in enumerate(x[i])] if precomputed else \
                [f"{j + 1}:{v:.17g}" for j, v in enumerate(x[i])]
            f.write(f"{y[i]:.17g} " + " ".join(cells) + "\n")


def read_model(path):
    lines = open(path).read().splitlines()
    head = dict(line.split(" ", 1) for line in lines[:lines.index("SV")])
    coef = [float(line.split()[0]) for line in lines[lines.index("SV") + 1:]]
    return float(head["rho"]), coef


@pytest.mark.parametrize("kernel,flag", [("rbf", "2"), ("linear", "0"), ("precomputed", "4")])
def test_svr_fit_gives_apibrm_svr_s_model(apibrm, cli, tmp_path, kernel, flag):
    x, y = data()
    arg = x
    if kernel == "precomputed":
        arg = np.exp(-0.5 * ((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    write_libsvm(tmp_path / "train.txt", arg, y, precomputed=kernel == "precomputed")
    out = cli("svr", "train.txt", "-t", flag, "-c", 10, "-p", 0.05, "-g", 0.5, "--model", "m.model").stdout
    rho, coef = read_model(tmp_path / "m.model")
    m = apibrm.svr_fit(arg, y, kernel=kernel, C=10, epsilon=0.05, gamma=0.5)
    assert m.rho == rho
    assert list(m.beta[m.beta != 0]) == coef
    assert f"nSV = {int((m.beta != 0).sum())}," in out
    assert f"#iter = {m.info['solver_iterations']}" in out
    assert m.info["status"] == "converged"
    assert m.predict(arg[:5]).shape == (5,)


def test_primal_matches_apibrm_svr_primal(apibrm, cli, tmp_path):
    x, y = data(40)
    write_libsvm(tmp_path / "train.txt", x, y)
    cli("svr", "train.txt", "-c", 5, "-p", 0.1, "--primal", "--delta", 0.2, "--model", "m.model")
    rho, coef = read_model(tmp_path / "m.model")
    m = apibrm.svr_fit(x, y, C=5, epsilon=0.1, primal=True, delta=0.2)
    assert m.rho == rho and list(m.beta[m.beta != 0]) == coef


def test_incremental_equals_batch_after_add_remove_update(apibrm):
    x, y = data(50)
    inc = apibrm.IncrementalSvr(gamma=0.5, C=10, epsilon=0.05)
    ids = [inc.add(x[i], y[i]) for i in range(50)]
    batch = apibrm.svr_fit(x, y, C=10, epsilon=0.05, gamma=0.5, tolerance=1e-12, float_rows=False)
    assert len(inc) == 50 and inc.ids == ids
    np.testing.assert_allclose(inc.beta, batch.beta, atol=1e-7)
    assert inc.bias == pytest.approx(batch.bias, abs=1e-7)
    np.testing.assert_allclose(inc.predict(x), batch.predict(x), atol=1e-7)
    index_of = {sample: i for i, sample in enumerate(ids)}

    def beta_by_sample():  # the solver's order of ids changes as samples go; compare by sample
        return {index_of[sample]: b for sample, b in zip(inc.ids, inc.beta)}

    inc.remove(ids[7])
    keep = [i for i in range(50) if i != 7]
    after = apibrm.svr_fit(x[keep], y[keep], C=10, epsilon=0.05, gamma=0.5, tolerance=1e-12, float_rows=False)
    got = beta_by_sample()
    np.testing.assert_allclose([got[i] for i in keep], after.beta, atol=1e-7)
    y2 = y.copy()
    y2[3] += 1.0
    inc.update(ids[3], y2[3])
    moved = apibrm.svr_fit(x[keep], y2[keep], C=10, epsilon=0.05, gamma=0.5, tolerance=1e-12, float_rows=False)
    got = beta_by_sample()
    np.testing.assert_allclose([got[i] for i in keep], moved.beta, atol=1e-7)
    assert inc.bias == pytest.approx(moved.bias, abs=1e-7)
    assert inc.info["kkt_violation"] < 1e-8
    with pytest.raises(KeyError):
        inc.remove(ids[7])


def test_solver_errors(apibrm):
    x, y = data(10)
    with pytest.raises(ValueError, match="y: length 9, 10 is needed"):
        apibrm.svr_fit(x, y[:9])
    with pytest.raises(ValueError, match="kernel = poly"):
        apibrm.svr_fit(x, y, kernel="poly")
    with pytest.raises(ValueError, match="C = 0"):
        apibrm.svr_fit(x, y, C=0)
    with pytest.raises(ValueError, match="K: a square"):
        apibrm.svr_fit(x, y, kernel="precomputed")
    with pytest.raises(ValueError, match="delta: only with primal"):
        apibrm.svr_fit(x, y, delta=0.5)
    with pytest.raises(ValueError, match="dtype"):
        apibrm.svr_fit(x.astype(complex), y)
    inc = apibrm.IncrementalSvr(gamma=1.0)
    inc.add(x[0], y[0])
    with pytest.raises(ValueError, match="x: length 3, 2 is needed"):
        inc.add(np.zeros(3), 0.0)
