"""Benchmark of the first-run target: ``ftsizing run`` in a fresh environment ≤ 15 s.

In one run: a fresh virtual environment (``python -m venv`` then ``pip install -e``
of this checkout, as a new user installs it; ``--python`` reuses an interpreter),
an empty numba cache (``NUMBA_CACHE_DIR``: the kernels of
:mod:`ftsizing.controllability.kernel` are compiled) and an empty matplotlib
configuration and font cache (``MPLCONFIGDIR``); then

1. the **kernel's first-call cost**: a new process imports ftsizing and times its
   first ``xacai`` (the hybrid, n = 4 axes) with the empty cache (compilation), then
   another process the same call with the cache it wrote (load);
2. the first ``ftsizing run`` (default scenario ``paper_case_study``, figures and N2
   included) in that environment: the **fresh-environment time**;
3. a second run in the same environment (caches written by the first): the **warm time**.

With ``--baseline`` (default: :data:`BASELINE`, the commit this work started
from; ``--baseline none`` skips it) the same three measurements are made, in the
same venv and alternated with today's so that a change of machine load hits both,
for that commit's code (``git archive`` into a temporary folder, first on
``PYTHONPATH``; its own empty caches).

Each run is the whole process's wall time, with its CPU time (the process and its
children: user + system) and the 1-minute load average before and after: the
machine may be shared, and CPU time is what the load does not inflate (it is not
the wall time, since the kernels compile and the figures are drawn in forked
processes in parallel). Prints the ratio of the fresh-environment time to the 15 s
target, and the per-step times the run reports (``summary.json``).

Run: python benchmarks/bench_first_run.py [--python PATH] [--scenario paper_case_study]
                                          [--baseline REF|none] [--repeat 1]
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

from branch_point import extract  # benchmarks/ is first on the path of a script run from it

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 15.0
#: The commit the first-run work started from (kernel compiled in the process, 7.5-10 s).
BASELINE = "8b7a08e4d48bfd2cfbfdb742c2a13f92046e3e9b"

#: The first ``xacai`` of a process, its imports (numba's included) done before the clock starts.
KERNEL_CALL = """
import time
import ftsizing.controllability.kernel
from ftsizing.controllability.authority import xacai
from ftsizing.model.load import load_vehicle
v = load_vehicle("hybrid_fw_vtol")
t0, c0 = time.perf_counter(), time.process_time()
xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0)
print("BENCH", time.perf_counter() - t0, time.process_time() - c0)
"""


def _load() -> float:
    return os.getloadavg()[0]


def fresh_venv(folder: Path) -> Path:
    """A new virtual environment with this checkout installed (no extras); its python."""
    subprocess.run([sys.executable, "-m", "venv", str(folder)], check=True)
    python = folder / "bin" / "python"
    subprocess.run(
        [str(python), "-m", "pip", "install", "-q", "-e", str(ROOT)],
        check=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    return python


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class Code:
    """One version of the code: today's checkout (``src`` None) or an extracted commit."""

    def __init__(self, label: str, python: Path, tmp: Path, src: Path | None = None):
        self.label, self.python, self.src, self.tmp = label, python, src, tmp
        self.runs = 0

    def env(self, caches: Path) -> dict:
        env = {**os.environ, "NUMBA_CACHE_DIR": str(caches / "numba"), "MPLCONFIGDIR": str(caches / "mpl")}
        env.pop("PYTHONPATH", None)
        if self.src is not None:
            env["PYTHONPATH"] = str(self.src)
        return env

    def fresh_caches(self) -> Path:
        """New empty numba and matplotlib caches (a fresh environment)."""
        self.runs += 1
        caches = self.tmp / f"{self.label}-caches-{self.runs}"
        (caches / "numba").mkdir(parents=True)
        (caches / "mpl").mkdir()
        return caches

    def kernel_call(self, caches: Path) -> tuple[float, float]:
        """Wall and CPU time of the first ``xacai`` call of a new process."""
        proc = subprocess.run(
            [str(self.python), "-c", KERNEL_CALL],
            capture_output=True,
            text=True,
            env=self.env(caches),
            cwd=self.tmp,
        )
        if proc.returncode != 0:
            raise SystemExit(f"kernel call failed ({self.label}):\n{proc.stderr[-3000:]}")
        line = next(x for x in proc.stdout.splitlines() if x.startswith("BENCH "))
        wall, cpu = map(float, line.split()[1:])
        return wall, cpu

    def run(self, scenario: str, caches: Path, name: str) -> dict:
        """One ``ftsizing run`` in a new process: wall and CPU time, load before/after, steps."""
        out = self.tmp / f"{self.label}-{name}-{self.runs}"
        ftsizing = self.python.parent / "ftsizing"
        load0, cpu0 = _load(), _children_cpu()
        t0 = time.perf_counter()
        proc = subprocess.run(
            [str(ftsizing), "run", scenario, "--out", str(out), "--quiet"],
            capture_output=True,
            text=True,
            env=self.env(caches),
            cwd=self.tmp,
        )
        wall = time.perf_counter() - t0
        if proc.returncode != 0:
            raise SystemExit(f"ftsizing run failed ({self.label}):\n{proc.stderr[-3000:]}")
        summary = json.loads((out / "summary.json").read_text())
        return {
            "wall": wall,
            "cpu": _children_cpu() - cpu0,
            "load": (load0, _load()),
            "steps": summary["times_s"],
            "mtow": summary["mdao"]["MTOW_kg"],
            "kmax": summary["mdao"]["kmax"],
        }


def measure(code: Code, scenario: str) -> dict:
    """Kernel first call (compile, then load), fresh-environment run, warm run."""
    caches = code.fresh_caches()
    compile_ = code.kernel_call(caches)
    load = code.kernel_call(caches)
    caches = code.fresh_caches()
    first = code.run(scenario, caches, "first")
    cached = sum(1 for _ in (caches / "numba").rglob("*.nbc"))
    warm = code.run(scenario, caches, "warm")
    return {"compile": compile_, "load": load, "first": first, "warm": warm, "cached": cached}


def _line(label: str, r: dict) -> str:
    steps = ", ".join(f"{k} {v:.1f} s" for k, v in r["steps"].items())
    return (
        f"    {label}: {r['wall']:5.1f} s wall, {r['cpu']:5.1f} s CPU (load average "
        f"{r['load'][0]:.2f} -> {r['load'][1]:.2f})\n        steps: {steps}"
    )


def report(label: str, m: dict) -> None:
    (cw, cc), (lw, lc) = m["compile"], m["load"]
    print(f"  {label}:")
    print(
        f"    kernel first call (hybrid xacai): compile {cw:.2f} s wall ({cc:.2f} s CPU), "
        f"from the cache {lw:.2f} s ({lc:.2f} s CPU)"
    )
    print(_line(f"fresh environment ({m['cached']} compiled kernels cached)", m["first"]))
    print(_line("warm (second run)", m["warm"]))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--python", type=Path, help="use this environment's python instead of a new venv")
    p.add_argument("--scenario", default="paper_case_study")
    p.add_argument("--baseline", default=BASELINE, help="commit to time in the same run, or 'none'")
    p.add_argument("--repeat", type=int, default=1, help="alternated rounds (today, baseline)")
    args = p.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench_first_run_"))
    try:
        if args.python is None:
            t0 = time.perf_counter()
            python = fresh_venv(tmp / "venv")
            print(f"fresh venv with ftsizing installed in {time.perf_counter() - t0:.0f} s (not timed below)")
        else:
            python = Path(os.path.abspath(args.python))  # not resolve(): a venv python is a symlink
        codes = [Code("today", python, tmp)]
        if args.baseline.lower() != "none":
            codes.append(Code("baseline", python, tmp, extract(tmp / "baseline", args.baseline)))
        results = {c.label: [] for c in codes}
        for i in range(max(1, args.repeat)):
            for code in codes if i % 2 == 0 else codes[::-1]:
                results[code.label].append(measure(code, args.scenario))
        print(
            f"ftsizing run {args.scenario} on {os.cpu_count()} cores, empty numba and matplotlib "
            f"caches for each first run:"
        )
        for code in codes:
            for i, m in enumerate(results[code.label]):
                name = code.label if code.src is None else f"{code.label} {args.baseline[:10]}"
                report(f"{name}, round {i + 1}", m)
        today = results["today"]
        best = min(m["first"]["wall"] for m in today)
        if "baseline" in results:
            old = results["baseline"]
            same = all(
                m["first"]["mtow"] == o["first"]["mtow"] and m["first"]["kmax"] == o["first"]["kmax"]
                for m, o in zip(today, old)
            )
            ratio_fresh = min(o["first"]["wall"] for o in old) / best
            print(
                f"  baseline / today, fresh environment (fastest of each): {ratio_fresh:.2f}x; "
                f"MTOW and K_max of the loop identical: {'yes' if same else 'NO'}"
            )
        ratio = best / TARGET_S
        print(
            f"  today's fresh-environment time (fastest of {len(today)}) against target "
            f"{TARGET_S:.0f} s: {best:.1f} s, ratio {ratio:.2f} -> {'OK' if ratio <= 1 else 'MISSED'}"
        )
        return 0 if ratio <= 1 else 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
