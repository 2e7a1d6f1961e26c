"""``ftsizing derivatives MODEL``: every effector's column, dimensional and as coefficients.

Prints, at the model's first condition (or ``--condition``), each effector's
derivatives X Y Z L M N (SI, per rad of deflection or per unit thrust setting;
``*`` marks a value per |δ|, the even drag terms of eq 33) and the same as
coefficients Cl Cm Cn CL CY CD per rad, with the reference area, span, chord,
dynamic pressure and moment reference point used. ``--aero`` chooses the
surfaces' source over the model's ``aero`` (``vlm`` needs the ``[vlm]`` extra).
``--json``/``--csv`` write the same (docs/outputs.md), never over a file without
``--force``.
"""

from __future__ import annotations

from ftsizing.io.errors import InputError

__all__ = ["add_parser", "derivatives_command", "format_derivatives"]


def add_parser(sub) -> None:
    """Register ``derivatives`` on the ``ftsizing`` sub-command parser."""
    p = sub.add_parser(
        "derivatives",
        help="print every effector's control derivatives (SI and coefficients)",
        description="Every effector's column of a configuration model at one of its conditions, "
        "dimensional (SI) and as coefficients, from the textbook or the vortex-lattice source.",
    )
    p.add_argument(
        "model", help="bundled configuration model name (e.g. ultrastick25e_design) or a YAML path"
    )
    p.add_argument(
        "--aero",
        choices=("textbook", "vlm"),
        help="aerodynamics source of the surfaces (default: the model's)",
    )
    p.add_argument("--condition", metavar="NAME", help="one of the model's conditions (default: the first)")
    p.add_argument("--json", metavar="FILE", help="also write the document as JSON here")
    p.add_argument("--csv", metavar="FILE", help="also write one row per effector as CSV here")
    p.add_argument("--force", action="store_true", help="overwrite existing --json/--csv files")
    p.set_defaults(func=derivatives_command)


def _design(name):
    from ftsizing.model.load import load_vehicle

    vehicle = load_vehicle(name)
    design = getattr(vehicle, "design", None)
    if design is None:
        raise InputError(
            "is a derivative table, not a configuration model (a design with configuration:); "
            "its derivatives are the file's",
            source=getattr(vehicle, "source", None) or str(name),
            field="configuration",
        )
    return design


def derivatives_command(args) -> int:
    """Print (and write) the derivatives of ``args.model``; see the module docstring."""
    from ftsizing.io.derivative_schemas import DERIVATIVES_CSV
    from ftsizing.io.results import csv_text, json_text, write_new
    from ftsizing.io.rundir import check_new_files
    from ftsizing.model.aero import derivative_summary

    check_new_files(args.json, args.csv, force=args.force)
    design = _design(args.model)
    try:
        doc = derivative_summary(design, source=args.aero, condition=args.condition)
    except InputError as exc:
        raise exc.located(design.source if exc.source is None else None) from None
    print(format_derivatives(doc), end="")
    if args.json:
        write_new(args.json, json_text(doc), force=args.force)
    if args.csv:
        rows = [{"effector": k, **v, "even": " ".join(v["even"])} for k, v in doc.items() if k != "reference"]
        write_new(args.csv, csv_text(DERIVATIVES_CSV, rows), force=args.force)
    return 0


def _cell(x, star=False) -> str:
    return f"{'—':>10} " if x is None else f"{x:>10.4g}{'*' if star else ' '}"


def format_derivatives(doc: dict) -> str:
    """The text ``ftsizing derivatives`` prints for a :func:`~ftsizing.model.aero.derivative_summary`.

    Parameters
    ----------
    doc : dict

    Returns
    -------
    str
    """
    r = doc["reference"]
    effectors = {k: v for k, v in doc.items() if k != "reference"}
    point = ", ".join(f"{x:.4g}" for x in r["moment_point_m"])
    alpha = f", α {r['alpha_deg']:.2f}° (trimmed in lift)" if r["alpha_deg"] is not None else ""
    ref = (
        f"S {r['area_m2']:.4g} m², b {r['span_m']:.4g} m, c {r['chord_m']:.4g} m"
        if r["area_m2"]
        else "no wing: no coefficients"
    )
    lines = [
        f"{r['model']} at {r['condition']} ({r['speed_m_s']:g} m/s, ρ {r['air_density_kg_m3']:g} kg/m³), "
        f"surfaces from the {r['aero']} source{alpha}",
        f"reference: {ref}, q {r['dynamic_pressure_Pa']:.4g} Pa, "
        f"moment point ({point}) m (x aft, y right, z up: the CG)",
        "",
        "dimensional: N and N m per rad (surfaces) or per unit setting (rotors); * per |δ| (drag, eq 33)",
        f"{'effector':<10} {'unit':<5}" + "".join(f"{a:>11}" for a in ("X", "Y", "Z", "L", "M", "N")),
    ]
    for name, e in effectors.items():
        cells = "".join(_cell(e[a], a in e["even"]) for a in ("X", "Y", "Z", "L", "M", "N"))
        lines.append(f"{name:<10} {e['unit']:<5}{cells}")
    lines += [
        "",
        "coefficients, per rad (rotors per unit setting); * per |δ|",
        f"{'effector':<10} {'unit':<5}" + "".join(f"{c:>11}" for c in ("Cl", "Cm", "Cn", "CL", "CY", "CD")),
    ]
    axis_of = {"Cl": "L", "Cm": "M", "Cn": "N", "CL": "Z", "CY": "Y", "CD": "X"}
    for name, e in effectors.items():
        cells = "".join(_cell(e[c], axis_of[c] in e["even"]) for c in ("Cl", "Cm", "Cn", "CL", "CY", "CD"))
        lines.append(f"{name:<10} {e['unit']:<5}{cells}")
    return "\n".join(lines) + "\n"
