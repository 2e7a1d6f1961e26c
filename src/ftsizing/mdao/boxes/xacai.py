"""XDSM box "XACAI per failure": B_l, B_nl, limits, u0 → ρ_ref, XACAI and verdict per case.

For each concrete failure case j of the scenario (failure matrix H, revised
nominal effort u0' of eq 16), on the vehicle's authority axes:

* ``as_sized[j]``: XACAI of the failed vehicle as sized, K = I (eq 43);
* ``max_resized[j]``: the largest XACAI any sizing 1 ≤ K ≤ k_cap reaches, failed
  effectors and the partner of a failed surface not resized
  (:func:`ftsizing.max_xacai`);
* ``potentially_controllable[j]`` (1 or 0): ``max_resized ≥ alpha_min ρ_ref``
  (the scenario's requirement), the sizing paper's screening "with
  non-restrictive effectiveness values" (§VI) that decides which cases the sizing
  allocation sizes — the rule :func:`ftsizing.size` screens with.

ρ_ref is the nominal XACAI of the scenario's reference effectors (the initial
sizing in normal operation without the VTOL rotors, §VII.C), recomputed at
every iteration from the current design, or the scenario's given value. With
several flight conditions there is one box per condition, each with its own
ρ_ref (the reference effectors at that condition) and its own variable names
(:mod:`ftsizing.mdao.points`).

With the loop's index ``'exact'`` (``sizing.index: exact``, :class:`MdaoSetup.index`)
the same outputs hold the exact index of eq 33's nonlinear set instead
(:func:`ftsizing.exact_index`; its maximum over K is at K = k_cap,
:func:`ftsizing.max_exact_index`), ρ_ref included; the variable names stay.

Partials: ρ_ref, α ρ_ref and the as-sized index are analytic, by the binding
facet's gradient (:func:`ftsizing.controllability.xacai_gradient.xacai_gradient`
for XACAI, :func:`~ftsizing.controllability.exact_index.exact_index_gradient`
for the exact index), carried back to the full model by
:mod:`ftsizing.mdao.disciplines.margins`. Where XACAI's binding subset is degenerate (columns
that span fewer than n-1 dimensions: its d is a minimum over a null-space sphere,
with no closed-form gradient here) the partials of that case are central
differences of :func:`ftsizing.xacai` taken inside ``compute_partials``; where
columns become exactly parallel XACAI is discontinuous and no derivative means
anything (the constraint form uses the exact index). The maximum over K (the
optimum of a linear programme) keeps finite-difference partials; the screening flag is piecewise constant.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.controllability.indices import DEFAULT_INDEX, get_index
from ftsizing.controllability.indices import reference_index as reference_of
from ftsizing.mdao._base import ScenarioOptions, for_case
from ftsizing.mdao.variables import BL, BNL, BY_CASE, LOWER, RHO_REF, SIZABLE, U0, UPPER, VERDICT_REF

__all__ = ["XACAIPerFailure", "case_indices", "reference_index"]

AS_SIZED = "data:control:xacai:as_sized"
MAX_RESIZED = "data:control:xacai:max_resized"
REQUIRED = "data:control:xacai:required"


def reference_index(su, vehicle) -> float:
    """ρ_ref: nominal index (``su.index``) of the reference effectors of ``vehicle``, or the value.

    The loop's rule for :func:`ftsizing.controllability.indices.reference_index`: the
    given value first, nothing refused (the set-up checked ρ_ref > 0 on the initial design).
    """
    ref = su.study.reference or {}
    return reference_of(
        vehicle,
        su.reference_columns,
        getattr(su, "index", DEFAULT_INDEX),
        degenerate=su.degenerate,
        value=ref.get("value"),
    )


def case_indices(vehicle, case, *, k_cap, degenerate, index=DEFAULT_INDEX, memo=None):
    """(as-sized index, its max within 1 ≤ K ≤ k_cap) of one concrete case (a registered index).

    ``memo`` (a dict, optional) maps failed systems to answers: distinct failure
    cases can leave the same failed system, bit for bit (a lock at zero and a loss,
    say), and then share one answer instead of solving the same programmes again.
    The key is the arrays' bytes and the options, so only identical problems share.
    """
    vehicle = for_case(vehicle, case)
    fs = case.failed_system(vehicle)
    frozen = case.frozen(vehicle)[fs.live]
    if memo is None:
        return _case_indices(fs, frozen, k_cap=k_cap, degenerate=degenerate, index=index)
    key = (
        fs.Bl.shape,
        *(np.ascontiguousarray(a, dtype=float).tobytes() for a in (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)),
        frozen.tobytes(),
        np.asarray(k_cap, dtype=float).tobytes(),
        degenerate,
        index,
    )
    if key not in memo:
        memo[key] = _case_indices(fs, frozen, k_cap=k_cap, degenerate=degenerate, index=index)
    return memo[key]


def _case_indices(fs, frozen, *, k_cap, degenerate, index):
    """:func:`case_indices` of a failed system: the maximum's certified value (its lower bound
    for an index that is bracketed); 0, 0 when fewer than n − 1 effectors are left."""
    if fs.Bl.shape[1] < fs.Bl.shape[0] - 1:  # no interior at any K: uncontrollable, an answer
        return 0.0, 0.0
    rec = get_index(index, needs=("maximum",))
    model = (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
    now = rec.value(*model, degenerate=degenerate)
    best = rec.maximum(*model, k_cap=k_cap, frozen=frozen, degenerate=degenerate)
    return now, best.certified


class XACAIPerFailure(ScenarioOptions, om.ExplicitComponent):
    """ρ_ref, the XACAI of every failure case and which cases sizing can make controllable.

    Outputs: ``data:control:xacai:reference`` (ρ_ref), ``:required`` (α ρ_ref),
    ``:as_sized`` and ``:max_resized`` (p,), and
    ``data:control:xacai:potentially_controllable`` (p,; 1 where the case is sized, else 0:
    a number, not a discrete list, so that FAST-OAD's XML round-trips it).
    """

    def setup(self):
        su = self.su
        p = su.p
        self.add_vehicle_inputs()
        self.add_output(self.var(RHO_REF), val=1.0, units=None, desc="reference XACAI rho_ref (eq 51)")
        self.add_output(self.var(REQUIRED), val=1.0, units=None, desc="alpha * rho_ref (eq 51)")
        self.add_output(
            self.var(AS_SIZED),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="XACAI per failure case, K = I (eq 43)",
        )
        self.add_output(
            self.var(MAX_RESIZED),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="largest XACAI within 1 <= K <= k_cap",
        )
        self.add_output(
            self.var(SIZABLE),
            val=np.ones(p),
            ref=VERDICT_REF,
            tags=[BY_CASE],
            units=None,
            desc="1 where max XACAI >= alpha_min rho_ref (the case is sized), else 0",
        )

    def setup_partials(self):
        self.declare_partials(
            [self.var(n) for n in (RHO_REF, REQUIRED, AS_SIZED)],
            [self.var(n) for n in (BL, BNL, LOWER, UPPER, U0)],
        )
        self.declare_partials(self.var(MAX_RESIZED), [self.var(n) for n in (BL, BNL, U0)], method="fd")

    def compute_partials(self, inputs, partials):
        from ftsizing.mdao.disciplines.margins import case_index_gradient, reference_index_gradient

        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        index = getattr(su, "index", DEFAULT_INDEX)
        grads = [case_index_gradient(veh, case, index=index) for case in su.cases]
        ref = su.study.reference
        fixed = bool(ref and ref.get("value") is not None)
        rg = None if fixed else reference_index_gradient(veh, su.reference_columns, index=index)
        for name, f in ((BL, "Bl"), (BNL, "Bnl"), (LOWER, "lower"), (UPPER, "upper"), (U0, "u0")):
            wrt = self.var(name)
            partials[self.var(AS_SIZED), wrt] = np.array([getattr(g, f).ravel() for g in grads])
            dref = np.zeros(inputs[wrt].size) if rg is None else getattr(rg, f).ravel()
            partials[self.var(RHO_REF), wrt] = dref
            partials[self.var(REQUIRED), wrt] = su.alpha * dref

    def compute(self, inputs, outputs):
        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        rho = reference_index(su, veh)
        required = su.alpha * rho
        now, best = np.zeros(su.p), np.zeros(su.p)
        memo = {}  # failed system -> answer, for cases that leave the same one (this pass only)
        for j, case in enumerate(su.cases):
            now[j], best[j] = case_indices(
                veh,
                case,
                k_cap=su.k_cap,
                degenerate=su.degenerate,
                index=getattr(su, "index", DEFAULT_INDEX),
                memo=memo,
            )
        screen = su.alpha_min * rho
        tol = 1e-9 * max(1.0, abs(screen))
        outputs[self.var(RHO_REF)] = rho
        outputs[self.var(REQUIRED)] = required
        outputs[self.var(AS_SIZED)] = now
        outputs[self.var(MAX_RESIZED)] = best
        outputs[self.var(SIZABLE)] = [1.0 if (b >= screen - tol and b > 0) else 0.0 for b in best]
