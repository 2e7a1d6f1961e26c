"""Metrics of a run and the dynamic verdict.

Per run, with ``e = x − x_ref`` and ``t_f`` the first failure's onset (0 without
failure), accumulated step by step as the batch runs (:class:`MetricsAccumulator`), so
that a campaign need not keep its time histories:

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

__all__ = ["Bounds", "DynamicVerdict", "MetricsAccumulator", "RunMetrics", "verdict"]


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


class MetricsAccumulator:
    """The metrics of a batch of S runs, updated step by step (no history kept).

    Parameters
    ----------
    S, m, n : int
        Runs, effectors and authority axes.
    bounds : Bounds
        Bands of recovery and trim.
    """

    def __init__(self, S: int, m: int, n: int, bounds: Bounds = Bounds()):
        self.bounds = bounds
        self.steps = 0
        self.peak_attitude = np.zeros(S)
        self.peak_rate = np.zeros(S)
        self.last_outside = np.full(S, -1)  # last step outside the recovery bands
        self.last_untrimmed = np.full(S, -1)  # last step not at a trim
        self.error_sq = np.zeros((S, n))
        self.error_max = np.zeros(S)
        self.tracking_sq = np.zeros(S)
        self.saturated = np.zeros((S, m))
        self.final_effort = np.zeros((S, n))

    def update(self, k, x, x_ref, xdot, nu_cmd, nu_achieved, saturated) -> None:
        """Take step ``k`` of every run into account.

        Parameters
        ----------
        k : int
            The step.
        x, x_ref, xdot : ndarray, shape (S, 9) (``x_ref`` (9,) for all)
            States, reference, state derivatives at the step.
        nu_cmd, nu_achieved : ndarray, shape (S, n)
            Commanded and achieved virtual control.
        saturated : ndarray of bool, shape (S, m)
            Effectors at a position or rate limit over the step.
        """
        b = self.bounds
        e = x - x_ref
        att = np.max(np.abs(e[:, 6:8]), axis=1)
        rate = np.max(np.abs(e[:, 3:6]), axis=1)
        np.maximum(self.peak_attitude, att, out=self.peak_attitude)
        np.maximum(self.peak_rate, rate, out=self.peak_rate)
        outside = (att > b.attitude_band) | (rate > b.rate_band)
        self.last_outside[outside] = k
        trim = (np.max(np.abs(x[:, 3:6]), axis=1) <= b.trim_rate) & (
            np.max(np.abs(xdot[:, :3]), axis=1) <= b.trim_acceleration
        )
        self.last_untrimmed[~trim] = k
        err = nu_cmd - nu_achieved
        self.error_sq += err**2
        np.maximum(self.error_max, np.linalg.norm(err, axis=1), out=self.error_max)
        self.tracking_sq += np.sum(e[:, 6:9] ** 2, axis=1)
        self.saturated += saturated
        self.final_effort = nu_achieved
        self.steps = k + 1

    def _settle(self, last: np.ndarray, t: np.ndarray, onsets: np.ndarray) -> np.ndarray:
        """From the onset to the step after the last one outside (0 if never; inf if at the end)."""
        after = t[np.minimum(last + 1, t.size - 1)] - onsets
        out = np.where(last < 0, 0.0, np.maximum(0.0, after))
        return np.where(last >= self.steps - 1, math.inf, out)

    def metrics(self, t: np.ndarray, onsets: np.ndarray, nu_max: np.ndarray) -> list[RunMetrics]:
        """The metrics of every run (module docstring).

        Parameters
        ----------
        t : ndarray, shape (T,)
            The times of the steps, s.
        onsets : ndarray, shape (S,)
            Each run's first onset (0 without failure), s.
        nu_max : ndarray, shape (n,)
            Half the effort range per authority axis (the normaliser of the deficit).

        Returns
        -------
        list of RunMetrics
        """
        dt = t[1] - t[0] if t.size > 1 else 0.0
        recovery = self._settle(self.last_outside, t, onsets)
        trim = self._settle(self.last_untrimmed, t, onsets)
        deficit = np.max(np.abs(self.final_effort) / nu_max, axis=1)
        rms = np.sqrt(self.error_sq / self.steps)
        tracking = np.sqrt(self.tracking_sq / self.steps)
        return [
            RunMetrics(
                peak_attitude=float(self.peak_attitude[s]),
                peak_rate=float(self.peak_rate[s]),
                recovery_time=float(recovery[s]),
                trim_time=float(trim[s]),
                allocation_error=rms[s],
                allocation_error_max=float(self.error_max[s]),
                tracking_error=float(tracking[s]),
                saturated_time=self.saturated[s] * dt,
                effort_deficit=float(deficit[s]),
            )
            for s in range(len(onsets))
        ]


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
