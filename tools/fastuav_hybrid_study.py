"""FAST-UAV's hybrid VTOL without and with fault tolerance (docs/fastuav.md).

Runs FAST-UAV's own hybrid MDO (``hybrid_mdo.yaml``, ``fastuav==0.2.0b0``) from its
``problem_inputs_hybrid.xml`` with the ftsizing systems added, as FAST-UAV's quad (four
lift rotors, spins NPNP) and with FAST-UAV's coaxial arms (``is_coaxial`` 1, eight lift
rotors, NPPNNPPN), each without the fault-tolerance constraint (FAST-UAV's design, the
block reporting) and with it (the shipped ``fastuav_hybrid_fault_tolerance.yaml``: lift
T/W free, every sizable case keeps α ρ_ref). Prints the Markdown table of docs/fastuav.md
and each run's wall time.

Run: python tools/fastuav_hybrid_study.py [--out DIR]
"""

from __future__ import annotations

import argparse
import importlib.resources
import tempfile
import time
from pathlib import Path

import numpy as np
from ruamel.yaml import YAML

FT = "data:fault_tolerance:hybrid"
COLUMNS = [
    ("MTOW (kg)", "data:weight:mtow", "{:.2f}"),
    ("lift T/W", "mission:sizing:thrust_weight_ratio:multirotor", "{:.2f}"),
    ("lift propeller D (m)", "data:propulsion:multirotor:propeller:diameter", "{:.3f}"),
    ("lift motor torque (N·m)", "data:propulsion:multirotor:motor:torque:max", "{:.3f}"),
    ("batteries MR + FW (kg)", "batteries", "{:.2f}"),
    ("cruise endurance (min)", "data:performance:endurance:cruise", "{:.1f}"),
    ("range (km)", "data:performance:range:cruise", "{:.1f}"),
    ("surfaces' mass (kg)", f"{FT}:control_surfaces:mass", "{:.3f}"),
]
SCALE = {"data:performance:range:cruise": 1e-3}
CASES = [  # (label, spin pattern (None: FAST-UAV alone), coaxial, constraint)
    ("FAST-UAV's own hybrid MDO (no ftsizing)", None, False, False),
    ("quad NPNP, FAST-UAV MDO + block", "NPNP", False, False),
    ("quad NPNP, MDO + fault-tolerance constraint", "NPNP", False, True),
    ("coaxial NPPNNPPN, FAST-UAV MDO + block", "NPPNNPPN", True, False),
    ("coaxial NPPNNPPN, MDO + fault-tolerance constraint", "NPPNNPPN", True, True),
    # FAST-UAV's SLSQP fails on the row above (exit mode 8); a fixed point instead: FAST-UAV's
    # own MDO with its T/W input set to 1.01 x the required T/W the block reports at row 3
    ("coaxial NPPNNPPN, FAST-UAV MDO at T/W = 1.01 x required (fixed point)", "NPPNNPPN", True, 3),
]


def _configuration(pattern: str | None, constrained: bool) -> dict:
    if pattern is None:
        from ftsizing.plugin.fastuav.files import resolved_configuration

        return resolved_configuration("hybrid_mdo.yaml")
    text = (
        importlib.resources.files("ftsizing.plugin.configurations") / "fastuav_hybrid_fault_tolerance.yaml"
    ).read_text(encoding="utf-8")
    conf = YAML(typ="safe").load(text)
    conf["model"]["fault_tolerance"]["spin_pattern"] = pattern
    if not constrained:  # FAST-UAV's own MDO: its design variables and constraints
        opt = conf["optimization"]
        opt["design_variables"] = [
            d for d in opt["design_variables"] if d["name"] != "mission:sizing:thrust_weight_ratio:multirotor"
        ]
        opt["constraints"] = [c for c in opt["constraints"] if not c["name"].startswith(FT)]
    return conf


def run(folder: Path, tag: str, *, pattern: str, coaxial: bool, constrained: bool, tw: float | None = None):
    """One FAST-UAV hybrid MDO (lift T/W input ``tw`` if given); returns (outputs DataFile, seconds)."""
    import fastoad.api as oad
    from fastoad.io import DataFile

    from ftsizing.plugin.fastuav.files import source_file

    path = folder / f"{tag}.yaml"
    conf = _configuration(pattern, constrained)
    conf["input_file"], conf["output_file"] = f"./{tag}_in.xml", f"./{tag}_out.xml"
    with path.open("w", encoding="utf-8") as stream:
        YAML(typ="safe").dump(conf, stream)
    oad.generate_inputs(str(path), str(source_file("problem_inputs_hybrid.xml")), overwrite=True)
    inputs = DataFile(str(folder / f"{tag}_in.xml"))
    inputs["data:propulsion:multirotor:propeller:number"].value = [8.0 if coaxial else 4.0]
    inputs["data:propulsion:multirotor:propeller:is_coaxial"].value = [1.0 if coaxial else 0.0]
    if tw is not None:
        inputs["mission:sizing:thrust_weight_ratio:multirotor"].value = [tw]
    inputs.save()
    start = time.perf_counter()
    oad.optimize_problem(str(path), overwrite=True)
    return DataFile(str(folder / f"{tag}_out.xml")), time.perf_counter() - start


def _value(data, name):
    if name == "batteries":
        return sum(
            _value(data, f"data:weight:propulsion:{p}:battery:mass") for p in ("multirotor", "fixedwing")
        )
    if name in data.names():
        return float(np.asarray(data[name].value).ravel()[0]) * SCALE.get(name, 1.0)
    return float("nan")


def row(label, data, seconds) -> str:
    cells = [label] + [fmt.format(_value(data, name)) for _, name, fmt in COLUMNS]
    if f"{FT}:case_count" not in data.names():
        return "| " + " | ".join([*cells[:-1], "–", "–", "–", "–", "–", f"{seconds:.0f}"]) + " |"
    n, tol, siz = (int(_value(data, f"{FT}:{k}")) for k in ("case_count", "tolerated_count", "sizable_count"))
    need = _value(data, f"{FT}:hover:thrust_weight_ratio:required")
    drive = int(_value(data, f"{FT}:hover:driving_rotor"))
    cells += [
        f"{tol}/{n}",
        f"{siz}/{n}",
        f"{_value(data, f'{FT}:margin_ratio:sizable_min'):.3f}",
        f"rotor {drive} (T/W {need:.2f})" if drive else "– (no rotor loss sizable)",
        f"{seconds:.0f}",
    ]
    return "| " + " | ".join(cells) + " |"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="folder for the runs (default: temporary)")
    parser.add_argument("--cases", type=int, nargs="*", default=None, help="case numbers (default: all)")
    args = parser.parse_args(argv)
    folder = args.out or Path(tempfile.mkdtemp(prefix="fastuav_hybrid_"))
    folder.mkdir(parents=True, exist_ok=True)
    head = [
        "design",
        *(c for c, _, _ in COLUMNS),
        "cases tolerated",
        "sizable",
        "worst sizable margin ratio",
        "driving rotor loss (required T/W)",
        "run (s)",
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for i, (label, pattern, coaxial, constrained) in enumerate(CASES):
        if args.cases is not None and i not in args.cases:
            continue
        tw = None
        if not isinstance(constrained, bool):  # the fixed point: T/W from an earlier row's outputs
            from fastoad.io import DataFile

            earlier = DataFile(str(folder / f"case{constrained}_out.xml"))
            tw, constrained = 1.01 * _value(earlier, f"{FT}:hover:thrust_weight_ratio:required"), False
        data, seconds = run(
            folder, f"case{i}", pattern=pattern, coaxial=coaxial, constrained=constrained, tw=tw
        )
        lines.append(row(label, data, seconds))
        print(lines[-1], flush=True)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
