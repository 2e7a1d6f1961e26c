r"""The two condition boxes of the FAST-UAV hybrid block: lift-rotor losses in hover, surface locks in cruise.

Each box reads FAST-UAV's values of its condition, estimates the condition's effort
(:func:`~ftsizing.plugin.fastuav.quadplane.hover_efforts`,
:func:`~ftsizing.plugin.fastuav.quadplane.cruise_efforts`), and gives every failure case's
index, its margin m_j = ρ_j − α ρ_ref (sizing paper eq 51) and ratio m_j / ρ_ref, and
whether resizing can make it pass. The indices and their gradients on (B, u0) are the
index registry's, carried to the vehicle's arrays by
:func:`~ftsizing.mdao.disciplines.margins.case_index_gradient` and
:func:`~ftsizing.mdao.disciplines.margins.reference_index_gradient`.

Partials, per box: the index gradient chained with ∂(B, u0)/∂inputs by complex step of
the complex-step-safe estimate (one column per continuous input),

.. math::

    \frac{d\rho}{dx_p} = \sum g_{B_l} \frac{\partial B}{\partial x_p}
        + \sum g_{B_{nl}} \frac{\partial B}{\partial x_p}
        + g_{u_0}\cdot\frac{\partial u_0}{\partial x_p},

and for the hover box's thrust scale k* the implicit-function theorem on the driving
case's margin, m_j*(k*, x) = 0: dk*/dx = −(∂m/∂x)/(∂m/∂k), both at the scaled design.

Under the required-set index (``index='required_set'``, with the options ``required_set``
and ``inertia`` of :mod:`ftsizing.plugin.fastuav.required_sets`) each box measures λ of
its condition's set: the option's one set, or its ``by_condition`` entry ``hover`` or
``cruise``, converted with the condition's mass. Both conditions take FAST-UAV's
``data:weight:mtow``: FAST-UAV's hybrid and fixed wing fly on batteries, so the mass does
not change along the mission, and its cruise scenario
(``models/scenarios/thrust/cruise.py``) sizes the cruise thrust on the same MTOW (its
guess, equal at convergence) that the cruise box's drag u0 already uses. ρ_ref is then 1
(the set states the requirement) and the margins are λ_j − α. The cruise box's partials
are analytic as above, with λ's active-facet gradient
(:func:`~ftsizing.controllability.indices.required_set.required_set_gradient`) and one
term more on the MTOW: the set moves with the mass
(:func:`~ftsizing.plugin.fastuav.required_sets.set_mass_derivative`); differencing it
would take one evaluation of every case per continuous input (about thirty), and where
λ's bracket on the union of branches is open its certified lower bound is not smooth in
the design. The hover box's
are finite differences, as the multirotor block's (:attr:`HoverRotorLosses.set_index_partials`
says why).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from scipy.constants import g as G

from ftsizing.controllability.indices import get_index, index_names, requiring
from ftsizing.io.errors import InputError
from ftsizing.mdao import vehicle_from_arrays
from ftsizing.mdao.disciplines.margins import (
    IndexGradient,
    case_index_gradient,
    reference_index_gradient,
)
from ftsizing.model.failures import FailureCase
from ftsizing.plugin.fastuav.multirotor import rotor_loss_margins, spins_from_pattern
from ftsizing.plugin.fastuav.names import (
    CRUISE_AIR_DENSITY,
    CRUISE_ALTITUDE,
    CRUISE_SPEED,
    DISA,
    FASTUAV_INPUTS,
    LIFT_THRUST,
    MTOW,
    PROP_NUMBER,
    SURFACE_DEFAULTS,
)
from ftsizing.plugin.fastuav.names import FT_HYBRID as FT
from ftsizing.plugin.fastuav.names import HYBRID_ALPHA as ALPHA
from ftsizing.plugin.fastuav.quadplane import (
    HOVER_INPUTS,
    SURFACES,
    case_names,
    check_surface_ratios,
    cruise_efforts,
    hover_efforts,
    hybrid_configuration,
    lift_rotor_names,
)
from ftsizing.plugin.fastuav.required_sets import (
    block_required_set,
    declare_required_set_options,
    required_set_mass_rates,
    required_set_needed,
    set_mass_derivative,
)

__all__ = ["ConditionMargins", "CruiseSurfaceLocks", "HoverRotorLosses", "index_change"]

_RATIO = "margin / ρ_ref"
_ASSUMED = "(ftsizing) control surface, default assumed"


def index_change(g, dB, du0) -> float:
    r"""Change of an index along a change of the efforts, to first order.

    .. math::

        d\rho = \sum g_{B_l}\,dB + \sum g_{B_{nl}}\,dB + g_{u_0}\cdot du_0

    (B the linear and even terms together, as the estimate gives them).

    Parameters
    ----------
    g : IndexGradient
        An index's gradient on the vehicle's arrays
        (:func:`~ftsizing.mdao.disciplines.margins.case_index_gradient`).
    dB : ndarray (6, m)
    du0 : ndarray (6,)

    Returns
    -------
    float
    """
    return float(np.sum(g.Bl * dB) + np.sum(g.Bnl * dB) + g.u0 @ du0)


class ConditionMargins(om.ExplicitComponent):
    """What the two condition boxes share: options, checked inputs, margins and their partials.

    A subclass sets ``tag`` (``'hover'``, ``'cruise'``) and ``kind`` (``'rotor_loss'``,
    ``'surface_lock'``), its continuous inputs (``_continuous``), ``effectors()`` (the
    condition's effector names) and ``efforts(x) -> (B, u0)``, the sizable flags
    (``_extend``), and its own outputs after :meth:`_margin_outputs`.
    """

    tag = kind = ""
    #: How a set index's partials are computed: ``'exact'`` (analytic, as a ball index's,
    #: with the set's move on the MTOW) or ``'fd'`` (finite differences; the hover box's).
    set_index_partials = "exact"

    def initialize(self):
        self.options.declare(
            "spin_pattern",
            default="NPNP",
            types=str,
            desc="one P (+1) / N (−1) per lift rotor, FR RR RL FL (8: each arm's "
            "upper then lower rotor, FAST-UAV's coaxial layout)",
        )
        self.options.declare(
            "alpha",
            default=0.25,
            types=float,
            desc=f"default of {ALPHA}: required fraction of ρ_ref (Table 5's weakest)",
        )
        self.options.declare(
            "k_cap",
            default=3.0,
            types=float,
            desc="largest thrust scale (hover) or sizing factor (cruise) for 'sizable'",
        )
        self.options.declare(
            "lock_deg",
            default=25.0,
            types=float,
            desc="lock deflection and surface limit, deg (25: full deflection)",
        )
        self.options.declare(
            "index",
            default="exact",
            values=index_names("maximum", "gradient"),
            desc="authority index (required_set: with the option required_set)",
        )
        declare_required_set_options(self.options)

    def _set_up_required_set(self) -> None:
        """Whether the index measures a set; a set index's set checked on the condition's axes.

        The set is built once at a unit mass so that a bad set (an axis the condition
        lacks, accelerations without inertia) is one named error at set-up, not at the
        first compute.
        """
        self._set_index = required_set_needed(self.options)
        if self._set_index:
            self._required_set(1.0)

    def _required_set(self, mass):
        """The condition's required set at ``mass`` (kg): the option's, or its by_condition entry."""
        axes = self._template.authority_axes
        return block_required_set(self.options, axes, mass=mass, g=G, condition=self.tag)

    def _set_up_vehicle(self, condition_speed):
        """Configuration, the condition's template vehicle (its :meth:`effectors` at
        ``condition_speed``, m/s), its checked failure cases and, for a set index, its set."""
        opt = self.options
        if not 0.0 < opt["lock_deg"] <= 60.0:
            raise InputError(f"expected 0 < lock_deg <= 60 deg, got {opt['lock_deg']}", field="lock_deg")
        spins = spins_from_pattern(opt["spin_pattern"])
        if spins.size not in (4, 8):
            raise InputError(
                f"FAST-UAV's hybrid has 4 arms: expected 4 letters (or 8, coaxial), got "
                f"{opt['spin_pattern']!r}",
                field="spin_pattern",
            )
        self._config = hybrid_configuration(spins, opt["lock_deg"])
        self._lift = lift_rotor_names(spins.size)
        self._template = self._config.at(condition_speed).subset(self.effectors())
        hover, cruise = case_names(opt["spin_pattern"], opt["lock_deg"])
        names = hover if self.tag == "hover" else cruise
        self._cases = [FailureCase.parse(c).check(self._template) for c in names]
        self._cache = (None, None)
        self._set_up_required_set()

    def _add_inputs(self, names):
        for name in names:
            if name in SURFACE_DEFAULTS:
                value, units, desc = SURFACE_DEFAULTS[name], None, _ASSUMED
            elif name == CRUISE_AIR_DENSITY:
                value, units, desc = 1.225, "kg/m**3", "ISA density at the cruise altitude"
            else:
                value, (units, desc) = np.nan, FASTUAV_INPUTS[name]
            self.add_input(name, val=value, units=units, desc=desc)
        self.add_input(ALPHA, val=self.options["alpha"], units=None, desc="required fraction of ρ_ref")

    def _margin_outputs(self, n, sizable_desc):
        for name, shape, desc in (
            ("reference_index", 1, f"ρ_ref in {self.tag} (N, N·m; 1 for a set index)"),
            (f"{self.kind}:index", n, f"index of every {self.kind.replace('_', ' ')} case"),
            (f"{self.kind}:margin", n, "index − α ρ_ref (≥ 0 tolerated)"),
            (f"{self.kind}:margin_ratio", n, _RATIO),
            (f"{self.kind}:sizable", n, sizable_desc),
        ):
            self.add_output(f"{FT}:{self.tag}:{name}", val=np.zeros(shape), units=None, desc=desc)
        wrt = [*self._continuous, ALPHA]
        for name in ("reference_index", f"{self.kind}:index")[self._set_index :]:  # a set's ρ_ref: 1
            self.declare_partials(f"{FT}:{self.tag}:{name}", self._continuous, method=self._method)
        for name in (f"{self.kind}:margin", f"{self.kind}:margin_ratio"):
            self.declare_partials(f"{FT}:{self.tag}:{name}", wrt, method=self._method)

    @property
    def _method(self) -> str:
        """The partials' method: analytic, but :attr:`set_index_partials` for a set index."""
        return self.set_index_partials if self._set_index else "exact"

    def _values(self, inputs) -> dict:
        x = {k: float(inputs[k][0]) for k in self._continuous}
        bad = [k for k in self._continuous if k in FASTUAV_INPUTS and not np.isfinite(x[k])]
        if bad:
            raise InputError(
                f"FAST-UAV gave no value for {bad[0]} (NaN): is the block in a FAST-UAV "
                "hybrid configuration (fastuav.*.hybrid systems)?",
                field=bad[0],
            )
        return x

    def _evaluate(self, inputs):
        """Efforts, the condition's vehicle and set, the cases' indices (cached per input).

        A ball index's values are those of its gradients (kept for the partials); a set
        index's are the registry's λ, its gradients computed for the partials only.
        """
        x = self._values(inputs)
        alpha = float(inputs[ALPHA][0])
        key = (*x.values(), alpha)
        if self._cache[0] != key:
            B, u0 = self.efforts(x)
            t = self._template
            vehicle = vehicle_from_arrays(t, B, B, t.lower, t.upper, u0)
            res = {"x": x, "alpha": alpha, "B": B, "u0": u0, "vehicle": vehicle}
            res["required"] = self._required_set(x[MTOW]) if self._set_index else None
            with requiring(res["required"]):
                if self._set_index:
                    res["index"] = np.array([self._case_value(vehicle, c) for c in self._cases])
                else:
                    res["cases"] = [self._case_gradient(vehicle, c, res) for c in self._cases]
                    res["index"] = np.array([g.value for g in res["cases"]])
                res["ref"] = self._reference_gradient(vehicle, res)
                self._extend(res)
            self._cache = (key, res)
        return self._cache[1]

    def _case_value(self, vehicle, case) -> float:
        """The registered index of ``case`` (the set in force), as every command evaluates it."""
        fs = case.failed_system(vehicle)
        return float(get_index(self.options["index"]).value(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0))

    def _case_gradient(self, vehicle, case, res) -> IndexGradient:
        """The index of ``case`` and its gradient on ``vehicle``'s arrays, the set of ``res`` in force."""
        with requiring(res["required"]):
            return case_index_gradient(vehicle, case, index=self.options["index"])

    def _reference_gradient(self, vehicle, res) -> IndexGradient:
        """ρ_ref and its gradient: the healthy vehicle's index, or a set index's constant (1)."""
        if not self._set_index:
            return reference_index_gradient(vehicle, np.ones(vehicle.m, bool), index=self.options["index"])
        m, zero = vehicle.m, np.zeros((6, vehicle.m))
        ref = float(get_index(self.options["index"]).reference)
        return IndexGradient(ref, zero, zero.copy(), np.zeros(m), np.zeros(m), np.zeros(6))

    def _gradients(self, res):
        """(the cases' index gradients, ρ_ref's): a set index's computed here, once per input."""
        if "cases" not in res:
            res["cases"] = [self._case_gradient(res["vehicle"], c, res) for c in self._cases]
        return res["cases"], res["ref"]

    def _mass_term(self, vehicle, case, res) -> np.ndarray:
        """∂index/∂x through the required set alone: on the MTOW, for a set index (else 0)."""
        out = np.zeros(len(self._continuous))
        if self._set_index:
            if "rates" not in res:
                res["rates"] = required_set_mass_rates(self._required_set, res["x"][MTOW])
            fs = case.failed_system(vehicle)
            model = (fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
            out[self._continuous.index(MTOW)] = set_mass_derivative(*model, res["required"], res["rates"])
        return out

    def _extend(self, res):
        """The subclass's sizable flags (``res['sizable']``) and anything else it needs."""
        raise NotImplementedError

    def _margins(self, res) -> dict:
        ref = res["ref"].value
        index = res["index"]
        margin = index - res["alpha"] * ref
        ratio = margin / ref if ref > 0 else np.full_like(margin, -1.0)
        return {
            "reference_index": ref,
            f"{self.kind}:index": index,
            f"{self.kind}:margin": margin,
            f"{self.kind}:margin_ratio": ratio,
            f"{self.kind}:sizable": res["sizable"].astype(float),
        }

    def compute(self, inputs, outputs):
        res = self._evaluate(inputs)
        for name, value in {**self._margins(res), **self._more_outputs(res)}.items():
            outputs[f"{FT}:{self.tag}:{name}"] = value

    def _more_outputs(self, res) -> dict:
        return {}

    # ------------------------------------------------------------------ partials
    def _effort_jacobian(self, x):
        """∂(B, u0)/∂x by complex step, one column per continuous input."""
        h = 1e-30
        out = {}
        for name in self._continuous:
            xc = {k: complex(v) for k, v in x.items()}
            xc[name] += 1j * h
            B, u0 = self.efforts(xc)
            out[name] = (np.imag(B) / h, np.imag(u0) / h)
        return out

    def _column(self, D, g, scale=1.0):
        """dρ/dx (one entry per continuous input) of one index gradient ``g``, B scaled by ``scale``."""
        return np.array([index_change(g, scale * D[n][0], D[n][1]) for n in self._continuous])

    def _set(self, partials, of, value, d_alpha=None):
        """Rows ``value`` (p, nx) over the continuous inputs and, if given, ∂/∂α (p,)."""
        value = np.atleast_2d(value)
        for k, n in enumerate(self._continuous):
            partials[f"{FT}:{self.tag}:{of}", n] = value[:, k]
        if d_alpha is not None:
            partials[f"{FT}:{self.tag}:{of}", ALPHA] = d_alpha

    def compute_partials(self, inputs, partials):
        if self._method == "fd":  # declared so in setup: OpenMDAO differences compute
            return
        res = self._evaluate(inputs)
        D = self._effort_jacobian(res["x"])
        grads, ref = self._gradients(res)
        alpha, rho, index, veh = res["alpha"], ref.value, res["index"], res["vehicle"]
        dref = self._column(D, ref)
        dI = np.array(
            [self._column(D, g) + self._mass_term(veh, c, res) for g, c in zip(grads, self._cases)]
        ).reshape(len(grads), len(self._continuous))
        margin = index - alpha * rho
        dm = dI - alpha * dref[None, :]
        if rho > 0:
            dratio = dm / rho - np.outer(margin, dref) / rho**2
            dratio_alpha = -np.ones(len(grads))
        else:
            dratio, dratio_alpha = np.zeros_like(dm), np.zeros(len(grads))
        if not self._set_index:
            self._set(partials, "reference_index", dref[None, :])
        self._set(partials, f"{self.kind}:index", dI)
        self._set(partials, f"{self.kind}:margin", dm, -rho * np.ones(len(grads)))
        self._set(partials, f"{self.kind}:margin_ratio", dratio, dratio_alpha)
        self._more_partials(partials, res, D, dratio, dratio_alpha)

    def _more_partials(self, partials, res, D, dratio, dratio_alpha):
        pass


class HoverRotorLosses(ConditionMargins):
    """Hover (Z L M N, the lift rotors alone, u0 the weight): every lift-rotor loss.

    Index: option ``index`` (default the exact index, equal to ACAI for rotors). A loss is
    sizable when a uniform scale k ≤ ``k_cap`` of the lift thrust makes it pass, ρ_ref
    recomputed at the scaled design (:func:`~ftsizing.plugin.fastuav.multirotor.rotor_loss_margins`,
    whose search is :func:`~ftsizing.sizing.scale_search.smallest_passing_scale`); the
    smallest such scale k* and its driving rotor are outputs.
    """

    tag, kind = "hover", "rotor_loss"
    #: λ of the lift rotors alone is one zonotope's closed form, cheap to difference; its
    #: facet gradient is not used because at FAST-UAV's coaxial layout (two rotors at one
    #: point) the binding facet's generators are dependent and the facet efforts the
    #: required-set index reports need not reproduce the touching point, so the analytic
    #: chain rule through them would be wrong there (the multirotor block differences too).
    set_index_partials = "fd"

    def setup(self):
        self._set_up_vehicle(0.0)
        self._continuous = list(HOVER_INPUTS)
        self._add_inputs(self._continuous)
        self.add_input(PROP_NUMBER, val=np.nan, units=None, desc="number of lift propellers")
        self._margin_outputs(len(self._cases), "1 if a thrust scale ≤ k_cap makes it pass")
        for name, units, desc in (
            (
                "thrust_scale:required",
                None,
                "lift thrust scale making every sizable rotor loss pass (0 if none)",
            ),
            ("driving_rotor", None, "lift rotor (1-based) setting the scale (0: none)"),
        ):
            self.add_output(f"{FT}:hover:{name}", val=0.0, units=units, desc=desc)
        self.declare_partials(
            f"{FT}:hover:thrust_scale:required", [*self._continuous, ALPHA], method=self._method
        )

    def effectors(self):
        """The lift rotors (FR RR RL FL, each arm's in turn)."""
        return self._lift

    def efforts(self, x):
        """(B, u0) in hover: :func:`~ftsizing.plugin.fastuav.quadplane.hover_efforts`."""
        return hover_efforts(self._config, x, self._lift)

    def _values(self, inputs):
        x = super()._values(inputs)
        n = float(inputs[PROP_NUMBER][0])
        if round(n) != len(self._lift):
            raise InputError(
                f"{n:g} lift propellers, but the option spin_pattern "
                f"{self.options['spin_pattern']!r} names {len(self._lift)}: give one letter "
                "per rotor",
                field=PROP_NUMBER,
            )
        return x

    def _extend(self, res):
        thrust, v, rows = res["x"][LIFT_THRUST], res["vehicle"], [2, 3, 4, 5]
        res["search"] = rotor_loss_margins(
            v.Bl_full[rows] / thrust,
            np.full(v.m, thrust),
            v.u0_full[rows],
            alpha=res["alpha"],
            k_cap=self.options["k_cap"],
            index=self.options["index"],
        )
        res["sizable"] = res["search"]["sizable"]

    def _more_outputs(self, res):
        s = res["search"]
        return {
            "thrust_scale:required": s["k_required"] if s["sizable"].any() else 0.0,
            "driving_rotor": s["driver"] + 1,
        }

    def _more_partials(self, partials, res, D, dratio, dratio_alpha):
        """dk*/d(x, α) by the implicit-function theorem at the scaled design B_k = k B."""
        s, alpha = res["search"], res["alpha"]
        dk, dk_alpha = np.zeros(len(self._continuous)), 0.0
        if s["sizable"].any():
            k = s["k_required"]
            t, B = self._template, k * res["B"]
            scaled = vehicle_from_arrays(t, B, B, t.lower, t.upper, res["u0"])
            driver = self._cases[s["driver"]]
            ref = self._reference_gradient(scaled, res)
            case = self._case_gradient(scaled, driver, res)
            no_u0 = np.zeros_like(ref.u0)
            # dm/dk = ∇m · B, dm/dx = ∇m · (k dB/dx, du0/dx) (+ the set's move with the MTOW)
            dF_dk = index_change(case, res["B"], no_u0) - alpha * index_change(ref, res["B"], no_u0)
            if dF_dk > 0:
                dm = self._column(D, case, k) - alpha * self._column(D, ref, k)
                dm = dm + self._mass_term(scaled, driver, res)
                dk, dk_alpha = -dm / dF_dk, ref.value / dF_dk
        self._set(partials, "thrust_scale:required", dk[None, :], dk_alpha)


class CruiseSurfaceLocks(ConditionMargins):
    """Cruise (X L M N, the surfaces and the pusher, u0 the drag): every surface lock at ± lock_deg.

    Index: option ``index`` (the group passes ``cruise_index``, default XACAI, eq 43). A
    lock is sizable when the largest index over 1 ≤ K ≤ ``k_cap`` of the surviving
    effectors, the locked surface and its partner frozen, reaches α ρ_ref (the sizing
    paper's screening, §VI: the registered index's ``maximum``). The smallest ratio over
    the sizable locks is ``cruise:margin_ratio:sizable_min``.
    """

    tag, kind = "cruise", "surface_lock"

    def initialize(self):
        super().initialize()
        self.options.undeclare("index")
        self.options.declare(
            "index",
            default="xacai",
            values=index_names("maximum", "gradient"),
            desc="cruise index (exact: 25-40 s a call, docs/fastuav.md)",
        )

    def setup(self):
        self._set_up_vehicle(16.0)
        lift_only = set(HOVER_INPUTS[:-2])
        self._continuous = [
            *(n for n in FASTUAV_INPUTS if n not in lift_only and n not in (CRUISE_ALTITUDE, DISA)),
            *SURFACE_DEFAULTS,
            CRUISE_AIR_DENSITY,
        ]
        self._add_inputs(self._continuous)
        self._margin_outputs(
            len(self._cases),
            "1 if resizing (K ≤ k_cap) makes it pass; cases ail_r ail_l elev_r elev_l rudder, "
            "each +lock then −lock",
        )
        self.add_output(
            f"{FT}:cruise:margin_ratio:sizable_min",
            val=0.0,
            units=None,
            desc="smallest margin / ρ_ref over the sizable surface locks (0 if none): constrain ≥ 0",
        )
        self.declare_partials(f"{FT}:cruise:margin_ratio:sizable_min", [*self._continuous, ALPHA])

    def effectors(self):
        """The five surfaces and the pusher."""
        return (*(s for s, _, _ in SURFACES), "pusher")

    def efforts(self, x):
        """(B, u0) in cruise: :func:`~ftsizing.plugin.fastuav.quadplane.cruise_efforts`."""
        return cruise_efforts(self._config, x, x[CRUISE_AIR_DENSITY])

    def _values(self, inputs):
        x = super()._values(inputs)
        check_surface_ratios(x)
        if x[CRUISE_SPEED] <= 0.0:
            raise InputError(f"expected a cruise speed > 0 m/s, got {x[CRUISE_SPEED]}", field=CRUISE_SPEED)
        return x

    def _extend(self, res):
        required = res["alpha"] * res["ref"].value
        res["sizable"] = np.array([self._sizable(res["vehicle"], c, required) for c in self._cases])

    def _sizable(self, vehicle, case, required) -> bool:
        fs = case.failed_system(vehicle)
        frozen = case.frozen(vehicle)[fs.live]
        record = get_index(self.options["index"])
        k = self.options["k_cap"]
        best = record.maximum(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, k_cap=k, frozen=frozen).value
        return bool(best > 0.0 and best >= required - 1e-9 * max(1.0, abs(required)))

    def _more_outputs(self, res):
        ratio, sizable = self._margins(res)["surface_lock:margin_ratio"], res["sizable"]
        return {"margin_ratio:sizable_min": ratio[sizable].min() if sizable.any() else 0.0}

    def _more_partials(self, partials, res, D, dratio, dratio_alpha):
        ratio, siz = self._margins(res)["surface_lock:margin_ratio"], res["sizable"]
        j = int(np.argmin(np.where(siz, ratio, np.inf))) if siz.any() else None
        self._set(
            partials,
            "margin_ratio:sizable_min",
            dratio[j][None, :] if j is not None else np.zeros((1, len(self._continuous))),
            dratio_alpha[j] if j is not None else 0.0,
        )
