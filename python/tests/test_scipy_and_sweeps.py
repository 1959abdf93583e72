"""scipy.optimize trains DF on the toy to the CLI's result; read_sweep gives a sweep's columns."""
import json
import subprocess

import numpy as np
import pytest
import scipy.optimize

import rdfl


def test_scipy_minimize_trains_df_on_the_toy_to_the_cli_result(cli):
    """L-BFGS-B on -J from starts across the box finds the CLI's DF optimum (Adam, restarts).
    The toy's DF objective is piecewise smooth (interpolation kinks at grid nodes), hence
    the multi-start; spacing 1 keeps the test fast."""
    reference = cli("train", "--domain", "toy", "--domain-option", "spacing=1.0", "--method", "df",
                    "--restarts", "2", "--iterations", "30")
    toy = rdfl.Domain("toy", spacing=1.0)
    obj = rdfl.Objective(toy, "df")
    runs = [scipy.optimize.minimize(obj.neg_value_and_grad, [x0], jac=True, bounds=obj.bounds,
                                    method="L-BFGS-B")
            for x0 in np.linspace(0.6, 5.9, 8)]
    best = min(runs, key=lambda r: r.fun)
    assert -best.fun == pytest.approx(reference["objective"], rel=1e-6)
    assert best.x[0] == pytest.approx(reference["theta"][0], abs=1e-2)
    assert rdfl.evaluate(toy, best.x, w=[1])["J_avg"] == pytest.approx(reference["J_train"], rel=1e-9)


def test_read_sweep_gives_the_rows_as_columns(tmp_path, rdfl_binary):
    out = tmp_path / "sweep"
    subprocess.run([rdfl_binary, "sweep", "--domain", "toy", "--domain-option", "spacing=1.0",
                    "--methods", "df,mle", "--seeds", "2", "--iterations", "2", "--restarts", "1",
                    "--jobs", "1", "--out", str(out)], check=True, capture_output=True)
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    columns = rdfl.read_sweep(out, as_frame=False)
    assert len(rows) == 4 and all(len(c) == 4 for c in columns.values())
    assert columns["J_avg"].dtype == np.float64
    np.testing.assert_array_equal(columns["J_avg"], [r["J_avg"] for r in rows])
    assert list(columns["method"]) == [r["method"] for r in rows]
    assert list(columns["theta"]) == [r["theta"] for r in rows] and isinstance(columns["theta"][0], list)
    with open(out / "results.jsonl", "a") as f:
        f.write('{"key": "torn')  # a cell killed mid-write is not a finished cell
    assert len(rdfl.read_sweep(out, as_frame=False)["J_avg"]) == 4
    try:
        import pandas  # noqa: F401
    except ImportError:
        assert isinstance(rdfl.read_sweep(out), dict)
        with pytest.raises(ImportError):
            rdfl.read_sweep(out, as_frame=True)
    else:
        assert len(rdfl.read_sweep(out)) == 4
