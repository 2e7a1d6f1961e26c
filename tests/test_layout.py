"""The package's shape: no import circles, and imports that run one way only.

Read from the source with ``ast`` (every ``import``, at module level or inside a
function), so that a lazy import cannot hide a circle. The layers, bottom up:

    io → model → controllability → sizing | allocation → dynamics → mdao | plots | report → plugin | cli

A module may import its own subpackage and any layer below its own; two
subpackages of one layer (sizing and allocation, mdao, plots and report, plugin and cli)
do not import each other. The package's ``__init__`` is the public facade: it
may import anything, and nothing inside the package imports it.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PACKAGE = SRC / "ftsizing"

LAYERS = {
    "io": 0,
    "model": 1,
    "controllability": 2,
    "sizing": 3,
    "allocation": 3,
    "dynamics": 4,
    "mdao": 5,
    "plots": 5,
    "report": 5,
    "plugin": 6,
    "cli": 6,
}
#: The numeric parts know nothing of OpenMDAO or FAST-OAD (docs/architecture.md).
NUMERIC = ("io", "model", "controllability", "sizing", "allocation", "dynamics")
FRAMEWORKS = ("openmdao", "fastoad")


def _modules() -> dict[str, Path]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        parts = path.relative_to(SRC).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


MODULES = _modules()


def _imported(name: str, path: Path) -> set[str]:
    """Every module name ``path`` imports (ftsizing's resolved to modules, others as written)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join([*base, node.module] if node.module else base)
            else:
                module = node.module or ""
            for alias in node.names:  # `from ftsizing.mdao import variables` imports a module
                full = f"{module}.{alias.name}"
                found.add(full if full in MODULES else module)
    return found


GRAPH = {
    name: {m for m in _imported(name, path) if m in MODULES and m != name} for name, path in MODULES.items()
}


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in LAYERS else None


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_walk_sees_the_package():
    assert {
        "ftsizing.controllability.authority",
        "ftsizing.model.scenario",
        "ftsizing.mdao.group",
        "ftsizing.cli.main",
    } <= set(MODULES)
    assert "ftsizing.controllability.facets" in GRAPH["ftsizing.controllability.authority"]
    assert {_layer(m) for m in MODULES} - {None} == set(LAYERS)


def test_no_import_circles():
    assert _cycles(GRAPH) == []


def test_the_cycle_finder_finds_a_planted_circle():
    planted = {k: set(v) for k, v in GRAPH.items()}
    planted["ftsizing.io.errors"].add("ftsizing.model.vehicle")  # vehicle imports errors
    assert any("ftsizing.io.errors" in c and "ftsizing.model.vehicle" in c for c in _cycles(planted))


def _against_the_direction(graph) -> list[str]:
    bad = []
    for module, deps in graph.items():
        here = _layer(module)
        for dep in deps:
            there = _layer(dep)
            if dep == "ftsizing" and module != "ftsizing":
                bad.append(f"{module} imports the facade ftsizing/__init__")
            elif here is None or there is None or there == here:
                continue
            elif LAYERS[there] >= LAYERS[here]:
                bad.append(f"{module} ({here}) imports {dep} ({there})")
    return sorted(bad)


def test_imports_run_one_way():
    assert _against_the_direction(GRAPH) == []


def test_the_direction_check_catches_an_upward_import():
    planted = {k: set(v) for k, v in GRAPH.items()}
    planted["ftsizing.model.vehicle"].add("ftsizing.sizing.problem")
    planted["ftsizing.sizing.study"].add("ftsizing.allocation.attainable")  # beside, not below
    planted["ftsizing.allocation.study"].add("ftsizing.dynamics.simulate")  # dynamics is above
    assert _against_the_direction(planted) == [
        "ftsizing.allocation.study (allocation) imports ftsizing.dynamics.simulate (dynamics)",
        "ftsizing.model.vehicle (model) imports ftsizing.sizing.problem (sizing)",
        "ftsizing.sizing.study (sizing) imports ftsizing.allocation.attainable (allocation)",
    ]


@pytest.mark.parametrize("part", NUMERIC)
def test_numeric_parts_know_nothing_of_openmdao(part):
    offenders = {
        name: sorted(m for m in _imported(name, path) if m.split(".")[0] in FRAMEWORKS)
        for name, path in MODULES.items()
        if _layer(name) == part
    }
    assert {k: v for k, v in offenders.items() if v} == {}
