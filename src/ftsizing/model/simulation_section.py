"""The ``simulation:`` section of a scenario: failures in time in closed loop.

``ftsizing simulate SCENARIO`` reads it (:mod:`ftsizing.dynamics.scenario_runs` runs
it)::

    simulation:
      vehicle: hybrid_fw_vtol            # default: the scenario's first vehicle
      duration_s: 10                     # default 5
      step_s: 0.005                      # the flight computer's step (the default)
      latency_s: 0.1                     # fault detection latency (one, or one per run)
      allocator: wls_active_set          # any of ftsizing.allocation.ALLOCATORS
      failures:                          # one run each (docs/dynamics.md, failures in time)
        - rho1:lock@+25deg t=1.0
        - {effector: rho1, type: runaway, to: max, onset_s: 1.0}
      commands: [{type: doublet, state: phi, amplitude_deg: 5, start_s: 0.5, duration_s: 2}]
      disturbances: [{axis: w, amplitude_m_s: 2, start_s: 3, duration_s: 0.5}]
      effector_dynamics: {rho1: {rate_limit_per_s: 120, time_constant_s: 0.03}}
      bounds: {max_attitude_deg: 30, max_recovery_s: 2}
      campaign: {count: 200, seed: 1}

Everything that can be checked without the vehicle is checked when the file loads
(every failure parsed, every onset before the end of the run, every latency within
it, the campaign's onset range within it); :func:`check_simulation` then checks the
names against the vehicle. The defaults of the verdict's bounds are those of
:class:`ftsizing.dynamics.Bounds`: |φ|, |θ| within 30° of the reference, recovery
within 2 (in s), bands of 5° and 10°/s, a new trim with rates within 1°/s and
accelerations within 0.1 m/s², an effort deficit within 1 % of the range.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from pydantic import Field, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import FieldError, StrictModel
from ftsizing.model.effector_dynamics import EffectorDynamicsSpec
from ftsizing.model.failures_in_time import FAILURE_TYPES, TimedFailureCase

__all__ = ["CampaignSpec", "SignalSpec", "SimulationSpec", "check_simulation", "timed_cases"]

#: States a command may move: the attitude (rad) and the body rates (rad/s), the velocities (m/s).
COMMAND_STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")
_ANGLES = ("phi", "theta", "psi", "p", "q", "r")


class SignalSpec(StrictModel):
    """A command on a state's reference: a step or a doublet (:mod:`ftsizing.dynamics.signals`)."""

    type: Literal["step", "doublet"] = Field(description="step, or doublet (+A then −A)")
    state: Literal[COMMAND_STATES] = Field(
        description="the state whose reference moves: u v w p q r phi theta psi"
    )
    amplitude: float | None = Field(None, description="in SI (m/s, rad/s, rad); or amplitude_deg")
    amplitude_deg: float | None = Field(None, description="deg for phi theta psi, deg/s for p q r")
    start_s: float = Field(0.0, ge=0, description="start, s")
    duration_s: float = Field(1.0, gt=0, description="a doublet's whole length, s")

    @model_validator(mode="after")
    def _one_amplitude(self):
        if (self.amplitude is None) == (self.amplitude_deg is None):
            raise FieldError("amplitude", "give amplitude (SI) or amplitude_deg, one of them")
        if self.amplitude_deg is not None and self.state not in _ANGLES:
            raise FieldError("amplitude_deg", f"{self.state} is a velocity: give amplitude in m/s")
        return self

    @property
    def amplitude_si(self) -> float:
        """The amplitude in SI (rad, rad/s or m/s)."""
        return self.amplitude if self.amplitude is not None else math.radians(self.amplitude_deg)


class GustSpec(StrictModel):
    """A "1 − cosine" gust on a body axis (:class:`ftsizing.dynamics.Gust`)."""

    axis: Literal["u", "v", "w"] = Field(description="body axis of the wind velocity")
    amplitude_m_s: float = Field(description="peak wind velocity, m/s")
    start_s: float = Field(0.0, ge=0, description="start, s")
    duration_s: float = Field(1.0, gt=0, description="length, s")


class BoundsSpec(StrictModel):
    """The dynamic verdict's bounds (``ftsizing.dynamics.Bounds``), in the units people use: a run
    passes when it stays within the envelope, is back within the bands in time, and reaches a
    new trim at the reference condition."""

    max_attitude_deg: float = Field(30.0, gt=0, description="envelope on |φ − φ_ref|, |θ − θ_ref|")
    max_recovery_s: float = Field(2.0, ge=0, description="largest recovery time")
    attitude_band_deg: float = Field(5.0, gt=0, description="recovered: attitude within this band")
    rate_band_deg_s: float = Field(10.0, gt=0, description="recovered: rates within this band")
    trim_rate_deg_s: float = Field(1.0, gt=0, description="a new trim: rates within this")
    trim_acceleration_m_s2: float = Field(0.1, gt=0, description="a new trim: |u̇|, |v̇|, |ẇ| within this")
    effort_tolerance: float = Field(
        0.01, gt=0, description="largest final effort deficit, a fraction of the effort range"
    )


class CampaignSpec(StrictModel):
    """A GUAM-style randomised campaign (``ftsizing.dynamics.campaign.random_failures``): per
    scenario an effector, a type, an onset, a remaining effectiveness or range in 30-98 %, half
    of them permanent; the same seed gives the same scenarios."""

    count: int = Field(ge=1, description="number of scenarios N")
    seed: int = Field(0, ge=0, description="seed of the generator: the same seed, the same scenarios")
    onset_s: tuple[float, float] = Field((0.5, 5.0), description="range of the onset times, s")
    types: list[str] = Field(list(FAILURE_TYPES), min_length=1, description="failure types drawn from")
    effectors: list[str] | None = Field(None, description="effectors drawn from (default: all)")
    batch: int = Field(250, ge=1, description="scenarios integrated together (and shared out under MPI)")
    latency_s: float | None = Field(
        None,
        ge=0,
        description="fault detection latency of every scenario, s (default: the section's latency_s, "
        "when that is one number)",
    )

    @model_validator(mode="after")
    def _known(self):
        for i, t in enumerate(self.types):
            if t not in FAILURE_TYPES:
                raise FieldError(
                    f"types[{i}]", f"unknown failure type {t!r}; expected one of {', '.join(FAILURE_TYPES)}"
                )
        lo, hi = self.onset_s
        if not 0 <= lo <= hi:
            raise FieldError("onset_s", f"expected 0 <= lower <= upper, got [{lo:g}, {hi:g}]")
        return self


class SimulationSpec(StrictModel):
    """The ``simulation:`` section of ``ftsizing simulate``: one vehicle in closed loop under
    failures in time (docs/dynamics.md). Each entry of ``failures`` is one run, with its time
    history; a ``campaign`` draws ``count`` more, kept as metrics and verdicts. Onsets must
    come before ``duration_s`` and latencies must not exceed it."""

    vehicle: str | None = Field(None, description="the vehicle simulated (default: the scenario's first)")
    duration_s: float = Field(5.0, gt=0, description="length of every run, s")
    step_s: float = Field(0.005, gt=0, description="step of the flight computer and of the integration, s")
    latency_s: float | list[float] = Field(
        0.1, description="fault detection latency, s (0 allowed): one for every run, or one per failure run"
    )
    allocator: str = Field("pseudoinverse", description="a name of ftsizing.allocation.ALLOCATORS")
    allocator_options: dict[str, Any] = Field({}, description="the allocator's options")
    failures: list[str | dict | list[str | dict]] = Field(
        [],
        description="one run each: failures in time as text (`rho1:lock@+25deg t=1s`), a mapping "
        "(`{effector, type, to, onset_s}`) or a list of them; `none` is a healthy run",
    )
    commands: list[SignalSpec] = Field([], description="steps and doublets on the reference")
    disturbances: list[GustSpec] = Field([], description="gusts")
    effector_dynamics: dict[str, EffectorDynamicsSpec] = Field(
        {}, description="per effector, dynamics that replace the model file's (rate limit, lag, delay)"
    )
    bounds: BoundsSpec = Field(BoundsSpec(), description="bounds of the dynamic verdict")
    campaign: CampaignSpec | None = Field(
        None, description="a randomised campaign, run after the failure runs"
    )

    @model_validator(mode="after")
    def _times(self):
        if self.step_s > self.duration_s:
            raise FieldError(
                "step_s", f"expected step_s <= duration_s ({self.duration_s:g} s), got {self.step_s:g}"
            )
        if not self.failures and self.campaign is None:
            raise FieldError("failures", "give failures (one run each), a campaign, or both")
        cases = timed_cases(self)
        for i, case in enumerate(cases):
            for f in case.failures:
                if f.onset >= self.duration_s:
                    raise FieldError(
                        f"failures[{i}]",
                        f"{f}: the onset t={f.onset:g}s is not before the end of the run "
                        f"(duration_s = {self.duration_s:g})",
                    )
        self._check_latency(len(cases))
        if self.campaign is not None and self.campaign.onset_s[1] >= self.duration_s:
            raise FieldError(
                "campaign.onset_s",
                f"the latest onset {self.campaign.onset_s[1]:g} s is not before the end of the run "
                f"(duration_s = {self.duration_s:g})",
            )
        self._check_campaign_latency()
        return self

    def _check_campaign_latency(self) -> None:
        c = self.campaign
        if c is None:
            return
        if c.latency_s is None and isinstance(self.latency_s, list):
            raise FieldError(
                "campaign.latency_s", "give the campaign its latency_s: the section's is one per run"
            )
        if c.latency_s is not None and c.latency_s > self.duration_s:
            raise FieldError(
                "campaign.latency_s",
                f"the detection latency {c.latency_s:g} s is longer than the run "
                f"(duration_s = {self.duration_s:g})",
            )

    def _check_latency(self, runs: int) -> None:
        values = self.latency_s if isinstance(self.latency_s, list) else [self.latency_s]
        field = "latency_s"
        if isinstance(self.latency_s, list) and len(values) != runs:
            raise FieldError(field, f"expected one latency per failure run ({runs}), got {len(values)}")
        for i, lat in enumerate(values):
            where = f"{field}[{i}]" if isinstance(self.latency_s, list) else field
            if lat < 0:
                raise FieldError(where, f"expected a detection latency >= 0, got {lat:g}")
            if lat > self.duration_s:
                raise FieldError(
                    where,
                    f"the detection latency {lat:g} s is longer than the run "
                    f"(duration_s = {self.duration_s:g})",
                )

    @property
    def campaign_latency(self) -> float:
        """The detection latency of the campaign's scenarios, s."""
        c = self.campaign
        return c.latency_s if c is not None and c.latency_s is not None else float(self.latency_s)

    @property
    def latencies(self) -> list[float]:
        """The latency of each failure run, s."""
        runs = len(self.failures)
        return list(self.latency_s) if isinstance(self.latency_s, list) else [self.latency_s] * runs


def timed_cases(spec: SimulationSpec, source: str | None = None) -> list[TimedFailureCase]:
    """The failure runs of a section, parsed (``none``: a healthy run).

    Parameters
    ----------
    spec : SimulationSpec
        The section.
    source : str, optional
        The file, named in errors.

    Returns
    -------
    list of TimedFailureCase

    Raises
    ------
    InputError
        A malformed failure, with its field (``failures[1]``, in the section).
    """
    out = []
    for i, item in enumerate(spec.failures):
        try:
            out.append(TimedFailureCase.parse(item, field=f"failures[{i}]"))
        except InputError as exc:
            if source is not None:
                raise exc.located(source, "simulation") from None
            raise FieldError(exc.field or f"failures[{i}]", exc.reason) from None
    return out


def check_simulation(spec: SimulationSpec | None, vehicles: dict, aliases: dict, source: str | None) -> None:
    """Check the section's names against the scenario's vehicles (InputError naming the field).

    Parameters
    ----------
    spec : SimulationSpec or None
        The section (nothing to check when None).
    vehicles : dict
        The scenario's vehicles by model name.
    aliases : dict
        How the file wrote each vehicle -> its model name.
    source : str, optional
        The scenario file.

    Raises
    ------
    InputError
        An unknown vehicle or effector, or dynamics the effector cannot take.
    """
    if spec is None:
        return
    name = aliases.get(spec.vehicle, spec.vehicle) if spec.vehicle else next(iter(vehicles))
    if name not in vehicles:
        raise InputError(
            f"unknown vehicle {spec.vehicle!r}; the scenario has {', '.join(vehicles)}",
            source=source,
            field="simulation.vehicle",
        )
    vehicle = vehicles[name]
    names = getattr(vehicle, "names", None)
    if names is None:  # a speed-scheduled vehicle: simulated at a condition only
        raise InputError(
            f"{name} is speed-scheduled; the closed loop takes a vehicle at one condition",
            source=source,
            field="simulation.vehicle",
        )
    for i, case in enumerate(timed_cases(spec, source)):
        case.check(names, source=source, field=f"simulation.failures[{i}]")
    for key, dyn in spec.effector_dynamics.items():
        where = f"simulation.effector_dynamics.{key}"
        if key not in names:
            raise InputError(
                f"unknown effector {key!r}; expected one of {', '.join(names)}", source=source, field=where
            )
        e = vehicle.effector(key)
        try:
            dyn.to_dynamics(e.unit, e.kind, field=where)
        except InputError as exc:
            raise exc.located(source) from None
    if spec.campaign is not None:
        for j, key in enumerate(spec.campaign.effectors or []):
            if key not in names:
                raise InputError(
                    f"unknown effector {key!r}; expected one of {', '.join(names)}",
                    source=source,
                    field=f"simulation.campaign.effectors[{j}]",
                )
