"""Benchmark: the K_max-against-speed study of ``nasa_lpc``.

``scenarios/lpc_fault_tolerance.yaml``: NASA Lift+Cruise, single lift-rotor losses
(n1..n8) and single surface locks (both limits) at each of GUAM's 28 table
speeds, sized for every requirement case (eq 52) with K_max over speeds ×
failures (eq 53). Prints, measured in this one run:

* the whole study through ``ftsizing.size`` (one call: every condition, its
  screening and its sizings; the scenario's ``degenerate: skip``), and its
  K_max against speed (primary index, first case);
* the **baseline**: a plain per-condition loop of ``ftsizing.size`` calls on
  one-condition scenarios with the paper's degenerate-subset convention
  (``degenerate: min``, the default), on ``--baseline-speeds`` of the speeds
  (hover, mid-transition, wing-borne: the full 28 take tens of minutes), against
  the study restricted to the same speeds; the ratio of the two times, and the
  largest K difference between them (the two conventions agree on this model:
  no even terms).

Run: python benchmarks/bench_lpc_speeds.py [--baseline-speeds 3]
"""

from __future__ import annotations

import argparse
import copy
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

import ftsizing as fts
from ftsizing.io.resources import find_resource
from ftsizing.model.scenario import load_scenario

SCENARIO = "lpc_fault_tolerance"


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def _one_condition_files(folder: Path, data: dict, study, names: list[str], degenerate: str):
    """One scenario file per condition ``names``: the condition written out, ``degenerate`` set."""
    folder.mkdir(parents=True, exist_ok=True)
    files = []
    for c in study.conditions:
        if c.name not in names:
            continue
        d = copy.deepcopy(data)
        d.pop("condition_table", None)
        d["name"] = f"{SCENARIO}_{c.name}"
        d["requirement"]["degenerate"] = degenerate
        d["conditions"] = [{"name": c.name, "speed_m_s": c.speed, "axes": list(c.axes)}]
        path = folder / f"{c.name}.yaml"
        path.write_text(yaml.safe_dump(d), encoding="utf-8")
        files.append(path)
    return files


def _kmax_rows(result, number):
    return {c: st.case(number).kmax for c, st in result.per_condition.items()}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument(
        "--baseline-speeds",
        type=int,
        default=3,
        help="conditions the baseline loop runs (hover, middle, last; default 3)",
    )
    args = p.parse_args()
    path = find_resource(SCENARIO, "scenarios")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    study = load_scenario(path)
    with tempfile.TemporaryDirectory() as tmp:  # compile and warm the caches once
        fts.size(
            load_scenario(_one_condition_files(Path(tmp), data, study, [study.conditions[0].name], "skip")[0])
        )
    result, t_all = _timed(lambda: fts.size(study))
    first = result.case_keys()[0][1]
    print(
        f"{SCENARIO}: {len(study.conditions)} speeds x {len(study.entries)} failure entries, "
        f"{sum(len(s.screened) for s in result.per_condition.values())} concrete scenarios, "
        f"{len(result.case_keys())} requirement cases"
    )
    print(f"whole study (ftsizing.size, degenerate=skip): {t_all:.2f} s")
    print(f"\nK_max against speed, case {first} (alpha {result.case_keys()[0][2]:g}):")
    names = list(result.names)
    print(f"{'speed':>8s} {'rho_ref':>10s} " + " ".join(f"{n[:8]:>8s}" for n in names))
    for c in study.conditions:
        case = result.per_condition[c.name].case(first)
        print(
            f"{c.speed:8.2f} {case.rho_ref:10.1f} "
            + " ".join(f"{'-' if case.kmax[n] is None else f'{case.kmax[n]:.3f}':>8s}" for n in names)
        )

    k = max(1, min(args.baseline_speeds, len(study.conditions)))
    picks = [study.conditions[i].name for i in np.linspace(0, len(study.conditions) - 1, k).astype(int)]
    with tempfile.TemporaryDirectory() as tmp:
        fast_files = _one_condition_files(Path(tmp) / "skip", data, study, picks, "skip")
        base_files = _one_condition_files(Path(tmp) / "min", data, study, picks, "min")
        fast, t_fast = _timed(lambda: [fts.size(load_scenario(f)) for f in fast_files])
        base, t_base = _timed(lambda: [fts.size(load_scenario(f)) for f in base_files])
    diff = max(
        abs(a[c][n] - b[c][n])
        for r1, r2 in zip(fast, base)
        for a, b in [(_kmax_rows(r1, first), _kmax_rows(r2, first))]
        for c in a
        for n in names
        if a[c][n] is not None and b[c][n] is not None
    )
    print(
        f"\nbaseline: per-condition loop of ftsizing.size, degenerate=min (the paper's "
        f"convention), at {', '.join(picks)}: {t_base:.2f} s"
    )
    print(
        f"the same conditions, degenerate=skip: {t_fast:.2f} s -> {t_base / t_fast:.1f}x faster; "
        f"largest K_max difference {diff:.1e}"
    )
    print(
        f"whole {len(study.conditions)}-speed study: {t_all:.2f} s "
        f"(baseline extrapolated: ~{t_base / k * len(study.conditions):.0f} s)"
    )


if __name__ == "__main__":
    main()
