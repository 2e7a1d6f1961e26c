"""Benchmark of the vortex-lattice aerodynamics source against the textbook one.

On ``ultrastick25e_design`` (the Ultra Stick 25e's real geometry, 11 chordwise
vortices, 33 + 21 + 7 strips per half-wing, half-tail and fin) and on
``fixed_wing_design`` (the classical layout built from its inputs), one design
point, ``Configuration.at(19 m/s)``, the vehicle with its B and A, is timed
with the textbook source, with the vlm source solving (cache cleared before each
call: AVL trimmed in lift, every control derivative) and with the vlm source on
an unchanged geometry (a cache hit). Prints the median times and their ratios to
the textbook point, measured in this one run.

Then the XDSM loop (``scenarios/fixed_wing_design.yaml``, NonlinearBlockGS to
convergence) once with the model's textbook source and once with the same model
set to ``aero: vlm`` (AVL in the loop, every pass trimmed at the pass's MTOW),
cache cleared; then the vlm loop again on the unchanged design (every geometry
and C_L already solved). One run each: wall time, ratio to the textbook loop,
and the solves the cache counted.

Run: python benchmarks/bench_vlm.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import yaml

import ftsizing as fts
from ftsizing.io.resources import find_resource
from ftsizing.mdao.design import load_setup, setup_from_study
from ftsizing.mdao.drivers.run import build_problem
from ftsizing.model.aero import vlm
from timing import median_time

MODELS = ("ultrastick25e_design", "fixed_wing_design")
SPEED = 19.0


def bench(model: str, repeat: int) -> dict:
    """Median seconds of one design point: textbook, vlm solving, vlm from the cache."""
    design = fts.load_vehicle(model).design

    def solving():
        vlm.clear_cache()
        design.at(SPEED, aero="vlm")

    textbook = median_time(lambda: design.at(SPEED, aero="textbook"), max(repeat, 20))
    cold = median_time(solving, repeat)
    design.at(SPEED, aero="vlm")
    hit = median_time(lambda: design.at(SPEED, aero="vlm"), max(repeat, 20))
    return {"textbook": textbook, "vlm": cold, "cache hit": hit}


LOOP_SCENARIO = "fixed_wing_design"


def _vlm_setup(folder: Path):
    """The loop's set-up on the scenario's model with ``aero: vlm`` (copies in ``folder``)."""
    model = yaml.safe_load(find_resource(LOOP_SCENARIO, "models").read_text(encoding="utf-8"))
    model["aero"] = "vlm"
    model_path = folder / f"{LOOP_SCENARIO}_vlm.yaml"
    model_path.write_text(yaml.safe_dump(model, allow_unicode=True), encoding="utf-8")
    study = yaml.safe_load(find_resource(LOOP_SCENARIO, "scenarios").read_text(encoding="utf-8"))
    study.update(vehicle=str(model_path), reference={"vehicle": str(model_path)})
    study_path = folder / f"{LOOP_SCENARIO}.yaml"
    study_path.write_text(yaml.safe_dump(study, sort_keys=False), encoding="utf-8")
    return setup_from_study(fts.load_scenario(study_path))


def _loop_seconds(su) -> float:
    prob = build_problem(su)
    prob.setup()
    t0 = time.perf_counter()
    prob.run_model()
    return time.perf_counter() - t0


def bench_loop() -> dict:
    """One converged loop each: textbook, vlm (cache cleared), vlm again (cache warm)."""
    textbook = _loop_seconds(load_setup(LOOP_SCENARIO))
    with tempfile.TemporaryDirectory() as folder:
        su = _vlm_setup(Path(folder))
        vlm.clear_cache()
        cold = _loop_seconds(su)
        solves = vlm.cache_info()["misses"]
        warm = _loop_seconds(su)
        again = vlm.cache_info()["misses"] - solves
    return {"textbook": textbook, "vlm": cold, "solves": solves, "warm": warm, "warm solves": again}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="timed calls of the solving point")
    args = parser.parse_args(argv)
    print(f"one design point at {SPEED:g} m/s (median wall time; ratio to the textbook point)")
    print(f"{'model':<22} {'textbook':>12} {'vlm':>12} {'ratio':>8} {'cache hit':>12} {'ratio':>8}")
    for model in MODELS:
        t = bench(model, args.repeat)
        print(
            f"{model:<22} {t['textbook'] * 1e3:>9.2f} ms {t['vlm'] * 1e3:>9.1f} ms "
            f"{t['vlm'] / t['textbook']:>8.0f} {t['cache hit'] * 1e3:>9.2f} ms "
            f"{t['cache hit'] / t['textbook']:>8.2f}"
        )
    t = bench_loop()
    print(f"\nthe XDSM loop on {LOOP_SCENARIO} to convergence (one run each; ratio to the textbook loop)")
    print(f"{'textbook':<28} {t['textbook']:>8.2f} s")
    print(
        f"{'vlm, cache cleared':<28} {t['vlm']:>8.2f} s {t['vlm'] / t['textbook']:>8.1f}x  "
        f"{t['solves']} AVL solves"
    )
    print(
        f"{'vlm, unchanged design':<28} {t['warm']:>8.2f} s {t['warm'] / t['textbook']:>8.1f}x  "
        f"{t['warm solves']} AVL solves"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
