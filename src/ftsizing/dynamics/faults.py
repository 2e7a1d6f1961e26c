"""Failures in time acting on the actuators, and what the fault detection knows.

A failure (:class:`ftsizing.model.failures_in_time.TimedFailure`) changes the
effector from its onset to its end; the fault detection and isolation knows it from
``onset + latency`` to ``end + latency`` (GUAM and PX4 model it so: a fixed
detection delay, then a reconfigured allocation). Both states are recomputed from
the set of failures that act (or are known) whenever that set changes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.model.failures_in_time import TimedFailure, TimedFailureCase

__all__ = ["ActuatorState", "Event", "acts_at", "effector_state", "events", "resolve", "step_of"]

#: Types after which the effector's position is no longer commanded.
FIXED = ("hold", "runaway", "lock")


@dataclass(frozen=True)
class Event:
    """A change in one run at step ``step``: ``kind`` in onset, end, detect, clear."""

    step: int
    run: int
    kind: str


@dataclass
class ActuatorState:
    """The effective actuator of every effector of one run (SI).

    Attributes
    ----------
    driven : ndarray of bool
        The effector goes to ``target`` at ``rate`` whatever it is commanded.
    target : ndarray
        Where a driven effector goes.
    pre, post : ndarray
        Gain on the command before the actuator, and on its effect after it.
    lower, upper : ndarray
        Position limits.
    rate : ndarray
        Rate limits (inf: none).
    """

    driven: np.ndarray
    target: np.ndarray
    pre: np.ndarray
    post: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    rate: np.ndarray


def resolve(case: TimedFailureCase, vehicle, *, source: str | None = None) -> tuple[TimedFailure, ...]:
    """The failures of ``case`` with their effectors checked and values in SI.

    Parameters
    ----------
    case : TimedFailureCase
        The failures.
    vehicle : Vehicle
        The vehicle they apply to.
    source : str, optional
        Named in errors.

    Returns
    -------
    tuple of TimedFailure

    Raises
    ------
    InputError
        An unknown effector, or an angle given to an effector whose limits are not angles.
    """
    case.check(vehicle.names, source=source)
    out = []
    for f in case.failures:
        e = vehicle.effector(f.effector)
        if f.angle and e.unit != "deg":
            raise InputError(
                f"{f}: {f.effector} is not a surface; give its value without deg",
                source=source,
                field="failure",
            )
        out.append(f.in_si(e.from_display))
    return tuple(out)


def step_of(t: float, dt: float) -> int:
    """The first step ``k`` with ``k dt ≥ t`` (to rounding): when an event at ``t`` happens.

    Parameters
    ----------
    t, dt : float
        The event's time and the step, s.

    Returns
    -------
    int
    """
    return math.ceil(t / dt - 1e-9)


def acts_at(f: TimedFailure, k: int, dt: float, shift: float = 0.0) -> bool:
    """Whether ``f`` acts at step ``k``, its onset and end delayed by ``shift`` (the latency).

    Parameters
    ----------
    f : TimedFailure
        The failure.
    k : int
        The step.
    dt : float
        The step's length, s.
    shift : float
        0 for the failure itself, the latency for what the fault detection knows, s.

    Returns
    -------
    bool
    """
    stop = None if f.end is None else step_of(f.end + shift, dt)
    return step_of(f.onset + shift, dt) <= k and (stop is None or k < stop)


def events(
    failures: tuple[TimedFailure, ...], latency: float, dt: float, steps: int, run: int
) -> list[Event]:
    """The steps at which the failures of one run start, end, are detected and cleared.

    An event at time t happens at the first step ``k`` with ``k dt ≥ t``; events after
    the run are dropped.

    Parameters
    ----------
    failures : tuple of TimedFailure
        The run's failures.
    latency : float
        Detection latency, s.
    dt : float
        Step, s.
    steps : int
        Number of steps of the run.
    run : int
        The run's index in the batch.

    Returns
    -------
    list of Event
    """
    out = []
    for f in failures:
        times = {"onset": f.onset, "detect": f.onset + latency}
        if f.end is not None:
            times |= {"end": f.end, "clear": f.end + latency}
        for kind, t in times.items():
            k = step_of(t, dt)
            if k < steps:
                out.append(Event(k, run, kind))
    return out


def effector_state(nominal: ActuatorState, acting: list[tuple[TimedFailure, float, int]]) -> ActuatorState:
    """The actuators under the failures that act, applied in order to the nominal ones.

    Parameters
    ----------
    nominal : ActuatorState
        The healthy actuators.
    acting : list of (TimedFailure, float, int)
        Each failure that acts, the position its effector had at the onset (for hold)
        and the effector's column.

    Returns
    -------
    ActuatorState
    """
    s = ActuatorState(*(np.array(a, copy=True) for a in nominal.__dict__.values()))
    for f, held, j in acting:
        if f.type in FIXED:
            s.driven[j] = True
            if f.type == "hold":
                s.target[j] = held
            elif f.bound is not None:
                s.target[j] = s.upper[j] if f.bound == "max" else s.lower[j]
            else:
                s.target[j] = min(max(f.position, s.lower[j]), s.upper[j])
        elif f.type == "loss":
            s.post[j] *= 1.0 - f.fraction
        elif f.type == "preloss":
            s.pre[j] *= 1.0 - f.fraction
        elif f.type == "reversal":
            s.pre[j] *= -1.0
        elif f.type == "limits":
            s.lower[j], s.upper[j] = f.limits
        elif f.type == "rate":
            s.rate[j] = f.rate
    return s
