"""rdfl.export writes the files `rdfl export` writes, byte for byte, and returns its
problem.json (both come from cli::ExportProblem; this proves the keywords reach it)."""
import json
import subprocess

import numpy as np
import pytest

import rdfl


def exported(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}




@pytest.mark.parametrize("domain,options,keywords,flags", [
    ("toy", {}, dict(theta=[2.3], lam=0.5, pw="uniform:0.6:1", pw_points=3),
     ["--theta", "2.3", "--lambda", "0.5", "--pw", "uniform:0.6:1", "--pw-points", "3"]),
    ("navigation", {"size": 4}, dict(w_train=0.75, pw_points=3, tau=0.7),
     ["--domain-option", "size=4", "--w-train", "0.75", "--pw-points", "3", "--tau", "0.7"]),
    ("file", {}, dict(lu="klu"), ["--lu", "klu"]),
])
def test_export_equals_cli(rdfl_binary, tmp_path, domain, options, keywords, flags):
    d = rdfl.Domain(domain, **options)
    theta = keywords.pop("theta", None)
    doc = rdfl.export(d, tmp_path / "py", theta, **keywords)
    args = [rdfl_binary, "export", "--domain", domain, *flags, "--out", str(tmp_path / "cli")]
    out = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    py_files, cli_files = exported(tmp_path / "py"), exported(tmp_path / "cli")
    assert list(py_files) == list(cli_files) and len(py_files) == len(doc["files"]) + 1
    assert py_files == cli_files
    assert doc == json.loads(cli_files["problem.json"])
    assert np.isfinite(doc["J_rdf"]) and len(doc["grad"]) == d.num_params


def test_export_bad_input(tmp_path):
    toy = rdfl.Domain("toy")
    with pytest.raises(ValueError, match="^lam: "):
        rdfl.export(toy, tmp_path, lam=-1)
    with pytest.raises(ValueError, match="theta"):
        rdfl.export(toy, tmp_path, [1.0, 2.0])
    with pytest.raises(ValueError, match="^theta: "):
        rdfl.export(toy, tmp_path, [1e9])
    with pytest.raises(ValueError, match="^out: "):
        rdfl.export(toy, "")
    assert not (tmp_path / "problem.json").exists()
