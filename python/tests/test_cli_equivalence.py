"""train / evaluate / gradcheck from Python give the CLI's JSON documents, number for
number (the binding builds them with the CLI's own code; this proves the keywords reach
the same settings)."""
import pytest

import rdfl
from conftest import typed, without_timing


@pytest.mark.parametrize("method", ["df", "rdf", "mle", "true"])
def test_train_equals_cli_on_toy(cli, toy, method):
    py = rdfl.train(toy, method, iterations=4, restarts=2, lam=0.5, pw="uniform:0.5:1", pw_points=3)
    args = ["train", "--domain", "toy", "--method", method, "--iterations", "4", "--restarts", "2",
            "--lambda", "0.5", "--pw", "uniform:0.5:1", "--pw-points", "3"]
    assert without_timing(py) == without_timing(cli(*args))


def test_train_keywords_and_options_equal_cli(cli):
    d = rdfl.Domain("toy", seed=3, spacing=1.0)
    py = rdfl.train(d, "df", w_train=0.75, iterations=5, restarts=1, learning_rate=0.2, policy="soft",
                    tau=0.7, lu="klu", tolerance=1e-11, threads=2)
    args = ["train", "--domain", "toy", "--seed", "3", "--domain-option", "spacing=1.0", "--method", "df",
            "--w-train", "0.75", "--iterations", "5", "--restarts", "1", "--learning-rate", "0.2",
            "--policy", "soft", "--tau", "0.7", "--lu", "klu", "--tolerance", "1e-11", "--threads", "2"]
    assert without_timing(py) == without_timing(cli(*args))


def test_evaluate_equals_cli(cli, toy):
    assert typed(rdfl.evaluate(toy, [2.0], w=[0.5, 1])) == typed(
        cli("evaluate", "--domain", "toy", "--theta", "2.0", "--w", "0.5,1"))
    assert typed(rdfl.evaluate(toy, None, pw="uniform:0.5:1", pw_points=3, policy="soft")) == typed(
        cli("evaluate", "--domain", "toy", "--true-model", "--pw", "uniform:0.5:1", "--pw-points", "3",
            "--policy", "soft"))


@pytest.mark.parametrize("objective", ["df", "rdf"])
def test_gradcheck_equals_cli(cli, toy, objective):
    py = rdfl.gradcheck(toy, [2.3], objective=objective, lam=2, pw="uniform:0.6:1", pw_points=3)
    assert py["ok"], py["failures"]
    assert typed(py) == typed(cli("gradcheck", "--domain", "toy", "--theta", "2.3", "--objective", objective,
                                  "--lambda", "2", "--pw", "uniform:0.6:1", "--pw-points", "3"))
    if objective == "df":  # every default (θ, w) as the CLI's; RDF's default P(w) is 11 points, slow
        assert typed(rdfl.gradcheck(toy)) == typed(cli("gradcheck", "--domain", "toy"))


def test_navigation_equals_cli(cli):
    d = rdfl.Domain("navigation", size=4)
    assert typed(rdfl.gradcheck(d)) == typed(
        cli("gradcheck", "--domain", "navigation", "--domain-option", "size=4"))
    py = rdfl.train(d, "rdf", iterations=3, restarts=1, pw_points=3)
    args = ["train", "--domain", "navigation", "--domain-option", "size=4", "--method", "rdf",
            "--iterations", "3", "--restarts", "1", "--pw-points", "3"]
    assert without_timing(py) == without_timing(cli(*args))


def test_objective_equals_train_objective():
    """Objective(...) is the objective train maximises: at train's θ it gives train's value."""
    toy = rdfl.Domain("toy", spacing=1.0)
    result = rdfl.train(toy, "rdf", iterations=4, restarts=1, lam=1.0)
    obj = rdfl.Objective(toy, "rdf", lam=1.0)
    assert obj(result["theta"]) == pytest.approx(result["objective"], rel=1e-10)
