"""The RDF gradient of an MLP model class on navigation, through rdfl.torch and through
the C++ VJP route (TabularDomain(model=, vjp=)), against the built-in 4-parameter
model's gradient (Jet passes) plus the network's own forward and backward.

    PYTHONPATH=build/python /usr/bin/python3 python/tools/bench_torch_mlp.py --size 112 \\
        --params 100,10000,1000000 --repeat 3

Each configuration runs in a fresh interpreter (its peak RSS is the process's); every
timing is the fastest of --repeat cold evaluations (a fresh objective each, its
construction included on every side, as it is cheap), CPU seconds of the process (one
torch thread; robust to other jobs on a shared machine). The MLP: features (x, y, one-hot a) of each
state-action pair -> two tanh layers of width h -> 5 logits over the candidate cells;
h is chosen so that p is closest to the requested count. Prints one JSON line per p.
"""
import argparse
import json
import resource
import subprocess
import sys
import time

import numpy as np


def mlp_width(p):
    # p(h) = 7h + (h + 1)h + 5(h + 1) for 6 inputs, two hidden layers of width h, 5 outputs.
    return min(range(1, 4000), key=lambda h: abs(7 * h + (h + 1) * h + 5 * (h + 1) - p))


def one(size, params, repeat, method, pw_points):
    import torch
    import scipy.sparse as sp
    import rdfl
    import rdfl.torch

    torch.set_num_threads(1)
    N, m = size, 4
    nav = rdfl.Domain("navigation", size=N)
    # Explicit, so that the array domain (whose defaults are the file domain's) solves the same terms.
    defaults = nav.defaults
    keywords = dict(w_train=float(defaults["w_train"]))
    if method == "rdf":
        keywords.update(pw=defaults["pw"], pw_points=pw_points, lam=defaults["lam"])
    J = rdfl.torch.DecisionObjective(nav, method, **keywords)
    s = np.repeat(np.arange(N * N), m)
    a = np.tile(np.arange(m), N * N)
    x, y = s % N, s // N
    cells = np.stack([np.where(y + 1 < N, s + N, s), np.where(x + 1 < N, s + 1, s), np.where(y > 0, s - N, s),
                      np.where(x > 0, s - 1, s), s], axis=1)
    slots = J.entry_index(np.repeat(s * m + a, 5), cells.ravel())
    features = torch.tensor(np.column_stack([x / (N - 1), y / (N - 1), np.eye(m)[a]]))
    h = mlp_width(params)
    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(6, h), torch.nn.Tanh(), torch.nn.Linear(h, h), torch.nn.Tanh(),
                              torch.nn.Linear(h, 5)).double()
    weights = list(net.parameters())
    p = sum(w.numel() for w in weights)

    def P_of_net():
        q = torch.softmax(net(features), dim=1)
        return torch.zeros(J.num_entries, dtype=torch.float64).index_add(0, slots, q.reshape(-1))

    def best(f):
        times = []
        for _ in range(repeat):
            start = time.process_time()
            f()
            times.append(time.process_time() - start)
        return min(times)

    theta4 = nav.default_theta
    four = best(lambda: rdfl.Objective(nav, method, **keywords).value_and_grad(theta4))
    z = torch.randn(J.num_entries, dtype=torch.float64)
    network = best(lambda: torch.autograd.grad(P_of_net(), weights, grad_outputs=z))

    def through_torch():
        J_fresh = rdfl.torch.DecisionObjective(nav, method, **keywords)
        value = J_fresh(P_of_net())
        torch.autograd.grad(value, weights)
    torch_path = best(through_torch)

    # The C++ VJP route: the same MDP as arrays, the MLP as model= with vjp= (one torch backward).
    data, indices, indptr, shape = nav.true_transitions_csr()
    P_true = sp.csr_matrix((data, indices, indptr), shape=shape)
    pattern = sp.csr_matrix((np.ones_like(data), indices, indptr), shape=shape)
    sizes = [w.numel() for w in weights]

    def load(theta):
        with torch.no_grad():
            for w, chunk in zip(weights, torch.split(torch.as_tensor(theta), sizes)):
                w.copy_(chunk.reshape(w.shape))

    def model(theta):
        load(theta)
        with torch.no_grad():
            values = P_of_net().numpy()
        return sp.csr_matrix((values, indices, indptr), shape=shape)

    def vjp(theta, zz):
        load(theta)
        grads = torch.autograd.grad(P_of_net(), weights, grad_outputs=torch.as_tensor(zz.data))
        return torch.cat([g.reshape(-1) for g in grads]).numpy()

    theta0 = torch.cat([w.detach().reshape(-1) for w in weights]).numpy().copy()
    start = time.perf_counter()
    mdp = rdfl.TabularDomain(P_true, rewards=nav.rewards, d0=nav.d0, gamma=nav.gamma, tau=nav.tau, model=model,
                             vjp=vjp, theta0=theta0, lower=-10.0, upper=10.0, pattern=pattern)
    build = time.perf_counter() - start
    cpp_vjp = best(lambda: rdfl.Objective(mdp, method, **keywords).value_and_grad(theta0))
    # The two routes give the same gradient.
    load(theta0)
    value = J(P_of_net())
    g_torch = torch.cat([g.reshape(-1) for g in torch.autograd.grad(value, weights)]).numpy()
    _, g_cpp = rdfl.Objective(mdp, method, **keywords).value_and_grad(theta0)
    agree = float(np.abs(g_torch - g_cpp).max() / np.abs(g_cpp).max())
    return dict(size=size, pairs=4 * N * N, method=method, p=p, width=h, four_param_gradient_s=four,
                network_forward_backward_s=network, torch_path_s=torch_path, cpp_vjp_path_s=cpp_vjp,
                torch_over_budget=torch_path / (four + network), cpp_vjp_over_budget=cpp_vjp / (four + network),
                tabular_domain_build_s=build, routes_max_rel_difference=agree,
                peak_rss_mb=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=112, help="navigation N: 4*N^2 state-action pairs")
    parser.add_argument("--params", default="100,10000,1000000")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--method", default="rdf", choices=["df", "rdf"])
    parser.add_argument("--pw-points", type=int, default=11)
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one(args.size, args.one, args.repeat, args.method, args.pw_points)))
        return
    for p in [int(v) for v in args.params.split(",")]:
        out = subprocess.run([sys.executable, __file__, "--size", str(args.size), "--repeat", str(args.repeat),
                              "--method", args.method, "--pw-points", str(args.pw_points), "--one", str(p)],
                             check=True, capture_output=True, text=True)
        print(out.stdout.strip(), flush=True)


if __name__ == "__main__":
    main()
