"""Every effector's column of a design at a condition, dimensional and as coefficients.

The document ``ftsizing derivatives`` prints and writes: one entry per effector
(the surfaces from the chosen aerodynamics source, the rotors from eq 34-36),
keyed by its name, then by the coefficient names ``Cl Cm Cn CL CY CD`` (per rad;
a rotor's per unit thrust setting) and the forces and moments ``X Y Z L M N``
(SI), with the reference values used under ``reference``.
"""

from __future__ import annotations

from ftsizing.io.errors import InputError
from ftsizing.io.variables import AIR_DENSITY, SPAN, WING_AREA, WING_MAC
from ftsizing.model.aero.axes import COEFFICIENT_NAMES, coefficients
from ftsizing.model.aero.sources import surface_derivatives

__all__ = ["AXES", "COEFFICIENT_ORDER", "derivative_summary"]

AXES = ("X", "Y", "Z", "L", "M", "N")
#: The order of the coefficients in the document (moments first, as AVL prints them).
COEFFICIENT_ORDER = ("Cl", "Cm", "Cn", "CL", "CY", "CD")


def _condition(design, name):
    if name is None:
        return design.conditions[0]
    for c in design.conditions:
        if c.name == name:
            return c
    raise InputError(
        f"no condition {name!r}; the model has {', '.join(c.name for c in design.conditions)}",
        source=design.source,
        field="--condition",
    )


def derivative_summary(design, *, source: str | None = None, condition: str | None = None) -> dict:
    """The derivatives document of ``design`` (a Configuration) at one of its conditions.

    Parameters
    ----------
    design : Configuration
    source : {'textbook', 'vlm'}, optional
        Default: the model's ``aero``.
    condition : str, optional
        A condition's name (default the model's first).

    Returns
    -------
    dict
        ``reference``: model, aero source, condition, speed (m/s), density (kg/m³),
        dynamic pressure (Pa), reference area (m²), span and chord (m), moment point
        (m, AVL geometry axes x aft, y right, z up; the CG), trimmed α (deg, vlm);
        then one entry per effector: ``Cl Cm Cn CL CY CD`` (null in hover, q = 0),
        ``X Y Z L M N`` (N, N m per rad or per unit setting), ``unit``, ``kind``,
        ``source`` and ``even`` (the axes where the value is per |δ|, eq 33).
    """
    cond = _condition(design, condition)
    source = source or design.spec.aero
    rho = cond.air_density if cond.air_density is not None else design.inputs[AIR_DENSITY]
    aero = None
    if design.spec.surfaces or source != "textbook":  # vlm without surfaces: an InputError says why
        aero = surface_derivatives(design, speed=cond.speed, density=rho, source=source)
    vehicle = design.at_condition(cond, aero=source)  # the same solution, from the cache
    q = 0.5 * rho * cond.speed**2
    ref = dict(aero.reference) if aero is not None else _rotor_reference(design)
    reference = {
        "model": design.name,
        "aero": source,
        "condition": cond.name,
        "speed_m_s": float(cond.speed),
        "air_density_kg_m3": float(rho),
        "dynamic_pressure_Pa": float(q),
        "area_m2": ref["area_m2"],
        "span_m": ref["span_m"],
        "chord_m": ref["chord_m"],
        "moment_point_m": ref["point_m"],
        "alpha_deg": None if aero is None or aero.solution is None else aero.solution.alpha_deg,
    }
    doc = {"reference": reference}
    surfaces = {s.name for s in design.spec.surfaces}
    for e in vehicle.effectors:
        if e.name == "reference":
            raise InputError(
                "an effector may not be named 'reference' here", source=design.source, field="surfaces"
            )
        d = [float(x) for x in e.derivatives]
        entry = dict.fromkeys(COEFFICIENT_ORDER)
        if q > 0 and ref["area_m2"]:
            c = coefficients(d, q, ref["area_m2"], ref["span_m"], ref["chord_m"])
            entry.update({k: float(x) for k, x in zip(COEFFICIENT_NAMES, c, strict=True)})
        entry.update(dict(zip(AXES, d, strict=True)))
        entry.update(
            unit="rad" if e.kind == "surface" else "1",
            kind=e.kind,
            source=(source if e.name in surfaces else "rotor model (eq 34-36)"),
            even=list(e.even),
        )
        doc[e.name] = entry
    return doc


def _rotor_reference(design) -> dict:
    v = design.inputs
    return {
        "area_m2": v.get(WING_AREA),
        "span_m": v.get(SPAN),
        "chord_m": v.get(WING_MAC),
        "point_m": [0.0, 0.0, 0.0],
    }
