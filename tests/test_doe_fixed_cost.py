"""A DOE's fixed cost cut without changing a case: one set-up, no pyDOE3, no report plug-ins.

The DOE is set up once (checked, then run), draws its Latin hypercube without
pyDOE3 and makes its problem without loading OpenMDAO's report plug-ins; each
check here shows that the cases are those of the former path (OpenMDAO's own
generator, a problem built afresh for the run) and that what is left out is left
out, with the probe shown to see it when it is there.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest

from conftest import scenario_with
from ftsizing.cli import main
from ftsizing.controllability import precompile
from ftsizing.mdao.drivers import doe
from ftsizing.mdao.drivers.run import as_mdao_setup, build_problem

PACKAGE_PARENT = Path(doe.__file__).resolve().parents[3]


def _cases(generator, design_vars):
    return [[(name, np.array(value)) for name, value in case] for case in generator(design_vars)]


@pytest.mark.parametrize("seed", [0, 1, 12345])
@pytest.mark.parametrize("samples", [1, 5, 16, 64, None])
def test_the_latin_hypercube_is_openmdaos_bit_for_bit(seed, samples):
    design_vars = {
        "x": {"size": 1, "lower": 0.35, "upper": 0.6},
        "y": {"size": 2, "lower": np.array([0.0, -1.0]), "upper": np.array([1.0, 3.0])},
        "z": {"size": 1, "lower": 1.1, "upper": 1.5},
    }
    ours = _cases(doe.LatinHypercube(samples=samples, seed=seed), design_vars)
    theirs = _cases(om.LatinHypercubeGenerator(samples=samples, seed=seed), design_vars)
    assert len(ours) == len(theirs) == (samples or 4)
    for a, b in zip(ours, theirs):
        assert [n for n, _ in a] == [n for n, _ in b]
        assert all(np.array_equal(u, v) for (_, u), (_, v) in zip(a, b))


def test_the_comparison_sees_another_seed():
    design_vars = {"x": {"size": 1, "lower": 0.0, "upper": 1.0}}
    ours = _cases(doe.LatinHypercube(samples=8, seed=0), design_vars)
    theirs = _cases(om.LatinHypercubeGenerator(samples=8, seed=1), design_vars)
    assert not all(np.array_equal(u, v) for (a, b) in zip(ours, theirs) for (_, u), (_, v) in zip(a, b))


def _former_doe(scenario, out: Path) -> list[dict]:
    """The cases as the DOE computed them before: OpenMDAO's generator, a problem set up afresh."""
    su = as_mdao_setup(scenario)
    spec = doe.doe_spec(su.study)
    prob = build_problem(su)
    for v in spec.design_variables:
        prob.model.add_design_var(v.name, lower=v.lower, upper=v.upper, units=v.units)
    prob.driver = om.DOEDriver(om.LatinHypercubeGenerator(samples=spec.samples, seed=spec.seed))
    prob.driver.recording_options["includes"] = list(spec.responses)
    prob.driver.add_recorder(om.SqliteRecorder(str(out / "cases.sql")))
    prob.setup()
    prob.run_driver()
    prob.cleanup()
    return doe.read_cases([out / "cases.sql"], spec)


def test_a_doe_set_up_once_gives_the_former_cases(tmp_path):
    study = scenario_with(tmp_path, "paper_case_study", doe={"samples": 3, "seed": 4})
    (tmp_path / "former").mkdir()
    (tmp_path / "now").mkdir()
    former = _former_doe(study, tmp_path / "former")
    prepared = doe.prepare_doe(study)  # checked and set up: the problem that then runs
    now = doe.run_prepared(prepared, tmp_path / "now").cases.rows
    assert len(now) == len(former) == 3
    for a, b in zip(now, former):
        assert {k: v for k, v in a.items() if not k.startswith("at max ")} == b  # exact


def _fresh(code: str) -> dict:
    env = {**os.environ, "PYTHONPATH": str(PACKAGE_PARENT)}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


PROBE = """
import json, sys
from ftsizing.mdao.drivers.reports import new_problem, report_plugins_loaded
new_problem(reports={reports})
first = [report_plugins_loaded(), "matplotlib" in sys.modules]
import openmdao.api as om
om.Problem(reports=False)  # a Problem made the usual way afterwards
print(json.dumps(first + [report_plugins_loaded()]))
"""


def test_a_problem_without_reports_loads_no_report_plugin():
    """Not loaded for the drivers' problem; loaded as usual by the next plain ``om.Problem``."""
    assert _fresh(PROBE.format(reports=False)) == [False, False, True]


def test_the_probe_sees_the_plugins_when_reports_are_asked_for():
    assert _fresh(PROBE.format(reports=True)) == [True, True, True]


def _doe_cli(folder: Path, *extra) -> Path:
    folder.mkdir()
    path = scenario_with(folder, "paper_case_study", doe={"samples": 1}).source
    out = folder / "run"
    status = main(["doe", str(path), "--out", str(out), "--no-figures", "--quiet", *extra])
    assert status == 0
    return out


def test_reports_only_when_asked_for(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("OPENMDAO_WORKDIR", raising=False)
    plain = _doe_cli(tmp_path / "plain")
    assert not list(tmp_path.rglob("reports"))  # neither in the run folder nor here
    capsys.readouterr()
    asked = _doe_cli(tmp_path / "asked", "--reports")
    said = [line for line in capsys.readouterr().out.splitlines() if line.startswith("OpenMDAO's reports: ")]
    where = Path(said[0].split(": ", 1)[1])
    assert where.parent.parent == tmp_path  # <problem name>_out/reports, here
    assert {"n2.html", "inputs.html"} <= {p.name for p in where.glob("*.html")}
    rows = [json.loads((d / "doe.json").read_text())["rows"] for d in (plain, asked)]
    assert rows[0] == rows[1]  # reports change no number


def _viewer_data_rows(cases: Path) -> int:
    """Rows of the model's viewer data (the N2 of a recording) in a SqliteRecorder file."""
    import sqlite3

    with contextlib.closing(sqlite3.connect(cases)) as db:
        query = "SELECT count(*) FROM driver_metadata WHERE model_viewer_data IS NOT NULL"
        return db.execute(query).fetchone()[0]


def _system_metadata_rows(cases: Path) -> int:
    """Rows of the systems' options and scaling factors in a SqliteRecorder file."""
    import sqlite3

    with contextlib.closing(sqlite3.connect(cases)) as db:
        return db.execute("SELECT count(*) FROM system_metadata").fetchone()[0]


def test_the_recording_holds_the_viewer_data_only_with_the_reports(tmp_path):
    """Same cases; the N2's data and the systems' options in cases.sql with --reports only."""
    study = scenario_with(tmp_path, "paper_case_study", doe={"samples": 2})
    rows, viewer, systems = {}, {}, {}
    for reports in (False, True):
        out = tmp_path / f"reports_{reports}"
        out.mkdir()
        result = doe.run_prepared(doe.prepare_doe(study, reports=reports), out)
        rows[reports], viewer[reports] = result.cases.rows, _viewer_data_rows(out / "cases.sql")
        systems[reports] = _system_metadata_rows(out / "cases.sql")
    assert rows[False] == rows[True]  # exact
    assert viewer == {False: 0, True: 1}
    assert systems[False] == 0 and systems[True] > 10  # every box of the loop, with the reports


RUN_DOE = """
import json, sys
from pathlib import Path
from ftsizing.mdao.drivers import doe
doe.run_prepared(doe.prepare_doe({scenario!r}, reports={reports}), Path({out!r}))
print(json.dumps("openmdao.api" in sys.modules))
"""


@pytest.mark.parametrize("reports", [False, True])
def test_a_doe_without_reports_never_imports_all_of_openmdao(tmp_path, reports):
    """OpenMDAO's recorder imports ``openmdao.api`` for the systems' options: only with the reports."""
    study = scenario_with(tmp_path, "paper_case_study", doe={"samples": 1})
    code = RUN_DOE.format(scenario=str(study.source), reports=reports, out=str(tmp_path))
    assert _fresh(code) is reports


def test_the_doe_command_freezes_its_imports_only_while_it_runs(tmp_path, monkeypatch):
    """Imported modules out of the collector's passes during the command, back after; same rows."""
    import gc

    from ftsizing.cli import doe as doe_command

    seen = []
    run = doe_command._run_doe

    def watched(args):
        seen.append((gc.get_freeze_count(), gc.isenabled()))
        return run(args)

    monkeypatch.setattr(doe_command, "_run_doe", watched)
    assert gc.get_freeze_count() == 0
    out = _doe_cli(tmp_path / "frozen")
    assert seen[0][0] > 10_000 and seen[0][1]  # the imports frozen, the collector on
    assert gc.get_freeze_count() == 0  # a process that goes on collects them again
    study = scenario_with(tmp_path, "paper_case_study", doe={"samples": 1})
    (tmp_path / "library").mkdir()
    library = doe.run_prepared(doe.prepare_doe(study), tmp_path / "library").cases
    expected = json.loads(json.dumps(doe.doe_rows(library)))
    assert json.loads((out / "doe.json").read_text())["rows"] == expected  # exact


def test_the_freeze_check_sees_a_command_that_leaves_them_frozen(monkeypatch):
    import gc

    from ftsizing.cli import doe as doe_command

    monkeypatch.setattr(gc, "unfreeze", lambda: None)  # planted: never put back
    try:
        with doe_command._imported_modules_frozen():
            pass
        assert gc.get_freeze_count() > 0
    finally:
        monkeypatch.undo()
        gc.unfreeze()


class _Comm:
    """Two ranks as mpi4py names their calls; rank 0's broadcast value is handed in."""

    def __init__(self, rank: int, from_rank0=None):
        self.rank, self.size, self.calls, self.from_rank0 = rank, 2, [], from_rank0

    def bcast(self, value, root=0):
        self.calls.append("bcast")
        return value if self.rank == root else self.from_rank0

    def Barrier(self):
        self.calls.append("barrier")


@pytest.mark.parametrize("cached", [True, False])
@pytest.mark.parametrize("rank", [0, 1])
def test_ranks_wait_for_rank0_only_when_it_compiles(monkeypatch, rank, cached):
    compiled = []
    monkeypatch.setattr(precompile, "kernels_cached", lambda axes: cached)
    monkeypatch.setattr(precompile, "compile_kernels", lambda axes: compiled.append(axes))
    comm = _Comm(rank, from_rank0=cached)
    ran = precompile.compile_on_rank0_unless_cached(comm, {4})
    assert ran is (not cached)
    assert comm.calls == (["bcast"] if cached else ["bcast", "barrier"])
    assert compiled == ([{4}] if rank == 0 and not cached else [])


def test_rank0_in_doubt_compiles(monkeypatch):
    def broken(axes):
        raise RuntimeError("numba's cache index moved")

    compiled = []
    monkeypatch.setattr(precompile, "kernels_cached", broken)
    monkeypatch.setattr(precompile, "compile_kernels", lambda axes: compiled.append(axes))
    assert precompile.compile_on_rank0_unless_cached(_Comm(0), {4}) is True
    assert compiled == [{4}]
    assert precompile.compile_on_rank0_unless_cached(None, {4}) is False  # serial: nothing to do


def _scatter_result(points: int = 3):
    """A DOE result as the scatter figure reads it: two design variables, three responses."""
    from types import SimpleNamespace as NS

    rng = np.random.default_rng(7)
    rows = [
        {
            "index": i,
            "data:geometry:arms:length": float(rng.uniform(0.4, 0.5)),
            "data:weight:mtow": float(rng.uniform(2.0, 2.5)),
            "max data:sizing:K_max": float(rng.uniform(1.3, 1.6)),
            "data:sizing:K_max": [float(x) for x in rng.uniform(1.0, 1.6, 3)],
            "data:sizing:met_cases": 48.0,
        }
        for i in range(points)
    ]
    meta = {"scenario": "toy", "units": {"data:weight:mtow": "kg"}, "effector_labels": ["ρ1", "η1", "τ1"]}
    dvs = [NS(name="data:geometry:arms:length", units="m")]
    return NS(cases=NS(rows=rows, meta=meta), spec=NS(design_variables=dvs, generator="lhs"))


def _png_pixels(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as image:
        return np.asarray(image.convert("RGBA"))


def test_the_scatter_figure_is_the_one_matplotlib_lays_out_for_each_format(tmp_path):
    """Laid out once and drawn without pyplot: the PNG is matplotlib's own, pixel for pixel."""
    from ftsizing.plots import mdao as pm
    from ftsizing.plots.text import savefig

    ours = pm.save(pm.doe_scatter(_scatter_result()), tmp_path, "ours")
    usual = pm.doe_scatter(_scatter_result())  # each format laid out by savefig itself
    savefig(usual, tmp_path / "usual.png", dpi=pm.PNG_DPI)
    savefig(usual, tmp_path / "usual.svg")
    assert [p.name for p in ours] == ["ours.png", "ours.svg"]
    assert np.array_equal(_png_pixels(ours[0]), _png_pixels(tmp_path / "usual.png"))
    svg = [p.read_text(encoding="utf-8") for p in (ours[1], tmp_path / "usual.svg")]
    assert svg[0].count("<path") == svg[1].count("<path") > 0  # the same artists, placed alike


def test_the_pixel_comparison_sees_another_figure(tmp_path):
    from ftsizing.plots import mdao as pm

    one = pm.save(pm.doe_scatter(_scatter_result(3)), tmp_path, "three", formats=("png",))
    two = pm.save(pm.doe_scatter(_scatter_result(4)), tmp_path, "four", formats=("png",))
    assert not np.array_equal(_png_pixels(one[0]), _png_pixels(two[0]))


def test_the_scatter_figure_is_laid_out_once_for_both_formats(tmp_path, monkeypatch):
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    from ftsizing.plots import mdao as pm

    calls = []
    run = ConstrainedLayoutEngine.execute

    def counted(self, fig):
        calls.append(1)
        return run(self, fig)

    monkeypatch.setattr(ConstrainedLayoutEngine, "execute", counted)
    pm.save(pm.doe_scatter(_scatter_result()), tmp_path, "once")
    assert len(calls) == 1
    planted = pm.doe_scatter(_scatter_result())  # saved the usual way: laid out per format
    planted.savefig(tmp_path / "planted.png")
    planted.savefig(tmp_path / "planted.svg")
    assert len(calls) == 3


def _pyplot_imported(planted: str = "") -> bool:
    """Whether drawing and saving a DOE's scatter figure in a fresh process imports pyplot."""
    code = (
        "import json, sys, tempfile\n"
        "from pathlib import Path\n"
        f"sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "from test_doe_fixed_cost import _scatter_result\n"
        "from ftsizing.plots import mdao as pm\n"
        f"{planted}\n"
        "pm.save(pm.doe_scatter(_scatter_result()), Path(tempfile.mkdtemp()), 's')\n"
        "print(json.dumps('matplotlib.pyplot' in sys.modules))\n"
    )
    return _fresh(code)


def test_the_doe_figures_need_no_pyplot():
    assert _pyplot_imported() is False


def test_the_pyplot_check_sees_a_planted_import():
    assert _pyplot_imported("import matplotlib.pyplot") is True
