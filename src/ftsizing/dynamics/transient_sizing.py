r"""Time-aware sizing: the factor that keeps every failure's transient within its bounds.

The static sizing (sizing paper eq 50-53) gives per effector the factor K_max,i that
keeps the authority after every failure above α ρ_ref. It says nothing of the way
there. :func:`k_dyn` scales the statically sized aircraft further, uniformly,

.. math::

    K_{dyn,i} = c^* K_{max,i}\ (i \in R),\quad K_{dyn,i} = K_{max,i}\ (i \notin R),\qquad
    c^* = \min\{c \in [1, c_{cap}] : \text{every failure's run passes on } B_f\,\mathrm{diag}(K_{dyn}(c))\},

(eq 49's resizing ``B̃f = Bf K``) with R the effectors the static sizing resized
(K_max,i > 1; all of them when none was). Growing every effector alike would grow the
failed ones with the others and leave a lock's disturbance-to-authority ratio as it
was; the static sizing already says which effectors carry the failures. The runs are the closed loop of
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

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ftsizing.dynamics.simulate import simulate_many
from ftsizing.dynamics.studies import ClosedLoopSettings, nominal_gain, timed_failure, with_actuators
from ftsizing.io.errors import InputError
from ftsizing.model.load import load_vehicle
from ftsizing.model.vehicle import Vehicle
from ftsizing.sizing.scale_search import smallest_passing_scale

__all__ = ["GRID", "RTOL", "TransientSizing", "k_dyn", "transient_passed", "transient_sizing"]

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
        ``c* K_max``: the factors with which every transient passes (``c_cap K_max``
        when ``met`` is False).
    scale : float
        c*, the uniform factor on K_max.
    met : bool
        Some c ≤ c_cap passes every run.
    monotone : bool
        The grid's passing scales form an interval up to c_cap.
    failing : tuple of str
        The failures whose run fails at K_dyn (empty when met).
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
    tolerance: float
    grid: tuple[tuple[float, bool], ...]

    def row(self) -> dict:
        """The JSON form (``k_dyn`` fields of ``sizing.json``)."""
        return {
            "K_dyn": self.K_dyn,
            "scale": self.scale,
            "met": self.met,
            "monotone": self.monotone,
            "failing": list(self.failing),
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


def _scaled(K: dict, resize: frozenset, c: float) -> dict:
    return {n: c * k if n in resize else k for n, k in K.items()}


def _failing(vehicle, K, resize, failures, gain, settings, c) -> list[str]:
    sized = with_actuators(vehicle.scaled(_scaled(K, resize, c)), settings)
    runs = simulate_many(
        sized,
        [timed_failure(f, settings.onset) for f in failures],
        gain=gain,
        keep_histories=False,
        **settings.run_options(),
    )
    return [f for f, r in zip(failures, runs) if not transient_passed(r.verdict)]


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
        The effectors c scales (default: those the static sizing resized, K_max > 1; all
        when it resized none).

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
    grown = [n for n, k in K.items() if k > 1.0]
    resize = frozenset(vehicle.names if resize is None and not grown else (resize or grown))
    unknown = sorted(resize - set(vehicle.names))
    if unknown:
        raise InputError(f"unknown effectors {unknown} to resize", field="k_dyn.resize")
    gain = nominal_gain(with_actuators(vehicle, settings))
    memo: dict[float, list[str]] = {}

    def failing(c: float) -> list[str]:
        if c not in memo:
            memo[c] = _failing(vehicle, K, resize, list(failures), gain, settings, c)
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
        K_dyn=_scaled(K, resize, c),
        scale=c,
        met=met,
        monotone=monotone,
        failing=tuple(failing(c)),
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
