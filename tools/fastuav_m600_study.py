"""FAST-UAV's DJI M600 design without and with single-rotor-loss tolerance (docs/fastuav.md).

Runs FAST-UAV's own multirotor MDO (``fastuav==0.2.0b0``, the ``[fastuav]`` extra) with
the ftsizing block, as a hexacopter and as an octocopter, then the shipped
``fastuav_m600_fault_tolerance.yaml`` optimisation (T/W free, every sizable single-rotor
loss keeps α ρ_ref) where the constraint can act. Prints the Markdown table of
docs/fastuav.md and each run's wall time.

Run: python tools/fastuav_m600_study.py [--out DIR]
"""

from __future__ import annotations

import argparse
import importlib.resources
import tempfile
import time
from pathlib import Path

import numpy as np
from ruamel.yaml import YAML

FT = "data:fault_tolerance:multirotor:hover"
BLOCK_ID = "ftsizing.fastuav.multirotor_fault_tolerance"
COLUMNS = [
    ("MTOW (kg)", "data:weight:mtow", "{:.2f}"),
    ("T/W", "mission:sizing:thrust_weight_ratio:multirotor", "{:.2f}"),
    ("propeller D (m)", "data:propulsion:multirotor:propeller:diameter", "{:.3f}"),
    ("motor torque (N·m)", "data:propulsion:multirotor:motor:torque:max", "{:.3f}"),
    ("battery (kg)", "data:weight:propulsion:multirotor:battery:mass", "{:.2f}"),
    ("hover endurance (min)", "data:performance:endurance:hover", "{:.1f}"),
    ("range (km)", "data:performance:range:cruise", "{:.1f}"),
]
SCALE = {"data:performance:range:cruise": 1e-3}  # m -> km


def _configuration(constrained: bool, pattern: str, alpha: float) -> dict:
    from ftsizing.plugin.fastuav.files import resolved_configuration

    block = {"id": BLOCK_ID, "spin_pattern": pattern, "alpha": alpha, "k_cap": 3.0, "index": "exact"}
    if not constrained:  # FAST-UAV's own MDO, the block only reads
        return resolved_configuration("multirotor_mdo.yaml", add_model={"fault_tolerance": block})
    text = (
        importlib.resources.files("ftsizing.plugin.configurations") / "fastuav_m600_fault_tolerance.yaml"
    ).read_text(encoding="utf-8")
    conf = YAML(typ="safe").load(text)
    conf["model"]["fault_tolerance"].update(block)
    return conf


def run(folder: Path, tag: str, *, pattern: str, alpha: float, constrained: bool):
    """One FAST-UAV MDO from the M600's problem inputs; returns (outputs DataFile, seconds)."""
    import fastoad.api as oad
    from fastoad.io import DataFile

    from ftsizing.plugin.fastuav.files import source_file

    path = folder / f"{tag}.yaml"
    conf = _configuration(constrained, pattern, alpha)
    conf["input_file"], conf["output_file"] = f"./{tag}_in.xml", f"./{tag}_out.xml"
    with path.open("w", encoding="utf-8") as stream:
        YAML(typ="safe").dump(conf, stream)
    oad.generate_inputs(str(path), str(source_file("problem_inputs_DJI_M600.xml")), overwrite=True)
    inputs = DataFile(str(folder / f"{tag}_in.xml"))
    inputs["data:propulsion:multirotor:propeller:number"].value = [float(len(pattern))]
    inputs.save()
    start = time.perf_counter()
    oad.optimize_problem(str(path), overwrite=True)
    return DataFile(str(folder / f"{tag}_out.xml")), time.perf_counter() - start


def _value(data, name):
    if name in data.names():
        return float(np.asarray(data[name].value).ravel()[0]) * SCALE.get(name, 1.0)
    return float("nan")


def row(label, data, seconds) -> str:
    cells = [label] + [fmt.format(_value(data, name)) for _, name, fmt in COLUMNS]
    n, tol = (int(_value(data, f"{FT}:{k}")) for k in ("case_count", "tolerated_count"))
    sizable = np.asarray(data[f"{FT}:rotor_loss:sizable"].value) > 0.5
    never = ", ".join(f"f{i + 1}" for i in np.flatnonzero(~sizable)) or "none"
    drive = int(_value(data, f"{FT}:driving_rotor"))
    need = _value(data, f"{FT}:thrust_weight_ratio:required")
    cells += [f"{tol}/{n}", never, f"f{drive} (T/W {need:.2f})" if drive else "–", f"{seconds:.1f}"]
    return "| " + " | ".join(cells) + " |"


CASES = [  # (label, spin pattern, alpha, fault-tolerance constraint in the optimisation)
    ("M600 hexacopter PNPNPN, FAST-UAV MDO", "PNPNPN", 0.25, False),
    ("M600 hexacopter PPNNPN, FAST-UAV MDO", "PPNNPN", 0.25, False),
    ("octocopter PNPNPNPN, FAST-UAV MDO, α = 0.25", "PNPNPNPN", 0.25, False),
    ("octocopter PNPNPNPN, FAST-UAV MDO, α = 0.5", "PNPNPNPN", 0.5, False),
    # FAST-UAV's SLSQP stops (exit mode 8) on this one: its totals are singular (docs/fastuav.md)
    ("octocopter PNPNPNPN, MDO + fault tolerance, α = 0.5", "PNPNPNPN", 0.5, True),
]


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="folder for the runs (default: temporary)")
    parser.add_argument("--table-only", action="store_true", help="tabulate the runs already in --out")
    args = parser.parse_args(argv)
    folder = args.out or Path(tempfile.mkdtemp(prefix="fastuav_m600_"))
    folder.mkdir(parents=True, exist_ok=True)
    head = (
        ["design"]
        + [c for c, _, _ in COLUMNS]
        + ["single losses tolerated", "never tolerated", "driving loss (required T/W)", "run (s)"]
    )
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for i, (label, pattern, alpha, constrained) in enumerate(CASES):
        if args.table_only:
            from fastoad.io import DataFile

            data, seconds = DataFile(str(folder / f"case{i}_out.xml")), float("nan")
        else:
            data, seconds = run(folder, f"case{i}", pattern=pattern, alpha=alpha, constrained=constrained)
        lines.append(row(label, data, seconds))
        print(lines[-1], flush=True)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
