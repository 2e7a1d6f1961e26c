"""Slow, obvious implementations: benchmark baselines and test cross-checks.

``xacai_per_subset_loop`` is the straightforward way the sizing paper's
supplemental script computes the index: one ``scipy.linalg.null_space`` call per
(n-1)-subset in a Python loop. For a degenerate subset (null space of dimension
2) it samples the unit circle of the null space densely instead of solving
exactly, so it also serves as the "sampled" side of the exact-vs-sampled check.
"""

from __future__ import annotations

import itertools

import numpy as np
from scipy.linalg import null_space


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
        d = 0.5 * (np.abs(Z.T @ Bl[:, C]) @ delta[C] + np.abs(Z.T @ Bnl[:, C]) @ delta_nl[C]) \
            - np.abs(Z.T @ (Fc - u0))
        ds.append(d.min())
    ds = np.array(ds)
    if distances:
        return ds
    ds = ds[~np.isnan(ds)]
    return float(ds.min()) if ds.min() >= 0 else -float(np.abs(ds).min())
