"""Slow, obvious implementations: benchmark baselines and test cross-checks.

``xacai_per_subset_loop`` is the straightforward way the sizing paper's
supplemental script computes the index: one ``scipy.linalg.null_space`` call per
(n-1)-subset in a Python loop. For a degenerate subset (null space of dimension
2) it samples the unit circle of the null space densely instead of solving
exactly, so it also serves as the "sampled" side of the exact-vs-sampled check.

``branches`` and ``ray_exits`` are the slow side of the exact nonlinear index
(``ftsizing.controllability.exact_index``): the branch zonotopes of eq 33 written
out directly, and first exits from their union by fine stepping along rays.

``random_vehicle`` draws the random surface-and-rotor vehicles on which the tests
cross-check sizing and sign search and the benchmarks time them.
"""

from __future__ import annotations

import itertools
from dataclasses import replace

import numpy as np
from scipy.linalg import null_space

import ftsizing as fts
from ftsizing.allocation.attainable import Zonotope


def _abs_range(lo, hi):
    straddle = (lo <= 0) & (hi >= 0)
    return np.where(straddle, 0.0, np.minimum(abs(lo), abs(hi))), np.maximum(abs(lo), abs(hi))


def xacai_per_subset_loop(Bl, Bnl, lower, upper, u0, *, samples: int = 20000, distances: bool = False):
    """XACAI (eq 43) subset by subset; degenerate subsets sampled on their null-space circle.

    With ``distances=True`` return the d of every subset (lexicographic order, NaN for
    null spaces above 2-D) instead of the index.
    """
    Bl, Bnl = np.asarray(Bl, float), np.asarray(Bnl, float)
    n, m = Bl.shape
    Blin = Bl + Bnl
    alo, ahi = _abs_range(lower, upper)
    Fc = Bl @ ((lower + upper) / 2) + Bnl @ ((alo + ahi) / 2)
    delta, delta_nl = upper - lower, ahi - alo
    if np.linalg.matrix_rank(Blin) < n:
        return 0.0
    ds = []
    t = np.linspace(0.0, np.pi, samples, endpoint=False)
    circle = np.vstack([np.cos(t), np.sin(t)])
    for S in itertools.combinations(range(m), n - 1):
        C = [i for i in range(m) if i not in S]
        N = null_space(Blin[:, list(S)].T)
        if N.shape[1] == 1:
            Z = N
        elif N.shape[1] == 2:
            Z = N @ circle
        else:
            ds.append(np.nan)
            continue
        d = 0.5 * (np.abs(Z.T @ Bl[:, C]) @ delta[C] + np.abs(Z.T @ Bnl[:, C]) @ delta_nl[C]) - np.abs(
            Z.T @ (Fc - u0)
        )
        ds.append(d.min())
    ds = np.array(ds)
    if distances:
        return ds
    ds = ds[~np.isnan(ds)]
    return float(ds.min()) if ds.min() >= 0 else -float(np.abs(ds).min())


def branches(Bl, Bnl, lower, upper):
    """Branch zonotopes written out from eq 33 directly: (arms (n, m), lo, hi) per pattern."""
    m = Bl.shape[1]
    v = [j for j in range(m) if np.any(Bnl[:, j] != 0) and lower[j] < 0 < upper[j]]
    out = []
    for signs in itertools.product((-1, 1), repeat=len(v)):
        arms, lo, hi = np.empty_like(Bl), lower.astype(float).copy(), upper.astype(float).copy()
        for j in range(m):
            if j in v:
                sg = signs[v.index(j)]
                lo[j], hi[j] = (0.0, upper[j]) if sg > 0 else (lower[j], 0.0)
            else:
                sg = 1 if lower[j] >= 0 else -1
            arms[:, j] = Bl[:, j] + sg * Bnl[:, j]
        out.append((arms, lo, hi))
    return out


def ray_exits(Bl, Bnl, lower, upper, u0, D, step, tmax):
    """First exit from the union along each direction by fine stepping (the slow obvious way).

    Returns, per ray, the first sampled t whose point is in no branch zonotope
    (membership by each branch's own H-representation).
    """
    zs = [Zonotope(arms, lo, hi) for arms, lo, hi in branches(Bl, Bnl, lower, upper)]
    t = np.arange(step, tmax + step, step)
    out = np.full(len(D), np.inf)
    for r, d in enumerate(D):
        pts = u0 + t[:, None] * d
        inside = np.zeros(len(t), bool)
        for z in zs:
            inside |= z.contains(pts, atol=1e-10)
        out_idx = np.flatnonzero(~inside)
        if out_idx.size:
            out[r] = t[out_idx[0]]
    return out


def random_vehicle(rng, n_surf: int, n_rot: int, *, random_limits: bool = False, name: str = "random"):
    """The hybrid with s surfaces (even terms on X and N) and rotors on X, L, M, N, drawn by ``rng``.

    Surfaces move in ±0.4 rad, or in [−U(0.2, 0.6), U(0.2, 0.6)] with ``random_limits``;
    rotors in [0, 1]. u0 is random on X, L, M, N.
    """
    effs = []
    for i in range(n_surf + n_rot):
        d = np.zeros(6)
        d[[0, 3, 4, 5]] = rng.normal(size=4) * 3
        surface = i < n_surf
        if not surface:
            lo, hi = 0.0, 1.0
        elif random_limits:
            lo, hi = -rng.uniform(0.2, 0.6), rng.uniform(0.2, 0.6)
        else:
            lo, hi = -0.4, 0.4
        effs.append(
            fts.Effector(
                f"e{i}", "surface" if surface else "rotor", lo, hi, d, even=("X", "N") if surface else ()
            )
        )
    hybrid = fts.load_vehicle("hybrid_fw_vtol")
    return replace(
        hybrid, name=name, effectors=tuple(effs), u0_full=np.r_[rng.normal(), 0, 0, rng.normal(size=3) * 0.5]
    )
