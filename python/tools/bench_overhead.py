"""The binding's overhead on one DF gradient: `rdfl bench` (C++) against
rdfl.Objective(...).value_and_grad from Python, on the same domain and θ, both cold (a
fresh objective per repeat, its construction not timed, as `rdfl bench` does), CPU
seconds of the process (robust to other jobs on a shared machine), fastest of --repeat,
and the page faults of every call.

    PYTHONPATH=build/python /usr/bin/python3 python/tools/bench_overhead.py build/rdfl --size 112 --repeat 5 \
        [--configure-allocator]

By default the module's import-time malloc priming is on (python/src/malloc_priming.h);
RDFL_MALLOC_PRIMING=0 in the environment measures glibc's untouched defaults.
"""
import argparse
import json
import resource
import subprocess
import time

import rdfl


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rdfl_binary")
    parser.add_argument("--size", type=int, default=112, help="navigation N: 4*N^2 state-action pairs")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--rounds", type=int, default=3, help="alternate C++ and Python this many times")
    parser.add_argument("--configure-allocator", action="store_true",
                        help="rdfl.configure_allocator() first: the malloc settings build/rdfl applies in main()")
    args = parser.parse_args()
    if args.configure_allocator:
        rdfl.configure_allocator()

    domain = rdfl.Domain("navigation", size=args.size)
    theta = domain.default_theta
    cpp, py, py_faults = [], [], []
    for _ in range(args.rounds):
        out = subprocess.run([args.rdfl_binary, "bench", "--domain", "navigation", "--size", str(args.size),
                              "--pw-points", "3", "--repeat", str(args.repeat), "--json"],
                             check=True, capture_output=True, text=True)
        bench = json.loads(out.stdout)
        cpp.append(bench["df_cpu_seconds"])
        best = float("inf")
        for _ in range(args.repeat):
            obj = rdfl.Objective(domain, "df")
            faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
            start = time.process_time()
            value, grad = obj.value_and_grad(theta)
            seconds = time.process_time() - start
            py_faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - faults)
            best = min(best, seconds)
        py.append(best)
        assert value == bench["df_value"] and grad.tolist() == bench["df_gradient"], "not the same gradient"
    # An upper bound of the per-call cost of the binding itself: a whole DF gradient on
    # the file domain's 3-state example (conversion, GIL release, lock, tuple, and the
    # engine's own work on a 6-row problem).
    tiny = rdfl.Objective(rdfl.Domain("file"), "df")
    theta_tiny = tiny.domain.default_theta
    tiny.value_and_grad(theta_tiny)
    calls = 2000
    start = time.process_time()
    for _ in range(calls):
        tiny.value_and_grad(theta_tiny)
    per_call = (time.process_time() - start) / calls
    c, p = min(cpp), min(py)
    report = {"configure_allocator": args.configure_allocator, "malloc_primed": rdfl._rdfl.malloc_primed,
              "state_action_pairs": domain.num_rows, "cpp_df_cpu_seconds": c, "python_df_cpu_seconds": p,
              "overhead_percent": 100.0 * (p - c) / c, "cpp_rounds": cpp, "python_rounds": py,
              "python_page_faults": py_faults,
              "whole_call_on_3_states_seconds": per_call,
              "whole_call_on_3_states_percent_of_cpp": 100.0 * per_call / c}
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
