"""A scenario's ``simulation:`` section, run: the failure runs and the campaign.

:func:`run_simulation` takes a loaded scenario and its section
(:mod:`ftsizing.model.simulation_section`), applies the section's effector dynamics
to the vehicle, builds the commands, gusts and bounds, simulates every failure run
with its time histories (:func:`~ftsizing.dynamics.simulate.simulate_many`) and the
campaign without them (:func:`~ftsizing.dynamics.campaign.run_campaign`), and
returns a :class:`SimulationStudy`: the results, their rows for the JSON and CSV
files (angles in degrees, as the fields' names say) and the runs that did not pass.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ftsizing.dynamics.campaign import campaign_summary, random_failures, run_campaign
from ftsizing.dynamics.control_law import lqr_gain
from ftsizing.dynamics.faults import resolve
from ftsizing.dynamics.metrics import Bounds
from ftsizing.dynamics.plant import linear_plant
from ftsizing.dynamics.signals import Doublet, Gust, Step
from ftsizing.dynamics.simulate import SimulationResult, simulate_many
from ftsizing.io.errors import InputError
from ftsizing.model.simulation_section import SimulationSpec, timed_cases
from ftsizing.model.vehicle import STATES

__all__ = [
    "SimulationStudy",
    "bounds_of",
    "history_rows",
    "metric_row",
    "prepare",
    "run_simulation",
    "signals_of",
    "simulation_vehicle",
]

_DEG = math.degrees(1.0)


def simulation_vehicle(study, spec: SimulationSpec):
    """The section's vehicle, its effectors' dynamics replaced where the section gives them.

    Parameters
    ----------
    study : Scenario
        The loaded scenario.
    spec : SimulationSpec
        Its ``simulation:`` section.

    Returns
    -------
    Vehicle
    """
    name = study.vehicle_name(spec.vehicle) if spec.vehicle else next(iter(study.vehicles))
    vehicle = study.vehicles[name]
    if not spec.effector_dynamics:
        return vehicle
    effectors = []
    for e in vehicle.effectors:
        dyn = spec.effector_dynamics.get(e.name)
        if dyn is not None:
            field = f"simulation.effector_dynamics.{e.name}"
            e = replace(e, dynamics=dyn.to_dynamics(e.unit, e.kind, field=field))
        effectors.append(e)
    return replace(vehicle, effectors=tuple(effectors))


def bounds_of(spec: SimulationSpec) -> Bounds:
    """The verdict's :class:`~ftsizing.dynamics.metrics.Bounds` of the section (SI)."""
    b = spec.bounds
    return Bounds(
        max_attitude=math.radians(b.max_attitude_deg),
        max_recovery_s=b.max_recovery_s,
        attitude_band=math.radians(b.attitude_band_deg),
        rate_band=math.radians(b.rate_band_deg_s),
        trim_rate=math.radians(b.trim_rate_deg_s),
        trim_acceleration=b.trim_acceleration_m_s2,
        effort_tolerance=b.effort_tolerance,
    )


def signals_of(spec: SimulationSpec) -> tuple[list, list]:
    """The section's commands (Step, Doublet) and disturbances (Gust), in SI."""
    commands = [
        Step(c.state, c.amplitude_si, c.start_s)
        if c.type == "step"
        else Doublet(c.state, c.amplitude_si, c.start_s, c.duration_s)
        for c in spec.commands
    ]
    gusts = [Gust(g.axis, g.amplitude_m_s, g.start_s, g.duration_s) for g in spec.disturbances]
    return commands, gusts


@dataclass
class SimulationStudy:
    """The runs of a ``simulation:`` section.

    Attributes
    ----------
    scenario : str
        The scenario's name.
    vehicle : Vehicle
        The vehicle simulated (with the section's effector dynamics).
    spec : SimulationSpec
        The section.
    runs : list of SimulationResult
        The failure runs, with their time histories.
    campaign : list of SimulationResult
        The campaign's runs, metrics and verdicts only (empty without a campaign).
    """

    scenario: str
    vehicle: object
    spec: SimulationSpec
    runs: list
    campaign: list

    def run_rows(self) -> list[dict]:
        """One row per failure run (``runs.csv``, ``simulation.json``'s ``runs``)."""
        return [{"run": i + 1, **metric_row(r, self.vehicle)} for i, r in enumerate(self.runs)]

    def campaign_rows(self) -> list[dict]:
        """One row per campaign scenario (``campaign.csv``)."""
        rows = []
        for i, r in enumerate(self.campaign):
            f = r.failures.failures[0]
            rows.append(
                {
                    "run": i + 1,
                    "type": f.type,
                    "effector": f.effector,
                    "end_s": f.end,
                    "permanent": f.permanent,
                    **metric_row(r, self.vehicle),
                }
            )
        return rows

    def not_met(self) -> list[str]:
        """The runs whose dynamic verdict is not passed, named (``run 2: rho1:lock...``)."""
        named = [f"run {i + 1}: {r.failures}" for i, r in enumerate(self.runs) if not r.verdict.passed]
        failed = sum(not r.verdict.passed for r in self.campaign)
        if failed:
            named.append(f"campaign: {failed} of {len(self.campaign)} scenarios")
        return named

    def to_dict(self) -> dict:
        """The whole study as the JSON document ``simulation.json``."""
        spec = self.spec
        summary = None
        if self.campaign:
            c = spec.campaign
            summary = {
                **campaign_summary(self.campaign, self.vehicle.names),
                "seed": c.seed,
                "onset_s": list(c.onset_s),
                "types": list(c.types),
                "latency_s": spec.campaign_latency,
            }
            summary["fraction"] = summary["passed"] / summary["count"]
        names = self.not_met()
        return {
            "scenario": self.scenario,
            "vehicle": self.vehicle.name,
            "allocator": spec.allocator,
            "duration_s": spec.duration_s,
            "step_s": spec.step_s,
            "bounds": spec.bounds.model_dump(),
            "effectors": list(self.vehicle.names),
            "authority_axes": list(self.vehicle.authority_axes),
            "runs": self.run_rows(),
            "campaign": summary,
            "not_met": {"count": len(names), "runs": names},
        }


def _finite(value: float, scale: float = 1.0) -> float | None:
    return None if not math.isfinite(value) else value * scale


def metric_row(result: SimulationResult, vehicle) -> dict:
    """The metrics and verdict of one run, angles in degrees, an infinite time as None.

    Parameters
    ----------
    result : SimulationResult
        The run.
    vehicle : Vehicle
        Its vehicle (effector names, authority axes).

    Returns
    -------
    dict
    """
    m, v = result.metrics, result.verdict
    onsets = [f.onset for f in result.failures.failures]
    return {
        "failures": str(result.failures),
        "onset_s": min(onsets) if onsets else None,
        "latency_s": result.latency,
        "peak_attitude_deg": m.peak_attitude * _DEG,
        "peak_rate_deg_s": m.peak_rate * _DEG,
        "recovery_time_s": _finite(m.recovery_time),
        "trim_time_s": _finite(m.trim_time),
        "allocation_error_max_SI": m.allocation_error_max,
        "allocation_error_SI": dict(zip(vehicle.authority_axes, map(float, m.allocation_error))),
        "tracking_error_deg": m.tracking_error * _DEG,
        "saturated_time_s": dict(zip(vehicle.names, map(float, m.saturated_time))),
        "effort_deficit": m.effort_deficit,
        "within_envelope": bool(v.within_envelope),
        "recovered": bool(v.recovered),
        "trimmed": bool(v.trimmed),
        "passed": bool(v.passed),
    }


def history_rows(result: SimulationResult) -> list[dict]:
    """The time history of a run, one row per step (``history-<n>.csv``).

    Velocities in m/s, rates in deg/s and attitudes in deg (deviations from trim),
    effector positions and commands in SI (per effector), ``saturated`` and
    ``detected`` as booleans.

    Parameters
    ----------
    result : SimulationResult
        A run simulated with its histories.

    Returns
    -------
    list of dict
    """
    scale = np.array([1, 1, 1, _DEG, _DEG, _DEG, _DEG, _DEG, _DEG])
    x = result.states * scale
    ref = result.reference * scale
    rows = []
    for k, t in enumerate(result.times):
        row = {"t": float(t)}
        row.update({s: float(x[k, i]) for i, s in enumerate(STATES)})
        row.update({f"{s}_ref": float(ref[k, i]) for i, s in enumerate(STATES)})
        row["position"] = dict(zip(result.effectors, map(float, result.positions[k])))
        row["command"] = dict(zip(result.effectors, map(float, result.commands[k])))
        row["saturated"] = dict(zip(result.effectors, map(bool, result.saturated[k])))
        row["detected"] = bool(result.detected[k])
        rows.append(row)
    return rows


def run_simulation(study, *, progress: bool = False, comm=None) -> SimulationStudy:
    """Run a scenario's ``simulation:`` section (module docstring).

    Parameters
    ----------
    study : Scenario
        A loaded scenario with a ``simulation:`` section.
    progress : bool
        A progress bar over the campaign (on a terminal only).
    comm : mpi4py communicator, optional
        Share the campaign out over its ranks (the failure runs run on every rank).

    Returns
    -------
    SimulationStudy

    Raises
    ------
    InputError
        No ``simulation:`` section, or what the closed loop refuses (an unknown
        allocator, an angle given to a rotor), naming the file and field.
    """
    vehicle, common, cases = prepare(study)
    spec = study.simulation
    runs = simulate_many(vehicle, cases, latency=spec.latencies, **common) if cases else []
    campaign = []
    if spec.campaign is not None:
        c = spec.campaign
        drawn = random_failures(
            vehicle,
            c.count,
            seed=c.seed,
            duration=spec.duration_s,
            onset=tuple(c.onset_s),
            types=c.types,
            effectors=c.effectors,
        )
        campaign = run_campaign(
            vehicle,
            drawn,
            batch=c.batch,
            progress=progress,
            comm=comm,
            latency=spec.campaign_latency,
            **common,
        )
    return SimulationStudy(study.name, vehicle, spec, runs, campaign)


def prepare(study) -> tuple:
    """Everything the runs need, checked before any is simulated (InputError naming the field).

    Parameters
    ----------
    study : Scenario
        A loaded scenario.

    Returns
    -------
    vehicle : Vehicle
        The vehicle with the section's effector dynamics.
    options : dict
        The options every run shares (:func:`~ftsizing.dynamics.simulate.simulate_many`).
    cases : list of TimedFailureCase
        The failure runs.

    Raises
    ------
    InputError
        No ``simulation:`` section, an unknown allocator or option, an angle given to a
        rotor, a vehicle the control law cannot stabilise.
    """
    from ftsizing.allocation import get_allocator

    study.require("simulate")
    spec, src = study.simulation, study.source
    vehicle = simulation_vehicle(study, spec)
    try:
        get_allocator(spec.allocator).check_options(dict(spec.allocator_options))
    except InputError as exc:
        where = "allocator" if exc.field == "allocator" else "allocator_options"
        raise InputError(exc.reason, source=src, field=f"simulation.{where}") from None
    cases = timed_cases(spec, src)
    for i, case in enumerate(cases):
        try:
            resolve(case, vehicle)
        except InputError as exc:
            raise InputError(exc.reason, source=src, field=f"simulation.failures[{i}]") from None
    return vehicle, _loop_options(spec, vehicle, src), cases


def _loop_options(spec: SimulationSpec, vehicle, source) -> dict:
    """The options every run shares: allocator, times, signals, bounds, the plant and its gain."""
    commands, gusts = signals_of(spec)
    plant = linear_plant(vehicle)
    try:
        gain = lqr_gain(plant)
    except InputError as exc:
        raise InputError(exc.reason, source=source, field="simulation.vehicle") from None
    return {
        "allocator": spec.allocator,
        "options": dict(spec.allocator_options),
        "duration": spec.duration_s,
        "dt": spec.step_s,
        "commands": commands,
        "disturbances": gusts,
        "bounds": bounds_of(spec),
        "plant": plant,
        "gain": gain,
        "source": source,
    }
