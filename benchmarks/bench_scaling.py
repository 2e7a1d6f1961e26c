"""How the indices and the assessment scale with the number of effectors m and of V columns s.

Prints, measured in this one run (minimum of a few repeats: the machine is shared):

1. ACAI, XACAI, the exact index, the maximum over K (k_cap = 3) and a one-case
   ``assess`` against m (CPU time of the process: :func:`best_time`), for n = 4
   and n = 6, on random rotor-only vehicles (limits [0, 1], u0 at the centre of
   the box: inside) and, for the XACAI, with even terms on every column and
   ranges about 0. The growth rate is the slope of log t
   against log m over the three largest m; "m in 60 s" extrapolates that fit.
2. The exact index against s = 0..6, the number of surfaces whose even term splits
   the set into 2^s branch zonotopes (n = 4, m = 10): the pruned branch search, the
   branches it evaluated, and the full branch search up to s = 3.
3. The exact index at n = 6, m = 36 with no even terms against ACAI's time (target
   ≤ 1.5×).
4. The batched XACAI of ``paper_sizing``'s 66 cases (m = 10, n = 4) against the
   per-call path: µs per index, and the values equal (``bench_batched.py``).
5. ``ftsizing assess lilium_class_hover`` (36 fans, six axes, 37 cases) as a
   subprocess: wall and CPU time and peak resident memory (target ≤ 10 s, ≤ 1 GB).

With ``--figure PATH`` it draws the curves of 1 and 2 on log-log axes with their
fitted rates (docs/scaling.png). Run: python benchmarks/bench_scaling.py --figure docs/scaling.png
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import time
from functools import partial

import numpy as np

import ftsizing as fts
from bench_batched import batched_xacai

M4 = (6, 8, 10, 14, 18, 24)
M6 = (8, 10, 14, 18, 24, 30, 36)


def best_time(fn, repeat: int = 3, budget: float = 20.0) -> float:
    """Least CPU time (s, every thread of the process) of up to ``repeat`` calls.

    CPU time, not wall time: on a shared machine a call longer than a scheduler
    slice is stretched by the other jobs' share of the cores, a short one is not,
    which bends the curves. Fewer calls once ``budget`` seconds are spent.
    """
    best, spent = np.inf, 0.0
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        dt = time.process_time() - t0
        best, spent = min(best, dt), spent + dt
        if spent > budget:
            break
    return best


def rotor_problem(n: int, m: int, seed: int = 0, *, even: bool = False):
    """Random effectiveness; rotors [0, 1] with u0 at the box's centre, or surfaces ±1 with even terms."""
    rng = np.random.default_rng(seed)
    Bl = rng.normal(size=(n, m))
    if even:
        Bnl = 0.3 * rng.normal(size=(n, m))
        lower, upper = -np.ones(m), np.ones(m)
        u0 = 0.05 * rng.normal(size=n)
    else:
        Bnl = np.zeros((n, m))
        lower, upper = np.zeros(m), np.ones(m)
        u0 = Bl @ (0.5 * upper)
    return Bl, Bnl, lower, upper, u0


def rotor_vehicle(n: int, m: int, seed: int = 0):
    """A random hover vehicle of m rotors (thrust 0-1 N, Z = -1 per N) holding its weight at the box's centre.

    Columns come in mirror pairs (the same Z, opposite moments), so that the
    centre of the box has zero moment and u0 = (Z = -m g) is inside. Written as a
    model file and loaded, as a user's vehicle is.
    """
    import tempfile

    import yaml

    rng = np.random.default_rng(seed)
    axes = ["X", "Y", "Z", "L", "M", "N"] if n == 6 else ["Z", "L", "M", "N"]
    effectors, v = [], np.zeros(n)
    for j in range(m):
        v = rng.normal(size=n) if j % 2 == 0 else -v
        d = {a: float(x) for a, x in zip(axes, v)}
        d["Z"] = -1.0
        effectors.append({"name": f"r{j + 1}", "kind": "rotor", "limits_N": [0, 1.0], "derivatives": d})
    A = np.zeros((9, 9))
    A[0, 7], A[1, 6], A[6, 3], A[7, 4], A[8, 5] = -9.81, 9.81, 1.0, 1.0, 1.0
    spec = {
        "name": f"random_{n}x{m}",
        "description": "random rotor vehicle (benchmarks/bench_scaling.py)",
        "mass_kg": 0.5 * m / 9.81,
        "inertia_kg_m2": {"Ixx": 1.0, "Iyy": 1.0, "Izz": 1.0},
        "flight_condition": {"u_b0_m_s": 0.0, "g_m_s2": 9.81},
        "state_matrix": A.tolist(),
        "authority_axes": axes,
        "nominal_effort": {"method": "weight"},
        "effectors": effectors,
    }
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        yaml.safe_dump(spec, f)
    try:
        return fts.load_vehicle(f.name)
    finally:
        os.unlink(f.name)


def growth(ms, ts) -> float:
    """Slope of log t against log m over the three largest m."""
    x, y = np.log(np.asarray(ms[-3:], float)), np.log(np.asarray(ts[-3:], float))
    return float(np.polyfit(x, y, 1)[0])


def in_a_minute(ms, ts, per_run=lambda m: 1) -> int:
    """The m at which the fitted power law (times ``per_run(m)`` calls) reaches 60 s."""
    k = growth(ms, ts)
    m0, t0 = ms[-1], ts[-1]
    m = m0
    while m < 400 and per_run(m) * t0 * (m / m0) ** k < 60.0:
        m += 1
    return m


def curves_against_m(n: int, ms) -> dict:
    """Times of every index (and a one-case assess) against m at n axes."""
    out = {k: [] for k in ("acai", "xacai", "exact", "max_k", "assess")}
    Bl, Bnl, lower, upper, u0 = rotor_problem(n, n + 2)
    fts.exact_index(Bl, Bnl, lower, upper, u0)  # compiled, or loaded from the cache
    for m in ms:
        Bl, Bnl, lower, upper, u0 = rotor_problem(n, m)
        surfaces = rotor_problem(n, m, even=True)
        out["acai"].append(best_time(partial(fts.acai, Bl, lower, upper, u0)))
        out["xacai"].append(best_time(partial(fts.xacai, *surfaces)))
        out["exact"].append(best_time(partial(fts.exact_index, Bl, Bnl, lower, upper, u0)))
        out["max_k"].append(best_time(partial(fts.max_xacai, Bl, Bnl, lower, upper, u0, k_cap=3.0)))
        vehicle = rotor_vehicle(n, m)
        out["assess"].append(best_time(partial(fts.assess, vehicle, "r1:loss", k_cap=3.0), repeat=2))
        row = "  ".join(f"{k} {v[-1] * 1e3:9.2f} ms" for k, v in out.items())
        print(f"n={n} m={m:3d}  {row}", flush=True)
    return out


def curve_against_s(s_values=(0, 1, 2, 3, 4, 5, 6), reference_max: int = 3) -> list:
    """The exact index at n = 4, m = 10 with s V columns (even terms, ranges about 0).

    Prints the time of the pruned branch search, how many of the 2^s branch zonotopes
    it evaluated, and, up to s = ``reference_max``, the full branch search
    (``prune=False``, every branch's facets searched) with the two values.
    """
    times = []
    for s in s_values:
        Bl, Bnl, lower, upper, u0 = rotor_problem(4, 10)
        rng = np.random.default_rng(s)
        Bnl[:, :s] = 0.3 * rng.normal(size=(4, s))
        lower[:s] = -1.0
        r = fts.exact_index(Bl, Bnl, lower, upper, u0)
        times.append(best_time(partial(fts.exact_index, Bl, Bnl, lower, upper, u0), repeat=2))
        line = (
            f"exact index, n=4 m=10, s={s}: {times[-1] * 1e3:.2f} ms, "
            f"{r.searched} of {r.n_branches} branches searched, {r.nodes} hyperplane sets"
        )
        if s <= reference_max:
            full = partial(fts.exact_index, Bl, Bnl, lower, upper, u0, prune=False)
            t_full = best_time(full, repeat=2)
            same = "same value" if full().value == r.value else "VALUES DIFFER"
            line += f"; every branch searched: {t_full * 1e3:.2f} ms, {same}"
        print(line, flush=True)
    return times


def exact_against_acai() -> None:
    Bl, Bnl, lower, upper, u0 = rotor_problem(6, 36)
    fts.exact_index(Bl, Bnl, lower, upper, u0)  # compiled, or loaded from the cache
    t_acai = best_time(lambda: fts.acai(Bl, lower, upper, u0), repeat=5)
    t_exact = best_time(lambda: fts.exact_index(Bl, Bnl, lower, upper, u0), repeat=5)
    a, e = fts.acai(Bl, lower, upper, u0).value, fts.exact_index(Bl, Bnl, lower, upper, u0).value
    ratio = t_exact / t_acai
    print(
        f"exact index n=6 m=36 (no even terms): {t_exact * 1e3:.1f} ms, ACAI {t_acai * 1e3:.1f} ms, "
        f"ratio {ratio:.2f} (target <= 1.5) {'OK' if ratio <= 1.5 else 'MISSED'}; "
        f"values {e:.12g} and {a:.12g}"
    )


def assess_lilium() -> None:
    exe = os.path.join(os.path.dirname(sys.executable), "ftsizing")
    cmd = ["/usr/bin/time", "-v", exe, "assess", "lilium_class_hover"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    rss = next((int(line.split()[-1]) for line in run.stderr.splitlines() if "Maximum resident" in line), 0)
    rows = sum(1 for line in run.stdout.splitlines() if line.startswith("lilium_class "))
    print(
        f"ftsizing assess lilium_class_hover (36 fans, 6 axes, {rows} cases): wall {wall:.1f} s, "
        f"CPU {cpu:.1f} s, peak RSS {rss / 1024:.0f} MB (targets <= 10 s, <= 1024 MB); exit {run.returncode}"
    )


def figure(path, curves, s_times) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    for ax, (n, ms) in zip(axes[:2], ((4, M4), (6, M6))):
        for name, ts in curves[n].items():
            ax.loglog(ms[: len(ts)], ts, "o-", label=f"{name} (m^{growth(ms[: len(ts)], ts):.1f})")
        ax.set_xlabel("effectors m")
        ax.set_ylabel("time (s)")
        ax.set_title(f"n = {n} axes")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    s = np.arange(len(s_times))
    ax = axes[2]
    ax.semilogy(s, s_times, "o-", label="exact index")
    if len(s) > 2:
        rate = np.polyfit(s[-3:], np.log2(s_times[-3:]), 1)[0]
        ax.set_title(f"n = 4, m = 10: against s (x2^{rate:.2f} per V column)")
    ax.set_xlabel("V columns s (surfaces with even terms)")
    ax.set_ylabel("time (s)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(f"ftsizing scaling, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--figure", metavar="PATH", help="draw the curves (PNG)")
    parser.add_argument("--skip-curves", action="store_true", help="only the one-run targets")
    parser.add_argument("--s-max", type=int, default=6, help="largest number of V columns timed")
    args = parser.parse_args()
    print(f"{os.cpu_count()} cores, load averages {os.getloadavg()}")
    exact_against_acai()
    batched_xacai()
    assess_lilium()
    if args.skip_curves:
        return
    curves = {4: curves_against_m(4, M4), 6: curves_against_m(6, M6)}
    s_times = curve_against_s(tuple(range(args.s_max + 1)))
    print("\ngrowth rates (slope of log t on log m, three largest m) and the largest m in 60 s:")
    for n, ms in ((4, M4), (6, M6)):
        for name, ts in curves[n].items():
            per_run = (lambda m: m + 1) if name == "assess" else (lambda m: 1)
            print(
                f"  n={n} {name:7s} m^{growth(ms, ts):.2f}; m in 60 s: {in_a_minute(ms, ts, per_run)}"
                + (" (every single loss, m + 1 cases)" if name == "assess" else "")
            )
    print(f"load averages at the end {os.getloadavg()}")
    if args.figure:
        figure(args.figure, curves, s_times)


if __name__ == "__main__":
    main()
