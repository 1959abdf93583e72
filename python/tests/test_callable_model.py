"""rdfl.TabularDomain(model=callable, jacobian=callable): the user's own model class.
Its gradient equals central differences of the objective; the kernel mixture written as
callables is the kernels= domain; bad callables are ValueErrors naming the problem; an
exception inside a callable reaches the caller as itself, never an abort."""
import numpy as np
import pytest
import scipy.sparse as sp

import rdfl
from test_tabular import random_mdp


class LogitRows:
    """P(s' | s, a) = 0.97 softmax over the row's 3 successors of theta . phi(s, a, s'):
    smooth in theta, not a kernel mixture. Returns sparse matrices, or dense / one 3-D
    array with `form`."""

    def __init__(self, n=6, m=2, p=3, seed=5, form="sparse"):
        rng = np.random.default_rng(seed)
        self.shape, self.p, self.form = (n * m, n), p, form
        self.rows = np.repeat(np.arange(n * m), 3)
        self.cols = np.concatenate([rng.choice(n, size=3, replace=False) for _ in range(n * m)])
        self.phi = rng.normal(size=(n * m * 3, p))
        self.calls = 0

    def _q(self, theta):
        z = (self.phi @ theta).reshape(-1, 3)
        q = np.exp(z - z.max(axis=1, keepdims=True))
        return (q / q.sum(axis=1, keepdims=True)).ravel()

    def _matrix(self, values):
        M = sp.csr_matrix((values, (self.rows, self.cols)), shape=self.shape)
        return M.toarray() if self.form != "sparse" else M

    def model(self, theta):
        self.calls += 1
        return self._matrix(0.97 * self._q(theta))

    def jacobian(self, theta):
        q = self._q(theta)
        mean = (q[:, None] * self.phi).reshape(-1, 3, self.p).sum(axis=1)
        dq = q[:, None] * (self.phi - np.repeat(mean, 3, axis=0))
        mats = [self._matrix(0.97 * dq[:, j]) for j in range(self.p)]
        return np.stack(mats) if self.form == "array3d" else mats


def domain(f, **kw):
    mdp = random_mdp(seed=6)
    del mdp["kernels"]
    args = dict(model=f.model, jacobian=f.jacobian, theta0=np.zeros(f.p), lower=-3.0, upper=3.0)
    args.update(kw)
    return rdfl.TabularDomain(**mdp, **args)


def central_differences(obj, theta, h=1e-5):
    return np.array([(obj(theta + h * e) - obj(theta - h * e)) / (2 * h) for e in np.eye(theta.size)])


@pytest.mark.parametrize("method", ["df", "rdf"])
@pytest.mark.parametrize("form", ["sparse", "dense", "array3d"])
def test_gradient_equals_central_differences(method, form):
    d = domain(LogitRows(form=form))
    assert d.num_params == 3 and list(d.lower_bounds) == [-3.0] * 3
    obj = rdfl.Objective(d, method, pw_points=4, lam=0.5)
    theta = np.array([0.4, -0.3, 0.2])
    _, grad = obj.value_and_grad(theta)
    fd = central_differences(obj, theta)
    assert np.linalg.norm(grad - fd) <= 1e-6 * max(1.0, np.linalg.norm(fd))
    assert np.linalg.norm(grad) > 1e-3  # the model does move J
    check = rdfl.gradcheck(d, theta, objective=method, pw_points=4, lam=0.5)
    assert check["ok"], check["failures"]


def test_threads_and_train_and_mle():
    f = LogitRows()
    d = domain(f)
    theta = np.array([0.1, 0.2, -0.1])
    one = rdfl.Objective(d, "rdf", pw_points=4).value_and_grad(theta)
    two = rdfl.Objective(d, "rdf", pw_points=4, threads=2).value_and_grad(theta)  # callables from workers
    assert one[0] == two[0] and np.array_equal(one[1], two[1])
    result = rdfl.train(d, "df", iterations=5, restarts=1)
    assert result["J_train"] >= rdfl.evaluate(d, d.default_theta, w=[1])["per_w"][0]["J"] - 1e-9
    mle = d.fit_mle(0)
    assert mle.shape == (3,) and np.all(np.abs(mle) <= 3.0)


def test_kernel_mixture_as_callables_equals_kernels():
    mdp = random_mdp(seed=7)
    Ks = [K.toarray() for K in mdp["kernels"]]

    def weights(theta):
        w = np.exp(theta - theta.max())
        return w / w.sum()

    def model(theta):
        return sum(w * K for w, K in zip(weights(theta), Ks))

    def jacobian(theta):
        w = weights(theta)
        return [w[j] * (Ks[j] - model(theta)) for j in range(len(Ks))]

    kernels = rdfl.TabularDomain(**mdp)
    args = {k: v for k, v in mdp.items() if k != "kernels"}
    callables = rdfl.TabularDomain(**args, model=model, jacobian=jacobian, theta0=np.zeros(3), lower=-10,
                                   upper=10, param_names=["a", "b", "c"])
    assert callables.param_names == ["a", "b", "c"]
    theta = np.array([0.3, -0.2, 0.1])
    for method in ("df", "rdf"):
        va, ga = rdfl.Objective(kernels, method, pw_points=4).value_and_grad(theta)
        vb, gb = rdfl.Objective(callables, method, pw_points=4).value_and_grad(theta)
        assert vb == pytest.approx(va, rel=1e-12, abs=1e-12)
        np.testing.assert_allclose(gb, ga, rtol=1e-9, atol=1e-12)


def test_each_callable_evaluated_once_per_theta():
    f = LogitRows(p=11)  # two Jet passes (stride 8) share one jacobian call
    d = domain(f, theta0=np.zeros(11))
    obj = rdfl.Objective(d, "df")
    before = f.calls
    obj.value_and_grad(np.full(11, 0.1))
    assert f.calls - before == 1


BAD = [
    (dict(model=3), "model: expected a callable"),
    (dict(jacobian=None), "jacobian or vjp: one is required with model="),
    (dict(jacobian="x"), "jacobian: expected a callable"),
    (dict(theta0=None), "theta0: required"),
    (dict(theta0=np.zeros(3), lower=1.0), r"theta0\[0\] = 0 is not inside \[1, 3\]"),
    (dict(lower=np.array([0.0, np.nan, 0.0])), "lower, upper: need lower"),
    (dict(param_names=["a"]), "param_names: expected 3 names"),
    (dict(model=lambda t: np.zeros((5, 6))), r"model\(theta0\): expected a 12 x 6 matrix"),
    (dict(model=lambda t: np.zeros((12, 6), dtype=np.float32)), "model\\(theta0\\): expected float64"),
    (dict(model=lambda t: None), r"model\(theta0\): returned None"),
    (dict(model=lambda t: np.full((12, 6), np.nan)), r"model\(theta0\): entry \(0, 0\) is nan"),
    (dict(model=lambda t: np.full((12, 6), 0.5)), "sums to 3"),
    (dict(jacobian=lambda t: [np.zeros((12, 6))]), r"expected p = 3 matrices dP/dtheta_j"),
    (dict(jacobian=lambda t: 1.0), r"jacobian\(theta0\): expected a list of 3 matrices"),
]


@pytest.mark.parametrize("change,message", BAD, ids=[m for _, m in BAD])
def test_bad_callables_raise_value_error(change, message):
    with pytest.raises(ValueError, match=message):
        domain(LogitRows(), **change)


def test_a_wrong_jacobian_is_caught_at_construction():
    f = LogitRows()
    with pytest.raises(ValueError, match=r"jacobian\(theta0\)\[1\]: .* central differences of model give"):
        domain(f, jacobian=lambda t: [-J if j == 1 else J for j, J in enumerate(f.jacobian(t))])


def test_a_non_zero_outside_the_pattern_is_refused_later():
    f = LogitRows()
    spread = {"on": False}

    def model(theta):
        P = f.model(theta).toarray()
        if spread["on"]:  # row 0 reaches every state: entries the pattern does not have
            P[0, :] = 0.97 / 6
        return P

    d = domain(f, model=model)
    spread["on"] = True
    outside = r"model\(theta = \[0.5, 0, 0\]\): a non-zero .* outside the sparsity"
    with pytest.raises(ValueError, match=outside):
        rdfl.Objective(d, "df")(np.array([0.5, 0.0, 0.0]))
    spread["on"] = False
    wide = domain(f, model=model, pattern=np.ones((12, 6)))
    spread["on"] = True
    assert wide.transitions_csr(np.zeros(3))[0].size == 12 * 6  # pattern= widened it to every entry
    assert np.isfinite(rdfl.Objective(wide, "df")(np.array([0.5, 0.0, 0.0])))


class Boom(Exception):
    pass


def test_exceptions_inside_callables_propagate():
    f = LogitRows()

    def model_raising_at_construction(theta):
        raise Boom("no model today")

    with pytest.raises(Boom, match="no model today"):
        domain(f, model=model_raising_at_construction)

    armed = {"on": False}

    def jacobian(theta):
        if armed["on"] and (theta[0] > 1.0 or armed.get("always")):
            raise KeyError("jacobian refuses theta[0] > 1")
        return f.jacobian(theta)

    d = domain(f, jacobian=jacobian)
    armed["on"] = True
    for threads in (1, 2):
        obj = rdfl.Objective(d, "rdf", pw_points=3, threads=threads)
        with pytest.raises(KeyError, match="jacobian refuses"):
            obj.value_and_grad(np.array([2.0, 0.0, 0.0]))
        value, grad = obj.value_and_grad(np.zeros(3))  # still usable afterwards
        assert np.isfinite(value) and np.all(np.isfinite(grad))
    armed["always"] = True
    with pytest.raises(KeyError, match="jacobian refuses"):
        rdfl.train(d, "df", iterations=5, restarts=1)


def test_the_two_model_classes_do_not_mix():
    mdp = random_mdp(seed=6)
    f = LogitRows()
    with pytest.raises(ValueError, match="give either kernels=.* or model=callable"):
        rdfl.TabularDomain(**mdp, model=f.model, jacobian=f.jacobian, theta0=np.zeros(3))
    with pytest.raises(ValueError, match="jacobian: only with model="):
        rdfl.TabularDomain(**mdp, jacobian=f.jacobian)
    del mdp["kernels"]
    with pytest.raises(ValueError, match="give either kernels=.* or model=callable"):
        rdfl.TabularDomain(**mdp)
    with pytest.raises(ValueError, match="rewards: required"):
        rdfl.TabularDomain(mdp["P_true"], model=f.model, jacobian=f.jacobian, theta0=np.zeros(3))
