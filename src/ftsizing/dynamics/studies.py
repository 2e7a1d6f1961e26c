"""The sizing paper's failure cases in time: static and dynamic verdicts side by side.

Tables 3 and 4 of the sizing paper (the bundled scenarios ``paper_loss_of_effectiveness``
and ``paper_lock_in_place``) answer a static question: with the remaining effectors
resized by at most K = 3, is the XACAI after the failure at least α_min ρ_ref? This
module asks the same aircraft in time. Each row of the assessment is flown in closed
loop (:func:`ftsizing.dynamics.simulate_many`) on the vehicle *as the static verdict has
it* (resized by the row's ``K_authority``, failed effectors at their size), the
failure starting from trim at ``onset`` and detected ``latency`` later, and judged by
the dynamic verdict (:class:`~ftsizing.dynamics.metrics.Bounds`). Where the two
verdicts differ, :func:`why_they_differ` says why in one sentence computed from the
run's metrics.

The closed loop's settings are :class:`ClosedLoopSettings` (defaults stated there). Two
choices matter and are stated:

- the same actuators on every effector of both vehicles (:data:`SERVO`, :data:`MOTOR`:
  the Ultra Stick 25e's servos and motor, with a stated servo rate limit), so that the
  two columns of the tables differ by their effectors only;
- the control law is that of the aircraft as built: the LQR gain of the unresized
  vehicle (:func:`nominal_gain`). A resized effector enlarges what the allocator can
  reach, not the moments the controller demands. With the gain of the resized plant,
  Bryson's ν_max grows with K and the gain with it, and the loop, whose LQR does not
  see the actuators' lag and delay, goes unstable at K = 3 on the Ultra Stick.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ftsizing.controllability.assessment import run_assessment
from ftsizing.dynamics.control_law import lqr_gain
from ftsizing.dynamics.metrics import Bounds
from ftsizing.dynamics.plant import linear_plant
from ftsizing.dynamics.simulate import SimulationResult, simulate_many
from ftsizing.model.effector_dynamics import EffectorDynamicsSpec
from ftsizing.model.load import load_vehicle
from ftsizing.model.scenario import load_scenario
from ftsizing.model.vehicle import Vehicle

__all__ = [
    "MOTOR",
    "SERVO",
    "ClosedLoopSettings",
    "TimeVerdict",
    "first_exceedance",
    "nominal_gain",
    "tables_in_time",
    "timed_failure",
    "verdict_line",
    "verdict_table",
    "why_they_differ",
    "with_actuators",
]

#: The surfaces' actuator of the studies: the Ultra Stick 25e's servos (a 0.030 s lag, a
#: 20 ms delay, NASA's UltraStick25e simulation) with a 500 °/s rate limit (a hobby
#: servo's 0.12 s per 60°; the simulation gives none).
SERVO = EffectorDynamicsSpec(rate_limit_per_s=500.0, time_constant_s=0.030, delay_s=0.020)
#: The rotors' actuator of the studies: the Ultra Stick 25e's motor (0.135 s lag, 15 ms delay).
MOTOR = EffectorDynamicsSpec(time_constant_s=0.135, delay_s=0.015)


@dataclass(frozen=True)
class ClosedLoopSettings:
    """How a study flies its failures (SI; defaults stated).

    Attributes
    ----------
    onset : float
        Onset of every failure of a case, s (1.0: a second of trimmed flight first).
    latency : float
        Fault detection latency, s (0.1).
    duration : float
        Length of a run, s (10: long enough to see a new trim).
    dt : float
        Step of the loop, s (0.005).
    allocator : str
        The allocator in the loop (``pseudoinverse``).
    surface, rotor : EffectorDynamicsSpec or None
        The actuators given to every surface and rotor (:data:`SERVO`, :data:`MOTOR`);
        None keeps the model file's.
    bounds : Bounds
        The dynamic verdict's bounds (30°, a recovery within 2, in s, a new trim at 1 %).
    """

    onset: float = 1.0
    latency: float = 0.1
    duration: float = 10.0
    dt: float = 0.005
    allocator: str = "pseudoinverse"
    surface: EffectorDynamicsSpec | None = SERVO
    rotor: EffectorDynamicsSpec | None = MOTOR
    bounds: Bounds = field(default_factory=Bounds)

    def run_options(self) -> dict:
        """The keyword arguments of :func:`~ftsizing.dynamics.simulate_many` these settings give."""
        return {
            "latency": self.latency,
            "allocator": self.allocator,
            "duration": self.duration,
            "dt": self.dt,
            "bounds": self.bounds,
        }


def with_actuators(vehicle: Vehicle, settings: ClosedLoopSettings) -> Vehicle:
    """``vehicle`` with the settings' actuators on every surface and rotor.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    settings : ClosedLoopSettings
        Its ``surface`` and ``rotor`` actuators (None: the file's are kept).

    Returns
    -------
    Vehicle
    """
    effectors = []
    for e in vehicle.effectors:
        spec = settings.surface if e.kind == "surface" else settings.rotor
        dyn = e.dynamics if spec is None else spec.to_dynamics(e.unit, e.kind)
        effectors.append(dataclasses.replace(e, dynamics=dyn))
    return dataclasses.replace(vehicle, effectors=tuple(effectors))


def nominal_gain(vehicle: Vehicle) -> np.ndarray:
    """The LQR gain of the vehicle as built, the control law of every resized variant.

    Parameters
    ----------
    vehicle : Vehicle
        The unresized vehicle.

    Returns
    -------
    ndarray, shape (n, 9)
        ``K = R⁻¹ B_νᵀ P`` (:func:`~ftsizing.dynamics.control_law.lqr_gain`).
    """
    return lqr_gain(linear_plant(vehicle))


def timed_failure(failure: str, onset: float) -> str:
    """A static failure string with every item starting at ``onset``.

    ``"rho1:lock@-25deg, tau1:loss"`` → ``"rho1:lock@-25deg t=1, tau1:loss t=1"``: a lock
    is then reached at the rate limit, a loss is complete at the onset.

    Parameters
    ----------
    failure : str
        A static failure case (``none`` for none).
    onset : float
        The onset, s.

    Returns
    -------
    str
    """
    items = [s.strip() for s in failure.split(",") if s.strip() and s.strip() != "none"]
    return ", ".join(f"{s} t={onset:g}" for s in items)


def first_exceedance(run: SimulationResult, bound: float) -> tuple[float, str] | None:
    """When and on which angle the attitude deviation first exceeds ``bound``.

    Parameters
    ----------
    run : SimulationResult
        A run with its time histories.
    bound : float
        The envelope, rad.

    Returns
    -------
    (float, str) or None
        The time (s) and ``"roll"`` or ``"pitch"``; None if it never does.
    """
    e = np.abs(run.states[:, 6:8] - run.reference[:, 6:8])
    over = np.argwhere(e > bound)
    if over.size == 0:
        return None
    k, axis = over[0]
    return float(run.times[k]), ("roll", "pitch")[axis]


@dataclass(frozen=True)
class TimeVerdict:
    """One failure case, static and in time.

    Attributes
    ----------
    table, label, vehicle, failure : str
        The paper's table, its row label, the vehicle and the concrete failure.
    static : bool
        The static verdict (controllable with K ≤ k_cap and XACAI ≥ α_min ρ_ref).
    index, required : float
        The index at the verdict's K and α_min ρ_ref.
    run : SimulationResult
        The closed-loop run.
    reason : str
        Why the two verdicts differ ("" where they agree).
    """

    table: str
    label: str
    vehicle: str
    failure: str
    static: bool
    index: float
    required: float
    run: SimulationResult
    reason: str

    @property
    def dynamic(self) -> bool:
        """The dynamic verdict."""
        return self.run.verdict.passed


def _deg(x: float) -> str:
    return f"{math.degrees(x):.1f}°"


def _envelope_clause(run: SimulationResult, settings: ClosedLoopSettings) -> str:
    b = settings.bounds
    hit = first_exceedance(run, b.max_attitude)
    detect = settings.onset + settings.latency
    when = "before" if hit[0] < detect else "after"
    return (
        f"the transient {hit[1]} exceeds {_deg(b.max_attitude)} at t = {hit[0]:.2f} s, {when} the "
        f"detection at {detect:.2f} s (peak {_deg(run.metrics.peak_attitude)})"
    )


def _recovery_clause(run: SimulationResult, settings: ClosedLoopSettings) -> str:
    rec = run.metrics.recovery_time
    bound = settings.bounds.max_recovery_s
    if math.isinf(rec):
        return f"it is not back within the recovery bands by the end of the run ({settings.duration:g} s)"
    return f"it takes {rec:.2f} s to be back within the recovery bands (bound {bound:g} s)"


def _trim_clause(run: SimulationResult, settings: ClosedLoopSettings) -> str:
    m = run.metrics
    tol = settings.bounds.effort_tolerance
    failed = {f.effector for f in run.failures.failures}  # at their limit by the failure itself
    busy = [
        n for n, t in zip(run.effectors, m.saturated_time) if t > 0.5 * settings.duration and n not in failed
    ]
    sat = f", {', '.join(busy)} saturated over most of the run" if busy else ""
    if math.isinf(m.trim_time):
        return f"no new trim is reached (the rates or accelerations never settle{sat})"
    return (
        f"the new trim is off the reference: the effort deficit ends at {m.effort_deficit:.1%} "
        f"(tolerance {tol:.0%}{sat})"
    )


def why_they_differ(static: bool, index: float, required: float, run: SimulationResult, settings) -> str:
    """One sentence, from the run's metrics, on why the static and dynamic verdicts differ.

    Parameters
    ----------
    static : bool
        The static verdict.
    index, required : float
        The static index at the verdict's K and the requirement α_min ρ_ref.
    run : SimulationResult
        The closed-loop run (with its histories).
    settings : ClosedLoopSettings
        The study's settings (bounds, onset, latency).

    Returns
    -------
    str
        ``""`` when the verdicts agree.
    """
    v = run.verdict
    if static == v.passed:
        return ""
    if not static:
        m = run.metrics
        head = (
            f"The transient stays within {_deg(settings.bounds.max_attitude)} (peak {_deg(m.peak_attitude)}) "
            f"and recovers in {m.recovery_time:.2f} s"
        )
        if index < 0:
            return (
                f"{head}; the trim is just outside the attainable set (index {index:.3f}) and the effectors "
                f"end {m.effort_deficit:.1%} short of its effort, within the verdict's tolerance of "
                f"{settings.bounds.effort_tolerance:.0%}."
            )
        return (
            f"{head} and trims, but the authority left ({index:.3f}) is below the static requirement "
            f"α_min ρ_ref = {required:.3f}: a margin for manoeuvre the closed loop at trim does not use."
        )
    clauses = []
    if not v.within_envelope:
        clauses.append(_envelope_clause(run, settings))
    if not v.recovered:
        clauses.append(_recovery_clause(run, settings))
    if not v.trimmed:
        clauses.append(_trim_clause(run, settings))
    text = "; ".join(clauses)
    return f"Statically controllable, but {text}."


def _row_vehicle(name: str, K: dict, settings: ClosedLoopSettings, cache: dict) -> tuple[Vehicle, np.ndarray]:
    if name not in cache:
        base = load_vehicle(name)
        cache[name] = (base, nominal_gain(with_actuators(base, settings)))
    base, gain = cache[name]
    return with_actuators(base.scaled(K), settings), gain


def tables_in_time(
    scenarios=("paper_loss_of_effectiveness", "paper_lock_in_place"),
    settings: ClosedLoopSettings | None = None,
    *,
    limit: int | None = None,
) -> list[TimeVerdict]:
    """Every failure case of the sizing paper's Tables 3 and 4, static and in time.

    Parameters
    ----------
    scenarios : sequence of str
        Assessment scenarios (bundled names or paths); the defaults are Tables 3 and 4.
    settings : ClosedLoopSettings, optional
        How the failures are flown (defaults of :class:`ClosedLoopSettings`).
    limit : int, optional
        Fly only the first ``limit`` rows of each scenario (a quick subset).

    Returns
    -------
    list of TimeVerdict
        In the scenarios' row order.
    """
    settings = settings or ClosedLoopSettings()
    tables = {"paper_loss_of_effectiveness": "Table 3", "paper_lock_in_place": "Table 4"}
    cache: dict = {}
    out = []
    for scenario in scenarios:
        study = load_scenario(scenario)
        rows = list(run_assessment(study))[:limit]
        for row in rows:
            vehicle, gain = _row_vehicle(row["vehicle"], row["K_authority"], settings, cache)
            case = timed_failure(row["failure"], settings.onset)
            run = simulate_many(vehicle, [case], gain=gain, **settings.run_options())[0]
            index = float(row["max_xacai"])
            required = float(row["required"])
            reason = why_they_differ(bool(row["controllable"]), index, required, run, settings)
            out.append(
                TimeVerdict(
                    table=tables.get(study.name, study.name),
                    label=row["label"] or row["failure"],
                    vehicle=row["vehicle"],
                    failure=row["failure"],
                    static=bool(row["controllable"]),
                    index=index,
                    required=required,
                    run=run,
                    reason=reason,
                )
            )
    return out


def _yes(b: bool) -> str:
    return "yes" if b else "no"


def _rec(t: float) -> str:
    return "∞" if math.isinf(t) else f"{t:.2f}"


VERDICT_HEADER = (
    "| table | case | vehicle | failure | static | in time | peak attitude | recovery, s "
    "| effort deficit | why they differ |\n"
    "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
)


def verdict_line(r: TimeVerdict) -> str:
    """One row of :func:`verdict_table`.

    Parameters
    ----------
    r : TimeVerdict
        The row.

    Returns
    -------
    str
    """
    m = r.run.metrics
    return (
        f"| {r.table} | {r.label} | {r.vehicle} | `{r.failure}` | {_yes(r.static)} | {_yes(r.dynamic)} | "
        f"{_deg(m.peak_attitude)} | {_rec(m.recovery_time)} | {m.effort_deficit:.1%} | {r.reason} |"
    )


def verdict_table(rows: list[TimeVerdict]) -> str:
    """The Markdown table of :func:`tables_in_time`'s rows (docs/dynamics_studies.md).

    Parameters
    ----------
    rows : list of TimeVerdict
        The rows.

    Returns
    -------
    str
    """
    return "\n".join([VERDICT_HEADER, *(verdict_line(r) for r in rows)])
