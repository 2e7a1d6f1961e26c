"""Schemas of ``ftsizing audit``'s files (assessment.csv/json, kmax.csv, audit.json).

Registered with the other commands' in :data:`ftsizing.io.output_schemas.OUTPUT_FILES`.
"""

from __future__ import annotations

from ftsizing.io.schema_types import GLOSSARY, Column, boolean, by_name, integer, names, num, obj, string

__all__ = ["AUDIT_ASSESSMENT_CSV", "AUDIT_ASSESSMENT_JSON", "AUDIT_JSON", "AUDIT_KMAX_CSV"]

SI = "SI"
_AUDIT_IX = (("xacai", "XACAI"), ("exact", "exact index"))
AUDIT_ASSESSMENT_CSV = (
    Column("scenario", "scenario", "string", "1", "assessed scenario"),
    Column("vehicle", "vehicle", "string", "1", "vehicle"),
    Column("group", "group", "string", "1", GLOSSARY["group"]),
    Column("label", "label", "string", "1", "the entry's label (empty without one)"),
    *[
        c
        for ix, name in _AUDIT_IX
        for c in (
            Column(f"{ix}_SI", ix, "number", SI, f"{name} as sized", optional=True),
            Column(
                f"max_{ix}_SI", f"max_{ix}", "number", SI, f"largest {name} within the K cap", optional=True
            ),
            Column(
                f"controllable_{ix}",
                f"controllable_{ix}",
                "boolean",
                "1",
                f"verdict under the {name}",
                optional=True,
            ),
            Column(
                f"failure_{ix}",
                f"failure_{ix}",
                "string",
                "1",
                f"the worst concrete case under the {name}",
                optional=True,
            ),
        )
    ],
    Column(
        "exact_lower_SI",
        "exact_lower",
        "number",
        SI,
        "certified lower bound of the exact index",
        optional=True,
    ),
    Column("exact_upper_SI", "exact_upper", "number", SI, "certified upper bound", optional=True),
    Column("changed", "changed", "boolean", "1", "the verdicts differ between the indices"),
)
AUDIT_KMAX_CSV = (
    Column("case", "case", "integer", "1", "case number"),
    Column("alpha", "alpha", "number", "1", "α"),
    Column("effector", "effector", "string", "1", "effector"),
    *[
        c
        for ix, name in _AUDIT_IX
        for c in (
            Column(f"kmax_{ix}", f"kmax_{ix}", "number", "1", f"K_max sized under the {name}", optional=True),
            Column(
                f"kmax_driver_{ix}",
                f"driver_{ix}",
                "string",
                "1",
                "its driving failure scenario",
                optional=True,
            ),
        )
    ],
)
_AUDIT_ROW = {
    "type": "object",
    "description": "one failure entry under each index: the columns of "
    "the audit's assessment.csv, by their JSON names (xacai, max_xacai, controllable_xacai, "
    "failure_xacai, the same for exact, exact_lower, exact_upper)",
    "properties": {
        "scenario": string("scenario"),
        "vehicle": string("vehicle"),
        "group": string(GLOSSARY["group"]),
        "label": string("label", null=True),
        "changed": boolean("the verdicts differ"),
    },
    "required": ["scenario", "vehicle", "group", "label", "changed"],
    "additionalProperties": {
        "type": ["number", "string", "boolean", "null"],
        "description": "a value under one index",
    },
}
_AUDIT_REFS = by_name(
    by_name(num("ρ_ref under that index", SI, null=True), "per index", "index"),
    "ρ_ref per assessed scenario and index",
    "scenario",
)
AUDIT_ASSESSMENT_JSON = obj(
    "the audit's assessments side by side",
    {
        "scenario": string("the audit scenario"),
        "rho_ref": _AUDIT_REFS,
        "rows": {"type": "array", "description": "one per failure entry", "items": _AUDIT_ROW},
    },
)
AUDIT_JSON = obj(
    "the authority-index audit (docs/exact_index_audit.md)",
    {
        "scenario": string("the audit scenario"),
        "indices": names("the indices compared"),
        "rho_ref": _AUDIT_REFS,
        "rows": {"type": "array", "description": "one per failure entry", "items": _AUDIT_ROW},
        "changed": names("the entries whose verdict changes, 'scenario: vehicle group'"),
        "kmax": {
            "type": "array",
            "description": "K_max per (case, effector) under each index",
            "items": {
                "type": "object",
                "description": "the columns of the audit's kmax.csv by their JSON names "
                "(case, alpha, effector, kmax_<index>, driver_<index>)",
                "additionalProperties": {
                    "type": ["number", "integer", "string", "null"],
                    "description": "a value",
                },
            },
        },
        "sizing": by_name(
            obj(
                "the sizing under one index",
                {
                    "rho_ref": num("ρ_ref", SI),
                    "enumerated": integer("scenarios enumerated"),
                    "controllable": integer("screened controllable"),
                    "cases": {
                        "type": "array",
                        "description": "per case",
                        "items": obj(
                            "a case",
                            {
                                "case": integer("case number"),
                                "alpha": num("α"),
                                "not_met": names("scenarios not met"),
                            },
                        ),
                    },
                },
            ),
            "per index",
            "index",
        ),
    },
)
