"""Benchmark of the sign search: cost against the number of surfaces.

Random 4-axis vehicles (fixed seed) with s control surfaces — linear on L and M,
even (|δ|, drag-like) on X and N, range ±0.4 — and 4 rotors (linear, [0, 1]), each
with a positive nominal XACAI (drawn again otherwise: the sizing's ρ_ref).
For s = 4, 6, …, 16 and ``--problems`` vehicles each, prints, measured in this
one run:

* trim: ``fts.trim_case`` of the nominal case (s straddling even-term surfaces,
  2^s sign patterns), branch and bound (``sign_search='bnb'``) against the
  enumeration (``'enumerate'``, where s ≤ ``--max-enum``): mean and max time,
  the ratio of the means, and the largest relative objective difference;
* sizing: ``size_case`` of the loss of one rotor (s surfaces + 3 rotors live),
  α = 0.5 of the nominal XACAI, weighted eq 52, the same comparison (wall time
  of the whole ``size_case``: binding, search and the XACAI recomputation).

Target: s = 16 in ≤ 0.5 s for each (branch and bound, max over the problems).

Run: python benchmarks/bench_signs.py [--problems 5] [--max-enum 12] [--seed 2024]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import ftsizing as fts
from baselines import random_vehicle
from ftsizing.sizing import size_case

SIZES = (4, 6, 8, 10, 12, 14, 16)
ROTORS = 4


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def _rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def _row(kind, s, bnb_t, enum_t, diff, extra):
    b_mean, b_max = np.mean(bnb_t), np.max(bnb_t)
    if enum_t:
        e_mean = np.mean(enum_t)
        enum = f"{e_mean * 1e3:10.1f} {e_mean / b_mean:8.1f}x {diff:9.1e}"
    else:
        enum = f"{'-':>10} {'-':>9} {'-':>9}"
    print(f"{kind:6s} {s:3d} {2**s:7d} {b_mean * 1e3:9.1f} {b_max * 1e3:9.1f} {enum} {extra}", flush=True)
    return b_max


def _vehicles(rng, s: int, count: int) -> list:
    """``count`` random vehicles with s surfaces and their nominal XACAI ρ_ref, which is > 0.

    Sizing needs a nominal vehicle that meets its own requirement (ρ_ref ≥ 0: ``size_case``
    refuses a negative one); a draw whose trim point u0 lies outside its attainable set
    (negative XACAI) is drawn again.
    """
    out = []
    for _ in range(100 * count):
        v = random_vehicle(rng, s, ROTORS, name=f"random_s{s}")
        rho = fts.xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0).value
        if rho > 0:
            out.append((v, rho))
            if len(out) == count:
                return out
    raise RuntimeError(f"fewer than {count} of {100 * count} random vehicles with s = {s} have XACAI > 0")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--problems", type=int, default=5, help="random vehicles per size (default 5)")
    p.add_argument("--max-enum", type=int, default=12, help="largest s enumerated (default 12)")
    p.add_argument("--seed", type=int, default=2024)
    p.add_argument("--sizes", default=",".join(map(str, SIZES)))
    args = p.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    rng = np.random.default_rng(args.seed)
    warm = random_vehicle(rng, 4, ROTORS, name="random_s4")  # imports, the compiled XACAI kernel
    fts.trim_case(warm, fts.FailureCase())
    size_case(warm, "e4:loss", alpha=0.5, rho_ref=1.0)

    print(f"{args.problems} random vehicles per size, s surfaces + {ROTORS} rotors, 4 axes, seed {args.seed}")
    print("times in ms: branch and bound mean / max, enumeration mean, ratio enum/bnb of the means,")
    print(
        "max relative objective difference bnb vs enumeration; solves = exact pattern solves "
        "(leaves) / relaxations, means\n"
    )
    print(
        f"{'kind':6s} {'s':>3} {'2^s':>7} {'bnb mean':>9} {'bnb max':>9} {'enum mean':>10} "
        f"{'ratio':>9} {'max rel':>9} solves"
    )
    worst = {"trim": 0.0, "sizing": 0.0}
    for s in sizes:
        drawn = _vehicles(rng, s, args.problems)
        vehicles = [v for v, _ in drawn]
        enum = s <= args.max_enum
        # trim, nominal case
        bt, et, diff, leaves, nodes = [], [], 0.0, [], []
        for veh in vehicles:
            r, dt = _timed(lambda v=veh: fts.trim_case(v, fts.FailureCase(), sign_search="bnb"))
            bt.append(dt)
            leaves.append(r.patterns)
            nodes.append(r.nodes)
            if enum:
                ref, dt = _timed(lambda v=veh: fts.trim_case(v, fts.FailureCase(), sign_search="enumerate"))
                et.append(dt)
                diff = max(diff, _rel(r.objective, ref.objective))
        bmax = _row("trim", s, bt, et, diff, f"{np.mean(leaves):.0f} / {np.mean(nodes):.0f}")
        if s == 16:
            worst["trim"] = bmax
        # sizing, loss of one rotor
        bt, et, diff, leaves, qps, status = [], [], 0.0, [], [], set()
        for veh, rho in drawn:
            case = f"e{s}:loss"
            r, dt = _timed(
                lambda v=veh, c=case, rr=rho: size_case(v, c, alpha=0.5, rho_ref=rr, sign_search="bnb")
            )
            bt.append(dt)
            leaves.append(r.patterns)
            qps.append(r.qp_solves - r.patterns)
            status.add(r.status)
            if enum:
                ref, dt = _timed(
                    lambda v=veh, c=case, rr=rho: size_case(
                        v, c, alpha=0.5, rho_ref=rr, sign_search="enumerate"
                    )
                )
                et.append(dt)
                if ref.ok or r.ok:
                    diff = max(diff, _rel(r.objective, ref.objective))
                if ref.status != r.status:
                    status.add(f"MISMATCH {ref.status}")
        bmax = _row(
            "sizing",
            s,
            bt,
            et,
            diff,
            f"{np.mean(leaves):.0f} / {np.mean(qps):.0f}  ({', '.join(sorted(status))})",
        )
        if s == 16:
            worst["sizing"] = bmax
    if 16 in sizes:
        for kind, t in worst.items():
            print(
                f"\ns = 16 {kind}: max {t:.3f} s per case; target <= 0.5 s {'OK' if t <= 0.5 else 'MISSED'}",
                end="",
            )
        print()


if __name__ == "__main__":
    main()
