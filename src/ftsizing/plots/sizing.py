"""Figures of a fault-tolerant sizing study (sizing paper Fig. 4 and Fig. 5).

All functions take a :class:`ftsizing.sizing.study.SizingStudy`, draw with the
non-interactive Agg backend and return the matplotlib Figure; :func:`save_all`
writes each as PNG and SVG. No numerics here: everything comes from the study.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ftsizing.io.results import format_k
from ftsizing.plots.text import drawable, savefig, warn_missing

__all__ = [
    "acai_vs_xacai",
    "figure_builders",
    "grouped_kmax_bars",
    "k_text",
    "kmax_bars",
    "save_all",
    "scenario_heatmap",
]


def _labels(study):
    """One label scheme everywhere: the model's effector labels (ρ1, τp), as in the MDAO figures."""
    labels = getattr(study, "effector_labels", None)
    return list(labels) if labels else list(study.names)


def k_text(k) -> str:
    """K with enough digits to tell 1.0001 from 1 (exactly 1 as ``1``, undefined as n/a)."""
    text = format_k(k)
    return "n/a" if text == "-" else text


def _kmax_matrix(cases, names):
    return np.array(
        [[np.nan if c.kmax[n] is None else c.kmax[n] for n in names] for c in cases], dtype=float
    ).reshape(len(cases), len(names))


#: What a hatched, labelled slot means in the K_max bars (legend and tests read it).
NOT_SIZED = "not sized"


def grouped_kmax_bars(ax, values, labels, series, *, title, note: str = ""):
    """Grouped bars from K = 0: one group per effector, one bar per series (row of ``values``).

    Every bar carries its value. An effector without K_max (no scenario of the series
    met the requirement) is never drawn as a bar: its slot is hatched over the whole
    height and labelled "not sized", so that it cannot read as K = 1 (not resized).
    A panel with no value at all says why it is empty.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The panel to draw on.
    values : ndarray, shape (len(series), len(labels))
        K_max of each series and effector (NaN: not sized).
    labels : sequence of str
        The effectors, one group each.
    series : sequence of str
        The legend label of each row of ``values``.
    title : str
        The panel's title.
    note : str, optional
        What a panel with no value says, instead of the default reason.

    Returns
    -------
    None
        The bars are drawn on ``ax``.
    """
    x = np.arange(len(labels))
    width = 0.8 / max(len(series), 1)
    finite = np.isfinite(values)
    top = float(np.nanmax(values)) if finite.any() else 1.0
    for j, label in enumerate(series):
        xs = x + (j - (len(series) - 1) / 2) * width
        v = values[j]
        ax.bar(xs, np.where(np.isfinite(v), v, 0.0), width, label=label, color=f"C{j}")
        for k, xx in zip(v, xs):
            if np.isfinite(k):
                ax.text(xx, k + 0.01 * top, k_text(k), rotation=90, ha="center", va="bottom", fontsize=6)
            else:
                _not_sized_slot(ax, xx, width)
    ax.axhline(1.0, color="0.3", lw=0.8, ls="--")
    ax.set_xticks(x, labels)
    ax.set_xlabel("effector")
    ax.set_ylabel("maximum sizing factor $K_{max}$ (–)")
    ax.set_title(title, fontsize=10)
    ax.set_ylim(0.0, max(1.2, top * 1.22))
    ax.grid(axis="y", alpha=0.3)
    if not finite.any():
        ax.text(
            0.5,
            0.6,
            note or "no failure scenario met the requirement:\nK_max is undefined (not sized, not K = 1)",
            transform=ax.transAxes,
            ha="center",
            va="center",
            fontsize=10,
            color="tab:red",
            bbox={"facecolor": "white", "edgecolor": "tab:red", "boxstyle": "round"},
            zorder=5,
        )
    handles, names = ax.get_legend_handles_labels()
    if not finite.all():
        from matplotlib.patches import Patch

        handles.append(Patch(facecolor="0.93", edgecolor="0.55", hatch="//", lw=0.5))
        names.append(f"{NOT_SIZED}: no scenario\nmet the requirement")
    ax.legend(
        handles,
        names,
        fontsize="small",
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        borderaxespad=0.0,
        title="K = 1: not resized",
        title_fontsize="x-small",
    )


def _not_sized_slot(ax, x: float, width: float) -> None:
    """A slot without K_max: hatched over the axis height, labelled, no bar (never K = 1)."""
    from matplotlib.transforms import blended_transform_factory

    across = blended_transform_factory(ax.transData, ax.transAxes)
    ax.add_patch(
        plt.Rectangle(
            (x - width / 2, 0.0),
            width,
            1.0,
            transform=across,
            facecolor="0.93",
            edgecolor="0.55",
            hatch="//",
            lw=0.5,
            zorder=0.5,
        )
    )
    ax.text(
        x,
        0.3,
        NOT_SIZED,
        transform=across,
        rotation=90,
        ha="center",
        va="center",
        fontsize=7,
        color="0.25",
        bbox={"facecolor": "white", "edgecolor": "none", "pad": 1.0},
        zorder=3,
    )


def _series_label(case) -> str:
    """A requirement case's legend entry; the scenarios it could not size are counted in it."""
    label = f"case {case.number}: α = {case.alpha:g}"
    missed = len(case.not_met)
    if missed and missed == len(case.results):
        return f"{label} ({NOT_SIZED})"
    return label + (f"\n{missed} of {len(case.results)} {NOT_SIZED}" if missed else "")


def kmax_bars(study):
    """Fig. 4 kind: K_max per effector for every requirement case of the primary index."""
    names = list(study.names)
    cases = study.cases
    fig, ax = plt.subplots(figsize=(9.5, 4.2), layout="constrained")
    series = [_series_label(c) for c in cases]
    lost = sum(not s["controllable"] for s in study.screened)
    screened = len(study.screened)
    grouped_kmax_bars(
        ax,
        _kmax_matrix(cases, names),
        _labels(study),
        series,
        title=f"{study.scenario}: maximum sizing factors ({study.index.upper()})"
        + (f"\n{lost} of {screened} failure scenarios uncontrollable: {NOT_SIZED}" if lost else ""),
        note="" if study.cases and any(c.results for c in cases) else _no_sizable(study),
    )
    return fig


def _no_sizable(study) -> str:
    """Why a study has no K_max at all (every scenario uncontrollable, or none enumerated)."""
    if not study.screened:
        return "no failure scenario: K_max is undefined"
    return (
        f"all {len(study.screened)} failure scenarios are uncontrollable:\n"
        f"{NOT_SIZED}, K_max is undefined (not K = 1)"
    )


def acai_vs_xacai(study, number: int = 1):
    """Fig. 5 kind: K_max per effector with each index (XACAI, ACAI) for case ``number``."""
    names = list(study.names)
    pairs = [(study.index, study.case(number))]
    pairs += [(ix, study.case(number, ix)) for ix in study.comparison]
    fig, ax = plt.subplots(figsize=(9.5, 4.2), layout="constrained")
    alpha = pairs[0][1].alpha
    grouped_kmax_bars(
        ax,
        _kmax_matrix([c for _, c in pairs], names),
        _labels(study),
        [ix.upper() for ix, _ in pairs],
        title=f"{study.scenario}: K_max, case {number} (α = {alpha:g}), by authority index",
    )
    return fig


#: K − 1 below this is "not resized" (white) in the heat map; its colours run on log(K − 1).
_RESIZED = 1e-6


def scenario_heatmap(study, number: int = 1, index: str | None = None):
    """Sizing factor of every effector (columns) in the scenarios that resize one (rows), one case.

    Each resized cell prints K; the colour is log10(K − 1), so 1.0001, 1.01 and 1.1 differ.
    A cell with K exactly 1 (not resized: most of them) is white and blank; the
    scenario's failed effectors are grey and marked ✕. Rows are the scenarios with a
    resized effector and those not sized (their status in brackets); the others
    (sized, K = 1 throughout) are counted in the title and not drawn: they would be
    rows of blanks, and every scenario is in the scenarios CSV (``scenarios.csv`` of
    ``size``, ``sizing-scenarios.csv`` of ``run``) and the
    report's table. A case with nothing to draw (nothing resized, or no scenario to
    size) is a message, not an empty axis.
    """
    from matplotlib.colors import LogNorm

    case = study.case(number, index)
    names = list(study.names)
    K = np.array([r.K for r in case.results], dtype=float).reshape(len(case.results), len(names))
    failed = np.array([[n in r.failure.effectors for n in names] for r in case.results], dtype=bool).reshape(
        K.shape
    )
    excess = np.where(failed | ~np.isfinite(K), np.nan, K - 1.0)
    resized = excess > _RESIZED
    drawn = resized.any(axis=1) | np.array([not r.ok for r in case.results], dtype=bool)
    rows = [str(r.failure) + ("" if r.ok else f" [{r.status}]") for r, d in zip(case.results, drawn) if d]
    K, failed, excess, resized = K[drawn], failed[drawn], excess[drawn], resized[drawn]
    fig, ax = plt.subplots(figsize=(8.5, 1.8 + 0.24 * max(len(rows), 1)), layout="constrained")
    _heatmap_labels(ax, study, case, number, rows)
    if not rows:  # a message, not an empty box with tick labels
        ax.set_axis_off()
        text = _nothing_drawn(study, case)
        ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="tab:red")
        return fig
    shown = np.where(resized, excess, np.nan)
    hi = float(np.nanmax(shown)) if resized.any() else 1e-3
    lo = min(float(np.nanmin(shown)) if resized.any() else 1e-4, hi / 10)
    cmap = plt.get_cmap("YlOrRd").with_extremes(bad="white")
    im = ax.imshow(
        np.ma.masked_invalid(shown),
        aspect="auto",
        cmap=cmap,
        norm=LogNorm(vmin=max(lo, 1e-6), vmax=max(hi, 1e-5)),
    )
    for (i, j), k in np.ndenumerate(K):
        if failed[i, j]:
            ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, color="0.55", zorder=2, in_layout=False))
            ax.text(j, i, "✕", ha="center", va="center", fontsize=6, color="white", zorder=3, in_layout=False)
        elif (text := k_text(k)) != "1":  # K exactly 1 stays blank: the title says so
            dark = resized[i, j] and shown[i, j] > np.sqrt(lo * hi) * 3
            ax.text(
                j,
                i,
                text,
                ha="center",
                va="center",
                fontsize=5.5,
                color="white" if dark else "black",
                zorder=3,
                in_layout=False,
            )
    cb = fig.colorbar(im, ax=ax, label="K − 1 (–), log scale")
    cb.ax.tick_params(labelsize=7)
    return fig


def _nothing_drawn(study, case) -> str:
    """Why a heat map has no row: nothing resized, or no scenario to size (and why)."""
    if case.results:
        return "no scenario resizes an effector: K = 1 throughout"
    lost = sum(not s["controllable"] for s in getattr(study, "screened", ()))
    if lost:
        return f"no failure scenario to size: all {lost} are uncontrollable ({NOT_SIZED})"
    return "no controllable failure scenario to size"


def _heatmap_labels(ax, study, case, number: int, rows: list[str]) -> None:
    """Axes, ticks and title of :func:`scenario_heatmap` (``rows``: the scenarios drawn)."""
    ax.set_xticks(np.arange(len(study.names)), _labels(study))
    ax.set_yticks(np.arange(len(rows)), rows, fontsize=6)
    ax.set_xlabel("effector")
    ax.set_ylabel("failure scenario")
    hidden = len(case.results) - len(rows)
    ax.set_title(
        f"{study.scenario}: sizing factors K per scenario, case {number} "
        f"(α = {case.alpha:g}, {case.index.upper()}); ✕ failed, blank: K = 1\n"
        f"{len(rows)} of {len(case.results)} scenarios drawn"
        + (f", {hidden} with K = 1 throughout not drawn (all in the scenarios CSV)" if hidden else ""),
        fontsize=9,
    )


def figure_builders(study) -> dict:
    """The figures :func:`save_all` writes: file stem -> a function drawing it (no argument).

    ``kmax`` (Fig. 4 kind), ``acai_vs_xacai_case<N>`` when the study has a
    comparison index (Fig. 5 kind, every case run) and ``heatmap_case<N>``.
    """
    _warn_undrawable(study)  # here, once, before the figures are shared out to processes
    builders = {"kmax": partial(kmax_bars, study)}
    for c in study.cases:
        if study.comparison:
            builders[f"acai_vs_xacai_case{c.number}"] = partial(acai_vs_xacai, study, c.number)
        builders[f"heatmap_case{c.number}"] = partial(scenario_heatmap, study, c.number)
    return builders


def _warn_undrawable(study) -> None:
    """One warning for the characters of the study's labels that no installed font draws."""
    texts = [study.scenario, *_labels(study)]
    texts += [str(r.failure) for c in study.cases for r in c.results]
    warn_missing(set().union(*(drawable(t)[1] for t in texts)))


def save_all(study, folder: str | Path, *, formats=("png", "svg"), names=None) -> list[Path]:
    """Write every figure of ``study`` (:func:`figure_builders`) into ``folder``; returns the paths.

    ``names``: only these stems (a share of the figures, for one of the processes of
    :func:`ftsizing.plots.parallel.start_jobs`). Each figure is drawn, written and closed
    before the next one is drawn.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for name, build in figure_builders(study).items():
        if names is None or name in names:
            out += save_figures({name: build()}, folder, formats)
    return out


def save_figures(figures: dict, folder: Path, formats=("png", "svg")) -> list[Path]:
    """Write every ``{name: figure}`` in each format into ``folder`` (150 dpi) and close it."""
    out = []
    for name, fig in figures.items():
        for ext in formats:
            path = folder / f"{name}.{ext}"
            savefig(fig, path, dpi=150)
            out.append(path)
        plt.close(fig)
    return out
