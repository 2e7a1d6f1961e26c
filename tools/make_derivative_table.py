"""The Ultra Stick 25e's control derivatives from three sources, side by side, against eq 83.

1. the ``vlm`` source on ``models/ultrastick25e_design.yaml`` (AVL through OptVL on
   the geometry the model describes);
2. OptVL run directly on the UAV lab's AVL file (``../shared/data/ultrastick25e``),
   trimmed at the same C_L, moments about the same CG;
3. the ``textbook`` source on the same model;

and the sizing paper's flight-identified model (eq 83, ``models/fixed_wing_ultrastick25e.yaml``).
Per rad, N and N m, ftsizing's body axes, 19 m/s, ρ 1.225 kg/m³. Even rows (the drag of a
deflected surface, eq 33) are Raymer's in both sources: AVL has no profile drag, so the
file's column is empty there. The AVL file moves both elevator halves together: a half's
X, Z and M are half the file's, its L, Y and N are not in the file.

Run: python tools/make_derivative_table.py [--write | --check]
(``--write`` replaces the table in docs/estimation.md, ``--check`` exits 1 if it is stale.)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from ftsizing.model.aero import dimensional, surface_derivatives
from ftsizing.model.aero.vlm import solve_avl_file
from ftsizing.model.load import load_vehicle

ROOT = Path(__file__).resolve().parents[1]
AVL = ROOT.parent / "shared" / "data" / "ultrastick25e" / "UltraStick25e.avl"
DOC = ROOT / "docs" / "estimation.md"
BEGIN, END = "<!-- derivative-sources:begin -->", "<!-- derivative-sources:end -->"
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


def _replace(text: str, table: str) -> str:
    start, end = text.index(BEGIN), text.index(END) + len(END)
    return text[:start] + table + text[end:]


def documented_table() -> str:
    """The table docs/estimation.md holds now, markers included."""
    text = DOC.read_text(encoding="utf-8")
    return text[text.index(BEGIN) : text.index(END) + len(END)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--write", action="store_true", help="replace the table in docs/estimation.md")
    group.add_argument("--check", action="store_true", help="exit 1 if docs/estimation.md's table is stale")
    args = parser.parse_args(argv)
    table = markdown_table()
    if args.write:
        DOC.write_text(_replace(DOC.read_text(encoding="utf-8"), table), encoding="utf-8")
        print(f"wrote the table into {DOC.relative_to(ROOT)}")
        return 0
    if args.check:
        if documented_table() != table:
            print("docs/estimation.md: the derivative-sources table is out of date", file=sys.stderr)
            return 1
        return 0
    print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
