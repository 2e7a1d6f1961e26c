"""XDSM box "failure trim and rank check", run once the sizing has converged.

For every failure case j, with the converged design, its sizing factors K_j and
the trimmed inputs δ0'_j of the sizing allocation (§VI: "once the sizing has
converged, the state-space model of the UAV is revised for each failure case"):

* A'_j = A + (2/u_b0) [B B̃f δ0'_j, 0] (eq 17-18) with B̃f = Bf K_j (eq 49) and
  B = [J⁻¹; 0] (eq 82) at the converged MTOW (inertia as the vehicle's);
* the PBH test of (A'_j, B B̃f H) (:func:`ftsizing.pbh_rank`) decides the rank;
* the case is **controllable** when the rank is full and its sizing allocation
  met the authority requirement (eq 32 with eq 51).

Cases the screening did not size are checked as sized (K = 1) at their exact
trim (:func:`ftsizing.trim_case`). Outputs: ``data:control:rank:margin`` (p,)
and ``:value`` (p,), ``data:control:rank:full`` and
``data:control:controllable`` (p,; 1 or 0: numbers, so that FAST-OAD's XML
round-trips them). Non-smooth (a minimum over
eigenvalues, integer ranks): finite-difference partials, declared. One box per
flight condition (:mod:`ftsizing.mdao.points`), on the vehicle at that condition
(:func:`~ftsizing.mdao._base.point_vehicle`: in hover, the hover kinematics).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.controllability.rank import pbh_rank
from ftsizing.controllability.trim import trim_case
from ftsizing.mdao._base import ScenarioOptions, for_case
from ftsizing.mdao.variables import BL, BNL, BY_CASE, DELTA_CASES, K_CASES, MTOW, SOLVED, U0
from ftsizing.model.failures import failure_state_matrix

__all__ = ["FailureTrimAndRank", "case_rank"]

MARGIN = "data:control:rank:margin"
RANK = "data:control:rank:value"
FULL = "data:control:rank:full"
CONTROLLABLE = "data:control:controllable"


def case_rank(vehicle, case, K, delta0, *, tol, memo=None):
    """PBH rank test of one case on the resized vehicle at its trim (eq 17-18).

    ``memo`` (a dict, optional): cases whose (A', B H) are identical bit for bit
    (twin surfaces failing alike) share one test.
    """
    vehicle = for_case(vehicle, case)
    if delta0 is None:
        delta0 = trim_case(vehicle, case).delta
    sized = vehicle.scaled(K)
    A_prime = failure_state_matrix(sized, case, delta0)
    B_prime = sized.B @ case.failed_system(sized).Bf_full
    if memo is None:
        return pbh_rank(A_prime, B_prime, tol=tol)
    key = (A_prime.shape, B_prime.shape, tol, A_prime.tobytes(), B_prime.tobytes())
    if key not in memo:
        memo[key] = pbh_rank(A_prime, B_prime, tol=tol)
    return memo[key]


class FailureTrimAndRank(ScenarioOptions, om.ExplicitComponent):
    """Rank check of every failure case on A' after convergence; the final verdicts."""

    def setup(self):
        su = self.su
        m, p = su.layout.m, su.p
        self.add_input(MTOW, val=su.design[MTOW], units="kg", desc="maximum takeoff weight")
        self.add_vehicle_inputs()
        self.add_input(
            self.var(K_CASES), val=np.ones((p, m)), units=None, desc="sizing factors per case (eq 52)"
        )
        self.add_input(
            self.var(DELTA_CASES), val=np.zeros((p, m)), units=None, desc="trimmed inputs per case, SI"
        )
        self.add_input(
            self.var(SOLVED),
            val=np.zeros(p),
            units=None,
            desc="1 where the case's sizing met its requirement",
        )
        self.add_output(
            self.var(MARGIN),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="PBH margin per case (relative)",
        )
        self.add_output(
            self.var(RANK), val=np.zeros(p), tags=[BY_CASE], units=None, desc="smallest PBH rank per case"
        )
        self.add_output(
            self.var(FULL),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="1 where the controllability matrix has full rank",
        )
        self.add_output(
            self.var(CONTROLLABLE),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="1 where the rank is full and the authority requirement met (eq 32, 51)",
        )

    def setup_partials(self):
        self.declare_partials(
            self.var(MARGIN), [MTOW, *(self.var(n) for n in (BL, BNL, U0, K_CASES, DELTA_CASES))], method="fd"
        )

    def compute(self, inputs, outputs):
        su = self.su
        veh = self.vehicle_from_inputs(inputs, mass=inputs[MTOW])
        margin, rank, full, ok = np.zeros(su.p), np.zeros(su.p), [], []
        memo = {}  # (A', B H) -> rank test, for cases that share them
        for j, case in enumerate(su.cases):
            solved = inputs[self.var(SOLVED)][j] > 0.5
            res = case_rank(
                veh,
                case,
                inputs[self.var(K_CASES)][j] if solved else np.ones(su.layout.m),
                inputs[self.var(DELTA_CASES)][j] if solved else None,
                tol=su.rank_tol,
                memo=memo,
            )
            margin[j], rank[j] = res.margin, res.rank
            full.append(bool(res.full))
            ok.append(bool(res.full and solved))
        outputs[self.var(MARGIN)] = margin
        outputs[self.var(RANK)] = rank
        outputs[self.var(FULL)] = np.asarray(full, dtype=float)
        outputs[self.var(CONTROLLABLE)] = np.asarray(ok, dtype=float)
