"""Randomised failure scenarios in the manner of NASA GUAM's failure generator.

GUAM's ``Challenge_Problems/Generate_Failures.m`` draws, per scenario, an effector,
a failure type, an onset time and, for a partial failure, the remaining
effectiveness; half the faults are permanent and half temporary. :func:`random_failures`
draws the same from a seeded generator, so that a campaign is reproducible.
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.model.failures_in_time import FAILURE_TYPES, TimedFailure, TimedFailureCase

__all__ = ["random_failures"]


def _draw(rng, vehicle, kind: str, name: str, onset: float, end: float | None) -> TimedFailure:
    e = vehicle.effector(name)
    remaining = rng.uniform(0.30, 0.98)
    values: dict = {}
    if kind in ("loss", "preloss"):
        values["fraction"] = 1.0 - remaining
    elif kind in ("runaway", "lock"):
        if kind == "runaway":
            values["bound"] = "max" if rng.random() < 0.5 else "min"
        else:
            values["position"] = rng.uniform(e.lower, e.upper)
    elif kind == "limits":
        mid, half = 0.5 * (e.upper + e.lower), 0.5 * (e.upper - e.lower) * remaining
        values["limits"] = (mid - half, mid + half)
    elif kind == "rate":
        rate = e.dynamics.rate_limit or (e.upper - e.lower) / max(e.dynamics.lag_constants()[0], 0.05)
        values["rate"] = rate * remaining
    return TimedFailure(name, kind, onset=onset, end=end, **values)


def random_failures(
    vehicle,
    count: int,
    *,
    seed: int = 0,
    duration: float = 20.0,
    onset=(0.5, 5.0),
    types=FAILURE_TYPES,
    effectors=None,
) -> list[TimedFailureCase]:
    """``count`` single-effector failures in time, drawn reproducibly.

    Per scenario: an effector and a type (uniform), an onset (uniform in ``onset``), the
    remaining effectiveness or range uniform in [0.30, 0.98] (losses, reduced limits and
    rates), a runaway to either limit, a lock anywhere within the limits; half of the
    faults permanent, the others ending after a duration uniform in [0.5, 5] s (within
    the run).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its effectors and their limits).
    count : int
        Number of scenarios.
    seed : int
        Seed of ``numpy.random.default_rng``.
    duration : float
        Length of the runs, s (onsets and ends stay within it).
    onset : tuple of float
        Range of the onset times, s.
    types : sequence of str
        Failure types to draw from.
    effectors : sequence of str, optional
        Effectors to draw from (default: all).

    Returns
    -------
    list of TimedFailureCase
    """
    if count < 0 or not math.isfinite(duration) or not 0 <= onset[0] <= onset[1] < duration:
        raise InputError(
            f"expected count >= 0 and 0 <= onset range < duration, got {count}, {onset}, {duration}",
            field="campaign",
        )
    unknown = sorted(set(types) - set(FAILURE_TYPES))
    if unknown:
        raise InputError(
            f"unknown failure type {unknown[0]!r}; expected {', '.join(FAILURE_TYPES)}", field="types"
        )
    names = list(effectors or vehicle.names)
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        kind = str(rng.choice(list(types)))
        name = str(rng.choice(names))
        t0 = float(rng.uniform(*onset))
        end = None if rng.random() < 0.5 else min(t0 + float(rng.uniform(0.5, 5.0)), 0.999 * duration)
        out.append(TimedFailureCase((_draw(rng, vehicle, kind, name, t0, end),)))
    return out
