"""The Ultra Stick 25e's control derivatives from three sources, side by side, against eq 83.

1. the ``vlm`` source on ``models/ultrastick25e_design.yaml`` (AVL through OptVL on
   the geometry the model describes);
2. OptVL run directly on the UAV lab's AVL file (``tests/data/ultrastick25e``),
   trimmed at the same C_L, moments about the same CG;
3. the ``textbook`` source on the same model;

and the sizing paper's flight-identified model (eq 83, ``models/fixed_wing_ultrastick25e.yaml``).
Per rad, N and N m, ftsizing's body axes, 19 m/s, ρ 1.225 kg/m³. Even rows (the drag of a
deflected surface, eq 33) are Raymer's in both sources: AVL has no profile drag, so the
file's column is empty there. The AVL file moves both elevator halves together: a half's
X, Z and M are half the file's, its L, Y and N are not in the file.

Then Tables 3, 4 and 5 of the sizing paper recomputed under each source: the paper's
models (``fixed_wing_ultrastick25e``, ``hybrid_fw_vtol``: limits, inertia, u0, state
matrix, rotors as published) with their five surfaces' columns replaced by the
source's, the scenarios as bundled (``paper_loss_of_effectiveness``,
``paper_lock_in_place``, ``paper_sizing``: ρ_ref, K ≤ 3, α_min = 0.25).

Run: python tools/make_derivative_table.py [--write | --check]
(``--write`` replaces both tables in docs/estimation.md, ``--check`` exits 1 if one is stale.)
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

import ftsizing as fts
from ftsizing.model.aero import dimensional, surface_derivatives
from ftsizing.model.aero.vlm import solve_avl_file
from ftsizing.model.load import load_vehicle

ROOT = Path(__file__).resolve().parents[1]
AVL = ROOT / "tests" / "data" / "ultrastick25e" / "UltraStick25e.avl"
DOC = ROOT / "docs" / "estimation.md"
BEGIN, END = "<!-- derivative-sources:begin -->", "<!-- derivative-sources:end -->"
TABLES_BEGIN, TABLES_END = "<!-- source-tables:begin -->", "<!-- source-tables:end -->"
SOURCES = ("eq 83", "textbook", "vlm")
TABLES = (("Table 3", "paper_loss_of_effectiveness"), ("Table 4", "paper_lock_in_place"))
MODEL, PUBLISHED = "ultrastick25e_design", "fixed_wing_ultrastick25e"
IN = 0.0254
AXES = ("X", "Y", "Z", "L", "M", "N")
#: effector -> (AVL file control, share of it: elevator halves are half the file's delev)
FILE_CONTROL = {
    "rho1": ("dailR", 1.0),
    "rho2": ("dailL", 1.0),
    "eta1": ("delev", 0.5),
    "eta2": ("delev", 0.5),
}
FILE_CONTROL["zeta"] = ("drud", 1.0)
#: axes of a half elevator the file cannot give (it moves both halves together)
NOT_IN_FILE = {"eta1": ("Y", "L", "N"), "eta2": ("Y", "L", "N")}


def columns() -> dict:
    """Per effector: the three sources' (6,) columns, eq 83's, and the even mask."""
    design = load_vehicle(MODEL).design
    cond = design.conditions[0]
    rho = design.inputs["data:environment:air_density"]
    vlm = surface_derivatives(design, speed=cond.speed, density=rho, source="vlm")
    textbook = surface_derivatives(design, speed=cond.speed, density=rho, source="textbook")
    cg = design.spec.geometry.reference.point
    direct, ref = solve_avl_file(AVL, vlm.solution.cl, reference_point=cg)
    S, b, c = ref["Sref"] * IN**2, ref["Bref"] * IN, ref["Cref"] * IN
    published = load_vehicle(PUBLISHED)
    out = {}
    for i, name in enumerate(vlm.effectors):
        control, share = FILE_CONTROL[name]
        file_col = share * dimensional(direct.control(control), vlm.q, S, b, c)
        out[name] = {
            "vlm": vlm.columns[:, i],
            "file": file_col,
            "textbook": textbook.columns[:, i],
            "eq83": published.effector(name).derivatives,
            "even": vlm.even[:, i],
        }
    return out


def _fmt(x) -> str:
    return "—" if x is None else f"{x:+.3f}"


def _ratio(a, b) -> str:
    return "—" if a is None or b is None or abs(b) < 1e-9 else f"{a / b:.2f}"


def table_rows() -> list[tuple[str, ...]]:
    """One row per derivative non-zero (above 1e-3 of its column) in a source or in eq 83."""
    rows = []
    for name, col in columns().items():
        scale = max(np.max(np.abs(col[k])) for k in ("vlm", "textbook", "eq83"))
        for a, axis in enumerate(AXES):
            even = bool(col["even"][a])
            values = {k: float(col[k][a]) for k in ("vlm", "file", "textbook", "eq83")}
            if max(abs(values[k]) for k in ("vlm", "textbook", "eq83")) <= 1e-3 * scale:
                continue
            if even or axis in NOT_IN_FILE.get(name, ()):
                values["file"] = None
            eq83 = values["eq83"] if abs(values["eq83"]) > 0 else None
            rows.append(
                (
                    name,
                    axis,
                    "even" if even else "linear",
                    _fmt(values["vlm"]),
                    _fmt(values["file"]),
                    _fmt(values["textbook"]),
                    _fmt(eq83),
                    _ratio(values["vlm"], eq83),
                    _ratio(values["textbook"], eq83),
                )
            )
    return rows


HEAD = ("effector", "axis", "part", "vlm", "OptVL on the AVL file", "textbook", "eq 83", "vlm / eq 83")
HEAD = (*HEAD, "textbook / eq 83")


def markdown_table() -> str:
    """The table as Markdown, between its markers."""
    lines = ["| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
    lines += ["| " + " | ".join(r) + " |" for r in table_rows()]
    return "\n".join([BEGIN, *lines, END])


def source_columns() -> dict:
    """Source -> {surface: (6,) column} at the model's condition (eq 83: None, the paper's own)."""
    design = load_vehicle(MODEL).design
    cond = design.conditions[0]
    rho = design.inputs["data:environment:air_density"]
    out = {"eq 83": None}
    for source in ("textbook", "vlm"):
        d = surface_derivatives(design, speed=cond.speed, density=rho, source=source)
        out[source] = dict(zip(d.effectors, d.columns.T, strict=True))
    return out


def _with_columns(vehicle, columns):
    """The published vehicle with its surfaces' columns replaced (everything else as published)."""
    if columns is None:
        return vehicle
    effectors = tuple(
        dataclasses.replace(e, derivatives=np.array(columns[e.name])) if e.name in columns else e
        for e in vehicle.effectors
    )
    return dataclasses.replace(vehicle, effectors=effectors)


def _study(name, columns):
    study = fts.load_scenario(name)
    study.vehicles = {k: _with_columns(v, columns) for k, v in study.vehicles.items()}
    return study


def verdict_rows(name: str, cols: dict) -> tuple[list[tuple[str, ...]], dict]:
    """Rows (label, then per source and vehicle: verdict and the smallest max XACAI) and ρ_ref."""
    cells, order, rho = {}, [], {}
    for source, columns in cols.items():
        table = fts.run_assessment(_study(name, columns))
        rho[source] = table.meta["rho_ref"]
        for r in table:
            key = (r["label"], r["vehicle"])
            if key not in order:
                order.append(key)
            ok, worst = cells.get((source, key), (True, np.inf))
            cells[(source, key)] = (ok and bool(r["controllable"]), min(worst, float(r["max_xacai"])))
    labels = list(dict.fromkeys(label for label, _ in order))
    vehicles = list(dict.fromkeys(v for _, v in order))
    rows = []
    for label in labels:
        row = [label]
        for source in cols:
            for v in vehicles:
                cell = cells.get((source, (label, v)))
                row.append("" if cell is None else f"{'yes' if cell[0] else 'no'} {cell[1]:.2f}")
        rows.append(tuple(row))
    return rows, rho, vehicles


def kmax_rows(cols: dict) -> tuple[list[tuple[str, ...]], list[str]]:
    """Table 5 under each source: α, ρ_ref, the sized scenarios and K_max per effector (XACAI)."""
    rows, names = [], None
    for source, columns in cols.items():
        doc = fts.size(_study("paper_sizing", columns)).to_dict()
        names = doc["effectors"]
        for case in doc["cases"]:
            if case["index"] != "xacai":
                continue
            k = case["kmax"]
            rows.append(
                (
                    source,
                    f"{case['alpha']:g}",
                    f"{case['rho_ref']:.3f}",
                    f"{doc['controllable']}/{doc['enumerated']}",
                    *(f"{k[n]:.2f}" for n in names),
                )
            )
    return rows, names


def _md(head, rows) -> list[str]:
    return [
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
        *("| " + " | ".join(r) + " |" for r in rows),
    ]


def tables_markdown() -> str:
    """Tables 3, 4 and 5 under the three sources, as Markdown between their markers."""
    cols = source_columns()
    out = [TABLES_BEGIN]
    for title, scenario in TABLES:
        rows, rho, vehicles = verdict_rows(scenario, cols)
        head = ["failure", *(f"{s}: {v}" for s in cols for v in vehicles)]
        refs = ", ".join(f"{s} {rho[s]:.3f}" for s in cols)
        out += [f"{title} (`{scenario}`): controllable, and the smallest max XACAI (K ≤ 3); ρ_ref {refs}", ""]
        out += [*_md(head, rows), ""]
    rows, names = kmax_rows(cols)
    out += ["Table 5 (`paper_sizing`, XACAI): K_max per effector", ""]
    out += _md(["source", "α", "ρ_ref", "sized", *names], rows)
    return "\n".join([*out, TABLES_END])


def _replace(text: str, table: str, begin: str = BEGIN, end: str = END) -> str:
    start, stop = text.index(begin), text.index(end) + len(end)
    return text[:start] + table + text[stop:]


def documented_table(begin: str = BEGIN, end: str = END) -> str:
    """A table docs/estimation.md holds now, markers included (default: the derivatives')."""
    text = DOC.read_text(encoding="utf-8")
    return text[text.index(begin) : text.index(end) + len(end)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--write", action="store_true", help="replace the table in docs/estimation.md")
    group.add_argument("--check", action="store_true", help="exit 1 if docs/estimation.md's table is stale")
    args = parser.parse_args(argv)
    table, tables = markdown_table(), tables_markdown()
    if args.write:
        text = _replace(DOC.read_text(encoding="utf-8"), table)
        DOC.write_text(_replace(text, tables, TABLES_BEGIN, TABLES_END), encoding="utf-8")
        print(f"wrote the tables into {DOC.relative_to(ROOT)}")
        return 0
    if args.check:
        stale = [
            what
            for what, now, (b, e) in (
                ("derivative-sources", table, (BEGIN, END)),
                ("source-tables", tables, (TABLES_BEGIN, TABLES_END)),
            )
            if documented_table(b, e) != now
        ]
        for what in stale:
            print(f"docs/estimation.md: the {what} table is out of date", file=sys.stderr)
        return 1 if stale else 0
    print(table, tables, sep="\n\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
