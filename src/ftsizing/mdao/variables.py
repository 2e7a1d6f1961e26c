"""FAST-OAD variable names shared by several XDSM boxes (``data:...``, SI units)."""

#: Name of the input/output holding K_max (eq 53), shared by several boxes.
K_MAX = "data:sizing:K_max"
MTOW = "data:weight:aircraft:MTOW"
BL = "data:control:effectiveness:linear"
BNL = "data:control:effectiveness:even"
LOWER = "data:control:limits:lower"
UPPER = "data:control:limits:upper"
U0 = "data:control:nominal_effort"
RHO_REF = "data:control:xacai:reference"
SIZABLE = "data:control:xacai:potentially_controllable"
K_CASES = "data:sizing:cases:K"
DELTA_CASES = "data:sizing:cases:delta0"
STATUS = "data:sizing:cases:status"
#: 1 where the case's sizing met its requirement (status optimal or unbalanced), else 0.
#: Numeric, not discrete: FAST-OAD's variable lists cannot merge connected string lists.
SOLVED = "data:sizing:cases:solved"
SPEED = "data:mission:cruise:speed"
#: The calibrated coefficients C of eq 34-37 (derivative = C · physical basis), fixed once
#: at the vehicle's own condition; each condition's effectiveness box reads its own copy.
COEFFICIENTS = "data:control:calibration:coefficients"
DENSITY = "data:mission:cruise:air_density"

# effector masses and their scaling-law references (mass.py)
EFFECTORS_MASS = "data:weight:effectors:mass"
FIXED_MASS = "data:weight:aircraft:fixed_mass"
_R = "data:weight:propulsion:rotor:reference"
ROTOR_REF = {
    "max_thrust_N": (f"{_R}:max_thrust", "N"),
    "propeller_kg": (f"{_R}:propeller_mass", "kg"),
    "motor_kg": (f"{_R}:motor_mass", "kg"),
    "esc_kg": (f"{_R}:esc_mass", "kg"),
}
#: Description of each scaling-law reference input (mass.py), by its mass_model key.
REFERENCE_DESC = {
    "max_thrust_N": "max thrust of the reference rotor unit of the scaling laws",
    "propeller_kg": "propeller mass of the reference rotor unit",
    "motor_kg": "motor mass of the reference rotor unit",
    "esc_kg": "ESC mass of the reference rotor unit",
    "areal_density_kg_m2": "areal density of a control-surface panel",
    "servo_kg": "mass of the reference servo",
    "servo_area_m2": "surface area the reference servo moves",
}
_S = "data:weight:flight_controls"
SURFACE_REF = {
    "areal_density_kg_m2": (f"{_S}:areal_density", "kg/m**2"),
    "servo_kg": (f"{_S}:servo:reference:mass", "kg"),
    "servo_area_m2": (f"{_S}:servo:reference:area", "m**2"),
}

# the wing's drag polar (nominal_trim.py); CD0 is the airframe's, shared by every condition
AREA = "data:geometry:wing:area"
SPAN = "data:geometry:wing:span"
CD0 = "data:aerodynamics:aircraft:cruise:CD0"
OSWALD = "data:aerodynamics:wing:oswald_efficiency"

# the driving (condition, failure case) pair of every K_max (kmax.py): indices, -1 for none
DRIVING_CONDITION = "data:sizing:K_max_driving_condition"
DRIVING_CASE = "data:sizing:K_max_driving_case"
#: (condition, case) pairs whose sizing did not meet the requirement, and those sized.
UNMET = "data:sizing:unmet_cases"
MET = "data:sizing:met_cases"

# ------------------------------------------------------------ numeric codes of the verdicts
#: ``data:sizing:cases:status`` is a number per case, the index of its status in this
#: tuple (FAST-OAD's XML reads string and boolean lists back as NaN; numbers round-trip).
STATUS_CODES = ("optimal", "unbalanced", "infeasible", "failed", "not sized")
#: ``data:sizing:K_max_driver`` holds, per effector, the index of the case that sets its
#: K_max in the scenario's case order, or this value when K_max = 1 (no case drives it).
NO_DRIVER = -1
#: ``ref`` of these verdict numbers inside the loop: their jumps (a status code, a driving
#: case index) must not count in NonlinearBlockGS's residual norm, which measures how much
#: the sizing still changes (as discrete outputs they were not counted).
VERDICT_REF = 1e12


def status_code(status: str) -> float:
    """The number ``data:sizing:cases:status`` holds for a status string."""
    return float(STATUS_CODES.index(status))


def status_name(code) -> str:
    """The status string of a ``data:sizing:cases:status`` number."""
    return STATUS_CODES[round(float(code))]


#: Tags of an array output (``add_output(..., tags=[...])``): what its entries are.
#: :func:`~ftsizing.mdao.drivers.run.named_values` keys the entries by them
#: (a case × effector matrix carries both its row and its column tag).
BY_CASE = "ftsizing:by_case"  # one entry (row) per failure case of the scenario
BY_AXIS = "ftsizing:by_axis"  # one entry (row) per axis X Y Z L M N
BY_EFFECTOR = "ftsizing:by_effector"  # one entry (column) per effector
_BY_FAMILY = "ftsizing:by_family:"  # one entry per member of a family: by_family(name)
KEY_TAGS = (BY_CASE, BY_AXIS, BY_EFFECTOR)


def by_family(name: str) -> str:
    """The tag of an output with one entry per member of the family ``name``."""
    return _BY_FAMILY + name


def family_of_tags(tags) -> str | None:
    """The family named by a :func:`by_family` tag among ``tags``, or None."""
    return next((t[len(_BY_FAMILY) :] for t in tags if t.startswith(_BY_FAMILY)), None)


#: Description of the linear model's arrays (every box that reads or writes them).
MODEL_DESC = {
    BL: "linear effectiveness per unit input, rows X Y Z L M N (SI per input unit)",
    BNL: "even-term effectiveness per unit |input|, rows X Y Z L M N (SI per input unit)",
    LOWER: "lower input limits, SI (rad for a surface, the rotor's own unit)",
    UPPER: "upper input limits, SI (rad for a surface, the rotor's own unit)",
    U0: "nominal effort X Y Z L M N the effectors hold (eq 11), N and N*m",
}


def family_desc(family, what: str) -> str:
    """Description of a family's FAST-OAD variable ``what`` (``spec``, ``initial_spec``,
    ``ratio``, ``parent_area``, ``arm``, ``position``, ``mass``)."""
    spec = "area" if family.kind == "surface" else "max thrust"
    n = family.name
    return {
        "spec": f"{spec} of each {n} effector, K_max applied",
        "initial_spec": f"initial (K = 1) {spec} of each {n} effector",
        "ratio": f"area of each {n} over its parent surface's area"
        if family.kind == "surface"
        else f"thrust-to-weight ratio of the {n} family",
        "parent_area": f"area of the lifting surface the {n} family is part of",
        "arm": f"arm length of the {n} family (scales its rotor positions)",
        "position": f"position of each {n} effector, body axes",
        "mass": f"mass of each {n} effector",
    }[what]
