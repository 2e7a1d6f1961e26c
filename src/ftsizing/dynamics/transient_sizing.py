r"""Time-aware sizing: the factor that keeps every failure's transient within its bounds.

The static sizing (sizing paper eq 50-53) gives per effector the factor K_max,i that
keeps the authority after every failure above α ρ_ref. It says nothing of the way
there. :func:`k_dyn` stretches the static sizing along its own direction,

.. math::

    K_i(c) = K_{max,i} + (c - 1)\, d_i,\qquad
    c^* = \min\{c \in [1, c_{cap}] : \text{every failure's run passes on } B_f\,\mathrm{diag}(K(c))\},
    \qquad K_{dyn} = K(c^*),

(eq 49's resizing ``B̃f = Bf K``) with the direction ``d = K_max − 1``: the effectors grow
as the static sizing grew them, ``K_i(c) = 1 + c (K_max,i − 1)``, and those it left
alone stay as built. When it grew none, ``d = 1`` (every effector grows alike, K = c);
``resize=names`` gives ``d_i = K_max,i`` on those effectors and 0 elsewhere (K = c K_max
on them). Growing every effector alike by default would grow the failed surfaces with
the others and leave a lock's disturbance-to-authority ratio where it was; the static
sizing already says which effectors carry the failures. The runs are the closed loop of
:func:`ftsizing.dynamics.simulate_many` with the failures starting from trim, and
"passes" the transient part of the dynamic verdict (:func:`transient_passed`: within the
envelope and recovered in time, :class:`~ftsizing.dynamics.metrics.Bounds`). So
``K_dyn ≥ K_max``: the static requirement still holds, and c* says how much more the
transients ask (c* = 1: nothing more).

The verdict of a run is not known to be monotone in c: a larger surface also gives a
larger disturbance when it is the one that fails. The search therefore first reads a
geometric grid of c (:data:`GRID`), checks that the passing scales form an interval
up to c_cap (``monotone``), and then bisects between the last failing and the first
passing grid scale to a relative tolerance ``rtol`` (:data:`RTOL`) with
:func:`ftsizing.sizing.scale_search.smallest_passing_scale`. The control law is that
of the aircraft as built (:func:`ftsizing.dynamics.studies.nominal_gain`), so only the
effectors change with c.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ftsizing.dynamics.simulate import simulate_many
from ftsizing.dynamics.studies import ClosedLoopSettings, nominal_gain, timed_failure, with_actuators
from ftsizing.io.errors import InputError
from ftsizing.model.load import load_vehicle
from ftsizing.model.vehicle import Vehicle
from ftsizing.sizing.scale_search import smallest_passing_scale

__all__ = [
    "GRID",
    "RTOL",
    "TransientSizing",
    "growth_direction",
    "k_dyn",
    "kdyn_document",
    "kdyn_line",
    "kdyn_rows",
    "kdyn_table",
    "transient_passed",
    "transient_sizing",
]

#: Number of geometric grid scales of the monotonicity check.
GRID = 5
#: Relative tolerance of c* (the bisection stops when the bracket is within it).
RTOL = 1e-3


@dataclass(frozen=True)
class TransientSizing:
    """K_dyn of one requirement case beside its static K_max.

    Attributes
    ----------
    K_max : dict
        The static sizing factors per effector (eq 53).
    K_dyn : dict
        ``K(c*) = K_max + (c* − 1) d``: the factors with which every transient passes
        (``K(c_cap)`` when ``met`` is False).
    scale : float
        c*, how far the static sizing is stretched (1: not at all).
    met : bool
        Some c ≤ c_cap passes every run.
    monotone : bool
        The grid's passing scales form an interval up to c_cap.
    failing : tuple of str
        The failures whose run fails at K_dyn (empty when met).
    driving : tuple of str
        The failures that fail at the largest scale flown below c* (within the
        tolerance of it): those that set K_dyn (empty when c* = 1).
    tolerance : float
        The relative tolerance of c*.
    grid : tuple of (float, bool)
        The grid scales and whether every run passed there.
    """

    K_max: dict
    K_dyn: dict
    scale: float
    met: bool
    monotone: bool
    failing: tuple[str, ...]
    driving: tuple[str, ...]
    tolerance: float
    grid: tuple[tuple[float, bool], ...]

    def row(self) -> dict:
        """The JSON form (``k_dyn`` fields of ``sizing.json``)."""
        return {
            "K_max": self.K_max,
            "K_dyn": self.K_dyn,
            "scale": self.scale,
            "met": self.met,
            "monotone": self.monotone,
            "failing": list(self.failing),
            "driving": list(self.driving),
            "tolerance": self.tolerance,
        }


def transient_passed(verdict) -> bool:
    """The transient is within its bounds: inside the envelope and recovered in time.

    The third part of the dynamic verdict, a new trim at the reference, is the static
    requirement's, which ``K_dyn ≥ K_max`` keeps; a proportional loop with an allocator
    that linearises the even terms about trim may settle a little off it
    (docs/dynamics_studies.md), which no resizing cures.

    Parameters
    ----------
    verdict : DynamicVerdict
        A run's verdict.

    Returns
    -------
    bool
    """
    return verdict.within_envelope and verdict.recovered


def _scaled(K: dict, direction: dict, c: float) -> dict:
    """``K(c) = K_max + (c − 1) d`` of the module docstring."""
    return {n: k + (c - 1.0) * direction[n] for n, k in K.items()}


def growth_direction(K_max: dict, names, resize: Sequence[str] | None = None) -> dict:
    """The direction ``d`` along which K_dyn stretches the static sizing (module docstring).

    Parameters
    ----------
    K_max : dict
        The static factors of every effector.
    names : sequence of str
        The vehicle's effectors.
    resize : sequence of str, optional
        Grow these, ``d_i = K_max,i`` (default: ``d = K_max − 1``, or 1 when that is 0).

    Returns
    -------
    dict

    Raises
    ------
    InputError
        An unknown effector in ``resize``.
    """
    if resize is not None:
        unknown = sorted(set(resize) - set(names))
        if unknown:
            raise InputError(f"unknown effectors {unknown} to resize", field="k_dyn.resize")
        return {n: K_max[n] if n in resize else 0.0 for n in names}
    grown = {n: K_max[n] - 1.0 for n in names}
    if not any(d > 0 for d in grown.values()):
        return dict.fromkeys(names, 1.0)
    return grown


def _failing(vehicle, K, direction, failures, gain, settings, c) -> list[str]:
    sized = with_actuators(vehicle.scaled(_scaled(K, direction, c)), settings)
    runs = simulate_many(
        sized,
        [timed_failure(f, settings.onset) for f in failures],
        gain=gain,
        keep_histories=False,
        **settings.run_options(),
    )
    return [f for f, r in zip(failures, runs) if not transient_passed(r.verdict)]


def _driving(memo: dict, c: float) -> tuple[str, ...]:
    """The failures of the largest scale flown below ``c`` (none flown: c* = 1)."""
    below = [b for b in memo if b < c]
    return tuple(memo[max(below)]) if below else ()


def k_dyn(
    vehicle: Vehicle,
    failures: Sequence[str],
    K_max: dict,
    settings: ClosedLoopSettings | None = None,
    *,
    c_cap: float = 3.0,
    rtol: float = RTOL,
    grid: int = GRID,
    resize: Sequence[str] | None = None,
) -> TransientSizing:
    """The time-aware sizing factors of one requirement case (module docstring).

    Parameters
    ----------
    vehicle : Vehicle
        The unresized vehicle.
    failures : sequence of str
        Static failure strings (the case's sized scenarios); each starts at ``settings.onset``.
    K_max : dict
        The static K_max per effector (None entries are taken as 1).
    settings : ClosedLoopSettings, optional
        The closed loop (defaults stated there).
    c_cap : float
        The largest uniform factor on K_max searched.
    rtol : float
        Relative tolerance of c*.
    grid : int
        Grid scales of the monotonicity check (≥ 2).
    resize : sequence of str, optional
        The effectors c multiplies (``K = c K_max`` on them); default: the static sizing's
        direction (:func:`growth_direction`).

    Returns
    -------
    TransientSizing

    Raises
    ------
    InputError
        ``c_cap < 1``, ``grid < 2`` or no failure.
    """
    if not (c_cap >= 1 and grid >= 2 and rtol > 0):
        raise InputError(
            f"expected c_cap >= 1, grid >= 2, rtol > 0, got {c_cap}, {grid}, {rtol}", field="k_dyn"
        )
    if not failures:
        raise InputError("no failure to size for in time", field="k_dyn")
    settings = settings or ClosedLoopSettings()
    K = {n: float(K_max.get(n) or 1.0) for n in vehicle.names}
    direction = growth_direction(K, vehicle.names, resize)
    gain = nominal_gain(with_actuators(vehicle, settings))
    memo: dict[float, list[str]] = {}

    def failing(c: float) -> list[str]:
        if c not in memo:
            memo[c] = _failing(vehicle, K, direction, list(failures), gain, settings, c)
        return memo[c]

    scales = np.geomspace(1.0, c_cap, grid) if c_cap > 1 else np.ones(1)
    passes = [not failing(float(c)) for c in scales]
    first = next((i for i, p in enumerate(passes) if p), None)
    monotone = first is None or all(passes[first:])
    if first is None:
        c, met = float(c_cap), False
    elif first == 0:
        c, met = 1.0, True
    else:
        c, met = smallest_passing_scale(
            lambda s: -1.0 if failing(s) else 1.0, float(scales[first - 1]), float(scales[first]), rtol=rtol
        )
    return TransientSizing(
        K_max=dict(K),
        K_dyn=_scaled(K, direction, c),
        scale=c,
        met=met,
        monotone=monotone,
        failing=tuple(failing(c)),
        driving=_driving(memo, c),
        tolerance=rtol,
        grid=tuple((float(s), bool(p)) for s, p in zip(scales, passes)),
    )


def transient_sizing(study, settings: ClosedLoopSettings | None = None, **options) -> list[TransientSizing]:
    """K_dyn beside K_max for every requirement case of a sizing study.

    Parameters
    ----------
    study : SizingStudy
        The result of :func:`ftsizing.size` (its vehicle, cases and sized scenarios).
    settings : ClosedLoopSettings, optional
        The closed loop.
    **options
        ``c_cap``, ``rtol``, ``grid`` of :func:`k_dyn`.

    Returns
    -------
    list of TransientSizing
        One per case, in the study's order.
    """
    vehicle = load_vehicle(study.vehicle)
    out = []
    for case in study.cases:
        sized = [str(r.failure) for r in case.results if r.ok]
        out.append(k_dyn(vehicle, sized, case.kmax, settings, **options))
    return out


def _factors(K: dict) -> str:
    grown = {n: k for n, k in K.items() if k > 1.0 + 1e-9}
    return ", ".join(f"{n} {k:.3f}" for n, k in grown.items()) or "none above 1"


def kdyn_line(number: int, alpha: float, ts: TransientSizing) -> str:
    """One row of :func:`kdyn_table`: a requirement case's K_max, c* and K_dyn.

    Parameters
    ----------
    number, alpha : int, float
        The case's number (Table 5's) and α.
    ts : TransientSizing
        Its time-aware sizing.

    Returns
    -------
    str
    """
    scale = f"{ts.scale:.3f}" if ts.met else f"> {ts.scale:g} (not met)"
    failing = ", ".join(f"`{f}`" for f in ts.failing) or "–"
    driving = ", ".join(f"`{f}`" for f in ts.driving) or "–"
    return (
        f"| {number} | {alpha:g} | {_factors(ts.K_max)} | {scale} | {_factors(ts.K_dyn)} | "
        f"{'yes' if ts.monotone else 'no'} | {driving} | {failing} |"
    )


KDYN_HEADER = (
    "| case | α | K_max (static, > 1) | c* | K_dyn (> 1) | monotone on the grid "
    "| set by (fails just below c*) | failing at K_dyn |\n"
    "| --- | --- | --- | --- | --- | --- | --- | --- |"
)


def kdyn_table(study, sizings: list[TransientSizing]) -> str:
    """The Markdown table of K_dyn beside K_max for every case of a sizing study.

    Parameters
    ----------
    study : SizingStudy
        The static sizing (its cases' numbers and α).
    sizings : list of TransientSizing
        :func:`transient_sizing`'s result, in the same order.

    Returns
    -------
    str
    """
    lines = [kdyn_line(c.number, c.alpha, ts) for c, ts in zip(study.cases, sizings)]
    return "\n".join([KDYN_HEADER, *lines])


def kdyn_rows(study, sizings: list[TransientSizing]) -> list[dict]:
    """The rows of ``kdyn.csv``: one per (case, effector).

    Parameters
    ----------
    study : SizingStudy
        The static sizing.
    sizings : list of TransientSizing
        Its cases' time-aware sizing, in order.

    Returns
    -------
    list of dict
    """
    return [
        {
            "case": c.number,
            "alpha": c.alpha,
            "effector": n,
            "kmax": ts.K_max[n],
            "kdyn": ts.K_dyn[n],
            "scale": ts.scale,
            "met": ts.met,
            "monotone": ts.monotone,
        }
        for c, ts in zip(study.cases, sizings)
        for n in ts.K_max
    ]


def kdyn_document(study, sizings: list[TransientSizing], settings: ClosedLoopSettings, c_cap: float) -> dict:
    """The document of ``kdyn.json`` (its schema: ``ftsizing.io.output_schemas.KDYN_JSON``).

    Parameters
    ----------
    study : SizingStudy
        The static sizing.
    sizings : list of TransientSizing
        Its cases' time-aware sizing, in order.
    settings : ClosedLoopSettings
        The closed loop they were flown in.
    c_cap : float
        The largest factor searched.

    Returns
    -------
    dict
    """
    return {
        "scenario": study.scenario,
        "vehicle": study.vehicle,
        "settings": {
            "onset_s": settings.onset,
            "latency_s": settings.latency,
            "duration_s": settings.duration,
            "allocator": settings.allocator,
            "max_attitude_deg": math.degrees(settings.bounds.max_attitude),
            "max_recovery_s": settings.bounds.max_recovery_s,
            "c_cap": c_cap,
        },
        "cases": [
            {"case": c.number, "alpha": c.alpha, "K_max": ts.K_max, **ts.row()}
            for c, ts in zip(study.cases, sizings)
        ],
    }
