"""Figures of the fault-tolerant sizing loop and of its DOE studies.

Functions take an :class:`ftsizing.mdao.MdaoResult` or a
:class:`ftsizing.mdao.doe.DoeResult`, draw with the Agg backend and return the
Figure; :func:`save` writes PNG and SVG. No numerics here.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

__all__ = ["convergence", "doe_scatter", "kmax_passes", "save"]


def convergence(result):
    """NonlinearBlockGS residual norm and MTOW per Gauss-Seidel pass."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6), layout="constrained")
    it = np.arange(1, len(result.residuals) + 1)
    ax1.semilogy(it, result.residuals, "o-")
    ax1.axhline(result.solver.get("atol", np.nan), color="0.4", ls="--", lw=0.8, label="atol")
    ax1.set_xlabel("iteration")
    ax1.set_ylabel("residual norm (change of the loop's outputs)")
    ax1.legend(fontsize="small")
    ax1.grid(alpha=0.3, which="both")
    mtow = [h["MTOW"] for h in result.history]
    ax2.plot(np.arange(1, len(mtow) + 1), mtow, "s-", color="C1")
    ax2.set_xlabel("iteration")
    ax2.set_ylabel("MTOW [kg]")
    ax2.grid(alpha=0.3)
    fig.suptitle(f"{result.setup.study.name}: fault-tolerant sizing loop "
                 f"({result.iterations} iterations)")
    return fig


def kmax_passes(result):
    """K_max per effector: first pass (initial MTOW) against the converged design."""
    names = list(result.setup.vehicle.names)
    first = np.array([result.first_pass["K_max"][n] for n in names])
    last = np.array([result.K_max[n] for n in names])
    x = np.arange(len(names))
    fig, ax = plt.subplots(figsize=(8, 3.8), layout="constrained")
    m1 = result.first_pass["MTOW"]
    ax.bar(x - 0.2, first - 1.0, 0.4, bottom=1.0, label=f"single pass (MTOW {m1:.3f} kg)")
    ax.bar(x + 0.2, last - 1.0, 0.4, bottom=1.0, label=f"converged (MTOW {result.MTOW:.3f} kg)")
    ax.axhline(1.0, color="0.3", lw=0.8)
    ax.set_xticks(x, result.setup.vehicle.labels)
    ax.set_ylabel("$K_{max}$ (eq 53), on each\ndesign's initial sizing")
    ax.set_ylim(0.95, max(1.05, float(max(first.max(), last.max())) * 1.05))
    ax.legend(fontsize="small")
    ax.grid(axis="y", alpha=0.3)
    ax.set_title(f"{result.setup.study.name}: maximum sizing factors, α = {result.setup.alpha:g}")
    return fig


def doe_scatter(result):
    """Every (scalar) response against every design variable, one panel each."""
    rows = result.cases.rows
    dvs = [v.name for v in result.spec.design_variables]
    resp = [k for k in (rows[0] if rows else {}) if k not in dvs and k != "index"
            and not isinstance(rows[0][k], list)]
    fig, axes = plt.subplots(len(resp), len(dvs), figsize=(3.2 * len(dvs), 2.8 * len(resp)),
                             layout="constrained", squeeze=False)
    for i, r in enumerate(resp):
        for j, d in enumerate(dvs):
            ax = axes[i, j]
            ax.scatter([row[d] for row in rows], [row[r] for row in rows], s=18)
            ax.set_xlabel(d.split(":", 2)[-1], fontsize="small")
            if j == 0:
                label = r.split(":")[-1]
                ax.set_ylabel(f"max {label}" if r.startswith("max ") else label, fontsize="small")
            ax.grid(alpha=0.3)
    fig.suptitle(f"DOE ({result.spec.generator}, {len(rows)} cases)")
    return fig


def save(fig, folder, stem: str, *, formats=("png", "svg")) -> list[Path]:
    """Write ``fig`` as ``folder/stem.<fmt>`` (new files only) and close it."""
    from ftsizing.io.errors import InputError

    out = []
    for fmt in formats:
        path = Path(folder) / f"{stem}.{fmt}"
        if path.exists():
            raise InputError("exists already; choose another folder", source=str(path))
        fig.savefig(path, dpi=150 if fmt == "png" else None)
        out.append(path)
    plt.close(fig)
    return out
