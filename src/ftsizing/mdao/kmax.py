"""XDSM box "K_max": the largest sizing factor of every effector over the cases (eq 53).

    K_max = [max_j k_1,j, ..., max_j k_m,j]                         (eq 53-54)

over the cases the sizing allocation solved (``data:sizing:cases:solved``:
status ``optimal`` or ``unbalanced``); with none, K_max = 1. Ties go to the
first case in scenario order, as in :func:`ftsizing.size`. The case that sets each k_i,max is
reported by its index in the scenario's case order (``NO_DRIVER`` = -1 when K_max = 1),
a number so that FAST-OAD's XML round-trips it.

Non-smooth output: K_max is a maximum (its derivative jumps where the driving
case changes). Partials are analytic where it is smooth: ∂k_i,max/∂k_i,j = 1 for
the driving case j (0 elsewhere, and 0 when K_max = 1 holds at its floor).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions
from ftsizing.mdao.variables import K_CASES, K_MAX, NO_DRIVER, SOLVED, VERDICT_REF

__all__ = ["KmaxAggregation", "aggregate"]

DRIVER = "data:sizing:K_max_driver"
#: Sizing factors closer than this tie; the first case in scenario order drives.
TIE = 1e-9


def aggregate(K_cases, solved, names):
    """K_max (eq 53) and, per effector, the case name that drives it (None when K_max = 1)."""
    K = np.asarray(K_cases, dtype=float)
    ok = np.asarray(solved, dtype=float) > 0.5
    if not ok.any():
        return np.ones(K.shape[1]), [None] * K.shape[1]
    Kok = np.where(ok[:, None], K, -np.inf)
    kmax = np.maximum(Kok.max(axis=0), 1.0)
    first = np.argmax(Kok >= kmax - TIE, axis=0)
    drivers = [names[j] if k > 1.0 + TIE else None for j, k in zip(first, kmax)]
    return kmax, drivers


class KmaxAggregation(ScenarioOptions, om.ExplicitComponent):
    """``data:sizing:K_max`` (m,) from ``data:sizing:cases:K`` (p, m); driving case indices."""

    def setup(self):
        su = self.su
        m, p = su.layout.m, su.p
        self.add_input(K_CASES, val=np.ones((p, m)))
        self.add_input(SOLVED, val=np.zeros(p), desc="1 where the case's sizing met its requirement")
        self.add_output(K_MAX, val=np.ones(m), desc="maximum sizing factors (eq 53)")
        self.add_output(DRIVER, val=np.full(m, float(NO_DRIVER)), ref=VERDICT_REF,
                        desc="index of the case that sets each K_max (scenario order; -1: none)")

    def setup_partials(self):
        m = self.su.layout.m
        # K_CASES is (p, m) row-major: entry (j, i) is column j*m + i
        self._rows = np.repeat(np.arange(m), self.su.p)
        self._cols = (np.arange(self.su.p)[None, :] * m + np.arange(m)[:, None]).ravel()
        self.declare_partials(K_MAX, K_CASES, rows=self._rows, cols=self._cols)

    def compute_partials(self, inputs, partials):
        p, m = self.su.p, self.su.layout.m
        K = np.asarray(inputs[K_CASES], dtype=float).reshape(p, m)
        ok = np.asarray(inputs[SOLVED], dtype=float) > 0.5
        J = np.zeros((m, p))
        if ok.any():
            Kok = np.where(ok[:, None], K, -np.inf)
            best = Kok.max(axis=0)
            first = np.argmax(Kok >= best - TIE, axis=0)
            live = best > 1.0
            J[np.flatnonzero(live), first[live]] = 1.0
        partials[K_MAX, K_CASES] = J.ravel()

    def compute(self, inputs, outputs):
        names = self.su.case_names
        kmax, drivers = aggregate(inputs[K_CASES], inputs[SOLVED], names)
        outputs[K_MAX] = kmax
        outputs[DRIVER] = [float(NO_DRIVER) if d is None else float(names.index(d)) for d in drivers]
