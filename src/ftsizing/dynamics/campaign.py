"""Randomised failure scenarios in the manner of NASA GUAM's failure generator.

GUAM's ``Challenge_Problems/Generate_Failures.m`` draws, per scenario, an effector,
a failure type, an onset time and, for a partial failure, the remaining
effectiveness; half the faults are permanent and half temporary. :func:`random_failures`
draws the same from a seeded generator, so that a campaign is reproducible.

:func:`run_campaign` simulates the scenarios in batches of ``batch`` (the batched
integrator of :mod:`ftsizing.dynamics.integrator`, no time histories kept), with a
progress bar, and, given an MPI communicator (``mpi4py``'s ``COMM_WORLD`` under
``mpirun -n N``), shares the batches out over the ranks: batch ``b`` runs on rank
``b mod N``. The batches are the same whatever the number of ranks, so the results
are those of a serial run, bit for bit. :func:`campaign_summary` counts the runs that
passed the dynamic verdict by failure type and by effector.
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.model.failures_in_time import FAILURE_TYPES, TimedFailure, TimedFailureCase

__all__ = ["campaign_summary", "random_failures", "run_campaign"]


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


def _batches(count: int, batch: int) -> list[range]:
    return [range(i, min(i + batch, count)) for i in range(0, count, batch)]


def run_campaign(
    vehicle,
    cases,
    *,
    batch: int = 250,
    progress: bool = False,
    comm=None,
    **options,
) -> list:
    """Simulate every case of a campaign, in batches, over the MPI ranks of ``comm`` if given.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    cases : sequence of TimedFailureCase
        The scenarios (:func:`random_failures`).
    batch : int
        Scenarios integrated together; also the unit of work shared out over the ranks.
    progress : bool
        A tqdm progress bar on stderr (only on a terminal, and on rank 0 only).
    comm : mpi4py communicator, optional
        Batch ``b`` runs on rank ``b mod comm.size``; every rank returns every result.
    **options
        Passed to :func:`ftsizing.dynamics.simulate.simulate_many` (``latency``,
        ``allocator``, ``duration``, ``dt``, ``bounds``, ...; ``keep_histories`` is False).

    Returns
    -------
    list of SimulationResult
        In the order of ``cases``, metrics and verdicts only.
    """
    from tqdm import tqdm

    from ftsizing.dynamics.control_law import lqr_gain
    from ftsizing.dynamics.plant import linear_plant
    from ftsizing.dynamics.simulate import simulate_many

    if batch < 1:
        raise InputError(f"expected a batch of at least 1 scenario, got {batch}", field="campaign.batch")
    rank, size = (0, 1) if comm is None else (comm.rank, comm.size)
    plant = options.pop("plant", None) or linear_plant(vehicle)
    gain = options.pop("gain", None)
    gain = lqr_gain(plant) if gain is None else gain
    cases = list(cases)
    mine = [(b, r) for b, r in enumerate(_batches(len(cases), batch)) if b % size == rank]
    total = sum(len(r) for _, r in mine)
    bar = tqdm(
        total=total,
        desc="campaign",
        unit="run",
        leave=False,
        disable=None if progress and rank == 0 else True,
    )
    done = {}
    with bar:
        for b, r in mine:
            done[b] = simulate_many(
                vehicle, [cases[i] for i in r], plant=plant, gain=gain, keep_histories=False, **options
            )
            bar.update(len(r))
    if comm is not None and size > 1:
        gathered = {}
        for part in comm.allgather(done):
            gathered.update(part)
        done = gathered
    return [res for b in sorted(done) for res in done[b]]


def campaign_summary(results, effectors=None) -> dict:
    """Runs, runs passed and the fraction passed, by failure type and by effector.

    Parameters
    ----------
    results : sequence of SimulationResult
        Single-failure runs (:func:`run_campaign` of :func:`random_failures`).
    effectors : sequence of str, optional
        The order of the effectors (the vehicle's); default: as they come.

    Returns
    -------
    dict
        ``{"count", "passed", "by_type": {type: {"runs", "passed", "fraction"}},
        "by_effector": {...}, "by_type_effector": {type: {effector: {...}}}}``.
    """

    def tally(groups: dict) -> dict:
        return {k: {"runs": len(v), "passed": sum(v), "fraction": sum(v) / len(v)} for k, v in groups.items()}

    by_type: dict = {}
    by_effector: dict = {}
    pairs: dict = {}
    for res in results:
        ok = bool(res.verdict.passed)
        for f in res.failures.failures[:1]:
            by_type.setdefault(f.type, []).append(ok)
            by_effector.setdefault(f.effector, []).append(ok)
            pairs.setdefault(f.type, {}).setdefault(f.effector, []).append(ok)
    types = [t for t in FAILURE_TYPES if t in by_type]
    names = [e for e in (effectors or by_effector) if e in by_effector]
    return {
        "count": len(results),
        "passed": sum(bool(r.verdict.passed) for r in results),
        "by_type": tally({t: by_type[t] for t in types}),
        "by_effector": tally({e: by_effector[e] for e in names}),
        "by_type_effector": {t: tally({e: pairs[t][e] for e in names if e in pairs[t]}) for t in types},
    }
