"""rdfl.torch: the objective as a torch.autograd.Function of P's values.

torch.autograd.gradcheck (float64) at random interior P on toy, navigation and
slippery-ring, DF and RDF; float32 and batched inputs; the theta-gradient of a torch
model through rdfl.torch equals rdfl's own (Jet route) to 1e-10; the docs' PyTorch
example (an MLP model class on navigation trained by DF and RDF) runs as written."""
import contextlib
import io
import re

import numpy as np
import pytest

torch = pytest.importorskip(
    "torch", reason="PyTorch is not installed (Debian: python3-torch, which setup.sh installs): rdfl.torch untested")

import rdfl  # noqa: E402
import rdfl.torch  # noqa: E402
from conftest import SOURCE_DIR  # noqa: E402

# Small instances: gradcheck perturbs every entry of P (2 solves each): the toy at its
# coarsest spacing (169 states, 1430 entries), navigation 3 x 3 (132), the ring (72).
DOMAINS = [("toy", {"spacing": 2.0}), ("navigation", {"size": 3}), ("slippery-ring", {})]
METHODS = [("df", {}), ("rdf", {"pw_points": 3, "lam": 0.5})]
# gradcheck's central-difference step: at 1e-6 the differences' own noise (J is solved to
# ~1e-13 relative, divided by 2h) reaches 1e-6 on navigation; at 1e-5 it is ~1e-8, below atol.
FD_STEP = 1e-5


def interior_values(objective, seed):
    """Random P on the pattern: entries in (0.05, 1), each row rescaled to sum to a random
    value in [0.6, 0.9], so every entry stays inside (0, 1) and every row below 1 by far
    more than the finite-difference step."""
    rng = np.random.default_rng(seed)
    indices, indptr, shape = objective.objective.pattern
    values = rng.uniform(0.05, 1.0, size=len(indices))
    for r in range(shape[0]):
        lo, hi = indptr[r], indptr[r + 1]
        if hi > lo:
            values[lo:hi] *= rng.uniform(0.6, 0.9) / values[lo:hi].sum()
    assert values.min() > 10 * FD_STEP
    return torch.tensor(values, dtype=torch.float64, requires_grad=True)


@pytest.mark.parametrize("name,options", DOMAINS)
@pytest.mark.parametrize("method,keywords", METHODS)
def test_gradcheck_at_random_interior_P(name, options, method, keywords):
    J = rdfl.torch.DecisionObjective(rdfl.Domain(name, **options), method, **keywords)
    for seed in range(2):
        P = interior_values(J, seed)
        # The differences' noise is J's (solved to ~1e-13 relative) over the step: an
        # absolute tolerance of 2e-7 |J| (measured errors: 1.9e-6 on the toy, J = 52, γ = 1;
        # 1.4e-8 on navigation) and 1e-5 relative.
        atol = 2e-7 * max(1.0, abs(J(P).item()))
        assert torch.autograd.gradcheck(J, (P,), eps=FD_STEP, atol=atol, rtol=1e-5)


def test_gradcheck_catches_a_wrong_gradient():
    """The same gradcheck fails when dJ/dP is off by 0.1 % (it can fail)."""
    J = rdfl.torch.DecisionObjective(rdfl.Domain("slippery-ring"), "df")

    class Wrong(torch.autograd.Function):
        @staticmethod
        def forward(ctx, values):
            value, grad = J.objective.value_and_grad(values.detach().numpy())
            ctx.save_for_backward(torch.from_numpy(grad * 1.001))
            return values.new_tensor(value)

        @staticmethod
        def backward(ctx, upstream):
            return upstream * ctx.saved_tensors[0]

    P = interior_values(J, 7)
    atol = 2e-7 * max(1.0, abs(J(P).item()))
    assert torch.autograd.gradcheck(J, (P,), eps=FD_STEP, atol=atol, rtol=1e-5)
    assert not torch.autograd.gradcheck(Wrong.apply, (P,), eps=FD_STEP, atol=atol, rtol=1e-5, raise_exception=False)


def test_float32_and_batches_are_computed_in_float64():
    J = rdfl.torch.DecisionObjective(rdfl.Domain("navigation", size=3), "rdf", pw_points=3)
    P64 = interior_values(J, 1)
    value64 = J(P64)
    (grad64,) = torch.autograd.grad(value64, P64)
    P32 = P64.detach().float().requires_grad_()
    value32 = J(P32)
    (grad32,) = torch.autograd.grad(value32, P32)
    assert value32.dtype == torch.float32 and grad32.dtype == torch.float32
    # float32 in: the engine sees the rounded P, computes in float64, rounds J and dJ/dP.
    reference, reference_grad = J.objective.value_and_grad(P32.detach().double().numpy())
    assert value32.item() == np.float32(reference)
    assert np.array_equal(grad32.numpy(), reference_grad.astype(np.float32))
    assert abs(value32.item() - value64.item()) <= 1e-5 * abs(value64.item())
    # A batch of two: two values, and each row's gradient is its own.
    batch = torch.stack([P64.detach(), interior_values(J, 2).detach()]).requires_grad_()
    values = J(batch)
    assert values.shape == (2,)
    assert values[0].item() == pytest.approx(value64.item(), rel=1e-12)
    weights = torch.tensor([2.0, -1.0], dtype=torch.float64)
    (g,) = torch.autograd.grad((weights * values).sum(), batch)
    assert torch.allclose(g[0], 2.0 * grad64, rtol=1e-9, atol=0)


def test_bad_inputs_are_value_errors():
    J = rdfl.torch.DecisionObjective(rdfl.Domain("slippery-ring"), "df")
    with pytest.raises(ValueError, match="expected shape"):
        J(torch.zeros(J.num_entries + 1, dtype=torch.float64))
    with pytest.raises(ValueError, match="float32 or float64"):
        J(torch.zeros(J.num_entries, dtype=torch.int64))
    with pytest.raises(ValueError, match="outside its bounds"):
        J(torch.full((J.num_entries,), 1.5, dtype=torch.float64))


def navigation_model_in_torch(J, N, theta):
    """navigation's 4-parameter model class (domains/navigation) written in torch: offsets
    north, east, south, west, stay from softmax(move [k = a] + stay [k = stay] + east
    [k = east] + north [k = north]), a wall bouncing back to s."""
    m = 4
    s = np.repeat(np.arange(N * N), m)
    a = np.tile(np.arange(m), N * N)
    x, y = s % N, s // N
    dest = np.stack([np.where(y + 1 < N, s + N, s), np.where(x + 1 < N, s + 1, s), np.where(y > 0, s - N, s),
                     np.where(x > 0, s - 1, s), s], axis=1)
    slots = J.entry_index(np.repeat(s * m + a, 5), dest.ravel())
    logits = torch.zeros(N * N * m, 5, dtype=torch.float64)
    logits = logits + theta[0] * torch.nn.functional.one_hot(torch.as_tensor(a), 5)
    logits = logits + torch.stack([0 * theta[1]] * 4 + [theta[1]]) + torch.stack(
        [theta[3], theta[2], 0 * theta[2], 0 * theta[2], 0 * theta[2]])
    q = torch.softmax(logits, dim=1).reshape(-1)
    return torch.zeros(J.num_entries, dtype=torch.float64).index_add(0, slots, q)


@pytest.mark.parametrize("method,keywords", METHODS)
def test_theta_gradient_through_torch_equals_rdfl(method, keywords):
    """dJ/dtheta by torch's backward through rdfl.torch equals rdfl's IFT gradient of the
    same model class (Jet passes) to 1e-10, at several theta."""
    N = 5
    nav = rdfl.Domain("navigation", size=N)
    J = rdfl.torch.DecisionObjective(nav, method, **keywords)
    reference = rdfl.Objective(nav, method, **keywords)
    rng = np.random.default_rng(3)
    for _ in range(4):
        theta_np = nav.default_theta + rng.uniform(-0.5, 0.5, size=4)
        theta = torch.tensor(theta_np, requires_grad=True)
        P = navigation_model_in_torch(J, N, theta)
        data, _, _, _ = nav.transitions_csr(theta_np)
        assert np.allclose(P.detach().numpy(), data, rtol=0, atol=1e-15)  # the same P_theta, entry by entry
        value = J(P)
        (grad,) = torch.autograd.grad(value, theta)
        J_ref, grad_ref = reference.value_and_grad(theta_np)
        assert value.item() == pytest.approx(J_ref, rel=1e-11)
        assert np.abs(grad.numpy() - grad_ref).max() <= 1e-10 * np.abs(grad_ref).max()


def test_docs_pytorch_example_runs(tmp_path, monkeypatch):
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    section = text.split("## PyTorch\n", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/python.md", "exec"), {})
    assert "MLP" in out.getvalue()
