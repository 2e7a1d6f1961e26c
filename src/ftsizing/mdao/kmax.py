"""XDSM box "K_max": the largest sizing factor of every effector over the cases (eq 53).

    K_max = [max_j k_1,j, ..., max_j k_m,j]                         (eq 53-54)

over the cases the sizing allocation solved (status ``optimal`` or
``unbalanced``); with none, K_max = 1. The case that sets each k_i,max is
reported as a discrete output.

Non-smooth output: K_max is a maximum (its derivative jumps where the driving
case changes). Partials are finite differences, declared explicitly.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import K_CASES, K_MAX, STATUS, ScenarioOptions

__all__ = ["KmaxAggregation", "aggregate"]

DRIVER = "data:sizing:K_max_driver"
_SOLVED = ("optimal", "unbalanced")


def aggregate(K_cases, status, names):
    """K_max (eq 53) and, per effector, the case name that drives it (None when K_max = 1)."""
    K = np.asarray(K_cases, dtype=float)
    ok = np.array([s in _SOLVED for s in status], dtype=bool)
    if not ok.any():
        return np.ones(K.shape[1]), [None] * K.shape[1]
    Kok = np.where(ok[:, None], K, -np.inf)
    j = np.argmax(Kok, axis=0)
    kmax = np.maximum(Kok[j, np.arange(K.shape[1])], 1.0)
    drivers = [names[jj] if k > 1.0 else None for jj, k in zip(j, kmax)]
    return kmax, drivers


class KmaxAggregation(ScenarioOptions, om.ExplicitComponent):
    """``data:sizing:K_max`` (m,) from ``data:sizing:cases:K`` (p, m); driver names (discrete)."""

    def setup(self):
        su = self.su
        m, p = su.layout.m, su.p
        self.add_input(K_CASES, val=np.ones((p, m)))
        self.add_discrete_input(STATUS, val=["not sized"] * p)
        self.add_output(K_MAX, val=np.ones(m), desc="maximum sizing factors (eq 53)")
        self.add_discrete_output(DRIVER, val=[None] * m, desc="case that sets each K_max")

    def setup_partials(self):
        self.declare_partials(K_MAX, K_CASES, method="fd")

    def compute(self, inputs, outputs, discrete_inputs=None, discrete_outputs=None):
        kmax, drivers = aggregate(inputs[K_CASES], discrete_inputs[STATUS], self.su.case_names)
        outputs[K_MAX] = kmax
        discrete_outputs[DRIVER] = drivers
