"""Figures of the fault-tolerant sizing loop and of its DOE studies.

Functions take an :class:`ftsizing.mdao.MdaoResult` or a
:class:`ftsizing.mdao.drivers.doe.DoeResult`, draw with the Agg backend and return the
Figure; :func:`save` writes PNG and SVG. No numerics here.

The figures are ``matplotlib.figure.Figure`` objects made without pyplot (which
they do not need to be saved), and :func:`save` lays a figure out once for all its
formats: a DOE's scatter figure is part of every ``ftsizing doe`` run's fixed cost
(docs/performance.md, "The fixed cost of a run").
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator, NullLocator

from ftsizing.io.variables import MET, UNMET, describe
from ftsizing.plots.text import make_drawable, savefig

__all__ = ["convergence", "doe_scatter", "kmax_passes", "residual_floor", "save"]

#: dots per inch of the PNG files (the SVG files are vector drawings).
PNG_DPI = 150


def convergence(result):
    """NonlinearBlockGS residual norm and MTOW per Gauss-Seidel pass."""
    fig = Figure(figsize=(9, 3.6), layout="constrained")
    ax1, ax2 = fig.subplots(1, 2)
    residuals = np.asarray(result.residuals, dtype=float)
    it = np.arange(1, len(residuals) + 1)
    atol = result.solver.get("atol")
    floor = residual_floor(residuals, atol)
    zero = residuals == 0.0
    ax1.semilogy(it, np.where(zero, floor, residuals), "o-", label="residual", zorder=2)
    if zero.any():  # log axis: a zero is drawn at the floor, marked and labelled, not dropped
        zeros = np.full(zero.sum(), floor)
        label = "residual 0 (drawn at the floor)"
        ax1.semilogy(it[zero], zeros, "v", color="C3", ms=8, label=label, zorder=3)
        for i in it[zero]:
            ax1.annotate("0", (i, floor), xytext=(0, 7), textcoords="offset points", ha="center", color="C3")
        ax1.set_ylim(bottom=floor / 3)
    if atol is not None:
        ax1.axhline(atol, color="0.4", ls="--", lw=0.8, label=f"atol = {atol:g}")
    ax1.set_xlabel("NonlinearBlockGS iteration")
    ax1.set_ylabel("residual norm (mixed units)")
    ax1.set_title("change of the loop's outputs per pass", fontsize=9)
    ax1.legend(fontsize="small", loc="upper right")
    positive = residuals[np.isfinite(residuals) & (residuals > 0)]
    if positive.size and np.ptp(np.log10(positive)) > 3:  # many decades: a line per decade
        ax1.yaxis.set_minor_locator(NullLocator())
    ax1.grid(alpha=0.3, which="both")
    for ax in (ax1, ax2):  # passes are whole numbers
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    mtow = [h["MTOW"] for h in result.history]
    ax2.plot(np.arange(1, len(mtow) + 1), mtow, "s-", color="C1")
    ax2.set_xlabel("NonlinearBlockGS iteration")
    ax2.set_ylabel("MTOW (kg)")
    ax2.set_title(f"MTOW: {mtow[0]:.4f} → {mtow[-1]:.4f} kg" if mtow else "MTOW", fontsize=9)
    ax2.ticklabel_format(axis="y", useOffset=False)
    ax2.grid(alpha=0.3)
    fig.suptitle(f"{result.setup.study.name}: fault-tolerant sizing loop ({result.iterations} iterations)")
    return fig


def residual_floor(residuals, atol=None) -> float:
    """Where a zero residual is drawn on the log axis: a decade under every value shown.

    Below the smallest positive residual and the solver's ``atol`` (1e-12 when neither
    is there), so a converged-to-zero pass sits visibly at the bottom of the axis.
    """
    r = np.asarray(residuals, dtype=float)
    shown = [*r[np.isfinite(r) & (r > 0)], *([atol] if atol is not None and atol > 0 else [])]
    return float(min(shown)) / 10.0 if shown else 1e-12


def kmax_passes(result):
    """K_max per effector: first pass (initial MTOW) against the converged design."""
    from ftsizing.plots.sizing import grouped_kmax_bars

    names = list(result.setup.vehicle.names)
    values = np.array(
        [
            [np.nan if d.get(n) is None else d[n] for n in names]
            for d in (result.first_pass["K_max"], result.K_max)
        ],
        dtype=float,
    )
    fig = Figure(figsize=(9.5, 4.2), layout="constrained")
    ax = fig.subplots()
    m1 = result.first_pass["MTOW"]
    outcome = getattr(result, "fault_tolerance", "met")
    if outcome == "unmet":  # nothing sized: no K_max to draw (n/a), not bars at 1
        values[:] = np.nan
    note = {
        "unmet": "\nUNMET: no (condition, failure) pair can be sized — K_max = 1 is NOT a "
        "fault-tolerant design",
        "partial": f"\n{result.unmet} (condition, failure) pair(s) cannot be sized and do not drive K_max",
    }.get(outcome, "")
    grouped_kmax_bars(
        ax,
        values,
        list(result.setup.vehicle.labels),
        [f"single pass\n(MTOW {m1:.3f} kg)", f"converged\n(MTOW {result.MTOW:.3f} kg)"],
        title=f"{result.setup.study.name}: maximum sizing factors, α = {result.setup.alpha:g}, "
        "each on its design's initial sizing" + note,
    )
    if outcome == "unmet":
        ax.title.set_color("C3")
    return fig


def _display_units(name: str) -> str | None:
    """The unit a figure writes for the FAST-OAD variable ``name`` (None: not one of ftsizing's)."""
    try:
        units = describe(name).units
    except KeyError:
        return None
    return units or ("count" if name in (UNMET, MET) else "–")


def _axis_name(name: str, units: str | None) -> str:
    return f"{name.split(':')[-1] if name.count(':') > 1 else name} ({units or '–'})"


def doe_scatter(result):
    """Every (scalar) response against every design variable, one panel each.

    A response that is the maximum over effectors (``max data:sizing:K_max``) labels each
    point with the effector that sets it, when the row holds the per-effector array.
    """
    rows = result.cases.rows
    spec = result.spec
    dvs = [v.name for v in spec.design_variables]
    dv_units = {v.name: getattr(v, "units", None) for v in spec.design_variables}
    resp = [
        k
        for k in (rows[0] if rows else {})
        if k not in dvs and k != "index" and not isinstance(rows[0][k], (list, str))
    ]
    if not (rows and resp and dvs):  # a message, not an empty grid of axes
        return _message(
            f"{spec_name(result)}: DOE ({spec.generator}, {len(rows)} cases)",
            "no DOE case to draw" if not rows else "no design variable or scalar response to draw",
        )
    units = result.cases.meta.get("units") or {}
    labels = list(result.cases.meta.get("effector_labels") or [])
    fig = Figure(figsize=(3.4 * max(len(dvs), 1), 2.9 * max(len(resp), 1)), layout="constrained")
    axes = fig.subplots(max(len(resp), 1), max(len(dvs), 1), squeeze=False)
    for i, r in enumerate(resp):
        base = r.removeprefix("max ")
        for j, d in enumerate(dvs):
            ax = axes[i, j]
            ax.scatter([row[d] for row in rows], [row[r] for row in rows], s=18)
            if r.startswith("max ") and labels:
                for row in rows:
                    arr = row.get(base)
                    if isinstance(arr, list) and len(arr) == len(labels):
                        ax.annotate(
                            labels[int(np.argmax(arr))],
                            (row[d], row[r]),
                            fontsize=6,
                            xytext=(3, 3),
                            textcoords="offset points",
                        )
            ax.set_xlabel(_axis_name(d, dv_units.get(d)), fontsize="small")
            unit = units.get(base) or _display_units(base)
            what = _axis_name(base, unit)
            ax.set_ylabel(
                f"largest {what} over effectors" if r.startswith("max ") else what, fontsize="small"
            )
            ax.ticklabel_format(axis="y", useOffset=False)
            ax.grid(alpha=0.3)
    sep = "\n" if len(dvs) < 2 else " "  # one column of panels: the title on two lines
    fig.suptitle(f"{spec_name(result)}:{sep}DOE ({spec.generator}, {len(rows)} cases)")
    return fig


def _message(title: str, message: str):
    """A figure that says why it has nothing to draw (no empty axes)."""
    fig = Figure(figsize=(6.5, 2.2), layout="constrained")
    fig.suptitle(title, fontsize=10)
    fig.text(0.5, 0.45, message, ha="center", va="center", color="tab:red")
    return fig


def spec_name(result) -> str:
    """The DOE's scenario name (from its table's header)."""
    return str(result.cases.meta.get("scenario", "DOE"))


def save(fig, folder, stem: str, *, formats=("png", "svg")) -> list[Path]:
    """Write ``fig`` as ``folder/stem.<fmt>`` (new files only) and close it.

    The layout (``layout="constrained"``) is computed once, at the resolution of the
    first format, and kept for the others; matplotlib would otherwise lay the figure
    out again, in a draw of every artist that renders nothing, before each format.
    A figure made with pyplot is closed there.
    """
    from ftsizing.io.errors import InputError

    paths = [Path(folder) / f"{stem}.{fmt}" for fmt in formats]
    for path in paths:
        if path.exists():
            raise InputError("exists already; choose another folder", source=str(path))
    dpis = [PNG_DPI if fmt == "png" else None for fmt in formats]
    make_drawable(fig)  # the texts as they are drawn, before they are measured
    if paths:
        _lay_out_once(fig, dpis[0])
    for path, dpi in zip(paths, dpis):
        savefig(fig, path, dpi=dpi)
    pyplot = sys.modules.get("matplotlib.pyplot")
    if pyplot is not None:  # a figure pyplot holds (plt.subplots elsewhere) is let go
        pyplot.close(fig)
    return paths


def _lay_out_once(fig, dpi: float | None) -> None:
    """Run the figure's layout engine at ``dpi`` (None: the figure's), then keep the axes there.

    What ``savefig`` does before drawing (``engine.execute`` at the output's dpi), done
    once; the engine is then ``"none"``, so that the next formats draw without laying
    the figure out again.
    """
    engine = fig.get_layout_engine()
    if engine is None:
        return
    own = fig.dpi
    fig.dpi = own if dpi is None else dpi
    try:
        engine.execute(fig)
    finally:
        fig.dpi = own
    fig.set_layout_engine("none")
