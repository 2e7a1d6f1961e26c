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

With the set index (``required_set``) and a set that follows the mass (accelerations
on X Y Z, thrust headroom) the box also reads ``mtow`` (the loop's MTOW) and takes the
set at it (:class:`~ftsizing.mdao._base.RequiredSetOption`): ∂λ/∂MTOW is the active
facet's (:mod:`ftsizing.controllability.indices.required_set_partials`), the maximum's
a central difference. The inertia is the model's (the loop computes none).

Local names: inputs ``Bl``, ``Bnl``, ``lower``, ``upper``, ``u0`` (and ``mtow``); outputs
``rho_ref``, ``required``, ``as_sized``, ``max_resized``, ``sizable``
(:meth:`XACAIComp.fastoad_names`). The requirement (cases, α, alpha_min, k_cap,
index, reference) is the box's options (:func:`declare_requirement_options`).
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices import DEFAULT_INDEX, get_index
from ftsizing.controllability.indices import reference_index as reference_of
from ftsizing.io.variables import AS_SIZED, MAX_RESIZED, REQUIRED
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
from ftsizing.mdao.variables import BY_CASE, RHO_REF, SIZABLE, VERDICT_REF

__all__ = [
    "XACAIComp",
    "XACAIPerFailure",
    "case_indices",
    "declare_requirement_options",
    "reference_index",
    "requirement_options",
]


def declare_requirement_options(options) -> None:
    """Declare the options of the loop's requirement on an OpenMDAO options dictionary.

    ``cases`` (the concrete failure cases), ``alpha`` (eq 51), ``alpha_min`` and
    ``k_cap`` (the screening), ``index`` (a registered index name), ``degenerate``,
    ``reference_columns`` (the reference effectors) and ``reference_value`` (a given
    ρ_ref, or None).

    Parameters
    ----------
    options : OptionsDictionary
        The box's ``self.options``.
    """
    options.declare(
        "cases", recordable=False, desc="concrete failure cases (ftsizing.model.failures.FailureCase)"
    )
    options.declare("alpha", default=1.0, types=float, desc="requirement alpha of eq 51 (alpha * rho_ref)")
    options.declare(
        "alpha_min", default=1.0, types=float, desc="screening: sized when max index >= alpha_min rho_ref"
    )
    options.declare(
        "k_cap", default=3.0, desc="largest sizing factor of the screening's maximum (scalar or per effector)"
    )
    options.declare("index", default=DEFAULT_INDEX, types=str, desc="authority index (a registered name)")
    options.declare("degenerate", default="min", types=str, desc="how the index treats degenerate facets")
    options.declare(
        "reference_columns",
        default=None,
        allow_none=True,
        recordable=False,
        desc="reference effectors (bool per effector); None: all",
    )
    options.declare(
        "reference_value",
        default=None,
        allow_none=True,
        desc="given rho_ref; None: from the reference effectors",
    )


def requirement_options(su) -> dict:
    """The options of :func:`declare_requirement_options` from a set-up.

    Parameters
    ----------
    su : MdaoSetup
        The resolved set-up.

    Returns
    -------
    dict
        Keyword arguments of the box.
    """
    ref = su.study.reference or {}
    return {
        "cases": su.cases,
        "alpha": float(su.alpha),
        "alpha_min": float(su.alpha_min),
        "k_cap": su.k_cap,
        "index": su.index,
        "degenerate": su.degenerate,
        "reference_columns": su.reference_columns,
        "reference_value": ref.get("value"),
    }


def reference_index(su, vehicle) -> float:
    """ρ_ref: nominal index (``su.index``) of the reference effectors of ``vehicle``, or the value.

    The loop's rule for :func:`ftsizing.controllability.indices.reference_index`: the
    given value first, nothing refused (the set-up checked ρ_ref > 0 on the initial design).
    """
    ref = su.study.reference or {}
    return reference_of(
        vehicle, su.reference_columns, su.index, degenerate=su.degenerate, value=ref.get("value")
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


class XACAIComp(RequiredSetOption, VehicleModelInputs, om.ExplicitComponent):
    """ρ_ref, the index of every failure case and which cases sizing can make controllable.

    Options: ``vehicle``, ``condition`` (:class:`~ftsizing.mdao._base.VehicleModelInputs`),
    the requirement (:func:`declare_requirement_options`) and, for a set index, the
    condition's ``required_set`` (:class:`~ftsizing.mdao._base.RequiredSetOption`; then
    ρ_ref = 1 and the requirement is λ ≥ α).

    Outputs: ``rho_ref``, ``required`` (α ρ_ref), ``as_sized`` and ``max_resized``
    (p,), and ``sizable`` (p,; 1 where the case is sized, else 0: a number, not a
    discrete list, so that FAST-OAD's XML round-trips it).
    """

    def initialize(self):
        self.declare_vehicle_options()
        declare_requirement_options(self.options)
        self.declare_required_set_option()
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {
            "vehicle": su.vehicle,
            "condition": su.conditions[c],
            "required_set": condition_required_set(su, c),
            **requirement_options(su),
        }

    def fastoad_names(self, key=None):
        names = {
            "rho_ref": RHO_REF,
            "required": REQUIRED,
            "as_sized": AS_SIZED,
            "max_resized": MAX_RESIZED,
            "sizable": SIZABLE,
        }
        out = self.model_names(key)
        out.update(self.required_set_names())
        out.update({k: point_name(n, key) for k, n in names.items()})
        return out

    @property
    def _columns(self):
        cols = self.options["reference_columns"]
        return np.ones(self.options["vehicle"].m, dtype=bool) if cols is None else cols

    def setup(self):
        p = len(self.options["cases"])
        self.add_vehicle_inputs()
        self.add_required_set_inputs()
        self.add_output("rho_ref", val=1.0, units=None, desc="reference XACAI rho_ref (eq 51)")
        self.add_output("required", val=1.0, units=None, desc="alpha * rho_ref (eq 51)")
        self.add_output(
            "as_sized",
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="XACAI per failure case, K = I (eq 43)",
        )
        self.add_output(
            "max_resized",
            val=np.zeros(p),
            tags=[BY_CASE],
            units=None,
            desc="largest XACAI within 1 <= K <= k_cap",
        )
        self.add_output(
            "sizable",
            val=np.ones(p),
            ref=VERDICT_REF,
            tags=[BY_CASE],
            units=None,
            desc="1 where max XACAI >= alpha_min rho_ref (the case is sized), else 0",
        )

    def setup_partials(self):
        model = ["Bl", "Bnl", "lower", "upper", "u0"]
        self.declare_partials(["rho_ref", "required", "as_sized"], model)
        self.declare_partials("max_resized", ["Bl", "Bnl", "u0"], method="fd")
        if self.set_follows_mtow:  # the set's extents scale with the mass
            self.declare_partials("as_sized", "mtow")
            self.declare_partials("max_resized", "mtow", **MTOW_DIFFERENCES)

    @property
    def _reference_fixed(self) -> bool:
        """Whether ρ_ref is a constant: a given value, or a set index's (the set states it)."""
        o = self.options
        set_reference = getattr(get_index(o["index"]), "reference", None)
        return o["reference_value"] is not None or set_reference is not None

    def compute_partials(self, inputs, partials):
        with self.requirement_in_force(inputs):
            self._partials(inputs, partials)
        if self.set_follows_mtow:
            veh = self.vehicle_from_inputs(inputs)
            partials["as_sized", "mtow"] = self.required_set_mass_partials(veh, inputs)

    def _partials(self, inputs, partials):
        from ftsizing.mdao.disciplines.margins import case_index_gradient, reference_index_gradient

        o = self.options
        veh = self.vehicle_from_inputs(inputs)
        grads = [case_index_gradient(veh, case, index=o["index"]) for case in o["cases"]]
        rg = None if self._reference_fixed else reference_index_gradient(veh, self._columns, index=o["index"])
        for wrt, f in (("Bl", "Bl"), ("Bnl", "Bnl"), ("lower", "lower"), ("upper", "upper"), ("u0", "u0")):
            partials["as_sized", wrt] = np.array([getattr(g, f).ravel() for g in grads])
            dref = np.zeros(inputs[wrt].size) if rg is None else getattr(rg, f).ravel()
            partials["rho_ref", wrt] = dref
            partials["required", wrt] = o["alpha"] * dref

    def compute(self, inputs, outputs):
        with self.requirement_in_force(inputs):
            self._compute(inputs, outputs)

    def _compute(self, inputs, outputs):
        o = self.options
        veh = self.vehicle_from_inputs(inputs)
        rho = reference_of(
            veh, self._columns, o["index"], degenerate=o["degenerate"], value=o["reference_value"]
        )
        p = len(o["cases"])
        now, best = np.zeros(p), np.zeros(p)
        memo = {}  # failed system -> answer, for cases that leave the same one (this pass only)
        for j, case in enumerate(o["cases"]):
            now[j], best[j] = case_indices(
                veh, case, k_cap=o["k_cap"], degenerate=o["degenerate"], index=o["index"], memo=memo
            )
        screen = o["alpha_min"] * rho
        tol = 1e-9 * max(1.0, abs(screen))
        outputs["rho_ref"] = rho
        outputs["required"] = o["alpha"] * rho
        outputs["as_sized"] = now
        outputs["max_resized"] = best
        outputs["sizable"] = [1.0 if (b >= screen - tol and b > 0) else 0.0 for b in best]


class XACAIPerFailure(FastoadNames):
    """:class:`XACAIComp` under its FAST-OAD names, built from the scenario."""

    box_class = XACAIComp
