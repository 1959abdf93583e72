"""rdfl from Python: robust decision-focused model-based RL on rdfl's C++ engine.

The functions here resolve their keywords exactly like the ``rdfl`` command of the same
name (same defaults, same validation, same one-line messages, which name the CLI flag:
``--w-train`` for ``w_train``, ``--lambda`` for ``lam``) and return that command's JSON
document as Python objects. Bad input raises ValueError, a numerical failure raises
rdfl.NumericalError. Solves run without the GIL. See docs/python.md.

rdfl maximises the return J(theta). To minimise, use ``obj.neg_value_and_grad``.
"""
import numbers as _numbers
import os as _os

from . import _rdfl
from ._rdfl import Domain, NumericalError

__all__ = [
    "Domain", "TabularDomain", "Objective", "TransitionObjective", "NumericalError", "TrainingInterrupted", "domains",
    "load_plugin", "train", "evaluate", "gradcheck", "export", "read_sweep", "configure_allocator",
]


class TrainingInterrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) during rdfl.train: training stopped after its current Adam step.

    A KeyboardInterrupt, so a script stops as it would on any Ctrl-C, but it carries what
    training had: ``result`` is the dict rdfl.train returns, with ``result["interrupted"]``
    True, the best theta so far, ``steps_run`` and ``restarts_run``, and the returns scored
    as usual; a second Ctrl-C skips that scoring (``result["scored"]`` False, returns None).
    """

    def __init__(self, result):
        kept = "scored as usual" if result.get("scored") else "not scored (a second Ctrl-C)"
        super().__init__(f"rdfl.train: interrupted after {result.get('steps_run')} Adam steps "
                         f"(restarts run: {result.get('restarts_run')}); the best theta so far is in this "
                         f"exception's .result, {kept}")
        self.result = result


def _preference(value, name):
    """A preference as the CLI writes it: 0.75 (K = 2) or "0.2/0.3/0.5" (any K)."""
    if value is None or isinstance(value, (str, _numbers.Real)):
        return value
    try:
        parts = list(value)
    except TypeError:
        raise ValueError(f"{name}: expected a number, a list of K weights or text like '0.2/0.8'") from None
    return "/".join(_rdfl._flag_text(p, name) for p in parts)


def configure_allocator():
    """Applies the rdfl tool's malloc settings (experiments/api/allocator.h) to this whole
    process: large blocks from the heap and freed memory kept, so the solvers' vectors do
    not come back as fresh pages. It changes malloc for everything else in the
    interpreter too, hence opt-in; without it the module's import-time priming of glibc's
    adaptive thresholds already avoids those page faults (docs/python.md, "Overhead")."""
    _rdfl.configure_allocator()


def domains():
    """The registered domains of both families: a list of {name, description, plugin, family}
    (plugin: its file, or ""; family: "tabular" or "lqr"). rdfl.Domain builds the tabular
    ones; an LQR domain is run with the rdfl binary (docs/python.md, "LQR domains")."""
    return _rdfl.domains()


def load_plugin(path):
    """Loads a domain plugin (a .so built against librdfl, docs/writing-a-domain.md)."""
    _rdfl.load_plugin(_os.fspath(path))


def TabularDomain(P_true, kernels=None, rewards=None, d0=None, gamma=None, tau=None, *, model=None,
                  jacobian=None, vjp=None, theta0=None, lower=None, upper=None, pattern=None, param_names=None,
                  terminates=None, _memory_budget=None):
    """An MDP from arrays: the file domain's model class without files, or your own.

    P_true: the true transitions, (n*m) x n (row s*m + a), a float64 ndarray or SciPy
    sparse matrix; rewards: (n*m) x K reward bases; d0: the start distribution (n,);
    gamma in (0, 1]; tau > 0. The model class is one of:

    - kernels: a list of such matrices, P_theta = sum_j softmax(theta)_j K_j
      (theta in [-10, 10]^J, default 0);
    - model: a callable theta -> P_theta ((n*m) x n, dense or sparse) with jacobian: a
      callable theta -> [dP/dtheta_0, ..., dP/dtheta_{p-1}] (a list of p such matrices or
      a (p, n*m, n) array) and/or vjp: a callable (theta, z) -> z' dP/dtheta (p values; z is
      dJ/dP as a SciPy CSR matrix on the pattern, z.data in pattern order), theta0 the
      default theta (it fixes p), lower/upper the box (numbers or p-vectors; default
      unbounded), pattern an optional matrix whose non-zeros P_theta may also use. One
      derivative is required (rdfl's gradients are exact): the Jacobian is checked against
      central differences of model at theta0 per coordinate, the VJP along 3 random
      directions. With vjp the gradient calls it once, whatever p is; jacobian= holds
      p x nnz values and is refused (ValueError) when they cannot fit in memory.

    terminates: which rows of P_true (and of every kernel or P_theta) may sum below one,
    the missing mass ending the episode: None or "none" (the default: every row sums to
    one, and a row that does not is a ValueError naming it), "any", or a list of rows s*m + a.

    Validated like a plugin's domain: each problem is one ValueError naming the argument
    and the row. An exception raised inside model or jacobian propagates unchanged.
    """
    def required(value, name):
        if value is None:
            raise ValueError(f"{name}: required")
        return value

    rewards, d0 = required(rewards, "rewards"), required(d0, "d0")
    gamma, tau = float(required(gamma, "gamma")), float(required(tau, "tau"))
    if (kernels is None) == (model is None):
        raise ValueError(
            "give either kernels=[K_0, ...] or model=callable (with jacobian=callable), not both")
    if model is None:
        for name, value in dict(jacobian=jacobian, vjp=vjp, theta0=theta0, lower=lower, upper=upper,
                                pattern=pattern, param_names=param_names).items():
            if value is not None:
                raise ValueError(f"{name}: only with model= (the kernel mixture has its own parameters)")
        return _rdfl.tabular_domain(P_true, kernels, rewards, d0, gamma, tau, terminates)
    return _rdfl.callable_model_domain(P_true, rewards, d0, gamma, tau, model, jacobian, vjp, theta0, lower,
                                       upper, pattern, param_names, terminates, _memory_budget)


def _csr(values, pattern):
    import scipy.sparse
    indices, indptr, shape = pattern
    return scipy.sparse.csr_matrix((values, indices, indptr), shape=shape)


class Objective:
    """The DF or RDF objective J(theta) with its implicit gradient.

    ``obj(theta) -> float`` and ``obj.value_and_grad(theta) -> (float, ndarray)`` evaluate
    the objective rdfl maximises; ``obj.neg_value_and_grad`` gives (-J, -grad J) for
    minimisers such as ``scipy.optimize.minimize(obj.neg_value_and_grad, x0, jac=True,
    bounds=obj.bounds)``. Each evaluation warm-starts from the previous one.
    """

    def __init__(self, domain, method="rdf", *, w_train=None, pw=None, pw_points=None, pw_rule=None,
                 lam=None, tau=None, threads=None, planner=None, lu=None, tolerance=None, preconditioner=None,
                 grad_mode=None):
        self._impl = _rdfl.Objective(domain, method, dict(
            w_train=_preference(w_train, "w_train"), pw=pw, pw_points=pw_points, pw_rule=pw_rule, lam=lam,
            tau=tau, threads=threads, planner=planner, lu=lu, tolerance=tolerance,
            preconditioner=preconditioner, grad_mode=grad_mode))
        self.domain = domain
        self.method = method

    def __call__(self, theta):
        """J(theta), a float; theta: p numbers (float64 array of shape (p,), or a list)."""
        return self._impl(theta)

    def value_and_grad(self, theta):
        """(J(theta), dJ/dtheta): a float and a float64 array of shape (p,), the implicit
        gradient (paper Eq 8-9) unless grad_mode says otherwise; theta as for __call__."""
        return self._impl.value_and_grad(theta)

    def neg_value_and_grad(self, theta):
        """(-J, -dJ/dtheta) for minimisers (scipy.optimize.minimize(..., jac=True))."""
        value, grad = self._impl.value_and_grad(theta)
        return -value, -grad

    def value_grad_and_dP(self, theta):
        """(J, grad J, dJ/dP): dJ/dP is the gradient with respect to P_theta's entries, a
        float64 array in the order of ``pattern`` (``to_csr`` makes it a SciPy matrix);
        grad J = (dJ/dP)' dP/dtheta. Computed with grad_mode='ift' (the default) only."""
        return self._impl.value_grad_and_dP(theta)

    @property
    def pattern(self):
        """P_theta's sparsity pattern as CSR (indices, indptr, shape), rows s*m + a."""
        return self._impl.pattern

    def to_csr(self, values):
        """Values on the pattern (P, or dJ/dP) as a scipy.sparse.csr_matrix."""
        return _csr(values, self._impl.pattern)

    @property
    def bounds(self):
        """The model's box as a list of (lower, upper), the form scipy.optimize takes."""
        return list(zip(self.domain.lower_bounds.tolist(), self.domain.upper_bounds.tolist()))

    @property
    def tau(self):
        """The soft-Bellman temperature the objective plans with (float)."""
        return self._impl.tau

    @property
    def terms(self):
        """The weighted preferences of the objective: list of {w, weight, role}."""
        return self._impl.terms

    @property
    def health(self):
        """The health record of the last evaluation (as in train's JSON)."""
        return self._impl.health

    @property
    def term_values(self):
        """J of each term at the last evaluation."""
        return self._impl.term_values

    @property
    def evaluations(self):
        """How many times J was evaluated so far (int)."""
        return self._impl.evaluations


class TransitionObjective(Objective):
    """The DF or RDF objective as a function of P's values alone: "here is P on this
    pattern, give me J and dJ/dP" (any model upstream, e.g. rdfl.torch).

    ``obj.value_and_grad(P_values) -> (J, dJ/dP)``: P_values is a float64 array on
    ``pattern`` (CSR order; every entry in [0, 1], rows summing to at most 1), dJ/dP the
    same shape. pattern: a matrix whose non-zeros are P's pattern, their values the
    default P (``default_values``); default: the domain model's pattern and its P at the
    default theta. The other keywords are Objective's. The solve releases the GIL.
    """

    def __init__(self, domain, method="rdf", *, pattern=None, w_train=None, pw=None, pw_points=None,
                 pw_rule=None, lam=None, tau=None, threads=None, planner=None, lu=None, tolerance=None,
                 preconditioner=None):
        self._impl = _rdfl.Objective(domain, method, dict(
            w_train=_preference(w_train, "w_train"), pw=pw, pw_points=pw_points, pw_rule=pw_rule, lam=lam,
            tau=tau, threads=threads, planner=planner, lu=lu, tolerance=tolerance,
            preconditioner=preconditioner), True, pattern)
        self.domain = domain
        self.method = method

    @property
    def default_values(self):
        """The default P on the pattern (float64 array)."""
        return self._impl.default_theta

    @property
    def num_entries(self):
        """The pattern's number of entries: the length of P's values (int)."""
        return len(self._impl.pattern[0])

    @property
    def bounds(self):
        """[(0, 1)] per entry of P's values, the form scipy.optimize takes."""
        return [(0.0, 1.0)] * self.num_entries


def train(domain, method="rdf", *, w_train=None, pw=None, pw_points=None, pw_rule=None, lam=None,
          delta=None, dual_steps=None, seed=None, restarts=None, iterations=None, learning_rate=None,
          grad_mode=None, policy=None, tau=None, threads=None, planner=None, lu=None, tolerance=None,
          preconditioner=None, pw_schedule=None):
    """Trains theta with mle | df | rdf | true; returns `rdfl train --json`'s document as a dict.

    seed defaults to the domain's instance seed, as `--seed` sets both on the CLI.
    Ctrl-C stops training after its current Adam step and raises rdfl.TrainingInterrupted
    (a KeyboardInterrupt) whose ``result`` is the partial result (docs/python.md).
    """
    result = _rdfl.train(domain, method, dict(
        w_train=_preference(w_train, "w_train"), pw=pw, pw_points=pw_points, pw_rule=pw_rule, lam=lam,
        delta=delta, dual_steps=dual_steps, seed=seed, restarts=restarts, iterations=iterations,
        learning_rate=learning_rate, grad_mode=grad_mode, policy=policy, tau=tau, threads=threads,
        planner=planner, lu=lu, tolerance=tolerance, preconditioner=preconditioner, pw_schedule=pw_schedule))
    if result.get("interrupted"):
        raise TrainingInterrupted(result)
    return result


def evaluate(domain, theta=None, *, w=None, pw=None, pw_points=None, pw_rule=None, policy=None, tau=None,
             planner=None, lu=None, tolerance=None):
    """Deployed returns of the policy planned with theta (None: the true dynamics, --true-model)
    at the preferences w (a list) or over the quadrature of pw; `rdfl evaluate --json`'s dict."""
    if w is not None:
        if isinstance(w, (str, _numbers.Real)):
            w = [w]
        w = [_preference(x, "w") for x in w]
    return _rdfl.evaluate(domain, theta, dict(w=w, pw=pw, pw_points=pw_points, pw_rule=pw_rule, policy=policy,
                                              tau=tau, planner=planner, lu=lu, tolerance=tolerance))


def gradcheck(domain, theta=None, *, objective="df", w_train=None, lam=None, pw=None, pw_points=None, pw_rule=None,
              rtol=None, atol=None, fd_step=None, tau=None, threads=None, planner=None, lu=None, tolerance=None,
              preconditioner=None):
    """The implicit gradient at theta (default: the model's default) checked every way;
    `rdfl gradcheck --json`'s dict (its "ok" is the CLI's exit status 0). rtol, atol and
    fd_step ("auto" or a relative step) are --rtol, --atol and --fd-step (docs/cli.md)."""
    return _rdfl.gradcheck(domain, theta, objective, dict(
        w_train=_preference(w_train, "w_train"), lam=lam, pw=pw, pw_points=pw_points, pw_rule=pw_rule, rtol=rtol,
        atol=atol, fd_step=fd_step, tau=tau, threads=threads, planner=planner, lu=lu, tolerance=tolerance,
        preconditioner=preconditioner))


def export(domain, out, theta=None, *, w_train=None, lam=None, pw=None, pw_points=None, pw_rule=None,
           tau=None, threads=None, planner=None, lu=None, tolerance=None, preconditioner=None):
    """Writes the problem at theta (default: the model's default) into the folder out, as
    `rdfl export` does (P_theta, its derivatives, P*, rewards, d0 as Matrix Market files),
    and returns the problem.json document it wrote last (J_rdf, grad, files, ...)."""
    return _rdfl.export(domain, _os.fspath(out), theta, dict(
        w_train=_preference(w_train, "w_train"), lam=lam, pw=pw, pw_points=pw_points, pw_rule=pw_rule,
        tau=tau, threads=threads, planner=planner, lu=lu, tolerance=tolerance, preconditioner=preconditioner))


def read_sweep(folder, *, as_frame=None):
    """The finished cells of an `rdfl sweep` folder (its results.jsonl; a torn last line is
    not a finished cell and is skipped), as columns.

    Returns a pandas DataFrame when pandas is importable (as_frame=None) or as_frame=True,
    else a dict of column name -> NumPy array: float64 for numeric columns (NaN where a row
    lacks the field), object arrays for text, lists and objects (per_w, theta, health, ...).
    """
    from ._columns import rows_to_columns
    rows = _rdfl.sweep_rows(_os.fspath(folder))
    columns = rows_to_columns(rows)
    if as_frame is False:
        return columns
    try:
        import pandas
    except ImportError:
        if as_frame:
            raise
        return columns
    return pandas.DataFrame(columns)


for _path in _rdfl.plugin_paths_from_environment():
    try:
        _rdfl.load_plugin(_path)
    except ValueError as _e:
        raise ValueError(f"RDFL_PLUGIN_PATH: {_e}") from None
