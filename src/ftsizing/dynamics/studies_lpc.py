"""The allocation paper's next step: its seven allocators in closed loop on NASA's LPC.

The allocation paper (Asper & Woolsey 2025) ranks seven allocators by the share of the
attainable set each reproduces (its coverage), statically, at the 28 table speeds of
NASA's Lift+Cruise (the bundled scenario ``paper_lpc_envelope``: nominal and two
loss-of-effectiveness sets). Its conclusion asks for the same in closed loop. Here,
at every speed of the scenario, for every fault set and allocator, the LPC flies:

- the linear model at that speed (:meth:`~ftsizing.model.scheduled.ScheduledVehicle.at`,
  inputs as increments about trim) with the rigid-body kinematics and gravity of
  straight level flight (:func:`~ftsizing.model.vehicle.rigid_body_state_matrix`:
  GUAM's tables give the control effectiveness only, no stability derivatives);
- the scenario's two fault sets starting at ``onset``, detected ``latency`` later, in
  time (:func:`faults_in_time`): a lost rotor's motor quits and the rotor spins down
  from its trim speed to rest at its rate limit (``runaway@min``: in the increments
  model a column loss alone would leave its trim thrust in place and no transient),
  a lost surface freezes where it is (``hold``).

Each allocator is then ranked by its runs: how many pass the dynamic verdict, then the
median tracking error (RMS attitude error), beside its static rank by the mean exact
coverage of the same speeds and fault sets (``ftsizing.allocation.study``, the
scenario's coverage settings with the exact method only and no effort or timing).
The actuators are :data:`LPC_ACTUATORS` unless the model file gives its own. The
weighted pseudo-inverse uses ``range`` weights in the loop: GUAM's own weights are
given per axis set, and the loop allocates all six axes at once.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ftsizing.allocation.study import evaluate_allocators, load_evaluation
from ftsizing.dynamics.control_law import bryson_weights
from ftsizing.dynamics.plant import linear_plant
from ftsizing.dynamics.simulate import SimulationResult, simulate_many
from ftsizing.dynamics.studies import ClosedLoopSettings, nominal_gain
from ftsizing.model.effector_dynamics import EffectorDynamicsSpec
from ftsizing.model.scenario import load_scenario
from ftsizing.model.vehicle import rigid_body_state_matrix

__all__ = [
    "LPC_ACTUATORS",
    "LPC_SETTINGS",
    "AllocatorRank",
    "allocators_in_closed_loop",
    "faults_in_time",
    "lpc_vehicle",
    "ranking_table",
    "static_coverage",
]

G = 9.80665

#: Actuators of the LPC study where the model file gives none: surfaces 100 °/s with a
#: 0.05 s lag and a 10 ms delay; rotors spin up in 0.10 s and down in 0.15 s (a
#: 1.7 m rotor's electric motor), at most 5000 rpm/s.
LPC_ACTUATORS = {
    "surface": EffectorDynamicsSpec(rate_limit_per_s=100.0, time_constant_s=0.05, delay_s=0.010),
    "rotor": EffectorDynamicsSpec(rate_limit_per_s=5000.0, spin_up_s=0.10, spin_down_s=0.15),
}
#: The study's runs: 6 s, the fault at 1 s detected at 1.1 s.
LPC_SETTINGS = ClosedLoopSettings(
    duration=6.0, surface=LPC_ACTUATORS["surface"], rotor=LPC_ACTUATORS["rotor"]
)


def faults_in_time(case, vehicle, onset: float) -> str:
    """A static loss set in time: lost rotors stop (``runaway@min``), lost surfaces hold.

    Parameters
    ----------
    case : FailureCase
        A loss-of-effectiveness case of the scenario.
    vehicle : ScheduledVehicle
        Its vehicle (the effectors' kinds).
    onset : float
        The onset, s.

    Returns
    -------
    str
    """
    items = []
    for f in case.failures:
        kind = vehicle.kinds[vehicle.index(f.effector)]
        items.append(f"{f.effector}:{'runaway@min' if kind == 'rotor' else 'hold'} t={onset:g}")
    return ", ".join(items)


def lpc_vehicle(scheduled, speed: float, settings: ClosedLoopSettings = LPC_SETTINGS):
    """The LPC's closed-loop model at ``speed`` (module docstring).

    Parameters
    ----------
    scheduled : ScheduledVehicle
        The speed-scheduled model.
    speed : float
        Airspeed, m/s.
    settings : ClosedLoopSettings
        Its actuators fill the effectors the file leaves ideal.

    Returns
    -------
    Vehicle
    """
    v = scheduled.at(speed)
    effectors = []
    for e in v.effectors:
        spec = settings.surface if e.kind == "surface" else settings.rotor
        keep = not e.dynamics.ideal or spec is None
        effectors.append(e if keep else dataclasses.replace(e, dynamics=spec.to_dynamics(e.unit, e.kind)))
    return dataclasses.replace(v, effectors=tuple(effectors), A=rigid_body_state_matrix(speed, G))


@dataclass(frozen=True)
class AllocatorRank:
    """One allocator's closed-loop and static results over the speeds and fault sets.

    Attributes
    ----------
    allocator : str
        Its name.
    runs, passed : int
        Runs flown and runs that passed the dynamic verdict.
    tracking : float
        Median RMS attitude tracking error, rad.
    allocation : float
        Median RMS allocation error, normalised per axis by ν_max.
    peak : float
        Largest peak attitude deviation, rad.
    coverage : float
        Mean exact coverage (static), NaN when not computed.
    rank, static_rank : int
        Closed-loop rank (most passes, then least median tracking error) and static rank
        (largest mean coverage), 1 best.
    """

    allocator: str
    runs: int
    passed: int
    tracking: float
    allocation: float
    peak: float
    coverage: float
    rank: int = 0
    static_rank: int = 0


def _normalised_allocation_error(run: SimulationResult, nu_max: np.ndarray) -> float:
    return float(np.linalg.norm(run.metrics.allocation_error / nu_max))


def _fly(scenario, speeds, allocators, settings, options) -> dict[str, list]:
    """Per allocator, (run, normalised allocation error) at every speed and fault set."""
    cfg = load_evaluation(scenario)
    entries = load_scenario(scenario).entries
    faults = [faults_in_time(e.case, cfg.vehicle, settings.onset) for e in entries]
    per: dict[str, list] = {n: [] for n in (cfg.allocators if allocators is None else allocators)}
    for speed in cfg.speeds if speeds is None else speeds:
        v = lpc_vehicle(cfg.vehicle, float(speed), settings)
        plant = linear_plant(v)
        gain = nominal_gain(v)
        nu_max = np.sqrt(1.0 / np.diag(bryson_weights(plant)[1]))
        for name in per:
            runs = simulate_many(
                v,
                faults,
                plant=plant,
                gain=gain,
                options=options.get(name, {}),
                keep_histories=False,
                **{**settings.run_options(), "allocator": name},
            )
            per[name] += [(r, _normalised_allocation_error(r, nu_max)) for r in runs]
    return per


def static_coverage(scenario: str = "paper_lpc_envelope", speeds=None, allocators=None) -> dict[str, float]:
    """Mean exact coverage per allocator over the scenario's fault sets, axes and ``speeds``.

    Parameters
    ----------
    scenario : str
        An ``evaluate`` scenario (default: the allocation paper's).
    speeds : sequence of float, optional
        A subset of its speeds (default: all of them).
    allocators : sequence of str, optional
        A subset of its allocators.

    Returns
    -------
    dict
        Allocator → mean ``coverage_exact`` (the nominal case left out).
    """
    cfg = load_evaluation(scenario)
    st = cfg.settings.model_copy(
        update={
            "coverage": cfg.settings.coverage.model_copy(update={"methods": ["exact"]}),
            "effort": cfg.settings.effort.model_copy(update={"samples": 0}),
            "timing": cfg.settings.timing.model_copy(update={"solves": 0}),
        }
    )
    cfg = dataclasses.replace(
        cfg,
        settings=st,
        speeds=tuple(cfg.speeds if speeds is None else speeds),
        cases=tuple(c for c in cfg.cases if c[0] != "nominal"),
        allocators=tuple(cfg.allocators if allocators is None else allocators),
    )
    table = evaluate_allocators(cfg, workers=1)
    out: dict[str, list] = {}
    for r in table.rows:
        if r["coverage_exact"] is not None and not math.isnan(r["coverage_exact"]):
            out.setdefault(r["allocator"], []).append(r["coverage_exact"])
    return {n: float(np.mean(v)) for n, v in out.items()}


def _ranks(values: list[float], reverse: bool) -> list[int]:
    order = sorted(range(len(values)), key=lambda i: values[i], reverse=reverse)
    rank = [0] * len(values)
    for place, i in enumerate(order, start=1):
        rank[i] = place
    return rank


def allocators_in_closed_loop(
    scenario: str = "paper_lpc_envelope",
    settings: ClosedLoopSettings = LPC_SETTINGS,
    *,
    speeds=None,
    allocators=None,
    static: bool = True,
) -> list[AllocatorRank]:
    """The scenario's allocators ranked in closed loop beside their static coverage rank.

    Parameters
    ----------
    scenario : str
        An ``evaluate`` scenario on a speed-scheduled vehicle (default: the allocation paper's).
    settings : ClosedLoopSettings
        The closed loop (:data:`LPC_SETTINGS`).
    speeds : sequence of float, optional
        A subset of the scenario's speeds (default: all, the LPC's 28).
    allocators : sequence of str, optional
        A subset of its allocators (default: the scenario's seven).
    static : bool
        Also compute the static coverage rank (:func:`static_coverage`).

    Returns
    -------
    list of AllocatorRank
        In closed-loop rank order.
    """
    cfg = load_evaluation(scenario)
    options = {n: cfg.options.get(n, {}) for n in cfg.allocators}
    if "weighted_pseudoinverse" in options and options["weighted_pseudoinverse"].get("weights") == "vehicle":
        options["weighted_pseudoinverse"] = {"weights": "range"}
    flown = _fly(scenario, speeds, allocators, settings, options)
    cover = static_coverage(scenario, speeds, allocators) if static else {}
    names = list(flown)
    rows = []
    for n in names:
        runs = flown[n]
        rows.append(
            AllocatorRank(
                allocator=n,
                runs=len(runs),
                passed=sum(r.verdict.passed for r, _ in runs),
                tracking=float(np.median([r.metrics.tracking_error for r, _ in runs])),
                allocation=float(np.median([a for _, a in runs])),
                peak=float(max(r.metrics.peak_attitude for r, _ in runs)),
                coverage=cover.get(n, math.nan),
            )
        )
    closed = _ranks([(-r.passed, r.tracking) for r in rows], reverse=False)
    stat = _ranks([r.coverage if not math.isnan(r.coverage) else -1.0 for r in rows], reverse=True)
    rows = [dataclasses.replace(r, rank=a, static_rank=b) for r, a, b in zip(rows, closed, stat)]
    return sorted(rows, key=lambda r: r.rank)


def ranking_table(rows: list[AllocatorRank]) -> str:
    """The Markdown table of :func:`allocators_in_closed_loop`'s rows.

    Parameters
    ----------
    rows : list of AllocatorRank
        The rows.

    Returns
    -------
    str
    """
    lines = [
        "| closed-loop rank | allocator | runs passed | median tracking error | median allocation error "
        "| largest peak attitude | mean exact coverage | static rank |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        cov = "–" if math.isnan(r.coverage) else f"{r.coverage:.3f}"
        lines.append(
            f"| {r.rank} | {r.allocator} | {r.passed}/{r.runs} | {math.degrees(r.tracking):.2f}° | "
            f"{r.allocation:.3f} | {math.degrees(r.peak):.1f}° | {cov} | {r.static_rank} |"
        )
    return "\n".join(lines)
