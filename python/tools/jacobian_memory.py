"""The jacobian= path's memory and time per value of dP/dtheta (docs/python.md, "Your own
model class"): a model class of p parameters on the 12-row test MDP of
python/tests/test_tabular.py (3 non-zeros per row, nnz = 36), the Jacobian returned as p
SciPy CSR matrices; prints the peak-RSS growth of building the domain and one DF gradient,
per value (p x nnz), and their times.

    PYTHONPATH=build/python /usr/bin/python3 python/tools/jacobian_memory.py 20000
"""
import resource, time, sys
import numpy as np, scipy.sparse as sp
sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1] / "tests"))
import rdfl
from test_tabular import random_mdp
p = int(sys.argv[1])
mdp = random_mdp(seed=6); del mdp["kernels"]
n_rows, n = mdp["P_true"].shape
rng = np.random.default_rng(0)
rows = np.repeat(np.arange(n_rows), 3)
cols = np.concatenate([rng.choice(n, 3, replace=False) for _ in range(n_rows)])
phi = rng.normal(size=(n_rows * 3, p)) / np.sqrt(p)
def q(theta):
    z = (phi @ theta).reshape(-1, 3); e = np.exp(z - z.max(1, keepdims=True)); return (e / e.sum(1, keepdims=True)).ravel()
def model(theta):
    return sp.csr_matrix((0.97 * q(theta), (rows, cols)), shape=(n_rows, n))
def jacobian(theta):
    qq = q(theta); mean = (qq[:, None] * phi).reshape(-1, 3, p).sum(1)
    dq = 0.97 * qq[:, None] * (phi - np.repeat(mean, 3, axis=0))
    return [sp.csr_matrix((dq[:, j], (rows, cols)), shape=(n_rows, n)) for j in range(p)]
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t = time.time()
d = rdfl.TabularDomain(**mdp, model=model, jacobian=jacobian, theta0=np.zeros(p), lower=-3.0, upper=3.0)
t_build = time.time() - t
obj = rdfl.Objective(d, "df"); t = time.time(); obj.value_and_grad(np.full(p, 0.1)); t_grad = time.time() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(dict(p=p, nnz=n_rows * 3, values=p * n_rows * 3, build_s=round(t_build, 2), grad_s=round(t_grad, 3),
           rss_increase_mb=round((peak - base) / 1024, 1), bytes_per_value=round((peak - base) * 1024 / (p * n_rows * 3), 1)))
