"""The error contract of the module: ValueError for bad input (the command line's exit-2 messages),
RuntimeError for numerical failures, threads= checked, the GIL released in long calls."""
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest


def test_config_errors_name_the_key_as_the_cli_does(apibrm, cli):
    for key, value in (("svr.epsilon", "-0.5"), ("api.iterations", "0"), ("kernel.sigma", '"wide"')):
        p = cli("run", "--set", f"{key}={value}", ok=False)
        assert p.returncode == 2
        section, name = key.split(".")
        with pytest.raises(ValueError) as e:
            apibrm.run({section: {name: -0.5 if value == "-0.5" else 0 if value == "0" else "wide"}})
        # the same message; only where the value came from differs: "(config)" against "(--set)"
        message = str(e.value).rsplit(" (", 1)[0]
        assert key in message and message in p.stderr


def test_config_must_be_a_path_a_dict_or_none(apibrm, tmp_path):
    with pytest.raises(ValueError, match="config: a path to a TOML file"):
        apibrm.run(42)
    bad = tmp_path / "bad.toml"
    bad.write_text("[svr]\nC = \n")
    with pytest.raises(ValueError, match="bad.toml"):
        apibrm.run(str(bad))


def test_threads_keyword_is_checked(apibrm):
    with pytest.raises(ValueError, match="threads = -1"):
        apibrm.mixing(np.zeros(500), threads=-1)
    with pytest.raises(ValueError, match="threads = 5000"):
        apibrm.set_threads(5000)
    before = apibrm.threads()
    apibrm.mixing(np.tile([0.0, 1.0], 300), bootstrap=5, threads=1)
    assert apibrm.threads() == before  # a call's threads= does not leak


def test_a_numerical_failure_is_a_runtime_error():
    # the domains' test hook (core/mdp/domain.h): the 2nd step of the process returns a NaN state
    code = ("import apibrm, numpy as np\n"
            "d = apibrm.make_domain('inverted_pendulum')\n"
            "r = apibrm.Rng(1)\n"
            "d.step(np.zeros(2), 0, r)\n"
            "try:\n    d.step(np.zeros(2), 0, r)\nexcept RuntimeError as e:\n    print(e)\n")
    env = dict(os.environ, APIBRM_TEST_NAN_AT_STEP="2")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    assert out.startswith("numerical failure: ") and "inverted_pendulum" in out


def test_long_calls_release_the_gil(apibrm):
    rng = np.random.default_rng(1)
    path = rng.standard_normal(400000)
    done = {}

    def call():
        t0 = time.perf_counter()
        apibrm.mixing(path, bootstrap=30, threads=1)
        done["seconds"] = time.perf_counter() - t0

    worker = threading.Thread(target=call)
    worker.start()
    last, gap = time.perf_counter(), 0.0
    while worker.is_alive():
        now = time.perf_counter()
        gap, last = max(gap, now - last), now
        time.sleep(0.001)
    worker.join()
    # with the GIL held the main thread would stop for the whole call
    assert gap < 0.5 * done["seconds"], (gap, done["seconds"])


def test_float64_fortran_and_1d_arrays_are_read_in_place(apibrm):
    x = np.random.default_rng(1).standard_normal((1000, 2))
    f = np.asfortranarray(x)
    assert apibrm._matrix_view(f) == (f.ctypes.data, False)
    v = x[:, 0].copy()
    assert apibrm._matrix_view(v) == (v.ctypes.data, False)
    assert apibrm._matrix_view(x)[1]  # C-ordered 2-D: one copy
    assert apibrm._matrix_view(v.astype(np.float32))[1]  # another dtype: one conversion


def test_each_kind_of_exception_reaches_python_as_the_contract_says(apibrm):
    expected = {"config": (ValueError, "svr.C = -1: must be > 0"), "option": (ValueError, "max_lag = 0: must be >= 1"),
                "input": (ValueError, "x.csv:3: not a number"), "missing": (FileNotFoundError, "x.csv: no such file"),
                "numerical": (RuntimeError, "numerical failure: online step 5"), "logic": (RuntimeError, "internal error: a broken"),
                "runtime": (RuntimeError, "internal error: something else")}
    for kind, (cls, text) in expected.items():
        with pytest.raises(cls) as e:
            apibrm._raise(kind)
        assert str(e.value).startswith(text), kind
        if cls is ValueError:
            assert not isinstance(e.value, FileNotFoundError), kind


def test_an_option_is_named_as_a_keyword_not_a_flag(apibrm):
    with pytest.raises(ValueError) as e:
        apibrm.mixing(np.zeros(500), max_lag=0)
    assert str(e.value).startswith("max_lag = 0") and "--" not in str(e.value)


def test_a_missing_file_is_file_not_found(apibrm, tmp_path):
    with pytest.raises(FileNotFoundError, match="no-such.toml"):
        apibrm.run(str(tmp_path / "no-such.toml"))
    with pytest.raises(FileNotFoundError, match="model.json"):
        apibrm.load_model(str(tmp_path / "model.json"))
    with pytest.raises(FileNotFoundError, match="transitions.csv"):
        apibrm.fit_offline(str(tmp_path / "transitions.csv"))


def test_a_nan_in_any_array_argument_is_a_value_error(apibrm):
    """REFERENCE's promise for every call that takes an array: a NaN is refused, never read."""
    nan2 = np.array([[0.1, np.nan]])
    x = np.random.default_rng(3).standard_normal((20, 2))
    y = x[:, 0] * 0.5
    model = apibrm.svr_fit(x, y)
    inc = apibrm.IncrementalSvr(gamma=0.5)
    inc.add(x[0], 0.1)
    inc.add(x[1], 0.2)
    d = apibrm.make_domain("inverted_pendulum")
    data = apibrm.collect_transitions(d, 60, steps=10)
    q = apibrm.fit_offline(data, {"api": {"iterations": 1}, "domain": {"name": "inverted_pendulum"}})
    calls = {
        "SvrModel.predict": lambda: model.predict(nan2),
        "IncrementalSvr.predict": lambda: inc.predict(nan2),
        "IncrementalSvr.add": lambda: inc.add(np.array([np.nan, 0.0]), 0.1),
        "svr_fit": lambda: apibrm.svr_fit(np.vstack([x, nan2]), np.append(y, 0.0)),
        "QHat.values": lambda: q.values(nan2),
        "QHat.greedy": lambda: q.greedy(nan2),
        "Domain.step": lambda: d.step(np.array([np.nan, 0.0]), 0, apibrm.Rng(1)),
        "Domain.features": lambda: d.features(np.array([np.nan, 0.0])),
        "mixing": lambda: apibrm.mixing(np.array([0.0, 1.0, np.nan] * 100)),
        "capacity": lambda: apibrm.capacity(np.array([[1.0, np.nan], [np.nan, 1.0]])),
        "rate_fit": lambda: apibrm.rate_fit([100, 200, 400], [0.1, np.nan, 0.05]),
    }
    for name, call in calls.items():
        with pytest.raises(ValueError, match="NaN|not finite|finite") as e:
            call()
        assert not isinstance(e.value, FileNotFoundError), name
