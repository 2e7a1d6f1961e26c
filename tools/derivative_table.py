"""Print the estimated control derivatives beside the sizing paper's eq 83.

The estimate (:mod:`ftsizing.model.estimation`) is run on the paper's hybrid
geometry (``models/hybrid_fw_vtol_design.yaml``: Table 2, §VII, and the
assumptions it marks) and compared with the published matrix
(``models/hybrid_fw_vtol.yaml``, eq 83), one row per derivative that is non-zero
in either. Eq 83 writes the lift rotors' thrust as +Z; the estimate uses body
axes (Z down), so those rows are compared with the sign flipped. Nothing is tuned
to the published values: the differences are the method's (docs/estimation.md).

Run: python tools/derivative_table.py [--markdown]
"""

from __future__ import annotations

import argparse
import math

from ftsizing.model.estimation import compare_derivatives
from ftsizing.model.load import load_vehicle

ESTIMATED = "hybrid_fw_vtol_design"
PUBLISHED = "hybrid_fw_vtol"


def table_rows() -> list[dict]:
    """The comparison rows of :func:`~ftsizing.model.estimation.compare_derivatives`."""
    return compare_derivatives(load_vehicle(ESTIMATED), load_vehicle(PUBLISHED), published_thrust_up=True)


def format_table(rows, *, markdown: bool = False) -> str:
    """The rows as a plain-text (or Markdown) table."""
    head = ("effector", "axis", "part", "estimated", "eq 83", "ratio", "note")
    lines = []
    for r in rows:
        ratio = "—" if math.isnan(r["ratio"]) else f"{r['ratio']:.2f}"
        lines.append(
            (
                r["effector"],
                r["axis"],
                r["part"],
                f"{r['estimated']:+.3f}",
                f"{r['published']:+.3f}",
                ratio,
                r["note"],
            )
        )
    if markdown:
        out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        out += ["| " + " | ".join(row) + " |" for row in lines]
        return "\n".join(out)
    widths = [max(len(str(x)) for x in col) for col in zip(head, *lines)]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths)
    return "\n".join(
        [fmt.format(*head), fmt.format(*("-" * w for w in widths))] + [fmt.format(*row) for row in lines]
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = parser.parse_args(argv)
    print(
        f"{ESTIMATED} (estimated from the geometry) against {PUBLISHED} (eq 83), per rad or "
        "per unit thrust setting, N and N*m"
    )
    print(format_table(table_rows(), markdown=args.markdown))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
