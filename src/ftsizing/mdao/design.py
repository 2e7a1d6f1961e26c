"""The MDAO set-up of a scenario: effector families, initial design, calibration.

A scenario's ``mdao:`` section says which vehicle the loop of the sizing paper's
XDSM (Fig. 2) sizes, how its effectors group into the families that FAST-OAD
variables name, and the initial design the loop starts from::

    mdao:
      vehicle: hybrid_fw_vtol          # default: the sizing section's, or the only one
      case: 1                          # the sizing section's case (Table 5) the loop sizes
      families:                        # FAST-OAD family -> effectors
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

from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource
from ftsizing.mdao.calibration import Calibration, calibrate
from ftsizing.mdao.configuration_setup import configuration_calibration, configuration_design
from ftsizing.model.failures import FailureCase
from ftsizing.model.layout import _PARENT_AREA_KEY, FAMILIES, Family, Layout
from ftsizing.model.scenario import load_scenario
from ftsizing.model.sections import MdaoSpec
from ftsizing.model.vehicle import Vehicle

__all__ = [
    "FAMILIES",
    "Calibration",
    "Family",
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
    study : Study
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
        ``'xacai'`` or ``'exact'``; ρ_ref, the screening and eq 51 all use it.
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
    index: str = "xacai"

    @property
    def case_names(self) -> list[str]:
        return [str(c) for c in self.cases]

    @property
    def p(self) -> int:
        return len(self.cases)


def _initial_design(spec: MdaoSpec, vehicle: Vehicle, layout: Layout, src) -> dict:
    """Initial design values by FAST-OAD name, SI (defaults from the vehicle)."""
    d = spec.design
    ex = vehicle.extras
    fc = vehicle.flight
    if d.wing is None:
        raise InputError("missing the wing (area_m2, oswald): the loop's drag and surface areas "
                         "need it", source=src, field="mdao.design.wing")
    span = d.wing.span_m or ex.get("wing_span_m")
    if span is None:
        raise InputError("wing span missing: give mdao.design.wing.span_m or vehicle extras wing_span_m",
                         source=src, field="mdao.design.wing.span_m")
    out = {
        "data:weight:aircraft:MTOW": d.mtow_kg or vehicle.mass,
        "data:mission:cruise:speed": fc.u_b0,
        "data:mission:cruise:air_density": fc.air_density,
        "data:geometry:wing:area": d.wing.area_m2,
        "data:geometry:wing:span": float(span),
        "data:aerodynamics:wing:oswald_efficiency": d.wing.oswald,
    }
    tails = {"horizontal_tail": d.tails.horizontal_tail_area_m2,
             "vertical_tail": d.tails.vertical_tail_area_m2}
    for f in layout.surfaces:
        key = _PARENT_AREA_KEY[f.parent]
        area = d.wing.area_m2 if key == "wing" else tails[key]
        if area is None:
            raise InputError(f"family {f.name} needs the {key} area", source=src,
                             field=f"mdao.design.tails.{key}_area_m2")
        out[f.parent_area_name] = float(area)
        if f.name not in d.area_ratio:
            raise InputError(f"missing area ratio of {f.name} (one surface's area over the {key}'s)",
                             source=src, field=f"mdao.design.area_ratio.{f.name}")
        out[f.ratio_name] = float(d.area_ratio[f.name])
    for f in layout.rotors:
        legacy = "thrust_to_weight_" + ("vtol" if f.name == "vtol_rotor" else "forward")
        tw = d.thrust_to_weight.get(f.name, ex.get(legacy))
        if tw is None:
            raise InputError(f"missing thrust-to-weight ratio of {f.name}", source=src,
                             field=f"mdao.design.thrust_to_weight.{f.name}")
        out[f.ratio_name] = float(tw)
        if f.has_position:
            arms = d.rotor_arms.get(f.name)
            cols = list(f.columns)
            x0 = max(abs(float(vehicle.effectors[i].basis.get("x_m", 0.0))) for i in cols)
            y0 = max(abs(float(vehicle.effectors[i].basis.get("y_m", 0.0))) for i in cols)
            out[f.arm_name("x")] = arms.x_m if arms else x0
            out[f.arm_name("y")] = arms.y_m if arms else y0
    return out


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
    vname = study.mdao_vehicle_name()
    vehicle = study.vehicles[vname]
    layout = study.mdao_layout
    cases = _concrete_cases(study, vname, vehicle)
    if not cases:
        raise InputError(f"no failure case of {vname} to size", source=src, field="failures")
    mass_model = spec.mass_model.model_dump()
    if vehicle.design is not None:  # a configuration: effectiveness estimated from the design
        design = configuration_design(spec, vehicle, layout, src)
        cal = configuration_calibration(vehicle, layout, design, mass_model, source=src)
    else:
        design = _initial_design(spec, vehicle, layout, src)
        cal = calibrate(vehicle, layout, design, mass_model, source=src)
    return MdaoSetup(study=study, vehicle=vehicle, layout=layout, cases=cases, design=design,
                     calibration=cal, alpha=alpha, alpha_min=study.alpha_min, k_cap=study.k_cap,
                     degenerate=study.degenerate,
                     rank_tol=spec.rank_tol or study.rank_tol,
                     reference_columns=_reference_columns(study, vehicle), mass_model=mass_model,
                     solver=spec.solver.model_dump(), sizing_options=sizing,
                     index=sizing.get("index", "xacai"))


def _sizing_options(study, spec: MdaoSpec):
    """(α, size_case options) from the study's sizing section and mdao.case (checked on load)."""
    sz = study.sizing
    if sz is None:
        return (1.0 if spec.alpha is None else spec.alpha), {"degenerate": study.degenerate,
                                                             "index": study.index}
    alpha = sz.cases[(spec.case or 1) - 1].alpha if spec.alpha is None else spec.alpha
    opts = {"lam": sz.lam, "eps": sz.eps, "mode": sz.mode, "k_caps": sz.k_cap,
            "degenerate": study.degenerate, "extra_frozen": tuple(sz.frozen), "index": sz.index}
    return alpha, opts


@functools.lru_cache(maxsize=16)
def _cached_setup(path: str, mtime: float) -> MdaoSetup:
    return setup_from_study(load_scenario(path))


def load_setup(scenario: str | Path) -> MdaoSetup:
    """The :class:`MdaoSetup` of a scenario name or path (cached while the file is unchanged)."""
    path = find_resource(scenario, "scenarios").resolve()
    return _cached_setup(str(path), path.stat().st_mtime)
