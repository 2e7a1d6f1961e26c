"""Benchmark of a DOE's fixed cost: serial against ``mpirun -n 2``, and where the start-up goes.

Prints, in one run, for today's code and for a baseline commit (``--baseline``,
default :data:`BASELINE`, the commit the fixed-cost work started from; ``git
archive`` into a temporary folder, first on ``PYTHONPATH``, as
``benchmarks/bench_scale.py --baseline`` does; ``--baseline none`` skips it):

1. ``ftsizing doe`` on Latin hypercubes of ``paper_case_study`` with 1, 16 and 64
   points (``--points``), serial and on ``mpirun -n 2``: whole-process wall time
   (imports, set-up, compilation, the points, the outputs) and CPU time (user +
   system of the process and its children: what a loaded machine does not
   inflate), the 2-rank speed-up against :data:`TARGETS` (1.8x at 16 points, 1.9x at
   64), and the 1-point DOE against :data:`ONE_POINT_TARGET` (1.5 s after the first
   run in an environment);
2. the **fixed-cost split** of a serial run, from fresh processes:

   * *first run in an environment*: a 1-point DOE on an empty ``NUMBA_CACHE_DIR``
     (every run may write Python's bytecode, whatever ``PYTHONDONTWRITEBYTECODE``
     says); *compilation* is its time less the same run on the caches it wrote;
   * *imports*: a process that imports what ``ftsizing doe`` imports before its
     set-up (the command line, ``ftsizing.mdao.drivers.doe`` and OpenMDAO with it,
     the scenario loader) and exits;
   * *per point*: (T(64) - T(16)) / 48 of the serial runs;
   * *set-up and outputs*: the 1-point run less the imports and one point (the
     scenario, the loop's set-up, the kernels loaded from the cache, the recording
     read back, the run folder written, the interpreter's exit);

3. whether the cases are the same: every run's ``doe.json`` rows against today's
   serial run at the same size (serial and 2 ranks, today and baseline: rel 1e-12).

Every measurement is the fastest of ``--repeat`` runs, today's and the baseline's
alternated so that a change of machine load hits both; beside the speed-up of the
fastest runs, the median and range of the ratios of each serial run to the 2-rank
run right after it (a shared machine's speed changes from one minute to the next,
by up to 2x on the one this was written on, which either ratio alone may catch). The split is printed in
wall and in CPU time; the load average before and after: on a shared machine the
wall times and ratios are noisy (a part may even come out negative), the CPU
times less so.

Run: python benchmarks/bench_doe.py [--baseline REV|none] [--points 1 16 64] [--repeat 2]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.branch_point import extract  # noqa: E402

#: The commit the fixed-cost work started from (the DOE set up twice, report plug-ins loaded).
BASELINE = "08c2efc953594529d8496b651b50ae615bdcde80"
#: Points -> the 2-rank speed-up asked for.
TARGETS = {16: 1.8, 64: 1.9}
#: s: a 1-point serial DOE after the first run in an environment.
ONE_POINT_TARGET = 1.5
REL = 1e-12

#: What ``ftsizing doe`` imports before its set-up: its command line (the parser of ``doe``
#: alone where the version has it, every command's before), the loop, the scenario loader.
IMPORTS = (
    "import importlib, inspect; cli = importlib.import_module('ftsizing.cli.main'); "
    "cli.build_parser(*(['doe'] if inspect.signature(cli.build_parser).parameters else [])); "
    "import ftsizing.mdao.drivers.doe, ftsizing.controllability.indices.scenario"
)


def scenario_file(points: int, folder: Path, scenarios: Path) -> Path:
    """``scenarios``' paper_case_study with its ``doe:`` Latin hypercube resized to ``points``.

    Each version reads its own copy: the file's field names may have changed since the
    baseline.
    """
    import yaml

    doc = yaml.safe_load((scenarios / "paper_case_study.yaml").read_text())
    doc["name"] = f"paper_case_study_lhs{points}"
    doc["doe"]["samples"] = points
    path = folder / f"{doc['name']}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


class Version:
    """One code version: its source folder, its own numba cache, its runs' timings."""

    def __init__(self, name: str, src: Path, tmp: Path, scenarios: Path):
        self.name, self.src, self.scenarios = name, src, scenarios
        self.work = tmp / name.replace(" ", "_")
        self.work.mkdir()
        self.cache = self.work / "numba"
        self.times: dict = {}
        self.rows: dict = {}
        self.pairs: dict = {}  # points -> serial/2-rank wall ratios of back-to-back runs

    def env(self, cache: Path | None = None) -> dict:
        env = {**os.environ, "OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}
        # "after the first run in an environment": Python's bytecode cached as well as
        # numba's (an installed package has its .pyc; a shell that forbids writing them,
        # PYTHONDONTWRITEBYTECODE, would compile the sources of every module at every run)
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPATH"] = os.pathsep.join([str(self.src), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
        env["NUMBA_CACHE_DIR"] = str(cache or self.cache)
        return env

    def run(self, args: list, *, ranks: int = 1, cache: Path | None = None) -> tuple[float, float]:
        """Wall and CPU time (s) of ``python args`` (under ``mpirun -n ranks`` when > 1)."""
        prefix = [] if ranks == 1 else [str(_mpirun()), "-n", str(ranks), "--oversubscribe"]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        proc = subprocess.run(
            [*prefix, sys.executable, *args],
            capture_output=True,
            text=True,
            env=self.env(cache),
            cwd=str(self.work),
        )
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if proc.returncode not in (0, 3):  # 3: some point not fault tolerant, still an answer
            raise RuntimeError(f"{self.name}: {' '.join(map(str, args))} failed:\n{proc.stderr[-3000:]}")
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        return wall, cpu

    def doe(self, scenario: Path, points: int, ranks: int, *, cache: Path | None = None, key=None):
        out = self.work / f"doe_{points}_{ranks}"
        args = ["-m", "ftsizing.cli", "doe", str(scenario), "--out", str(out), "--force"]
        wall, cpu = self.run([*args, "--no-figures", "--quiet"], ranks=ranks, cache=cache)
        self.rows[(points, ranks)] = json.loads((out / "doe.json").read_text())["rows"]
        self._keep(key or (points, ranks), wall, cpu)

    def imports(self):
        self._keep("imports", *self.run(["-c", IMPORTS]))

    def _keep(self, key, wall, cpu):
        best = self.times.get(key)
        if best is None or wall < best[0]:
            self.times[key] = (wall, cpu)
        self.last = wall


def _mpirun() -> Path:
    own = Path(sys.executable).parent / "mpirun"
    return own if own.exists() else Path(shutil.which("mpirun") or "mpirun")


def _close(a, b) -> bool:
    if isinstance(a, dict):  # by position: a variable may have been renamed since the baseline
        return isinstance(b, dict) and len(a) == len(b) and _close(list(a.values()), list(b.values()))
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= REL * max(abs(a), abs(b), 1e-300)
    return a == b


def measure(versions: list[Version], points: list[int], repeat: int) -> None:
    scenarios = {v.name: {n: scenario_file(n, v.work, v.scenarios) for n in points} for v in versions}
    for v in versions:  # the first run in an environment: empty cache, then kept
        v.doe(scenarios[v.name][1], 1, 1, cache=v.cache, key="first")
    for _ in range(repeat):
        for v in versions:
            v.imports()
            for n in points:
                walls = []
                for ranks in (1, 2) if n > 1 else (1,):
                    v.doe(scenarios[v.name][n], n, ranks)
                    walls.append(v.last)
                if n > 1:
                    v.pairs.setdefault(n, []).append(walls[0] / walls[1])


def report(versions: list[Version], points: list[int]) -> None:
    print(f"load average (1, 5, 15 min) at the end: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    for v in versions:
        t = v.times
        print(f"\n{v.name}:")
        head = "  points  serial wall (CPU)   2 ranks wall (CPU)   speed-up  target"
        print(f"{head}   back-to-back (median, range)")
        for n in points:
            s = t[(n, 1)]
            if n == 1:
                ok = "OK" if s[0] <= ONE_POINT_TARGET else "MISSED"
                target = f"<= {ONE_POINT_TARGET} s {ok}"
                print(f"  {n:6d}  {s[0]:6.2f} s ({s[1]:5.2f})   {'-':>17s}   {'-':>6s}    {target}")
                continue
            p = t[(n, 2)]
            target = TARGETS.get(n)
            verdict = "" if target is None else f"{target}x {'OK' if s[0] / p[0] >= target else 'MISSED'}"
            pairs = sorted(v.pairs[n])
            spread = f"{statistics.median(pairs):.2f}x ({pairs[0]:.2f}-{pairs[-1]:.2f}, {len(pairs)} pairs)"
            print(
                f"  {n:6d}  {s[0]:6.2f} s ({s[1]:5.2f})   {p[0]:6.2f} s ({p[1]:5.2f})   "
                f"{s[0] / p[0]:5.2f}x    {verdict:10s} {spread}"
            )
        split = fixed_cost(t, points)
        if split:
            print("  fixed cost of a serial run (s: wall, CPU):")
            for label, (wall, cpu) in split.items():
                print(f"    {label:40s} {wall:6.2f}  {cpu:6.2f}")


def fixed_cost(t: dict, points: list[int]) -> dict:
    """The split of a serial run, (wall, CPU) s per part (see the module notes); empty
    without 1, 16 and 64 points."""
    if not {1, 16, 64} <= set(points):
        return {}

    def split(k: int) -> dict:
        point = (t[(64, 1)][k] - t[(16, 1)][k]) / 48
        one = t[(1, 1)][k]
        return {
            "first run in an environment (1 point)": t["first"][k],
            "compilation (first run less a warm one)": t["first"][k] - one,
            "imports (a process that only imports)": t["imports"][k],
            "set-up and outputs": one - t["imports"][k] - point,
            "per point": point,
        }

    wall, cpu = split(0), split(1)
    return {label: (wall[label], cpu[label]) for label in wall}


def same_cases(versions: list[Version], points: list[int]) -> None:
    ref = versions[0].rows
    print("\nsame cases as today's serial run (rel 1e-12):")
    for v in versions:
        for key, rows in sorted(v.rows.items()):
            n, ranks = key
            same = len(rows) == n and _close(rows, ref[(n, 1)])
            plural = "s" if ranks > 1 else ""
            print(f"  {v.name:9s} {n:3d} points, {ranks} rank{plural}: {'yes' if same else 'NO'}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--baseline", default=BASELINE, metavar="REV|none", help="the commit to compare with")
    p.add_argument("--points", type=int, nargs="+", default=[1, 16, 64], help="DOE sizes (1 is always run)")
    p.add_argument("--repeat", type=int, default=2, help="runs of each measurement (the fastest is kept)")
    args = p.parse_args(argv)
    points = sorted({1, *args.points})
    tmp = Path(tempfile.mkdtemp(prefix="bench_doe_"))
    print(f"load average (1, 5, 15 min) at the start: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"{os.cpu_count()} cores; paper_case_study Latin hypercubes of {points} points")
    try:
        versions = [Version("today", ROOT / "src", tmp, ROOT / "scenarios")]
        if args.baseline != "none":
            git = ["git", "-C", str(ROOT), "rev-parse", args.baseline]
            commit = subprocess.run(git, check=True, capture_output=True, text=True).stdout.strip()
            src = extract(tmp / "baseline_src", commit)
            versions.append(Version(f"baseline {commit[:10]}", src, tmp, src / "ftsizing" / "_scenarios"))
        measure(versions, points, max(1, args.repeat))
        report(versions, points)
        same_cases(versions, points)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
