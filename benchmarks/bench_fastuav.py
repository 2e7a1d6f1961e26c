"""Benchmark: FAST-UAV's own runs (the baseline) and the same runs with ftsizing's block.

In one process, side by side (issue 12, "Speed"): FAST-UAV's hybrid eval and DJI M600
multirotor MDO as FAST-UAV ships them (``fastuav==0.2.0b0``, mission paths resolved by
:mod:`ftsizing.plugin.fastuav_files`), then the combined runs, each as the ratio to its
FAST-UAV baseline:

=========================  ============================================  ==================
baseline (FAST-UAV's own)   combined run                                 target
=========================  ============================================  ==================
M600 eval                   + ``ftsizing.fastuav.multirotor_fault_tolerance``  ≤ 1.5×
M600 MDO                    shipped ``fastuav_m600_fault_tolerance.yaml``      (reported)
hybrid eval                 HOOK: the hybrid block (design/optim branches)     ≤ 1.5×
hybrid MDO (``--hybrid-mdo``, ~55 s)  HOOK: hybrid MDO + fault tolerance       ≤ 3×
=========================  ============================================  ==================

Each run is timed ``--repeat`` times after one warm-up run of the same configuration
(imports, FAST-OAD's problem analysis and the compiled index kernels loaded once), the
median printed. ``generate_inputs`` is not timed. The hybrid half of the combined runs is
a hook: add its block to ``HYBRID_BLOCK`` when the adapter has it.

Run: python benchmarks/bench_fastuav.py [--repeat 3] [--hybrid-mdo]
"""

from __future__ import annotations

import argparse
import importlib.resources
import sys
import tempfile
from pathlib import Path

from timing import median_time

M600_SOURCE = "problem_inputs_DJI_M600.xml"
HYBRID_SOURCE = "problem_inputs_hybrid.xml"
M600_BLOCK = {"fault_tolerance": {"id": "ftsizing.fastuav.multirotor_fault_tolerance",
                                  "spin_pattern": "PNPNPN"}}
#: HOOK (issue 12, hybrid half): the fault-tolerance block of the hybrid (lift-rotor losses and
#: surface locks, hover and cruise), once the adapter has it; None skips the combined hybrid runs.
HYBRID_BLOCK: dict | None = None
TARGET_EVAL, TARGET_MDO = 1.5, 3.0


def _prepare(folder: Path, tag: str, name: str, source: str, add_model=None, shipped=None) -> Path:
    """A configuration in ``folder`` (FAST-UAV's ``name`` or ftsizing's ``shipped``), inputs generated."""
    import fastoad.api as oad
    from ruamel.yaml import YAML

    from ftsizing.plugin import fastuav_files

    path = folder / f"{tag}.yaml"
    if shipped:
        text = (importlib.resources.files("ftsizing.plugin.configurations") / shipped).read_text()
        conf = YAML(typ="safe").load(text)
        conf["input_file"], conf["output_file"] = f"./{tag}_in.xml", f"./{tag}_out.xml"
        with path.open("w") as stream:
            YAML(typ="safe").dump(conf, stream)
    else:
        fastuav_files.write_configuration(path, name, add_model=add_model, input_file=f"./{tag}_in.xml",
                                          output_file=f"./{tag}_out.xml")
    oad.generate_inputs(str(path), str(fastuav_files.source_file(source)), overwrite=True)
    return path


def _timed(path: Path, optimize: bool, repeat: int) -> float:
    import fastoad.api as oad

    run = oad.optimize_problem if optimize else oad.evaluate_problem
    run(str(path), overwrite=True)  # warm-up
    return median_time(lambda: run(str(path), overwrite=True), repeat)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--hybrid-mdo", action="store_true", help="also FAST-UAV's hybrid MDO (~55 s a run)")
    args = parser.parse_args(argv)
    from ftsizing.plugin import fastuav_files

    if not fastuav_files.available():
        print("FAST-UAV is not installed: pip install -e '.[fastuav]'")
        return 1
    rows = []  # (case, FAST-UAV's own s, combined s or None, target)
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        own = _timed(_prepare(d, "m600_eval", "multirotor_mdo.yaml", M600_SOURCE), False, args.repeat)
        both = _timed(_prepare(d, "m600_eval_ft", "multirotor_mdo.yaml", M600_SOURCE, M600_BLOCK), False,
                      args.repeat)
        rows.append(("M600 eval", own, both, TARGET_EVAL))
        own = _timed(_prepare(d, "m600_mdo", "multirotor_mdo.yaml", M600_SOURCE), True, args.repeat)
        shipped = _prepare(d, "m600_mdo_ft", "", M600_SOURCE, shipped="fastuav_m600_fault_tolerance.yaml")
        both = _timed(shipped, True, args.repeat)
        rows.append(("M600 MDO (shipped, PNPNPN)", own, both, None))
        own = _timed(_prepare(d, "hybrid_eval", "hybrid_model.yaml", HYBRID_SOURCE), False, args.repeat)
        both = None if HYBRID_BLOCK is None else _timed(_prepare(
            d, "hybrid_eval_ft", "hybrid_model.yaml", HYBRID_SOURCE, HYBRID_BLOCK), False, args.repeat)
        rows.append(("hybrid eval", own, both, TARGET_EVAL))
        if args.hybrid_mdo:
            own = _timed(_prepare(d, "hybrid_mdo", "hybrid_mdo.yaml", HYBRID_SOURCE), True, 1)
            both = None if HYBRID_BLOCK is None else _timed(
                _prepare(d, "hybrid_mdo_ft", "hybrid_mdo.yaml", HYBRID_SOURCE, HYBRID_BLOCK), True, 1)
            rows.append(("hybrid MDO", own, both, TARGET_MDO))
    print(f"{'case':30s} {'FAST-UAV (s)':>13s} {'+ ftsizing (s)':>15s} {'ratio':>7s} {'target':>7s}")
    for case, own, both, target in rows:
        ratio = "" if both is None else f"{both / own:7.2f}"
        combined = "(hook)" if both is None else f"{both:.2f}"
        print(f"{case:30s} {own:13.2f} {combined:>15s} {ratio:>7s} {'' if target is None else target:>7}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
