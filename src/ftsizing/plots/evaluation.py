"""Figures of the allocation evaluation (the allocation paper's Figs 3-7 kind).

No numerics here: the sets come from :mod:`ftsizing.allocation.attainable`, the numbers
from an :func:`ftsizing.evaluate_allocators` table. Figures are built on
``matplotlib.figure.Figure`` (no pyplot, no display: the Agg canvas) and saved
as PNG and/or SVG.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from scipy.spatial import ConvexHull

from ftsizing.allocation import ALLOCATORS
from ftsizing.allocation.attainable import LATERAL, LONGITUDINAL, afms
from ftsizing.allocation.study import rotor_stop_note
from ftsizing.io.units import AXIS_UNITS
from ftsizing.plots.text import savefig

__all__ = ["afms_hulls", "coverage_vs_speed", "effort_bars", "save_evaluation_figures", "time_per_solve"]

_AXES_LABELS = {"longitudinal": LONGITUDINAL, "lateral": LATERAL}
_STYLE = {
    "pseudoinverse": ("C0", "o"),
    "weighted_pseudoinverse": ("C1", "s"),
    "redistributed_pseudoinverse": ("C2", "^"),
    "sign_preserving": ("C3", "v"),
    "direct_allocation": ("C4", "D"),
    "mixed_l1": ("C5", "P"),
    "wls_active_set": ("C6", "X"),
}


def _faces(Z) -> list[np.ndarray]:
    """Polygons of Φ's boundary (triangles of its hull; the polygon itself when flat)."""
    V = Z.vertices
    if Z.dim == 3:
        hull = ConvexHull(V)
        return [V[s] for s in hull.simplices]
    if Z.dim == 2:
        Y = (V - Z.center) @ Z._core.Q
        order = np.argsort(np.arctan2(Y[:, 1], Y[:, 0]))
        return [V[order]]
    return []


def _data_axes(table, axes=None) -> tuple:
    """The axis sets the table holds, in its order (``axes`` restricts them)."""
    present = list(dict.fromkeys(r["axes"] for r in table.rows))
    return tuple(a for a in (axes or present) if a in present) or tuple(present)


def _cases(table) -> list[str]:
    present = list(dict.fromkeys(r["case"] for r in table.rows))
    listed = [c for c in (table.meta.get("cases") or []) if c in present]
    return listed + [c for c in present if c not in listed] or ["nominal"]


def _legend_outside(fig, axes_list) -> None:
    """One legend for the figure, right of the panels (never on the data); none if nothing is labelled."""
    handles, labels = [], []
    for ax in axes_list:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    if handles:
        fig.legend(handles, labels, loc="outside right upper", fontsize=7)


def afms_hulls(
    vehicle, speeds, H_fault=None, *, fault_label: str = "fault", axes=("longitudinal", "lateral")
) -> Figure | None:
    """Nominal Φ (grey) and, with ``H_fault`` (remaining effectiveness per effector), the
    faulted Φ (red), per axis set (rows) and speed (columns): Figs 3-4 of the paper.

    Only three-axis sets can be drawn (``full`` is six-dimensional): None when none is left.
    Forces are in kN and moments in kN·m when they exceed 5000 N (N·m), so that the
    tick labels stay short.
    """
    axes = [a for a in axes if a in _AXES_LABELS]
    if not axes or not speeds:
        return None
    fig = Figure(figsize=(4.6 * len(speeds), 4.3 * len(axes)), layout="constrained")
    for i, ax_set in enumerate(axes):
        for j, s in enumerate(speeds):
            ax = fig.add_subplot(len(axes), len(speeds), i * len(speeds) + j + 1, projection="3d")
            lo, hi = vehicle.increment_limits(s)
            B6 = vehicle.effectiveness(s)
            sets = [(afms(B6, lo, hi, ax_set), "0.6", 0.25, "nominal")]
            if H_fault is not None:
                sets.append((afms(B6 * H_fault, lo, hi, ax_set), "tab:red", 0.55, fault_label))
            big = max(float(np.abs(Z.vertices).max()) for Z, *_ in sets) > 5000
            scale = 1e-3 if big else 1.0
            pts = []
            for Z, color, alpha, _ in sets:
                faces = [f * scale for f in _faces(Z)]
                if faces:
                    ax.add_collection3d(
                        Poly3DCollection(faces, facecolor=color, alpha=alpha, edgecolor="k", linewidth=0.1)
                    )
                    pts.append(Z.vertices * scale)
            if pts:
                P = np.vstack(pts)
                for setter, k in ((ax.set_xlim, 0), (ax.set_ylim, 1), (ax.set_zlim, 2)):
                    lo_k, hi_k = P[:, k].min(), P[:, k].max()
                    pad = 0.05 * max(hi_k - lo_k, 1e-9)
                    setter(lo_k - pad, hi_k + pad)
            names = _AXES_LABELS[ax_set]
            prefix = "k" if big else ""
            for setter, n in zip((ax.set_xlabel, ax.set_ylabel, ax.set_zlabel), names):
                setter(f"Δ{n} ({prefix}{AXIS_UNITS[n]})", labelpad=8, fontsize=8)
            ax.tick_params(labelsize=7, pad=1)
            ax.set_box_aspect(None, zoom=0.82)  # room for the z label inside the panel
            flat = " (flat)" if sets[0][0].dim < 3 else ""
            ax.set_title(f"{ax_set}, V = {s:.1f} m/s{flat}", fontsize=9)
    if H_fault is not None:
        fig.suptitle(f"AFMS: nominal (grey) and {fault_label} (red)")
    else:
        fig.suptitle("AFMS, nominal")
    return fig


def _rows(table, case: str, axes: str, name: str) -> list[dict]:
    rows = [r for r in table.rows if r["case"] == case and r["axes"] == axes and r["allocator"] == name]
    return sorted(rows, key=lambda r: r["speed_m_s"])


def _names(table) -> list[str]:
    return list(table.meta.get("allocators") or dict.fromkeys(r["allocator"] for r in table.rows))


def _label(name: str) -> str:
    return ALLOCATORS[name].label if name in ALLOCATORS else name


def coverage_vs_speed(table, *, method: str = "paper", cases=None, axes=None) -> Figure:
    """Coverage vol(Π)/vol(Φ) in % against airspeed, per allocator (the paper's Fig. 5).

    One row of panels per case (nominal and every fault set of the table), one column per
    axis set the table holds. Allocators that coincide (several at 100 %) are told apart by
    their markers, drawn a little apart along the speed axis, and a note in the panel.
    Where the model stops rotors (``meta['rotor_stop']``, NASA LPC's lift rotors from
    48.87 m/s) a dashed line marks the speed and the title says why coverage jumps there.
    """
    cases = list(cases or _cases(table))
    axes = _data_axes(table, axes)
    names = _names(table)
    fig = Figure(figsize=(5.6 * len(axes) + 2.2, 3.4 * len(cases)), layout="constrained")
    panels = []
    speeds = sorted({r["speed_m_s"] for r in table.rows})
    stop = table.meta.get("rotor_stop")
    step = 0.006 * (max(speeds) - min(speeds)) if len(speeds) > 1 else 0.0
    for i, case in enumerate(cases):
        for j, ax_set in enumerate(axes):
            ax = fig.add_subplot(len(cases), len(axes), i * len(axes) + j + 1)
            panels.append(ax)
            flat, curves = [], {}
            for k, name in enumerate(names):
                rs = _rows(table, case, ax_set, name)
                if not rs:
                    continue
                color, marker = _STYLE.get(name, (None, "."))
                y = np.array(
                    [
                        np.nan if r.get(f"coverage_{method}") is None else 100 * r[f"coverage_{method}"]
                        for r in rs
                    ],
                    dtype=float,
                )
                x = np.array([r["speed_m_s"] for r in rs]) + (k - (len(names) - 1) / 2) * step
                ax.plot(
                    x,
                    y,
                    marker=marker,
                    ms=4,
                    mfc="none" if k % 2 else color,
                    color=color,
                    lw=1.0,
                    alpha=0.9,
                    label=_label(name),
                )
                curves[name] = y
                flat += [r["speed_m_s"] for r in rs if r.get("degenerate")]
            if flat:
                ax.axvspan(min(flat), max(flat), color="0.92", zorder=0, label="Φ flat (area ratio)")
            _mark_rotor_stop(ax, stop, speeds)
            full = [n for n, y in curves.items() if np.isfinite(y).any() and np.nanmin(y) > 99.9]
            if len(full) > 1:
                ax.text(
                    0.02,
                    0.04,
                    f"{len(full)} allocators at 100 % throughout\n(lines coincide; markers offset)",
                    transform=ax.transAxes,
                    fontsize=6.5,
                    color="0.25",
                )
            ax.set_xlabel("airspeed V (m/s)")
            ax.set_ylabel("vol(Π) / vol(Φ) (%)")
            ax.set_ylim(-3, 105)
            ax.set_title(f"{ax_set}, {case} ({method} method)", fontsize=9)
            ax.grid(alpha=0.3)
    note = rotor_stop_note(stop) if stop and min(speeds) < stop["speed_m_s"] <= max(speeds) else ""
    if note:  # left-aligned, wrapped: the legend sits at the top right
        width = int(15 * fig.get_figwidth() * len(axes) / (len(axes) + 0.4))
        fig.suptitle(
            "\n".join(textwrap.fill(p, width) for p in note.split("\n")),
            x=0.01,
            ha="left",
            fontsize=7.5,
            color="0.2",
        )
    _legend_outside(fig, panels)
    return fig


def _mark_rotor_stop(ax, stop, speeds) -> None:
    """A dashed line at the speed where the model stops rotors, labelled in the panel."""
    if not stop or not speeds or not (min(speeds) < stop["speed_m_s"] <= max(speeds)):
        return
    v = stop["speed_m_s"]
    ax.axvline(v, color="0.35", ls="--", lw=0.9, zorder=1)
    ax.text(
        v,
        50,
        f"rotors stopped ≥ {v:.2f} m/s",
        fontsize=6.5,
        color="0.2",
        ha="center",
        va="center",
        rotation=90,
        bbox={"fc": "white", "ec": "0.6", "lw": 0.5, "pad": 1.5, "alpha": 0.9},
        zorder=5,
    )


def effort_bars(table, *, cases=None, axes=None) -> Figure:
    """Mean normalised control effort over the envelope per allocator and case (Fig. 6 kind)."""
    cases = list(cases or _cases(table))
    axes = _data_axes(table, axes)
    names = _names(table)
    fig = Figure(figsize=(5.6 * len(axes) + 1.8, 4.4), layout="constrained")
    width = 0.8 / max(len(cases), 1)
    panels = []
    for i, ax_set in enumerate(axes):
        ax = fig.add_subplot(1, len(axes), i + 1)
        panels.append(ax)
        for k, case in enumerate(cases):
            vals = []
            for name in names:
                e = [r.get("effort", np.nan) for r in _rows(table, case, ax_set, name)]
                e = np.array([np.nan if x is None else x for x in e], dtype=float)
                vals.append(100 * np.nanmean(e) if np.isfinite(e).any() else np.nan)
            ax.bar(np.arange(len(names)) + (k - (len(cases) - 1) / 2) * width, vals, width, label=case)
        ax.set_xticks(np.arange(len(names)), [_label(n) for n in names], rotation=35, ha="right", fontsize=8)
        if not any(np.isfinite(b.get_height()) for c in ax.containers for b in c.patches):
            _empty(ax, "no effort to draw: no command reproduced")
        ax.set_xlabel("allocator")
        ax.set_ylabel("mean |Δu| / range (%)")
        ax.set_title(f"{ax_set}: effort, mean over speeds and the commands each reproduces", fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    _legend_outside(fig, panels)
    return fig


def time_per_solve(table, *, case: str = "nominal", axes=None, key: str = "time_median_s") -> Figure:
    """Time per solve (median of single calls) against airspeed, per allocator (Fig. 7 kind)."""
    axes = _data_axes(table, axes)
    fig = Figure(figsize=(5.6 * len(axes) + 2.2, 4.2), layout="constrained")
    panels = []
    for i, ax_set in enumerate(axes):
        ax = fig.add_subplot(1, len(axes), i + 1)
        panels.append(ax)
        for name in _names(table):
            rs = _rows(table, case, ax_set, name)
            if rs and rs[0].get(key) is not None:
                color, marker = _STYLE.get(name, (None, "."))
                t = [np.nan if r[key] is None else r[key] for r in rs]
                ax.semilogy(
                    [r["speed_m_s"] for r in rs], t, marker=marker, ms=3.5, color=color, label=_label(name)
                )
        if not ax.get_lines():
            _empty(ax, f"no time per solve recorded ({case})")
        ax.set_xlabel("airspeed V (m/s)")
        ax.set_ylabel("time per solve (s)")
        ax.set_title(f"{ax_set} ({case})")
        ax.grid(alpha=0.3, which="both")
    _legend_outside(fig, panels)
    return fig


def _empty(ax, message: str) -> None:
    """An axis with nothing on it: no box or ticks, a message instead."""
    ax.set_axis_off()
    ax.text(0.5, 0.5, message, transform=ax.transAxes, ha="center", va="center", color="tab:red")


def save_evaluation_figures(
    table,
    vehicle,
    out_dir,
    *,
    speeds=(),
    hull_case=None,
    hull_H=None,
    formats=("png", "svg"),
    effort_cases=None,
) -> list[Path]:
    """Write the evaluation figures into ``out_dir`` (created); returns the paths written.

    Panels follow the table: its axis sets (a ``full`` set has no 3-D hull to draw) and
    its cases. ``effort_cases`` restricts the effort bars (default: every case).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    axes = _data_axes(table)
    figs = {
        "afms_nominal": afms_hulls(vehicle, speeds, axes=axes) if speeds else None,
        "afms_fault": afms_hulls(vehicle, speeds, hull_H, fault_label=hull_case or "fault", axes=axes)
        if speeds and hull_H is not None
        else None,
        **{
            f"coverage_{m}": coverage_vs_speed(table, method=m)
            for m in ("paper", "exact")
            if any(f"coverage_{m}" in r for r in table.rows)
        },
        "effort": effort_bars(table, cases=effort_cases),
        "time_per_solve": time_per_solve(table),
    }
    paths = []
    for stem, fig in figs.items():
        if fig is None:
            continue
        for fmt in formats:
            p = out / f"{stem}.{fmt}"
            savefig(fig, p, dpi=130)
            paths.append(p)
    return paths
