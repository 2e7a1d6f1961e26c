"""The columns of every CSV file the commands write, defined once.

Each is a tuple of :class:`~ftsizing.io.schema_types.Column` (name pattern, JSON key,
type, unit, meaning); the CSV writers build their headers from them and
``docs/outputs.md`` lists them. Gathered, with the JSON Schemas, in
:mod:`ftsizing.io.output_schemas`.
"""

from __future__ import annotations

from ftsizing.io.schema_types import GLOSSARY, Column

__all__ = [
    "ASSESSMENT_CSV",
    "DOE_CSV",
    "KMAX_BY_CONDITION_CSV",
    "KMAX_CSV",
    "MDAO_CASES_CSV",
    "MDAO_HISTORY_CSV",
    "SCENARIOS_CSV",
]

SI = "SI"
_EFF = "effector"
ASSESSMENT_CSV = (
    Column(
        "condition", "condition", "string", "1", "flight condition (a study over conditions)", optional=True
    ),
    Column("speed_m_s", "speed_m_s", "number", "m/s", "the condition's airspeed", optional=True),
    Column("rho_ref_SI", "rho_ref", "number", SI, "ρ_ref at the condition", optional=True),
    Column("vehicle", "vehicle", "string", "1", "vehicle name"),
    Column("group", "group", "string", "1", GLOSSARY["group"]),
    Column("label", "label", "string", "1", "the entry's label (empty without one)"),
    Column("failure", "failure", "string", "1", "the concrete failure case reported"),
    Column("variants", "variants", "integer", "1", GLOSSARY["variants"]),
    Column("controllable", "controllable", "boolean", "1", "the verdict"),
    Column("xacai_SI", "xacai", "number", SI, "XACAI as sized"),
    Column(
        "max_xacai_SI", "max_xacai", "number", SI, "largest XACAI within 1 ≤ K ≤ k_cap (empty: LP failed)"
    ),
    Column("max_xacai_status", "max_xacai_status", "string", "1", GLOSSARY["max_xacai_status"]),
    Column("required_SI", "required", "number", SI, "α_min ρ_ref"),
    Column("binding", "binding", "string", "1", "effectors of the binding subset, separated by spaces"),
    Column("rank", "rank", "integer", "1", "PBH rank"),
    Column("rank_full", "rank_full", "boolean", "1", "PBH rank full"),
    Column("rank_margin", "rank_margin", "number", "1", "relative PBH margin"),
    Column("trim_residual_SI", "trim_residual", "number", SI, "trim residual"),
    Column("index", "index", "string", "1", "verdict index"),
    Column("exact_SI", "exact", "number", SI, "exact index as sized (index exact)"),
    Column("exact_lower_SI", "exact_lower", "number", SI, "its certified lower bound"),
    Column("exact_upper_SI", "exact_upper", "number", SI, "its certified upper bound"),
    Column("max_exact_SI", "max_exact", "number", SI, "exact index at K = k_cap"),
    Column(
        "K_authority_{effector}",
        "K_authority",
        "number",
        "1",
        GLOSSARY["K_authority"] + " (empty: failed or absent effector)",
        per=_EFF,
    ),
    Column("delta0_{effector}{unit}", "delta0", "number", "effector", "trimmed input δ0'", per=_EFF),
)
KMAX_CSV = (
    Column("index", "index", "string", "1", "sizing index"),
    Column("case", "case", "integer", "1", "case number"),
    Column("condition", "condition", "string", "1", "flight condition (branch conditions)", optional=True),
    Column("alpha", "alpha", "number", "1", "α"),
    Column("effector", "effector", "string", "1", "effector name"),
    Column("kmax", "kmax", "number", "1", "K_max (eq 53); empty when no scenario met the requirement"),
    Column("kmax_driver", "driver", "string", "1", "failure scenario giving K_max; empty where K_max = 1"),
    Column(
        "not_met",
        "not_met",
        "integer",
        "1",
        "scenarios of this case whose requirement could not be met (left out of K_max; "
        + GLOSSARY["unmet"]
        + ")",
        optional=True,
    ),
)
KMAX_BY_CONDITION_CSV = (
    Column("index", "index", "string", "1", "sizing index"),
    Column("case", "case", "integer", "1", "case number"),
    Column("alpha", "alpha", "number", "1", "α"),
    Column("condition", "condition", "string", "1", "flight condition"),
    Column("speed_m_s", "speed_m_s", "number", "m/s", "its airspeed"),
    Column("rho_ref_SI", "rho_ref", "number", SI, "ρ_ref there"),
    Column("sized", "sized", "integer", "1", "scenarios sized there"),
    Column("not_met", "not_met", "integer", "1", "scenarios whose requirement was not met there"),
    Column("K_{effector}", "K", "number", "1", "K_max of the effector at this condition alone", per=_EFF),
)
SCENARIOS_CSV = (
    Column("index", "index", "string", "1", "sizing index"),
    Column("case", "case", "integer", "1", "case number"),
    Column("alpha", "alpha", "number", "1", "α"),
    Column("failure", "failure", "string", "1", "concrete failure scenario"),
    Column("status", "status", "string", "1", "optimal, unbalanced, infeasible, failed"),
    Column("condition", "condition", "string", "1", "flight condition (branch conditions)", optional=True),
    Column("xacai_SI", "xacai", "number", SI, "XACAI of the sized design"),
    Column("authority_SI", "authority", "number", SI, "sizing index of the sized design"),
    Column("required_SI", "required", "number", SI, "α ρ_ref"),
    Column("objective", "objective", "number", "1", "eq 52 objective"),
    Column("residual_SI", "residual", "number", SI, "allocation residual"),
    Column("solve_time_s", "solve_time_s", "number", "s", "wall time of the solve"),
    Column("reason", "reason", "string", "1", "why not met; empty when met"),
    Column("K_{effector}", "K", "number", "1", "sizing factor", per=_EFF),
    Column("delta0_{effector}{unit}", "delta0", "number", "effector", "trimmed input δ0'", per=_EFF),
)
MDAO_CASES_CSV = (
    Column("condition", "condition", "string", "1", "flight condition (several conditions)", optional=True),
    Column("failure", "failure", "string", "1", "concrete failure case"),
    Column("xacai_SI", "xacai", "number", SI, "XACAI as sized"),
    Column("max_xacai_SI", "max_xacai", "number", SI, "largest XACAI within the K cap"),
    Column("potentially_controllable", "potentially_controllable", "boolean", "1", "screened in"),
    Column("status", "status", "string", "1", "sizing status"),
    Column("kmax_of_case", "K_max_of_case", "number", "1", "largest K of the case"),
    Column("rank_margin", "rank_margin", "number", "1", "relative PBH margin"),
    Column("rank_full", "rank_full", "boolean", "1", "PBH rank full"),
    Column("controllable", "controllable", "boolean", "1", "verdict"),
    Column("K_{effector}", "K", "number", "1", "sizing factor of the case", per=_EFF),
)
MDAO_HISTORY_CSV = (
    Column("iteration", "iteration", "integer", "1", "NonlinearBlockGS iteration, from 1"),
    Column(
        "residual_mixed",
        "residual",
        "number",
        "mixed",
        "residual norm: the change of the loop's "
        "outputs, a norm over entries in kg, N, m² and dimensionless ones",
    ),
    Column("MTOW_kg", "MTOW_kg", "number", "kg", "MTOW of the pass"),
    Column("kmax_{effector}", "kmax", "number", "1", "K_max of the pass", per=_EFF),
)
DOE_CSV = (
    Column("index", "index", "integer", "1", "case number, 0-based, generator order"),
    Column(
        "{variable}{unit}",
        "",
        "number",
        "see units",
        "a design variable or scalar response by FAST-OAD name, its unit suffixed (data:weight:mtow_kg)",
    ),
    Column(
        "{variable}_{effector}",
        "",
        "number",
        "see units",
        "a per-effector response, one column per effector (data:sizing:K_max_tau1)",
    ),
    Column("{variable}_max", "", "number", "see units", "the largest entry of a per-effector response"),
    Column("{variable}_max_effector", "", "string", "1", "the effector that holds it"),
)
