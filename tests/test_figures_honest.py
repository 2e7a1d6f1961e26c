"""Figures that cannot mislead: not sized is never K = 1, empty is a message, zero is shown."""

import types
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest

import ftsizing as fts

TEMPLATE = Path(__file__).resolve().parents[1] / "models" / "templates" / "multirotor_hover.yaml"


def _study(tmp_path, cases="[0.25]"):
    """Every single rotor loss of the template quadrotor: all uncontrollable, nothing to size."""
    path = tmp_path / "quad_losses.yaml"
    path.write_text(
        f"name: quad_losses\nvehicle: {TEMPLATE}\nreference: {{vehicle: {TEMPLATE}}}\n"
        "requirement: {k_cap: 3, alpha_min: 0.25}\n"
        "failures:\n  - {enumerate: {modes: [loss], orders: [1]}}\n"
        f"sizing:\n  cases: {cases}\n",
        encoding="utf-8",
    )
    return fts.size(fts.load_scenario(path))


@pytest.fixture(scope="module")
def unsurvivable(tmp_path_factory):
    study = _study(tmp_path_factory.mktemp("quad"))
    assert not any(s["controllable"] for s in study.screened)  # the premise: every loss is fatal
    return study


def _bar_heights(ax) -> list[float]:
    return [p.get_height() for c in ax.containers for p in c.patches]


def test_kmax_of_unsurvivable_failures_has_no_bar_at_one(unsurvivable):
    """No bar stands at K = 1 where nothing was sized; each slot says "not sized"."""
    from ftsizing.plots.sizing import NOT_SIZED, kmax_bars

    fig = kmax_bars(unsurvivable)
    ax = fig.axes[0]
    assert not any(np.isclose(h, 1.0) for h in _bar_heights(ax))
    slots = [t for t in ax.texts if t.get_text() == NOT_SIZED]
    assert len(slots) == len(unsurvivable.names)
    assert "4 of 4 failure scenarios uncontrollable: not sized" in ax.get_title()
    assert any(NOT_SIZED in t.get_text() for t in ax.get_legend().get_texts())
    assert any("uncontrollable" in t.get_text() and "not K = 1" in t.get_text() for t in ax.texts)
    plt.close(fig)


def test_kmax_bars_of_a_case_partly_not_sized_count_it():
    """Sized effectors keep their bars; the not-sized series is hatched and named in the legend."""
    from ftsizing.plots.sizing import NOT_SIZED, grouped_kmax_bars

    fig, ax = plt.subplots()
    values = np.array([[1.05, 1.2], [np.nan, np.nan]])
    grouped_kmax_bars(ax, values, ["r1", "r2"], ["case 1", "case 2 (not sized)"], title="toy")
    heights = _bar_heights(ax)
    assert sorted(h for h in heights if h > 0) == [1.05, 1.2]
    assert [t.get_text() for t in ax.texts].count(NOT_SIZED) == 2
    plt.close(fig)


def test_empty_heatmap_is_a_message_without_axis(unsurvivable):
    from ftsizing.plots.sizing import scenario_heatmap

    fig = scenario_heatmap(unsurvivable, 1)
    ax = fig.axes[0]
    assert not ax.axison  # no box, no tick labels of effectors over nothing
    message = "no failure scenario to size: all 4 are uncontrollable (not sized)"
    assert [t.get_text() for t in ax.texts] == [message]
    plt.close(fig)


def test_zero_residual_is_drawn_at_the_floor_and_labelled():
    """A final residual of exactly 0 stays on the log axis: a marker at the floor, labelled 0."""
    from ftsizing.plots.mdao import convergence, residual_floor

    residuals = [3.0, 0.02, 0.0]
    result = types.SimpleNamespace(
        residuals=residuals,
        solver={"atol": 1e-6},
        history=[{"MTOW": 2.0}] * 3,
        setup=types.SimpleNamespace(study=types.SimpleNamespace(name="toy")),
        iterations=3,
    )
    fig = convergence(result)
    ax = fig.axes[0]
    floor = residual_floor(residuals, 1e-6)
    assert floor == pytest.approx(1e-7)
    line = ax.get_lines()[0]
    assert np.all(np.isfinite(line.get_ydata())) and line.get_ydata()[-1] == floor
    assert ax.get_ylim()[0] < floor
    assert [t.get_text() for t in ax.texts] == ["0"]
    assert "residual 0 (drawn at the floor)" in [t.get_text() for t in ax.get_legend().get_texts()]
    plt.close(fig)


def test_residual_floor_without_anything_positive():
    from ftsizing.plots.mdao import residual_floor

    assert residual_floor([0.0, 0.0]) == 1e-12
    assert residual_floor([0.5, 0.0], atol=None) == pytest.approx(0.05)


def test_kmax_over_conditions_counts_the_pairs_not_sized():
    from ftsizing.plots.conditions import kmax_over_conditions

    study = fts.size(fts.load_scenario("hybrid_hover_cruise"))
    screened = [row for st in study.per_condition.values() for row in st.screened]
    lost = sum(not row["controllable"] for row in screened)
    assert lost > 0  # the hover rotor losses
    fig = kmax_over_conditions(study)
    assert f"{lost} of {len(screened)} (condition, failure) pairs uncontrollable: not sized" in (
        fig.axes[0].get_title()
    )
    plt.close(fig)


def test_report_of_a_study_with_nothing_to_size_says_so(unsurvivable, tmp_path):
    """No empty heat-map table and no bare '-' K_max: the report says "not sized"."""
    from ftsizing.report.html import build_report

    unsurvivable.to_json(tmp_path / "sizing.json")
    html = build_report(tmp_path)
    assert "no failure scenario to size: every scenario of the screening is uncontrollable" in html
    assert html.count("not sized: no scenario met") == len(unsurvivable.names)
    assert 'class="sortable heat"' not in html


def test_doe_scatter_without_cases_is_a_message():
    from ftsizing.plots.mdao import doe_scatter

    result = types.SimpleNamespace(
        cases=types.SimpleNamespace(rows=[], meta={"scenario": "toy"}),
        spec=types.SimpleNamespace(
            design_variables=[types.SimpleNamespace(name="data:geometry:arms:length", units="m")],
            generator="full_factorial",
        ),
    )
    fig = doe_scatter(result)
    assert fig.axes == []
    assert [t.get_text() for t in fig.texts] == ["toy: DOE (full_factorial, 0 cases)", "no DOE case to draw"]
    plt.close(fig)


def test_time_per_solve_without_timings_is_a_message():
    from ftsizing.plots.evaluation import time_per_solve

    rows = [
        {"case": "nominal", "axes": "longitudinal", "allocator": "pseudoinverse", "speed_m_s": v}
        for v in (10.0, 20.0)
    ]
    table = types.SimpleNamespace(rows=rows, meta={"allocators": ["pseudoinverse"]})
    fig = time_per_solve(table)
    ax = fig.axes[0]
    assert not ax.axison
    assert [t.get_text() for t in ax.texts] == ["no time per solve recorded (nominal)"]
