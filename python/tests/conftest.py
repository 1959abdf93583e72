"""Shared helpers: the rdfl binary of the same build (RDFL_BINARY, set by ctest) for
comparisons with the CLI, and the source tree (RDFL_SOURCE_DIR) for the docs example."""
import json
import os
import pathlib
import subprocess

import pytest

import rdfl

SOURCE_DIR = pathlib.Path(os.environ.get("RDFL_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def rdfl_binary():
    path = os.environ.get("RDFL_BINARY")
    if not path or not os.path.exists(path):
        pytest.skip("RDFL_BINARY (build/rdfl) not set; ctest sets it")
    return path


@pytest.fixture(scope="session")
def cli(rdfl_binary):
    """cli("train", "--domain", "toy", ...) -> the command's --json output, parsed."""
    def run(*args):
        out = subprocess.run([rdfl_binary, *args, "--json"], capture_output=True, text=True, timeout=120)
        assert out.returncode in (0, 1), out.stderr
        return json.loads(out.stdout)
    return run


def typed(value):
    """value with the type of every leaf made explicit, so that 1 (int) and 1.0 (float)
    compare unequal, as they would in the JSON text."""
    if isinstance(value, dict):
        return {k: typed(v) for k, v in value.items()}
    if isinstance(value, list):
        return [typed(v) for v in value]
    return (type(value).__name__, value)


def without_timing(document):
    """The CLI's and the binding's documents differ only by wall time."""
    return typed({k: v for k, v in document.items() if k != "seconds"})


@pytest.fixture(scope="session")
def toy():
    return rdfl.Domain("toy")
