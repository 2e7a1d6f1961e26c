"""Scenarios (studies): which vehicles, which failures, which requirement.

A scenario is a YAML file in ``scenarios/`` (or any path)::

    name: paper_lock_in_place
    vehicles: [fixed_wing_ultrastick25e, hybrid_fw_vtol]
    reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
    requirement: {k_cap: 3, alpha_min: 0.25}
    failures:
      - rho1:lock@limits                      # both limits, worst one reported
      - {case: "rho1:lock@limits, tau1:loss", vehicles: [hybrid_fw_vtol]}
      - {enumerate: {modes: [loss], orders: [1, 2]}}

``reference`` says how ρ_ref (the nominal XACAI that α scales) is obtained:
from a vehicle, optionally with effectors excluded, or as a given ``value``.
Further sections (``sizing``, ``mdao``, ``doe``, ``evaluation``) belong to the
modules that read them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import StrictModel, find_resource, read_yaml, validate
from ftsizing.model.failures import FailureCase, enumerate_cases
from ftsizing.model.load import load_vehicle
from ftsizing.model.vehicle import Vehicle

__all__ = ["FailureEntry", "Study", "load_scenario"]


class _Reference(StrictModel):
    vehicle: str | None = None
    exclude: list[str] = []
    only: list[str] | None = None
    value: float | None = Field(None, gt=0)

    @model_validator(mode="after")
    def _one(self):
        if (self.vehicle is None) == (self.value is None):
            raise ValueError("give either vehicle (optionally with exclude/only) or value")
        return self


class _Requirement(StrictModel):
    k_cap: float = Field(3.0, ge=1)
    alpha_min: float = Field(0.25, ge=0, le=1)
    degenerate: Literal["min", "skip"] = "min"
    rank_tol: float = Field(1e-8, gt=0)


class _Enumerate(StrictModel):
    modes: list[Literal["loss", "lock"]] = ["loss"]
    orders: list[Annotated[int, Field(ge=1)]] = [1, 2]
    effectors: list[str] | None = None
    kinds: list[Literal["surface", "rotor"]] | None = None


class _Entry(StrictModel):
    case: str | None = None
    enumerate: _Enumerate | None = None
    vehicles: list[str] | None = None
    label: str | None = None

    @model_validator(mode="after")
    def _one(self):
        if (self.case is None) == (self.enumerate is None):
            raise ValueError("give either case or enumerate")
        return self


class _Scenario(StrictModel):
    name: str
    description: str = ""
    vehicle: str | None = None
    vehicles: list[str] | None = None
    reference: _Reference | None = None
    requirement: _Requirement = _Requirement()
    failures: list[str | _Entry] = []
    sizing: dict[str, Any] | None = None
    mdao: dict[str, Any] | None = None
    doe: dict[str, Any] | None = None
    evaluation: dict[str, Any] | None = None
    outputs: dict[str, Any] = {}

    @model_validator(mode="after")
    def _vehicles(self):
        if (self.vehicle is None) == (self.vehicles is None):
            raise ValueError("give either vehicle or vehicles")
        return self


@dataclass(frozen=True)
class FailureEntry:
    """A failure case of a study, bound to one vehicle (may be symbolic: lock@limits)."""

    vehicle: str
    case: FailureCase
    label: str | None = None


@dataclass
class Study:
    """A loaded scenario: vehicles, failure cases, requirement and raw sections."""

    name: str
    description: str
    vehicles: dict[str, Vehicle]
    entries: list[FailureEntry]
    k_cap: float
    alpha_min: float
    degenerate: str
    rank_tol: float
    reference: dict
    source: str | None = None
    sections: dict = field(default_factory=dict)

    @property
    def vehicle(self) -> Vehicle:
        """The first (often the only) vehicle."""
        return next(iter(self.vehicles.values()))

    def reference_vehicle(self) -> Vehicle | None:
        """The vehicle (and effector set) whose nominal XACAI is ρ_ref, or None for a value."""
        ref = self.reference
        if ref.get("vehicle") is None:
            return None
        veh = self.vehicles.get(ref["vehicle"]) or _load(ref["vehicle"], self.source, "reference.vehicle")
        try:
            if ref.get("only"):
                veh = veh.subset(ref["only"])
            if ref.get("exclude"):
                veh = veh.without(ref["exclude"])
        except InputError as exc:
            raise exc.located(self.source, "reference") from None
        return veh

    def entries_for(self, vehicle: str) -> list[FailureEntry]:
        return [e for e in self.entries if e.vehicle == vehicle]


def _load(name: str, source, field: str) -> Vehicle:
    try:
        return load_vehicle(name)
    except InputError as exc:
        if exc.source == name:  # unknown name: say where it was written
            raise InputError(exc.reason, source=source, field=field) from None
        raise


def load_scenario(name_or_path: str | Path) -> Study:
    """Load and validate a scenario; see the module docstring for the format."""
    path = find_resource(name_or_path, "scenarios")
    spec = validate(_Scenario, read_yaml(path), path)
    src = str(path)
    names = [spec.vehicle] if spec.vehicle else list(spec.vehicles)
    vehicles = {}
    for i, n in enumerate(names):
        veh = _load(n, src, "vehicle" if spec.vehicle else f"vehicles[{i}]")
        vehicles[veh.name if veh.name == n else n] = veh
    entries = []
    for i, item in enumerate(spec.failures):
        entry = _Entry(case=item) if isinstance(item, str) else item
        targets = entry.vehicles or list(vehicles)
        for t in targets:
            if t not in vehicles:
                raise InputError(f"vehicle {t!r} is not one of the scenario's {list(vehicles)}",
                                 source=src, field=f"failures[{i}].vehicles")
            veh = vehicles[t]
            try:
                if entry.case is not None:
                    cases = [FailureCase.parse(entry.case).check(veh)]
                else:
                    e = entry.enumerate
                    cases = enumerate_cases(veh, modes=e.modes, orders=e.orders,
                                            effectors=e.effectors, kinds=e.kinds)
            except InputError as exc:
                raise InputError(exc.reason, source=src, field=f"failures[{i}]") from None
            entries.extend(FailureEntry(t, c, entry.label) for c in cases)
    ref = spec.reference.model_dump() if spec.reference else {}
    req = spec.requirement
    study = Study(
        name=spec.name, description=spec.description, vehicles=vehicles, entries=entries,
        k_cap=req.k_cap, alpha_min=req.alpha_min, degenerate=req.degenerate, rank_tol=req.rank_tol,
        reference=ref, source=src,
        sections={k: getattr(spec, k) for k in ("sizing", "mdao", "doe", "evaluation", "outputs")
                  if getattr(spec, k)})
    study.reference_vehicle()  # validate names now, not at run time
    return study
