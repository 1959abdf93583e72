"""The example of docs/python.md runs as written."""
import contextlib
import io
import re

from conftest import SOURCE_DIR


def test_docs_example_runs(tmp_path, monkeypatch):
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    section = text.split("## Example", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/python.md", "exec"), {})
    assert "kernels[1]: row s=0, a=0 sums to 1.9 > 1" in out.getvalue()
