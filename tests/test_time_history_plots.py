"""Figures of failures in time: what each panel draws is the run's data, marked where it should be."""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.patches import Polygon, Rectangle

import ftsizing as fts
from ftsizing.dynamics.campaign import campaign_summary, random_failures, run_campaign
from ftsizing.plots.time_history import (
    campaign_summary_figure,
    detection_times,
    save_simulation_figures,
    time_history,
)


@pytest.fixture(scope="module")
def vehicle():
    return fts.load_vehicle("fixed_wing_ultrastick25e")


@pytest.fixture(scope="module")
def run(vehicle):
    return fts.simulate(vehicle, "rho1:runaway@max t=0.5s end=1.5s", latency=0.2, duration=2.5)


def _vertical(ax) -> list[tuple[float, str]]:
    """(x, colour) of every vertical line of ``ax``."""
    out = []
    for line in ax.get_lines():
        x = np.asarray(line.get_xdata(), dtype=float)
        if x.size == 2 and x[0] == x[1] and line.get_transform() is not ax.transData:
            out.append((round(float(x[0]), 9), line.get_color()))  # times on the 5 ms grid
    return out


def _bands(ax) -> list[tuple[float, float]]:
    """(lower, upper) in data units of every horizontal band (axhspan) of ``ax``."""
    out = []
    for patch in ax.patches:
        if isinstance(patch, (Polygon, Rectangle)):
            ys = ax.transData.inverted().transform(
                patch.get_transform().transform(patch.get_path().vertices)
            )[:, 1]
            out.append((float(ys.min()), float(ys.max())))
    return out


def test_detection_times_are_the_rising_edges(run):
    assert detection_times(run) == pytest.approx([0.7])  # onset 0.5 + latency 0.2
    at = {t: bool(run.detected[np.searchsorted(run.times, t)]) for t in (0.6, 1.0, 1.8)}
    assert at == {0.6: False, 1.0: True, 1.8: False}  # forgotten at end + latency, 1.7 s


def test_every_panel_marks_the_onset_end_and_detection(run, vehicle):
    fig = time_history(run, vehicle, bounds_deg=30.0)
    axes = fig.axes
    assert len(axes) == 2 + vehicle.m
    for ax in axes:
        marks = _vertical(ax)
        assert (0.5, "tab:red") in marks and (1.5, "tab:red") in marks
        assert (0.7, "tab:orange") in marks
    healthy = fts.simulate(vehicle, "", duration=1.0)
    for ax in time_history(healthy, vehicle).axes:  # a planted absence: nothing to mark
        assert _vertical(ax) == []


def test_the_effector_panels_draw_the_commanded_and_actual_positions_in_degrees(run, vehicle):
    fig = time_history(run, vehicle)
    for j, e in enumerate(vehicle.effectors):
        ax = fig.axes[2 + j]
        lines = {line.get_label(): np.asarray(line.get_ydata()) for line in ax.get_lines()}
        scale = math.degrees(1.0) if e.unit == "deg" else 1.0
        assert np.allclose(lines["actual"], run.positions[:, j] * scale, rtol=1e-12, atol=1e-12)
        assert np.allclose(lines["commanded"], run.commands[:, j] * scale, rtol=1e-12, atol=1e-12)
        assert ("FAILED" in ax.get_title(loc="left")) is (e.name == "rho1")


def test_the_range_beyond_the_position_limits_is_shaded(run, vehicle):
    fig = time_history(run, vehicle)
    for j, e in enumerate(vehicle.effectors):
        ax = fig.axes[2 + j]
        lo, hi = e.to_display(e.lower), e.to_display(e.upper)
        bands = _bands(ax)
        ymin, ymax = ax.get_ylim()
        assert any(b == pytest.approx((hi, ymax)) for b in bands), (e.name, bands, hi)
        assert any(b == pytest.approx((ymin, lo)) for b in bands), (e.name, bands, lo)
        assert not any(b[0] < hi - 1e-9 and b[1] > lo + 1e-9 for b in bands)  # none inside the range


def test_the_state_panels_draw_the_states_in_degrees(run, vehicle):
    fig = time_history(run, vehicle)
    attitude, rates = fig.axes[0], fig.axes[1]
    phi = next(line for line in attitude.get_lines() if line.get_label() == "φ")
    p = next(line for line in rates.get_lines() if line.get_label() == "p")
    assert np.allclose(phi.get_ydata(), np.degrees(run.states[:, 6]))
    assert np.allclose(p.get_ydata(), np.degrees(run.states[:, 3]))


def test_the_campaign_figure_annotates_every_cell_with_its_counts(vehicle):
    cases = random_failures(vehicle, 10, seed=2, duration=2.0, onset=(0.5, 1.0))
    summary = campaign_summary(run_campaign(vehicle, cases, duration=2.0), vehicle.names)
    fig = campaign_summary_figure(summary)
    heat, bars = fig.axes[0], fig.axes[1]
    texts = [t.get_text() for t in heat.texts]
    expected = [
        f"{c['passed']}/{c['runs']}" for cells in summary["by_type_effector"].values() for c in cells.values()
    ]
    assert sorted(texts) == sorted(expected)
    widths = [p.get_width() for p in bars.patches]
    assert widths == pytest.approx([t["fraction"] for t in summary["by_type"].values()])
    image = heat.images[0].get_array()
    assert np.ma.count(image) == len(expected)  # cells without runs are blank, not 0


def test_save_writes_png_and_svg_per_run_and_the_campaign(tmp_path):
    import yaml

    from ftsizing.dynamics.scenario_runs import run_simulation

    scen = tmp_path / "s.yaml"
    doc = {
        "name": "s",
        "vehicle": "fixed_wing_ultrastick25e",
        "simulation": {
            "duration_s": 1.5,
            "failures": ["rho1:hold t=0.5s"],
            "campaign": {"count": 4, "onset_s": [0.2, 1.0]},
        },
    }
    scen.write_text(yaml.safe_dump(doc), encoding="utf-8")
    paths = save_simulation_figures(run_simulation(fts.load_scenario(scen)), tmp_path / "figures")
    assert sorted(p.name for p in paths) == [
        "campaign.png",
        "campaign.svg",
        "time_history-1.png",
        "time_history-1.svg",
    ]
    assert all(p.stat().st_size > 5000 for p in paths)
