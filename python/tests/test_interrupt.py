"""Ctrl-C during rdfl.train, as a user presses it: a real interpreter running training gets
SIGINT, training stops after its current Adam step and rdfl.TrainingInterrupted (a
KeyboardInterrupt) carries the partial result; a second SIGINT skips the scoring."""
import json
import math
import os
import signal
import subprocess
import sys
import time

import pytest

import rdfl

# Prints "ready" just before training (10^6 steps per restart: minutes of work, so only
# the signal ends it), then one JSON line with what the exception carried. DOMAIN builds
# the domain: a built-in one, or a TabularDomain whose model is a slow Python callable
# (Ctrl-C then lands inside it, where Python's own handler raises KeyboardInterrupt).
CHILD = r"""
import json, sys, time
sys.path.insert(0, TESTS)
import rdfl
DOMAIN
print("ready", flush=True)
try:
    rdfl.train(d, "df", restarts=2, iterations=1000000, pw_points=PW_POINTS)
    print(json.dumps({"returned": True}))
except rdfl.TrainingInterrupted as e:
    print(json.dumps({"is_keyboard_interrupt": isinstance(e, KeyboardInterrupt), "message": str(e),
                      "result": e.result}))
"""

BUILT_IN = 'd = rdfl.Domain("slippery-ring")'
SLOW_CALLABLE = """
from test_callable_model import LogitRows, domain
class Slow(LogitRows):
    def model(self, theta):
        time.sleep(0.05)
        return super().model(theta)
d = domain(Slow())
"""


def interrupt_child(signals, gap=0.3, make_domain=BUILT_IN, pw_points=5):
    """Runs CHILD, sends SIGINT `signals` times (the first `gap` s after "ready", the others
    0.01 s apart) and returns (its parsed last line, seconds from the first signal to exit).
    pw_points sets the size of the scoring's deployed evaluations (not of DF's steps)."""
    code = (CHILD.replace("TESTS", repr(os.path.dirname(os.path.abspath(__file__))))
            .replace("DOMAIN", make_domain).replace("PW_POINTS", str(pw_points)))
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    try:
        assert child.stdout.readline().strip() == "ready"
        time.sleep(gap)
        start = time.monotonic()
        for k in range(signals):
            child.send_signal(signal.SIGINT)
            time.sleep(0.01)
        out, err = child.communicate(timeout=30)
        elapsed = time.monotonic() - start
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 0, err
    return json.loads(out.strip().splitlines()[-1]), elapsed


def test_sigint_stops_train_within_a_step_and_the_exception_carries_the_partial_result():
    got, elapsed = interrupt_child(1)
    assert got.get("is_keyboard_interrupt") is True, got
    # a slippery-ring step takes milliseconds; the bound leaves room for a loaded machine
    assert elapsed < 3.0
    r = got["result"]
    assert r["interrupted"] is True and r["scored"] is True
    assert r["restarts_run"] == 1
    assert 0 <= r["steps_run"] < 1000000
    assert len(r["history"]) == r["steps_run"] + 1
    assert all(math.isfinite(x) for x in r["theta"])
    assert math.isfinite(r["J_train"]) and math.isfinite(r["J_avg"])
    assert f"after {r['steps_run']} Adam steps (restarts run: 1)" in got["message"]


def test_a_second_sigint_skips_the_scoring():
    # 5000 test preferences: each deployed evaluation of the scoring takes 0.2 s or more, so the
    # second signal (0.01 s after the first) lands in the scoring, which then stops.
    got, elapsed = interrupt_child(2, pw_points=5000)
    r = got["result"]
    assert r["interrupted"] is True
    assert elapsed < 3.0
    assert r["scored"] is False, r
    assert r["J_train"] is None and r["J_avg"] is None and r["deployed"] is None
    assert all(math.isfinite(x) for x in r["theta"])


def test_sigint_inside_a_python_model_function_stops_training_the_same_way():
    """The KeyboardInterrupt raised inside the model callable is taken as the stop request
    and the call made again (a model function is pure): training stops at its next step."""
    got, elapsed = interrupt_child(1, make_domain=SLOW_CALLABLE)
    assert got.get("is_keyboard_interrupt") is True, got
    assert elapsed < 5.0  # a step calls the 0.05 s model a few times
    r = got["result"]
    assert r["interrupted"] is True and r["scored"] is True
    assert r["restarts_run"] == 1 and r["steps_run"] < 1000000
    assert all(math.isfinite(x) for x in r["theta"]) and math.isfinite(r["J_avg"])


def test_train_without_a_signal_returns_and_says_not_interrupted(tmp_path):
    r = rdfl.train(rdfl.Domain("slippery-ring"), "df", restarts=1, iterations=3)
    assert r["interrupted"] is False and r["scored"] is True
    assert r["steps_run"] == 3 and r["restarts_run"] == 1


def test_training_interrupted_is_a_keyboard_interrupt():
    assert issubclass(rdfl.TrainingInterrupted, KeyboardInterrupt)
    e = rdfl.TrainingInterrupted({"interrupted": True, "scored": True, "steps_run": 5, "restarts_run": 1})
    assert e.result["steps_run"] == 5
    with pytest.raises(KeyboardInterrupt):
        raise e
