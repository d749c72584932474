"""The library's boundary: `vehicle_model/__init__.py` opens with a map of every public name,
and the page imports only public names (no private helper, no submodule)."""

from __future__ import annotations

import re
from pathlib import Path

import vehicle_model as vm

ROOT = Path(__file__).resolve().parent.parent
MAP_ENTRY = re.compile(r"^   ([A-Za-z_0-9, ]+?)\s+--", re.MULTILINE)


def _mapped_names() -> set[str]:
    doc = vm.__doc__ or ""
    names: set[str] = set()
    lines = doc.splitlines()
    for k, line in enumerate(lines):
        if MAP_ENTRY.match(line + "\n"):
            names |= {name.strip() for name in line.split("--")[0].split(",") if name.strip()}
            if k and lines[k - 1].rstrip().endswith(","):  # an entry wrapped over two lines
                names |= {name.strip() for name in lines[k - 1].split(",") if name.strip()}
    return names


def test_the_topic_map_lists_every_public_name_and_only_those():
    mapped = _mapped_names()
    assert sorted(set(vm.__all__) - mapped) == []
    assert sorted(mapped - set(vm.__all__)) == []


def test_every_public_name_is_there():
    missing = [name for name in vm.__all__ if not hasattr(vm, name)]
    assert missing == []


def test_the_page_imports_only_public_names_of_the_library():
    submodules = "|".join(path.stem for path in (ROOT / "vehicle_model").glob("*.py"))
    reaches_in = re.compile(rf"from vehicle_model\.\w+ import|import vehicle_model\.\w+|\bvm\.({submodules})\.")
    offenders = []
    for path in [*sorted((ROOT / "components").glob("*.py")), ROOT / "app.py"]:
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if reaches_in.search(line):
                offenders.append(f"{path.name}:{number}: {line.strip()}")
    assert offenders == []
    code = "".join(path.read_text(encoding="utf-8") for path in (ROOT / "components").glob("*.py"))
    assert sorted(set(re.findall(r"\bvm\.(\w+)", code)) - set(vm.__all__)) == []
