"""Benchmark of the vortex-lattice aerodynamics source against the textbook one.

On ``ultrastick25e_design`` (the Ultra Stick 25e's real geometry, 11 chordwise
vortices, 33 + 21 + 7 strips per half-wing, half-tail and fin) and on
``fixed_wing_design`` (the classical layout built from its inputs), one design
point, ``Configuration.at(19 m/s)``, the vehicle with its B and A, is timed
with the textbook source, with the vlm source solving (cache cleared before each
call: AVL trimmed in lift, every control derivative) and with the vlm source on
an unchanged geometry (a cache hit). Prints the median times and their ratios to
the textbook point, measured in this one run.

Run: python benchmarks/bench_vlm.py [--repeat 5]
"""

from __future__ import annotations

import argparse

import ftsizing as fts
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
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
