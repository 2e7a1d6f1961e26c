"""Benchmark of the loop at scale: per-point time, 2-rank DOE speed-up, first-call compile cost.

Prints, in one run:

1. **Per design point**: ``run_mdao("paper_case_study")`` warm (after one run in
   the same process), today's code against the branch-point code
   (``benchmarks/branch_point.py``: ``git archive`` of the commit the work started
   from, run in its own interpreter) in the same run, alternated, the fastest of
   ``--repeat`` runs each; the ratio against the 3.5× target and whether the
   results (iterations, MTOW, K_max) agree to rel 1e-9.
2. **Parallel DOE**: a ``--samples``-point Latin hypercube of paper_case_study,
   serial against ``mpirun -n 2``: whole-process wall time (imports, set-up,
   compilation, driver, read-back) and driver time, speed-up against 1.8×,
   cases and driver time per rank, and whether both give the same cases.
3. **First-call compile cost** of the numba kernels (``xacai``'s pass, the circle
   minimum of ``max_xacai``'s cutting planes and ``exact_index``'s): a fresh interpreter
   with an empty ``NUMBA_CACHE_DIR`` against a fresh interpreter on the cache the first
   one wrote.

Run: python benchmarks/bench_scale.py [--repeat 3] [--samples 64] [--skip-baseline] [--skip-doe]
[--baseline REV --target 1.0] (against another commit: 1.0 asks for no slowdown)
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.branch_point import BRANCH_POINT, extract, run_python  # noqa: E402

POINT_TARGET = 3.5
MPI_TARGET = 1.8
REL = 1e-9

POINT = r"""
import json, time
from ftsizing.mdao import run_mdao
run_mdao("paper_case_study")  # warm: imports, kernel load, caches
times = []
for _ in range({repeat}):
    t0 = time.perf_counter()
    r = run_mdao("paper_case_study")
    times.append(time.perf_counter() - t0)
print("BENCH_JSON", json.dumps({{"times": times, "iterations": r.iterations, "MTOW": r.MTOW,
                  "K_max": list(r.K_max.values())}}))
"""

DOE = r"""
import json, os, time
t_start = time.perf_counter()
from ftsizing.mdao.drivers.doe import run_doe
from openmdao.utils.mpi import MPI
res = run_doe({scenario!r}, {out!r})
rank = MPI.COMM_WORLD.rank if MPI is not None else 0
size = MPI.COMM_WORLD.size if MPI is not None else 1
import resource
usage = resource.getrusage(resource.RUSAGE_SELF)
load = {{"rank": rank, "driver_s": res.wall_time, "process_s": time.perf_counter() - t_start,
        "cpu_s": usage.ru_utime + usage.ru_stime, "max_rss_MiB": usage.ru_maxrss / 1024,
        "load_avg": os.getloadavg()[0]}}
loads = MPI.COMM_WORLD.gather(load, root=0) if MPI is not None and size > 1 else [load]
if rank == 0:
    rows = res.cases.rows
    print("BENCH_JSON", json.dumps({{"loads": loads, "ranks": res.ranks, "rows": rows,
                      "files": [str(f) for f in res.files]}}))
"""

COMPILE = r"""
import json, time
import numpy as np
t0 = time.perf_counter()
import ftsizing as fts
from ftsizing.controllability.exact_index import exact_index
t_import = time.perf_counter() - t0
v = fts.load_vehicle("hybrid_fw_vtol")
t0 = time.perf_counter()
fts.xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0)
t_x = time.perf_counter() - t0
t0 = time.perf_counter()
fts.max_xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0)  # the circle kernel of its cutting planes
t_c = time.perf_counter() - t0
t0 = time.perf_counter()
exact_index(v.Bl, v.Bnl, v.lower, v.upper, v.u0)
t_e = time.perf_counter() - t0
print("BENCH_JSON", json.dumps({"import": t_import, "xacai": t_x, "circle": t_c, "exact_index": t_e}))
"""


def _result(stdout: str) -> dict:
    """The JSON line a snippet printed (OpenMDAO and MPI may print around it)."""
    for line in reversed(stdout.splitlines()):
        if line.startswith("BENCH_JSON "):
            return json.loads(line[len("BENCH_JSON ") :])
    raise RuntimeError(f"no result in the output:\n{stdout[-2000:]}")


def per_point(
    repeat: int, baseline: bool, tmp: Path, commit: str = BRANCH_POINT, target: float = POINT_TARGET
):
    src = extract(tmp / "branch_point", commit) if baseline else None
    env = {"NUMBA_CACHE_DIR": str(tmp / "numba_bp")}
    now, old = [], []
    for _ in range(2):  # alternated, so that a change of machine load hits both
        now.append(_result(run_python(None, POINT.format(repeat=repeat))))
        if baseline:
            old.append(_result(run_python(src, POINT.format(repeat=repeat), env=env)))
    t_now = min(t for r in now for t in r["times"])
    print(f"per design point (run_mdao paper_case_study, warm, fastest of {2 * repeat}):")
    print(
        f"  today:        {t_now:.3f} s  ({now[0]['iterations']} iterations, MTOW {now[0]['MTOW']:.10g} kg)"
    )
    if not baseline:
        return
    t_old = min(t for r in old for t in r["times"])
    same = (
        now[0]["iterations"] == old[0]["iterations"]
        and abs(now[0]["MTOW"] - old[0]["MTOW"]) <= REL * abs(old[0]["MTOW"])
        and all(abs(a - b) <= REL * abs(b) for a, b in zip(now[0]["K_max"], old[0]["K_max"]))
    )
    ratio = t_old / t_now
    print(
        f"  branch point: {t_old:.3f} s  ({old[0]['iterations']} iterations, "
        f"MTOW {old[0]['MTOW']:.10g} kg; commit {commit[:10]})"
    )
    print(
        f"  speed-up {ratio:.2f}x against target {target}x -> "
        f"{'OK' if ratio >= target else 'MISSED'}; results identical to rel 1e-9: "
        f"{'yes' if same else 'NO'}"
    )


def _scenario(samples: int, tmp: Path) -> Path:
    import yaml

    from ftsizing.io.resources import find_resource

    doc = yaml.safe_load(find_resource("paper_case_study", "scenarios").read_text())
    doc["name"] = f"paper_case_study_lhs{samples}"
    doc["doe"]["samples"] = samples
    path = tmp / f"{doc['name']}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def parallel_doe(samples: int, tmp: Path):
    import time

    scenario = _scenario(samples, tmp)
    runs = {}
    mpirun = Path(sys.executable).parent / "mpirun"
    env = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}
    for ranks in (1, 2):
        out = tmp / f"doe_{ranks}"
        out.mkdir()
        prefix = None if ranks == 1 else [str(mpirun), "-n", "2", "--oversubscribe"]
        t0 = time.perf_counter()
        doc = _result(
            run_python(None, DOE.format(scenario=str(scenario), out=str(out)), env=env, prefix=prefix)
        )
        doc["wall"] = time.perf_counter() - t0
        doc["record_bytes"] = sum(os.path.getsize(f) for f in doc["files"])
        runs[ranks] = doc
    s, p = runs[1], runs[2]
    same = len(s["rows"]) == len(p["rows"]) == samples and all(
        a["index"] == b["index"] and all(_close(a[k], b[k]) for k in a) for a, b in zip(s["rows"], p["rows"])
    )
    drv_s = max(ld["driver_s"] for ld in s["loads"])
    drv_p = max(ld["driver_s"] for ld in p["loads"])
    print(f"parallel DOE ({samples}-point Latin hypercube of paper_case_study, {os.cpu_count()} cores):")
    print(
        f"  load average at the end: serial {s['loads'][0]['load_avg']:.1f}, "
        f"2 ranks {max(ld['load_avg'] for ld in p['loads']):.1f}"
    )
    print(
        f"  serial:  {s['wall']:.1f} s wall ({drv_s:.1f} s in the driver, "
        f"CPU {s['loads'][0]['cpu_s']:.1f} s, "
        f"{drv_s / samples:.3f} s per point), recording {s['record_bytes'] / 1024:.0f} KiB "
        f"({s['record_bytes'] / samples / 1024:.1f} KiB per point), "
        f"peak memory {s['loads'][0]['max_rss_MiB']:.0f} MiB"
    )
    print(
        f"  2 ranks: {p['wall']:.1f} s wall ({drv_p:.1f} s in the driver), "
        f"recordings {p['record_bytes'] / 1024:.0f} KiB"
    )
    for ld in sorted(p["loads"], key=lambda ld: ld["rank"]):
        n = len(range(ld["rank"], samples, 2))
        print(
            f"    rank {ld['rank']}: {n} cases, driver {ld['driver_s']:.1f} s, "
            f"process {ld['process_s']:.1f} s (CPU {ld['cpu_s']:.1f} s), "
            f"peak memory {ld['max_rss_MiB']:.0f} MiB"
        )
    cpu_s = s["loads"][0]["cpu_s"] / samples
    cpu_p = sum(ld["cpu_s"] for ld in p["loads"]) / samples
    print(
        f"  CPU per case: serial {cpu_s:.3f} s, 2 ranks {cpu_p:.3f} s ({cpu_p / cpu_s:.2f}x: what "
        f"running two ranks side by side costs, whatever else the machine runs)"
    )
    for name, a, b in (("wall", s["wall"], p["wall"]), ("driver", drv_s, drv_p)):
        print(
            f"  speed-up ({name}) {a / b:.2f}x against target {MPI_TARGET}x -> "
            f"{'OK' if a / b >= MPI_TARGET else 'MISSED'}"
        )
    print(f"  same cases and results as serial (rel 1e-9): {'yes' if same else 'NO'}")


def _close(a, b):
    if isinstance(a, list):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b))
    if isinstance(a, float):
        return abs(a - b) <= REL * max(abs(a), abs(b), 1e-300)
    return a == b


def compile_cost(tmp: Path):
    cache = tmp / "numba_cache"
    env = {"NUMBA_CACHE_DIR": str(cache)}
    cold = _result(run_python(None, COMPILE, env=env))
    warm = _result(run_python(None, COMPILE, env=env))
    files = sum(1 for _ in cache.rglob("*.nbc")) if cache.exists() else 0
    print("first-call cost of the numba kernels (fresh interpreter; empty cache vs the cache it wrote):")
    for key, label in (
        ("xacai", "xacai kernel"),
        ("circle", "circle kernel (max_xacai)"),
        ("exact_index", "exact_index kernel"),
    ):
        print(
            f"  {label:26s} cold {cold[key]:6.2f} s, warm {warm[key]:6.3f} s "
            f"-> compile cost {cold[key] - warm[key]:.2f} s"
        )
    print(f"  ({files} cached kernels written to the cache dir; import ftsizing {warm['import']:.2f} s)")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=3, help="timed runs per process (2 processes each)")
    p.add_argument("--samples", type=int, default=64, help="DOE size")
    p.add_argument("--skip-baseline", action="store_true", help="do not time the branch-point code")
    p.add_argument(
        "--baseline",
        default=BRANCH_POINT,
        metavar="REV",
        help="the commit to time against (default: the branch point of the scale work)",
    )
    p.add_argument(
        "--target",
        type=float,
        default=POINT_TARGET,
        help="the per-point speed-up required against --baseline (1.0: no slower)",
    )
    p.add_argument("--skip-doe", action="store_true", help="do not run the serial and 2-rank DOE")
    args = p.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench_scale_"))
    try:
        commit = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", args.baseline], check=True, capture_output=True, text=True
        ).stdout.strip()
        per_point(max(1, args.repeat), not args.skip_baseline, tmp, commit, args.target)
        if not args.skip_doe:
            parallel_doe(args.samples, tmp)
        compile_cost(tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
