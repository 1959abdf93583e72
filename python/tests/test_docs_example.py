"""The examples of docs/python.md run as written."""
import contextlib
import io
import re

import pytest

from conftest import SOURCE_DIR


@pytest.mark.parametrize("heading,expected", [
    ("## Example", "kernels[1]: row s=0, a=0 sums to 1.9 > 1"),
    ("## Your own model class", "but central differences of model give"),
])
def test_docs_example_runs(tmp_path, monkeypatch, heading, expected):
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    section = text.split(heading + "\n", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/python.md", "exec"), {})
    assert expected in out.getvalue()
