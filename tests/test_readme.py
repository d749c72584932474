"""Every ```python snippet of the README runs, in order, in one namespace, so none goes stale."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"
SNIPPET = re.compile(r"^```python\n(.*?)^```", re.DOTALL | re.MULTILINE)


def snippets() -> list[str]:
    return SNIPPET.findall(README.read_text(encoding="utf-8"))


def test_the_readme_has_the_snippets_a_notebook_user_needs():
    text = "\n".join(snippets())
    for needed in ("ConventionalSuspension(", ".replace(", "vm.modes(", "scorecard()", "to_control()", '"long"'):
        assert needed in text, needed


def test_every_readme_snippet_runs(monkeypatch):
    monkeypatch.chdir(README.parent)
    namespace: dict = {"__name__": "readme"}
    for k, code in enumerate(snippets()):
        exec(compile(code, f"README.md snippet {k + 1}", "exec"), namespace)
