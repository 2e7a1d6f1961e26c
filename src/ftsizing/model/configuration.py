"""Configuration families: a design's FAST-OAD inputs → a :class:`Vehicle` at a condition.

Three families, each turning a design into its effectiveness (docs/estimation.md):

``multirotor``
    N lift rotors by x/y or by azimuth and arm, spins, torque-to-thrust ratio and
    max thrust per rotor (eq 34-36). Hover only.
``quadplane``
    A wing, optional tails and their control surfaces (derivatives by
    :mod:`ftsizing.model.estimation` from the geometry of
    :mod:`ftsizing.model.lifting_surfaces`), lift rotors at x/y and a pusher.
``fixed_wing``
    The quadplane without lift rotors: a tailed aircraft, a V-tail, a canard,
    twin fins or a flying wing (docs/layouts.md).

:func:`configuration_from_data` validates a file (:mod:`ftsizing.model.design_inputs`)
and returns a :class:`Configuration`; ``Configuration.at(speed)`` estimates the
vehicle at any speed (0: hover, where surfaces carry no effort and u0 is the
weight) with, optionally, some inputs overridden: the MDAO loop calls it, and
:func:`~ftsizing.model.load.load_vehicle` returns the vehicle at the file's first
condition, with ``vehicle.design`` the configuration.

Not estimated: the stability derivatives. The state matrix is the rigid body's
(gravity and kinematics about level flight: u̇ = −g θ, v̇ = g φ − u_0 r,
ẇ = u_0 q, φ̇ = p, θ̇ = q, ψ̇ = r; Nelson 1998, ch. 3, with every aerodynamic
stability derivative set to zero), enough for the rank test to see which axes
the effectors reach; a file may add the static stability derivatives C_mα and
C_nβ (``data:aerodynamics:aircraft:cruise:CmAlpha``, ``...:CnBeta``), through which
a flying wing reaches its pitch attitude and its yaw (:func:`_state_matrix`). With
``aero: vlm`` (:mod:`ftsizing.model.aero`) the surfaces' columns come from AVL through
OptVL and the state matrix gains AVL's stability derivatives instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.io.variables import (
    AIR_DENSITY,
    ARMS_LENGTH,
    CM_ALPHA,
    CN_BETA,
    GRAVITY,
    HORIZONTAL_TAIL,
    INERTIA,
    LIFT_THRUST,
    LIFT_TORQUE,
    LIFT_TORQUE_RATIO,
    MTOW,
    POLAR_CD0,
    POLAR_OSWALD,
    PUSHER_MAX_THRUST,
    PUSHER_TORQUE_RATIO,
    VERTICAL_TAIL,
    WING,
)
from ftsizing.model import estimation as est
from ftsizing.model import lifting_surfaces as lift
from ftsizing.model.conditions import Condition, conditions_from_specs, hover_effort
from ftsizing.model.design_inputs import VARIABLES, ConfigurationSpec, si_inputs
from ftsizing.model.effector_dynamics import EffectorDynamics
from ftsizing.model.inertia import estimate_inertia
from ftsizing.model.lifting_surfaces import PANEL_PREFIX, SIZING_GROUP, SURFACE_PANEL, panel_present
from ftsizing.model.physics.rotor import rotor_column, rotor_polar_position
from ftsizing.model.vehicle import Effector, FlightCondition, Vehicle, rigid_body_state_matrix

__all__ = ["Configuration", "configuration_from_data", "rigid_body_state_matrix"]

_HT, _VT = HORIZONTAL_TAIL, VERTICAL_TAIL
_WING = WING
_LIFT_THRUST = LIFT_THRUST
_LIFT_TORQUE = LIFT_TORQUE
_LIFT_RATIO = LIFT_TORQUE_RATIO
_FWD_THRUST = PUSHER_MAX_THRUST
_FWD_RATIO = PUSHER_TORQUE_RATIO
_CM_ALPHA = CM_ALPHA
_CN_BETA = CN_BETA
_AIRFRAME = [
    f"{_WING}:surface",
    f"{_WING}:span",
    f"{_WING}:MAC:length",
    POLAR_CD0,
    POLAR_OSWALD,
]
#: the inputs a tail needs once it is described (its area given)
_TAIL_INPUTS = ("surface", "span", "arm")


def _dynamics(spec, unit: str, kind: str) -> EffectorDynamics:
    """A surface's or rotor's ``dynamics:`` in SI (checked on load), ideal without one."""
    return EffectorDynamics() if spec.dynamics is None else spec.dynamics.to_dynamics(unit, kind)


@dataclass(frozen=True)
class Configuration:
    """A design of one family, estimated at any flight condition.

    Attributes
    ----------
    family : {'multirotor', 'quadplane', 'fixed_wing'}
    name : str
    inputs : dict
        FAST-OAD name → SI float (defaults filled in).
    conditions : tuple of Condition
        The file's conditions; the first is the default.
    assumed : tuple of str
        Inputs marked ``assumed`` in the file or left to their defaults.
    spec : ConfigurationSpec
    source : str or None
    """

    family: str
    name: str
    inputs: dict
    conditions: tuple[Condition, ...]
    assumed: tuple[str, ...]
    spec: ConfigurationSpec = field(repr=False)
    source: str | None = None

    # ------------------------------------------------------------ effectors
    @property
    def effector_names(self) -> tuple[str, ...]:
        """Effector names in vehicle order: the surfaces, then the rotors (file order)."""
        return tuple(e.name for e in (*self.spec.surfaces, *self.spec.rotors))

    @property
    def rotor_names(self) -> tuple[str, ...]:
        """The rotors' names, file order."""
        return tuple(r.name for r in self.spec.rotors)

    @property
    def even_masks(self) -> np.ndarray:
        """(6, m) bool: where each effector's effect is even in its input (eq 33)."""
        panels = lift.panels(self.spec, self.inputs)
        axes = ("X", "Y", "Z", "L", "M", "N")
        cols = [np.isin(axes, panels[SURFACE_PANEL[s.type]].even_axes) for s in self.spec.surfaces]
        cols += [np.zeros(6, dtype=bool) for _ in self.spec.rotors]
        return np.column_stack(cols)

    def rotor_positions(self, values: dict | None = None) -> dict[str, tuple[float, float]]:
        """(x, y) of every rotor, m: given, or arm × (cos, sin) of the azimuth from the nose.

        The polar form is :func:`ftsizing.model.physics.rotor_polar_position`.
        """
        v = self.inputs if values is None else values
        out = {}
        for r in self.spec.rotors:
            if r.azimuth_deg is not None:
                arm = r.arm_m if r.arm_m is not None else v[ARMS_LENGTH]
                out[r.name] = rotor_polar_position(arm, math.radians(r.azimuth_deg))
            else:
                out[r.name] = (r.x_m or 0.0, r.y_m or 0.0)
        return out

    def rotor_max_thrust(self, values: dict | None = None) -> dict[str, float]:
        """Max thrust of every rotor, N: lift rotors ``...:thrust:takeoff``, pushers ``...:thrust:max``."""
        v = self.inputs if values is None else values
        return {r.name: v[_LIFT_THRUST] if r.role == "vtol" else v[_FWD_THRUST] for r in self.spec.rotors}

    def surface_areas(self, values: dict | None = None) -> dict:
        """Area of every control surface, m²: chord ratio × the strip's area."""
        v = self.inputs if values is None else values
        panels = lift.panels(self.spec, v)
        return {s.name: lift.surface_area(s, panels[SURFACE_PANEL[s.type]], v) for s in self.spec.surfaces}

    def surface_parent_area(self, group: str, values: dict | None = None) -> float:
        """Area of the lifting surface whose control surfaces form the effector group ``group``, m².

        ``group`` is ``aileron`` (every wing surface), ``elevator`` (the horizontal
        tail's, ruddervators included) or ``rudder`` (the fins'; one fin's area).
        """
        v = self.inputs if values is None else values
        panel = {g: name for name, g in SIZING_GROUP.items()}[group]
        return v[f"{PANEL_PREFIX[panel]}:surface"]

    # ------------------------------------------------------------ estimation
    def effectiveness(
        self, values: dict, *, speed, density, rotor_thrust: dict | None = None, rotor_xy: dict | None = None
    ) -> np.ndarray:
        """All derivatives (6, m), linear and even together, complex-step safe.

        Parameters
        ----------
        values : dict
            FAST-OAD name → value (SI; floats or complex numbers).
        speed, density : float
            Flight condition; q = ½ρv² (zero in hover: surfaces give nothing).
        rotor_thrust, rotor_xy : dict, optional
            Per rotor name: max thrust (N) and (x, y) (m), over the inputs'.
        """
        q = 0.5 * density * speed**2
        panels = lift.panels(self.spec, values)
        cols = [lift.column(s, panels[SURFACE_PANEL[s.type]], values, q) for s in self.spec.surfaces]
        thrust = self.rotor_max_thrust(values) | (rotor_thrust or {})
        xy = self.rotor_positions(values) | (rotor_xy or {})
        for r in self.spec.rotors:
            ratio = _torque_ratio(values, r.role)
            axis = "-Z" if r.role == "vtol" else "+X"
            cols.append(rotor_column(axis, thrust[r.name], *xy[r.name], r.spin, ratio))
        B = np.column_stack(cols)
        return B

    def at(
        self,
        speed: float,
        *,
        air_density: float | None = None,
        inputs: dict | None = None,
        name: str | None = None,
        axes=None,
        aero: str | None = None,
    ) -> Vehicle:
        """The vehicle estimated at ``speed`` (m/s), with ``inputs`` (SI) over the file's.

        Parameters
        ----------
        speed : float
            0 is hover: u0 is the weight (:func:`~ftsizing.model.conditions.hover_effort`),
            axes Z L M N. Above 0: u0 is the cruise drag on X, axes the file's ``cruise_axes``.
        air_density : float, optional
            Default ``data:environment:air_density``.
        inputs : dict, optional
            FAST-OAD name → SI value, replacing the file's.
        name : str, optional
            The condition's name (kept in ``extras``).
        axes : sequence of str, optional
            Authority axes over the defaults above.
        aero : {'textbook', 'vlm'}, optional
            The surfaces' aerodynamics source over the file's ``aero``
            (:mod:`ftsizing.model.aero`).
        """
        unknown = sorted(set(inputs or {}) - set(VARIABLES))
        if unknown:
            raise InputError(
                f"unknown inputs {unknown}; see ftsizing.model.design_inputs.VARIABLES",
                source=self.source,
                field="inputs",
            )
        if speed < 0:
            raise InputError(f"speed must be >= 0 m/s, got {speed}", source=self.source, field="speed")
        v = {**self.inputs, **(inputs or {})}
        if self.family == "multirotor" and speed > 0:
            raise InputError(
                "a multirotor configuration is estimated in hover only (speed 0)",
                source=self.source,
                field="conditions",
            )
        rho = v[AIR_DENSITY] if air_density is None else air_density
        g = v[GRAVITY]
        with np.errstate(over="ignore", invalid="ignore"):
            try:
                B, inertia = np.real(self.effectiveness(v, speed=speed, density=rho)), self._inertia(v)
            except OverflowError:
                B = inertia = None
        _require_finite(self, v, speed, B, inertia)
        mass = v[MTOW]
        source = aero or self.spec.aero
        if source != "textbook" and self.spec.surfaces:  # AVL's stability derivatives, not the file's
            B, A = self._aero_source(source, B, rigid_body_state_matrix(speed, g), v, speed, rho, g)
        else:
            A = _state_matrix(v, speed, rho, g, inertia)
        effectors = self._effectors(B, v)
        hover = speed == 0.0
        if hover:
            u0 = hover_effort(B, mass, g, source=self.source)
        else:
            u0 = np.zeros(6)
            u0[0] = _finite_drag(
                self,
                v,
                speed,
                mass,
                g,
                speed,
                rho,
                v[f"{_WING}:surface"],
                v[f"{_WING}:span"],
                v[POLAR_CD0],
                v[POLAR_OSWALD],
            )
        cond = Condition(
            name or ("hover" if hover else f"v{speed:g}"),
            float(speed),
            rho,
            None if axes is None else tuple(axes),
        )
        default_axes = ("Z", "L", "M", "N") if self.family == "multirotor" else tuple(self.spec.cruise_axes)
        extras = {"condition": cond.name, "assumed": list(self.assumed), "configuration": self.family}
        if self.family != "multirotor":
            extras.update(wing_span_m=v[f"{_WING}:span"], mean_aerodynamic_chord_m=v[f"{_WING}:MAC:length"])
        return Vehicle(
            name=self.name,
            effectors=effectors,
            mass=mass,
            inertia=inertia,
            flight=FlightCondition(float(speed), float(rho), 0.0, g),
            A=A,
            authority_axes=cond.authority_axes(default_axes),
            u0_full=u0,
            description=self.spec.description,
            source=self.source,
            extras=extras,
            design=self,
        )

    def _aero_source(self, aero, B, A, v, speed, rho, g):
        """B's surface columns and A from another aerodynamics source (:mod:`ftsizing.model.aero`)."""
        from ftsizing.model.aero import aero_state_matrix, surface_derivatives

        d = surface_derivatives(self, v, speed=speed, density=rho, source=aero)
        B = B.copy()
        B[:, : len(self.spec.surfaces)] = d.columns
        drag = est.cruise_drag(
            v[MTOW], g, speed, rho, v[f"{_WING}:surface"], v[f"{_WING}:span"],
            v[POLAR_CD0], v[POLAR_OSWALD],
        )  # fmt: skip
        A = aero_state_matrix(A, d, mass=v[MTOW], inertia=self._inertia(v), speed=speed, drag=drag, g=g)
        return B, A

    def at_condition(self, condition: Condition, **kw) -> Vehicle:
        """The vehicle at one of the study's :class:`Condition` (density default: the design's)."""
        return self.at(
            condition.speed, air_density=condition.air_density, name=condition.name, axes=condition.axes, **kw
        )

    def _effectors(self, B, v) -> tuple[Effector, ...]:
        areas = self.surface_areas(v)
        panels = lift.panels(self.spec, v)
        out = []
        partners = lift.partners(self.spec.surfaces)
        for i, s in enumerate(self.spec.surfaces):
            panel = SURFACE_PANEL[s.type]
            out.append(
                Effector(
                    name=s.name,
                    kind="surface",
                    lower=math.radians(s.limits_deg[0]),
                    upper=math.radians(s.limits_deg[1]),
                    derivatives=B[:, i].copy(),
                    even=panels[panel].even_axes,
                    unit="deg",
                    partner=partners.get(s.name),
                    label=s.label or s.name,
                    basis=lift.surface_basis(s, areas[s.name]),
                    dynamics=_dynamics(s, "deg", "surface"),
                )
            )
        thrust, xy = self.rotor_max_thrust(v), self.rotor_positions(v)
        for j, r in enumerate(self.spec.rotors):
            i = len(self.spec.surfaces) + j
            out.append(
                Effector(
                    name=r.name,
                    kind="rotor",
                    lower=0.0,
                    upper=1.0,
                    derivatives=B[:, i].copy(),
                    unit="-",
                    label=r.label or r.name,
                    basis={
                        "role": r.role,
                        "max_thrust_N": float(thrust[r.name]),
                        "x_m": float(xy[r.name][0]),
                        "y_m": float(xy[r.name][1]),
                        "spin": r.spin,
                    },
                    dynamics=_dynamics(r, "-", "rotor"),
                )
            )
        return tuple(out)

    def _inertia(self, v) -> np.ndarray:
        keys = [INERTIA[k] for k in ("Ixx", "Iyy", "Izz")]
        if all(k in v for k in keys):
            Ixz = v.get(INERTIA["Ixz"], 0.0)
            I = np.diag([v[k] for k in keys]).astype(float)
            if Ixz:
                I[0, 2] = I[2, 0] = -Ixz
            return I
        return estimate_inertia(self, v)


# ------------------------------------------------------------ the floating-point range
def _overflow(config, v, speed) -> InputError:
    """The refusal of an estimate that left the floating-point range, blaming the input
    farthest from 1 in magnitude (the speed of the condition included)."""
    candidates = [(abs(math.log10(abs(x))), f"inputs.{n}.value", n, x) for n, x in v.items() if x]
    if speed:
        candidates.append((abs(math.log10(speed)), "conditions", "the condition's speed_m_s", speed))
    _, field, name, value = max(candidates)
    return InputError(
        f"the estimate overflows the floating-point range (infinite derivatives, effort or inertia); "
        f"{name} = {value:g} is the likeliest cause: expected the values of a real aircraft",
        source=config.source,
        field=field,
    )


def _require_finite(config, v, speed, *arrays) -> None:
    """Refuse an estimate that is not finite (None: it raised OverflowError)."""
    if any(a is None or not np.all(np.isfinite(a)) for a in arrays):
        raise _overflow(config, v, speed)


def _finite_drag(config, v, speed, *args) -> float:
    """:func:`~ftsizing.model.estimation.cruise_drag`, refused when it overflows."""
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            drag = est.cruise_drag(*args)
    except OverflowError:
        drag = math.inf
    _require_finite(config, v, speed, np.real(drag))
    return drag


def _state_matrix(v, speed, rho, g, inertia) -> np.ndarray:
    r"""The rigid body's A, with the static stability derivatives the file gives.

    .. math:: \dot q \mathrel{+}= \frac{q_\infty S \bar c\, C_{m\alpha}}{I_{yy} V}\, w,
              \qquad
              \dot r \mathrel{+}= \frac{q_\infty S b\, C_{n\beta}}{I_{zz} V}\, v

    (α = w/V, β = v/V; Nelson 1998, ch. 4-5: M_α = q S c̄ C_mα / I_yy and
    N_β = q S b C_nβ / I_zz). They are how an aircraft whose surfaces all lift in
    one ratio of Z to M (a flying wing's elevons) still holds its pitch attitude
    apart from its heave, and how one without yaw control still turns: a bank
    makes the sideslip that its winglets yaw into.
    """
    A = rigid_body_state_matrix(speed, g)
    if speed > 0:
        qS = 0.5 * rho * speed**2 * v[f"{_WING}:surface"]
        if _CM_ALPHA in v:
            A[4, 2] += qS * v[f"{_WING}:MAC:length"] * v[_CM_ALPHA] / (inertia[1, 1] * speed)
        if _CN_BETA in v:
            A[5, 1] += qS * v[f"{_WING}:span"] * v[_CN_BETA] / (inertia[2, 2] * speed)
    return A


def _torque_ratio(v, role):
    if role == "forward":
        return v[_FWD_RATIO]
    if _LIFT_TORQUE in v:
        return v[_LIFT_TORQUE] / v[_LIFT_THRUST]
    return v[_LIFT_RATIO]


# ------------------------------------------------------------ building and checks
def configuration_from_data(data: dict, source: str | None = None) -> Configuration:
    """Validate a parsed configuration file and build its :class:`Configuration`.

    Raises
    ------
    InputError
        Schema errors; missing geometry for the family; surfaces on a hover-only
        vehicle or on a multirotor; lift rotors on a fixed-wing; a hover condition
        with fewer than 4 lift rotors (Z L M N need 4).
    """
    from ftsizing.io.resources import validate

    spec = validate(ConfigurationSpec, data, source)
    values, assumed = si_inputs(spec, source)
    conds = conditions_from_specs(spec.conditions, source=source)
    _check_family(spec, values, conds, source)
    return Configuration(spec.configuration, spec.name, values, conds, assumed, spec, source)


def _need(values, names, family, source, why):
    for n in names:
        if n not in values:
            raise InputError(
                f"missing input: the {family} family needs {n} ({why})", source=source, field=f"inputs.{n}"
            )


def _check_family(spec, values, conds, source):
    fam = spec.configuration
    lift = [r for r in spec.rotors if r.role == "vtol"]
    forward = [r for r in spec.rotors if r.role == "forward"]
    hover = [c for c in conds if c.is_hover]
    if spec.surfaces and (fam == "multirotor" or len(hover) == len(conds)):
        what = "a multirotor" if fam == "multirotor" else "a hover-only vehicle (every condition at speed 0)"
        raise InputError(
            f"control surfaces on {what} carry no effort; remove them or add a condition "
            "with speed > 0 (a winged design is a quadplane or a fixed_wing)",
            source=source,
            field="surfaces",
        )
    if fam == "multirotor" and forward:
        raise InputError(
            "a multirotor has no forward propeller; use role vtol", source=source, field="rotors"
        )
    if fam == "fixed_wing" and lift:
        raise InputError(
            "a fixed_wing has no lift rotors (with them it is a quadplane)", source=source, field="rotors"
        )
    if hover and len(lift) < 4:
        raise InputError(
            f"condition {hover[0].name!r} is a hover: the axes Z L M N need at least 4 "
            f"lift rotors, the design has {len(lift)}",
            source=source,
            field="rotors",
        )
    if fam != "fixed_wing" and not lift:
        raise InputError(f"a {fam} needs lift rotors (role vtol)", source=source, field="rotors")
    _need(values, [MTOW], fam, source, "the mass")
    if lift:
        _need(values, [_LIFT_THRUST], fam, source, "the lift rotors' max thrust, eq 34-36")
        if _LIFT_TORQUE in values and _LIFT_RATIO in values:
            raise InputError(
                f"give {_LIFT_TORQUE} or {_LIFT_RATIO}, not both",
                source=source,
                field=f"inputs.{_LIFT_RATIO}",
            )
        if _LIFT_TORQUE not in values:
            _need(values, [_LIFT_RATIO], fam, source, "the reactive torque, eq 36")
        if any(r.azimuth_deg is not None and r.arm_m is None for r in lift):
            _need(values, [ARMS_LENGTH], fam, source, "rotors given by azimuth")
    if fam == "multirotor":
        return
    _need(values, _AIRFRAME, fam, source, "the wing and the drag polar")
    if not forward:
        raise InputError(f"a {fam} needs a forward propeller (role forward)", source=source, field="rotors")
    _need(values, [_FWD_THRUST, _FWD_RATIO], fam, source, "the forward propeller, eq 34-36")
    _check_tails(spec, values, source)
    _check_layout(spec, values, source)
    for i, s in enumerate(spec.surfaces):
        _check_surface(i, s, spec, values, source)


def _check_tails(spec, values, source):
    """A described tail (its area given) needs its span and arm; a canard's arm is negative."""
    for panel in ("horizontal_tail", "vertical_tail"):
        if panel_present(panel, values):
            p = PANEL_PREFIX[panel]
            _need(values, [f"{p}:{k}" for k in _TAIL_INPUTS], spec.configuration, source, f"the {panel}")


def _check_layout(spec, values, source):
    """``lifting_surfaces``: on described surfaces only; fins on the fin, dihedral elsewhere."""
    for name, entry in spec.lifting_surfaces.items():
        field = f"lifting_surfaces.{name}"
        if not panel_present(name, values):
            raise InputError(
                f"the model does not describe the {name} (give {PANEL_PREFIX[name]}:surface)",
                source=source,
                field=field,
            )
        fins = entry.fins != 1 or entry.fin_spacing_m is not None
        if name == "vertical_tail" and entry.dihedral_deg:
            raise InputError(
                "a fin stands at 90 deg: dihedral_deg is for the wing and the horizontal tail",
                source=source,
                field=f"{field}.dihedral_deg",
            )
        if name != "vertical_tail" and fins:
            raise InputError("fins and fin_spacing_m are for the vertical_tail", source=source, field=field)
        if entry.fins == 2 and entry.fin_spacing_m is None:
            raise InputError("twin fins need fin_spacing_m", source=source, field=f"{field}.fin_spacing_m")


def _check_surface(i, s, spec, values, source):
    """The surface's panel is described and its fractions lie on it (one-line errors)."""
    panel = SURFACE_PANEL[s.type]
    if not panel_present(panel, values):
        raise InputError(
            f"surface {s.name}: a {s.type} sits on the {panel}, which the model does not describe "
            f"(no {PANEL_PREFIX[panel]}:surface)",
            source=source,
            field=f"surfaces.{i}.type",
        )
    twin = panel == "vertical_tail" and lift.layout_of(spec, panel).get("fins", 1) == 2
    if panel == "vertical_tail" and s.side != "both" and not twin:
        raise InputError(
            f"surface {s.name}: a single fin is on the plane of symmetry: leave side out "
            "(right and left are the fins of twin fins)",
            source=source,
            field=f"surfaces.{i}.side",
        )
    p = lift.surface_prefix(s)
    names = [f"{p}:chord_ratio", f"{p}:span_ratio:inner", f"{p}:span_ratio:outer"]
    _need(values, names, spec.configuration, source, f"the {s.type} {s.name}")
    E, inner, outer = (values[n] for n in names)
    if not 0 < E <= 1:
        raise InputError(
            f"the {s.type}'s chord ratio c_f/c (hinge at 1 - c_f/c of the chord) must be in (0, 1], got {E}",
            source=source,
            field=f"inputs.{names[0]}",
        )
    if not 0 <= inner < 1:
        raise InputError(
            f"the {s.type}'s inner edge must lie on its panel, 0 <= inner < 1, got {inner}",
            source=source,
            field=f"inputs.{names[1]}",
        )
    if not inner < outer <= 1:
        raise InputError(
            f"the {s.type}'s outer edge must lie on its panel, beyond the inner edge ({inner}) and "
            f"at most its tip (1), got {outer}",
            source=source,
            field=f"inputs.{names[2]}",
        )
