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

A required set that follows the mass is taken at the input ``mtow``
(:class:`~ftsizing.mdao._base.RequiredSetOption`); the partials in it are central
differences.

Local names: inputs ``Bl``, ``Bnl``, ``lower``, ``upper``, ``u0``, ``rho_ref``,
``sizable`` (and ``mtow``); outputs ``K``, ``delta0``, ``residual``, ``solved``, ``status``
(:meth:`SizingAllocationComp.fastoad_names`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.variables import RESIDUAL
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import (
    MTOW_DIFFERENCES,
    FastoadNames,
    RequiredSetOption,
    VehicleModelInputs,
    condition_required_set,
    for_case,
)
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import (
    BY_CASE,
    BY_EFFECTOR,
    DELTA_CASES,
    K_CASES,
    RHO_REF,
    SIZABLE,
    SOLVED,
    STATUS,
    VERDICT_REF,
    status_code,
)
from ftsizing.sizing.problem import size_case
from ftsizing.sizing.sensitivity import polished, sizing_sensitivity

__all__ = ["SizingAllocation", "SizingAllocationComp", "frozen_effectors", "size_cases"]

#: Relative step of the finite-difference fallback (central; the exact solver's
#: trims are accurate to about 1e-10, so smaller steps see its noise).
FD_STEP = 1e-5  # × max(|x|, 1e-2)
_MODEL = ("Bl", "Bnl", "lower", "upper", "u0", "rho_ref")
_SOLUTION = ("K", "delta0", "residual")


def size_cases(
    vehicle, cases, rho_ref: float, sizable, *, alpha: float, sizing_options: dict, share: bool = False
):
    """:func:`~ftsizing.sizing.problem.size_case` on every sizable case; list of results (None: skipped).

    Parameters
    ----------
    vehicle : Vehicle
        The current design at the condition.
    cases : sequence of FailureCase
        The concrete failure cases.
    rho_ref : float
        ρ_ref of eq 51.
    sizable : sequence of bool
        Per case, whether it is sized.
    alpha : float
        Requirement α of eq 51.
    sizing_options : dict
        The scenario's ``sizing:`` section's options (λ, ε, mode, caps, ``extra_frozen``).
    share : bool
        Cases whose sizing problems are identical bit for bit in live coordinates
        (twin surfaces failing alike) are solved once (``size_case``'s ``solved``).

    Returns
    -------
    list
        Per case, its :class:`~ftsizing.sizing.problem.SizingResult` or None. The frozen
        effectors are the failed ones, the partners of failed surfaces and the
        section's ``frozen`` names, as :func:`ftsizing.size` has them.
    """
    opts = dict(sizing_options)
    extra = opts.pop("extra_frozen", ())
    solved = {} if share else None
    out = []
    for case, ok in zip(cases, sizable):
        if not ok:
            out.append(None)
            continue
        frozen = frozen_effectors(vehicle, case, extra)
        out.append(
            size_case(
                for_case(vehicle, case),
                case,
                alpha=alpha,
                rho_ref=rho_ref,
                frozen=frozen,
                solved=solved,
                **opts,
            )
        )
    return out


def frozen_effectors(vehicle, case, extra=()) -> np.ndarray:
    """Failed effectors, partners of failed surfaces and the names ``extra`` (bool per effector).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    case : FailureCase
        The failure case.
    extra : sequence of str
        Further frozen effectors (the ``sizing:`` section's ``frozen``).

    Returns
    -------
    ndarray of bool
        True where the effector is not resized.
    """
    frozen = case.frozen(vehicle)
    for name in extra:
        frozen[vehicle.index(name)] = True
    return frozen


class SizingAllocationComp(RequiredSetOption, VehicleModelInputs, om.ExplicitComponent):
    """Per-case sizing factors ``K`` (p, m) and trims ``delta0`` (p, m), local names.

    Also ``residual`` (p,), the equilibrium error, ``solved`` (p,; 1 where the
    requirement was met) and ``status`` (p,; the index of the status in
    :data:`~ftsizing.mdao.variables.STATUS_CODES`: 0 ``optimal``, 1 ``unbalanced``,
    2 ``infeasible``, 3 ``failed``, 4 ``not sized``; numbers, so that FAST-OAD's XML
    round-trips them).

    Options
    -------
    vehicle, condition :
        As :class:`~ftsizing.mdao._base.VehicleModelInputs`.
    cases : tuple of FailureCase
        The concrete failure cases.
    alpha : float
        Requirement α of eq 51.
    sizing_options : dict
        Keyword arguments of :func:`~ftsizing.sizing.problem.size_case` (and ``extra_frozen``).
    required_set : RequiredSet or None
        The condition's required set, for a set index
        (:class:`~ftsizing.mdao._base.RequiredSetOption`).
    """

    def initialize(self):
        self.declare_vehicle_options()
        self.options.declare("cases", recordable=False, desc="concrete failure cases (FailureCase)")
        self.options.declare("alpha", default=1.0, types=float, desc="requirement alpha of eq 51")
        self.options.declare(
            "sizing_options",
            default={},
            types=dict,
            desc="options of size_case (lam, eps, mode, caps, frozen)",
        )
        self.declare_required_set_option()
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {
            "vehicle": su.vehicle,
            "condition": su.conditions[c],
            "cases": su.cases,
            "alpha": float(su.alpha),
            "sizing_options": dict(su.sizing_options),
            "required_set": condition_required_set(su, c, su.sizing_options.get("index")),
        }

    def fastoad_names(self, key=None):
        names = {
            "rho_ref": RHO_REF,
            "sizable": SIZABLE,
            "K": K_CASES,
            "delta0": DELTA_CASES,
            "residual": RESIDUAL,
            "solved": SOLVED,
            "status": STATUS,
        }
        out = self.model_names(key)
        out.update(self.required_set_names())
        out.update({k: point_name(n, key) for k, n in names.items()})
        return out

    @property
    def p(self) -> int:
        """Number of failure cases."""
        return len(self.options["cases"])

    def setup(self):
        m, p = self.options["vehicle"].m, self.p
        self.add_vehicle_inputs()
        self.add_required_set_inputs()
        self.add_input("rho_ref", val=1.0, units=None, desc="reference XACAI rho_ref (eq 51)")
        self.add_input("sizable", val=np.ones(p), units=None, desc="1 where the case is sized, else 0")
        self.add_output(
            "K",
            val=np.ones((p, m)),
            tags=[BY_CASE, BY_EFFECTOR],
            units=None,
            desc="sizing factors per case (eq 52)",
        )
        self.add_output(
            "delta0",
            val=np.zeros((p, m)),
            tags=[BY_CASE, BY_EFFECTOR],
            units=None,
            desc="trimmed inputs per case, SI",
        )
        self.add_output(
            "residual", val=np.zeros(p), tags=[BY_CASE], units=None, desc="equilibrium residual per case"
        )
        self.add_output(
            "solved", val=np.zeros(p), tags=[BY_CASE], units=None, desc="1 where the requirement was met"
        )
        self.add_output(
            "status",
            val=np.full(p, status_code("not sized")),
            ref=VERDICT_REF,
            tags=[BY_CASE],
            units=None,
            desc="status code per case: 0 optimal, 1 unbalanced, 2 infeasible, 3 failed, 4 not sized",
        )

    def setup_partials(self):
        self.declare_partials(list(_SOLUTION), list(_MODEL))
        # solved is piecewise constant: its derivatives are zero where defined (not declared)
        if self.set_follows_mtow:  # the required set's extents scale with the mass
            self.declare_partials(list(_SOLUTION), "mtow", **MTOW_DIFFERENCES)
        self.fallbacks = {}

    def _case_kwargs(self):
        opts = dict(self.options["sizing_options"])
        opts.pop("extra_frozen", None)
        opts.pop("sign_search", None)
        return opts

    def size(self, vehicle, rho_ref, sizable, *, share=False):
        """:func:`size_cases` with the box's cases and options."""
        o = self.options
        return size_cases(
            vehicle,
            o["cases"],
            rho_ref,
            sizable,
            alpha=o["alpha"],
            sizing_options=o["sizing_options"],
            share=share,
        )

    def frozen(self, vehicle, case):
        """:func:`frozen_effectors` of ``case`` with the box's ``frozen`` names."""
        return frozen_effectors(vehicle, case, self.options["sizing_options"].get("extra_frozen", ()))

    def compute_partials(self, inputs, partials):
        """Analytic partials per sized case, finite differences where not regular (module doc)."""
        with self.requirement_in_force(inputs):
            self._partials(inputs, partials)

    def _partials(self, inputs, partials):
        veh = self.vehicle_from_inputs(inputs)
        rho = float(inputs["rho_ref"][0])
        results = self.size(veh, rho, inputs["sizable"] > 0.5)
        m, alpha = veh.m, self.options["alpha"]
        J = {
            (o, i): np.zeros((self.p, m if o != "residual" else 1, np.size(inputs[i])))
            for o in _SOLUTION
            for i in _MODEL
        }
        self.fallbacks = {}
        opts = self._case_kwargs()
        for j, (case, r) in enumerate(zip(self.options["cases"], results)):
            if r is None or not r.ok:
                continue  # constant outputs (K = 1, δ = the locks)
            sens = sizing_sensitivity(
                for_case(veh, case), case, r, alpha=alpha, rho_ref=rho, frozen=self.frozen(veh, case), **opts
            )
            cols = self._analytic_columns(veh, sens) if sens.regular else None
            for (o, i), a in cols.items() if cols else ():
                J[o, i][j] = a
            missing = [
                i for i in _MODEL if cols is None or not all(np.isfinite(cols[o, i]).all() for o in _SOLUTION)
            ]
            if missing:
                self.fallbacks[str(case)] = sens.reason or "one-sided in " + ", ".join(missing)
                for (o, i), a in self._fd_case(inputs, j, rho, missing).items():
                    J[o, i][j] = a
        for (o, i), a in J.items():
            partials[o, i] = a.reshape(-1, a.shape[-1])

    def _analytic_columns(self, veh, sens):
        """The sensitivity on the box's inputs: B_l/B_nl by the template's pattern, six rows."""
        rows = veh.axis_rows
        even = np.array([e.even_mask for e in self.options["vehicle"].effectors]).T  # (6, m)
        out = {}
        for o, g in (("K", sens.K), ("delta0", sens.delta0), ("residual", sens.residual)):
            lead = (1,) if o == "residual" else (veh.m,)
            for key, mask in (("Bl", ~even), ("Bnl", even)):
                full = np.zeros((*lead, 6, veh.m))
                full[..., rows, :] = np.reshape(g[key], (*lead, len(rows), veh.m))
                out[o, key] = (full * mask).reshape(*lead, -1)
            u = np.zeros((*lead, 6))
            u[..., rows] = np.reshape(g["u0"], (*lead, len(rows)))
            out[o, "u0"] = u
            out[o, "lower"] = np.reshape(g["lower"], (*lead, veh.m))
            out[o, "upper"] = np.reshape(g["upper"], (*lead, veh.m))
            out[o, "rho_ref"] = np.reshape(g["rho_ref"], (*lead, 1))
        return out

    def _fd_case(self, inputs, j, rho, names):
        """Central differences of case j's (K, δ, residual) w.r.t. the inputs ``names``.

        Each point is refined on its active set (:func:`polished`) where that is
        regular (e.g. a one-sided input only), so that the quotient does not see the
        solver's ~1e-10 accuracy; the raw solution elsewhere.
        """
        case = self.options["cases"][j]
        alpha = self.options["alpha"]
        base = {k: np.array(inputs[k], dtype=float) for k in inputs}
        out = {}
        exact = {k: v for k, v in self._case_kwargs().items() if k in ("lam", "eps", "k_caps", "degenerate")}

        def run(values):
            veh = self.vehicle_from_inputs(values)
            rho_ref = float(values["rho_ref"][0])
            r = self.size(veh, rho_ref, [i == j for i in range(self.p)])[j]
            if r is None or not r.ok:
                return np.concatenate([np.ones(veh.m), case.locked_inputs(veh), [0.0]])
            fine = polished(
                for_case(veh, case),
                case,
                r,
                alpha=alpha,
                rho_ref=rho_ref,
                frozen=self.frozen(veh, case),
                **exact,
            )
            K, delta, residual = fine if fine is not None else (r.K, r.delta0, r.residual)
            return np.concatenate([K, delta, [residual]])

        m = self.options["vehicle"].m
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
            out["K", name], out["delta0", name], out["residual", name] = D[:m], D[m : 2 * m], D[2 * m :]
        return out

    def compute(self, inputs, outputs):
        with self.requirement_in_force(inputs):
            self._compute(inputs, outputs)

    def _compute(self, inputs, outputs):
        veh = self.vehicle_from_inputs(inputs)
        results = self.size(veh, float(inputs["rho_ref"][0]), inputs["sizable"] > 0.5, share=True)
        K = np.ones((self.p, veh.m))
        delta = np.zeros((self.p, veh.m))
        residual = np.zeros(self.p)
        status = []
        for j, (case, r) in enumerate(zip(self.options["cases"], results)):
            if r is None or not r.ok:
                delta[j] = case.locked_inputs(veh)
                status.append("not sized" if r is None else r.status)
                continue
            K[j], delta[j], residual[j] = r.K, r.delta0, r.residual
            status.append(r.status)
        outputs["K"] = K
        outputs["delta0"] = delta
        outputs["residual"] = residual
        outputs["solved"] = [1.0 if s in ("optimal", "unbalanced") else 0.0 for s in status]
        outputs["status"] = [status_code(s) for s in status]


class SizingAllocation(FastoadNames):
    """:class:`SizingAllocationComp` under its FAST-OAD names, built from the scenario."""

    box_class = SizingAllocationComp
