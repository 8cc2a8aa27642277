"""apibrm.make_domain, Domain.reset / step / is_terminal and the parameter tables, against `apibrm simulate`."""
import io
import csv

import numpy as np
import pytest

from conftest import g12


def test_registry_and_parameter_table(apibrm):
    names = apibrm.domains()
    assert "chain_walk" in names and "inverted_pendulum" in names and "bicycle_balance" in names
    table = apibrm.domain_parameters("inverted_pendulum")
    by_name = {p["name"]: p for p in table}
    assert by_name["theta_max"]["unit"] == "rad"
    assert float(by_name["noise"]["default"]) == 10.0
    d = apibrm.make_domain("inverted_pendulum", noise=0)
    assert (d.name, d.state_dim, d.num_actions, d.actions) == ("inverted_pendulum", 2, 3, [0, 1, 2])
    assert d.discount == pytest.approx(0.95) and not d.finite
    assert d.state_names == ["theta", "theta_dot"]


def test_unknown_domain_and_parameter_are_value_errors_with_the_cli_message(apibrm, cli):
    with pytest.raises(ValueError) as e:
        apibrm.make_domain("pendulum")
    p = cli("simulate", "pendulum", "--state", "0", "--actions", "0", ok=False)
    assert p.returncode == 2 and str(e.value) in p.stderr
    with pytest.raises(ValueError, match="domain.gravity"):
        apibrm.make_domain("inverted_pendulum", gravity=9.8)
    # NumPy scalars are numbers too: with noise 0 the upright rest stays at rest
    quiet = apibrm.make_domain("inverted_pendulum", noise=np.int64(0))
    assert np.array_equal(quiet.step(np.zeros(2), 1, apibrm.Rng(1)).next_state, np.zeros(2))


@pytest.mark.parametrize("name,state,actions,params", [
    ("inverted_pendulum", [0.1, -0.3], [0, 1, 2, 2, 0, 1], {}),
    ("chain_walk", [3], [0, 1, 1, 0, 1], {}),
    ("car_on_hill", [-0.5, 0.0], [1, 1, 0, 1], {}),
    ("cart_pole", [0.01, 0.0, 0.0, 0.0], [0, 1, 0, 1, 1], {"noise": 0}),
])
def test_step_draws_the_cli_s_transitions(apibrm, cli, name, state, actions, params):
    sets = [a for k, v in params.items() for a in ("--set", f"{k}={v}")]
    p = cli("simulate", name, "--state", ",".join(map(str, state)), "--actions", ",".join(map(str, actions)), "--seed", 7, *sets)
    rows = list(csv.reader(io.StringIO(p.stdout)))[1:]
    d = apibrm.make_domain(name, **params)
    rng = apibrm.Rng(7)
    s = np.array(state, dtype=float)
    for k, a in enumerate(actions):
        r = d.step(s, a, rng)
        assert rows[k][1:1 + d.state_dim] == [g12(x) for x in s]
        assert rows[k][-2:] == [g12(r.reward), str(int(r.terminal))]
        s = r.next_state
        if r.terminal:
            break
    next_state, reward, terminal, goal = r  # a StepResult unpacks
    assert reward == r.reward and terminal == r.terminal and goal == r.goal


def test_terminal_states_absorb(apibrm):
    d = apibrm.make_domain("inverted_pendulum")
    fallen = np.array([1.7, 0.0])
    assert d.is_terminal(fallen) and not d.is_terminal(np.array([0.0, 0.0]))
    r = d.step(fallen, 1, apibrm.Rng(1))
    assert r.terminal and r.reward == 0.0 and np.array_equal(r.next_state, fallen)
    assert not apibrm.make_domain("chain_walk").is_terminal(np.array([1.0]))
    bike = apibrm.make_domain("bicycle_balance")
    assert bike.is_terminal(np.array([0.5, 0, 0, 0, 0, 0, 0])) and not bike.is_terminal(np.zeros(7))


def test_reset_draws_from_the_initial_distribution(apibrm):
    d = apibrm.make_domain("inverted_pendulum")
    a, b = d.reset(apibrm.Rng(5)), d.reset(apibrm.Rng(5))
    assert np.array_equal(a, b) and np.all(np.abs(a) <= 0.2)


def test_bad_states_and_actions(apibrm):
    d = apibrm.make_domain("inverted_pendulum")
    with pytest.raises(ValueError, match="state: length 3, 2 is needed"):
        d.step(np.zeros(3), 0, apibrm.Rng(1))
    with pytest.raises(ValueError, match="action 3"):
        d.step(np.zeros(2), 3, apibrm.Rng(1))
    with pytest.raises(ValueError, match="NaN|finite"):
        d.step(np.array([np.nan, 0.0]), 0, apibrm.Rng(1))
    with pytest.raises(ValueError, match="dtype"):
        d.step(np.array(["a", "b"]), 0, apibrm.Rng(1))
