"""rdfl.torch: the DF / RDF objective as a PyTorch function of the transition values.

Any model upstream (a neural network, a table of logits, ...) produces P's values on a
fixed sparsity pattern, a 1-D tensor; ``DecisionObjective`` (an ``nn.Module``) returns
J(P), and autograd's backward receives dJ/dP from rdfl's engine (the adjoint outer
products of docs/architecture.md, step 3: one transposed solve per preference, no
derivative of the model), so the model's own backward gives dJ/dtheta whatever its size.

    import rdfl, rdfl.torch
    J = rdfl.torch.DecisionObjective(rdfl.Domain("navigation", size=8), "rdf")
    loss = -J(P_values)            # P_values: (nnz,) tensor on J.pattern, requires_grad
    loss.backward()

float32 and float64 inputs are accepted (the engine computes in float64; J and the
gradient are returned in the input's dtype); a (B, nnz) input gives B values (one solve
each, in order). Every entry must be in [0, 1] and every row must sum to at most 1 (to
1e-9): float32 softmax rows can sum to 1 + 1e-7, so build P in float64 when rows sum to
one. The solve runs without the GIL. The function is differentiable once (its backward
is not itself differentiable: ``once_differentiable``).
"""
import numpy as _np
import torch as _torch
from torch.autograd.function import once_differentiable as _once_differentiable

from . import TransitionObjective as _TransitionObjective

__all__ = ["DecisionObjective", "ObjectiveFunction"]


class ObjectiveFunction(_torch.autograd.Function):
    """J(P) and dJ/dP from an ``rdfl.TransitionObjective``: ``ObjectiveFunction.apply(values, objective)``."""

    @staticmethod
    def forward(ctx, values, objective):
        if values.dim() not in (1, 2) or values.shape[-1] != objective.num_entries:
            raise ValueError(f"values: expected shape ({objective.num_entries},) or (B, {objective.num_entries}) "
                             f"(P on the objective's pattern), got {tuple(values.shape)}")
        if values.dtype not in (_torch.float32, _torch.float64):
            raise ValueError(f"values: expected float32 or float64, got {values.dtype}")
        rows = values.detach().to(device="cpu", dtype=_torch.float64).reshape(-1, objective.num_entries)
        J = _np.empty(rows.shape[0])
        grads = _np.empty(tuple(rows.shape))
        for b in range(rows.shape[0]):
            J[b], grads[b] = objective.value_and_grad(rows[b].numpy())   # copied, solved without the GIL
        ctx.save_for_backward(_torch.from_numpy(grads).reshape(values.shape))
        out = _torch.from_numpy(J).to(dtype=values.dtype, device=values.device)
        return out[0] if values.dim() == 1 else out

    @staticmethod
    @_once_differentiable
    def backward(ctx, upstream):
        (grads,) = ctx.saved_tensors
        upstream64 = upstream.detach().to(device="cpu", dtype=_torch.float64)
        grad = grads * (upstream64 if grads.dim() == 1 else upstream64.reshape(-1, 1))
        return grad.to(dtype=upstream.dtype, device=upstream.device), None


class DecisionObjective(_torch.nn.Module):
    """J(P) for DF or RDF on a domain, as a module of P's values (no parameters of its own).

    domain: an rdfl.Domain or rdfl.TabularDomain; method: "df" | "rdf"; pattern: a matrix
    whose non-zeros are P's pattern (default: the domain model's); the other keywords are
    rdfl.Objective's (w_train, pw, pw_points, lam, tau, threads, ...).
    """

    def __init__(self, domain, method="rdf", *, pattern=None, **keywords):
        super().__init__()
        self.objective = _TransitionObjective(domain, method, pattern=pattern, **keywords)
        indices, indptr, shape = self.objective.pattern
        self.shape = tuple(shape)
        # The pattern as tensors: entry e is P[row[e], col[e]] (CSR order).
        self.register_buffer("col", _torch.as_tensor(_np.asarray(indices, dtype=_np.int64)), persistent=False)
        counts = _np.diff(_np.asarray(indptr, dtype=_np.int64))
        self.register_buffer("row", _torch.as_tensor(_np.repeat(_np.arange(shape[0]), counts)), persistent=False)
        self.register_buffer("indptr", _torch.as_tensor(_np.asarray(indptr, dtype=_np.int64)), persistent=False)

    @property
    def num_entries(self):
        return self.objective.num_entries

    def default_values(self, dtype=_torch.float64):
        """The pattern's default P (the domain model's at its default theta) as a tensor."""
        return _torch.as_tensor(self.objective.default_values, dtype=dtype)

    def entry_index(self, rows, cols):
        """The pattern entries of (rows[i], cols[i]) as a long tensor (ValueError if one is not in the pattern)."""
        rows = _np.asarray(rows, dtype=_np.int64).ravel()
        cols = _np.asarray(cols, dtype=_np.int64).ravel()
        indptr = self.indptr.numpy()
        col = self.col.numpy()
        out = _np.empty(rows.shape, dtype=_np.int64)
        for i, (r, c) in enumerate(zip(rows, cols)):
            lo, hi = indptr[r], indptr[r + 1]
            k = lo + _np.searchsorted(col[lo:hi], c)
            if k >= hi or col[k] != c:
                raise ValueError(f"entry (row {r}, column {c}) is not in the pattern")
            out[i] = k
        return _torch.as_tensor(out)

    def forward(self, values):
        return ObjectiveFunction.apply(values, self.objective)
