"""The loop's vocabulary: its FAST-OAD names, verdict codes and output tags.

The names themselves live in :mod:`ftsizing.io.variables` (one module for every
FAST-OAD name of the package, with its unit and description); this module
re-exports those the XDSM boxes share and adds what only the loop needs: the
numeric codes of the sizing verdicts and the tags of its array outputs.
"""

from ftsizing.io.variables import (  # noqa: F401  (the loop's names, re-exported)
    BL,
    BNL,
    CD0,
    COEFFICIENTS,
    DELTA_CASES,
    DENSITY,
    DRIVING_CASE,
    DRIVING_CONDITION,
    EFFECTORS_MASS,
    FIXED_MASS,
    K_CASES,
    K_MAX,
    LOWER,
    MET,
    MTOW,
    OSWALD,
    RHO_REF,
    SIZABLE,
    SOLVED,
    SPAN,
    SPEED,
    STATUS,
    U0,
    UNMET,
    UPPER,
    VARIABLES,
    WING_AREA,
)
from ftsizing.io.variables import ROTOR_REF as _ROTOR_NAMES
from ftsizing.io.variables import SURFACE_REF as _SURFACE_NAMES

#: The wing reference area the loop's drag polar and aileron ratios read.
AREA = WING_AREA
#: mass_model key -> (FAST-OAD name, units) of the scaling-law references (mass.py).
ROTOR_REF = {k: (n, VARIABLES[n].units) for k, n in _ROTOR_NAMES.items()}
SURFACE_REF = {k: (n, VARIABLES[n].units) for k, n in _SURFACE_NAMES.items()}
#: Description of each scaling-law reference input (mass.py), by its mass_model key.
REFERENCE_DESC = {k: VARIABLES[n].desc for k, n in {**_ROTOR_NAMES, **_SURFACE_NAMES}.items()}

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
_BY_GROUP = "ftsizing:by_effector_group:"  # one entry per member of an effector group: by_group(name)
KEY_TAGS = (BY_CASE, BY_AXIS, BY_EFFECTOR)


def by_group(name: str) -> str:
    """The tag of an output with one entry per member of the effector group ``name``."""
    return _BY_GROUP + name


def group_of_tags(tags) -> str | None:
    """The effector group named by a :func:`by_group` tag among ``tags``, or None."""
    return next((t[len(_BY_GROUP) :] for t in tags if t.startswith(_BY_GROUP)), None)


#: Description of the linear model's arrays (every box that reads or writes them).
MODEL_DESC = {n: VARIABLES[n].desc for n in (BL, BNL, LOWER, UPPER, U0)}


def group_desc(group, what: str) -> str:
    """Description of an effector group's FAST-OAD variable ``what`` (``spec``, ``initial_spec``,
    ``ratio``, ``parent_area``, ``arm``, ``position``, ``mass``)."""
    spec = "area" if group.kind == "surface" else "max thrust"
    n = group.name
    return {
        "spec": f"{spec} of each {n} effector, K_max applied",
        "initial_spec": f"initial (K = 1) {spec} of each {n} effector",
        "ratio": f"area of each {n} over its parent surface's area"
        if group.kind == "surface"
        else f"thrust-to-weight ratio of the {n} effector group",
        "parent_area": f"area of the lifting surface the {n} effector group is part of",
        "arm": f"arm length of the {n} effector group (scales its rotor positions)",
        "position": f"position of each {n} effector, body axes",
        "mass": f"mass of each {n} effector",
    }[what]
