"""XDSM box "sizing allocation" (stacked per failure case): K and δ0' of eq 52.

For every case the XACAI box screened as potentially controllable, the sizing
control allocation of eq 52 (:func:`ftsizing.sizing.problem.size_case`, exact) gives
the sizing factors K_j and the trimmed inputs δ0'_j that hold the revised
equilibrium u0' with XACAI ≥ α ρ_ref on the current design. Cases the screening
rejected are not sized (K_j = 1, δ0'_j = the locks, status ``'not sized'``):
no sizing within the caps can make them controllable, and they must not drive
K_max.

Non-smooth outputs: K_j and δ0'_j are solutions of an optimisation with active
sets that change with the design; partials are finite differences, declared.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions, for_case
from ftsizing.mdao.variables import (
    BL,
    BNL,
    DELTA_CASES,
    K_CASES,
    RHO_REF,
    SIZABLE,
    SOLVED,
    STATUS,
    U0,
    VERDICT_REF,
    status_code,
)
from ftsizing.sizing.problem import size_case

__all__ = ["SizingAllocation", "size_cases"]

RESIDUAL = "data:sizing:cases:residual"


def size_cases(su, vehicle, rho_ref: float, sizable):
    """:func:`~ftsizing.sizing.problem.size_case` on every sizable case; list of results (None: skipped).

    Options are the scenario's ``sizing:`` section's (λ, ε, mode, caps); the frozen
    effectors are the failed ones, the partners of failed surfaces and the
    section's ``frozen`` names, as :func:`ftsizing.size` has them.
    """
    opts = dict(su.sizing_options)
    extra = opts.pop("extra_frozen", ())
    out = []
    for case, ok in zip(su.cases, sizable):
        if not ok:
            out.append(None)
            continue
        frozen = case.frozen(vehicle)
        for name in extra:
            frozen[vehicle.index(name)] = True
        out.append(size_case(for_case(vehicle, case), case, alpha=su.alpha, rho_ref=rho_ref,
                             frozen=frozen, **opts))
    return out


class SizingAllocation(ScenarioOptions, om.ExplicitComponent):
    """Per-case sizing factors ``data:sizing:cases:K`` (p, m) and trims ``:delta0`` (p, m).

    Also ``data:sizing:cases:residual`` (p,), the equilibrium error,
    ``data:sizing:cases:solved`` (p,; 1 where the requirement was met) and
    ``data:sizing:cases:status`` (p,; the index of the status in
    :data:`~ftsizing.mdao.variables.STATUS_CODES`: 0 ``optimal``, 1 ``unbalanced``,
    2 ``infeasible``, 3 ``failed``, 4 ``not sized``; numbers, so that FAST-OAD's XML
    round-trips them).
    """

    def setup(self):
        su = self.su
        m, p = su.layout.m, su.p
        self.add_vehicle_inputs()
        self.add_input(self.var(RHO_REF), val=1.0)
        self.add_input(self.var(SIZABLE), val=np.ones(p), desc="1 where the case is sized, else 0")
        self.add_output(self.var(K_CASES), val=np.ones((p, m)), desc="sizing factors per case (eq 52)")
        self.add_output(self.var(DELTA_CASES), val=np.zeros((p, m)), desc="trimmed inputs per case, SI")
        self.add_output(self.var(RESIDUAL), val=np.zeros(p), desc="equilibrium residual per case")
        self.add_output(self.var(SOLVED), val=np.zeros(p), desc="1 where the requirement was met")
        self.add_output(self.var(STATUS), val=np.full(p, status_code("not sized")), ref=VERDICT_REF,
                        desc="status code per case: 0 optimal, 1 unbalanced, 2 infeasible, "
                             "3 failed, 4 not sized")

    def setup_partials(self):
        self.declare_partials([self.var(n) for n in (K_CASES, DELTA_CASES, RESIDUAL)],
                              [self.var(n) for n in (BL, BNL, U0, RHO_REF)], method="fd")
        # SOLVED is piecewise constant: its derivatives are zero where defined (not declared)

    def compute(self, inputs, outputs):
        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        results = size_cases(su, veh, float(inputs[self.var(RHO_REF)][0]),
                             inputs[self.var(SIZABLE)] > 0.5)
        K = np.ones((su.p, su.layout.m))
        delta = np.zeros((su.p, su.layout.m))
        residual = np.zeros(su.p)
        status = []
        for j, (case, r) in enumerate(zip(su.cases, results)):
            if r is None or not r.ok:
                delta[j] = case.locked_inputs(veh)
                status.append("not sized" if r is None else r.status)
                continue
            K[j], delta[j], residual[j] = r.K, r.delta0, r.residual
            status.append(r.status)
        outputs[self.var(K_CASES)] = K
        outputs[self.var(DELTA_CASES)] = delta
        outputs[self.var(RESIDUAL)] = residual
        outputs[self.var(SOLVED)] = [1.0 if s in ("optimal", "unbalanced") else 0.0 for s in status]
        outputs[self.var(STATUS)] = [status_code(s) for s in status]
