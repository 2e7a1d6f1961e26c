"""Figures of closed-loop runs under failures in time, and of a campaign.

:func:`time_history` draws one run (a :class:`~ftsizing.dynamics.simulate.SimulationResult`
with its histories): the attitude and the body rates against their references, then
every effector's commanded and actual position with the range beyond its position
limits shaded, each failure's onset (red) and its detection (orange, dashed) marked on
every panel. :func:`campaign_summary_figure` draws the fraction of a campaign's runs
that passed the dynamic verdict, by failure type and effector. Agg backend, no
numerics; :func:`save_simulation_figures` writes PNG and SVG.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.gridspec import GridSpec

from ftsizing.plots.mdao import save

__all__ = ["campaign_summary_figure", "detection_times", "save_simulation_figures", "time_history"]

_DEG = math.degrees(1.0)
_ATTITUDE = (("phi", 6, "φ"), ("theta", 7, "θ"), ("psi", 8, "ψ"))
_RATES = (("p", 3, "p"), ("q", 4, "q"), ("r", 5, "r"))
_COLUMNS = 4


def detection_times(result) -> list[float]:
    """The times at which the allocator switched to a failure-revised model (rising edges)."""
    detected = np.asarray(result.detected, dtype=bool)
    rises = np.flatnonzero(detected & ~np.concatenate(([False], detected[:-1])))
    return [float(result.times[k]) for k in rises]


def _mark_events(ax, result, detections) -> None:
    for f in result.failures.failures:
        ax.axvline(f.onset, color="tab:red", lw=1.0, zorder=1)
        if f.end is not None:
            ax.axvline(f.end, color="tab:red", lw=1.0, ls=":", zorder=1)
    for t in detections:
        ax.axvline(t, color="tab:orange", lw=1.0, ls="--", zorder=1)


def _states(ax, result, rows, unit: str, title: str, detections) -> None:
    for k, (_, i, label) in enumerate(rows):
        colour = f"C{k}"
        ax.plot(result.times, result.states[:, i] * _DEG, color=colour, lw=1.3, label=label)
        ref = result.reference[:, i] * _DEG
        if np.any(ref):
            ax.plot(result.times, ref, color=colour, lw=0.9, ls="--", label=f"{label} reference")
    _mark_events(ax, result, detections)
    ax.set_ylabel(unit)
    ax.set_title(title, fontsize=9, loc="left")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=3, loc="upper right")


def _envelope(ax, bound: float) -> None:
    """The verdict's attitude envelope: drawn when the attitude comes within half of it, else said."""
    low, high = ax.get_ylim()
    if max(abs(low), abs(high)) >= 0.5 * bound:
        ax.axhline(bound, color="tab:red", lw=0.8, alpha=0.7, ls="-.")
        ax.axhline(-bound, color="tab:red", lw=0.8, alpha=0.7, ls="-.")
    else:
        ax.text(0.005, 0.97, f"envelope ±{bound:g}° off scale", transform=ax.transAxes, fontsize=7, va="top")


def _effector(ax, result, j: int, effector, detections) -> None:
    show = np.vectorize(effector.to_display)
    lo, hi = effector.to_display(effector.lower), effector.to_display(effector.upper)
    actual, commanded = show(result.positions[:, j]), show(result.commands[:, j])
    span = max(hi - lo, 1e-9)
    ymin = min(lo, float(np.min(actual)), float(np.min(commanded))) - 0.12 * span
    ymax = max(hi, float(np.max(actual)), float(np.max(commanded))) + 0.12 * span
    ax.axhspan(hi, ymax, color="0.55", alpha=0.35, lw=0)
    ax.axhspan(ymin, lo, color="0.55", alpha=0.35, lw=0)
    ax.plot(result.times, commanded, color="tab:blue", lw=0.9, ls="--", label="commanded")
    ax.plot(result.times, actual, color="k", lw=1.2, label="actual")
    _mark_events(ax, result, detections)
    ax.set_ylim(ymin, ymax)
    failed = any(f.effector == effector.name for f in result.failures.failures)
    unit = "deg" if effector.unit == "deg" else ("setting" if effector.unit == "-" else effector.unit)
    ax.set_title(
        f"{effector.label or effector.name} ({unit})" + ("  FAILED" if failed else ""),
        fontsize=8,
        loc="left",
        color="tab:red" if failed else "k",
    )
    ax.tick_params(labelsize=7)
    ax.grid(alpha=0.3)


def time_history(result, vehicle, *, bounds_deg: float | None = None, title: str = ""):
    """One run: attitude, rates, every effector (commanded, actual, limits), onset and detection.

    Parameters
    ----------
    result : SimulationResult
        A run simulated with its histories.
    vehicle : Vehicle
        Its vehicle (effector labels, units and limits).
    bounds_deg : float, optional
        The verdict's attitude envelope, drawn on the attitude panel.
    title : str
        The figure's title (default: the failures).

    Returns
    -------
    matplotlib.figure.Figure
    """
    m = len(vehicle.effectors)
    rows = math.ceil(m / _COLUMNS)
    fig = plt.figure(figsize=(11, 5.0 + 1.7 * rows), layout="constrained")
    grid = GridSpec(2 + rows, _COLUMNS, figure=fig, height_ratios=[2.2, 2.2] + [1.4] * rows)
    detections = detection_times(result)
    att = fig.add_subplot(grid[0, :])
    _states(att, result, _ATTITUDE, "deg", "attitude (deviation from trim)", detections)
    if bounds_deg is not None:
        _envelope(att, bounds_deg)
    rates = fig.add_subplot(grid[1, :], sharex=att)
    _states(rates, result, _RATES, "deg/s", "body rates", detections)
    first = None
    for j, e in enumerate(vehicle.effectors):
        ax = fig.add_subplot(grid[2 + j // _COLUMNS, j % _COLUMNS], sharex=att)
        _effector(ax, result, j, e, detections)
        first = first or ax
        if j // _COLUMNS == rows - 1 or j + _COLUMNS >= m:
            ax.set_xlabel("t (s)", fontsize=8)
    handles = [
        plt.Line2D([], [], color="k", lw=1.2, label="actual position"),
        plt.Line2D([], [], color="tab:blue", lw=0.9, ls="--", label="commanded"),
        matplotlib.patches.Patch(color="0.55", alpha=0.35, label="beyond the position limits"),
        plt.Line2D([], [], color="tab:red", lw=1.0, label="failure onset"),
        plt.Line2D([], [], color="tab:orange", lw=1.0, ls="--", label="failure detected"),
    ]
    if bounds_deg is not None and att.texts == []:
        handles.append(plt.Line2D([], [], color="tab:red", lw=0.8, ls="-.", label="attitude envelope"))
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(
        title or f"{vehicle.name}: {result.failures} (latency {result.latency:g} s, {result.allocator})",
        fontsize=10,
    )
    return fig


def campaign_summary_figure(summary: dict, title: str = "campaign"):
    """The fraction of a campaign's runs that passed, by failure type × effector and by type.

    Parameters
    ----------
    summary : dict
        :func:`ftsizing.dynamics.campaign.campaign_summary` (with ``by_type_effector``).
    title : str
        The figure's title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    types = list(summary["by_type"])
    effectors = list(summary["by_effector"])
    grid = np.full((len(types), len(effectors)), np.nan)
    counts = {}
    for i, t in enumerate(types):
        for j, e in enumerate(effectors):
            cell = summary["by_type_effector"].get(t, {}).get(e)
            if cell:
                grid[i, j] = cell["fraction"]
                counts[i, j] = f"{cell['passed']}/{cell['runs']}"
    fig, (ax, bars) = plt.subplots(
        1, 2, figsize=(11, 0.45 * len(types) + 2.4), layout="constrained", width_ratios=[3, 1.3]
    )
    image = ax.imshow(np.ma.masked_invalid(grid), cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
    for (i, j), text in counts.items():
        ax.text(j, i, text, ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(effectors)), effectors, fontsize=8)
    ax.set_yticks(range(len(types)), types, fontsize=8)
    ax.set_xlabel("failed effector")
    ax.set_title("passed / runs by failure type and effector (blank: none drawn)", fontsize=9)
    fig.colorbar(image, ax=ax, label="fraction passed", shrink=0.9)
    fractions = [summary["by_type"][t]["fraction"] for t in types]
    y = np.arange(len(types))
    bars.barh(y, fractions, color=plt.cm.RdYlGn(fractions))
    bars.set_yticks(y, types, fontsize=8)
    bars.invert_yaxis()
    bars.set_xlim(0, 1)
    bars.set_xlabel("fraction passed")
    bars.set_title("by failure type", fontsize=9)
    for yi, t in zip(y, types):
        cell = summary["by_type"][t]
        bars.text(0.02, yi, f"{cell['passed']}/{cell['runs']}", va="center", fontsize=7)
    fig.suptitle(
        f"{title}: {summary['passed']} of {summary['count']} runs passed the dynamic verdict", fontsize=10
    )
    return fig


def save_simulation_figures(result, folder: str | Path, *, formats=("png", "svg")) -> list[Path]:
    """Write ``time_history-<n>`` per failure run and ``campaign`` into ``folder``.

    Parameters
    ----------
    result : SimulationStudy
        :func:`ftsizing.dynamics.scenario_runs.run_simulation`'s result.
    folder : str or Path
        Created if needed.
    formats : tuple of str
        File formats.

    Returns
    -------
    list of Path
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    bound = result.spec.bounds.max_attitude_deg
    for n, run in enumerate(result.runs, start=1):
        title = f"run {n}: {run.failures} (latency {run.latency:g} s, {run.allocator})"
        fig = time_history(run, result.vehicle, bounds_deg=bound, title=title)
        out += save(fig, folder, f"time_history-{n}", formats=formats)
    campaign = result.to_dict()["campaign"]
    if campaign:
        fig = campaign_summary_figure(campaign, title=f"{result.scenario} campaign (seed {campaign['seed']})")
        out += save(fig, folder, "campaign", formats=formats)
    return out
