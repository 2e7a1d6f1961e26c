"""Benchmark of the main job: the whole ``ftsizing run`` on its default scenario.

Runs ``ftsizing run`` (default scenario ``paper_case_study``: assessment of
Tables 3 and 4, sizing of the four Table 5 cases, the MDAO loop of Fig. 2 to
convergence, figures and N2 diagram) as a user does — a fresh process, its
imports included — in a temporary folder, and prints the wall time with its
ratio to the target, the per-step times the run reports, and the loop's
iteration count.

Target: < 60 s on 2 cores.

Run: python benchmarks/bench_run.py [--repeat 1] [--scenario paper_case_study] [--no-figures]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 60.0


def run_once(scenario: str, figures: bool) -> tuple[float, dict]:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        cmd = [sys.executable, "-m", "ftsizing.cli", "run", scenario, "--out", str(out)]
        if not figures:
            cmd.append("--no-figures")
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp)
        wall = time.perf_counter() - t0
        if proc.returncode != 0:
            raise SystemExit(f"ftsizing run failed:\n{proc.stderr[-3000:]}")
        return wall, json.loads((out / "summary.json").read_text())


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=1, help="runs; the fastest is reported")
    p.add_argument("--scenario", default="paper_case_study")
    p.add_argument("--no-figures", action="store_true", help="skip figures and N2 (not the default)")
    args = p.parse_args(argv)
    runs = [run_once(args.scenario, not args.no_figures) for _ in range(max(1, args.repeat))]
    wall, summary = min(runs, key=lambda r: r[0])
    steps = ", ".join(f"{k} {v:.2f} s" for k, v in summary["times_s"].items())
    m = summary["mdao"]
    print(
        f"ftsizing run {args.scenario}{' --no-figures' if args.no_figures else ''}: "
        f"{wall:.1f} s wall (fresh process, imports included) on {os.cpu_count()} cores"
    )
    print(f"  steps: {steps}")
    print(
        f"  MDAO loop: {m['iterations']} NonlinearBlockGS iterations, "
        f"{'converged' if m['converged'] else 'NOT converged'}, MTOW {m['MTOW_kg']:.4f} kg"
    )
    ratio = wall / TARGET_S
    print(f"  target < {TARGET_S:.0f} s: ratio {ratio:.2f} -> {'OK' if ratio < 1 else 'MISSED'}")
    return 0 if ratio < 1 else 1


if __name__ == "__main__":
    sys.exit(main())
