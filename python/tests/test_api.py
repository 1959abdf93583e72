"""Every public function and property of the package, on the built-in domains."""
import os

import numpy as np
import pytest

import rdfl


def test_domains_lists_the_builtin_domains():
    names = {d["name"]: d for d in rdfl.domains()}
    for name in ("toy", "cancer", "mountain-car", "navigation", "file"):
        assert name in names and names[name]["description"] and names[name]["plugin"] == ""
        assert names[name]["family"] == "tabular"


def test_lqr_domains_are_listed_and_refused_by_domain_with_the_binary_named():
    """The Python module builds tabular domains only; the LQR family is listed and refused
    with a message saying how to run it."""
    lqr = [d["name"] for d in rdfl.domains() if d["family"] == "lqr"]
    assert "linear-lqr" in lqr and "cancer-lqr" in lqr
    for name in lqr:
        with pytest.raises(ValueError) as info:
            rdfl.Domain(name)
        message = str(info.value)
        assert message.startswith(f"rdfl.Domain: '{name}' is an LQR domain") and "\n" not in message
        assert f"rdfl train --domain {name}" in message


def test_domain_exposes_sizes_gamma_tau_bases_and_theta_box(toy):
    assert (toy.num_states, toy.num_actions, toy.num_bases, toy.num_params) == (2601, 2, 2, 1)
    assert toy.num_rows == toy.num_states * toy.num_actions
    assert toy.gamma == 1.0 and toy.tau > 0
    assert toy.param_names == ["c"]
    np.testing.assert_array_equal(toy.default_theta, [2.3])
    np.testing.assert_array_equal(toy.lower_bounds, [0.5])
    np.testing.assert_array_equal(toy.upper_bounds, [6.0])
    assert toy.rewards.shape == (toy.num_rows, 2) and toy.d0.shape == (toy.num_states,)
    assert toy.d0.sum() == pytest.approx(1.0)
    assert toy.defaults["pw"] == "uniform:0.5:1" and toy.defaults["restarts"] == 8
    assert "toy" in repr(toy) and toy.name == "toy" and toy.seed == 0 and toy.options == []


def test_domain_options_and_seed_reach_the_registry():
    d = rdfl.Domain("toy", seed=5, spacing=1.0)
    assert d.num_states == 26 * 26 and d.seed == 5 and d.options == ["spacing=1.0"]
    nav = rdfl.Domain("navigation", size=3, gamma=0.9)
    assert (nav.num_states, nav.num_actions, nav.num_params, nav.gamma) == (9, 4, 4, 0.9)


def test_transitions_as_csr_parts(toy):
    import scipy.sparse as sp
    data, indices, indptr, shape = toy.transitions_csr(toy.default_theta)
    P = sp.csr_matrix((data, indices, indptr), shape=shape)
    assert P.shape == (toy.num_rows, toy.num_states)
    assert np.all(P.sum(axis=1) <= 1 + 1e-12)
    data, indices, indptr, shape = toy.true_transitions_csr()
    assert shape == (toy.num_rows, toy.num_states) and len(indptr) == toy.num_rows + 1


def test_fit_mle_is_in_the_box(toy):
    theta = toy.fit_mle(0)
    assert toy.lower_bounds[0] <= theta[0] <= toy.upper_bounds[0]


def test_objective_value_grad_and_properties(toy):
    obj = rdfl.Objective(toy, "rdf", lam=1.0, pw="uniform:0.5:1", pw_points=3)
    value = obj([2.0])
    v2, grad = obj.value_and_grad(np.array([2.0]))
    assert value == pytest.approx(v2, rel=1e-12) and isinstance(value, float)
    assert isinstance(grad, np.ndarray) and grad.shape == (1,) and grad.dtype == np.float64
    nv, ng = obj.neg_value_and_grad([2.0])
    assert nv == -v2 and ng[0] == -grad[0]
    assert [t["role"] for t in obj.terms].count("test") == 3 and obj.terms[-1]["role"] == "train"
    assert len(obj.term_values) == len(obj.terms)
    assert obj.health["max_planner_residual"] <= 1e-10 and obj.evaluations == 3
    assert obj.bounds == [(0.5, 6.0)] and obj.tau == toy.tau


def test_df_objective_is_the_training_preference_return(toy):
    df = rdfl.Objective(toy, "df", w_train=0.75)
    assert df.terms == [{"w": 0.75, "weight": 1.0, "role": "train"}]


def test_train_returns_theta_returns_and_history(toy):
    result = rdfl.train(toy, "df", iterations=5, restarts=1)
    assert len(result["theta"]) == 1 and len(result["history"]) >= 1
    assert {"J_train", "J_avg", "per_w", "health", "settings"} <= result.keys()


def test_train_takes_the_pw_schedule_and_reports_its_cost():
    ring = rdfl.Domain("slippery-ring")
    full = rdfl.train(ring, "rdf", iterations=8, restarts=1, pw_schedule="full")
    aggregated = rdfl.train(ring, "rdf", iterations=8, restarts=1, pw_schedule="aggregated")
    assert (full["pw_schedule"], aggregated["pw_schedule"]) == ("full", "aggregated")
    assert 0 < aggregated["preference_solves"] < full["preference_solves"]
    assert aggregated["objective_full_rule"] == aggregated["objective"]
    multilevel = rdfl.train(ring, "rdf", iterations=8, restarts=1, pw_schedule="multilevel")
    assert multilevel["pw_schedule"] == "multilevel"
    assert 0 < multilevel["preference_solves"] < full["preference_solves"]
    assert multilevel["objective_full_rule"] == multilevel["objective"]
    with pytest.raises(ValueError, match="^pw_schedule: unknown schedule"):
        rdfl.train(ring, "rdf", iterations=1, restarts=1, pw_schedule="often")


def test_load_plugin_registers_its_domains():
    path = os.environ.get("RDFL_TEST_PLUGIN")
    if not path:
        pytest.skip("RDFL_TEST_PLUGIN (the windy-corridor example plugin) not set; ctest sets it")
    rdfl.load_plugin(path)
    rdfl.load_plugin(path)  # a second load of the same file is a no-op
    entry = [d for d in rdfl.domains() if d["name"] == "windy-corridor"]
    assert entry and entry[0]["plugin"] == path
    assert rdfl.gradcheck(rdfl.Domain("windy-corridor"))["ok"]


def test_configure_allocator_keeps_results_identical(toy):
    before = rdfl.Objective(toy, "df").value_and_grad([2.3])
    rdfl.configure_allocator()
    after = rdfl.Objective(toy, "df").value_and_grad([2.3])
    assert before[0] == after[0] and np.array_equal(before[1], after[1])
