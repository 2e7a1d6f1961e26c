"""Why a failure case is not controllable, in words: the rank test, the authority, the axis.

:func:`uncontrollable_reason` reads an assessment row (``Assessment.row()``, as
``assessment*.json`` holds it); the console of ``ftsizing assess`` and the HTML report
both print it. :func:`missing_authority` says which axis a set of effectors cannot act
on, the reason an authority index is 0. An authority index (ACAI, XACAI, the exact
index) is the radius of the largest ball around u0 inside the attainable set (sizing
paper eq 23). When the effectors' efforts
do not span every authority axis the set is flat, the ball has no interior and the
index is 0, however large the effectors are. :func:`missing_authority` says why in
the terms of the axes: the axes no effector acts on, or the direction of axes
(a combination such as L − N) that none reaches.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.assessment import index_fields
from ftsizing.controllability.indices import DEFAULT_INDEX, get_index

__all__ = ["MAX_XACAI_NOTE", "missing_authority", "uncontrollable_reason"]

#: What "max XACAI" in a verdict is, and why it may exceed ρ_ref (the report and the console say it).
MAX_XACAI_NOTE = (
    "max XACAI: the largest XACAI of the failed vehicle with its live effectors resized by "
    "sizing factors up to the K cap (failed effectors and their partners not resized). It can "
    "exceed ρ_ref, which is the healthy vehicle's XACAI as sized (K = 1): resizing adds authority."
)


def missing_authority(Bl, Bnl, axes, *, rtol: float = 1e-9) -> str | None:
    """The axes (or the direction) on which effectors ``Bl``, ``Bnl`` give no effort.

    With eq 33's efforts ``Bl δ + Bnl |δ|`` an effector sweeps the span of its two
    columns, so the attainable set is flat exactly when

    .. math:: \\operatorname{rank} [B_l \\; B_{nl}] < n

    (n the number of authority axes).

    Parameters
    ----------
    Bl, Bnl : array_like, shape (n, m)
        Linear and even parts of the effectiveness on the authority axes.
    axes : sequence of str
        Names of the n axes (``X L M N``).
    rtol : float
        A row or a singular value below ``rtol`` times the largest entry counts as 0.

    Returns
    -------
    str or None
        ``"no effector acts on N"`` when whole axes are empty, ``"no effort along
        +0.707 L -0.707 N"`` when a combination of axes is out of reach, None when
        the efforts span every axis (a zero index then comes from u0 on or outside
        the set's boundary, not from a missing axis).

    Examples
    --------
    >>> missing_authority([[1.0, 0.0], [0.0, 2.0], [0.0, 0.0]], [[0.0] * 2] * 3, "LMN")
    'no effector acts on N'
    """
    G = np.hstack([np.atleast_2d(np.asarray(Bl, dtype=float)), np.atleast_2d(np.asarray(Bnl, dtype=float))])
    axes = list(axes)
    scale = float(np.abs(G).max()) if G.size else 0.0
    if scale == 0.0:
        return f"no effector acts on {_listed(axes)}"
    empty = [a for a, row in zip(axes, G) if np.abs(row).max() <= rtol * scale]
    if empty:
        return f"no effector acts on {_listed(empty)}"
    U, s, _ = np.linalg.svd(G)
    if G.shape[1] >= len(axes) and s[-1] > rtol * scale:
        return None
    v = U[:, -1]
    v = v * np.sign(v[np.argmax(np.abs(v))])
    terms = " ".join(f"{c:+.3g} {a}" for c, a in zip(v, axes) if abs(c) > 1e-3)
    top = int(np.argmax(np.abs(v)))
    mostly = f"mostly {axes[top]}, " if abs(v[top]) > 0.9 else ""
    return f"no effort along {terms} ({mostly}a combination of axes no effector reaches)"


def _listed(axes) -> str:
    return axes[0] if len(axes) == 1 else ", ".join(axes[:-1]) + f" or {axes[-1]}"


def uncontrollable_reason(
    row: dict, *, missing: str | None = None, states: int | None = None, rank_tol: float | None = None
) -> str:
    """Why an assessment row is not controllable; ``''`` if it is.

    The verdict (sizing paper eq 32 with the requirement of eq 51) fails on the rank
    test, on the authority, or on both; each failing part is said.

    Parameters
    ----------
    row : dict
        ``Assessment.row()``: ``controllable``, ``rank``, ``rank_full``, ``rank_margin``,
        ``max_xacai`` (``max_exact`` with ``index: exact``), ``max_xacai_status``, ``required``.
    missing : str, optional
        What :func:`missing_authority` says of the case's live effectors.
    states : int, optional
        The number of states of the rank test (9 for u v w p q r φ θ ψ).
    rank_tol : float, optional
        The rank test's tolerance, to set the margin against.

    Returns
    -------
    str
        The reasons, joined by ``"; "``.
    """
    if row.get("controllable"):
        return ""
    reasons = []
    if not row.get("rank_full", True):
        of = f" of {states} states" if states else ""
        tol = f" below the tolerance {rank_tol:g}" if rank_tol is not None else ""
        reasons.append(
            f"PBH rank deficient (rank {row.get('rank')}{of}, margin {_margin(row)}{tol}): "
            "a mode cannot be steered"
        )
    record = get_index(row.get("index") or DEFAULT_INDEX)
    name = record.label
    status = row.get("max_xacai_status") or "optimal"
    mx, req = row.get(index_fields(record.name)[1]), row.get("required") or 0.0
    if status == "rank deficient" and (mx is None or mx <= 0):
        reasons.append(f"no authority: {missing or 'the live effectors span too few axes'} (max {name} 0)")
    elif mx is None:
        reasons.append(f"max-{name} LP did not solve ({status})")
    elif req > 0 and mx < req:
        reasons.append(
            f"max {name} {mx:+.4f} < required {req:.4f} within the K cap"
            + (f": {missing}" if missing and mx <= 0 else "")
        )
    elif req <= 0 and mx <= 0:
        reasons.append(f"max {name} {mx:+.4f} ≤ 0" + (f": {missing}" if missing else ""))
    if status not in ("optimal", "rank deficient") and mx is not None:
        reasons.append(f"LP status {status}")
    return "; ".join(reasons) or "not controllable"


def _margin(row: dict) -> str:
    margin = row.get("rank_margin")
    return "n/a" if margin is None else f"{margin:.1e}"
