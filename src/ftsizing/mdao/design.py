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
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ftsizing.errors import InputError
from ftsizing.failures import FailureCase
from ftsizing.resources import validate
from ftsizing.vehicle import AXES, Vehicle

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

# ------------------------------------------------------------------ families
#: family -> (kind, FAST-OAD prefix of its effectors, prefix of the parent / propulsion
#: system, prefix of the rotor geometry). Names follow FAST-OAD's ``data:`` tree.
FAMILIES: dict[str, tuple[str, str, str, str | None]] = {
    "aileron": ("surface", "data:geometry:wing:aileron", "data:geometry:wing", None),
    "elevator": ("surface", "data:geometry:horizontal_tail:elevator",
                 "data:geometry:horizontal_tail", None),
    "rudder": ("surface", "data:geometry:vertical_tail:rudder", "data:geometry:vertical_tail", None),
    "forward_rotor": ("rotor", "data:propulsion:forward:rotor", "data:propulsion:forward",
                      "data:geometry:forward:rotor"),
    "vtol_rotor": ("rotor", "data:propulsion:vtol:rotor", "data:propulsion:vtol",
                   "data:geometry:vtol:rotor"),
}
_PARENT_AREA_KEY = {"data:geometry:wing": "wing", "data:geometry:horizontal_tail": "horizontal_tail",
                    "data:geometry:vertical_tail": "vertical_tail"}
_FORCE = ("X", "Y", "Z")
#: For a rotor thrusting along an axis: (moment axis, position coordinate) pairs of eq 34-35;
#: the moment about the thrust axis itself is the reactive torque of eq 36.
_ARMS = {"X": {"M": "z", "N": "y"}, "Y": {"L": "z", "N": "x"}, "Z": {"L": "y", "M": "x"}}
_REACTIVE = {"X": "L", "Y": "M", "Z": "N"}


@dataclass(frozen=True)
class Family:
    """Effectors sized together and named together in FAST-OAD.

    Attributes
    ----------
    name : str
        Key of :data:`FAMILIES` (``aileron``, ``vtol_rotor``, ...).
    kind : {'surface', 'rotor'}
    prefix : str
        FAST-OAD prefix of the effectors' variables (``data:propulsion:vtol:rotor``).
    parent : str
        Surfaces: the lifting surface carrying them; rotors: the propulsion system.
    geometry : str or None
        Rotors with positions: prefix of the position variables.
    columns : tuple of int
        Effector columns of the vehicle, in family order.
    pattern_x, pattern_y : ndarray
        Rotors: positions of the initial layout divided by the family's arm, so that
        position = arm · pattern (signs and relative spacing kept).
    """

    name: str
    kind: str
    prefix: str
    parent: str
    geometry: str | None
    columns: tuple[int, ...]
    pattern_x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pattern_y: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def size(self) -> int:
        return len(self.columns)

    @property
    def has_position(self) -> bool:
        return self.kind == "rotor" and bool(np.any(self.pattern_x) or np.any(self.pattern_y))

    # FAST-OAD names --------------------------------------------------------
    @property
    def spec_name(self) -> str:
        """Sized specification (K_max applied): area or max thrust."""
        return f"{self.prefix}:{'area' if self.kind == 'surface' else 'max_thrust'}"

    @property
    def initial_spec_name(self) -> str:
        """Initial specification (normal operations, K = 1)."""
        return f"{self.prefix}:{'initial_area' if self.kind == 'surface' else 'initial_max_thrust'}"

    @property
    def spec_units(self) -> str:
        return "m**2" if self.kind == "surface" else "N"

    @property
    def ratio_name(self) -> str:
        """Surfaces: area of one surface over its parent's area; rotors: thrust-to-weight."""
        return f"{self.prefix}:area_ratio" if self.kind == "surface" else f"{self.parent}:thrust_to_weight"

    @property
    def parent_area_name(self) -> str:
        return f"{self.parent}:area"

    def arm_name(self, axis: str) -> str:
        return f"{self.geometry}:{axis}_arm"

    def position_name(self, axis: str) -> str:
        return f"{self.geometry}:{axis}"

    @property
    def mass_name(self) -> str:
        if self.kind == "surface":
            return f"data:weight:flight_controls:{self.name}:mass"
        return f"data:weight:{self.parent.removeprefix('data:')}:rotor:mass"


@dataclass(frozen=True)
class Layout:
    """How a vehicle's effectors map onto FAST-OAD families."""

    vehicle: Vehicle
    families: tuple[Family, ...]

    @property
    def m(self) -> int:
        return self.vehicle.m

    def gather(self, values: dict[str, np.ndarray], name_of) -> np.ndarray:
        """Per-effector vector from per-family arrays ``values[name_of(family)]``."""
        out = np.zeros(self.m)
        for f in self.families:
            out[list(f.columns)] = np.asarray(values[name_of(f)], dtype=float).reshape(f.size)
        return out

    def scatter(self, vector: np.ndarray) -> dict[str, np.ndarray]:
        """Per-family slices of a per-effector vector, keyed by family name."""
        return {f.name: np.asarray(vector)[list(f.columns)] for f in self.families}

    @property
    def surfaces(self) -> tuple[Family, ...]:
        return tuple(f for f in self.families if f.kind == "surface")

    @property
    def rotors(self) -> tuple[Family, ...]:
        return tuple(f for f in self.families if f.kind == "rotor")


# ------------------------------------------------------------- file schema
class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _Wing(_Strict):
    area_m2: float = Field(gt=0)
    span_m: float | None = Field(None, gt=0, description="default: vehicle extras wing_span_m")
    oswald: float = Field(gt=0, le=1)


class _Tails(_Strict):
    horizontal_tail_area_m2: float | None = Field(None, gt=0)
    vertical_tail_area_m2: float | None = Field(None, gt=0)


class _Arms(_Strict):
    x_m: float = Field(ge=0)
    y_m: float = Field(ge=0)


class _Design(_Strict):
    mtow_kg: float | None = Field(None, gt=0)
    thrust_to_weight: dict[str, float] = {}
    wing: _Wing
    tails: _Tails = _Tails()
    area_ratio: dict[str, float] = {}
    rotor_arms: dict[str, _Arms] = {}


class _RotorReference(_Strict):
    """A reference propulsion unit (propeller + motor + ESC) at a reference max thrust."""

    max_thrust_N: float = Field(gt=0)
    propeller_kg: float = Field(ge=0)
    motor_kg: float = Field(ge=0)
    esc_kg: float = Field(ge=0)


class _SurfaceMass(_Strict):
    """Control-surface panel (areal density) and servo (reference servo at a reference area)."""

    areal_density_kg_m2: float = Field(ge=0)
    servo_kg: float = Field(ge=0)
    servo_area_m2: float = Field(gt=0)


class _MassModel(_Strict):
    rotor: _RotorReference
    surface: _SurfaceMass


class _Solver(_Strict):
    maxiter: int = Field(10, ge=1)
    atol: float = Field(1e-6, gt=0)
    rtol: float = Field(1e-6, gt=0)
    use_aitken: bool = False


class _Mdao(_Strict):
    vehicle: str | None = None
    case: int | None = Field(None, ge=1)
    alpha: float | None = Field(None, ge=0)
    families: dict[str, list[str]]
    design: _Design
    mass_model: _MassModel
    solver: _Solver = _Solver()
    rank_tol: float | None = Field(None, gt=0)
    description: str = ""

    @field_validator("families")
    @classmethod
    def _known(cls, v):
        unknown = sorted(set(v) - set(FAMILIES))
        if unknown:
            raise ValueError(f"unknown families {unknown}; expected some of {sorted(FAMILIES)}")
        return v

    @model_validator(mode="after")
    def _one_requirement(self):
        if self.case is not None and self.alpha is not None:
            raise ValueError("give case (a case of the sizing section) or alpha, not both")
        return self


# ------------------------------------------------------------------ set-up
@dataclass(frozen=True)
class Calibration:
    """Coefficients fixed once so that the initial design reproduces the vehicle.

    Attributes
    ----------
    coefficients : ndarray, shape (6, m)
        Per axis and effector: surfaces ``C`` of eq 37 (derivative = ½ρv²·S·C);
        rotors the factor on eq 34-36's physical basis (thrust, thrust × arm,
        thrust × spin for the reactive torque, whose factor is C_Q·D/C_T in m).
    cd0 : float
        Parasitic drag coefficient such that the drag at the initial MTOW, induced
        drag included, equals the vehicle's nominal effort on X.
    fixed_mass : float
        MTOW minus the effector masses of the initial design, kg.
    """

    coefficients: np.ndarray
    cd0: float
    fixed_mass: float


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
        Keyword arguments for :func:`ftsizing.sizing.size_case`.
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

    @property
    def case_names(self) -> list[str]:
        return [str(c) for c in self.cases]

    @property
    def p(self) -> int:
        return len(self.cases)


def _layout(vehicle: Vehicle, families: dict[str, list[str]], src) -> Layout:
    seen: dict[str, str] = {}
    out = []
    for fname, names in families.items():
        kind, prefix, parent, geometry = FAMILIES[fname]
        cols = []
        for n in names:
            if n not in vehicle.names:
                raise InputError(f"unknown effector {n!r}; {vehicle.name} has {', '.join(vehicle.names)}",
                                 source=src, field=f"mdao.families.{fname}")
            if n in seen:
                raise InputError(f"effector {n!r} is in both {seen[n]} and {fname}",
                                 source=src, field=f"mdao.families.{fname}")
            e = vehicle.effector(n)
            if e.kind != kind:
                raise InputError(f"{n!r} is a {e.kind}; family {fname} holds {kind}s",
                                 source=src, field=f"mdao.families.{fname}")
            seen[n] = fname
            cols.append(vehicle.index(n))
        px, py = _patterns(vehicle, cols) if kind == "rotor" else (np.zeros(0), np.zeros(0))
        out.append(Family(fname, kind, prefix, parent, geometry, tuple(cols), px, py))
    missing = [n for n in vehicle.names if n not in seen]
    if missing:
        raise InputError(f"effectors {missing} belong to no family; every effector must be sized",
                         source=src, field="mdao.families")
    return Layout(vehicle, tuple(out))


def _patterns(vehicle: Vehicle, cols: list[int]) -> tuple[np.ndarray, np.ndarray]:
    x = np.array([float(vehicle.effectors[i].basis.get("x_m", 0.0)) for i in cols])
    y = np.array([float(vehicle.effectors[i].basis.get("y_m", 0.0)) for i in cols])
    px = x / np.abs(x).max() if np.any(x) else np.zeros_like(x)
    py = y / np.abs(y).max() if np.any(y) else np.zeros_like(y)
    return px, py


def _initial_design(spec: _Mdao, vehicle: Vehicle, layout: Layout, src) -> dict:
    """Initial design values by FAST-OAD name, SI (defaults from the vehicle)."""
    d = spec.design
    ex = vehicle.extras
    fc = vehicle.flight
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
    src = study.source
    raw = study.sections.get("mdao")
    if raw is None:
        raise InputError("the scenario has no mdao: section", source=src, field="mdao")
    spec = validate(_Mdao, raw, src, prefix="mdao")
    alpha, sizing, sizing_vehicle = _sizing_options(study, spec)
    vname = spec.vehicle or sizing_vehicle or (next(iter(study.vehicles)) if len(study.vehicles) == 1
                                               else None)
    if vname is None or vname not in study.vehicles:
        raise InputError(f"expected one of the scenario's vehicles {list(study.vehicles)}",
                         source=src, field="mdao.vehicle")
    vehicle = study.vehicles[vname]
    layout = _layout(vehicle, spec.families, src)
    cases = _concrete_cases(study, vname, vehicle)
    if not cases:
        raise InputError(f"no failure case of {vname} to size", source=src, field="failures")
    design = _initial_design(spec, vehicle, layout, src)
    mass_model = spec.mass_model.model_dump()
    cal = calibrate(vehicle, layout, design, mass_model, source=src)
    return MdaoSetup(study=study, vehicle=vehicle, layout=layout, cases=cases, design=design,
                     calibration=cal, alpha=alpha, alpha_min=study.alpha_min, k_cap=study.k_cap,
                     degenerate=study.degenerate,
                     rank_tol=spec.rank_tol or study.rank_tol,
                     reference_columns=_reference_columns(study, vehicle), mass_model=mass_model,
                     solver=spec.solver.model_dump(), sizing_options=sizing)


def _sizing_options(study, spec: _Mdao):
    """(α, size_case options, vehicle name) from the study's sizing section and mdao.case."""
    src = study.source
    if study.sections.get("sizing") is None:
        if spec.case is not None:
            raise InputError("mdao.case refers to the sizing section, which the scenario lacks",
                             source=src, field="mdao.case")
        return (1.0 if spec.alpha is None else spec.alpha), {"degenerate": study.degenerate}, None
    from ftsizing.sizing_study import sizing_spec

    sz = sizing_spec(study)
    if sz.index != "xacai":
        raise InputError("the MDAO loop sizes on the XACAI; sizing.index must be xacai",
                         source=src, field="sizing.index")
    number = spec.case or 1
    if spec.alpha is None and number > len(sz.cases):
        raise InputError(f"unknown case {number}; the sizing section has cases 1..{len(sz.cases)}",
                         source=src, field="mdao.case")
    alpha = sz.cases[number - 1].alpha if spec.alpha is None else spec.alpha
    opts = {"lam": sz.lam, "eps": sz.eps, "mode": sz.mode, "k_caps": sz.k_cap,
            "degenerate": study.degenerate, "extra_frozen": tuple(sz.frozen)}
    return alpha, opts, sz.vehicle


@functools.lru_cache(maxsize=16)
def _cached_setup(path: str, mtime: float) -> MdaoSetup:
    from ftsizing.scenario import load_scenario

    return setup_from_study(load_scenario(path))


def load_setup(scenario: str | Path) -> MdaoSetup:
    """The :class:`MdaoSetup` of a scenario name or path (cached while the file is unchanged)."""
    from ftsizing.resources import find_resource

    path = find_resource(scenario, "scenarios").resolve()
    return _cached_setup(str(path), path.stat().st_mtime)


# -------------------------------------------------------------- calibration
def rotor_basis(thrust_axis: str, f_max: float, x: float, y: float, spin: float) -> np.ndarray:
    """Physical basis of a rotor's derivatives on X Y Z L M N (eq 34-36).

    Force along the thrust axis: f_max; moments: f_max times the position
    coordinate of eq 34-35; about the thrust axis, the reactive torque of eq 36,
    ω·C_Q ρ n² D⁵ = ω (C_Q D / C_T) f_max — basis ω·f_max.
    """
    pos = {"x": x, "y": y, "z": 0.0}
    b = np.zeros(6)
    b[AXES.index(thrust_axis)] = f_max
    for moment, coord in _ARMS[thrust_axis].items():
        b[AXES.index(moment)] = f_max * pos[coord]
    b[AXES.index(_REACTIVE[thrust_axis])] = f_max * spin
    return b


def thrust_axis(vehicle: Vehicle, column: int) -> str:
    """The force axis on which a rotor acts most (X: forward propulsion, Z: VTOL)."""
    d = vehicle.effectors[column].derivatives[:3]
    return _FORCE[int(np.argmax(np.abs(d)))]


def surface_basis(q: float, area: float) -> float:
    """Eq 37's ½ρv²·S (derivative = basis · C)."""
    return q * area


def calibrate(vehicle: Vehicle, layout: Layout, design: dict, mass_model: dict, *,
              source=None) -> Calibration:
    """Fix the coefficients that make the initial design reproduce ``vehicle`` exactly.

    See :class:`Calibration`. Entries of the vehicle's effectiveness whose physical
    basis is zero (a rotor on its own axis) must be zero too, or the physics cannot
    reproduce them: that is an InputError.
    """
    from ftsizing.mdao.initial_sizing import initial_specifications
    from ftsizing.mdao.mass import effector_masses
    from ftsizing.mdao.nominal_trim import induced_drag_coefficient

    spec, x, y = initial_specifications(layout, design, vehicle.flight.g)
    basis = effectiveness_basis(vehicle, layout, spec, x, y, design["data:mission:cruise:speed"],
                                design["data:mission:cruise:air_density"])
    target = vehicle.Bf_full
    C = np.zeros_like(target)
    nz = np.abs(basis) > 0
    C[nz] = target[nz] / basis[nz]
    bad = np.argwhere(~nz & (np.abs(target) > 0))
    if bad.size:
        a, i = bad[0]
        raise InputError(f"{vehicle.names[i]}: derivative on {AXES[a]} is {target[a, i]:g} but its "
                         "physical basis (eq 34-37) is zero; give the rotor's position", source=source,
                         field=f"effectors.{vehicle.names[i]}.basis")
    q = 0.5 * design["data:mission:cruise:air_density"] * design["data:mission:cruise:speed"] ** 2
    S = design["data:geometry:wing:area"]
    cdi = induced_drag_coefficient(design["data:weight:aircraft:MTOW"], vehicle.flight.g, q, S,
                                   design["data:geometry:wing:span"],
                                   design["data:aerodynamics:wing:oswald_efficiency"])
    cd0 = vehicle.u0_full[0] / (q * S) - cdi
    if cd0 < 0:
        raise InputError(f"induced drag alone ({cdi * q * S:.3g} N) exceeds the vehicle's nominal "
                         f"X effort ({vehicle.u0_full[0]:.3g} N)", source=source,
                         field="mdao.design.wing.oswald")
    masses = effector_masses(layout, spec, mass_model)
    fixed = design["data:weight:aircraft:MTOW"] - masses.sum()
    if fixed <= 0:
        raise InputError(f"effector masses ({masses.sum():.3g} kg) exceed the MTOW", source=source,
                         field="mdao.mass_model")
    return Calibration(C, float(cd0), float(fixed))


def effectiveness_basis(vehicle: Vehicle, layout: Layout, spec: np.ndarray, x: np.ndarray,
                        y: np.ndarray, speed: float, density: float) -> np.ndarray:
    """Per-axis physical basis (6, m) of every derivative, eq 34-37."""
    q = 0.5 * density * speed**2
    basis = np.zeros((6, layout.m))
    for f in layout.families:
        for i in f.columns:
            if f.kind == "surface":
                basis[:, i] = surface_basis(q, spec[i])
            else:
                spin = float(vehicle.effectors[i].basis.get("spin", 1.0))
                basis[:, i] = rotor_basis(thrust_axis(vehicle, i), spec[i], x[i], y[i], spin)
    return basis
