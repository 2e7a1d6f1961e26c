"""What importing ftsizing costs: no framework, plotting or optimisation package unless used.

``import ftsizing`` names its public API lazily (a module ``__getattr__``), so that
a command imports only what it uses: OpenMDAO, matplotlib and scipy.optimize come
with the commands and functions that need them. Each check runs in a fresh
interpreter (what a user's process imports), and the checker is shown to catch a
planted import.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import ftsizing

#: Packages ``import ftsizing`` must not import: seconds of start-up between them.
HEAVY = ("openmdao", "matplotlib", "scipy.optimize", "scipy.stats", "numba", "pyDOE3", "fastoad")

PACKAGE = Path(ftsizing.__file__).resolve().parent


def heavy_imports(
    code: str, *, first_on_path: Path | None = None, modules: tuple[str, ...] = HEAVY
) -> list[str]:
    """The ``modules`` (:data:`HEAVY`) in ``sys.modules`` after ``code`` ran in a fresh interpreter."""
    path = [str(first_on_path)] if first_on_path is not None else []
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([*path, str(PACKAGE.parent)])}
    probe = f"{code}\nimport json, sys\nprint(json.dumps([m for m in {modules!r} if m in sys.modules]))"
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, env=env, check=True
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_import_ftsizing_imports_no_heavy_package():
    assert heavy_imports("import ftsizing") == []


def test_the_public_api_answers_and_imports_only_what_it_uses():
    code = (
        "import ftsizing as fts\n"
        "v = fts.load_vehicle('hybrid_fw_vtol')\n"
        "a = fts.acai(v.Bl, v.lower, v.upper, v.u0).value\n"
        "x = fts.xacai(v.Bl, 0 * v.Bnl, v.lower, v.upper, v.u0).value\n"
        "assert a > 0 and abs(a - x) <= 1e-12 * a, (a, x)  # ACAI: the XACAI without even terms\n"
    )
    assert {"openmdao", "matplotlib", "fastoad", "pyDOE3"}.isdisjoint(heavy_imports(code))


def test_the_command_line_parser_imports_no_heavy_package():
    """``ftsizing --help`` and the parsing of every command: no framework yet."""
    code = "import importlib\nimportlib.import_module('ftsizing.cli.main').build_parser()"
    assert heavy_imports(code) == []


def test_the_doe_imports_neither_plotting_nor_pydoe3():
    """The loop's package and a DOE's generator: OpenMDAO, but no matplotlib, pyDOE3 or scipy.stats."""
    code = (
        "from ftsizing.mdao.drivers.doe import LatinHypercube, build_problem, as_mdao_setup\n"
        "prob = build_problem(as_mdao_setup('paper_case_study'))\n"
        "cases = list(LatinHypercube(4, 0)({'x': {'size': 1, 'lower': 0.0, 'upper': 1.0}}))\n"
    )
    found = heavy_imports(code)
    assert "openmdao" in found
    assert {"matplotlib", "pyDOE3", "scipy.stats"}.isdisjoint(found)


def test_the_check_catches_a_planted_import(tmp_path):
    """A copy of the package's ``__init__`` that imports matplotlib at the top is caught."""
    planted = tmp_path / "ftsizing"
    planted.mkdir()
    text = (PACKAGE / "__init__.py").read_text(encoding="utf-8")
    planted.joinpath("__init__.py").write_text(
        f"{text}\nimport matplotlib.pyplot  # planted\n__path__.append({str(PACKAGE)!r})\n",
        encoding="utf-8",
    )
    assert "matplotlib" in heavy_imports("import ftsizing", first_on_path=tmp_path)


#: The loop's problem, built and set up, as ``ftsizing doe`` and ``ftsizing run`` build it.
LOOP_PROBLEM = (
    "from ftsizing.mdao.drivers.doe import build_problem, as_mdao_setup\n"
    "prob = build_problem(as_mdao_setup('paper_case_study'))\n"
)


def test_the_loop_imports_openmdao_s_core_not_all_of_openmdao():
    """The boxes, groups and drivers import OpenMDAO's parts, not ``openmdao.api``."""
    assert heavy_imports(LOOP_PROBLEM, modules=("openmdao.core.problem", "openmdao.api")) == [
        "openmdao.core.problem"
    ]


def test_the_openmdao_check_catches_a_planted_api_import():
    planted = f"{LOOP_PROBLEM}import openmdao.api  # planted\n"
    assert "openmdao.api" in heavy_imports(planted, modules=("openmdao.api",))


def test_the_loop_s_openmdao_names_are_openmdao_s_own_classes():
    import openmdao.api as api
    from openmdao.core.system import System

    from ftsizing.mdao import openmdao_core as om

    assert om.System is System
    others = [n for n in om.__all__ if n != "System"]
    assert others and all(getattr(om, n) is getattr(api, n) for n in others)


#: Modules that call scipy.optimize (SLSQP, BVLS) and import it where they call it.
OPTIMIZE_CALLERS = (
    "import ftsizing.controllability.trim, ftsizing.controllability.least_squares, ftsizing.sizing.baseline"
)


def test_the_optimisers_callers_import_scipy_optimize_only_when_they_call_it():
    assert heavy_imports(OPTIMIZE_CALLERS, modules=("scipy.optimize",)) == []


def test_the_scipy_optimize_check_sees_a_call():
    code = (
        f"{OPTIMIZE_CALLERS}\n"
        "from ftsizing.controllability.least_squares import bvls\n"
        "bvls([[1.0, 0.0], [0.0, 1.0]], [2.0, -2.0], -1.0, 1.0)\n"
    )
    assert heavy_imports(code, modules=("scipy.optimize",)) == ["scipy.optimize"]
