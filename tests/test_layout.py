"""The package's shape: no import circles, and imports that run one way only.

Read from the source with ``ast`` (every ``import``, at module level or inside a
function), so that a lazy import cannot hide a circle. The layers, bottom up:

    io → model → controllability → sizing | allocation → dynamics → mdao | plots | report → plugin | cli

A module may import its own subpackage and any layer below its own; two
subpackages of one layer (sizing and allocation, mdao, plots and report, plugin and cli)
do not import each other. The package's ``__init__`` is the public facade: it
may import anything, and nothing inside the package imports it.

Private names stay private: a name with one leading underscore belongs to its
module, and a module whose name starts with one (``controllability/_numba_cache.py``)
to its package; what another module needs is public (documented, in ``__all__``).
"""

from __future__ import annotations

import ast
import re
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
        "ftsizing.mdao.groups.sizing_loop",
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


# ------------------------------------------------------------ index names
#: Where index names may be compared: the registry and the modules of the indices.
INDEX_PACKAGE = "ftsizing.controllability.indices"
#: Identifiers that hold an index name (``index``, ``cruise_index``, ``indices``, ``ix``, ``kind``).
_INDEX_LIKE = ("index", "indices", "ix", "kind")


def _index_names() -> frozenset[str]:
    from ftsizing.controllability.indices import INDICES

    return frozenset(INDICES)


def _identifiers(node) -> set[str]:
    """Names, attributes and string keys (``r["index"]``, ``r.get("index")``) inside ``node``."""
    out = set()
    for sub in ast.walk(node):
        if isinstance(sub, ast.Name):
            out.add(sub.id)
        elif isinstance(sub, ast.Attribute):
            out.add(sub.attr)
        elif isinstance(sub, ast.Constant) and isinstance(sub.value, str):
            out.add(sub.value)
    return out


def _index_like(node) -> bool:
    """Whether ``node`` mentions an identifier that holds an index name."""
    return any(any(w in _INDEX_LIKE for w in i.lower().split("_")) for i in _identifiers(node))


def _literal_names(node, names) -> set[str]:
    """Index-name string literals in ``node`` itself or in a tuple, list or set literal."""
    items = node.elts if isinstance(node, (ast.Tuple, ast.List, ast.Set)) else [node]
    return {i.value for i in items if isinstance(i, ast.Constant) and i.value in names}


def index_name_dispatch(source: str, names) -> list[str]:
    """Where ``source`` branches on an index name (``line: what``), by its syntax tree.

    Covered: a comparison (``==``, ``!=``, ``in``, ``not in``, ``is``, orderings of
    sets) between an index-name literal (or a tuple, list or set of them) and an
    expression that mentions an index-like identifier (``index``, ``ix``, ``kind``,
    ``indices``, ``cruise_index``, a key ``"index"``); a ``match`` on an index-like
    subject with an index-name ``case``; and dispatch tables: a dict literal whose
    keys are all index names (two or more). Not covered, on purpose: the same
    words as other options (``method == "exact"`` of the sizing solver and the
    coverage metric, whose operand is not index-like), index names passed as
    arguments or defaults (``index="xacai"``), and result records keyed by field
    name (``{"xacai": r.xacai, "exact": ..., "failure": ...}``: not all keys are
    index names; ``r["xacai"]`` reads a field, it does not choose an index).
    """
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Compare):
            sides = [node.left, *node.comparators]
            for i, side in enumerate(sides):
                literal = _literal_names(side, names)
                others = sides[:i] + sides[i + 1 :]
                if literal and any(_index_like(o) for o in others):
                    found.append((node.lineno, f"compares with {', '.join(sorted(literal))}"))
                    break
        elif isinstance(node, ast.Match) and _index_like(node.subject):
            for case in node.cases:
                literal = {
                    p.value.value
                    for p in ast.walk(case.pattern)
                    if isinstance(p, ast.MatchValue) and isinstance(p.value, ast.Constant)
                } & set(names)
                if literal:
                    found.append((case.pattern.lineno, f"match case {', '.join(sorted(literal))}"))
        elif isinstance(node, ast.Dict) and len(node.keys) >= 2:
            keys = [k.value if isinstance(k, ast.Constant) else None for k in node.keys]
            if all(k in names for k in keys):
                found.append((node.lineno, f"dispatch table on {', '.join(sorted(keys))}"))
    return [f"{line}: {what}" for line, what in sorted(found)]


def test_no_module_branches_on_an_index_name():
    """Outside the indices package a module asks the registry, never compares index names."""
    names = _index_names()
    offenders = {
        name: hits
        for name, path in MODULES.items()
        if not (name == INDEX_PACKAGE or name.startswith(INDEX_PACKAGE + "."))
        for hits in [index_name_dispatch(path.read_text(encoding="utf-8"), names)]
        if hits
    }
    assert offenders == {}


def test_the_index_name_check_catches_planted_dispatch():
    names = _index_names()
    planted = """
def f(index, study, r, m, method):
    if index == "exact":
        pass
    if study.index not in ("xacai", "exact"):
        pass
    if "xacai" in self.indices:
        pass
    best = r["max_exact"] if r.get("index") == "exact" else r["max_xacai"]
    if self.options["cruise_index"] != "acai":
        pass
    match kind:
        case "xacai":
            pass
    label = {"xacai": "XACAI", "exact": "exact"}[ix]
    if method == "exact" or m in ("paper", "exact"):  # a solver's method, not an index
        pass
    row = {"failure": 1, "xacai": 2, "exact": 3}  # a result record
    value = r["xacai"]
    g(index="xacai")
"""
    assert index_name_dispatch(planted, names) == [
        "3: compares with exact",
        "5: compares with exact, xacai",
        "7: compares with xacai",
        "9: compares with exact",
        "10: compares with acai",
        "13: match case xacai",
        "15: dispatch table on exact, xacai",
    ]


# ------------------------------------------------------------ private names
#: Modules that still reach into private names, to be emptied when they are fixed (each
#: entry must still offend: a stale one fails ``test_the_allow_list_holds_only_offenders``).
#: Empty: no module reaches into another's private names.
PRIVATE_ALLOWED: frozenset[str] = frozenset()


def _private(name: str) -> bool:
    """One leading underscore: private (``_x``, ``_Spec``); a dunder (``__all__``) is not."""
    return name.startswith("_") and not name.startswith("__")


def _private_module_reach(importer: str, target: str) -> str | None:
    """The private module of ``target`` that ``importer`` may not reach, if any.

    A module ``pkg._m`` is private to the package ``pkg``: modules of ``pkg`` and of its
    subpackages may import it, no other.
    """
    parts = target.split(".")
    for i, part in enumerate(parts):
        if _private(part):
            owner = ".".join(parts[:i])
            if importer != owner and not importer.startswith(owner + "."):
                return ".".join(parts[: i + 1])
    return None


def private_reaches(name: str, source: str, *, package: bool = False) -> list[str]:
    """Where module ``name`` (its ``source``) uses another module's private names (``line: what``).

    Covered: ``from M import _x`` with M another ftsizing module (a private module of
    the importer's own package excepted); an ``import`` or ``from`` of another
    subpackage's private module (``ftsizing.mdao._base`` outside ``ftsizing.mdao``);
    and an attribute ``m._x`` where ``m`` is a name an import bound to an ftsizing
    module (``from ftsizing.controllability import authority``, ``import ... as m``,
    ``ftsizing.a.b._x`` after ``import ftsizing.a.b``). Not covered, on purpose:
    private attributes of objects (``self._x``, a class's), names outside ftsizing
    (numba's internals), and a module's own private names.
    """
    pkg = name if package else name.rpartition(".")[0]
    tree = ast.parse(source)
    found, bound = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] != "ftsizing":
                    continue
                if reach := _private_module_reach(name, alias.name):
                    found.append((node.lineno, f"imports {reach}"))
                bound[alias.asname or "ftsizing"] = alias.name if alias.asname else "ftsizing"
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                module = ".".join([*base, node.module] if node.module else base)
            else:
                module = node.module or ""
            if module.split(".")[0] != "ftsizing":
                continue
            if reach := _private_module_reach(name, module):
                found.append((node.lineno, f"imports from {reach}"))
                continue
            for alias in node.names:
                full = f"{module}.{alias.name}"
                if full in MODULES:  # a module: private to its package, if private at all
                    bound[alias.asname or alias.name] = full
                    if reach := _private_module_reach(name, full):
                        found.append((node.lineno, f"imports {reach}"))
                elif _private(alias.name) and module != name:
                    found.append((node.lineno, f"imports {alias.name} from {module}"))
    for node in ast.walk(tree):
        if not isinstance(node, ast.Attribute):  # inner ones (``a.b`` of ``a.b._c``) find a part
            continue
        chain, root = [], node
        while isinstance(root, ast.Attribute):
            chain.append(root.attr)
            root = root.value
        if not isinstance(root, ast.Name) or root.id not in bound:
            continue
        module = bound[root.id]
        for attr in reversed(chain):  # walk down the modules, stop at the first other name
            if f"{module}.{attr}" in MODULES:
                module = f"{module}.{attr}"
                if reach := _private_module_reach(name, module):
                    found.append((node.lineno, f"uses {reach}"))
                    break
                continue
            if _private(attr) and module != name:
                found.append((node.lineno, f"uses {attr} of {module}"))
            break
    return [f"{line}: {what}" for line, what in sorted(set(found))]


def _private_offenders() -> dict[str, list[str]]:
    out = {}
    for name, path in MODULES.items():
        hits = private_reaches(name, path.read_text(encoding="utf-8"), package=path.name == "__init__.py")
        if hits:
            out[name] = hits
    return out


def test_no_module_uses_another_modules_private_names():
    """A name with one leading underscore is its module's; a module ``_m``, its package's."""
    offenders = _private_offenders()
    assert {k: v for k, v in offenders.items() if k not in PRIVATE_ALLOWED} == {}


def test_the_allow_list_holds_only_offenders():
    assert PRIVATE_ALLOWED <= set(_private_offenders())


def test_the_private_name_check_catches_planted_reaches():
    planted = """
from ftsizing.controllability.authority import _check_problem, xacai, __all__
from ftsizing.mdao._base import for_case
from ftsizing.mdao import _base
import ftsizing.controllability._lp as lp
from ftsizing.controllability import authority, kernel as kn
from ..mdao import _private_helper
from ftsizing.sizing import _own_package_name
import ftsizing.controllability.authority

def f():
    authority._geometry(1)
    kn._circle_min
    ftsizing.controllability.authority._balanced(2)
    authority.xacai(3)
    self._x, other._y, np._z, authority.__doc__
"""
    assert private_reaches("ftsizing.sizing.exact", planted) == [
        "2: imports _check_problem from ftsizing.controllability.authority",
        "3: imports from ftsizing.mdao._base",
        "4: imports ftsizing.mdao._base",
        "5: imports ftsizing.controllability._lp",
        "7: imports _private_helper from ftsizing.mdao",
        "8: imports _own_package_name from ftsizing.sizing",
        "12: uses _geometry of ftsizing.controllability.authority",
        "13: uses _circle_min of ftsizing.controllability.kernel",
        "14: uses _balanced of ftsizing.controllability.authority",
    ]


def test_a_private_module_is_its_packages():
    """Within its package (and its subpackages) a private module may be imported and used."""
    own = """
from ftsizing.controllability import _numba_cache
from ftsizing.controllability._numba_cache import ensure_cache_dir
from ftsizing.controllability.authority import _xacai_arrays  # not in another module: see below
_numba_cache.ensure_cache_dir()
"""
    assert private_reaches("ftsizing.controllability.kernel", own) == [
        "4: imports _xacai_arrays from ftsizing.controllability.authority"
    ]
    assert private_reaches("ftsizing.controllability.authority", own) == []  # its own name
    assert private_reaches("ftsizing.mdao.drivers.run", "from ftsizing.mdao._base import for_case") == []
    assert private_reaches("ftsizing.plugin.fastuav", "from ftsizing.mdao._base import for_case") == [
        "1: imports from ftsizing.mdao._base"
    ]


# ------------------------------------------------------------------ one naming dialect
#: The one module that spells FAST-OAD variable names (``data:...``): every other
#: module imports its constants, so that a quantity has one name.
VARIABLES_MODULE = "ftsizing.io.variables"
_FASTOAD_NAME = re.compile(r"^data:[A-Za-z_]")


def fastoad_literals(source: str) -> list[str]:
    """``line: text`` of each string literal of ``source`` that starts a FAST-OAD name.

    A docstring may show a name; an f-string's literal head counts
    (``f"data:weight:{x}"``), a head built from a constant does not
    (``f"{WEIGHT}:{x}"``), nor a ``data:`` URI (``data:,``, ``data:{mime}``).
    """
    tree = ast.parse(source)
    docstrings = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant):
                docstrings.add(id(first.value))
    return [
        f"{node.lineno}: {node.value}"
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant)
        and isinstance(node.value, str)
        and id(node) not in docstrings
        and _FASTOAD_NAME.match(node.value)
    ]


def test_no_module_spells_a_fastoad_name_but_the_variables_module():
    offenders = {
        name: hits
        for name, path in MODULES.items()
        if name != VARIABLES_MODULE
        for hits in [fastoad_literals(path.read_text(encoding="utf-8"))]
        if hits
    }
    assert offenders == {}


def test_the_fastoad_name_check_catches_planted_literals():
    planted = '''
"""A docstring may name data:weight:mtow."""
MTOW = "data:weight:mtow"
def f(v, x, mime):
    """Reads ``data:geometry:wing:surface``."""
    area = v["data:geometry:wing:surface"]
    mass = f"data:weight:{x}:mass"
    fine = f"{WEIGHT}:{x}:mass", v[MTOW], x.removeprefix("data:")
    uri = f'<img src="data:{mime};base64,">', '<link href="data:,">'
'''
    assert fastoad_literals(planted) == [
        "3: data:weight:mtow",
        "6: data:geometry:wing:surface",
        "7: data:weight:",
    ]


# ------------------------------------------------------------------ one unit table
#: The one module with unit tables: every other module imports them.
UNITS_MODULE = "ftsizing.io.units"


def _unit_names() -> set[str]:
    from ftsizing.io import units

    return (
        set(units.UNITS)
        | {u for u in units.SI_UNITS.values() if u}
        | set(units.EFFECTOR_SI_UNITS)
        | set(units.EFFECTOR_SI_UNITS.values())
    )


def unit_tables(source: str, names: set[str]) -> list[str]:
    """``line: dict`` of each dict literal of ``source`` keyed by, or mapping to, three or
    more unit names (``{"m": 1.0, "cm": 1e-2, ...}``, ``{"length": "m", "area": "m**2", ...}``)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Dict):
            continue
        for side in (node.keys, node.values):
            units = [n.value for n in side if isinstance(n, ast.Constant) and n.value in names]
            if len(units) >= 3:
                found.append(f"{node.lineno}: {{{', '.join(map(repr, units[:3]))}, ...}}")
                break
    return found


def test_no_module_but_the_units_module_holds_a_unit_table():
    names = _unit_names()
    offenders = {
        name: hits
        for name, path in MODULES.items()
        if name != UNITS_MODULE
        for hits in [unit_tables(path.read_text(encoding="utf-8"), names)]
        if hits
    }
    assert offenders == {}


def test_the_unit_table_check_catches_planted_tables():
    planted = """
LENGTH = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}
OM = {"length": "m", "area": "m**2", "force": "N", "torque": "N*m"}
AXES = {"X": "N", "Y": "N", "Z": "N"}
row = {"effector": "rho1", "unit": "deg", "K": 1.0}
"""
    assert unit_tables(planted, _unit_names()) == [
        "2: {'m', 'cm', 'mm', ...}",
        "3: {'m', 'm**2', 'N', ...}",
        "4: {'N', 'N', 'N', ...}",
    ]
