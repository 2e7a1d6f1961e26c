"""Every figure a command writes: axis labels, units where the axis has one, no empty panel.

The figures are caught as the commands save them (``Figure.savefig`` is wrapped), so
the test sees exactly what ``run``, ``size``, ``doe`` and ``evaluate`` write.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import pytest
from matplotlib.figure import Figure

from conftest import scenario_with
from ftsizing.cli import main

SMALL = Path(__file__).parent / "data" / "doe_small.yaml"

#: A unit in parentheses: (m/s), (kg), (%), (kN·m), (–) for a ratio.
UNIT = re.compile(r"\([^()]+\)")
#: Counts need no unit.
COUNTS = ("iteration",)

MINI = """
name: mini
vehicle: nasa_lpc
failures:
  - {case: "n1:loss, aileron_left:loss", label: "n1+aL"}
evaluation:
  speeds_m_s: [0.0, 30.8667, 60.0]
  axes: AXES
  allocators: [pseudoinverse, direct_allocation, redistributed_pseudoinverse]
  coverage: {candidates: 200, directions: 40, bisection_steps: 5}
  effort: {samples: 30}
  timing: {solves: 2}
  figures: {speeds_m_s: [0.0, 60.0], hull_case: n1+aL, formats: [png]}
"""


@pytest.fixture
def saved(monkeypatch):
    """(path, figure) of every figure saved while the test runs.

    Figures are drawn in this process (``plots.parallel`` would fork them where it can,
    and a forked child's saves never reach this list).
    """
    from ftsizing.plots import parallel

    monkeypatch.setattr(parallel, "can_fork", lambda: False)
    out = []
    original = Figure.savefig

    def record(self, fname, *args, **kwargs):
        result = original(self, fname, *args, **kwargs)  # draws: tick labels are final after this
        out.append((str(fname), self))
        return result

    monkeypatch.setattr(Figure, "savefig", record)
    return out


def _numeric(ticks) -> bool:
    texts = [
        t.get_text().replace("−", "-").replace("$", "").replace("\\mathdefault", "").strip("{}")
        for t in ticks
    ]
    texts = [t for t in texts if t]
    return bool(texts) and all(re.fullmatch(r"[-+0-9.,eE^{}×\s]*", t) for t in texts)


def _problems(path: str, fig: Figure) -> list[str]:
    bad = []
    for k, ax in enumerate(fig.axes):
        where = f"{path} panel {k} ({ax.get_title() or 'untitled'})"
        if not ax.get_visible():
            continue
        colorbar = getattr(ax, "_colorbar", None) is not None
        drawn = ax.lines or ax.patches or ax.collections or ax.images or ax.texts
        if not colorbar and not drawn:
            bad.append(f"{where}: empty panel")
        axes = [("x", ax.get_xlabel(), ax.get_xticklabels()), ("y", ax.get_ylabel(), ax.get_yticklabels())]
        if hasattr(ax, "get_zlabel"):
            axes.append(("z", ax.get_zlabel(), ax.get_zticklabels()))
        if colorbar:  # only the long axis carries a label
            axes = [a for a in axes if a[1]] or axes[1:2]
        for name, label, ticks in axes:
            if not label.strip():
                bad.append(f"{where}: no {name} label")
            elif _numeric(ticks) and not UNIT.search(label) and not any(c in label for c in COUNTS):
                bad.append(f"{where}: {name} label {label!r} has no unit")
    return bad


def _check(saved, expected_min: int) -> None:
    pngs = [(p, f) for p, f in saved if p.endswith(".png")]
    assert len(pngs) >= expected_min, [p for p, _ in pngs]
    problems = [msg for p, f in pngs for msg in _problems(p, f)]
    assert not problems, "\n".join(problems)


def test_size_figures(saved, tmp_path):
    assert main(["size", "paper_sizing", "--case", "4", "--out", str(tmp_path / "r")]) == 3  # 18 screened out
    _check(saved, 3)  # kmax, acai_vs_xacai_case4, heatmap_case4


def test_run_and_doe_figures(saved, tmp_path):
    assert main(["run", str(SMALL), "--out", str(tmp_path / "run")]) == 0
    assert main(["doe", str(SMALL), "--out", str(tmp_path / "doe")]) == 0
    _check(saved, 5)  # sizing/kmax, sizing/heatmap_case1, convergence, kmax passes, doe_scatter


@pytest.mark.parametrize("axes", ["[longitudinal, lateral]", "[full]"])
def test_evaluate_figures(saved, tmp_path, axes):
    scen = tmp_path / "mini.yaml"
    text = MINI.replace("AXES", axes)
    if axes == "[full]":  # six-dimensional sets are slow to measure: the fewest that show the panels
        text = (
            text.replace("[0.0, 30.8667, 60.0]", "[60.0]")
            .replace(", redistributed_pseudoinverse]", "]")
            .replace("candidates: 200", "candidates: 60")
        )
    scen.write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # "No artists with labels" and its kind would fail here
        assert main(["evaluate", str(scen), "--out", str(tmp_path / "r"), "--no-progress"]) == 0
    names = sorted(p.rsplit("/", 1)[-1] for p, _ in saved)
    if axes == "[full]":  # six axes: no 3-D hull to draw, and no longitudinal or lateral panel
        assert names == ["coverage_exact.png", "coverage_paper.png", "effort.png", "time_per_solve.png"]
        titles = [ax.get_title() for _, f in saved for ax in f.axes]
        assert not [t for t in titles if "longitudinal" in t or "lateral" in t]
    else:
        assert "afms_fault.png" in names and len(names) == 6
    _check(saved, 4)
    cover = next(f for p, f in saved if p.endswith("coverage_exact.png"))
    titles = " ".join(ax.get_title() for ax in cover.axes)
    assert "nominal" in titles and "n1+aL" in titles  # the fault case is drawn too
    if axes == "[full]":  # one speed: no jump to explain
        assert cover._suptitle is None
        return
    # the coverage jump where the lift rotors stop (48.87 m/s, between 30.9 and 60) is explained
    assert "stops rotors n1–n8" in cover._suptitle.get_text()
    for ax in cover.axes:
        assert any(tuple(line.get_xdata()) == (48.87222222, 48.87222222) for line in ax.lines)
        assert any("rotors stopped" in t.get_text() for t in ax.texts)


def test_a_vehicle_whose_cases_all_fail_says_why(saved, tmp_path):
    """K_max bars with nothing to show are not a blank panel: the panel says why."""
    from ftsizing.plots.sizing import kmax_bars
    from ftsizing.sizing.study import size

    study = scenario_with(tmp_path, "paper_sizing", sizing={"cases": [5.0], "k_cap": 1.0})  # unreachable
    result = size(study)
    assert all(k is None for k in result.cases[0].kmax.values())
    fig = kmax_bars(result)
    fig.savefig(tmp_path / "kmax.png")
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert any("no failure scenario met the requirement" in t for t in texts)
    assert texts.count("not sized") == len(result.names)  # each slot labelled, no bar at K = 1
    _check(saved, 1)


def test_heatmap_draws_the_resizing_scenarios_and_labels_resized_and_failed_cells_only():
    """Rows: the scenarios that resize an effector or are not sized; K = 1 cells blank, failed ✕."""
    import matplotlib.pyplot as plt
    import numpy as np

    from ftsizing.model.scenario import load_scenario
    from ftsizing.plots.sizing import k_text, scenario_heatmap
    from ftsizing.sizing.study import size

    study = size(load_scenario("paper_case_study"))
    names = list(study.names)
    for number in (1, 3):
        case = study.case(number)
        fig = scenario_heatmap(study, number)
        ax = fig.axes[0]
        rows = [t.get_text() for t in ax.get_yticklabels()]
        labels = {(round(t.get_position()[1]), round(t.get_position()[0])): t.get_text() for t in ax.texts}
        drawn = 0
        for r in case.results:
            K = np.asarray(r.K, dtype=float)
            failed = {f.strip().split(":")[0] for f in str(r.failure).split(",")}
            resizes = any(k_text(k) != "1" for k, n in zip(K, names) if n not in failed)
            if not (resizes or not r.ok):  # sized with K = 1 throughout: not drawn
                assert str(r.failure) not in rows
                continue
            i = rows.index(str(r.failure) + ("" if r.ok else f" [{r.status}]"))
            drawn += 1
            for j, n in enumerate(names):
                want = "✕" if n in failed else (None if k_text(K[j]) == "1" else k_text(K[j]))
                assert labels.get((i, j)) == want, (str(r.failure), n)
        assert drawn == len(rows) >= 4  # every drawn row is a scenario, once
        assert f"{drawn} of {len(case.results)} scenarios drawn" in ax.get_title()
        assert len(rows) < len(case.results)  # the paper's cases leave most scenarios at K = 1
        plt.close(fig)


def test_heatmap_of_a_case_that_resizes_nothing_says_so(tmp_path):
    """Every scenario sized with K = 1: no row, no colour bar, a message in the panel."""
    import types

    import matplotlib.pyplot as plt

    from ftsizing.model.failures import FailureCase
    from ftsizing.plots.sizing import scenario_heatmap

    results = [
        types.SimpleNamespace(
            K=[1.0, 1.0, 1.0], failure=FailureCase.parse(f"r{i}:loss"), ok=True, status="optimal"
        )
        for i in (1, 2)
    ]
    case = types.SimpleNamespace(results=results, alpha=0.5, index="xacai")
    study = types.SimpleNamespace(
        names=["r1", "r2", "r3"], effector_labels=None, scenario="toy", case=lambda number, index=None: case
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fig = scenario_heatmap(study, 1)
        fig.savefig(tmp_path / "h.png")
    ax = fig.axes[0]
    assert len(fig.axes) == 1 and not ax.get_yticklabels()
    assert [t.get_text() for t in ax.texts] == ["no scenario resizes an effector: K = 1 throughout"]
    assert "0 of 2 scenarios drawn, 2 with K = 1 throughout not drawn" in ax.get_title()
    plt.close(fig)


@pytest.mark.parametrize("residuals, minor", [([38.4, 3.3, 1e-2, 4.5e-7], False), ([2.0, 0.5, 0.08], True)])
def test_convergence_minor_ticks_only_over_few_decades(residuals, minor):
    """Over more than three decades the residual axis has a line per decade, no minor ticks."""
    import types

    import matplotlib.pyplot as plt

    from ftsizing.plots.mdao import convergence

    result = types.SimpleNamespace(
        residuals=residuals,
        solver={"atol": 1e-6},
        history=[{"MTOW": 2.0 + 0.01 * i} for i in range(len(residuals))],
        setup=types.SimpleNamespace(study=types.SimpleNamespace(name="toy")),
        iterations=len(residuals),
    )
    fig = convergence(result)
    assert (len(fig.axes[0].yaxis.get_minorticklocs()) > 0) is minor
    plt.close(fig)
