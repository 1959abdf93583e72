"""dJ/dP as an output (Objective.value_grad_and_dP, rdfl.TransitionObjective) and the
model class by VJP (TabularDomain(model=, vjp=)): the VJP route's gradient equals the
Jacobian route's, a wrong VJP is refused when the domain is built, and jacobian= is
refused with a pointer to vjp= when p x nnz values cannot fit in memory."""
import numpy as np
import pytest
import scipy.sparse as sp

import rdfl
from test_callable_model import LogitRows, domain


def vjp_of(f):
    """z' dP/dtheta from f's Jacobian (z: SciPy CSR on the pattern, as rdfl passes it)."""
    def vjp(theta, z):
        assert sp.isspmatrix_csr(z) and z.shape == f.shape
        J = f.jacobian(theta)
        return np.array([z.multiply(sp.csr_matrix(Jj)).sum() for Jj in J])
    return vjp


@pytest.mark.parametrize("method", ["df", "rdf"])
def test_vjp_route_equals_the_jacobian_route(method):
    f = LogitRows()
    by_jacobian = rdfl.Objective(domain(f), method, pw_points=3)
    by_vjp = rdfl.Objective(domain(f, jacobian=None, vjp=vjp_of(f)), method, pw_points=3)
    rng = np.random.default_rng(0)
    for _ in range(5):
        theta = rng.uniform(-2, 2, size=f.p)
        J_a, g_a = by_jacobian.value_and_grad(theta)
        J_b, g_b = by_vjp.value_and_grad(theta)
        assert J_a == pytest.approx(J_b, rel=1e-13)
        assert np.abs(g_a - g_b).max() <= 1e-10 * np.abs(g_a).max()
    assert by_vjp.health["jet_passes"] == 0


def test_value_grad_and_dP_contracts_to_the_gradient():
    f = LogitRows()
    obj = rdfl.Objective(domain(f), "rdf", pw_points=3)
    theta = np.array([0.3, -0.7, 1.1])
    J, grad, dP = obj.value_grad_and_dP(theta)
    indices, indptr, shape = obj.pattern
    assert dP.shape == indices.shape and tuple(shape) == f.shape
    Z = obj.to_csr(dP)
    contracted = np.array([Z.multiply(sp.csr_matrix(Jj)).sum() for Jj in f.jacobian(theta)])
    assert np.abs(contracted - grad).max() <= 1e-12 * np.abs(grad).max()
    # dJ/dP against central differences of the objective over transition values.
    values = rdfl.TransitionObjective(obj.domain, "rdf", pw_points=3)
    P = sp.csr_matrix(f.model(theta))
    P_values = np.array([P[r, c] for r in range(shape[0]) for c in indices[indptr[r]:indptr[r + 1]]])
    J_values, dP_values = values.value_and_grad(P_values)
    assert J_values == pytest.approx(J, rel=1e-12)
    assert np.abs(dP_values - dP).max() <= 1e-9 * np.abs(dP).max()
    h = 1e-6
    for e in np.random.default_rng(1).choice(len(dP), size=8, replace=False):
        up, down = P_values.copy(), P_values.copy()
        up[e] += h
        down[e] -= h
        fd = (values(up) - values(down)) / (2 * h)
        assert abs(fd - dP[e]) <= 1e-6 * max(1.0, np.abs(dP).max())


def test_transition_objective_on_a_registered_domain_and_its_pattern():
    nav = rdfl.Domain("navigation", size=4)
    obj = rdfl.TransitionObjective(nav, "df")
    data, indices, indptr, shape = nav.transitions_csr(nav.default_theta)
    assert np.array_equal(obj.pattern[0], indices) and np.array_equal(obj.default_values, data)
    J, dP = obj.value_and_grad(obj.default_values)
    J_theta, _, dP_theta = rdfl.Objective(nav, "df").value_grad_and_dP(nav.default_theta)
    assert J == pytest.approx(J_theta, rel=1e-12)
    assert np.abs(dP - dP_theta).max() <= 1e-9 * np.abs(dP_theta).max()
    # Another pattern: P* (same pattern here) given as a matrix; its values are the default P.
    true = rdfl.TransitionObjective(nav, "df", pattern=sp.csr_matrix(nav.true_transitions_csr()[:3],
                                                                     shape=nav.true_transitions_csr()[3]))
    assert true.num_entries == len(indices)
    with pytest.raises(ValueError, match="pattern: expected a 64 x 16 matrix"):
        rdfl.TransitionObjective(nav, "df", pattern=np.eye(3))
    with pytest.raises(ValueError, match="sums to"):
        obj.value_and_grad(np.full(obj.num_entries, 0.5))


def test_a_wrong_vjp_is_refused_when_built():
    f = LogitRows()
    good = vjp_of(f)
    for wrong, what in [(lambda t, z: 1.01 * good(t, z), "1% off"), (lambda t, z: -good(t, z), "sign"),
                        (lambda t, z: np.roll(good(t, z), 1), "permuted")]:
        with pytest.raises(ValueError, match="vector-Jacobian product disagrees with central differences"):
            domain(f, jacobian=None, vjp=wrong)
    with pytest.raises(ValueError, match=r"vjp\(theta"):
        domain(f, jacobian=None, vjp=lambda t, z: np.zeros(2))
    with pytest.raises(ValueError, match="vjp: expected a callable"):
        domain(f, jacobian=None, vjp=3)
    with pytest.raises(ValueError, match="jacobian or vjp: one is required"):
        domain(f, jacobian=None)


def test_a_vjp_only_model_refuses_forward_derivatives_with_a_message():
    f = LogitRows()
    d = domain(f, jacobian=None, vjp=vjp_of(f))
    with pytest.raises(ValueError, match="vjp= only has no forward derivatives"):
        rdfl.Objective(d, "df", grad_mode="unroll").value_and_grad(np.zeros(f.p))
    assert rdfl.gradcheck(domain(f, vjp=vjp_of(f)), objective="df")["max_rel_error_vjp_jets"] <= 1e-10


def test_jacobian_beyond_the_memory_budget_points_to_vjp():
    f = LogitRows()
    calls = []

    def jacobian(theta):
        calls.append(1)
        return f.jacobian(theta)

    with pytest.raises(ValueError, match=r"jacobian= needs about .* \(p x nnz = 3 x 36 values .*give vjp= instead"):
        domain(f, jacobian=jacobian, _memory_budget=1000.0)
    assert not calls  # refused before the Jacobian was asked for
    domain(f, jacobian=jacobian, _memory_budget=1e9)  # the same within budget
