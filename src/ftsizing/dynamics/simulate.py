"""``simulate``: failures in time in the closed loop, one run or a batch.

The loop (:mod:`ftsizing.dynamics.integrator`): the vehicle's linear model about its
healthy trim with effector saturation, rate limits, lags and delays
(:mod:`ftsizing.dynamics.plant`, :mod:`ftsizing.model.effector_dynamics`); an LQR on the
virtual control (:mod:`ftsizing.dynamics.control_law`); any registered allocator with
fault detection after a latency (:mod:`ftsizing.dynamics.allocation_loop`); metrics and
a dynamic verdict per run (:mod:`ftsizing.dynamics.metrics`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ftsizing.allocation import get_allocator
from ftsizing.dynamics.control_law import bryson_weights, lqr_gain
from ftsizing.dynamics.faults import resolve
from ftsizing.dynamics.integrator import Histories, run_batch
from ftsizing.dynamics.metrics import Bounds, DynamicVerdict, MetricsAccumulator, RunMetrics, verdict
from ftsizing.dynamics.plant import LinearPlant, linear_plant
from ftsizing.dynamics.signals import Doublet, Gust, Step
from ftsizing.io.errors import InputError
from ftsizing.model.failures_in_time import TimedFailureCase
from ftsizing.model.vehicle import Vehicle

__all__ = ["SimulationResult", "simulate", "simulate_many"]

#: The verdict's default bounds (|φ|, |θ| ≤ 30°, recovery ≤ 2 s).
DEFAULT_BOUNDS = Bounds()


@dataclass(frozen=True)
class SimulationResult:
    """One closed-loop run (SI; angles in rad).

    The time histories (``states`` to ``detected``) are None when the run was simulated
    with ``keep_histories=False``; the metrics and the verdict are always there.

    Attributes
    ----------
    failures : TimedFailureCase
        The failures of the run.
    latency : float
        The fault detection latency, s.
    allocator : str
        The allocator's name.
    times : ndarray, shape (T,)
        Sample times, s (the step of the loop).
    states : ndarray, shape (T, 9)
        u v w p q r φ θ ψ, deviations from trim.
    reference : ndarray, shape (T, 9)
        The commanded reference.
    positions : ndarray, shape (T, m)
        Effector positions.
    commands : ndarray, shape (T, m)
        Positions the allocator asked for.
    nu_commanded, nu_achieved : ndarray, shape (T, n)
        Commanded and achieved virtual control on the authority axes.
    saturated : ndarray of bool, shape (T, m)
        At a position or rate limit.
    detected : ndarray of bool, shape (T,)
        The allocator uses the failure-revised model.
    metrics : RunMetrics
        Peak deviations, recovery and trim times, errors, saturation.
    verdict : DynamicVerdict
        Against the bounds.
    effectors : tuple of str
        Effector names, the columns of ``positions``.

    References
    ----------
    NASA's Generic Urban Air Mobility (GUAM) simulation (the metrics of a failure transient).

    Examples
    --------
    >>> import ftsizing as fts
    >>> run = fts.simulate_many(fts.load_vehicle("fixed_wing_ultrastick25e"), [""], latency=0.1)[0]
    >>> isinstance(run, fts.SimulationResult), run.states.shape[0] == run.times.shape[0]
    (True, True)
    """

    failures: TimedFailureCase
    latency: float
    allocator: str
    times: np.ndarray
    states: np.ndarray
    reference: np.ndarray
    positions: np.ndarray
    commands: np.ndarray
    nu_commanded: np.ndarray
    nu_achieved: np.ndarray
    saturated: np.ndarray
    detected: np.ndarray
    metrics: RunMetrics
    verdict: DynamicVerdict
    effectors: tuple[str, ...]


def _latencies(latency, S: int, duration: float, source) -> np.ndarray:
    lat = np.broadcast_to(np.asarray(latency, dtype=float), (S,)).copy()
    if not np.all(np.isfinite(lat)) or np.any(lat < 0):
        raise InputError(f"expected a detection latency >= 0, got {latency}", source=source, field="latency")
    if np.any(lat > duration):
        raise InputError(
            f"the detection latency {lat.max():g} s is longer than the run ({duration:g} s)",
            source=source,
            field="latency",
        )
    return lat


def _check_times(duration: float, dt: float, source) -> None:
    if not (math.isfinite(duration) and duration > 0):
        raise InputError(f"expected a duration > 0, got {duration}", source=source, field="duration")
    if not (math.isfinite(dt) and 0 < dt <= duration):
        raise InputError(f"expected a step 0 < dt <= duration, got {dt}", source=source, field="dt")


def simulate_many(
    vehicle: Vehicle,
    failures: Sequence[str | TimedFailureCase],
    *,
    latency: float | Sequence[float] = 0.1,
    allocator: str = "pseudoinverse",
    options: dict | None = None,
    duration: float = 5.0,
    dt: float = 0.005,
    commands: Sequence[Step | Doublet] = (),
    disturbances: Sequence[Gust] = (),
    bounds: Bounds = DEFAULT_BOUNDS,
    plant: LinearPlant | None = None,
    gain: np.ndarray | None = None,
    method: str = "rk4",
    keep_histories: bool = True,
    source: str | None = None,
) -> list[SimulationResult]:
    """Simulate a batch of runs at once, one per failure case (module docstring).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its linear model, effectors and their dynamics).
    failures : sequence
        Per run, a :class:`~ftsizing.model.failures_in_time.TimedFailureCase` or its text.
    latency : float or sequence of float
        Fault detection latency, s (one for all runs or one per run; 0 allowed).
    allocator : str
        A name of ``ftsizing.allocation.ALLOCATORS``.
    options : dict, optional
        The allocator's options.
    duration, dt : float
        Length of the runs and the step of the loop, s.
    commands : sequence of Step or Doublet
        Reference commands (:mod:`ftsizing.dynamics.signals`).
    disturbances : sequence of Gust
        Gusts.
    bounds : Bounds
        Bounds of the verdict (defaults: 30° and a recovery within 2, in s).
    plant : LinearPlant, optional
        A plant already built for ``vehicle``.
    gain : ndarray, shape (n, 9), optional
        The control law's gain (default: :func:`~ftsizing.dynamics.control_law.lqr_gain`).
    method : {'rk4', 'solve_ivp'}
        The batched fixed-step RK4, or ``solve_ivp`` on every step as a reference
        (:func:`~ftsizing.dynamics.integrator.run_batch`).
    keep_histories : bool
        Keep the time histories; with False the results' arrays are None and only the
        metrics and verdicts are kept (what a large campaign needs).
    source : str, optional
        The file the inputs come from, named in errors.

    Returns
    -------
    list of SimulationResult

    Raises
    ------
    InputError
        A malformed failure, an onset at or after the end of the run, a latency longer
        than the run, an unknown allocator.

    References
    ----------
    NASA's Generic Urban Air Mobility (GUAM) simulation for the failure types; the sizing paper (Pollet
    et al. 2023), eq 12, for the linear model flown.

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("fixed_wing_ultrastick25e")
    >>> runs = fts.simulate_many(veh, ["", "rho1:runaway@max t=0.5"], latency=0.1)
    >>> [run.verdict.passed for run in runs]
    [True, False]
    """
    _check_times(duration, dt, source)
    alloc = get_allocator(allocator)
    options = dict(options or {})
    alloc.check_options(options)
    cases = [TimedFailureCase.parse(f, source=source) for f in failures]
    for i, case in enumerate(cases):
        for f in case.failures:
            if f.onset >= duration:
                raise InputError(
                    f"{f}: the onset t={f.onset:g}s is not before the end of the run ({duration:g} s)",
                    source=source,
                    field=f"failures[{i}]",
                )
    resolved = [resolve(c, vehicle, source=source) for c in cases]
    lat = _latencies(latency, len(cases), duration, source)
    plant = plant or linear_plant(vehicle)
    K = lqr_gain(plant) if gain is None else np.asarray(gain, dtype=float)
    accumulator = MetricsAccumulator(len(cases), plant.m, len(plant.rows), bounds)
    h = run_batch(
        plant,
        K,
        resolved,
        lat,
        alloc,
        options,
        duration=duration,
        dt=dt,
        commands=commands,
        disturbances=disturbances,
        method=method,
        accumulator=accumulator,
        keep_histories=keep_histories,
    )
    nu_max = np.sqrt(1.0 / np.diag(bryson_weights(plant)[1]))
    onsets = np.array([min((f.onset for f in c.failures), default=0.0) for c in cases])
    times = np.arange(round(duration / dt) + 1) * dt
    metrics = accumulator.metrics(times, onsets, nu_max)
    out = []
    for s, (case, met) in enumerate(zip(cases, metrics)):
        out.append(
            _result(h, s, case, float(lat[s]), alloc.name, met, verdict(met, bounds), vehicle.names, times)
        )
    return out


def _result(h: Histories | None, s, case, latency, name, met, ver, names, times) -> SimulationResult:
    def row(a):
        return None if h is None else getattr(h, a)[s]

    return SimulationResult(
        failures=case,
        latency=latency,
        allocator=name,
        times=times,
        states=row("x"),
        reference=None if h is None else h.x_ref,
        positions=row("delta"),
        commands=row("command"),
        nu_commanded=row("nu_cmd"),
        nu_achieved=row("nu_achieved"),
        saturated=row("saturated"),
        detected=row("detected"),
        metrics=met,
        verdict=ver,
        effectors=tuple(names),
    )


def simulate(vehicle: Vehicle, failures: str | TimedFailureCase = "", **options: Any) -> SimulationResult:
    """Simulate one closed-loop run of ``vehicle`` under failures in time.

    The plant is the linear model about the healthy trim,
    ``ẋ = A x + B (F(δ) − F(δ0))`` (sizing paper eq 10, 33, 40, 82), with the effectors'
    saturation, rate limits, lags and delays; the controller an LQR on the virtual
    control, ``ν = −K (x − x_ref)`` with ``K`` from the continuous Riccati equation of
    the healthy model; the allocator any of ``ftsizing.allocation.ALLOCATORS``, which
    switches from the healthy to the failure-revised model (eq 13-16) ``latency``
    seconds after each onset.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    failures : str or TimedFailureCase
        Failures in time, e.g. ``"rho1:runaway@max t=0.5"`` (:mod:`ftsizing.model.failures_in_time`);
        ``""`` for none.
    **options
        ``latency`` (s, default 0.1), ``allocator`` (default ``pseudoinverse``),
        ``options``, ``duration`` (default 5, in s), ``dt`` (default 0.005, in s), ``commands``,
        ``disturbances``, ``bounds``, ``method``, as in :func:`simulate_many`.

    Returns
    -------
    SimulationResult
        Times, states, effector positions and commands, virtual controls, metrics and verdict.

    Raises
    ------
    InputError
        As :func:`simulate_many`.

    References
    ----------
    NASA's Generic Urban Air Mobility (GUAM) simulation for the failure types and actuator models; the
    sizing paper (Pollet et al. 2023), eq 12, for the linear model flown.

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("fixed_wing_ultrastick25e")
    >>> run = fts.simulate(veh, "rho1:runaway@max t=0.5", latency=0.1, allocator="wls_active_set")
    >>> float(run.times[0]), run.verdict.passed
    (0.0, False)
    """
    return simulate_many(vehicle, [failures], **options)[0]
