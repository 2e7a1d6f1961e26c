"""Benchmark: FAST-UAV's own runs (the baseline) and the same runs with ftsizing's block.

In one process, side by side: FAST-UAV's hybrid eval and DJI M600
multirotor MDO as FAST-UAV ships them (``fastuav==0.2.0b0``, mission paths resolved by
:mod:`ftsizing.plugin.fastuav.files`), then the combined runs, each as the ratio to its
FAST-UAV baseline:

=========================  ============================================  ==================
baseline (FAST-UAV's own)   combined run                                 target
=========================  ============================================  ==================
M600 eval                   + ``ftsizing.fastuav.multirotor_fault_tolerance``  ≤ 1.5×
M600 MDO                    shipped ``fastuav_m600_fault_tolerance.yaml``      (reported)
hybrid eval                 + ``ftsizing.plugin.fastuav.hybrid.SYSTEMS``       ≤ 1.5×
hybrid MDO (``--hybrid-mdo``, ~55 s)  shipped ``fastuav_hybrid_fault_tolerance.yaml``  ≤ 3×
=========================  ============================================  ==================

Each run is timed ``--repeat`` times after one warm-up run of the same configuration
(imports, FAST-OAD's problem analysis and the compiled index kernels loaded once), the
median printed. ``generate_inputs`` is not timed. The combined hybrid eval adds the two
hybrid systems to ``hybrid_model.yaml``; the combined hybrid MDO is the shipped
configuration (its constraint and T/W design variable included).

Run: python benchmarks/bench_fastuav.py [--repeat 3] [--hybrid-mdo] [--hybrid-only]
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
M600_BLOCK = {
    "fault_tolerance": {"id": "ftsizing.fastuav.multirotor_fault_tolerance", "spin_pattern": "PNPNPN"}
}
#: The hybrid's ftsizing systems (lift-rotor losses in hover, surface locks in cruise, and the
#: control surfaces' mass before FAST-UAV's MTOW: ftsizing.plugin.fastuav.hybrid.SYSTEMS);
#: None skips the combined hybrid runs.
HYBRID_BLOCK: dict | None = {"spin_pattern": "NPNP"}
TARGET_EVAL, TARGET_MDO = 1.5, 3.0


def _prepare(
    folder: Path, tag: str, name: str, source: str, add_model=None, shipped=None, hybrid=None
) -> Path:
    """A configuration in ``folder`` (FAST-UAV's ``name`` or ftsizing's ``shipped``), inputs generated.

    ``hybrid``: the block options of the two hybrid systems, placed by
    :func:`ftsizing.plugin.fastuav.hybrid.with_hybrid_systems` (the mass before FAST-UAV's MTOW).
    """
    import fastoad.api as oad
    from ruamel.yaml import YAML

    from ftsizing.plugin.fastuav import files as fastuav_files

    path = folder / f"{tag}.yaml"
    if hybrid is not None:
        from ftsizing.plugin.fastuav.hybrid import with_hybrid_systems

        conf = with_hybrid_systems(
            fastuav_files.resolved_configuration(
                name, input_file=f"./{tag}_in.xml", output_file=f"./{tag}_out.xml"
            ),
            **hybrid,
        )
        with path.open("w") as stream:
            YAML(typ="safe").dump(conf, stream)
    elif shipped:
        text = (importlib.resources.files("ftsizing.plugin.configurations") / shipped).read_text()
        conf = YAML(typ="safe").load(text)
        conf["input_file"], conf["output_file"] = f"./{tag}_in.xml", f"./{tag}_out.xml"
        with path.open("w") as stream:
            YAML(typ="safe").dump(conf, stream)
    else:
        fastuav_files.write_configuration(
            path, name, add_model=add_model, input_file=f"./{tag}_in.xml", output_file=f"./{tag}_out.xml"
        )
    oad.generate_inputs(str(path), str(fastuav_files.source_file(source)), overwrite=True)
    return path


def _timed(path: Path, optimize: bool, repeat: int) -> float:
    import fastoad.api as oad

    run = oad.optimize_problem if optimize else oad.evaluate_problem
    run(str(path), overwrite=True)  # warm-up
    return median_time(lambda: run(str(path), overwrite=True), repeat)


def _m600_rows(d: Path, rows: list, repeat: int) -> None:
    own = _timed(_prepare(d, "m600_eval", "multirotor_mdo.yaml", M600_SOURCE), False, repeat)
    both = _timed(_prepare(d, "m600_eval_ft", "multirotor_mdo.yaml", M600_SOURCE, M600_BLOCK), False, repeat)
    rows.append(("M600 eval", own, both, TARGET_EVAL))
    own = _timed(_prepare(d, "m600_mdo", "multirotor_mdo.yaml", M600_SOURCE), True, repeat)
    shipped = _prepare(d, "m600_mdo_ft", "", M600_SOURCE, shipped="fastuav_m600_fault_tolerance.yaml")
    rows.append(("M600 MDO (shipped, PNPNPN)", own, _timed(shipped, True, repeat), None))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--hybrid-mdo", action="store_true", help="also FAST-UAV's hybrid MDO (~55 s a run)")
    parser.add_argument("--hybrid-only", action="store_true", help="skip the M600 runs")
    args = parser.parse_args(argv)
    from ftsizing.plugin.fastuav import files as fastuav_files

    if not fastuav_files.available():
        print("FAST-UAV is not installed: pip install -e '.[fastuav]'")
        return 1
    rows = []  # (case, FAST-UAV's own s, combined s or None, target)
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        if not args.hybrid_only:
            _m600_rows(d, rows, args.repeat)
        own = _timed(_prepare(d, "hybrid_eval", "hybrid_model.yaml", HYBRID_SOURCE), False, args.repeat)
        both = (
            None
            if HYBRID_BLOCK is None
            else _timed(
                _prepare(d, "hybrid_eval_ft", "hybrid_model.yaml", HYBRID_SOURCE, hybrid=HYBRID_BLOCK),
                False,
                args.repeat,
            )
        )
        rows.append(("hybrid eval", own, both, TARGET_EVAL))
        if args.hybrid_mdo:
            own = _timed(_prepare(d, "hybrid_mdo", "hybrid_mdo.yaml", HYBRID_SOURCE), True, 1)
            shipped = "fastuav_hybrid_fault_tolerance.yaml"
            both = (
                None
                if HYBRID_BLOCK is None
                else _timed(_prepare(d, "hybrid_mdo_ft", "", HYBRID_SOURCE, shipped=shipped), True, 1)
            )
            rows.append(("hybrid MDO", own, both, TARGET_MDO))
    import os

    print(f"load average {', '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} cores")
    print(f"{'case':30s} {'FAST-UAV (s)':>13s} {'+ ftsizing (s)':>15s} {'ratio':>7s} {'target':>7s}")
    for case, own, both, target in rows:
        ratio = "" if both is None else f"{both / own:7.2f}"
        combined = "(hook)" if both is None else f"{both:.2f}"
        print(f"{case:30s} {own:13.2f} {combined:>15s} {ratio:>7s} {'' if target is None else target:>7}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
