"""Schemas of ``ftsizing derivatives``' files (derivatives.json, derivatives.csv).

Registered with the other commands' in :data:`ftsizing.io.output_schemas.OUTPUT_FILES`.
"""

from __future__ import annotations

from ftsizing.io.schema_types import Column, names, num, obj, string

__all__ = ["DERIVATIVES_CSV", "DERIVATIVES_JSON"]

SI = "SI"
_COEFFICIENTS = {
    "Cl": "rolling-moment coefficient (on S b)",
    "Cm": "pitching-moment coefficient (on S c)",
    "Cn": "yawing-moment coefficient (on S b)",
    "CL": "lift coefficient (−Z / q S)",
    "CY": "side-force coefficient (Y / q S)",
    "CD": "drag coefficient (−X / q S)",
}
_AXES = {
    "X": "force along X (forward), N",
    "Y": "force along Y (right), N",
    "Z": "force along Z (down), N",
    "L": "rolling moment about the CG, N m",
    "M": "pitching moment about the CG, N m",
    "N": "yawing moment about the CG, N m",
}
_PER = "per rad of deflection (surfaces) or per unit thrust setting (rotors)"
_ENTRY = obj(
    "one effector's column",
    {
        **{k: num(f"{d}, {_PER}; null in hover (q = 0)", null=True) for k, d in _COEFFICIENTS.items()},
        **{k: num(f"{d}, {_PER}", SI) for k, d in _AXES.items()},
        "unit": string("the input's unit the column is per", enum=("rad", "1")),
        "kind": string("surface or rotor", enum=("surface", "rotor")),
        "source": string("textbook, vlm, or the rotor model (eq 34-36)"),
        "even": names("axes where the value is per |δ| (drag, eq 33)"),
    },
)
_REFERENCE = obj(
    "the condition and the reference values of the coefficients",
    {
        "model": string("model name"),
        "aero": string("aerodynamics source of the surfaces", enum=("textbook", "vlm")),
        "condition": string("flight condition"),
        "speed_m_s": num("airspeed", "m/s"),
        "air_density_kg_m3": num("air density", "kg/m**3"),
        "dynamic_pressure_Pa": num("q = ½ρV²", "Pa"),
        "area_m2": num("reference area S", "m**2", null=True),
        "span_m": num("reference span b", "m", null=True),
        "chord_m": num("reference chord c", "m", null=True),
        "moment_point_m": {
            "type": "array",
            "items": {"type": "number"},
            "unit": "m",
            "description": "moment reference (the CG), AVL geometry axes: x aft, y right, z up",
        },
        "alpha_deg": num("angle of attack trimmed in lift (vlm), null otherwise", "deg", null=True),
    },
)
DERIVATIVES_JSON = {
    "type": "object",
    "description": "every effector's column at the model's condition; keys: 'reference' and the "
    "effector names",
    "properties": {"reference": _REFERENCE},
    "required": ["reference"],
    "additionalProperties": _ENTRY,
    "x-keys": "effector",
}
DERIVATIVES_CSV = (
    Column("effector", "effector", "string", "1", "effector name"),
    Column("kind", "kind", "string", "1", "surface or rotor"),
    Column("unit", "unit", "string", "1", "the input's unit the row is per (rad, 1)"),
    Column("source", "source", "string", "1", "textbook, vlm, or the rotor model"),
    *[Column(f"{k}_SI", k, "number", SI, d) for k, d in _AXES.items()],
    *[Column(k, k, "number", "1", f"{d} (empty in hover)") for k, d in _COEFFICIENTS.items()],
    Column("even", "even", "string", "1", "axes where the value is per |δ|, space-separated"),
)
