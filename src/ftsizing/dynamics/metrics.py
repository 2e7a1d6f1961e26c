"""Metrics of a run and the dynamic verdict.

From the time histories (:class:`ftsizing.dynamics.integrator.Histories`), per run,
with ``e = x − x_ref`` and ``t_f`` the first failure's onset (0 without failure):

``peak_attitude``
    ``max_t max(|e_φ|, |e_θ|)``, rad.
``peak_rate``
    ``max_t max(|e_p|, |e_q|, |e_r|)``, rad/s.
``recovery_time``
    From ``t_f`` to the first time after which ``|e_φ|, |e_θ| ≤`` the attitude band and
    ``|e_p|, |e_q|, |e_r| ≤`` the rate band until the end (0 if never left; inf if not
    back by the end), s.
``trim_time``
    From ``t_f`` to the first time after which the rates stay within ``trim_rate`` and
    the accelerations ``|u̇|, |v̇|, |ẇ|`` within ``trim_acceleration``: a new trim, s (inf
    if none).
``allocation_error``
    RMS over the run of ``ν_cmd − ν_achieved`` per authority axis (N, N·m), and
    ``allocation_error_max`` its largest magnitude.
``tracking_error``
    RMS over the run of ``|e_φ|, |e_θ|, |e_ψ|``, rad.
``saturated_time``
    Per effector, the time at a position limit or at its rate limit, s.
``effort_deficit``
    At the end of the run, ``max_i |F(δ) − F(δ0)|_i / ν_max,i`` on the authority axes:
    how far the effectors are from holding the reference trim's effort (0 once they do).

The dynamic verdict (:class:`Bounds`) passes a run that stays within the envelope
(``|φ|, |θ| ≤ 30°`` by default, deviations from the reference), recovers within
``max_recovery_s`` (default 2, in s), reaches a new trim, and ends with an effort deficit within
``effort_tolerance`` (1 % of the effort range): a new trim *at the reference condition*.
The last condition is what the static indices ask (the exact index is negative when no
input holds the trim's effort), so a failure that cannot trim is never judged recovered,
whatever attitude the linear model finds to settle at.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Bounds", "DynamicVerdict", "RunMetrics", "run_metrics", "verdict"]


@dataclass(frozen=True)
class Bounds:
    """Bounds of the dynamic verdict and bands of the metrics (SI; defaults stated).

    Attributes
    ----------
    max_attitude : float
        Envelope on ``|φ − φ_ref|``, ``|θ − θ_ref|``, rad (30°).
    max_recovery_s : float
        Largest recovery time, s (default 2).
    attitude_band, rate_band : float
        Bands of "recovered": 5° and 10°/s.
    trim_rate, trim_acceleration : float
        A new trim: rates within 1°/s, accelerations within 0.1 m/s².
    effort_tolerance : float
        Largest final effort deficit, a fraction of the effort range (0.01).
    """

    max_attitude: float = math.radians(30.0)
    max_recovery_s: float = 2.0
    attitude_band: float = math.radians(5.0)
    rate_band: float = math.radians(10.0)
    trim_rate: float = math.radians(1.0)
    trim_acceleration: float = 0.1
    effort_tolerance: float = 0.01


@dataclass(frozen=True)
class RunMetrics:
    """The metrics of one run (module docstring); SI units."""

    peak_attitude: float
    peak_rate: float
    recovery_time: float
    trim_time: float
    allocation_error: np.ndarray
    allocation_error_max: float
    tracking_error: float
    saturated_time: np.ndarray
    effort_deficit: float


@dataclass(frozen=True)
class DynamicVerdict:
    """The dynamic verdict of one run.

    Attributes
    ----------
    within_envelope : bool
        The attitude never left the envelope.
    recovered : bool
        Back within the bands in time.
    trimmed : bool
        A new trim at the reference condition (trim reached, effort deficit within tolerance).
    passed : bool
        All three.
    """

    within_envelope: bool
    recovered: bool
    trimmed: bool

    @property
    def passed(self) -> bool:
        return self.within_envelope and self.recovered and self.trimmed


def _settle_time(inside: np.ndarray, t: np.ndarray, t0: float) -> float:
    """Time from ``t0`` after which ``inside`` holds to the end (inf if not at the end)."""
    if not inside[-1]:
        return math.inf
    outside = np.flatnonzero(~inside)
    if outside.size == 0:
        return 0.0
    return max(0.0, float(t[outside[-1] + 1] - t0))


def run_metrics(h, s: int, onset: float, nu_max: np.ndarray, bounds: Bounds = Bounds()) -> RunMetrics:
    """The metrics of run ``s`` of the histories ``h``.

    Parameters
    ----------
    h : Histories
        The batch's histories.
    s : int
        The run.
    onset : float
        Its first failure's onset (0 without failure), s.
    nu_max : ndarray, shape (n,)
        Half the effort range per authority axis (the normaliser of the deficit).
    bounds : Bounds
        Bands of recovery and trim.

    Returns
    -------
    RunMetrics
    """
    t = h.t
    dt = t[1] - t[0] if t.size > 1 else 0.0
    e = h.x[s] - h.x_ref
    att = np.max(np.abs(e[:, 6:8]), axis=1)
    rate = np.max(np.abs(e[:, 3:6]), axis=1)
    inside = (att <= bounds.attitude_band) & (rate <= bounds.rate_band)
    rates = np.max(np.abs(h.x[s][:, 3:6]), axis=1)
    accel = np.max(np.abs(h.xdot[s][:, :3]), axis=1)
    trim = (rates <= bounds.trim_rate) & (accel <= bounds.trim_acceleration)
    err = h.nu_cmd[s] - h.nu_achieved[s]
    return RunMetrics(
        peak_attitude=float(att.max()),
        peak_rate=float(rate.max()),
        recovery_time=_settle_time(inside, t, onset),
        trim_time=_settle_time(trim, t, onset),
        allocation_error=np.sqrt(np.mean(err**2, axis=0)),
        allocation_error_max=float(np.max(np.linalg.norm(err, axis=1))),
        tracking_error=float(np.sqrt(np.mean(np.sum(e[:, 6:9] ** 2, axis=1)))),
        saturated_time=h.saturated[s].sum(axis=0) * dt,
        effort_deficit=float(np.max(np.abs(h.nu_achieved[s][-1]) / nu_max)),
    )


def verdict(metrics: RunMetrics, bounds: Bounds = Bounds()) -> DynamicVerdict:
    """The dynamic verdict of a run's metrics against ``bounds`` (module docstring).

    Parameters
    ----------
    metrics : RunMetrics
        The run's metrics.
    bounds : Bounds
        The bounds.

    Returns
    -------
    DynamicVerdict
    """
    return DynamicVerdict(
        within_envelope=metrics.peak_attitude <= bounds.max_attitude,
        recovered=metrics.recovery_time <= bounds.max_recovery_s,
        trimmed=math.isfinite(metrics.trim_time) and metrics.effort_deficit <= bounds.effort_tolerance,
    )
