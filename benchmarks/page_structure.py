"""The page's structure in counts, for a checkout given as an argument (issue 23's "Done means").

    .venv/bin/python benchmarks/page_structure.py [CHECKOUT] [--list]

Prints, for the checkout's `components/` (default: this one):
- modules per folder, and lines;
- import arrows: distinct (module, components module it imports) pairs, at any depth of the file;
- import floors: a module importing no other components module stands on floor 1, any other one
  floor above the highest it imports (modules in an import cycle share a floor);
- imports of the library's private names or submodules (`vehicle_model._x`, `from vehicle_model.x`);
- stores (every `dcc.Store` of the page's layout) and their writers: the callbacks with the store as an Output, and the
  `set_props` calls of the page's scripts and of Python;
- `allow_duplicate` outputs; timers (`setTimeout`, `setInterval`, `dcc.Interval`, a background
  callback's progress interval) in the page's scripts and in Python;
- clientside callbacks written as JavaScript inside Python strings, beside those called through
  `ClientsideFunction`.

The callbacks are read from the app itself (`app.py` imported in a child process with the
checkout first on the path, then Dash's callback list), so outputs built in loops count as they
register. Not a pytest test.
"""

from __future__ import annotations

import argparse
import ast
import collections
import json
import re
import subprocess
import sys
from pathlib import Path

# Run in a child process with the checkout as its working directory and first on sys.path.
CALLBACKS_PROBE = r"""
import json, sys
sys.path.insert(0, ".")
import dash
import app  # noqa: F401  (registers every callback)
from dash._callback import GLOBAL_CALLBACK_LIST, GLOBAL_INLINE_SCRIPTS
rows = []
for entry in GLOBAL_CALLBACK_LIST:
    outputs = entry["output"]
    client = entry.get("clientside_function")
    rows.append({"output": outputs, "clientside": client})
layout = app.app.layout() if callable(app.app.layout) else app.app.layout
stores = []
def walk(node):
    if isinstance(node, (list, tuple)):
        for child in node:
            walk(child)
    elif isinstance(node, dash.development.base_component.Component):
        if type(node).__name__ == "Store":
            stores.append(node.id if isinstance(node.id, str) else json.dumps(node.id, sort_keys=True))
        for prop in node._prop_names:
            walk(getattr(node, prop, None))
walk(layout)
print(json.dumps({"callbacks": rows, "inline_scripts": len(GLOBAL_INLINE_SCRIPTS), "stores": stores}))
"""


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imported_modules(tree: ast.AST, name: str, is_package: bool, known: set[str]) -> set[str]:
    """The components modules a module imports, at any depth of its file."""
    package = name if is_package else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            bases = [alias.name for alias in node.names]
            found.update(b for b in bases if b in known)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            for alias in node.names:
                if f"{base}.{alias.name}" in known:
                    found.add(f"{base}.{alias.name}")
                elif base in known:
                    found.add(base)
    found.discard(name)
    return found


def library_private_imports(tree: ast.AST) -> list[str]:
    """Imports that reach past vehicle_model's top level: a submodule or a private name."""
    hits = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("vehicle_model"):
            names = [a.name for a in node.names]
            if node.module != "vehicle_model":
                hits.append(f"from {node.module} import {', '.join(names)}")
            else:
                hits.extend(f"from vehicle_model import {n}" for n in names if n.startswith("_"))
        elif isinstance(node, ast.Import):
            hits.extend(f"import {a.name}" for a in node.names if a.name.startswith("vehicle_model."))
        elif (
            isinstance(node, ast.Attribute)
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
            and isinstance(node.value, ast.Name)
            and node.value.id in ("vm", "vehicle_model")
        ):
            hits.append(f"{node.value.id}.{node.attr}")
    return hits


def floors(arrows: dict[str, set[str]]) -> dict[str, int]:
    """Each module's floor; the modules of an import cycle (a strongly connected part) share one."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    part_of: dict[str, int] = {}
    parts: list[list[str]] = []

    def connect(node: str) -> None:  # Tarjan's algorithm
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for other in arrows[node]:
            if other not in index:
                connect(other)
                low[node] = min(low[node], low[other])
            elif other in on_stack:
                low[node] = min(low[node], index[other])
        if low[node] == index[node]:
            part = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                part_of[member] = len(parts)
                part.append(member)
                if member == node:
                    break
            parts.append(part)

    sys.setrecursionlimit(10000)
    for node in arrows:
        if node not in index:
            connect(node)
    # Tarjan's parts come out with every part after the parts it imports.
    part_floor: list[int] = []
    for number, part in enumerate(parts):
        below = [part_floor[part_of[o]] for m in part for o in arrows[m] if part_of[o] != number]
        part_floor.append(1 + max(below, default=0))
    return {m: part_floor[part_of[m]] for m in arrows}


def script_counts(root: Path) -> dict:
    timer = re.compile(r"\b(setTimeout|setInterval)\s*\(")
    set_props = re.compile(r"\bset_props\s*\(")
    timers, writes = [], []
    scripts = [p for p in sorted((root / "assets").glob("*.js")) if "plotly" not in p.name.lower()]
    pythons = sorted((root / "components").rglob("*.py"))
    for path in scripts + pythons:
        for number, line in enumerate(path.read_text().splitlines(), 1):
            where = f"{path.relative_to(root)}:{number}"
            if timer.search(line) or "dcc.Interval(" in line or re.search(r"[\"']interval[\"']\s*:", line):
                timers.append(where)
            if set_props.search(line) and "function" not in line.split("set_props")[0][-12:]:
                writes.append(where)
    return {"timers": timers, "set_props": writes}


def output_ids(output) -> list[tuple[str, bool]]:
    """(component id, allow_duplicate) of each output of a callback's registered output."""
    if isinstance(output, list):
        return [x for o in output for x in output_ids(o)]
    text = output if isinstance(output, str) else json.dumps(output)
    # Dash writes several outputs as "..a.prop...b.prop..", each "id.prop", or
    # "id.prop@hash" for an output with allow_duplicate.
    pieces = text[2:-2].split("...") if text.startswith("..") else [text]
    found = []
    for piece in pieces:
        ident, _, prop = piece.rpartition(".")
        found.append((ident, "@" in prop))
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("checkout", nargs="?", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("--list", action="store_true", help="also list each store's writers and each timer")
    args = parser.parse_args()
    root = args.checkout.resolve()
    components = root / "components"

    files = sorted(components.rglob("*.py"))
    names = {module_name(p, root): p for p in files}
    known = set(names)
    arrows, private = {}, {}
    lines_per_folder: dict[str, int] = collections.Counter()
    modules_per_folder: dict[str, int] = collections.Counter()
    in_strings = 0
    duplicates_in_source = 0
    for name, path in names.items():
        text = path.read_text()
        tree = ast.parse(text)
        arrows[name] = imported_modules(tree, name, path.name == "__init__.py", known)
        private[name] = library_private_imports(tree)
        folder = str(path.parent.relative_to(root))
        modules_per_folder[folder] += 1
        lines_per_folder[folder] += len(text.splitlines())
        duplicates_in_source += text.count("allow_duplicate=True")
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                func = ast.unparse(node.func)
                if func.endswith("clientside_callback") and node.args:
                    first = node.args[0]
                    if not (isinstance(first, ast.Call) and ast.unparse(first.func).endswith("ClientsideFunction")):
                        in_strings += 1
    floor_of = floors(arrows)

    print(f"checkout: {root.name}")
    print("modules per folder (lines):")
    for folder in sorted(modules_per_folder):
        print(f"  {folder + '/':32s} {modules_per_folder[folder]:3d} ({lines_per_folder[folder]} lines)")
    print(f"  {'all':32s} {len(names):3d} ({sum(lines_per_folder.values())} lines)")
    print(f"import arrows: {sum(len(v) for v in arrows.values())}")
    print(f"import floors: {max(floor_of.values())}")
    if args.list:
        for floor in range(1, max(floor_of.values()) + 1):
            print(f"  floor {floor:2d}: {', '.join(sorted(m for m, f in floor_of.items() if f == floor))}")
    reaching = {m: v for m, v in private.items() if v}
    print(
        f"imports past vehicle_model's top level: {sum(len(v) for v in reaching.values())} in {len(reaching)} modules"
    )
    if args.list:
        for module, hits in sorted(reaching.items()):
            print(f"  {module}: {'; '.join(sorted(set(hits)))}")

    probe = subprocess.run(
        [sys.executable, "-c", CALLBACKS_PROBE], cwd=root, capture_output=True, text=True, check=True
    )
    registered = json.loads(probe.stdout.strip().splitlines()[-1])
    callbacks = registered["callbacks"]
    store_ids = set(registered["stores"])
    writers: dict[str, int] = collections.Counter()
    duplicates = 0
    clientside = collections.Counter()
    for entry in callbacks:
        outs = output_ids(entry["output"])
        duplicates += sum(1 for _, dup in outs if dup)
        for ident, _ in outs:
            if ident in store_ids:
                writers[ident] += 1
        if entry["clientside"]:
            space = entry["clientside"]["namespace"]
            clientside["in Python strings" if space.startswith("_dashprivate") else "named (ClientsideFunction)"] += 1
    scripts = script_counts(root)
    print(f"callbacks: {len(callbacks)} ({sum(clientside.values())} clientside)")
    print(
        f"stores: {len(store_ids)}; writers (callback outputs): {sum(writers.values())}; "
        f"most: {', '.join(f'{k} {v}' for k, v in writers.most_common(4))}"
    )
    if args.list:
        for ident in sorted(store_ids):
            print(f"  {ident:32s} {writers[ident]}")
    print(f"set_props calls (writes outside the callback graph): {len(scripts['set_props'])}")
    if args.list:
        for where in scripts["set_props"]:
            print(f"  {where}")
    print(f"allow_duplicate outputs: {duplicates} registered ({duplicates_in_source} in the source)")
    print(f"timers: {len(scripts['timers'])}")
    if args.list:
        for where in scripts["timers"]:
            print(f"  {where}")
    print(
        f"clientside callbacks: {clientside['in Python strings']} in Python strings "
        f"({in_strings} in the source), {clientside['named (ClientsideFunction)']} named"
    )


if __name__ == "__main__":
    main()
