"""The import-time malloc priming (python/src/malloc_priming.h): cold DF gradients on
navigation at 5·10⁴ pairs stop refaulting their solver vectors as fresh pages, which is
what made them 9-17 % slower from Python than from build/rdfl. Each case runs in a fresh
interpreter, since glibc's thresholds depend on the whole history of the process."""
import json
import os
import subprocess
import sys

import pytest

SCRIPT = r"""
import json, resource, rdfl
d = rdfl.Domain("navigation", size=112)
faults = []
for _ in range(3):
    obj = rdfl.Objective(d, "df")  # cold, as rdfl bench's DF timing
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    obj.value_and_grad(d.default_theta)
    faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
print(json.dumps({"primed": rdfl._rdfl.malloc_primed, "faults": faults}))
"""


def run(priming):
    env = dict(os.environ)
    env.pop("RDFL_MALLOC_PRIMING", None)
    if not priming:
        env["RDFL_MALLOC_PRIMING"] = "0"
    out = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def test_primed_cold_gradients_reuse_their_memory():
    primed = run(True)
    if not primed["primed"]:
        pytest.skip("not glibc: nothing to prime")
    # The first gradient touches its memory for the first time; later ones reuse it.
    assert max(primed["faults"][1:]) < 500, primed
    unprimed = run(False)
    assert unprimed["primed"] is False
    # glibc's untouched defaults: the second cold gradient still gets thousands of fresh
    # pages (6454 at commit 20e36e4's successor, ~8600 before a preference stopped keeping
    # Q^pi). Whether the third does depends on when glibc's adaptive mmap threshold rises
    # past the sizes freed, which moves with every allocation the solvers make; the primed
    # process must not depend on it, which the first assertion checks.
    assert unprimed["faults"][1] > 2000, unprimed
