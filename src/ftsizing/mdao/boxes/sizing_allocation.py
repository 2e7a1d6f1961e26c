"""XDSM box "sizing allocation" (stacked per failure case): K and δ0' of eq 52.

For every case the XACAI box screened as potentially controllable, the sizing
control allocation of eq 52 (:func:`ftsizing.sizing.problem.size_case`, exact) gives
the sizing factors K_j and the trimmed inputs δ0'_j that hold the revised
equilibrium u0' with XACAI ≥ α ρ_ref on the current design. Cases the screening
rejected are not sized (K_j = 1, δ0'_j = the locks, status ``'not sized'``):
no sizing within the caps can make them controllable, and they must not drive
K_max.

Partials (docs/optimisation.md): K_j, δ0'_j and the residual are the optimum
of eq 52 on its active set; where that point is regular they are analytic, by the
implicit function theorem on the KKT system of the active set
(:func:`ftsizing.sizing.sensitivity.sizing_sensitivity`: δ bounds, K ≥ 1 and caps,
the regular facets of the authority requirement, surfaces held at the |δ| kink).
Where it is not — weighted mode and index 'xacai' only; a degenerate facet subset
at the requirement (parallel columns: the symmetric ailerons or elevators, where
XACAI itself jumps), a tie of a facet pair, a weakly active constraint that makes
the solution one-sided in some input — that case's (or that input's) partials are
central finite differences of :func:`size_case` (``FD_STEP``), and the box says so
in ``self.fallbacks`` (case name → reason) after each ``compute_partials``.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ftsizing.mdao._base import ScenarioOptions, for_case
from ftsizing.mdao.variables import (
    BL,
    BNL,
    BY_CASE,
    BY_EFFECTOR,
    DELTA_CASES,
    K_CASES,
    LOWER,
    RHO_REF,
    SIZABLE,
    SOLVED,
    STATUS,
    U0,
    UPPER,
    VERDICT_REF,
    status_code,
)
from ftsizing.sizing.problem import size_case
from ftsizing.sizing.sensitivity import polished, sizing_sensitivity

__all__ = ["SizingAllocation", "size_cases"]

RESIDUAL = "data:sizing:cases:residual"
#: Relative step of the finite-difference fallback (central; the exact solver's
#: trims are accurate to about 1e-10, so smaller steps see its noise).
FD_STEP = 1e-5  # × max(|x|, 1e-2)


def size_cases(su, vehicle, rho_ref: float, sizable, *, share: bool = False):
    """:func:`~ftsizing.sizing.problem.size_case` on every sizable case; list of results (None: skipped).

    Options are the scenario's ``sizing:`` section's (λ, ε, mode, caps); the frozen
    effectors are the failed ones, the partners of failed surfaces and the
    section's ``frozen`` names, as :func:`ftsizing.size` has them. ``share=True``:
    cases whose sizing problems are identical bit for bit in live coordinates
    (twin surfaces failing alike) are solved once (``size_case``'s ``solved``).
    """
    opts = dict(su.sizing_options)
    opts.pop("extra_frozen", None)
    solved = {} if share else None
    out = []
    for case, ok in zip(su.cases, sizable):
        if not ok:
            out.append(None)
            continue
        frozen = _frozen(su, vehicle, case)
        out.append(
            size_case(
                for_case(vehicle, case),
                case,
                alpha=su.alpha,
                rho_ref=rho_ref,
                frozen=frozen,
                solved=solved,
                **opts,
            )
        )
    return out


def _frozen(su, vehicle, case):
    """Failed effectors, partners of failed surfaces and the scenario's ``frozen`` names."""
    frozen = case.frozen(vehicle)
    for name in su.sizing_options.get("extra_frozen", ()):
        frozen[vehicle.index(name)] = True
    return frozen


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
        self.add_input(self.var(RHO_REF), val=1.0, units=None, desc="reference XACAI rho_ref (eq 51)")
        self.add_input(
            self.var(SIZABLE), val=np.ones(p), units=None, desc="1 where the case is sized, else 0"
        )
        self.add_output(
            self.var(K_CASES),
            val=np.ones((p, m)),
            tags=[BY_CASE, BY_EFFECTOR],
            units=None,
            desc="sizing factors per case (eq 52)",
        )
        self.add_output(
            self.var(DELTA_CASES),
            val=np.zeros((p, m)),
            tags=[BY_CASE, BY_EFFECTOR],
            units=None,
            desc="trimmed inputs per case, SI",
        )
        self.add_output(
            self.var(RESIDUAL),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="equilibrium residual per case",
        )
        self.add_output(
            self.var(SOLVED),
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="1 where the requirement was met",
        )
        self.add_output(
            self.var(STATUS),
            val=np.full(p, status_code("not sized")),
            ref=VERDICT_REF,
            tags=[BY_CASE],
            units=None,
            desc="status code per case: 0 optimal, 1 unbalanced, 2 infeasible, 3 failed, 4 not sized",
        )

    def setup_partials(self):
        self.declare_partials(
            [self.var(n) for n in (K_CASES, DELTA_CASES, RESIDUAL)],
            [self.var(n) for n in (BL, BNL, LOWER, UPPER, U0, RHO_REF)],
        )
        # SOLVED is piecewise constant: its derivatives are zero where defined (not declared)
        self.fallbacks = {}

    def _case_kwargs(self):
        opts = dict(self.su.sizing_options)
        opts.pop("extra_frozen", None)
        opts.pop("sign_search", None)
        return opts

    def compute_partials(self, inputs, partials):
        """Analytic partials per sized case, finite differences where not regular (module doc)."""
        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        rho = float(inputs[self.var(RHO_REF)][0])
        results = size_cases(su, veh, rho, inputs[self.var(SIZABLE)] > 0.5)
        m = su.layout.m
        names = [self.var(n) for n in (BL, BNL, LOWER, UPPER, U0, RHO_REF)]
        J = {
            (o, i): np.zeros((su.p, m if o != RESIDUAL else 1, np.size(inputs[i])))
            for o in (K_CASES, DELTA_CASES, RESIDUAL)
            for i in names
        }
        self.fallbacks = {}
        opts = self._case_kwargs()
        for j, (case, r) in enumerate(zip(su.cases, results)):
            if r is None or not r.ok:
                continue  # constant outputs (K = 1, δ = the locks)
            frozen = _frozen(su, veh, case)
            sens = sizing_sensitivity(
                for_case(veh, case), case, r, alpha=su.alpha, rho_ref=rho, frozen=frozen, **opts
            )
            cols = self._analytic_columns(veh, sens) if sens.regular else None
            for (o, i), a in cols.items() if cols else ():
                J[o, i][j] = a
            missing = [
                i
                for i in names
                if cols is None
                or not all(np.isfinite(cols[o, i]).all() for o in (K_CASES, DELTA_CASES, RESIDUAL))
            ]
            if missing:
                self.fallbacks[str(case)] = sens.reason or "one-sided in " + ", ".join(missing)
                for (o, i), a in self._fd_case(inputs, j, rho, missing).items():
                    J[o, i][j] = a
        for (o, i), a in J.items():
            partials[self.var(o) if o != RESIDUAL else RESIDUAL, i] = a.reshape(-1, a.shape[-1])

    def _analytic_columns(self, veh, sens):
        """The sensitivity on the box's inputs: B_l/B_nl by the template's pattern, six rows."""
        rows = veh.axis_rows
        even = np.array([e.even_mask for e in self.su.vehicle.effectors]).T  # (6, m)
        out = {}
        for o, g in ((K_CASES, sens.K), (DELTA_CASES, sens.delta0), (RESIDUAL, sens.residual)):
            lead = (1,) if o == RESIDUAL else (self.su.layout.m,)
            for key, name, mask in (("Bl", BL, ~even), ("Bnl", BNL, even)):
                full = np.zeros((*lead, 6, veh.m))
                full[..., rows, :] = np.reshape(g[key], (*lead, len(rows), veh.m))
                out[o, self.var(name)] = (full * mask).reshape(*lead, -1)
            u = np.zeros((*lead, 6))
            u[..., rows] = np.reshape(g["u0"], (*lead, len(rows)))
            out[o, self.var(U0)] = u
            out[o, self.var(LOWER)] = np.reshape(g["lower"], (*lead, veh.m))
            out[o, self.var(UPPER)] = np.reshape(g["upper"], (*lead, veh.m))
            out[o, self.var(RHO_REF)] = np.reshape(g["rho_ref"], (*lead, 1))
        return out

    def _fd_case(self, inputs, j, rho, names):
        """Central differences of case j's (K, δ, residual) w.r.t. the inputs ``names``.

        Each point is refined on its active set (:func:`polished`) where that is
        regular (e.g. a one-sided input only), so that the quotient does not see the
        solver's ~1e-10 accuracy; the raw solution elsewhere.
        """
        su = self.su
        case = su.cases[j]
        base = {k: np.array(inputs[k], dtype=float) for k in inputs}
        out = {}

        exact = {k: v for k, v in self._case_kwargs().items() if k in ("lam", "eps", "k_caps", "degenerate")}

        def rho_ref(values):
            return float(values[self.var(RHO_REF)][0])

        def run(values):
            veh = self.vehicle_from_inputs(values)
            r = size_cases(su, veh, rho_ref(values), [i == j for i in range(su.p)])[j]
            if r is None or not r.ok:
                return np.concatenate([np.ones(veh.m), case.locked_inputs(veh), [0.0]])
            fine = polished(
                for_case(veh, case),
                case,
                r,
                alpha=su.alpha,
                rho_ref=rho_ref(values),
                frozen=_frozen(su, veh, case),
                **exact,
            )
            K, delta, residual = fine if fine is not None else (r.K, r.delta0, r.residual)
            return np.concatenate([K, delta, [residual]])

        for name in names:
            x = base[name]
            cols = []
            for k in range(x.size):
                h = FD_STEP * max(abs(x.flat[k]), 1e-2)
                vals = []
                for sgn in (1.0, -1.0):
                    v = dict(base)
                    v[name] = x.copy()
                    v[name].flat[k] += sgn * h
                    vals.append(run(v))
                cols.append((vals[0] - vals[1]) / (2 * h))
            D = np.array(cols).T  # (2m + 1, size)
            m = su.layout.m
            out[K_CASES, name], out[DELTA_CASES, name], out[RESIDUAL, name] = D[:m], D[m : 2 * m], D[2 * m :]
        return out

    def compute(self, inputs, outputs):
        su = self.su
        veh = self.vehicle_from_inputs(inputs)
        results = size_cases(
            su, veh, float(inputs[self.var(RHO_REF)][0]), inputs[self.var(SIZABLE)] > 0.5, share=True
        )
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
