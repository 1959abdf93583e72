"""The GIL is released during solves, threads= gives bit-identical results, concurrent
callers of one Objective are serialised, and value_and_grad leaks no memory."""
import gc
import threading
import time
import tracemalloc

import numpy as np

import rdfl


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_value_and_grad_in_a_loop_leaks_no_memory():
    """Python objects (tuples, arrays, capsules: traced by tracemalloc) and the engine's own
    memory (RSS; 1600 state-action pairs, so a leaked n-vector per call is over 3 MB) stay
    flat over 1000 calls."""
    obj = rdfl.Objective(rdfl.Domain("navigation", size=20), "df")
    theta = np.zeros(4) + 0.1
    for _ in range(50):  # warm up: workspaces, factorisations, allocator arenas
        obj.value_and_grad(theta)
    gc.collect()
    tracemalloc.start()
    traced, rss = tracemalloc.get_traced_memory()[0], rss_bytes()
    for _ in range(1000):
        value, grad = obj.value_and_grad(theta)
    del value, grad
    gc.collect()
    traced_growth = tracemalloc.get_traced_memory()[0] - traced
    tracemalloc.stop()
    assert traced_growth <= 16 << 10, f"Python memory grew by {traced_growth} bytes over 1000 calls"
    assert rss_bytes() - rss <= 1 << 20, "RSS grew by more than 1 MB over 1000 calls"


def test_threads_give_bit_identical_values_and_gradients(toy):
    one = rdfl.Objective(toy, "rdf", pw_points=6, threads=1).value_and_grad([2.2])
    two = rdfl.Objective(toy, "rdf", pw_points=6, threads=2).value_and_grad([2.2])
    assert one[0] == two[0] and np.array_equal(one[1], two[1])


def test_the_gil_is_released_while_rdfl_solves():
    """A Python thread keeps running while another is inside rdfl.train."""
    d = rdfl.Domain("toy")
    done = threading.Event()
    def work():
        rdfl.train(d, "rdf", iterations=3, restarts=1, pw_points=3)
        done.set()
    ticks = []
    worker = threading.Thread(target=work)
    start = time.perf_counter()
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.002)
    worker.join()
    elapsed = time.perf_counter() - start
    gaps = np.diff([start, *ticks, time.perf_counter()])
    assert elapsed > 0.05 and len(ticks) >= 5
    blocked = gaps.max()
    assert blocked < 0.5 * elapsed, f"the main thread was blocked for {blocked:.3f} s of {elapsed:.3f} s"


def test_concurrent_callers_of_one_objective_get_serial_results():
    toy = rdfl.Domain("toy", spacing=1.0)
    obj = rdfl.Objective(toy, "df")
    thetas = [np.array([1.0 + 0.25 * k]) for k in range(8)]
    expected = [rdfl.Objective(toy, "df", planner="newton")(t) for t in thetas]
    results = [None] * len(thetas)
    def work(k):
        results[k] = obj(thetas[k])
    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(thetas))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    np.testing.assert_allclose(results, expected, rtol=1e-9)
