"""Benchmark of issue 16's first-run target: ``ftsizing run`` in a fresh environment ≤ 15 s.

In one run: a fresh virtual environment (``python -m venv`` then ``pip install -e``
of this checkout, as a new user installs it; ``--python`` reuses an interpreter),
an empty numba cache (``NUMBA_CACHE_DIR``: the kernels of
:mod:`ftsizing.controllability.kernel` are compiled) and an empty matplotlib
configuration and font cache (``MPLCONFIGDIR``); then

1. the first ``ftsizing run`` (default scenario ``paper_case_study``, figures and N2
   included) in that environment: the **fresh-environment time**;
2. a second run in the same environment (caches written by the first): the **warm time**.

Each is the whole process's wall time, with its CPU time (the process and its
children: user + system) and the 1-minute load average before and after: the
machine may be shared, and CPU time is what the load does not inflate (it is not
the wall time, since the figures are drawn in two processes in parallel). Prints
the ratio of the fresh-environment time to the 15 s target, and the per-step times
the run reports (``summary.json``).

Run: python benchmarks/bench_first_run.py [--python PATH] [--scenario paper_case_study]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 15.0


def _load() -> float:
    return os.getloadavg()[0]


def fresh_venv(folder: Path) -> Path:
    """A new virtual environment with this checkout installed (no extras); its python."""
    subprocess.run([sys.executable, "-m", "venv", str(folder)], check=True)
    python = folder / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "-q", "-e", str(ROOT)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return python


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_once(python: Path, scenario: str, out: Path, env: dict) -> dict:
    """One ``ftsizing run`` in a new process: wall and CPU time, load before/after, steps."""
    ftsizing = python.parent / "ftsizing"
    load0, cpu0 = _load(), _children_cpu()
    t0 = time.perf_counter()
    proc = subprocess.run([str(ftsizing), "run", scenario, "--out", str(out), "--quiet"],
                          capture_output=True, text=True, env=env, cwd=out.parent)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"ftsizing run failed:\n{proc.stderr[-3000:]}")
    steps = json.loads((out / "summary.json").read_text())["times_s"]
    return {"wall": wall, "cpu": _children_cpu() - cpu0, "load": (load0, _load()), "steps": steps}


def _line(label: str, r: dict) -> str:
    steps = ", ".join(f"{k} {v:.1f} s" for k, v in r["steps"].items())
    return (f"  {label}: {r['wall']:5.1f} s wall, {r['cpu']:5.1f} s CPU (load average "
            f"{r['load'][0]:.2f} -> {r['load'][1]:.2f})\n      steps: {steps}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--python", type=Path, help="use this environment's python instead of a new venv")
    p.add_argument("--scenario", default="paper_case_study")
    args = p.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench_first_run_"))
    try:
        if args.python is None:
            t0 = time.perf_counter()
            python = fresh_venv(tmp / "venv")
            print(f"fresh venv with ftsizing installed in {time.perf_counter() - t0:.0f} s (not timed below)")
        else:
            python = Path(os.path.abspath(args.python))  # not resolve(): a venv python is a symlink
        env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp / "numba"), "MPLCONFIGDIR": str(tmp / "mpl")}
        (tmp / "numba").mkdir()
        (tmp / "mpl").mkdir()
        first = run_once(python, args.scenario, tmp / "first", env)
        warm = run_once(python, args.scenario, tmp / "warm", env)
        cached = sum(1 for _ in (tmp / "numba").rglob("*.nbc"))
        print(f"ftsizing run {args.scenario} ({os.cpu_count()} cores; empty numba and matplotlib "
              f"caches for the first run, {cached} compiled kernels cached by it):")
        print(_line("fresh environment", first))
        print(_line("warm (second run)", warm))
        ratio = first["wall"] / TARGET_S
        print(f"  fresh-environment time against target {TARGET_S:.0f} s: ratio {ratio:.2f} -> "
              f"{'OK' if ratio <= 1 else 'MISSED'}")
        return 0 if ratio <= 1 else 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
