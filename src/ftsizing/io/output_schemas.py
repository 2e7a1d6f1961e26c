"""The schema of every JSON and CSV file the commands write, defined once.

The CSV writers build their headers from the :class:`~ftsizing.io.schema_types.Column`
lists (:mod:`ftsizing.io.csv_columns`, re-exported here); ``docs/outputs.md`` is
generated from them and the JSON Schemas (``tools/make_output_docs.py``,
:func:`ftsizing.io.output_docs.markdown_outputs`), and the tests validate every file
every command writes against them.

Glossary of the fields whose names do not say it all: see :data:`GLOSSARY`.
"""

from __future__ import annotations

from ftsizing.io.audit_schemas import (
    AUDIT_ASSESSMENT_CSV,
    AUDIT_ASSESSMENT_JSON,
    AUDIT_JSON,
    AUDIT_KMAX_CSV,
)
from ftsizing.io.csv_columns import (
    ASSESSMENT_CSV,
    DOE_CSV,
    KMAX_BY_CONDITION_CSV,
    KMAX_CSV,
    MDAO_CASES_CSV,
    MDAO_HISTORY_CSV,
    SCENARIOS_CSV,
)
from ftsizing.io.derivative_schemas import DERIVATIVES_CSV, DERIVATIVES_JSON
from ftsizing.io.schema_types import (
    GLOSSARY,
    Column,
    OutputFile,
    boolean,
    by_effector,
    by_name,
    integer,
    names,
    num,
    obj,
    one_of,
    string,
)
from ftsizing.io.simulation_schemas import CAMPAIGN_CSV, HISTORY_CSV, RUNS_CSV, SIMULATION_JSON

__all__ = [
    "ASSESSMENT_CSV",
    "CSV_COLUMNS",
    "DOE_CSV",
    "GLOSSARY",
    "KDYN_CSV",
    "KDYN_JSON",
    "KMAX_BY_CONDITION_CSV",
    "KMAX_CSV",
    "MDAO_CASES_CSV",
    "MDAO_HISTORY_CSV",
    "OUTPUT_FILES",
    "REQUIRED_SET_CSV",
    "REQUIRED_SET_JSON",
    "RESULTS_CSV",
    "SCENARIOS_CSV",
    "find_output",
    "json_schema",
]

SI = "SI"
#: Index fields hold the name of a registered authority index (``ftsizing.INDICES``).
#: The schemas sit below the registry (io imports nothing of controllability) and do
#: not list the names: a list here would be a second registry to keep in step, and an
#: index registered by a user would write files its own schema refuses. The names a
#: run wrote are checked against the registry by the tests instead.
_INDEX_NAME = "name of a registered authority index (ftsizing.INDICES)"


def _index(what: str) -> dict:
    """An index field: ``what`` (verdict, sizing, screening index) as a registered name."""
    return string(f"{what}: {_INDEX_NAME}")


# ------------------------------------------------------------------ pieces
_EFFECTOR_UNITS = by_effector(
    string("SI unit of the effector's input (rad, N, rad/s, 1)"), GLOSSARY["effector_units"]
)
_K = by_effector(num("sizing factor K (eq 50)"), "K per effector")
_K_NULL = by_effector(
    num("K_max, null when no scenario met the requirement", null=True), "K_max per effector (eq 53)"
)
_DRIVERS = by_effector(
    string("the failure scenario giving K_max; null where K_max = 1 or undefined", null=True),
    "driving failure scenario per effector",
)
_DELTA0 = by_effector(
    num("trimmed input δ0', in the effector's unit", "effector"),
    "trimmed inputs δ0' (SI, see effector_units)",
)
_UNMET_CASE = obj(
    "one (index, case) with scenarios not met",
    {
        "index": _index("sizing index"),
        "case": integer("case number"),
        "alpha": num("α"),
        "count": integer("scenarios of the case not met"),
        "failures": names("the scenarios not met (``failure @ condition`` over conditions)"),
        "condition": string("the flight condition (a study over conditions)"),
    },
    optional=("condition",),
)
_UNMET = obj(
    GLOSSARY["unmet"],
    {
        "count": integer("how many (case, scenario) pairs were not met; 0 when all were"),
        "cases": {
            "type": "array",
            "description": "one entry per (index, case) with a scenario not met",
            "items": _UNMET_CASE,
        },
    },
)
_WARNINGS = names("plausibility warnings on the vehicles (thrust below weight, mass against size)")
_PER_CONDITION_SI = by_name(num("value at the condition", SI, null=True), "per flight condition", "condition")
_CONDITION = obj(
    "a flight condition",
    {
        "name": string("condition name"),
        "speed_m_s": num("airspeed", "m/s"),
        "air_density_kg_m3": num("air density; null: the vehicle's", "kg/m**3", null=True),
        "axes": names("authority axes; null: the default (Z L M N in hover)", null=True),
    },
)
_PAIR = obj(
    "a (condition, failure) pair",
    {"condition": string("flight condition"), "failure": string("failure scenario")},
    null=True,
)

_SET = obj(
    "a required set on the vehicle's authority axes (ftsizing.model.required_sets)",
    {
        "axes": names("authority axes"),
        "shape": string("box or ellipsoid", enum=["box", "ellipsoid"]),
        "units": names("effort unit of each axis (N or N·m)"),
        "minus": {
            "type": "array",
            "description": "extent along -axis, N or N·m",
            "items": {"type": "number"},
        },
        "plus": {"type": "array", "description": "extent along +axis, N or N·m", "items": {"type": "number"}},
        "given": names("how each axis was given: effort, acceleration or thrust headroom"),
        "source": string("where the requirement comes from"),
    },
)
_MARGIN = obj(
    "one axis and side of the requirement",
    {
        "axis": string("authority axis"),
        "side": string("+ or -", enum=["+", "-"]),
        "unit": string("N or N·m"),
        "required": num("the set's extent there", "N or N·m"),
        "available": num("largest attainable increment along that axis alone", "N or N·m"),
        "margin": num("available - required", "N or N·m"),
    },
)
_ASSESS_ROW = obj(
    "one failure entry of the scenario, its worst concrete case",
    {
        "vehicle": string("vehicle name"),
        "group": string(GLOSSARY["group"]),
        "label": string("the entry's label in the scenario (Table 3/4 row), null without one", null=True),
        "failure": string("the concrete failure case reported (canonical string)"),
        "variants": integer(GLOSSARY["variants"]),
        "controllable": boolean("the verdict: PBH rank full and max index ≥ required"),
        "xacai": num("XACAI as sized (K = 1) at u0'", SI),
        "max_xacai": num("largest XACAI within 1 ≤ K ≤ k_cap; null when its LP did not solve", SI, null=True),
        "max_xacai_status": string(GLOSSARY["max_xacai_status"]),
        "required": num("α_min ρ_ref, the index the verdict needs (0: > 0 needed)", SI),
        "binding": names("effectors of the subset whose face sets the XACAI"),
        "rank": integer("PBH rank of (A', B Bf' H)"),
        "rank_full": boolean("the PBH rank is full"),
        "rank_margin": num("relative PBH margin (smallest singular value over the largest)"),
        "K_authority": by_effector(num("sizing factor"), GLOSSARY["K_authority"]),
        "delta0": _DELTA0,
        "trim_residual": num("‖u(δ0') − u0'‖ of the trim", SI),
        "index": _index("the verdict's index"),
        "exact": num("exact index as sized (index exact), else null", SI, null=True),
        "exact_lower": num("certified lower bound of exact (index exact), else null", SI, null=True),
        "exact_upper": num("certified upper bound of exact (index exact), else null", SI, null=True),
        "max_exact": num("exact index at K = k_cap (index exact), else null", SI, null=True),
        "index_value": num("the verdict index as sized, for an index without fields of its own", SI),
        "max_index": num("its maximum over 1 ≤ K ≤ k_cap (as index_value)", SI, null=True),
        "condition": string("flight condition (over conditions)"),
        "speed_m_s": num("its airspeed", "m/s"),
        "rho_ref": num("ρ_ref at the condition", SI, null=True),
        "margins": {
            "type": "array",
            "description": "per axis and side, as assessed (K = 1): a set index only (required_set)",
            "items": _MARGIN,
        },
    },
    optional=("condition", "speed_m_s", "rho_ref", "index_value", "max_index", "margins"),
)

ASSESSMENT_JSON = obj(
    "the assessment of a scenario's failure entries (Tables 3/4)",
    {
        "scenario": string("scenario name"),
        "vehicles": names("the scenario's vehicles"),
        "effector_units": _EFFECTOR_UNITS,
        "rho_ref": one_of(
            "ρ_ref, the reference index; null when the scenario has no reference (per "
            "condition over conditions)",
            num("ρ_ref", SI, null=True),
            _PER_CONDITION_SI,
        ),
        "k_cap": num("largest sizing factor the verdict may use"),
        "index": _index("verdict index"),
        "alpha_min": num("α_min of the requirement"),
        "required": one_of(
            "α_min ρ_ref; null without ρ_ref (per condition over conditions)",
            num("α_min ρ_ref", SI, null=True),
            _PER_CONDITION_SI,
        ),
        "rows": {
            "type": "array",
            "description": "one row per failure entry (per condition and entry over conditions)",
            "items": _ASSESS_ROW,
        },
        "warnings": _WARNINGS,
        "conditions": names("flight conditions of the study (over conditions)"),
        "speeds_m_s": {
            "type": "array",
            "description": "their speeds",
            "unit": "m/s",
            "items": {"type": "number"},
        },
        "driver": _PAIR,
        "required_sets": by_name(
            _SET, "the required set per condition ('-': the vehicle's own): a set index only", "condition"
        ),
    },
    optional=("warnings", "conditions", "speeds_m_s", "driver", "required_sets"),
)

_SCENARIO = obj(
    "one failure scenario sized for one case (eq 52)",
    {
        "failure": string("concrete failure case"),
        "status": string("optimal, unbalanced (met), infeasible or failed (not met)"),
        "reason": string("why a scenario was not met; '' when met"),
        "K": _K,
        "delta0": _DELTA0,
        "xacai": num("XACAI of the sized design", SI, null=True),
        "authority": num("the sizing index (xacai, acai or exact) of the sized design", SI, null=True),
        "required": num("α ρ_ref", SI),
        "objective": num("eq 52 objective", null=True),
        "residual": num("allocation residual ‖r‖", SI, null=True),
        "allocation": num("‖r‖² term of eq 52", null=True),
        "energy": num("‖w‖² term of eq 52", null=True),
        "sizing": num("‖K − 1‖² term of eq 52", null=True),
        "active": names("effectors at a limit in the solution"),
        "method": string("solution method"),
        "mode": string("weighted or lexicographic"),
        "index": _index("sizing index"),
        "solve_time_s": num("wall time of the solve", "s"),
        "condition": string("flight condition of the scenario (branch conditions)"),
    },
    optional=("condition",),
)

_CASE = obj(
    "one requirement case (Table 5 row) of one index",
    {
        "case": integer("case number, 1-based as in Table 5"),
        "alpha": num("α of eq 51"),
        "label": string("the case's label, null without one", null=True),
        "index": _index("index"),
        "rho_ref": num("ρ_ref of this index", SI),
        "required": num("α ρ_ref", SI),
        "scenarios": {
            "type": "array",
            "description": "every controllable failure scenario",
            "items": _SCENARIO,
        },
        "kmax": _K_NULL,
        "kmax_driver": _DRIVERS,
        "not_met": names("failure scenarios whose requirement was not met"),
    },
)

SIZING_JSON = obj(
    "fault-tolerant sizing of a scenario (Table 5, Fig. 4-5)",
    {
        "scenario": string("scenario name"),
        "vehicle": string("vehicle sized"),
        "index": _index("primary sizing index"),
        "effectors": names("effector names, in model order"),
        "labels": names("display labels of the effectors (ρ1, τp), in the same order"),
        "effector_units": _EFFECTOR_UNITS,
        "rho_ref": num("ρ_ref of the primary index", SI),
        "options": obj(
            "options of eq 52",
            {
                "lam": num("λ of eq 52"),
                "eps": num("ε of eq 52"),
                "mode": string("weighted or lexicographic"),
                "k_caps": one_of(
                    "cap on K: null (none), a number or per effector",
                    {"type": "null"},
                    num("cap"),
                    by_effector(num("cap"), "cap per effector"),
                ),
                "degenerate": string("index of a degenerate subset"),
                "frozen": names("never resized"),
                "screening": obj(
                    "the assessment that screens the scenarios",
                    {
                        "k_cap": num("K cap of the screening"),
                        "alpha_min": num("α_min of the screening"),
                        "index": _index("screening index"),
                    },
                ),
            },
        ),
        "enumerated": integer("concrete failure scenarios enumerated"),
        "controllable": integer("of them controllable, hence sized"),
        "screened": {
            "type": "array",
            "description": "every enumerated scenario",
            "items": obj(
                "a screened scenario",
                {
                    "failure": string("concrete failure case"),
                    "controllable": boolean("screening verdict"),
                    "max_xacai": num("largest XACAI within the screening's K cap", SI, null=True),
                    "xacai": num("XACAI as sized", SI, null=True),
                    "rank_full": boolean("PBH rank full"),
                    "exact": num("exact index as sized (exact screening), else null", SI, null=True),
                    "max_exact": num("exact index at K = k_cap (exact screening), else null", SI, null=True),
                },
            ),
        },
        "cases": {"type": "array", "description": "the primary index's cases", "items": _CASE},
        "comparison": by_name(
            obj(
                "a comparison index",
                {
                    "rho_ref": num("ρ_ref of that index", SI, null=True),
                    "cases": {"type": "array", "description": "its cases", "items": _CASE},
                },
            ),
            "the compare: indices (Fig. 5), keyed by index",
            "index",
        ),
        "unmet": _UNMET,
        "warnings": _WARNINGS,
    },
)

_CONDITION_CASE = obj(
    "one requirement case over every condition",
    {
        "case": integer("case number"),
        "alpha": num("α of eq 51"),
        "label": string("the case's label, null without one", null=True),
        "index": _index("index"),
        "kmax": _K_NULL,
        "kmax_driver": _DRIVERS,
        "kmax_condition": by_effector(
            string("condition of the driving failure", null=True), "the condition of each driver"
        ),
        "scenarios": {
            "type": "array",
            "description": "every scenario sized, at every condition",
            "items": _SCENARIO,
        },
        "not_met": names("scenarios not met, written failure @ condition"),
    },
)
SIZING_CONDITIONS_JSON = obj(
    "fault-tolerant sizing over flight conditions (K_max over conditions × failures)",
    {
        "scenario": string("scenario name"),
        "vehicle": string("vehicle sized"),
        "index": _index("primary sizing index"),
        "effectors": names("effector names"),
        "labels": names("their display labels"),
        "rho_ref": {"type": "null", "description": "null: see rho_ref_by_condition"},
        "options": {"type": "object", "description": "options of eq 52 (as in a one-condition sizing.json)"},
        "conditions": {"type": "array", "description": "the flight conditions", "items": _CONDITION},
        "rho_ref_by_condition": by_name(num("ρ_ref there", SI), "ρ_ref per condition", "condition"),
        "enumerated": integer("(condition, scenario) pairs enumerated"),
        "controllable": integer("of them controllable, hence sized"),
        "screened": {
            "type": "array",
            "description": "every enumerated pair (as in sizing.json, with its condition)",
            "items": {"type": "object"},
        },
        "cases": {"type": "array", "description": "every index's cases", "items": _CONDITION_CASE},
        "kmax_by_condition": {
            "type": "array",
            "description": "K_max at each condition alone (the rows of kmax_by_condition.csv)",
            "items": {"type": "object"},
        },
        "unmet": _UNMET,
        "warnings": _WARNINGS,
    },
)

_HISTORY = obj(
    "one Gauss-Seidel pass",
    {"MTOW_kg": num("MTOW of the pass", "kg"), "kmax": by_effector(num("K_max"), "K_max of the pass")},
)
_MDAO_SUMMARY = {
    "scenario": string("scenario name"),
    "vehicle": string("vehicle of the loop"),
    "alpha": num("α of the loop's requirement"),
    "converged": boolean("NonlinearBlockGS met its tolerance"),
    "iterations": integer("NonlinearBlockGS iterations"),
    "residuals": {
        "type": "array",
        "description": "residual norm per iteration (change of the loop's "
        "outputs: a norm over kg, N, m² and dimensionless entries)",
        "items": {"type": "number"},
        "unit": "mixed",
    },
    "solver": obj(
        "solver options",
        {
            "maxiter": integer("iterations allowed"),
            "atol": num("absolute tolerance"),
            "rtol": num("relative tolerance"),
            "use_aitken": boolean("Aitken relaxation"),
        },
    ),
    "MTOW_kg": num("converged MTOW", "kg"),
    "kmax": by_effector(num("converged K_max"), "converged K_max (eq 53)"),
    "kmax_driver": _DRIVERS,
    "first_pass": _HISTORY,
    "history": {"type": "array", "description": "every pass", "items": _HISTORY},
    "rho_ref": one_of(
        "ρ_ref of the loop (one per condition over several)", num("ρ_ref", SI), _PER_CONDITION_SI
    ),
    "fixed_mass_kg": num("calibrated fixed mass", "kg"),
    "solve_time_s": num("wall time of run_model", "s"),
    "conditions": {"type": "array", "description": "the loop's flight conditions", "items": _CONDITION},
    "driver_pairs": by_effector(
        _PAIR, "the (condition, failure) pair giving each K_max; null where K_max = 1"
    ),
    "fault_tolerance": string(
        "met (every pair sized), partial or unmet (none)", enum=("met", "partial", "unmet")
    ),
    "met_cases": integer("(condition, failure) pairs sized to the requirement"),
    "unmet_cases": integer("pairs not sized (uncontrollable within k_cap, or infeasible)"),
    "unmet_pairs": {
        "type": "array",
        "description": "every pair not sized",
        "items": obj(
            "a pair not sized",
            {
                "condition": string("condition"),
                "failure": string("failure"),
                "status": string("sizing status"),
            },
        ),
    },
}
_VALUE = one_of(
    "a value: a number or string, or an object keyed by effector, case, axis or "
    "effector group member (nested for a matrix)",
    {"type": ["number", "string", "boolean", "null"]},
    {"type": "object"},
)
_MDAO_CASE = obj(
    "one failure case of the loop",
    {
        "failure": string("concrete failure case"),
        "xacai": num("XACAI as sized", SI),
        "max_xacai": num("largest XACAI within the K cap", SI, null=True),
        "potentially_controllable": boolean("screened in: max XACAI ≥ α_min ρ_ref"),
        "status": string("sizing status"),
        "K": _K,
        "kmax_of_case": num("largest K of the case"),
        "rank_margin": num("relative PBH margin"),
        "rank_full": boolean("PBH rank full"),
        "controllable": boolean("the verdict"),
        "condition": string("flight condition (several conditions)"),
    },
    optional=("condition",),
)
MDAO_JSON = obj(
    "the fault-tolerant sizing loop (Fig. 2) converged",
    {
        **_MDAO_SUMMARY,
        "effector_units": _EFFECTOR_UNITS,
        "values": by_name(
            obj(
                "a FAST-OAD variable of the final model",
                {
                    "units": string(
                        "OpenMDAO units as the component declares them; null when declared "
                        "without (dimensionless, or per effector as in effector_units: limits, "
                        "effectiveness, trim)",
                        null=True,
                    ),
                    "keys": string(
                        "what the value is keyed by: effector, case, axis, effector_group:<name>, "
                        "case×effector, axis×effector; null for a scalar",
                        null=True,
                    ),
                    "value": _VALUE,
                },
            ),
            "every output of the final model, by FAST-OAD name",
            "variable",
        ),
        "cases": {"type": "array", "description": "per failure case", "items": _MDAO_CASE},
    },
)

_VERDICT_ROW = {
    "type": "object",
    "description": "one failure label: ``failures`` and one verdict per "
    "vehicle (true controllable, false not, null not assessed)",
    "properties": {"failures": string("failure label or entry")},
    "required": ["failures"],
    "additionalProperties": {
        "type": ["boolean", "null"],
        "description": "the verdict on that vehicle; null: not assessed",
    },
    "x-keys": "vehicle",
}
SUMMARY_JSON = obj(
    "headline numbers of ftsizing run",
    {
        "scenario": string("scenario name"),
        "source": string("scenario file"),
        "assessment": {
            "type": "array",
            "description": "one per assessed scenario",
            "items": obj(
                "an assessment",
                {
                    "scenario": string("scenario"),
                    "rho_ref": one_of(
                        "ρ_ref (per condition over conditions)",
                        num("ρ_ref", SI, null=True),
                        _PER_CONDITION_SI,
                    ),
                    "vehicles": names("vehicles, the columns of the grid"),
                    "verdicts": {"type": "array", "description": "Table 3/4 grid", "items": _VERDICT_ROW},
                },
            ),
        },
        "warnings": _WARNINGS,
        "sizing": obj(
            "Table 5",
            {
                "rho_ref": num("ρ_ref (null over conditions: see rho_ref_by_condition)", SI, null=True),
                "rho_ref_by_condition": by_name(
                    num("ρ_ref there", SI),
                    "ρ_ref per condition; null without conditions",
                    "condition",
                    null=True,
                ),
                "cases": {
                    "type": "array",
                    "description": "per case",
                    "items": obj(
                        "a case",
                        {
                            "case": integer("case number"),
                            "alpha": num("α"),
                            "label": string("label", null=True),
                            "kmax": _K_NULL,
                            "kmax_driver": _DRIVERS,
                            "kmax_condition": by_effector(
                                string("condition", null=True),
                                "the condition of each driver; null without conditions",
                                null=True,
                            ),
                            "not_met": names("scenarios not met"),
                        },
                    ),
                },
                "unmet": _UNMET,
            },
        ),
        "mdao": obj(
            "the loop",
            {
                **_MDAO_SUMMARY,
                "cases_total": integer("failure cases of the loop (over its conditions)"),
                "cases_sized": integer("of them sized (optimal or unbalanced)"),
                "cases_not_met": names("screened-in cases whose sizing failed (infeasible within the caps)"),
            },
        ),
        "times_s": by_name(
            num("wall time", "s"), "wall time per step (assessment, sizing, mdao, figures, total)", "step"
        ),
    },
)

DOE_JSON = obj(
    "a design of experiments over the loop",
    {
        "scenario": string("scenario name"),
        "generator": string("full_factorial or lhs"),
        "cases": integer("number of cases"),
        "ranks": integer("MPI ranks that ran cases"),
        "effectors": names("effector names (the keys of per-effector responses)"),
        "effector_labels": names("display labels of the effectors"),
        "design_variables": names("FAST-OAD inputs varied"),
        "responses": names("FAST-OAD outputs recorded"),
        "units": by_name(
            string("OpenMDAO units, null when dimensionless", null=True),
            "units of every design variable and response",
            "variable",
        ),
        "rows": {
            "type": "array",
            "description": "one per case, in generator order",
            "items": {
                "type": "object",
                "description": "``index``, every design variable and response by FAST-OAD "
                "name (a per-effector response as an object keyed by effector), and ``largest``",
                "properties": {
                    "index": integer("case number, 0-based, generator order"),
                    "largest": by_name(
                        obj(
                            "largest entry of a per-effector response",
                            {"effector": string("the effector"), "value": num("its value")},
                        ),
                        "per per-effector response",
                        "variable",
                    ),
                },
                "required": ["index", "largest"],
                "additionalProperties": one_of(
                    "a value",
                    num("a design variable or scalar response", "see units"),
                    by_effector(num("value"), "a per-effector response"),
                ),
            },
        },
        "files": names("the SQLite recordings"),
        "wall_time_s": num("wall time of the DOE", "s"),
    },
)

_EVAL_ROW_FIELDS = [
    ("speed_m_s", "number", "m/s", "airspeed"),
    ("axes", "string", "1", "axis set (longitudinal, lateral, full)"),
    ("case", "string", "1", "nominal or the fault case's label"),
    ("dim", "integer", "1", "dimension of Φ's affine hull"),
    ("degenerate", "boolean", "1", "Φ is flat (coverage is a ratio of dim-dimensional volumes)"),
    ("phi_measure", "number", SI, "dim-dimensional volume of Φ, in the product of its axes' SI units"),
    ("vertices", "integer", "1", "vertices of Φ"),
    ("trim_inside", "boolean", "1", "the trim (0) is inside the increment box"),
    ("live_effectors", "integer", "1", "effectors with a non-zero column and range"),
    ("allocator", "string", "1", "allocator name"),
    ("coverage_paper", "number", "1", "vol Π / vol Φ by the paper's method (0-1)"),
    ("vertices_reproduced", "number", "1", "fraction of Φ's vertices reproduced (paper's method)"),
    ("paper_commands", "integer", "1", "commands tried by the paper's method"),
    ("coverage_exact", "number", "1", "vol Π / vol Φ, exact or radial estimate (0-1)"),
    ("coverage_exact_se", "number", "1", "standard error of coverage_exact (0 when exact)"),
    ("coverage_exact_method", "string", "1", "exact (linear allocator) or radial"),
    ("effort", "number", "1", "mean |Δu_j| / range_j over reproduced commands and live effectors"),
    ("effort_paper", "number", "1", "the paper's normalised mean effort"),
    ("effort_commands", "integer", "1", "commands the effort is averaged over"),
    ("time_mean_s", "number", "s", "mean time of one allocate call"),
    ("time_median_s", "number", "s", "median time of one allocate call"),
    ("time_batch_s", "number", "s", "per-command time of one allocate_many call"),
    ("time_solves", "integer", "1", "allocate calls timed"),
]
_EVAL_OPTIONAL = (
    "effort",
    "effort_paper",
    "effort_commands",
    "time_mean_s",
    "time_median_s",
    "time_batch_s",
    "time_solves",
    "coverage_paper",
    "vertices_reproduced",
    "paper_commands",
    "coverage_exact",
    "coverage_exact_se",
    "coverage_exact_method",
)


def _eval_schema(kind: str, unit: str, desc: str, null: bool) -> dict:
    make = {
        "number": lambda: num(desc, unit, null=True),
        "integer": lambda: integer(desc, null=null),
        "string": lambda: string(desc, null=null),
        "boolean": lambda: boolean(desc),
    }
    return make[kind]()


RESULTS_JSON = obj(
    "control-allocation evaluation over a flight envelope",
    {
        "scenario": string("scenario name"),
        "vehicle": string("vehicle name"),
        "limits": string("the model's limit set", null=True),
        "source": string("scenario file", null=True),
        "rtol_v": num("relative tolerance of a reproduced command"),
        "speeds_m_s": {
            "type": "array",
            "description": "airspeeds",
            "unit": "m/s",
            "items": {"type": "number"},
        },
        "cases": names("nominal and the fault cases' labels"),
        "allocators": names("allocators"),
        "axes": names("axis sets"),
        "rotor_stop": obj(
            "where a speed-scheduled model stops rotors (NASA LPC's lift rotors from "
            "48.87 m/s: the coverage jump of Fig. 5); null when it stops none",
            {
                "speed_m_s": num("first table speed with stopped rotors", "m/s"),
                "rotors": names("the stopped rotors (no effect, increment limits [0, 0])"),
                "live": names("the effectors left"),
                "axes": by_name(
                    obj(
                        "Φ there",
                        {
                            "dim": integer("dimension of Φ"),
                            "directions": integer(
                                "distinct directions of the live columns (a column and its "
                                "negative once); ≤ dim: only how twins share a command is "
                                "left to an allocator, so each covers ≈ all of Φ"
                            ),
                        },
                    ),
                    "per axis set",
                    "axes",
                ),
            },
            null=True,
        ),
        "rows": {
            "type": "array",
            "description": "one per (speed, case, axes, allocator)",
            "items": obj(
                "an evaluation; a field not computed (a coverage method not asked for, no commands "
                "to time) is null",
                {k: _eval_schema(t, u, d, k in _EVAL_OPTIONAL) for k, t, u, d in _EVAL_ROW_FIELDS},
            ),
        },
    },
)

RUN_INFO_JSON = obj(
    "how a run directory was made",
    {
        "command": string("the command (run, size, doe, evaluate)"),
        "argv": names("the command line", null=True),
        "scenario_name": string("scenario name", null=True),
        "scenario_source": string("scenario file", null=True),
        "scenario_text": string("the scenario file's text", null=True),
        "started_utc": string("start time, ISO 8601 UTC"),
        "times_s": by_name(num("wall time", "s"), "wall time per step", "step"),
        "versions": by_name(
            string("version, null if not installed", null=True),
            "Python and the packages a run depends on",
            "package",
        ),
    },
)

# --------------------------------------------------- time-aware sizing (size --k-dyn)
_KDYN_CASE = obj(
    "one requirement case: K_dyn beside K_max (ftsizing.dynamics.transient_sizing)",
    {
        "case": integer("case number (Table 5's)"),
        "alpha": num("α of eq 51"),
        "K_max": by_effector(num("static K_max (eq 53; 1 where no scenario met it)"), "K_max per effector"),
        "K_dyn": by_effector(
            num("K_max + (c* - 1) d: the static sizing stretched along d = K_max - 1"), "K_dyn per effector"
        ),
        "scale": num("c*, how far the static sizing is stretched (1: not at all; c_cap when not met)"),
        "met": boolean("some c <= c_cap keeps every sized failure's transient within its bounds"),
        "monotone": boolean("the passing grid scales form an interval up to c_cap"),
        "failing": names("failures whose transient still fails at K_dyn (empty when met)"),
        "driving": names("failures that fail just below c*: those that set K_dyn (empty when c* = 1)"),
        "tolerance": num("relative tolerance of c*"),
    },
)
KDYN_JSON = obj(
    "K_dyn beside K_max for every requirement case of a sizing study",
    {
        "scenario": string("scenario name"),
        "vehicle": string("vehicle sized"),
        "settings": obj(
            "the closed loop the failures are flown in",
            {
                "onset_s": num("onset of every failure", "s"),
                "latency_s": num("fault detection latency", "s"),
                "duration_s": num("length of a run", "s"),
                "allocator": string("allocator in the loop"),
                "max_attitude_deg": num("envelope on roll and pitch deviation", "deg"),
                "max_recovery_s": num("largest recovery time", "s"),
                "c_cap": num("largest uniform factor searched"),
            },
        ),
        "cases": {"type": "array", "description": "one per requirement case", "items": _KDYN_CASE},
    },
)
KDYN_CSV = (
    Column("case", "case", "integer", "1", "case number"),
    Column("alpha", "alpha", "number", "1", "α"),
    Column("effector", "effector", "string", "1", "effector name"),
    Column("kmax", "kmax", "number", "1", "static K_max (eq 53)"),
    Column("kdyn", "kdyn", "number", "1", "time-aware sizing factor K_max + (c* - 1)(K_max - 1)"),
    Column("scale", "scale", "number", "1", "c*, how far the static sizing is stretched (1: not at all)"),
    Column("met", "met", "boolean", "1", "every sized failure's transient within its bounds at K_dyn"),
    Column("monotone", "monotone", "boolean", "1", "the passing grid scales form an interval up to c_cap"),
)

# ------------------------------------------------------------------ CSV
RESULTS_CSV = tuple(Column(k + ("_SI" if u == SI else ""), k, t, u, d) for k, t, u, d in _EVAL_ROW_FIELDS)

# ------------------------------------------------------------------ required sets
_SET_CASE = obj(
    "one sized failure case read back on its resized vehicle",
    {
        "condition": string("flight condition (null: the vehicle's own)", null=True),
        "case": integer("requirement case, 1-based"),
        "alpha": num("λ required: α"),
        "failure": string("failure case"),
        "status": string("sizing status"),
        "lambda": num("required-set index λ (certified lower bound)"),
        "lambda_upper": num("its certified upper bound"),
        "met": boolean("λ ≥ α"),
        "binding_axes": names("axes carrying ≥ 10 % of h_R at the binding facet, with R's side"),
        "margins": {"type": "array", "description": "per axis and side", "items": _MARGIN},
    },
)
REQUIRED_SET_JSON = obj(
    "λ and per-axis margins of a sizing under the required_set index",
    {
        "scenario": string("scenario name"),
        "sets": by_name(_SET, "the required set per condition ('-': the vehicle's own)", "condition"),
        "cases": {"type": "array", "description": "every sized case", "items": _SET_CASE},
    },
)
REQUIRED_SET_CSV = (
    Column("condition", "condition", "string", "1", "flight condition (empty: the vehicle's own)"),
    Column("case", "case", "integer", "1", "requirement case"),
    Column("alpha", "alpha", "number", "1", "λ required"),
    Column("failure", "failure", "string", "1", "failure case"),
    Column("lambda", "lambda", "number", "1", "required-set index λ"),
    Column("met", "met", "boolean", "1", "λ ≥ α"),
    Column("binding", "binding", "string", "1", "binding axes, space-separated"),
    Column("axis", "axis", "string", "1", "authority axis"),
    Column("side", "side", "string", "1", "+ or -"),
    Column("unit", "unit", "string", "1", "N or N·m"),
    Column("required", "required", "number", "N or N·m", "the set's extent"),
    Column("available", "available", "number", "N or N·m", "attainable increment along the axis"),
    Column("margin", "margin", "number", "N or N·m", "available - required"),
)


#: CSV kinds by name (the writers' ``kind`` argument).
CSV_COLUMNS = {
    "assessment": ASSESSMENT_CSV,
    "kmax": KMAX_CSV,
    "scenarios": SCENARIOS_CSV,
    "mdao-cases": MDAO_CASES_CSV,
    "mdao-history": MDAO_HISTORY_CSV,
    "doe": DOE_CSV,
    "results": RESULTS_CSV,
    "audit-assessment": AUDIT_ASSESSMENT_CSV,
    "audit-kmax": AUDIT_KMAX_CSV,
    "derivatives": DERIVATIVES_CSV,
    "simulation-runs": RUNS_CSV,
    "simulation-campaign": CAMPAIGN_CSV,
    "simulation-history": HISTORY_CSV,
    "required-set": REQUIRED_SET_CSV,
    "kdyn": KDYN_CSV,
}

OUTPUT_FILES = (
    OutputFile(
        "assessment-<scenario>.json",
        ("run", "assess --json"),
        "assessment of one scenario",
        schema=ASSESSMENT_JSON,
    ),
    OutputFile("assessment-<scenario>.csv", ("run", "assess --csv"), "its rows", columns=ASSESSMENT_CSV),
    OutputFile(
        "sizing.json",
        ("size", "run", "size --json"),
        "the sizing study (one condition, or over the scenario's conditions)",
        schema=one_of("the sizing study", SIZING_JSON, SIZING_CONDITIONS_JSON),
    ),
    OutputFile(
        "kmax_by_condition.csv",
        ("size",),
        "K_max at each condition alone (a study over "
        "conditions; conditions/<name>/ holds each condition's own files)",
        columns=KMAX_BY_CONDITION_CSV,
    ),
    OutputFile("kmax.csv", ("size",), "K_max per (index, case, effector)", columns=KMAX_CSV),
    OutputFile("kdyn.json", ("size --k-dyn",), "K_dyn beside K_max per requirement case", schema=KDYN_JSON),
    OutputFile("kdyn.csv", ("size --k-dyn",), "K_dyn and K_max per (case, effector)", columns=KDYN_CSV),
    OutputFile("sizing-kmax.csv", ("run",), "as kmax.csv", columns=KMAX_CSV),
    OutputFile("scenarios.csv", ("size", "size --csv"), "every sized scenario", columns=SCENARIOS_CSV),
    OutputFile("sizing-scenarios.csv", ("run",), "as scenarios.csv", columns=SCENARIOS_CSV),
    OutputFile("summary.json", ("run",), "headline numbers of the three steps", schema=SUMMARY_JSON),
    OutputFile("mdao.json", ("run",), "the converged loop", schema=MDAO_JSON),
    OutputFile("mdao-cases.csv", ("run",), "per failure case of the loop", columns=MDAO_CASES_CSV),
    OutputFile("mdao-history.csv", ("run",), "per NonlinearBlockGS iteration", columns=MDAO_HISTORY_CSV),
    OutputFile("doe.json", ("doe",), "the DOE cases", schema=DOE_JSON),
    OutputFile("doe.csv", ("doe",), "the DOE cases, one value per column", columns=DOE_CSV),
    OutputFile("results.json", ("evaluate", "evaluate --json"), "every evaluation row", schema=RESULTS_JSON),
    OutputFile("results.csv", ("evaluate", "evaluate --csv"), "the same rows", columns=RESULTS_CSV),
    OutputFile(
        "run-info.json",
        ("run", "size", "doe", "evaluate", "simulate"),
        "command, scenario, timings, versions",
        schema=RUN_INFO_JSON,
    ),
    OutputFile(
        "assessment.json",
        ("audit",),
        "the assessments under each index, side by side",
        schema=AUDIT_ASSESSMENT_JSON,
    ),
    OutputFile("assessment.csv", ("audit",), "the same rows", columns=AUDIT_ASSESSMENT_CSV),
    OutputFile("kmax.csv", ("audit",), "K_max per (case, effector) under each index", columns=AUDIT_KMAX_CSV),
    OutputFile("audit.json", ("audit",), "the whole audit", schema=AUDIT_JSON),
    OutputFile(
        "derivatives.json", ("derivatives --json",), "every effector's column", schema=DERIVATIVES_JSON
    ),
    OutputFile(
        "required_set.json",
        ("size",),
        "λ and per-axis margins of every sized case (a sizing under the required_set index)",
        schema=REQUIRED_SET_JSON,
    ),
    OutputFile(
        "required_set.csv", ("size",), "the same, one row per case, axis and side", columns=REQUIRED_SET_CSV
    ),
    OutputFile(
        "derivatives.csv", ("derivatives --csv",), "the same, one row per effector", columns=DERIVATIVES_CSV
    ),
    OutputFile(
        "simulation.json",
        ("simulate", "simulate --json"),
        "closed-loop runs under failures in time: metrics, verdicts, the campaign's summary",
        schema=SIMULATION_JSON,
    ),
    OutputFile("runs.csv", ("simulate", "simulate --csv"), "one row per failure run", columns=RUNS_CSV),
    OutputFile("campaign.csv", ("simulate",), "one row per campaign scenario", columns=CAMPAIGN_CSV),
    OutputFile(
        "history-<n>.csv",
        ("simulate",),
        "the time history of failure run n, one row per step",
        columns=HISTORY_CSV,
    ),
)


def find_output(name: str, command: str | None = None) -> OutputFile | None:
    """The :class:`OutputFile` whose pattern matches a file name (of ``command``'s files
    first: ``kmax.csv`` of ``size`` and of ``audit`` differ), else None."""
    found = [f for f in OUTPUT_FILES if f.matches(name)]
    mine = [f for f in found if command in {c.split()[0] for c in f.commands}]
    return (mine or found or [None])[0]


def json_schema(name: str, command: str | None = None) -> dict:
    """The JSON Schema of a JSON output file (by file name), with ``$schema`` set."""
    f = find_output(name, command)
    if f is None or f.schema is None:
        raise KeyError(f"no JSON schema for {name!r}")
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": f.pattern, **f.schema}
