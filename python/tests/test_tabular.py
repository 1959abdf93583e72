"""rdfl.TabularDomain from NumPy / SciPy arrays is the file domain read from the same
matrices, and its gradient is the central difference of the objective."""
import json

import numpy as np
import pytest
import scipy.io
import scipy.sparse as sp

import rdfl


def random_mdp(n=6, m=2, kernels=3, K=2, seed=1):
    """A small MDP: dense random P_true, sparse kernels (3 successors per row, rows summing to 0.97)."""
    rng = np.random.default_rng(seed)
    P = rng.random((n * m, n))
    P /= P.sum(axis=1, keepdims=True)
    Ks = []
    for _ in range(kernels):
        K_j = np.zeros((n * m, n))
        for row in range(n * m):
            cols = rng.choice(n, size=3, replace=False)
            w = rng.random(3)
            K_j[row, cols] = 0.97 * w / w.sum()
        Ks.append(sp.csr_matrix(K_j))
    rewards = rng.normal(size=(n * m, K))
    d0 = np.zeros(n)
    d0[0] = 1.0
    # The kernels' rows keep 0.97: the rest terminates, which the domain must declare.
    return dict(P_true=P, kernels=Ks, rewards=rewards, d0=d0, gamma=0.9, tau=0.5, terminates="any")


def write_files(folder, mdp):
    n = mdp["P_true"].shape[1]
    m = mdp["P_true"].shape[0] // n
    problem = {"n": n, "m": m, "gamma": mdp["gamma"], "tau": mdp["tau"]}
    if mdp.get("terminates") is not None:
        problem["terminates"] = mdp["terminates"]
    (folder / "problem.json").write_text(json.dumps(problem))
    scipy.io.mmwrite(str(folder / "P_true.mtx"), mdp["P_true"], precision=17)
    for j, K in enumerate(mdp["kernels"]):
        scipy.io.mmwrite(str(folder / f"K_{j}.mtx"), K, precision=17)
    scipy.io.mmwrite(str(folder / "rewards.mtx"), mdp["rewards"], precision=17)
    scipy.io.mmwrite(str(folder / "d0.mtx"), mdp["d0"].reshape(-1, 1), precision=17)
    return rdfl.Domain("file", dir=str(folder))


def test_tabular_equals_the_file_domain_of_the_same_matrices(tmp_path):
    mdp = random_mdp()
    tab = rdfl.TabularDomain(**mdp)
    fil = write_files(tmp_path, mdp)
    for attr in ("num_states", "num_actions", "num_bases", "num_params", "gamma", "tau", "param_names"):
        assert getattr(tab, attr) == getattr(fil, attr)
    for attr in ("rewards", "d0", "default_theta", "lower_bounds", "upper_bounds"):
        np.testing.assert_array_equal(getattr(tab, attr), getattr(fil, attr))
    theta = np.array([0.3, -0.2, 0.1])
    for a, b in zip(tab.transitions_csr(theta), fil.transitions_csr(theta)):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(tab.true_transitions_csr(), fil.true_transitions_csr()):
        np.testing.assert_array_equal(a, b)
    for method in ("df", "rdf"):
        v_tab, g_tab = rdfl.Objective(tab, method, pw_points=4).value_and_grad(theta)
        v_fil, g_fil = rdfl.Objective(fil, method, pw_points=4).value_and_grad(theta)
        assert v_tab == v_fil
        np.testing.assert_array_equal(g_tab, g_fil)
    t_tab = rdfl.train(tab, "rdf", iterations=4, restarts=1)
    t_fil = rdfl.train(fil, "rdf", iterations=4, restarts=1)
    for key in ("theta", "objective", "J_train", "J_avg", "per_w", "history"):
        assert t_tab[key] == t_fil[key]
    np.testing.assert_array_equal(tab.fit_mle(0), fil.fit_mle(0))


def test_dense_and_sparse_arrays_give_the_same_domain():
    mdp = random_mdp(seed=2)
    dense = dict(mdp, kernels=[K.toarray() for K in mdp["kernels"]], P_true=sp.coo_matrix(mdp["P_true"]))
    a, b = rdfl.TabularDomain(**mdp), rdfl.TabularDomain(**dense)
    theta = np.array([0.5, 0.0, -0.5])
    assert rdfl.Objective(a, "df")(theta) == rdfl.Objective(b, "df")(theta)
    fortran = dict(mdp, P_true=np.asfortranarray(mdp["P_true"]))
    assert rdfl.Objective(rdfl.TabularDomain(**fortran), "df")(theta) == rdfl.Objective(a, "df")(theta)


@pytest.mark.parametrize("method", ["df", "rdf"])
def test_gradient_equals_central_differences(method):
    tab = rdfl.TabularDomain(**random_mdp(seed=3))
    obj = rdfl.Objective(tab, method, pw_points=5, lam=0.5)
    theta = np.array([0.4, -0.3, 0.2])
    _, grad = obj.value_and_grad(theta)
    h = 1e-5
    fd = np.array([(obj(theta + h * e) - obj(theta - h * e)) / (2 * h) for e in np.eye(theta.size)])
    assert np.linalg.norm(grad - fd) <= 1e-6 * max(1.0, np.linalg.norm(fd))
    check = rdfl.gradcheck(tab, theta, objective=method, pw_points=5, lam=0.5)
    assert check["ok"], check["failures"]


def test_three_reward_bases():
    tab = rdfl.TabularDomain(**random_mdp(K=3, seed=4))
    assert tab.num_bases == 3
    obj = rdfl.Objective(tab, "rdf", w_train=[0.2, 0.3, 0.5], pw="simplex:2")
    value, grad = obj.value_and_grad(np.zeros(3))
    assert np.isfinite(value) and grad.shape == (3,)
