"""The import order of the house (issue 25 item 2): no import circle between modules of the
four packages, and imports between the units of docs/architecture.md run one way only.

The units and their ranks are read from the table of docs/architecture.md (the one place
they are written down); every import statement of every module is read with ``ast``
(imports inside functions included: they are imports all the same). A module of a unit may
import its own unit and units of a lower rank; two units of the same rank are independent.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("track", "contact", "vehicle_models", "studies")
TABLE_ROW = re.compile(r"^\|\s*(\d+)\s*\|\s*`([a-z_.]+)`\s*\|")


def units() -> dict[str, int]:
    """Unit (a dotted package or module name) -> rank, from docs/architecture.md."""
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    found = {m.group(2): int(m.group(1)) for m in map(TABLE_ROW.match, text.splitlines()) if m}
    assert found, "docs/architecture.md has no table of units"
    return found


def modules() -> dict[str, Path]:
    """Dotted module name -> file, for every module of the four packages."""
    out = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


def imports(name: str, path: Path, known: set[str]) -> set[str]:
    """The modules of the house that module ``name`` imports (``from a import b`` counts as
    ``a.b`` when that is a module, else ``a``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[:len(anchor) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            targets = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in known else base
                       for alias in node.names]
        else:
            continue
        for target in targets:
            while target and target not in known:  # a name inside a module: the module
                target = target.rpartition(".")[0]
            if target and target != name:
                out.add(target)
    return out


def graph() -> dict[str, set[str]]:
    found = modules()
    known = set(found)
    return {name: imports(name, path, known) for name, path in found.items()}


def unit_of(module: str, table: dict[str, int]) -> str | None:
    best = None
    for unit in table:
        if module == unit or module.startswith(unit + "."):
            if best is None or len(unit) > len(best):
                best = unit
    return best


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def test_no_import_circle():
    """Not one module of the four packages takes part in an import circle (importing a
    package runs its ``__init__``: a package face counts as a module)."""
    found = cycles(graph())
    assert not found, f"import circles: {found}"


def test_every_module_belongs_to_a_unit_of_the_table():
    table = units()
    orphans = [m for m in modules() if unit_of(m, table) is None]
    assert not orphans, f"not in docs/architecture.md's table: {orphans}"


def test_imports_run_down_the_table():
    """An import from a unit to another runs to a lower rank only."""
    table = units()
    wrong = []
    for source, targets in graph().items():
        a = unit_of(source, table)
        for target in targets:
            b = unit_of(target, table)
            if a != b and not table[b] < table[a]:
                wrong.append(f"{source} ({a}, rank {table[a]}) imports {target} ({b}, rank "
                             f"{table[b]})")
    assert not wrong, "imports against docs/architecture.md:\n" + "\n".join(sorted(wrong))


def test_the_checks_can_fail():
    """The reader finds a circle and a relative import (a synthetic graph and module)."""
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert unit_of("vehicle_models.x.y", {"vehicle_models": 1, "vehicle_models.x": 2}) == \
        "vehicle_models.x"
