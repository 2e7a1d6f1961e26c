"""Figures of a sizing over flight conditions: K_max against speed (or condition).

Take a :class:`ftsizing.sizing.conditions.ConditionSizingStudy`; no numerics here.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ftsizing.plots.sizing import NOT_SIZED, grouped_kmax_bars, save_figures

__all__ = ["kmax_against_condition", "kmax_over_conditions", "save_conditions"]

#: K_max − 1 below this is "not resized" (the effector is left out of the figure's lines).
_RESIZED = 1e-6
#: Fewer conditions than this (or conditions sharing a speed) are drawn as grouped bars.
_LINE_MIN = 4


def _x(study):
    """Speeds when every condition has its own speed, else the condition's rank."""
    speeds = [c.speed for c in study.conditions]
    if len(set(speeds)) == len(speeds):
        return np.array(speeds), "airspeed (m/s)", None
    return np.arange(len(speeds)), "condition", [c.name for c in study.conditions]


def kmax_against_condition(study, number: int = 1, index: str | None = None):
    """K_max of each resized effector at each condition alone, for case ``number``.

    Circles and full lines: rotors; squares and dashed lines: surfaces (the effectors
    the study locks). A cross at K = 1 marks a condition where some scenario's
    requirement could not be met (left out of K_max); a dotted line, a change of
    authority axes between neighbouring conditions.
    """
    x, xlabel, ticks = _x(study)
    by = study.kmax_by_condition(number, index)
    names, labels = list(study.names), list(study.effector_labels)
    K = np.array(
        [[np.nan if by[c.name][n] is None else by[c.name][n] for n in names] for c in study.conditions],
        dtype=float,
    ).reshape(len(x), len(names))
    if ticks is not None or len(x) < _LINE_MIN:
        return _bars_by_condition(study, K, number, index)
    fig, ax = plt.subplots(figsize=(9.5, 4.4), layout="constrained")
    colours = plt.get_cmap("tab20")
    surface = _surfaces(study)
    shown = 0
    for j, lab in enumerate(labels):
        if np.nanmax(np.nan_to_num(K[:, j], nan=1.0)) - 1.0 <= _RESIZED:
            continue
        ax.plot(
            x,
            K[:, j],
            marker="s" if names[j] in surface else "o",
            ms=3.5,
            lw=1.2,
            ls="--" if names[j] in surface else "-",
            color=colours(j % 20),
            label=lab,
        )
        shown += 1
    _regimes(ax, study, x)
    cases = [study.per_condition[c.name].case(number, index) for c in study.conditions]
    missed = [xi for xi, case in zip(x, cases) if case.not_met]
    if missed:
        ax.plot(
            missed,
            np.ones(len(missed)),
            "x",
            color="tab:red",
            ms=7,
            label="requirement not met in some scenario",
        )
    ax.axhline(1.0, color="0.6", lw=0.8)
    alpha = cases[0].alpha
    ix = (index or study.index).upper()
    ax.set_title(
        f"{study.scenario}: K_max at each condition, case {number} (α = {alpha:g}, {ix}, "
        f"ρ_ref at each condition)",
        fontsize=10,
    )
    ax.set_xlabel(xlabel)
    ax.set_ylabel("K_max (–)")
    if ticks is not None:
        ax.set_xticks(x, ticks)
    if shown == 0:
        ax.text(
            0.5, 0.5, "no effector resized at any condition", transform=ax.transAxes, ha="center", va="center"
        )
    if shown or missed:
        ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    ax.grid(alpha=0.3)
    return fig


def _bars_by_condition(study, K, number, index):
    """Grouped bars, one per condition: a line between two or three points would read as a trend."""
    cases = [study.per_condition[c.name].case(number, index) for c in study.conditions]
    ix = (index or study.index).upper()
    fig, ax = plt.subplots(figsize=(9.5, 4.4), layout="constrained")
    series = [
        f"{c.name} ({c.speed:g} m/s)" + (f"\n{len(case.not_met)} scenario(s) not met" if case.not_met else "")
        for c, case in zip(study.conditions, cases)
    ]
    grouped_kmax_bars(
        ax,
        K,
        list(study.effector_labels),
        series,
        title=f"{study.scenario}: K_max at each condition, case {number} (α = {cases[0].alpha:g}, "
        f"{ix}, ρ_ref at each condition)",
    )
    return fig


def _surfaces(study) -> set:
    """Names of the effectors the screening treats as surfaces (lockable), dashed in the figure."""
    out = set()
    for st in study.per_condition.values():
        for row in st.screened:
            out |= {p.split(":")[0].strip() for p in row["failure"].split(",") if ":lock@" in p}
    return out


def _regimes(ax, study, x) -> None:
    """A dotted line where the authority axes change between neighbouring conditions."""
    conds = study.conditions
    for i in range(1, len(conds)):
        a, b = conds[i - 1].axes, conds[i].axes
        if a is not None and b is not None and tuple(a) != tuple(b):
            mid = 0.5 * (x[i - 1] + x[i])
            ax.axvline(mid, color="0.3", ls=":", lw=1)
            ax.annotate(
                f"axes {' '.join(a)} | {' '.join(b)}",
                (mid, 1.0),
                xytext=(3, 4),
                textcoords="offset points",
                fontsize=7,
                color="0.3",
                rotation=90,
                va="bottom",
            )


def kmax_over_conditions(study):
    """Fig. 4 kind: K_max over every condition × failure, per effector and requirement case."""
    keys = [k for k in study.case_keys() if k[0] == study.index]
    rows = []
    for _, number, _, _ in keys:
        km, _ = study.kmax(number)
        rows.append([np.nan if km[n] is None else km[n] for n in study.names])
    fig, ax = plt.subplots(figsize=(9.5, 4.2), layout="constrained")
    grouped_kmax_bars(
        ax,
        np.array(rows, dtype=float).reshape(len(keys), len(study.names)),
        list(study.effector_labels),
        [f"case {n}: α = {a:g}" for _, n, a, _ in keys],
        title=f"{study.scenario}: K_max over {len(study.conditions)} conditions × failures "
        f"({study.index.upper()})" + _uncontrollable(study),
    )
    return fig


def _uncontrollable(study) -> str:
    """A title line counting the (condition, failure) pairs not sized because uncontrollable."""
    screened = [row for st in study.per_condition.values() for row in st.screened]
    lost = sum(not row["controllable"] for row in screened)
    if not lost:
        return ""
    return f"\n{lost} of {len(screened)} (condition, failure) pairs uncontrollable: {NOT_SIZED}"


def save_conditions(study, folder: str | Path, *, formats=("png", "svg")) -> list[Path]:
    """``kmax`` (over all conditions) and ``kmax_by_condition_case<N>`` into ``folder``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    figures = {"kmax": kmax_over_conditions(study)}
    for ix, number, _, _ in study.case_keys():
        if ix == study.index:
            figures[f"kmax_by_condition_case{number}"] = kmax_against_condition(study, number)
    return save_figures(figures, folder, formats)
