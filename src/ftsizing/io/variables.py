"""Every FAST-OAD variable name ftsizing uses (``data:...``), with its unit and description.

One name per quantity, FAST-UAV's wherever FAST-UAV has the quantity (FAST-UAV
0.2: ``data:weight:mtow``, ``data:geometry:wing:surface``,
``data:geometry:tail:horizontal:surface``, ``data:geometry:arms:length``...), and
ftsizing's own, in FAST-OAD's ``data:`` tree, for what FAST-UAV lacks (control
surfaces, control effectiveness, sizing factors, fault-tolerance margins).

Each name is a module constant (a ``str``, what ``add_input`` and ``promotes``
take) and a :class:`Variable` record of :data:`VARIABLES` (name, OpenMDAO units,
description). The names of an effector group (the ailerons, the VTOL rotors...)
are built from its prefixes in :data:`EFFECTOR_GROUPS` by
:func:`group_variables`. ``plugin/models/variable_descriptions.txt``, which
FAST-OAD reads, is written from this module by
:func:`variable_descriptions_text` (``python tools/make_variable_docs.py``).

Names that changed keep working in a scenario for one release:
:data:`RENAMED` maps each old name to its new one (:mod:`ftsizing.model.upgrade`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ftsizing.io.units import si_units

__all__ = [
    "EFFECTOR_GROUPS",
    "RENAMED",
    "VARIABLES",
    "Variable",
    "describe",
    "group_variables",
    "units_of",
    "variable_descriptions_text",
]


@dataclass(frozen=True)
class Variable:
    """One FAST-OAD variable.

    Attributes
    ----------
    name : str
        FAST-OAD name (``data:weight:mtow``).
    units : str or None
        OpenMDAO units (``kg``, ``m**2``); None: dimensionless, or per effector
        (limits and effectiveness, whose unit is each effector's own).
    desc : str
        What the variable is, with the equation of the sizing paper (Pollet et al.
        2023) that defines it.
    """

    name: str
    units: str | None
    desc: str


#: FAST-OAD name -> its :class:`Variable`, for every fixed name below.
VARIABLES: dict[str, Variable] = {}


def _var(name: str, units: str | None, desc: str) -> str:
    """Record ``name`` in :data:`VARIABLES` and return it."""
    if name in VARIABLES:
        raise ValueError(f"{name} is declared twice")
    VARIABLES[name] = Variable(name, units, desc)
    return name


# ------------------------------------------------------------------- FAST-UAV's names
MTOW = _var(
    "data:weight:mtow",
    "kg",
    "maximum takeoff weight (the sizing loop's: fixed mass plus the masses of the fault-tolerant effectors)",
)
WING = "data:geometry:wing"
HORIZONTAL_TAIL = "data:geometry:tail:horizontal"
VERTICAL_TAIL = "data:geometry:tail:vertical"
WING_AREA = _var(f"{WING}:surface", "m**2", "wing reference area")
SPAN = _var(f"{WING}:span", "m", "wing span")
WING_MAC = _var(f"{WING}:MAC:length", "m", "wing mean aerodynamic chord")
HORIZONTAL_TAIL_AREA = _var(f"{HORIZONTAL_TAIL}:surface", "m**2", "horizontal tail area")
VERTICAL_TAIL_AREA = _var(f"{VERTICAL_TAIL}:surface", "m**2", "vertical tail area")
#: FAST-UAV's drag polar: parasitic drag coefficient and Oswald efficiency (inputs of a
#: configuration model).
POLAR_CD0 = _var("data:aerodynamics:CD0", None, "parasitic drag coefficient (cruise)")
POLAR_OSWALD = _var("data:aerodynamics:CDi:e", None, "Oswald efficiency factor")
ARMS_LENGTH = _var(
    "data:geometry:arms:length",
    "m",
    "multirotor arm length: every rotor of the multirotor group moves radially with it",
)
ARMS_NUMBER = _var("data:geometry:arms:number", None, "number of multirotor arms")
ARMS_MASS = _var(
    "data:weight:airframe:arms:mass",
    "kg",
    "mass of the lift-rotor arms (tubes sized on the rotor thrust bending moment)",
)
#: The (lift) rotors' propeller, multirotor and hybrid alike, and the hybrid's pusher.
LIFT_PROPELLER = "data:propulsion:multirotor:propeller"
PUSHER_PROPELLER = "data:propulsion:fixedwing:propeller"
PROP_NUMBER = _var(f"{LIFT_PROPELLER}:number", None, "number of lift propellers")
LIFT_THRUST = _var(f"{LIFT_PROPELLER}:thrust:takeoff", "N", "max thrust of one lift rotor")
LIFT_TORQUE = _var(f"{LIFT_PROPELLER}:torque:takeoff", "N*m", "torque of one lift rotor at max thrust")
PUSHER_THRUST = _var(f"{PUSHER_PROPELLER}:thrust:climb", "N", "pusher thrust at its sizing point (climb)")
PUSHER_TORQUE = _var(f"{PUSHER_PROPELLER}:torque:climb", "N*m", "pusher torque at climb thrust")
PROP_Y = _var("data:geometry:multirotor:propeller:y", "m", "lift rotors' y")
PROP_XF = _var("data:geometry:multirotor:propeller:x:front", "m", "front lift rotors' x from the nose")
PROP_XR = _var("data:geometry:multirotor:propeller:x:rear", "m", "rear lift rotors' x from the nose")
COG_X = _var("data:stability:CoG:x", "m", "centre of gravity, from the nose")
#: FAST-UAV's input for non-modelled parts, which its MTOW sums.
MISC_MASS = _var("data:weight:misc:mass", "kg", "mass of the parts FAST-UAV does not model")
WING_LAMBDA = _var(f"{WING}:lambda", None, "wing taper ratio, default 1")
#: FAST-UAV's mission inputs (not ``data:``): cruise speed and altitude, ISA offset.
CRUISE_SPEED = _var("mission:sizing:main_route:cruise:speed:fixedwing", "m/s", "cruise speed")
CRUISE_ALTITUDE = _var("mission:sizing:main_route:cruise:altitude", "m", "cruise altitude")
TAKEOFF_ALTITUDE = _var("mission:sizing:main_route:takeoff:altitude", "m", "takeoff altitude")
DISA = _var("mission:sizing:dISA", "K", "temperature offset from ISA")
#: The hybrid's continuous FAST-UAV inputs the hybrid adapter reads: name -> (units,
#: description).
FASTUAV_INPUTS = {
    n: (VARIABLES[n].units, VARIABLES[n].desc)
    for n in (
        WING_AREA,
        SPAN,
        WING_MAC,
        _var(f"{WING}:MAC:LE:x", "m", "wing MAC leading edge, from the nose"),
        _var(f"{WING}:root:chord", "m", "wing root chord"),
        _var(f"{WING}:tip:chord", "m", "wing tip chord"),
        *(
            n
            for t, what in ((HORIZONTAL_TAIL, "horizontal"), (VERTICAL_TAIL, "vertical"))
            for n in (
                f"{t}:surface",
                _var(f"{t}:span", "m", f"{what} tail span along its panels (fin: height)"),
                _var(
                    f"{t}:arm",
                    "m",
                    f"{what} tail arm: FAST-UAV's from the wing's aerodynamic centre, "
                    "a configuration model's from the CG, positive aft",
                ),
                _var(f"{t}:lambda", None, f"{what} tail taper ratio, default 1"),
            )
        ),
        PROP_Y,
        PROP_XF,
        PROP_XR,
        COG_X,
        LIFT_THRUST,
        LIFT_TORQUE,
        PUSHER_THRUST,
        PUSHER_TORQUE,
        POLAR_CD0,
        POLAR_OSWALD,
        MTOW,
        CRUISE_SPEED,
        CRUISE_ALTITUDE,
        DISA,
    )
}

# ------------------------------------------------------------------ the loop's weights
FIXED_MASS = _var(
    "data:weight:aircraft:fixed_mass",
    "kg",
    "mass not resized by the fault-tolerant sizing (structure, battery, avionics, payload), calibrated so "
    "that the initial design weighs the vehicle's mass",
)
EFFECTORS_MASS = _var(
    "data:weight:effectors:mass",
    "kg",
    "total mass of the control effectors sized by K_max (rotors, control surfaces and servos)",
)
MTOW_ESTIMATE = _var(
    "data:weight:mtow_ftsizing", "kg", "MTOW ftsizing's own mass boxes give (when MTOW is an input)"
)
_R = "data:weight:propulsion:rotor:reference"
#: Prefix of the control surfaces' masses (FAST-OAD's flight controls).
FLIGHT_CONTROLS_WEIGHT = _S = "data:weight:flight_controls"
#: mass_model key -> FAST-OAD name of the scaling-law reference (mass.py).
ROTOR_REF = {
    "max_thrust_N": _var(
        f"{_R}:max_thrust", "N", "max thrust of the reference propulsion unit of the scaling laws"
    ),
    "propeller_kg": _var(
        f"{_R}:propeller_mass",
        "kg",
        "propeller mass of the reference propulsion unit (mass scales with diameter cubed)",
    ),
    "motor_kg": _var(
        f"{_R}:motor_mass",
        "kg",
        "motor mass of the reference propulsion unit (mass scales with torque to the power 3/3.5)",
    ),
    "esc_kg": _var(
        f"{_R}:esc_mass", "kg", "ESC mass of the reference propulsion unit (mass scales with power)"
    ),
}
SURFACE_REF = {
    "areal_density_kg_m2": _var(
        f"{_S}:areal_density", "kg/m**2", "mass per unit area of a control-surface panel"
    ),
    "servo_kg": _var(f"{_S}:servo:reference:mass", "kg", "mass of the reference servo of the scaling law"),
    "servo_area_m2": _var(
        f"{_S}:servo:reference:area", "m**2", "control-surface area the reference servo actuates"
    ),
}

# ------------------------------------------------------- flight condition, drag polar
SPEED = _var(
    "data:mission:cruise:speed", "m/s", "cruise airspeed of the reference flight condition (eq 37: v_air)"
)
DENSITY = _var("data:mission:cruise:air_density", "kg/m**3", "air density of the reference flight condition")
CD0 = _var(
    "data:aerodynamics:aircraft:cruise:CD0",
    None,
    "parasitic drag coefficient, calibrated so that the initial design's drag is the vehicle's nominal "
    "effort",
)
OSWALD = _var("data:aerodynamics:wing:oswald_efficiency", None, "Oswald span efficiency of the induced drag")
CL = _var("data:aerodynamics:aircraft:cruise:CL", None, "lift coefficient in level cruise, m g / (q S)")
DRAG = _var(
    "data:aerodynamics:aircraft:cruise:drag",
    "N",
    "drag in level cruise, parasitic plus induced: the X effort the effectors hold (eq 11)",
)

#: Prefix of a variable that depends on the flight condition -> where the condition's
#: key goes in the multipoint loop (``data:control:hover:effectiveness:linear``).
CONDITION_PREFIXES = (
    ("data:mission:cruise:", "data:mission:{c}:"),
    ("data:aerodynamics:aircraft:cruise:", "data:aerodynamics:aircraft:{c}:"),
    ("data:control:", "data:control:{c}:"),
    ("data:sizing:cases:", "data:sizing:{c}:cases:"),
)

# ---------------------------------------------------------------- the linear model
BL = _var(
    "data:control:effectiveness:linear",
    None,
    "linear control effectiveness B_l on X Y Z L M N, one column per effector (eq 40-41), SI per input unit",
)
BNL = _var(
    "data:control:effectiveness:even",
    None,
    "even-term (drag, |delta|) control effectiveness B_nl on X Y Z L M N (eq 40, 42), SI per input unit",
)
LOWER = _var(
    "data:control:limits:lower", None, "lower input limit of each effector, SI (rad, thrust setting)"
)
UPPER = _var(
    "data:control:limits:upper", None, "upper input limit of each effector, SI (rad, thrust setting)"
)
U0 = _var(
    "data:control:nominal_effort",
    None,
    "nominal effort u0 on X Y Z L M N the effectors hold at equilibrium (eq 11)",
)
TRIM = _var("data:control:nominal_trim", None, "trimmed nominal inputs delta0 (eq 48)")
#: The calibrated coefficients C of eq 34-37 (derivative = C · physical basis), fixed once
#: at the vehicle's own condition; each condition's effectiveness box reads its own copy.
COEFFICIENTS = _var(
    "data:control:calibration:coefficients",
    None,
    "calibrated coefficients C of eq 34-37 (derivative = C times the physical basis), one per derivative",
)

# --------------------------------------------------------------- XACAI and the sizing
RHO_REF = _var(
    "data:control:xacai:reference",
    None,
    "reference XACAI rho_ref: nominal index of the reference effectors (eq 51, Table 5)",
)
REQUIRED = _var(
    "data:control:xacai:required", None, "authority requirement of the sizing, alpha rho_ref (eq 51)"
)
AS_SIZED = _var(
    "data:control:xacai:as_sized", None, "XACAI of each failure case with the initial sizing, K = I (eq 43)"
)
MAX_RESIZED = _var(
    "data:control:xacai:max_resized", None, "largest XACAI of each failure case within 1 <= K <= k_cap"
)
SIZABLE = _var(
    "data:control:xacai:potentially_controllable",
    None,
    "per failure case: 1 where the screening (max XACAI >= alpha_min rho_ref) passed and the case is sized, "
    "else 0",
)
K_CASES = _var("data:sizing:cases:K", None, "sizing factors of each failure case, one row per case (eq 52)")
DELTA_CASES = _var(
    "data:sizing:cases:delta0", None, "trimmed inputs of each failure case, one row per case (eq 52), SI"
)
RESIDUAL = _var("data:sizing:cases:residual", None, "equilibrium residual of each case's sizing allocation")
STATUS = _var(
    "data:sizing:cases:status",
    None,
    "status code of each case's sizing allocation: 0 optimal, 1 unbalanced, 2 infeasible, 3 failed, 4 not "
    "sized",
)
#: 1 where the case's sizing met its requirement (status optimal or unbalanced), else 0.
#: Numeric, not discrete: FAST-OAD's variable lists cannot merge connected string lists.
SOLVED = _var(
    "data:sizing:cases:solved",
    None,
    "per failure case: 1 where its sizing met the requirement (optimal or unbalanced)",
)
K_MAX = _var(
    "data:sizing:K_max", None, "maximum sizing factor of each effector over the failure cases (eq 53)"
)
DRIVER = _var(
    "data:sizing:K_max_driver",
    None,
    "index (scenario order, from 0) of the failure case that sets each effector's K_max; -1 when K_max = 1",
)
DRIVING_CONDITION = _var(
    "data:sizing:K_max_driving_condition",
    None,
    "index of the flight condition whose failure case sets each effector's K_max (-1: K_max = 1)",
)
DRIVING_CASE = _var(
    "data:sizing:K_max_driving_case",
    None,
    "index of the failure case that sets each effector's K_max (-1: K_max = 1)",
)
UNMET = _var(
    "data:sizing:unmet_cases",
    None,
    "number of (condition, failure case) pairs whose sizing did not meet the requirement (they do not drive "
    "K_max)",
)
MET = _var(
    "data:sizing:met_cases",
    None,
    "number of (condition, failure case) pairs sized to the requirement; 0: the design is not fault tolerant",
)

# ----------------------------------------------------------------------- the rank box
RANK_MARGIN = _var(
    "data:control:rank:margin",
    None,
    "PBH rank margin of each failure case on A' (eq 17-18) after convergence",
)
RANK = _var("data:control:rank:value", None, "smallest PBH rank of each failure case")
RANK_FULL = _var(
    "data:control:rank:full",
    None,
    "per failure case: 1 where the controllability matrix has full rank, else 0",
)
CONTROLLABLE = _var(
    "data:control:controllable",
    None,
    "per failure case: 1 where the rank is full and the authority requirement met (eq 32, 51), else 0",
)

# ------------------------------------------------------ the constraint form of the loop
INDEX = _var(
    "data:fault_tolerance:index",
    None,
    "authority index of every failure case at K = 1 (the exact index: radius of the largest ball about u0' "
    "in the attainable set of eq 33)",
)
MARGIN = _var(
    "data:fault_tolerance:margin",
    None,
    "per failure case: index - alpha rho_ref (eq 51); >= 0 where the case holds",
)
RELATIVE = _var("data:fault_tolerance:margin:relative", None, "per failure case: margin / rho_ref")
KS = _var(
    "data:fault_tolerance:margin:ks",
    None,
    "KS lower bound of the smallest margin / rho_ref over the constrained cases",
)
TOLERATED = _var("data:fault_tolerance:tolerated", None, "number of failure cases whose margin is >= 0")
CONSTRAINED = _var(
    "data:fault_tolerance:constrained",
    None,
    "1 for the failure cases the constraints cover (screened at the initial design), else 0",
)
REFERENCE = _var(
    "data:fault_tolerance:reference", None, "reference authority index rho_ref (nominal, reference effectors)"
)
#: Prefix of an effector group's required ratio (:func:`group_variables`).
REQUIRED_RATIO = "data:fault_tolerance:required_ratio"

# ------------------------------------------------------- airframe trade (arm_structure)
ARMS_DIAMETER = _var(
    "data:geometry:vtol:rotor:arm_diameter", "m", "outer diameter of each lift-rotor arm tube"
)
ARMS_ARM_LENGTH = _var(
    "data:geometry:vtol:rotor:arm_length", "m", "length of each lift-rotor arm, sqrt(x^2 + y^2)"
)
TAILS_MASS = _var(
    "data:weight:airframe:tails:structure_mass", "kg", "tail structure mass (control surfaces excluded)"
)
BATTERY_MASS = _var(
    "data:weight:propulsion:battery:cruise_mass", "kg", "battery mass for the cruise range at the cruise drag"
)
ARM_DENSITY = _var("data:structure:arms:material:density", "kg/m**3", "arm tube density (CFRP)")
ARM_STRESS = _var(
    "data:structure:arms:material:allowable_stress", "Pa", "allowable bending stress, safety factor included"
)
ARM_DIAMETER_RATIO = _var(
    "data:structure:arms:diameter_ratio", None, "inner over outer diameter of the arm tubes"
)
SKIN_FRICTION = _var("data:aerodynamics:skin_friction_coefficient", None, "turbulent flat-plate C_f")
ARMS_FORM_FACTOR = _var("data:aerodynamics:arms:form_factor", None, "form factor FF of the arm tubes")
TAILS_FORM_FACTOR = _var("data:aerodynamics:tails:form_factor", None, "form factor FF of the tails")
CRUISE_RANGE = _var("data:mission:cruise:range", "m", "cruise range the battery is sized for")
CRUISE_EFFICIENCY = _var("data:propulsion:cruise:efficiency", None, "battery-to-thrust power efficiency")
SPECIFIC_ENERGY = _var("data:propulsion:battery:specific_energy", "J/kg", "battery specific energy")
TAILS_AREAL_DENSITY = _var(
    "data:weight:airframe:tails:areal_density", "kg/m**2", "tail structure per unit area"
)

# --------------------------------------------- the FAST-UAV adapters' own (plugin/fastuav)
#: Prefix of the variables ftsizing adds to a FAST-UAV multirotor design.
FT_MULTIROTOR = "data:fault_tolerance:multirotor:hover"
#: Prefix of the variables ftsizing adds to a FAST-UAV hybrid design.
FT_HYBRID = "data:fault_tolerance:hybrid"
#: Prefix of the variables ftsizing adds to a FAST-UAV fixed-wing design.
FT_FIXEDWING = "data:fault_tolerance:fixedwing"
MULTIROTOR_SPIN = _var(f"{FT_MULTIROTOR}:propeller:spin", None, "spin direction (+1 or -1) of each rotor")
MULTIROTOR_ALPHA = _var(f"{FT_MULTIROTOR}:requirement:alpha", None, "authority requirement alpha (eq 51)")
HYBRID_ALPHA = _var(f"{FT_HYBRID}:requirement:alpha", None, "authority requirement alpha (eq 51)")
CRUISE_AIR_DENSITY = _var(f"{FT_HYBRID}:cruise:air_density", "kg/m**3", "cruise air density")
SERVO_MASS = _var(f"{FT_HYBRID}:control_surfaces:servo:mass", "kg", "servo mass of each control surface")
SURFACE_AREAL_MASS = _var(f"{FT_HYBRID}:control_surfaces:areal_mass", "kg/m**2", "control-surface areal mass")
OTHER_MISC = _var(f"{FT_HYBRID}:misc:mass:other", "kg", "the user's misc mass, control surfaces excluded")
TAIL_EFFICIENCY = _var(
    "data:aerodynamics:tail:efficiency", None, "tail dynamic-pressure ratio eta, default 0.9 (Nelson)"
)
GRAVITY = _var("data:environment:gravity", "m/s**2", "gravity, default 9.80665 m/s**2")
AIR_DENSITY = _var("data:environment:air_density", "kg/m**3", "air density, default 1.225 kg/m**3")
INERTIA = {
    k: _var(f"data:weight:inertia:{k}", "kg*m**2", f"moment of inertia {k} about the CG")
    for k in ("Ixx", "Iyy", "Izz", "Ixz")
}
#: Branches of the design inputs (a configuration model's ``inputs:``).
WEIGHT, ENVIRONMENT = "data:weight", "data:environment"
FUSELAGE, BODY, ARMS = "data:geometry:fuselage", "data:geometry:body", "data:geometry:arms"
#: A control surface's chord and span ratios on its lifting surface: suffixes of its prefix.
CHORD_RATIO, SPAN_RATIO_INNER, SPAN_RATIO_OUTER = "chord_ratio", "span_ratio:inner", "span_ratio:outer"

# ------------------------------------------------- a configuration model's inputs
#: Lifting surface (key of a configuration's ``lifting_surfaces``) -> the prefix of its inputs.
LIFTING_SURFACE_PREFIX = {"wing": WING, "horizontal_tail": HORIZONTAL_TAIL, "vertical_tail": VERTICAL_TAIL}
#: Control-surface type -> the lifting surface that carries it.
CONTROL_SURFACE_PANEL = {
    "aileron": "wing",
    "elevon": "wing",
    "flaperon": "wing",
    "elevator": "horizontal_tail",
    "ruddervator": "horizontal_tail",
    "rudder": "vertical_tail",
}
#: Prefix of the masses of one lift propulsion unit (propeller, motor, ESC).
LIFT_UNIT_WEIGHT = _W = "data:weight:propulsion:multirotor"
#: The forward propeller's max thrust and reactive torque over thrust (configuration models).
PUSHER_MAX_THRUST = f"{PUSHER_PROPELLER}:thrust:max"
PUSHER_TORQUE_RATIO = f"{PUSHER_PROPELLER}:torque_to_thrust"
LIFT_TORQUE_RATIO = f"{LIFT_PROPELLER}:torque_to_thrust"
CM_ALPHA = "data:aerodynamics:aircraft:cruise:CmAlpha"
CN_BETA = "data:aerodynamics:aircraft:cruise:CnBeta"
BODY_RADIUS = f"{BODY}:radius"
FUSELAGE_LENGTH = f"{FUSELAGE}:length"
WING_ARM = f"{WING}:arm"
#: The inputs a configuration model reads (``inputs:`` of a model file): name ->
#: (quantity, description). ``(ftsizing)`` marks names FAST-UAV does not have.
DESIGN_INPUTS: dict[str, tuple[str, str]] = {
    MTOW: ("mass", "maximum take-off weight"),
    GRAVITY: ("acceleration", "(ftsizing) gravity, default 9.80665 m/s**2"),
    AIR_DENSITY: ("density", "(ftsizing) air density, default 1.225 kg/m**3"),
    **{
        INERTIA[k]: ("inertia", f"(ftsizing) moment of inertia {k} about the CG")
        for k in ("Ixx", "Iyy", "Izz", "Ixz")
    },
    LIFT_THRUST: ("force", "max thrust of one lift rotor"),
    LIFT_TORQUE: ("torque", "torque of one lift rotor at max thrust"),
    LIFT_TORQUE_RATIO: ("length", "(ftsizing) reactive torque over thrust C_Q D / C_T"),
    PUSHER_MAX_THRUST: ("force", "(ftsizing) max thrust of the forward propeller"),
    PUSHER_TORQUE_RATIO: ("length", "(ftsizing) forward propeller's C_Q D / C_T"),
    ARMS_LENGTH: ("length", "multirotor arm length (rotor distance from the CG)"),
    BODY_RADIUS: ("length", "(ftsizing) radius of the central body (inertia estimate)"),
    FUSELAGE_LENGTH: ("length", "fuselage length (inertia estimate)"),
    f"{_W}:propeller:mass": ("mass", "mass of one lift propeller"),
    f"{_W}:motor:mass": ("mass", "mass of one lift motor"),
    f"{_W}:esc:mass": ("mass", "mass of one lift ESC"),
    ARMS_MASS: ("mass", "mass of all the arms"),
    WING_AREA: ("area", "wing reference area"),
    SPAN: ("length", "wing span"),
    WING_MAC: ("length", "wing mean aerodynamic chord"),
    WING_LAMBDA: ("dimensionless", "wing taper ratio, default 1"),
    POLAR_CD0: ("dimensionless", "parasitic drag coefficient (cruise)"),
    POLAR_OSWALD: ("dimensionless", "Oswald efficiency factor"),
    CM_ALPHA: (
        "dimensionless",
        "(ftsizing) static pitch stability C_mα per rad (< 0: stable), in the state matrix; "
        "default: none, the rigid body alone",
    ),
    CN_BETA: (
        "dimensionless",
        "(ftsizing) directional (weathercock) stability C_nβ per rad (> 0: stable), in the "
        "state matrix; default: none, the rigid body alone",
    ),
    TAIL_EFFICIENCY: ("dimensionless", "(ftsizing) tail dynamic-pressure ratio eta, default 0.9 (Nelson)"),
    **{
        f"{t}:{k}": (q, f"{name} tail {d}")
        for t, name in ((HORIZONTAL_TAIL, "horizontal"), (VERTICAL_TAIL, "vertical"))
        for k, q, d in (
            ("surface", "area", "area (twin fins: of each fin)"),
            ("span", "length", "span along its panels (fin: height)"),
            ("arm", "length", "arm, CG to the tail's aerodynamic centre, positive aft (canard: < 0)"),
            ("lambda", "dimensionless", "taper ratio, default 1"),
        )
    },
    WING_ARM: (
        "length",
        "(ftsizing) CG to the wing's aerodynamic centre, positive aft (a flying wing's static "
        "margin times its MAC); default 0, the AC at the CG",
    ),
    **{
        f"{t}:tip:quarter_chord:x:local": (
            "length",
            f"(ftsizing) {name}: how far the tip's quarter-chord point lies behind the root's "
            "(sweep, s tan Λc/4); default 0",
        )
        for t, name in ((WING, "wing"), (HORIZONTAL_TAIL, "horizontal tail"), (VERTICAL_TAIL, "fin"))
    },
    **{
        f"{LIFTING_SURFACE_PREFIX[panel]}:{kind}:{k}": ("dimensionless", f"(ftsizing) {kind}: {d}")
        for kind, panel in CONTROL_SURFACE_PANEL.items()
        for k, d in (
            (CHORD_RATIO, "surface chord over local chord c_f/c (hinge at 1 - c_f/c), in (0, 1]"),
            (SPAN_RATIO_INNER, "inner edge over the panel's span"),
            (SPAN_RATIO_OUTER, "outer edge over the panel's span"),
        )
    },
}
#: Defaults of a configuration model's optional inputs (reported as assumed when the file
#: leaves them out).
DESIGN_DEFAULTS = {
    GRAVITY: 9.80665,
    AIR_DENSITY: 1.225,
    WING_LAMBDA: 1.0,
    f"{HORIZONTAL_TAIL}:lambda": 1.0,
    f"{VERTICAL_TAIL}:lambda": 1.0,
    TAIL_EFFICIENCY: 0.9,
}
for _name, (_quantity, _desc) in DESIGN_INPUTS.items():  # the design inputs are variables too
    if _name not in VARIABLES:
        _var(_name, si_units(_quantity), _desc.removeprefix("(ftsizing) "))

# ------------------------------------------------------------------- effector groups
#: Effector group -> (kind, prefix of its effectors, prefix of its parent -- surfaces: the
#: lifting surface, rotors: the propulsion system -- and prefix of its rotors' geometry).
EFFECTOR_GROUPS: dict[str, tuple[str, str, str, str | None]] = {
    "aileron": ("surface", f"{WING}:aileron", WING, None),
    "elevator": ("surface", f"{HORIZONTAL_TAIL}:elevator", HORIZONTAL_TAIL, None),
    "rudder": ("surface", f"{VERTICAL_TAIL}:rudder", VERTICAL_TAIL, None),
    "forward_rotor": (
        "rotor",
        "data:propulsion:forward:rotor",
        "data:propulsion:forward",
        "data:geometry:forward:rotor",
    ),
    "vtol_rotor": ("rotor", "data:propulsion:vtol:rotor", "data:propulsion:vtol", "data:geometry:vtol:rotor"),
    "multirotor_rotor": (
        "rotor",
        "data:propulsion:multirotor:rotor",
        "data:propulsion:multirotor",
        "data:geometry:multirotor:rotor",
    ),
}
#: The lifting surface (key of a configuration's ``lifting_surfaces``) a parent prefix names.
LIFTING_SURFACE_OF = {prefix: name for name, prefix in LIFTING_SURFACE_PREFIX.items()}
#: Area of each lifting surface (a surface group's parent area).
PARENT_AREA = {WING: WING_AREA, HORIZONTAL_TAIL: HORIZONTAL_TAIL_AREA, VERTICAL_TAIL: VERTICAL_TAIL_AREA}
#: Groups whose rotors move radially with one arm length (:data:`ARMS_LENGTH`).
RADIAL_GROUPS = frozenset({"multirotor_rotor"})
_WORDS = {
    "aileron": "aileron",
    "elevator": "elevator",
    "rudder": "rudder",
    "forward_rotor": "forward rotor",
    "vtol_rotor": "VTOL rotor",
    "multirotor_rotor": "multirotor rotor",
}


def group_variables(group: str) -> tuple[Variable, ...]:
    """The FAST-OAD variables of the effector group ``group`` (a key of :data:`EFFECTOR_GROUPS`).

    Surfaces: initial area, area (K_max applied, eq 53), area ratio, mass, required
    ratio. Rotors: initial max thrust (T/W × MTOW g / n), max thrust, thrust-to-weight
    ratio, arms and positions (eq 34-35), mass, required ratio.
    """
    kind, prefix, parent, geometry = EFFECTOR_GROUPS[group]
    w = _WORDS[group]
    ratio_what = "area ratio" if kind == "surface" else "T/W"
    required = (
        Variable(
            f"{REQUIRED_RATIO}:{group}",
            None,
            f"{w}: {ratio_what} at which every constrained failure case holds, the other groups unchanged",
        ),
        Variable(
            f"{REQUIRED_RATIO}_met:{group}",
            None,
            f"{w}: 1 if that ratio is within k_cap times the current one, else 0",
        ),
    )
    if kind == "surface":
        return (
            Variable(f"{prefix}:initial_area", "m**2", f"area of each {w} of the initial sizing (K = 1)"),
            Variable(
                f"{prefix}:area",
                "m**2",
                f"area of each {w} of the fault-tolerant sizing: K_max times the initial area",
            ),
            Variable(f"{prefix}:area_ratio", None, f"area of one {w} over its lifting surface's area"),
            Variable(
                f"{_S}:{group}:mass", "kg", f"mass of each {w} (panel and servo) at its fault-tolerant area"
            ),
            *required,
        )
    arms = (
        (Variable(ARMS_LENGTH, "m", VARIABLES[ARMS_LENGTH].desc),)
        if group in RADIAL_GROUPS
        else tuple(
            Variable(
                f"{geometry}:{a}_arm",
                "m",
                f"{d} of the {w}s from the centre of gravity"
                if a == "x"
                else f"{d} of the {w}s from the symmetry plane",
            )
            for a, d in (("x", "longitudinal distance"), ("y", "lateral distance"))
        )
    )
    return (
        Variable(
            f"{prefix}:initial_max_thrust",
            "N",
            f"max thrust of each {w} of the initial sizing (K = 1): "
            "T/W times MTOW times g over the number of rotors",
        ),
        Variable(
            f"{prefix}:max_thrust",
            "N",
            f"max thrust of each {w} of the fault-tolerant sizing: K_max times the initial max thrust",
        ),
        Variable(f"{parent}:thrust_to_weight", None, f"thrust-to-weight ratio of the {w}s, all together"),
        *arms,
        Variable(f"{geometry}:x", "m", f"longitudinal position of each {w}, body axes (eq 35)"),
        Variable(f"{geometry}:y", "m", f"lateral position of each {w}, body axes (eq 34)"),
        Variable(
            f"data:weight:{parent.removeprefix('data:')}:rotor:mass",
            "kg",
            f"mass of each {w} (propeller, motor, ESC) at its fault-tolerant max thrust",
        ),
        *required,
    )


def describe(name: str) -> Variable:
    """The :class:`Variable` of a fixed or effector-group name, or of a multipoint copy.

    Raises
    ------
    KeyError
        ``name`` is not one of ftsizing's variables.
    """
    if name in VARIABLES:
        return VARIABLES[name]
    for group in EFFECTOR_GROUPS:
        for v in group_variables(group):
            if v.name == name:
                return v
    one_point = _one_point_name(name)
    if one_point is not None:
        return describe(one_point)
    raise KeyError(name)


def _one_point_name(name: str) -> str | None:
    """The one-point name of a multipoint copy (``data:control:hover:nominal_effort``), or None."""
    for one, many in CONDITION_PREFIXES:
        head, _, tail = many.partition("{c}")
        if name.startswith(head) and tail in name[len(head) :]:
            key, _, rest = name[len(head) :].partition(tail)
            if key and ":" not in key and (one + rest) in VARIABLES:
                return one + rest
    return None


def units_of(name: str) -> str | None:
    """OpenMDAO units of the variable ``name`` (:func:`describe`)."""
    return describe(name).units


#: Old name -> new name of the variables renamed to FAST-UAV's (one naming dialect).
RENAMED = {
    "data:weight:aircraft:MTOW": MTOW,
    "data:weight:aircraft:MTOW_ftsizing": MTOW_ESTIMATE,
    "data:geometry:wing:area": WING_AREA,
    "data:geometry:horizontal_tail:area": HORIZONTAL_TAIL_AREA,
    "data:geometry:vertical_tail:area": VERTICAL_TAIL_AREA,
    **{
        f"data:geometry:{old}:{surface}:{what}": f"{new}:{surface}:{what}"
        for old, new, surface in (
            ("horizontal_tail", HORIZONTAL_TAIL, "elevator"),
            ("vertical_tail", VERTICAL_TAIL, "rudder"),
        )
        for what in ("initial_area", "area", "area_ratio")
    },
}


def variable_descriptions_text() -> str:
    """The text of ``plugin/models/variable_descriptions.txt`` (FAST-OAD's ``name || description``).

    Every fixed variable, then every effector group's, each name once.
    """
    lines = [
        "# Variables of the ftsizing systems (sizing paper: Pollet et al. 2023, Fig. 2 and eqs 34-53).",
        "# Generated from ftsizing.io.variables by tools/make_variable_docs.py: do not edit.",
        "# One line per variable: name || description.",
    ]
    seen = set()
    for v in (*VARIABLES.values(), *(v for g in EFFECTOR_GROUPS for v in group_variables(g))):
        if v.name not in seen:
            seen.add(v.name)
            lines.append(f"{v.name} || {v.desc}")
    return "\n".join(lines) + "\n"
