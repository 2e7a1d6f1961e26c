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

``conditions:`` (``[{name: hover, speed_m_s: 0}, {name: cruise, speed_m_s: 19}]``)
or ``condition_table:`` (every table speed of a scheduled vehicle) make the
study run every failure case at every flight condition, each vehicle taken
there by :meth:`Scenario.vehicle_at` and ρ_ref by :meth:`Scenario.reference_at`
(see :mod:`ftsizing.model.at_condition` and docs/conditions.md); without them
every command works at the vehicles' own conditions, as before.

``reference`` says how ρ_ref (the nominal index that α scales) is obtained:
from a vehicle, optionally with effectors excluded, or as a given ``value``.
``requirement.index`` is the index of the verdict: ``xacai`` (the paper's, the
default) or ``exact`` (the exact index of eq 33's nonlinear set; ρ_ref is then
the exact index of the reference). Further sections (``sizing``, ``mdao``,
``doe``, ``evaluation``, ``audit``, ``outputs``) are typed in
:mod:`ftsizing.model.sections`.

The file is parsed and validated once, by :func:`load_scenario`, into a
:class:`Scenario`: every section becomes a typed attribute, and what can be
checked against the vehicles (effector names, the vehicle a section sizes, the
effector groups of the loop, the requirement case of the loop) is checked then, so that
no command starts work on a scenario that cannot finish it.
:meth:`Scenario.require` tells a command, before it starts, whether the
scenario has the sections it needs.
"""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import (
    FieldError,
    StrictModel,
    find_resource,
    read_yaml,
    validate,
    yaml_position,
)
from ftsizing.model.at_condition import ConditionTable, table_conditions, vehicle_at
from ftsizing.model.conditions import Condition, ConditionSpec, conditions_from_specs
from ftsizing.model.domains import check_bounds
from ftsizing.model.failures import FailureCase, enumerate_cases, warn_repeated_failures
from ftsizing.model.layout import Layout, build_layout, column, infer_effector_groups
from ftsizing.model.load import load_vehicle
from ftsizing.model.required_sets import RequiredSet, RequiredSetSpec, required_set_of
from ftsizing.model.sections import (
    INDEX_FIELD,
    AuditSpec,
    DoeSpec,
    EvaluationSpec,
    MdaoSpec,
    OutputsSpec,
    SizingSpec,
)
from ftsizing.model.simulation_section import SimulationSpec, check_simulation
from ftsizing.model.upgrade import upgrade_scenario
from ftsizing.model.vehicle import Vehicle

__all__ = ["COMMANDS", "FailureEntry", "Scenario", "load_scenario"]

#: command -> the sections it needs (besides vehicles, failures and requirement).
COMMANDS = {
    "assess": (),
    "size": ("sizing",),
    "run": ("sizing", "mdao"),
    "doe": ("mdao", "doe"),
    "evaluate": ("evaluation",),
    "audit": ("audit",),
    "simulate": ("simulation",),
}
_MISSING = {
    "sizing": "no sizing section: add sizing: {cases: [{alpha: 1.0}, ...]}",
    "mdao": "no mdao: section (effector groups, design, mass_model)",
    "doe": "no doe: section (design_variables with lower/upper, generator)",
    "evaluation": "no evaluation section; expected evaluation: {speeds_m_s, axes, ...}",
    "audit": "no audit: section (scenarios to assess under each index, sizing)",
    "simulation": "no simulation: section (failures in time, duration_s, latency_s, ...)",
}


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
    index: str = Field("xacai", description=INDEX_FIELD)


class _Enumerate(StrictModel):
    """Every failure of the chosen effectors, singly and in combination (``orders``).

    A lock is at both limits (each concrete case assessed, the worse reported). By
    default only surfaces lock; a rotor locks (its thrust stuck at a limit) when it is
    named in ``effectors`` or ``kinds`` holds ``rotor``.
    """

    modes: list[Literal["loss", "lock"]] = Field(
        ["loss"], description="loss (of effectiveness) and/or lock (in place, at both limits)"
    )
    orders: list[Annotated[int, Field(ge=1)]] = Field(
        [1, 2], description="how many effectors fail together: 1 single, 2 double, ..."
    )
    effectors: list[str] | None = Field(None, description="the effectors that fail (default: all)")
    kinds: list[Literal["surface", "rotor"]] | None = Field(
        None, description="only effectors of these kinds (default: all; locks: surfaces)"
    )


class _Entry(StrictModel):
    """A failure entry written as a mapping: one ``case`` or an ``enumerate``, for some vehicles."""

    case: str | None = Field(None, description="a failure string, as a plain entry is written")
    enumerate: _Enumerate | None = None
    vehicles: list[str] | None = Field(None, description="the vehicles it applies to (default: all)")
    label: str | None = Field(None, description="the row label of the verdict grid (Tables 3/4)")

    @model_validator(mode="after")
    def _one(self):
        if (self.case is None) == (self.enumerate is None):
            raise ValueError("give either case or enumerate")
        return self


class ScenarioSpec(StrictModel):
    name: str
    description: str = ""
    vehicle: str | None = Field(None, min_length=1)
    vehicles: list[str] | None = Field(None, min_length=1)
    reference: _Reference | None = None
    requirement: _Requirement = _Requirement()
    failures: list[str | _Entry] = Field(
        [],
        description="the failure cases: each a failure string (`rho1:lock@+25deg, tau2:loss`, "
        "`m1:loss=0.5`, `t1:lock@max`; `none` is the healthy vehicle, with no failure) or a "
        "mapping (Entry: `case:` with a label or vehicles, or `enumerate:`); a case listed "
        "twice is assessed once, with a warning",
    )
    conditions: list[ConditionSpec] = []
    sizing: SizingSpec | None = None
    mdao: MdaoSpec | None = None
    doe: DoeSpec | None = None
    evaluation: EvaluationSpec | None = None
    audit: AuditSpec | None = None
    simulation: SimulationSpec | None = None
    outputs: OutputsSpec = OutputsSpec()
    required_set: RequiredSetSpec | None = Field(
        None,
        description="what each authority axis must still deliver about the trim, in physical units "
        "(the required_set index): one set, or by_condition: one per flight condition",
    )
    conditions: list[ConditionSpec] = []
    condition_table: ConditionTable | list[ConditionTable] | None = Field(
        None,
        description="every table speed of a scheduled vehicle as a condition (one table, or "
        "a list: one per speed range with its own axes); after conditions:",
    )

    @model_validator(mode="after")
    def _vehicles(self):
        if (self.vehicle is None) == (self.vehicles is None):
            raise FieldError("vehicle", "give either vehicle (one model) or vehicles (a list)")
        return self

    @field_validator("name")
    @classmethod
    def _plain_name(cls, value: str) -> str:
        # the name becomes part of run-directory and file names: no path in it
        if not value.strip() or any(c in value for c in "/\\\0:") or value.startswith("."):
            raise ValueError(
                f"expected a plain name (letters, digits, '_', '-'; no '/', '\\', ':' "
                f"or leading '.'), got {value!r}"
            )
        return value


@dataclass(frozen=True)
class FailureEntry:
    """A failure case of a study, bound to one vehicle (may be symbolic: lock@limits)."""

    vehicle: str
    case: FailureCase
    label: str | None = None


@dataclass
class Scenario:
    """A loaded scenario: vehicles, failure cases, requirement and typed sections.

    Attributes
    ----------
    name, description, source : str
        ``source`` is the file's path (errors name it).
    vehicles : dict of str to Vehicle
        By the name the scenario gives them.
    entries : list of FailureEntry
        The failure cases, each bound to a vehicle.
    k_cap, alpha_min, degenerate, rank_tol, index :
        The ``requirement`` section (the verdict of Tables 3 and 4); ``index`` is the
        verdict's index, a registered name (``'xacai'``, the paper's, default, or
        ``'exact'``...; checked against the registry by ``ftsizing.load_scenario``).
    reference : dict
        How ρ_ref is obtained (``vehicle`` with ``exclude``/``only``, or ``value``).
    sizing, mdao, doe, evaluation, audit : section or None
        The typed sections of :mod:`ftsizing.model.sections`, None where absent.
    simulation : SimulationSpec or None
        The ``simulation:`` section (:mod:`ftsizing.model.simulation_section`).
    outputs : OutputsSpec
    conditions : tuple of Condition
        The flight conditions of the study (``conditions:`` then ``condition_table:``);
        empty: the vehicles' own conditions, as before conditions existed.
    condition_fields : dict
        Condition name -> the field that wrote it (``conditions[1]``), for errors.
    aliases : dict of str to str
        How the file wrote each vehicle (a bundled name or a path) -> the model's ``name``:
        sections may name a vehicle either way.

    References
    ----------
    Pollet et al. 2023, the sizing paper, the requirement of eq 51 (``alpha_min``, ``k_cap``) and the
    studies of Tables 3-5.

    Examples
    --------
    >>> import ftsizing as fts
    >>> scenario = fts.load_scenario("paper_lock_in_place")
    >>> isinstance(scenario, fts.Scenario), sorted(scenario.vehicles)
    (True, ['fixed_wing_ultrastick25e', 'hybrid_fw_vtol'])
    """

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
    aliases: dict[str, str] = field(default_factory=dict)
    index: str = "xacai"
    sizing: SizingSpec | None = None
    mdao: MdaoSpec | None = None
    doe: DoeSpec | None = None
    evaluation: EvaluationSpec | None = None
    outputs: OutputsSpec = field(default_factory=OutputsSpec)
    audit: AuditSpec | None = None
    simulation: SimulationSpec | None = None
    conditions: tuple[Condition, ...] = ()
    condition_fields: dict = field(default_factory=dict, repr=False)
    _at: dict = field(default_factory=dict, repr=False)
    required_set_section: RequiredSetSpec | None = None

    def required_set_for(self, vehicle: Vehicle, condition: str | None = None) -> RequiredSet | None:
        """The ``required_set:`` section on ``vehicle`` (at ``condition``), or None without one.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle (at the condition): its authority axes, mass and inertia.
        condition : str, optional
            The flight condition's name (a section with ``by_condition`` needs it).

        Returns
        -------
        RequiredSet or None
            :func:`ftsizing.model.required_sets.required_set_of`.
        """
        return required_set_of(self.required_set_section, vehicle, condition, source=self.source)

    @property
    def vehicle(self) -> Vehicle:
        """The first (often the only) vehicle."""
        return next(iter(self.vehicles.values()))

    @property
    def commands(self) -> list[str]:
        """The ``ftsizing`` commands this scenario has every section (and fit vehicles) for."""
        return [c for c in COMMANDS if self._unmet(c) is None]

    def _unmet(self, command: str) -> tuple[str, str] | None:
        """(field, reason) of the first thing ``command`` needs and the scenario lacks."""
        for s in COMMANDS[command]:
            if getattr(self, s) is None:
                return s, _MISSING[s]
        scheduled = [n for n, v in self.vehicles.items() if not isinstance(v, Vehicle)]
        if command != "evaluate" and scheduled and not self.conditions:
            return "vehicles", (
                f"{scheduled[0]} is speed-scheduled; assessment and sizing take a "
                "vehicle at flight conditions: add conditions: [{name, speed_m_s}] "
                "or condition_table: {}"
            )
        return None

    def require(self, command: str) -> None:
        """Raise InputError, before any work, if ``command`` needs what the scenario lacks.

        Parameters
        ----------
        command : str
            A command name (``assess``, ``size``, ``run``, ...; see ``COMMANDS``).

        Raises
        ------
        InputError
            Naming the missing section and the commands the scenario does support.
        """
        unmet = self._unmet(command)
        if unmet is not None:
            supported = ", ".join(self.commands) or "none"
            raise InputError(
                f"{unmet[1]} (needed by 'ftsizing {command}'); this scenario supports: {supported}",
                source=self.source,
                field=unmet[0],
            )

    def vehicle_name(self, written: str | None) -> str | None:
        """The model name of a vehicle as a section writes it (its name or its path).

        Parameters
        ----------
        written : str or None
            A vehicle as a section of the file names it.

        Returns
        -------
        str or None
            The key of :attr:`vehicles`; None for None.
        """
        return None if written is None else self.aliases.get(written, written)

    def sizing_vehicle(self) -> Vehicle:
        """The vehicle the ``sizing:`` section sizes (its ``vehicle``, else the first).

        Returns
        -------
        Vehicle
        """
        name = self.vehicle_name(self.sizing.vehicle if self.sizing is not None else None)
        return self.vehicle if name is None else self.vehicles[name]

    def mdao_vehicle_name(self) -> str:
        """The vehicle the ``mdao:`` loop sizes: its own, the sizing section's, or the only one.

        Returns
        -------
        str
            The key of :attr:`vehicles`.
        """
        sized = self.sizing.vehicle if self.sizing is not None else None
        return self.vehicle_name(self.mdao.vehicle or sized) or next(iter(self.vehicles))

    @functools.cached_property
    def mdao_layout(self) -> Layout:
        """The effector groups of the ``mdao:`` loop on its vehicle (built once, on load)."""
        vehicle = self.vehicles[self.mdao_vehicle_name()]
        groups = self.mdao.effector_groups or infer_effector_groups(vehicle, self.source)
        return build_layout(vehicle, groups, self.source)

    def reference_vehicle(self) -> Vehicle | None:
        """The vehicle (and effector set) whose nominal XACAI is ρ_ref, or None for a value.

        Returns
        -------
        Vehicle or None
        """
        ref = self.reference
        if ref.get("vehicle") is None:
            return None
        return self._reference_set(
            self.vehicles.get(self.vehicle_name(ref["vehicle"]))
            or _load(ref["vehicle"], self.source, "reference.vehicle")
        )

    def _reference_set(self, veh: Vehicle) -> Vehicle:
        """``veh`` with the reference's ``only`` / ``exclude`` effectors (errors at ``reference``)."""
        ref = self.reference
        try:
            if ref.get("only"):
                veh = veh.subset(ref["only"])
            if ref.get("exclude"):
                veh = veh.without(ref["exclude"])
        except InputError as exc:
            raise exc.located(self.source, "reference") from None
        return veh

    def vehicle_at(self, name: str, condition: Condition) -> Vehicle:
        """Vehicle ``name`` (as the scenario writes it) at ``condition``, authority axes included.

        See :func:`ftsizing.model.at_condition.vehicle_at`: a vehicle with a ``design``
        is rebuilt from it, a scheduled one taken at the condition's speed, a plain one
        rescaled from its own condition. Errors name ``conditions[i]`` of the scenario.

        Parameters
        ----------
        name : str
            A vehicle of the scenario, as the file writes it.
        condition : Condition
            One of the scenario's flight conditions.

        Returns
        -------
        Vehicle
        """
        key = (self.vehicle_name(name), condition)
        veh = self.vehicles.get(key[0])
        cached = self._at.get(key)
        if cached is None or (veh is not None and cached[0] is not veh):  # vehicles replaced
            veh = veh or _load(name, self.source, "reference.vehicle")
            cached = self._at[key] = (
                veh,
                vehicle_at(
                    veh,
                    condition,
                    source=self.source,
                    field=self.condition_fields.get(condition.name, "conditions"),
                ),
            )
        return cached[1]

    def reference_at(self, condition: Condition) -> Vehicle | None:
        """The reference vehicle (and effector set) at ``condition``; None for a ``value``.

        ρ_ref is taken at each condition from the nominal vehicle there: the nominal
        authority of a transition vehicle changes tenfold with speed (surfaces ∝ ρV²),
        so one reference condition would ask too much at low speed and nothing at high.

        Parameters
        ----------
        condition : Condition
            One of the scenario's flight conditions.

        Returns
        -------
        Vehicle or None
        """
        ref = self.reference
        if ref.get("vehicle") is None:
            return None
        return self._reference_set(self.vehicle_at(ref["vehicle"], condition))

    def entries_for(self, vehicle: str) -> list[FailureEntry]:
        """The failure entries bound to one vehicle, in file order.

        Parameters
        ----------
        vehicle : str
            A key of :attr:`vehicles`.

        Returns
        -------
        list of FailureEntry
        """
        return [e for e in self.entries if e.vehicle == vehicle]


def __getattr__(name: str):
    """``Study``, the name :class:`Scenario` had before the typed sections: deprecated, warns."""
    if name == "Study":
        warnings.warn(
            "ftsizing.model.scenario.Study is deprecated: use ftsizing.model.scenario.Scenario "
            "(what load_scenario returns)",
            DeprecationWarning,
            stacklevel=2,
        )
        return Scenario
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _model_path(written: str, source, field: str) -> Path:
    """The model file a scenario names: a bundled name, or a path relative to the scenario's folder.

    An unknown name or a missing file is the scenario's error (at ``field``); what is
    wrong inside the model file is reported by :func:`load_vehicle` against that file.
    """
    path = Path(written)
    if source is not None and not path.is_absolute() and (path.suffix or "/" in written):
        written = str(Path(source).parent / path)
    try:
        return find_resource(written, "models")
    except InputError as exc:
        raise InputError(exc.reason, source=source, field=field) from None


def _load(written: str, source, field: str) -> Vehicle:
    return load_vehicle(_model_path(written, source, field))


def _add_once(entries: list, first: dict, repeats: list, entry: FailureEntry, where: str) -> None:
    """Append ``entry`` unless the same failures of the same vehicle are there already.

    A repeat (in any order of its effectors) is noted in ``repeats`` as (case, where,
    where first) and assessed once.
    """
    key = (entry.vehicle, frozenset(entry.case.failures))
    if key in first:
        repeats.append((str(entry.case), where, first[key]))
        return
    first[key] = where
    entries.append(entry)


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Load and validate a scenario; see the module docstring for the format.

    Parameters
    ----------
    name_or_path : str or Path
        A bundled scenario's name (``ftsizing scenarios`` lists them) or a YAML file.

    Returns
    -------
    Scenario
        Vehicles loaded, failure entries bound to them, every section typed and checked.

    Raises
    ------
    InputError
        Naming the file, the field and what was expected.
    """
    path = find_resource(name_or_path, "scenarios")
    data = upgrade_scenario(read_yaml(path), path)
    _not_a_model(data, path)
    spec = validate(ScenarioSpec, data, path)
    src = str(path)
    written = [spec.vehicle] if spec.vehicle else list(spec.vehicles)
    vehicles, aliases = {}, {}
    for i, n in enumerate(written):
        where = "vehicle" if spec.vehicle else f"vehicles[{i}]"
        veh = _load(n, src, where)
        if veh.name in vehicles:
            raise InputError(
                f"two vehicles are named {veh.name!r}; give each model its own name", source=src, field=where
            )
        vehicles[veh.name] = veh
        aliases[n] = veh.name
    entries, first, repeats = [], {}, []
    for i, item in enumerate(spec.failures):
        entry = _Entry(case=item) if isinstance(item, str) else item
        targets = [aliases.get(t, t) for t in entry.vehicles] if entry.vehicles else list(vehicles)
        for t in targets:
            if t not in vehicles:
                raise _unknown_vehicle(t, vehicles, src, f"failures[{i}].vehicles")
            veh = vehicles[t]
            try:
                if entry.case is not None:
                    cases = [FailureCase.parse(entry.case).check(veh)]
                else:
                    e = entry.enumerate
                    cases = enumerate_cases(
                        veh, modes=e.modes, orders=e.orders, effectors=e.effectors, kinds=e.kinds
                    )
            except InputError as exc:
                where = yaml_position(src, f"failures[{i}]")
                raise InputError(
                    exc.reason + (f" ({where})" if where else ""), source=src, field=f"failures[{i}]"
                ) from None
            if not cases:
                raise InputError(
                    f"the enumeration gives no failure case of {t} (orders larger than "
                    f"its {veh.m} effectors, or no effector of the kinds asked)",
                    source=src,
                    field=f"failures[{i}].enumerate",
                )
            for c in cases:
                _add_once(entries, first, repeats, FailureEntry(t, c, entry.label), f"failures[{i}]")
    if repeats:
        warn_repeated_failures(src, repeats)
    ref = spec.reference.model_dump() if spec.reference else {}
    req = spec.requirement
    scenario = Scenario(
        name=spec.name,
        description=spec.description,
        vehicles=vehicles,
        entries=entries,
        k_cap=req.k_cap,
        alpha_min=req.alpha_min,
        degenerate=req.degenerate,
        rank_tol=req.rank_tol,
        reference=ref,
        source=src,
        aliases=aliases,
        index=req.index,
        sizing=spec.sizing,
        mdao=spec.mdao,
        doe=spec.doe,
        evaluation=spec.evaluation,
        outputs=spec.outputs,
        audit=spec.audit,
        simulation=spec.simulation,
        conditions=conditions_from_specs(spec.conditions, source=src),
        required_set_section=spec.required_set,
    )
    _add_conditions(scenario, spec)
    _check_required_set(scenario)
    if not scenario.conditions:
        scenario.reference_vehicle()  # validate names now, not at run time
    _check_sizing(scenario)
    _check_mdao(scenario)
    _check_doe_bounds(scenario)
    check_simulation(scenario.simulation, vehicles, aliases, src)
    return scenario


def _check_required_set(scenario: Scenario) -> None:
    """Build the required set on every vehicle (at every condition) now: bad axes fail on load."""
    if scenario.required_set_section is None:
        return
    names = [c.name for c in scenario.conditions] or [None]
    for name in scenario.vehicles:
        for c in names:
            veh = scenario.vehicles[name] if c is None else scenario.vehicle_at(name, _condition(scenario, c))
            scenario.required_set_for(veh, c)


def _condition(scenario: Scenario, name: str) -> Condition:
    return next(c for c in scenario.conditions if c.name == name)


def _add_conditions(scenario: Scenario, spec: ScenarioSpec) -> None:
    """``condition_table:`` after ``conditions:``; each vehicle checked at each condition now."""
    src = scenario.source
    explicit = scenario.conditions
    fields = {c.name: f"conditions[{i}]" for i, c in enumerate(explicit)}
    tables = spec.condition_table or []
    tables = tables if isinstance(tables, list) else [tables]
    table = ()
    for i, t in enumerate(tables):
        where = f"condition_table[{i}]" if isinstance(spec.condition_table, list) else "condition_table"
        more = table_conditions(t, scenario.vehicles, source=src, field=where)
        fields.update({c.name: where for c in more if c.name not in fields})
        table += more
    conditions = explicit + table
    names = [c.name for c in conditions]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(
            f"two conditions are named {dup[0]!r} (conditions: and condition_table:)",
            source=src,
            field="conditions",
        )
    scenario.conditions = conditions
    scenario.condition_fields = fields
    for c in conditions:
        for name in scenario.vehicles:
            scenario.vehicle_at(name, c)
        scenario.reference_at(c)


def _check_doe_bounds(scenario: Scenario) -> None:
    """Every design variable's bounds (``doe:``, and ``optimisation:`` when the scenario has
    one) inside its physical domain (a length > 0, ...); a bound left out is not checked."""
    for section in ("doe", "optimisation"):
        variables = getattr(getattr(scenario, section, None), "design_variables", None) or []
        for i, v in enumerate(variables):
            where = f"{section}.design_variables[{i}]"
            check_bounds(v.name, v.lower, v.upper, source=scenario.source, field=where)


def _not_a_model(data, path) -> None:
    """A model file given where a scenario is expected: say so, not its scenario errors."""
    if isinstance(data, dict) and "effectors" in data and not {"vehicle", "vehicles"} & set(data):
        raise InputError(
            "this is a model file (it has effectors:), not a scenario; write a "
            f"scenario that names it, e.g. name: my_study, vehicle: {Path(path).name}, "
            "failures: [none]",
            source=str(path),
        )


def _unknown_vehicle(name: str, vehicles, source, where: str) -> InputError:
    return InputError(
        f"vehicle {name!r} is not one of the scenario's {list(vehicles)}", source=source, field=where
    )


def _check_sizing(scenario: Scenario) -> None:
    """The ``sizing:`` section against the vehicles: its vehicle, frozen and capped effectors."""
    spec = scenario.sizing
    if spec is None:
        return
    if not scenario.reference:
        raise InputError(
            "the sizing section needs a reference (rho_ref, the nominal index alpha "
            "scales): add reference: {vehicle: NAME} or reference: {value: X}",
            source=scenario.source,
            field="reference",
        )
    if spec.vehicle is not None and scenario.vehicle_name(spec.vehicle) not in scenario.vehicles:
        raise _unknown_vehicle(spec.vehicle, scenario.vehicles, scenario.source, "sizing.vehicle")
    veh = scenario.sizing_vehicle()
    for name in spec.frozen:
        column(veh, name, scenario.source, "sizing.frozen")
    for name in spec.k_cap if isinstance(spec.k_cap, dict) else ():
        column(veh, name, scenario.source, "sizing.k_cap")


def _check_mdao(scenario: Scenario) -> None:
    """The ``mdao:`` section against the vehicles and the ``sizing:`` section."""
    spec, src = scenario.mdao, scenario.source
    if spec is None:
        return
    name = scenario.mdao_vehicle_name()
    if name not in scenario.vehicles or (
        spec.vehicle is None and scenario.sizing is None and len(scenario.vehicles) > 1
    ):
        raise InputError(
            f"expected one of the scenario's vehicles {list(scenario.vehicles)}",
            source=src,
            field="mdao.vehicle",
        )
    scenario.mdao_layout  # noqa: B018  (built and checked now)
    sizing = scenario.sizing
    if sizing is None:
        if spec.case is not None:
            raise InputError(
                "mdao.case refers to the sizing section, which the scenario lacks",
                source=src,
                field="mdao.case",
            )
        return
    if spec.alpha is None and (spec.case or 1) > len(sizing.cases):
        raise InputError(
            f"unknown case {spec.case}; the sizing section has cases 1..{len(sizing.cases)}",
            source=src,
            field="mdao.case",
        )
