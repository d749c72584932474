"""Every ```python snippet of the README runs, in order, in one namespace, and prints what the
```text block under it shows, so none goes stale."""

from __future__ import annotations

import contextlib
import doctest
import io
import re
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"
SNIPPET = re.compile(r"^```python\n(.*?)^```\n(?:```text\n(.*?)^```\n)?", re.DOTALL | re.MULTILINE)
"""A python snippet and, right under it, the text block of what it prints (if it prints)."""

OUTPUT_IN_A_COMMENT = re.compile(r"#\s*(\(\d|[A-Z][A-Za-z]+(:|\(|\.[a-z_]+ = ))")
"""A comment that claims a printed result (`# (200, 18, 4)`, `# FrequencyResponse: ...`,
`# Road.speed = ...`), which no test could check: printed results go in the text block."""


def snippets() -> list[str]:
    return [code for code, _ in SNIPPET.findall(README.read_text(encoding="utf-8"))]


def printed_snippets() -> list[tuple[str, str]]:
    return SNIPPET.findall(README.read_text(encoding="utf-8"))


def test_the_readme_has_the_snippets_a_notebook_user_needs():
    text = "\n".join(snippets())
    for needed in ("ConventionalSuspension(", ".replace(", "vm.modes(", "scorecard()", "to_control()", '"long"'):
        assert needed in text, needed


def test_every_readme_snippet_runs_and_prints_what_the_readme_shows(monkeypatch):
    """`...` in a text block stands for any text (doctest's ELLIPSIS)."""
    monkeypatch.chdir(README.parent)
    namespace: dict = {"__name__": "readme"}
    checker = doctest.OutputChecker()
    for k, (code, shown) in enumerate(printed_snippets()):
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            exec(compile(code, f"README.md snippet {k + 1}", "exec"), namespace)
        assert checker.check_output(shown, printed.getvalue(), doctest.ELLIPSIS), (
            f"README.md snippet {k + 1} prints\n{printed.getvalue()}\nbut the README shows\n{shown}"
        )


def test_no_readme_snippet_claims_a_printed_result_in_a_comment():
    claims = [line for code in snippets() for line in code.splitlines() if OUTPUT_IN_A_COMMENT.search(line)]
    assert claims == []
