"""The required-set figure: one bar per axis and side, the required level marked.

Each bar is the attainable increment about u0 along one authority axis (the
others held), divided by the required set's extent there, so every axis shares
one scale while its label gives both in physical units (N, N·m); the line at 1 is
the required level. One panel per sized case, the tightest cases first. No
numerics here: everything comes from the ``required_set.json`` document
(:func:`ftsizing.sizing.required_set_report.required_set_report`).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ftsizing.plots.text import savefig

__all__ = ["required_set_bars", "save_required_set"]

#: Panels in one figure (the tightest cases by λ).
MAX_PANELS = 6


def _panel(ax, row: dict) -> None:
    ms = row["margins"]
    ratio = np.array([m["available"] / m["required"] for m in ms])
    labels = [f"{m['axis']}{m['side']}\n{m['available']:.3g}/{m['required']:.3g}\n{m['unit']}" for m in ms]
    colours = ["tab:red" if r < 1 else "tab:blue" for r in ratio]
    x = np.arange(len(ms))
    ax.bar(x, ratio, color=colours)
    ax.axhline(1.0, color="k", lw=1.2, ls="--", label="required")
    ax.set_xticks(x, labels, fontsize=7)
    ax.set_yscale("log")
    ax.set_ylabel("attainable / required")
    where = f"{row['condition']}: " if row.get("condition") else ""
    binding = " ".join(row["binding_axes"]) or "-"
    ax.set_title(f"{where}{row['failure']}  λ = {row['lambda']:.3f} (binding {binding})", fontsize=9)


def required_set_bars(doc: dict):
    """The figure of a ``required_set.json`` document (None when it has no sized case)."""
    rows = sorted(doc["cases"], key=lambda r: r["lambda"])[:MAX_PANELS]
    if not rows:
        return None
    cols = min(2, len(rows))
    nrows = int(np.ceil(len(rows) / cols))
    fig, axes = plt.subplots(nrows, cols, figsize=(6.2 * cols, 3.6 * nrows), squeeze=False)
    for ax, row in zip(axes.flat, rows):
        _panel(ax, row)
    for ax in list(axes.flat)[len(rows) :]:
        ax.set_visible(False)
    axes.flat[0].legend(loc="upper right", fontsize=8)
    fig.suptitle(f"{doc['scenario']}: per-axis margins of the required set (tightest cases)")
    fig.tight_layout()
    return fig


def save_required_set(doc: dict, folder: str | Path, *, formats=("png", "svg")) -> list[Path]:
    """Write ``required_set_margins.<fmt>`` into ``folder``; the paths written."""
    fig = required_set_bars(doc)
    if fig is None:
        return []
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for fmt in formats:
        path = folder / f"required_set_margins.{fmt}"
        savefig(fig, path, dpi=130 if fmt == "png" else None)
        out.append(path)
    plt.close(fig)
    return out
