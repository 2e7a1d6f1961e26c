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

Local names: inputs ``mtow``, ``Bl``, ``Bnl``, ``lower``, ``upper``, ``u0``, ``K``,
``delta0``, ``solved``; outputs ``margin``, ``rank``, ``full``, ``controllable``
(:meth:`FailureRankComp.fastoad_names`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.rank import pbh_rank
from ftsizing.controllability.trim import trim_case
from ftsizing.io.variables import CONTROLLABLE, RANK
from ftsizing.io.variables import RANK_FULL as FULL
from ftsizing.io.variables import RANK_MARGIN as MARGIN
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import FastoadNames, VehicleModelInputs, for_case
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import BY_CASE, DELTA_CASES, K_CASES, MTOW, SOLVED
from ftsizing.model.failures import failure_state_matrix

__all__ = ["FailureRankComp", "FailureTrimAndRank", "case_rank"]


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


class FailureRankComp(VehicleModelInputs, om.ExplicitComponent):
    """Rank check of every failure case on A' after convergence; the final verdicts.

    Options
    -------
    vehicle, condition :
        As :class:`~ftsizing.mdao._base.VehicleModelInputs`.
    cases : tuple of FailureCase
        The concrete failure cases.
    rank_tol : float
        Tolerance of the PBH rank test.
    defaults : dict
        Initial values of the inputs by local name.
    """

    def initialize(self):
        self.declare_vehicle_options()
        self.options.declare("cases", recordable=False, desc="concrete failure cases (FailureCase)")
        self.options.declare("rank_tol", default=1e-9, types=float, desc="tolerance of the PBH rank test")
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {
            "vehicle": su.vehicle,
            "condition": su.conditions[c],
            "cases": su.cases,
            "rank_tol": float(su.rank_tol),
        }

    def fastoad_names(self, key=None):
        names = {
            "K": K_CASES,
            "delta0": DELTA_CASES,
            "solved": SOLVED,
            "margin": MARGIN,
            "rank": RANK,
            "full": FULL,
            "controllable": CONTROLLABLE,
        }
        return {"mtow": MTOW, **self.model_names(key), **{k: point_name(n, key) for k, n in names.items()}}

    def setup(self):
        veh = self.options["vehicle"]
        m, p = veh.m, len(self.options["cases"])
        self.add_input("mtow", val=self.default("mtow", veh.mass), units="kg", desc="maximum takeoff weight")
        self.add_vehicle_inputs()
        self.add_input("K", val=np.ones((p, m)), units=None, desc="sizing factors per case (eq 52)")
        self.add_input("delta0", val=np.zeros((p, m)), units=None, desc="trimmed inputs per case, SI")
        self.add_input(
            "solved", val=np.zeros(p), units=None, desc="1 where the case's sizing met its requirement"
        )
        self.add_output(
            "margin", val=np.zeros(p), tags=[BY_CASE], units=None, desc="PBH margin per case (relative)"
        )
        self.add_output(
            "rank", val=np.zeros(p), tags=[BY_CASE], units=None, desc="smallest PBH rank per case"
        )
        self.add_output(
            "full",
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="1 where the controllability matrix has full rank",
        )
        self.add_output(
            "controllable",
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="1 where the rank is full and the authority requirement met (eq 32, 51)",
        )

    def setup_partials(self):
        self.declare_partials("margin", ["mtow", "Bl", "Bnl", "u0", "K", "delta0"], method="fd")

    def compute(self, inputs, outputs):
        cases = self.options["cases"]
        p = len(cases)
        veh = self.vehicle_from_inputs(inputs, mass=inputs["mtow"])
        margin, rank, full, ok = np.zeros(p), np.zeros(p), [], []
        memo = {}  # (A', B H) -> rank test, for cases that share them
        for j, case in enumerate(cases):
            solved = inputs["solved"][j] > 0.5
            res = case_rank(
                veh,
                case,
                inputs["K"][j] if solved else np.ones(veh.m),
                inputs["delta0"][j] if solved else None,
                tol=self.options["rank_tol"],
                memo=memo,
            )
            margin[j], rank[j] = res.margin, res.rank
            full.append(bool(res.full))
            ok.append(bool(res.full and solved))
        outputs["margin"] = margin
        outputs["rank"] = rank
        outputs["full"] = np.asarray(full, dtype=float)
        outputs["controllable"] = np.asarray(ok, dtype=float)


class FailureTrimAndRank(FastoadNames):
    """:class:`FailureRankComp` under its FAST-OAD names, built from the scenario."""

    box_class = FailureRankComp
