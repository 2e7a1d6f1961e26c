"""The MDAO set-up of a scenario: effector groups, initial design, calibration.

A scenario's ``mdao:`` section says which vehicle the loop of the sizing paper's
XDSM (Fig. 2) sizes, how its effectors form the effector groups that FAST-OAD
variables name, and the initial design the loop starts from::

    mdao:
      vehicle: hybrid_fw_vtol          # default: the sizing section's, or the only one
      case: 1                          # the sizing section's case (Table 5) the loop sizes
      effector_groups:                 # FAST-OAD effector group -> effectors
        aileron: [rho1, rho2]
        vtol_rotor: [tau1, tau2, tau3, tau4]
      design:
        mtow_kg: 1.959                 # default: the vehicle's mass
        thrust_to_weight: {forward_rotor: 0.35, vtol_rotor: 1.25}
        wing: {area_m2: 0.31, span_m: 1.27, oswald: 0.8}   # span default: vehicle extras
        tails: {horizontal_tail_area_m2: 0.07, vertical_tail_area_m2: 0.03}
        area_ratio: {aileron: 0.05}    # one surface's area / its parent's area
      mass_model: {...}                # see :class:`_MassModel`
      solver: {maxiter: 10, atol: 1.0e-6, rtol: 1.0e-6, use_aitken: false}

A multirotor needs no wing (``wing`` is needed by surfaces and by every
condition with speed > 0)::

    conditions: [{name: hover, speed_m_s: 0}]       # scenario level (ftsizing.model.conditions)
    mdao:
      effector_groups: {multirotor_rotor: [f1, f2, f3, f4, f5, f6]}   # rotors by arm_m/azimuth_deg
      design: {thrust_to_weight: {multirotor_rotor: 1.97}}
      mass_model: {rotor: {max_thrust_N: 49.7, propeller_kg: 0.08, motor_kg: 0.285, esc_kg: 0.033}}

The scenario's ``conditions:`` are the loop's flight conditions (without them, the
vehicle's own; :mod:`ftsizing.mdao.points` names their variables). What a
condition needs is checked here, before any box exists: rotors enough for the
hover axes, a wing for a condition with speed > 0, no surface effector group on a
hover-only study, ρ_ref > 0 at every condition on the initial design.

:func:`calibrate` then fixes, once, everything the initial design must
reproduce: the aerodynamic and rotor coefficients that give the vehicle's
control effectiveness exactly (eq 34-37 against eq 83), the parasitic drag
coefficient that gives its nominal effort u0 at the initial mass, and the fixed
(non-effector) mass that gives its MTOW with K = 1.

The loop screens and sizes the failure cases exactly as :func:`ftsizing.size`
does: a case is sized when its largest XACAI within ``requirement.k_cap`` reaches
``alpha_min`` ρ_ref, with the requirement α of the chosen case of the
``sizing:`` section and that section's λ, ε, mode, caps and frozen effectors
(without a ``sizing:`` section: ``mdao.alpha`` and the defaults of eq 52).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ftsizing.controllability.indices import DEFAULT_INDEX, get_index
from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource
from ftsizing.mdao.configuration_setup import configuration_calibration, configuration_design
from ftsizing.mdao.disciplines.calibration import Calibration, calibrate, effectiveness_basis
from ftsizing.mdao.disciplines.physics import cruise_drag, initial_specifications
from ftsizing.mdao.points import condition_key, default_condition, point_name
from ftsizing.mdao.variables import AREA, DENSITY, MTOW, OSWALD, SPAN, SPEED
from ftsizing.model.conditions import Condition, hover_effort
from ftsizing.model.failures import FailureCase
from ftsizing.model.layout import EFFECTOR_GROUPS, PARENT_AREA_KEY, EffectorGroup, Layout, rotor_position
from ftsizing.model.scenario import load_scenario
from ftsizing.model.sections import MdaoSpec
from ftsizing.model.vehicle import Vehicle, axis_indices

__all__ = [
    "EFFECTOR_GROUPS",
    "Calibration",
    "EffectorGroup",
    "Layout",
    "MdaoSetup",
    "calibrate",
    "load_setup",
    "setup_from_study",
]


# ------------------------------------------------------------------ set-up
@dataclass(frozen=True)
class MdaoSetup:
    """Everything the MDAO components need, resolved from a scenario.

    Attributes
    ----------
    study : Scenario
    vehicle : Vehicle
        The vehicle of the eq 83 reference (its effectiveness is the target of the
        calibration).
    layout : Layout
    cases : tuple of FailureCase
        Concrete failure cases of the loop, in scenario order.
    design : dict
        Initial design, SI, keyed by FAST-OAD variable name.
    calibration : Calibration
    alpha : float
        Requirement of the loop's sizing, eq 51 (α ρ_ref).
    alpha_min, k_cap : float
        Screening: a case is sized when max XACAI (K ≤ k_cap) ≥ alpha_min ρ_ref.
    degenerate, rank_tol : options of the index and of the rank test.
    reference_columns : ndarray of bool
        Effectors whose nominal XACAI is ρ_ref (the study's ``reference``).
    mass_model : dict
    solver : dict
    sizing_options : dict
        Keyword arguments for :func:`ftsizing.sizing.problem.size_case`.
    index : str
        The authority index of the loop (``sizing.index``, else ``requirement.index``):
        a registered index with a maximum over K and a gradient (``'xacai'``,
        ``'exact'``; :func:`loop_index`); ρ_ref, the screening and eq 51 all use it.
    conditions : tuple of Condition
        The loop's flight conditions, resolved (density and axes given): the scenario's
        ``conditions:``, else the vehicle's own (:func:`~ftsizing.mdao.points.default_condition`).
    keys : tuple of (str or None)
        Per condition, the key of its variable names (:func:`~ftsizing.mdao.points.point_name`);
        None for the one-point loop of a scenario without ``conditions:``.
    """

    study: Any
    vehicle: Vehicle
    layout: Layout
    cases: tuple[FailureCase, ...]
    design: dict
    calibration: Calibration
    alpha: float
    alpha_min: float
    k_cap: float
    degenerate: str
    rank_tol: float
    reference_columns: np.ndarray
    mass_model: dict
    solver: dict
    sizing_options: dict = field(default_factory=dict)
    index: str = DEFAULT_INDEX
    conditions: tuple[Condition, ...] = ()
    keys: tuple[str | None, ...] = (None,)

    @property
    def case_names(self) -> list[str]:
        return [str(c) for c in self.cases]

    @property
    def multipoint(self) -> bool:
        """The scenario gives ``conditions:`` (per-condition variable names)."""
        return self.keys != (None,)

    @property
    def condition_names(self) -> list[str]:
        return [c.name for c in self.conditions]

    def var(self, name: str, c: int = 0) -> str:
        """The variable ``name`` at condition ``c`` (:func:`~ftsizing.mdao.points.point_name`)."""
        return point_name(name, self.keys[c])

    def pair_name(self, c: int, j: int) -> str:
        """How results name case ``j`` at condition ``c`` (the case alone in a one-point loop)."""
        case = str(self.cases[j])
        return f"{case} @ {self.conditions[c].name}" if self.multipoint else case

    @property
    def p(self) -> int:
        return len(self.cases)


def _initial_design(spec: MdaoSpec, vehicle: Vehicle, layout: Layout, points, src) -> dict:
    """Initial design values by FAST-OAD name, SI (defaults from the vehicle).

    ``points``: (variable-name key, resolved Condition) of every condition of the loop.
    """
    d = spec.design
    ex = vehicle.extras
    out = {MTOW: d.mtow_kg or vehicle.mass}
    for key, cond in points:
        out[point_name(SPEED, key)] = cond.speed
        out[point_name(DENSITY, key)] = cond.air_density
    if d.wing is not None:
        span = d.wing.span_m or ex.get("wing_span_m")
        if span is None:
            raise InputError(
                "wing span missing: give mdao.design.wing.span_m or vehicle extras wing_span_m",
                source=src,
                field="mdao.design.wing.span_m",
            )
        out.update({AREA: d.wing.area_m2, SPAN: float(span), OSWALD: d.wing.oswald})
    tails = {
        "horizontal_tail": d.tails.horizontal_tail_area_m2,
        "vertical_tail": d.tails.vertical_tail_area_m2,
    }
    for f in layout.surfaces:
        key = PARENT_AREA_KEY[f.parent]
        if key == "wing" and d.wing is None:
            raise InputError(
                f"effector group {f.name} needs the wing: give mdao.design.wing {{area_m2, span_m, oswald}}",
                source=src,
                field="mdao.design.wing",
            )
        area = d.wing.area_m2 if key == "wing" else tails[key]
        if area is None:
            raise InputError(
                f"effector group {f.name} needs the {key} area",
                source=src,
                field=f"mdao.design.tails.{key}_area_m2",
            )
        out[f.parent_area_name] = float(area)
        if f.name not in d.area_ratio:
            raise InputError(
                f"missing area ratio of {f.name} (one surface's area over the {key}'s)",
                source=src,
                field=f"mdao.design.area_ratio.{f.name}",
            )
        out[f.ratio_name] = float(d.area_ratio[f.name])
    for f in layout.rotors:
        legacy = {"vtol_rotor": "thrust_to_weight_vtol", "forward_rotor": "thrust_to_weight_forward"}.get(
            f.name, ""
        )
        tw = d.thrust_to_weight.get(f.name, ex.get(legacy))
        if tw is None:
            raise InputError(
                f"missing thrust-to-weight ratio of {f.name}",
                source=src,
                field=f"mdao.design.thrust_to_weight.{f.name}",
            )
        out[f.ratio_name] = float(tw)
        if f.has_position:
            out.update(_initial_arms(f, vehicle, d.rotor_arms.get(f.name), src))
    return out


def _initial_arms(f, vehicle: Vehicle, arms, src) -> dict:
    """The effector group's arm(s): the given ``rotor_arms``, else the largest coordinate (radius)."""
    pos = np.array([rotor_position(vehicle.effectors[i], src) for i in f.columns])
    if f.radial:
        return {f.arm_name("x"): float(np.hypot(pos[:, 0], pos[:, 1]).max())}
    x0, y0 = np.abs(pos).max(axis=0)
    return {
        f.arm_name("x"): arms.x_m if arms else float(x0),
        f.arm_name("y"): arms.y_m if arms else float(y0),
    }


def _reference_columns(study, vehicle: Vehicle) -> np.ndarray:
    ref = study.reference
    if not ref or ref.get("vehicle") is None:
        return np.ones(vehicle.m, dtype=bool)
    if ref.get("only"):
        return np.isin(vehicle.names, ref["only"])
    return ~np.isin(vehicle.names, ref.get("exclude", []))


def _concrete_cases(study, vname: str, vehicle: Vehicle) -> tuple[FailureCase, ...]:
    out, seen = [], set()
    for e in study.entries_for(vname):
        for c in e.case.variants(vehicle):
            if c.failures and str(c) not in seen:
                seen.add(str(c))
                out.append(c)
    return tuple(out)


def setup_from_study(study) -> MdaoSetup:
    """Resolve a loaded scenario's ``mdao:`` section (see the module docstring)."""
    src, spec = study.source, study.mdao
    if spec is None:
        raise InputError("the scenario has no mdao: section", source=src, field="mdao")
    alpha, sizing = _sizing_options(study, spec)
    index = loop_index(study, sizing)
    vname = study.mdao_vehicle_name()
    vehicle = study.vehicles[vname]
    layout = study.mdao_layout
    cases = _concrete_cases(study, vname, vehicle)
    if not cases:
        raise InputError(f"no failure case of {vname} to size", source=src, field="failures")
    conditions, keys = _loop_conditions(study, vehicle)
    points = list(zip(keys, conditions))
    mass_model = spec.mass_model.model_dump()
    if vehicle.design is not None:  # a configuration: effectiveness estimated from the design
        design = configuration_design(spec, vehicle, layout, points, src)
        _check_conditions(study, vehicle, layout, conditions, has_wing=AREA in design)
        cal = configuration_calibration(vehicle, layout, design, mass_model, source=src)
    else:
        _check_conditions(study, vehicle, layout, conditions, has_wing=spec.design.wing is not None)
        design = _initial_design(spec, vehicle, layout, points, src)
        cruise = [c for c in conditions if not c.is_hover]
        cal = calibrate(vehicle, layout, design, mass_model, source=src, drag_needed=bool(cruise))
    if layout.surfaces and mass_model["surface"] is None:
        raise InputError(
            f"effector group {layout.surfaces[0].name} holds surfaces: give "
            "mdao.mass_model.surface {areal_density_kg_m2, servo_kg, servo_area_m2}",
            source=src,
            field="mdao.mass_model.surface",
        )
    _check_reference(study, vehicle, layout, design, cal, conditions, index)
    return MdaoSetup(
        study=study,
        vehicle=vehicle,
        layout=layout,
        cases=cases,
        design=design,
        calibration=cal,
        alpha=alpha,
        alpha_min=study.alpha_min,
        k_cap=study.k_cap,
        degenerate=study.degenerate,
        rank_tol=spec.rank_tol or study.rank_tol,
        reference_columns=_reference_columns(study, vehicle),
        mass_model=mass_model,
        solver=spec.solver.model_dump(),
        sizing_options=sizing,
        index=index,
        conditions=conditions,
        keys=keys,
    )


#: Subsystem names of the loop a condition's subgroup must not take.
_BOXES = frozenset(
    {
        "initial_sizing",
        "k_max",
        "mass",
        "mtow",
        "loop",
        "effectiveness",
        "nominal_trim",
        "xacai",
        "sizing",
        "outcome",
    }
)


def _loop_conditions(study, vehicle: Vehicle):
    """(conditions, variable-name keys): the scenario's, resolved, or the vehicle's own."""
    if not study.conditions:
        own = default_condition(vehicle)
        return (own,), ("hover",) if own.is_hover else (None,)
    out = []
    for c in study.conditions:
        rho = vehicle.flight.air_density if c.air_density is None else float(c.air_density)
        out.append(Condition(c.name, float(c.speed), rho, c.authority_axes(vehicle.authority_axes)))
    keys = [condition_key(c.name) for c in out]
    taken = sorted(set(keys) & _BOXES)
    if taken:
        raise InputError(
            f"condition name {taken[0]!r} is the name of a box of the loop; expected "
            f"another name (not one of {sorted(_BOXES)})",
            source=study.source,
            field="conditions",
        )
    if len(set(keys)) != len(keys):
        raise InputError(
            f"conditions {[c.name for c in out]} give the same variable names {keys}; name them apart",
            source=study.source,
            field="conditions",
        )
    return tuple(out), tuple(keys)


def _check_conditions(study, vehicle: Vehicle, layout: Layout, conditions, *, has_wing: bool) -> None:
    """What a condition needs of the design: rotors in hover, a wing in cruise (InputError)."""
    src = study.source
    where = (lambda i: f"conditions[{i}]") if study.conditions else (lambda i: "mdao.effector_groups")
    rotors = [n for n, e in zip(vehicle.names, vehicle.effectors) if e.kind == "rotor"]
    for i, c in enumerate(conditions):
        if c.is_hover and len(rotors) < len(c.axes):
            raise InputError(
                f"hover ({c.name!r}) has {len(c.axes)} axes {' '.join(c.axes)} and "
                f"surfaces carry no effort at speed 0, but {vehicle.name} has "
                f"{len(rotors)} rotor(s) {rotors}: fewer rotors than axes cannot be "
                "controllable",
                source=src,
                field=where(i),
            )
        if not c.is_hover and not has_wing:
            raise InputError(
                f"condition {c.name!r} flies at {c.speed:g} m/s: its nominal effort "
                "is the drag of the wing's polar; give mdao.design.wing {area_m2, "
                "span_m, oswald} (or fly it as hover, speed 0)",
                source=src,
                field="mdao.design.wing",
            )
    if layout.surfaces and all(c.is_hover for c in conditions):
        f = layout.surfaces[0]
        raise InputError(
            f"effector group {f.name} holds control surfaces, which carry no effort in hover "
            "(q = 0); a hover-only study sizes rotors only: drop the effector group or add "
            "a condition with speed > 0",
            source=src,
            field=f"mdao.effector_groups.{f.name}",
        )


def initial_point(
    vehicle: Vehicle, layout: Layout, design: dict, cal: Calibration, condition: Condition
) -> tuple[np.ndarray, np.ndarray]:
    """(B_f on X Y Z L M N, u0) of the initial design at ``condition`` (eq 34-37, eq 11).

    The effectiveness is the calibrated physics at the condition's ½ρv² (surfaces vanish in
    hover); u0 is the weight along the thrust in hover, the drag polar's drag on X otherwise.
    """
    g = vehicle.flight.g
    if vehicle.design is not None:  # a configuration: the estimate at the condition
        B = vehicle.design.at(condition.speed, air_density=condition.air_density).Bf_full
    else:
        spec, x, y = initial_specifications(layout, design, g)
        B = cal.coefficients * effectiveness_basis(
            vehicle, layout, spec, x, y, condition.speed, condition.air_density
        )
    if condition.is_hover:
        return B, hover_effort(B, design[MTOW], g)
    u0 = vehicle.u0_full.copy()
    u0[0] = cruise_drag(
        design[MTOW],
        g,
        condition.speed,
        condition.air_density,
        design[AREA],
        design[SPAN],
        cal.cd0,
        design[OSWALD],
    )
    return B, u0


def loop_index(study, sizing: dict) -> str:
    """The loop's index (``sizing.index``, else ``requirement.index``), checked in the registry.

    The loop screens on the index's maximum over K and differentiates it, so it
    needs both; InputError names the file and the field otherwise.
    """
    field = "sizing.index" if study.sizing is not None else "requirement.index"
    rec = get_index(
        sizing.get("index", DEFAULT_INDEX),
        needs=("maximum", "gradient"),
        purpose="the MDAO loop",
        source=study.source,
        field=field,
    )
    return rec.name


def _check_reference(study, vehicle, layout, design, cal, conditions, index: str) -> None:
    """ρ_ref > 0 at every condition on the initial design, or the requirement means nothing."""
    ref = study.reference
    if ref and ref.get("value") is not None:
        return
    keep = _reference_columns(study, vehicle)
    even = np.column_stack([e.even_mask for e in vehicle.effectors])
    lower, upper = vehicle.lower[keep], vehicle.upper[keep]
    for c in conditions:
        B, u0 = initial_point(vehicle, layout, design, cal, c)
        rows = axis_indices(c.axes)
        Bl = np.where(even, 0.0, B)[rows][:, keep]
        Bnl = np.where(even, B, 0.0)[rows][:, keep]
        rho = get_index(index).value(Bl, Bnl, lower, upper, u0[rows], degenerate=study.degenerate)
        if not rho > 0:
            names = [n for n, k in zip(vehicle.names, keep) if k]
            raise InputError(
                f"the reference effectors {names} have no authority at condition "
                f"{c.name!r} (ρ_ref = {rho:.3g} on {' '.join(c.axes)}): α ρ_ref "
                "requires nothing there; give a reference that flies at every "
                "condition (e.g. all effectors) or a value",
                source=study.source,
                field="reference",
            )


def _sizing_options(study, spec: MdaoSpec):
    """(α, size_case options) from the study's sizing section and mdao.case (checked on load)."""
    sz = study.sizing
    if sz is None:
        return (1.0 if spec.alpha is None else spec.alpha), {
            "degenerate": study.degenerate,
            "index": study.index,
        }
    alpha = sz.cases[(spec.case or 1) - 1].alpha if spec.alpha is None else spec.alpha
    opts = {
        "lam": sz.lam,
        "eps": sz.eps,
        "mode": sz.mode,
        "k_caps": sz.k_cap,
        "degenerate": study.degenerate,
        "extra_frozen": tuple(sz.frozen),
        "index": sz.index,
    }
    return alpha, opts


@functools.lru_cache(maxsize=16)
def _cached_setup(path: str, mtime: float) -> MdaoSetup:
    return setup_from_study(load_scenario(path))


def load_setup(scenario: str | Path) -> MdaoSetup:
    """The :class:`MdaoSetup` of a scenario name or path (cached while the file is unchanged)."""
    path = find_resource(scenario, "scenarios").resolve()
    return _cached_setup(str(path), path.stat().st_mtime)
