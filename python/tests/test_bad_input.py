"""Bad input from Python raises ValueError (or rdfl.NumericalError) with rdfl's one-line
message; nothing crashes the interpreter."""
import re
import subprocess

import numpy as np
import pytest
import scipy.sparse as sp

import rdfl
from test_tabular import random_mdp, write_files


@pytest.fixture(scope="module")
def mixture():
    return rdfl.Domain("file")  # the built-in 3-state example, 2 parameters


@pytest.mark.parametrize("theta, message", [
    ([1.0, 2.0, 3.0], "theta: expected 2 entries (got 3)"),
    (np.zeros((2, 1)), "theta: expected a 1-D array (got 2-D)"),
    (np.zeros(2, dtype=np.int64), "theta: expected float64 values (got dtype int64)"),
    (np.zeros(2, dtype=np.float32), "theta: expected float64 values (got dtype float32)"),
    (np.array(["a", "b"]), "theta: expected float64 values"),
    (["a", "b"], "theta: expected real numbers (got strings"),
    (["2", "0"], "theta: expected real numbers (got strings"),
    ([True, False], "theta: expected real numbers (got booleans"),
    ((1j, 0.0), "theta: expected real numbers (got complex numbers"),
    ([[0.0], [1.0, 2.0]], "theta: expected real numbers"),
    ("0,1", "theta: expected a float64 numpy array or a list of numbers (got str)"),
    ([np.nan, 0.0], "theta"),
    ([0.0, np.inf], "theta"),
    ([0.0, 11.0], "theta"),
])
def test_bad_theta_raises_value_error(mixture, theta, message):
    obj = rdfl.Objective(mixture, "df")
    for call in (obj, obj.value_and_grad, lambda t: rdfl.evaluate(mixture, t, w=[1]),
                 lambda t: rdfl.gradcheck(mixture, t)):
        with pytest.raises(ValueError, match=None) as info:
            call(theta)
        assert message in str(info.value) and "\n" not in str(info.value)
    obj([0.0, 0.0])  # the objective still works after every refusal


def test_theta_as_ints_tuples_or_a_strided_view_is_read_as_its_values(mixture):
    obj = rdfl.Objective(mixture, "df")
    reference = obj.value_and_grad(np.array([1.0, -2.0]))
    strided = np.array([1.0, 5.0, -2.0, 7.0])[::2]
    for theta in ([1, -2], (1.0, -2.0), [np.int64(1), np.float64(-2.0)], strided):
        value, grad = obj.value_and_grad(theta)
        assert value == reference[0] and np.array_equal(grad, reference[1])


def tabular_errors():
    good = random_mdp(n=3, m=2, kernels=2)
    bad_row = good["kernels"][1].toarray()
    bad_row[0, :] = [0.7, 0.7, 0.0]
    negative = good["P_true"].copy()
    negative[1, 0] = -0.1
    nan_p = good["P_true"].copy()
    nan_p[2, 1] = np.nan
    nan_r = good["rewards"].copy()
    nan_r[0, 0] = np.nan
    wide = np.zeros((12, 6))
    return [
        (dict(P_true=good["P_true"][:5]), "P_true: must be (n*m) x n"),
        (dict(P_true=nan_p), "P_true"),
        (dict(P_true=negative), "P_true"),
        (dict(P_true=good["P_true"].astype(np.int32)), "P_true: expected float64 values (got dtype int32)"),
        (dict(P_true=sp.csr_matrix(good["P_true"], dtype=np.float32)), "P_true: expected float64 values"),
        (dict(P_true=wide[::2, ::2]), "P_true: the array is not contiguous"),
        (dict(P_true="P.mtx"), "P_true: expected a float64 numpy array"),
        (dict(kernels=[good["kernels"][0], bad_row]), "kernels[1]: row s=0, a=0 sums to 1.4 > 1"),
        (dict(kernels=[good["kernels"][0], np.zeros((6, 2))]),
            "kernels[1]: a model kernel must be 6 x 3 (got 6 x 2)"),
        (dict(kernels=[]), "kernels: give at least one model kernel"),
        (dict(kernels="K"), "kernels: expected a list"),
        (dict(rewards=good["rewards"][:4]), "rewards: reward bases must have n*m = 6 rows (got 4)"),
        (dict(rewards=nan_r), "rewards contain NaN or Inf"),
        (dict(rewards=good["rewards"][:, 0]), "rewards: expected a 2-D array (got 1-D)"),
        (dict(d0=np.ones(4) / 4), "d0: the start distribution must be 3 x 1 (got 4 x 1)"),
        (dict(d0=np.array([0.5, 0.2, 0.2])), "start distribution must be non-negative and sum to 1"),
        (dict(gamma=0.0), "gamma must be in (0, 1]"),
        (dict(gamma=float("nan")), "gamma must be in (0, 1]"),
        (dict(tau=-1.0), "tau must be > 0"),
    ], good


@pytest.mark.parametrize("index", range(len(tabular_errors()[0])))
def test_bad_tabular_input_raises_one_value_error(index):
    cases, good = tabular_errors()
    change, message = cases[index]
    with pytest.raises(ValueError) as info:
        rdfl.TabularDomain(**dict(good, **change))
    assert message in str(info.value) and "\n" not in str(info.value)


def test_tabular_and_cli_name_the_same_fault(tmp_path, rdfl_binary):
    """A kernel row above 1 is the same message from arrays as from files (but for the name)."""
    cases, good = tabular_errors()
    bad = dict(good, **cases[7][0])
    with pytest.raises(ValueError) as info:
        rdfl.TabularDomain(**bad)
    with pytest.raises(ValueError) as from_files:
        write_files(tmp_path, dict(bad, kernels=[sp.csr_matrix(k) for k in bad["kernels"]]))
    assert str(info.value).replace("kernels[1]", "K_1.mtx") in str(from_files.value)


@pytest.mark.parametrize("call, message", [
    (lambda: rdfl.Domain("nope"), "nope"),
    (lambda: rdfl.Domain("toy", bogus=1), "bogus"),
    (lambda: rdfl.Domain("toy", spacing="abc"), "spacing"),
    (lambda: rdfl.Domain("toy", seed=-1), "seed: "),
    (lambda: rdfl.Domain("toy", seed=True), "seed: expected a number or text (got a bool)"),
    (lambda: rdfl.Objective(rdfl.Domain("toy"), "xx"), "method: unknown objective 'xx' (accepted: df, rdf)"),
    (lambda: rdfl.Objective(rdfl.Domain("toy"), "rdf", pw="bogus"), "bogus"),
    (lambda: rdfl.Objective(rdfl.Domain("toy"), "rdf", lam=float("nan")), "lam: "),
    (lambda: rdfl.Objective(rdfl.Domain("toy"), "rdf", threads=0), "threads: "),
    (lambda: rdfl.Objective(rdfl.Domain("toy"), "rdf", w_train=[1, 2, 3]), "w_train: "),
    (lambda: rdfl.train(rdfl.Domain("toy"), "bogus"), "bogus"),
    (lambda: rdfl.train(rdfl.Domain("toy"), "df", iterations=2.5), "iterations: "),
    (lambda: rdfl.evaluate(rdfl.Domain("toy"), [2.0]), "give exactly one of w=[...] or pw=SPEC"),
    (lambda: rdfl.gradcheck(rdfl.Domain("toy"), objective="x"), "objective: "),
    (lambda: rdfl.load_plugin("/nonexistent/plugin.so"), "/nonexistent/plugin.so"),
    (lambda: rdfl.read_sweep("/nonexistent/sweep"), "/nonexistent/sweep"),
])
def test_bad_arguments_raise_value_error(call, message):
    with pytest.raises(ValueError) as info:
        call()
    assert message in str(info.value) and "\n" not in str(info.value)
    assert "--" not in str(info.value)  # Python keywords, not the CLI's flags


def keywords_for_flags(text):
    """The CLI message as Python spells it: --flag-name -> flag_name, --lambda -> lam."""
    def keyword(match):
        name = match.group(1).replace("-", "_")
        return "lam" if name == "lambda" else name
    return re.sub(r"(?<![A-Za-z0-9])--([a-z][a-z0-9-]*)", keyword, text)


@pytest.mark.parametrize("args, kwargs", [
    (["--lambda", "-1"], dict(lam=-1)),
    (["--pw", "uniform:0.9:0.1"], dict(pw="uniform:0.9:0.1")),
    (["--tau", "0"], dict(tau=0)),
    (["--pw-points", "0"], dict(pw_points=0)),
    (["--planner", "magic"], dict(planner="magic")),
    (["--w-train", "1.5"], dict(w_train=1.5)),
])
def test_messages_are_the_cli_messages_with_keywords_for_flags(rdfl_binary, args, kwargs):
    out = subprocess.run([rdfl_binary, "train", "--domain", "toy", "--method", "rdf", *args],
                         capture_output=True, text=True)
    assert out.returncode == 2
    with pytest.raises(ValueError) as info:
        rdfl.train(rdfl.Domain("toy"), "rdf", **kwargs)
    assert keywords_for_flags(out.stderr.strip()) == f"rdfl train: error: {info.value}"
    assert re.match(next(iter(kwargs)) + r"[: ]", str(info.value))  # names the keyword given


def test_numerical_failure_is_rdfl_numerical_error_with_the_cli_message(tmp_path, rdfl_binary):
    """γ = 1 with kernels that never terminate: the planner's system is singular."""
    mdp = random_mdp(n=3, m=2, kernels=2, seed=5)
    mdp["gamma"] = 1.0
    mdp["kernels"] = [sp.csr_matrix(K / K.sum(axis=1)) for K in mdp["kernels"]]
    tab = rdfl.TabularDomain(**mdp)
    with pytest.raises(rdfl.NumericalError) as info:
        rdfl.Objective(tab, "df").value_and_grad(np.zeros(2))
    assert issubclass(rdfl.NumericalError, RuntimeError) and "\n" not in str(info.value)
    write_files(tmp_path, mdp)
    out = subprocess.run([rdfl_binary, "gradcheck", "--domain", "file", "--domain-option", f"dir={tmp_path}"],
                         capture_output=True, text=True)
    assert out.returncode == 3
    assert keywords_for_flags(out.stderr.strip()) == f"rdfl gradcheck: numerical failure: {info.value}"
