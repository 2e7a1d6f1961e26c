"""Figures of a fault-tolerant sizing study (sizing paper Fig. 4 and Fig. 5).

All functions take a :class:`ftsizing.sizing.study.SizingStudy`, draw with the
non-interactive Agg backend and return the matplotlib Figure; :func:`save_all`
writes each as PNG and SVG. No numerics here: everything comes from the study.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

__all__ = ["acai_vs_xacai", "kmax_bars", "save_all", "scenario_heatmap"]


def _labels(study):
    return list(study.names)


def _kmax_matrix(cases, names):
    return np.array([[np.nan if c.kmax[n] is None else c.kmax[n] for n in names] for c in cases])


def _bars(ax, values, names, series, *, title):
    """Grouped bars: one group per effector, one bar per series (row of ``values``)."""
    x = np.arange(len(names))
    width = 0.8 / max(len(series), 1)
    for j, label in enumerate(series):
        ax.bar(x + (j - (len(series) - 1) / 2) * width, values[j] - 1.0, width, bottom=1.0, label=label)
    ax.axhline(1.0, color="0.3", lw=0.8)
    ax.set_xticks(x, names)
    ax.set_ylabel("maximum sizing factor $K_{max}$")
    ax.set_title(title)
    ax.legend(fontsize="small")
    ax.grid(axis="y", alpha=0.3)
    top = np.nanmax(values) if np.isfinite(values).any() else 1.0
    ax.set_ylim(0.95, max(1.05, top * 1.05))


def kmax_bars(study):
    """Fig. 4 kind: K_max per effector for every requirement case of the primary index."""
    names = _labels(study)
    cases = study.cases
    fig, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    series = [f"case {c.number}: α = {c.alpha:g}" for c in cases]
    _bars(ax, _kmax_matrix(cases, names), names, series,
          title=f"{study.scenario}: maximum sizing factors ({study.index.upper()})")
    return fig


def acai_vs_xacai(study, number: int = 1):
    """Fig. 5 kind: K_max per effector with each index (XACAI, ACAI) for case ``number``."""
    names = _labels(study)
    pairs = [(study.index, study.case(number))]
    pairs += [(ix, study.case(number, ix)) for ix in study.comparison]
    fig, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    alpha = pairs[0][1].alpha
    _bars(ax, _kmax_matrix([c for _, c in pairs], names), names, [ix.upper() for ix, _ in pairs],
          title=f"{study.scenario}: K_max, case {number} (α = {alpha:g}), by authority index")
    return fig


def scenario_heatmap(study, number: int = 1, index: str | None = None):
    """Sizing factor of every effector (columns) in every scenario (rows) for one case."""
    case = study.case(number, index)
    names = _labels(study)
    K = np.array([r.K for r in case.results]) if case.results else np.full((0, len(names)), np.nan)
    rows = [str(r.failure) + ("" if r.ok else f" [{r.status}]") for r in case.results]
    fig, ax = plt.subplots(figsize=(7, 1.5 + 0.22 * max(len(rows), 1)), layout="constrained")
    im = ax.imshow(K, aspect="auto", cmap="viridis", vmin=1.0,
                   vmax=max(1.0 + 1e-6, float(np.nanmax(K))) if np.isfinite(K).any() else 2.0)
    ax.set_xticks(np.arange(len(names)), names)
    ax.set_yticks(np.arange(len(rows)), rows, fontsize=6)
    ax.set_title(f"{study.scenario}: sizing factors K per scenario, case {number} "
                 f"(α = {case.alpha:g}, {case.index.upper()})", fontsize=9)
    fig.colorbar(im, ax=ax, label="K")
    return fig


def save_all(study, folder: str | Path, *, formats=("png", "svg")) -> list[Path]:
    """Write every figure of ``study`` into ``folder`` (which must be fresh); returns the paths.

    ``kmax`` (Fig. 4 kind), ``acai_vs_xacai_case<N>`` when the study has a
    comparison index (Fig. 5 kind, every case run) and ``heatmap_case<N>``.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    figures = {"kmax": kmax_bars(study)}
    for c in study.cases:
        if study.comparison:
            figures[f"acai_vs_xacai_case{c.number}"] = acai_vs_xacai(study, c.number)
        figures[f"heatmap_case{c.number}"] = scenario_heatmap(study, c.number)
    out = []
    for name, fig in figures.items():
        for ext in formats:
            path = folder / f"{name}.{ext}"
            fig.savefig(path, dpi=150)
            out.append(path)
        plt.close(fig)
    return out
