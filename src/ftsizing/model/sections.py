"""The typed sections of a scenario file, validated once when it loads.

Each command reads its section from the :class:`~ftsizing.model.scenario.Scenario`
(``scenario.sizing``, ``.mdao``, ``.doe``, ``.evaluation``, ``.outputs``); none
reads the raw mapping. The modules named in each class's docstring explain the
fields and use them.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from ftsizing.io.resources import StrictModel
from ftsizing.io.variables import K_MAX, MTOW
from ftsizing.model.layout import EFFECTOR_GROUPS

__all__ = [
    "DEFAULT_RESPONSES",
    "EPSILON",
    "INDEX_FIELD",
    "LAMBDA",
    "AuditSpec",
    "DoeSpec",
    "EvaluationSpec",
    "MdaoSpec",
    "OptimisationSection",
    "OutputsSpec",
    "SizingSpec",
]

#: Energy weight λ of eq 52 (default). λ ≪ ε: the energy term only picks, among
#: allocations that hold u0' with the same sizing, the one of least effort.
LAMBDA = 1e-6
#: Sizing weight ε of eq 52 (default). ε ≪ 1: a sizing factor is only raised
#: when the equilibrium or the authority requirement needs it; ε‖K − I‖² = 1e-3
#: for ΔK = 1 weighs as much as an equilibrium error of 0.03 N (or N·m).
EPSILON = 1e-3
#: Index fields are names of the registry of authority indices
#: (``ftsizing.INDICES``, with every index registered there). The schema
#: sits below the registry and cannot list them: the names are checked when the
#: scenario is loaded through ``ftsizing.load_scenario`` and where they are used.
INDEX_FIELD = "the name of a registered authority index (ftsizing.INDICES)"
#: What a DOE records when ``doe.responses`` is not given: MTOW and K_max
#: (the names of :mod:`ftsizing.io.variables`).
DEFAULT_RESPONSES = (MTOW, K_MAX)


# ------------------------------------------------------------------ sizing:
class _Case(StrictModel):
    """A requirement case of ``sizing.cases``; a bare number ``0.25`` is ``{alpha: 0.25}``."""

    alpha: float = Field(ge=0, description="α of eq 51: the index required is α ρ_ref")
    label: str = Field("", description="a name for the case in tables and figures")


class SizingSpec(StrictModel):
    """The ``sizing:`` section: Table 5's requirement cases and the options of eq 52
    (:mod:`ftsizing.sizing.study`)."""

    cases: list[_Case] = Field(
        min_length=1,
        description="the requirement cases, numbered from 1 in order (Table 5): each an α, "
        "written as a bare number (`cases: [0.25]`) or as a mapping (`{alpha: 0.25, label: ...}`)",
    )
    k_cap: float | dict[str, float] | None = None
    frozen: list[str] = []
    lam: float = Field(LAMBDA, gt=0)
    eps: float = Field(EPSILON, gt=0)
    mode: Literal["weighted", "lexicographic"] = "weighted"
    index: str = Field("xacai", description=INDEX_FIELD)
    compare: list[str] = Field([], description="further indices run on the same scenarios: " + INDEX_FIELD)
    vehicle: str | None = None

    @field_validator("cases", mode="before")
    @classmethod
    def _bare_alphas(cls, v):
        """A bare number in ``cases`` is an alpha."""
        if isinstance(v, list):
            return [{"alpha": c} if isinstance(c, (int, float)) and not isinstance(c, bool) else c for c in v]
        return v

    @field_validator("k_cap")
    @classmethod
    def _caps(cls, v):
        values = v.values() if isinstance(v, dict) else [] if v is None else [v]
        for cap in values:
            if not cap >= 1:
                raise ValueError(f"sizing-factor caps must be >= 1, got {cap}")
        return v


# ------------------------------------------------------------------ mdao:
class _Wing(StrictModel):
    area_m2: float = Field(gt=0)
    span_m: float | None = Field(None, gt=0, description="default: vehicle extras wing_span_m")
    oswald: float = Field(gt=0, le=1)


class _Tails(StrictModel):
    horizontal_tail_area_m2: float | None = Field(None, gt=0)
    vertical_tail_area_m2: float | None = Field(None, gt=0)


class _Arms(StrictModel):
    x_m: float = Field(ge=0)
    y_m: float = Field(ge=0)


class _Design(StrictModel):
    mtow_kg: float | None = Field(None, gt=0)
    thrust_to_weight: dict[str, float] = {}
    wing: _Wing | None = Field(
        None,
        description="the wing's drag polar; needed by surfaces and by every condition with "
        "speed > 0 (a configuration model's wing comes from its inputs)",
    )
    tails: _Tails = _Tails()
    area_ratio: dict[str, float] = {}
    rotor_arms: dict[str, _Arms] = {}


class _RotorReference(StrictModel):
    """A reference propulsion unit (propeller + motor + ESC) at a reference max thrust."""

    max_thrust_N: float = Field(gt=0)
    propeller_kg: float = Field(ge=0)
    motor_kg: float = Field(ge=0)
    esc_kg: float = Field(ge=0)


class _SurfaceMass(StrictModel):
    """Control-surface panel (areal density) and servo (reference servo at a reference area)."""

    areal_density_kg_m2: float = Field(ge=0)
    servo_kg: float = Field(ge=0)
    servo_area_m2: float = Field(gt=0)


class _MassModel(StrictModel):
    rotor: _RotorReference
    surface: _SurfaceMass | None = Field(None, description="needed when the loop has surface effector groups")


class _Solver(StrictModel):
    maxiter: int = Field(10, ge=1)
    atol: float = Field(1e-6, gt=0)
    rtol: float = Field(1e-6, gt=0)
    use_aitken: bool = False


# ------------------------------------------------------------------ mdao: optimisation:
class _DesignVariable(StrictModel):
    name: str = Field(description="FAST-OAD name of an input of the constraint form")
    lower: float
    upper: float
    units: str | None = None
    ref: float | None = Field(None, gt=0, description="value scaled to 1 for the driver")

    @model_validator(mode="after")
    def _range(self):
        if not self.lower < self.upper:
            raise ValueError(f"expected lower < upper, got [{self.lower}, {self.upper}]")
        return self


class _Objective(StrictModel):
    name: str
    units: str | None = None
    ref: float | None = Field(None, gt=0, description="value scaled to 1 for the driver")


class _Constraint(StrictModel):
    name: str
    lower: float | None = None
    upper: float | None = None
    units: str | None = None
    ref: float | None = Field(None, gt=0, description="value scaled to 1 for the driver")

    @model_validator(mode="after")
    def _bounded(self):
        if self.lower is None and self.upper is None:
            raise ValueError("give lower, upper or both")
        if self.lower is not None and self.upper is not None and not self.lower <= self.upper:
            raise ValueError(f"expected lower <= upper, got [{self.lower}, {self.upper}]")
        return self


class _Driver(StrictModel):
    optimizer: str = Field(description="om.ScipyOptimizeDriver's optimizer (SLSQP, COBYLA, ...)")
    options: dict[str, Any] = Field({}, description="om.ScipyOptimizeDriver options (tol, maxiter, disp)")


class OptimisationSection(StrictModel):
    """The ``mdao.optimisation:`` section: the problem a driver solves on the constraint form.

    Design variables (inputs of :class:`~ftsizing.mdao.groups.fault_tolerant_design.FaultTolerantDesign`,
    with bounds, units and scaling), the objective, the constraints, the driver
    (``om.ScipyOptimizeDriver``: optimizer and options), and how the requirement
    ρ_ref is held (``reference``: ``input`` keeps the initial design's value,
    ``design`` follows the design). Built by :mod:`ftsizing.mdao.drivers.optimisation`.
    """

    description: str = ""
    reference: Literal["design", "input"] = Field(
        description="rho_ref of the initial design held fixed (input) or the current design's (design)"
    )
    design_variables: list[_DesignVariable] = Field(min_length=1)
    objective: _Objective
    constraints: list[_Constraint] = []
    driver: _Driver


class MdaoSpec(StrictModel):
    """The ``mdao:`` section: the loop of the XDSM (:mod:`ftsizing.mdao.design`)."""

    vehicle: str | None = None
    case: int | None = Field(None, ge=1)
    alpha: float | None = Field(None, ge=0)
    effector_groups: dict[str, list[str]] | None = Field(
        None,
        description="effectors sized together; a configuration model's are inferred when omitted "
        "(surfaces by type, rotors by role)",
    )
    design: _Design = Field(_Design(), description="initial design; a configuration model gives its own")
    mass_model: _MassModel
    solver: _Solver = _Solver()
    rank_tol: float | None = Field(None, gt=0)
    optimisation: OptimisationSection | None = None
    description: str = ""

    @field_validator("effector_groups")
    @classmethod
    def _known(cls, v):
        if v is None:
            return v
        unknown = sorted(set(v) - set(EFFECTOR_GROUPS))
        if unknown:
            raise ValueError(f"unknown effector groups {unknown}; expected some of {sorted(EFFECTOR_GROUPS)}")
        return v

    @model_validator(mode="after")
    def _one_requirement(self):
        if self.case is not None and self.alpha is not None:
            raise ValueError("give case (a case of the sizing section) or alpha, not both")
        return self


# ------------------------------------------------------------------ doe:
class _Variable(StrictModel):
    name: str
    lower: float
    upper: float
    units: str | None = None

    @model_validator(mode="after")
    def _range(self):
        if not self.lower < self.upper:
            raise ValueError(f"expected lower < upper, got [{self.lower}, {self.upper}]")
        return self


class DoeSpec(StrictModel):
    """The ``doe:`` section: design variables, generator, responses (:mod:`ftsizing.mdao.drivers.doe`)."""

    generator: Literal["full_factorial", "lhs"] = "full_factorial"
    levels: int = Field(3, ge=2)
    samples: int = Field(8, ge=1)
    seed: int = 0
    design_variables: list[_Variable] = Field(min_length=1)
    responses: list[str] = list(DEFAULT_RESPONSES)

    @property
    def size(self) -> int:
        n = len(self.design_variables)
        return self.levels**n if self.generator == "full_factorial" else self.samples


# ------------------------------------------------------------------ evaluation:
class _Coverage(StrictModel):
    methods: list[Literal["paper", "exact"]] = Field(["paper", "exact"], min_length=1)
    candidates: int = Field(2000, ge=0)
    directions: int = Field(500, ge=10)
    bisection_steps: int = Field(12, ge=1, le=40)
    rtol_v: float = Field(1e-5, gt=0, lt=1)
    seed: int = 0


class _Effort(StrictModel):
    samples: int = Field(500, ge=1)


class _Timing(StrictModel):
    solves: int = Field(50, ge=0)


class _Figures(StrictModel):
    speeds_m_s: list[float] = []
    hull_case: str | None = None
    # accepted for older scenarios; effort.png now shows every case of the table
    effort_case: str | None = None
    formats: list[Literal["png", "svg"]] = ["png", "svg"]


class EvaluationSpec(StrictModel):
    """The ``evaluation:`` section: the allocation paper's sweep (:mod:`ftsizing.allocation.study`)."""

    speeds_m_s: Literal["table"] | list[float] = "table"
    axes: list[Literal["longitudinal", "lateral", "full"]] = Field(["longitudinal", "lateral"], min_length=1)
    allocators: list[str] | None = None
    allocator_options: dict[str, dict[str, Any]] = {}
    limits: str | None = None
    coverage: _Coverage = _Coverage()
    effort: _Effort = _Effort()
    timing: _Timing = _Timing()
    figures: _Figures = _Figures()
    workers: int = Field(1, ge=1, le=64)


# ------------------------------------------------------------------ audit:
class AuditSpec(StrictModel):
    """The ``audit:`` section: the index audit of ``ftsizing audit`` (:mod:`ftsizing.sizing.audit`).

    ``scenarios`` are assessed under every index of ``indices``; ``sizing`` names
    the scenario (among them or not) whose ``sizing:`` cases give K_max.
    """

    scenarios: list[str] = Field(min_length=1)
    sizing: str | None = None
    indices: list[str] = Field(["xacai", "exact"], min_length=2, description=INDEX_FIELD)


# ------------------------------------------------------------------ outputs:
class OutputsSpec(StrictModel):
    """The ``outputs:`` section of ``ftsizing run``: which scenarios' assessments it adds."""

    assessment: list[str] | None = None
