r"""FAST-UAV adapter, hybrid VTOL: lift-rotor losses in hover, surface locks in cruise.

Added to FAST-UAV's hybrid configuration (``configurations/hybrid_mdo.yaml``) as one
block (``ftsizing.fastuav.hybrid_fault_tolerance``), with no ``connections:`` and no
renaming. Its inputs are FAST-UAV's own variables and units (``fastuav==0.2.0b0``:
``models/geometry/geometry_hybrid.py`` and ``geometry_fixedwing.py``,
``models/stability``, ``models/scenarios``, ``models/aerodynamics``):

========================================================== ====== =========================
FAST-UAV input                                              units  use
========================================================== ====== =========================
``data:geometry:wing:surface`` / ``:span`` / ``:MAC:length`` m², m  ailerons (strip theory)
``data:geometry:wing:root:chord`` / ``:tip:chord``          m      wing taper λ = tip/root
``data:geometry:wing:MAC:LE:x``                             m      wing AC (MAC/4) → tail arms about the CoG
``data:geometry:tail:{horizontal,vertical}:surface|span``   m², m  elevator, rudder
``data:geometry:tail:{horizontal,vertical}:arm|lambda``     m, –   (arm: wing AC to tail AC)
``data:geometry:multirotor:propeller:y|x:front|x:rear``     m      lift rotors (x from the nose)
``data:stability:CoG:x``                                    m      body x = CoG − x
``data:propulsion:multirotor:propeller:number``             –      = letters of ``spin_pattern``
``data:propulsion:multirotor:propeller:thrust:takeoff``     N      lift rotor max thrust (eq 34)
``data:propulsion:multirotor:propeller:torque:takeoff``     N·m    reactive torque ratio Q/T (eq 36)
``data:propulsion:fixedwing:propeller:thrust:climb``        N      pusher max thrust (its sizing point)
``data:propulsion:fixedwing:propeller:torque:climb``        N·m    pusher Q/T
``data:aerodynamics:CD0`` / ``:CDi:e``                      –      cruise drag, u0 on X
``data:weight:mtow``                                        kg     weight (hover u0), lift in cruise
``mission:sizing:main_route:cruise:speed:fixedwing``        m/s    cruise speed
``mission:sizing:main_route:cruise:altitude``, ``mission:sizing:dISA`` m, K  ISA density in cruise
========================================================== ====== =========================

What FAST-UAV does not have, ftsizing supplies as ``data:`` inputs with documented
defaults (the values of ``models/fastuav_hybrid.yaml``, marked assumed there):
control surfaces (:data:`SURFACE_DEFAULTS`: aileron chord 25 % over 50-95 % of the
semi-span, a split elevator of 30 % chord and a rudder of 35 % chord over the whole
tails), the tail dynamic-pressure ratio η = 0.9, spins (option ``spin_pattern``), the
requirement α = 0.25 (the sizing paper's weakest, Table 5); the surfaces' servo and
hinge mass go into FAST-UAV's MTOW through :class:`~ftsizing.plugin.fastuav_hybrid_model.ControlSurfacesMass`.

Failure cases (:func:`case_names`), chosen as FAST-UAV flies its hybrid:

* **hover** (axes Z L M N, u0 the weight; the lift rotors alone, as FAST-UAV's hover
  and takeoff scenarios size them, the pusher idle): the loss of every lift rotor;
* **cruise** (axes X L M N, u0 the drag; surfaces and pusher): the lock of every
  control surface at ± ``lock_deg`` (default: full deflection). FAST-UAV does not use
  its lift rotors in cruise (``thrust:cruise`` is 0), so they are not effectors there
  and their losses are not cruise cases; a pusher loss in cruise leaves no X authority
  (a forced transition, out of scope).

Indices: hover, the exact index (:func:`ftsizing.exact_index`, equal to ACAI for rotors;
continuous, for optimisers); cruise, XACAI (eq 43, the sizing paper's), because the exact
index of the nominal cruise set (five surfaces with drag, 32 branch zonotopes) takes
tens of seconds a call (docs/performance.md); option ``cruise_index='exact'`` gives it.
ρ_ref at each condition is the healthy vehicle's index there (cruise: the fixed-wing
effector set, §VII.C).

A case is **sizable** when resizing can make it pass: in hover, when a uniform scale
k ≤ ``k_cap`` of the lift rotors' thrust (FAST-UAV's one T/W) does, ρ_ref recomputed at
the scaled design (:func:`ftsizing.plugin.fastuav.rotor_loss_margins`); in cruise, when
the largest index over 1 ≤ K ≤ ``k_cap`` of the surviving surfaces and pusher, the locked
surface and its partner frozen, reaches α ρ_ref (the sizing paper's screening, §VI).

Constraints for an optimiser: ``margin_ratio:sizable_min`` (the worst margin / ρ_ref over
every sizable case, ≥ 0), or, as the shipped configuration does, its two halves:
``hover:thrust_weight_ratio:margin`` (lift T/W − the T/W the sizable rotor losses need) and
``cruise:margin_ratio:sizable_min``. The T/W form stays informative where the healthy
vehicle cannot hover yet (ρ_ref ≤ 0 makes every hover margin ratio −1, flat).

Partials. Cruise: analytic, the XACAI gradient of its binding facet pair
(:mod:`ftsizing.mdao.disciplines.margins`) on B_l, B_nl and u0, chained with ∂(B, u0)/∂inputs by
complex step of the complex-step-safe estimate
(:meth:`ftsizing.model.configuration.Configuration.effectiveness`,
:func:`~ftsizing.model.estimation.cruise_drag`, :func:`~ftsizing.model.physics.isa_air_density`);
at a degenerate binding subset :mod:`ftsizing.mdao.disciplines.margins` falls back to central
differences of XACAI. Hover: analytic too, the exact index's active-facet gradient
(:func:`~ftsizing.controllability.exact_index.exact_index_gradient`, whose facet preimage
stays in the box where the facet's generators are dependent, as at FAST-UAV's coaxial
layout with two rotors at one point) chained the same way. The required thrust scale
comes from the implicit function theorem on the driving case's margin, m_j*(k*, x) = 0:
dk*/dx = −(∂m/∂x)/(∂m/∂k), both at the scaled design. Counts, masks and the
driving rotor are piecewise constant (no partials).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from scipy.constants import g as G

from ftsizing.controllability.indices import get_index, index_names
from ftsizing.io.errors import InputError
from ftsizing.mdao._base import vehicle_from_arrays
from ftsizing.mdao.disciplines.margins import case_index_gradient, reference_index_gradient
from ftsizing.model import estimation as est
from ftsizing.model.failures import FailureCase
from ftsizing.model.physics.atmosphere import isa_air_density
from ftsizing.plugin.fastuav import rotor_loss_margins, spins_from_pattern
from ftsizing.plugin.fastuav_hybrid_model import (
    _HOVER_INPUTS,
    _MR,
    _TOL,
    _W,
    ALPHA,
    COG_X,
    CRUISE_ALTITUDE,
    CRUISE_SPEED,
    DISA,
    FASTUAV_INPUTS,
    FT,
    MTOW,
    PROP_NUMBER,
    SURFACE_DEFAULTS,
    SURFACES,
    SYSTEMS,
    TAKEOFF_ALTITUDE,
    ControlSurfacesMass,
    _config_values,
    _rotor_xy,
    case_names,
    hybrid_configuration,
    lift_rotor_names,
    with_hybrid_systems,
)

__all__ = [
    "FT",
    "SURFACES",
    "SURFACE_DEFAULTS",
    "SYSTEMS",
    "ControlSurfacesMass",
    "HybridFaultTolerance",
    "case_names",
    "hybrid_configuration",
    "with_hybrid_systems",
]


class HybridFaultTolerance(om.ExplicitComponent):
    """FAST-UAV hybrid VTOL + ftsizing: rotor losses in hover, surface locks in cruise (module doc)."""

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
        indices = index_names("maximum", "gradient")
        self.options.declare("index", default="exact", values=indices, desc="hover index")
        self.options.declare(
            "cruise_index",
            default="xacai",
            values=indices,
            desc="cruise index (exact: 25-40 s a call, see the module doc)",
        )

    # ------------------------------------------------------------------ set-up
    def setup(self):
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
        self._config = cfg = hybrid_configuration(spins, opt["lock_deg"])
        self._lift = lift_rotor_names(spins.size)
        self._fw = tuple(s for s, _, _ in SURFACES) + ("pusher",)
        names = cfg.effector_names
        self._lift_cols = [names.index(n) for n in self._lift]
        self._fw_cols = [names.index(n) for n in self._fw]
        self._hover_t = cfg.at(0.0).subset(self._lift)
        self._cruise_t = cfg.at(16.0).subset(self._fw)
        hover, cruise = case_names(opt["spin_pattern"], opt["lock_deg"])
        self._hover_cases = [FailureCase.parse(c).check(self._hover_t) for c in hover]
        self._cruise_cases = [FailureCase.parse(c).check(self._cruise_t) for c in cruise]
        self._continuous = [*FASTUAV_INPUTS, *SURFACE_DEFAULTS]
        for name, (units, desc) in FASTUAV_INPUTS.items():
            self.add_input(name, val=np.nan, units=units, desc=desc)
        self.add_input(TAKEOFF_ALTITUDE, val=0.0, units="m", desc="takeoff altitude (hover density)")
        self.add_input(PROP_NUMBER, val=np.nan, units=None, desc="number of lift propellers")
        for name, value in SURFACE_DEFAULTS.items():
            self.add_input(name, val=value, units=None, desc="(ftsizing) control surface, default assumed")
        self.add_input(ALPHA, val=opt["alpha"], units=None, desc="required fraction of ρ_ref")
        self._outputs_setup(len(hover), len(cruise))

    def _outputs_setup(self, nh, nc):
        ratio = "margin / ρ_ref"
        for name, units, shape, desc in (
            ("hover:air_density", "kg/m**3", 1, "ISA density at the takeoff altitude"),
            ("cruise:air_density", "kg/m**3", 1, "ISA density at the cruise altitude"),
            ("hover:reference_index", None, 1, "ρ_ref in hover (N, N·m)"),
            ("cruise:reference_index", None, 1, "ρ_ref in cruise (N, N·m)"),
            ("hover:rotor_loss:index", None, nh, "index with lift rotor j lost"),
            ("hover:rotor_loss:margin", None, nh, "index − α ρ_ref (≥ 0 tolerated)"),
            ("hover:rotor_loss:margin_ratio", None, nh, ratio),
            ("hover:rotor_loss:sizable", None, nh, "1 if a thrust scale ≤ k_cap makes it pass"),
            (
                "cruise:surface_lock:index",
                None,
                nc,
                "index with the surface locked (ail_r ail_l elev_r elev_l rudder, each +lock then −lock)",
            ),
            ("cruise:surface_lock:margin", None, nc, "index − α ρ_ref (≥ 0 tolerated)"),
            ("cruise:surface_lock:margin_ratio", None, nc, ratio),
            ("cruise:surface_lock:sizable", None, nc, "1 if resizing (K ≤ k_cap) makes it pass"),
            ("tolerated_count", None, 1, "cases tolerated as designed"),
            ("sizable_count", None, 1, "cases some resizing within k_cap tolerates"),
            ("case_count", None, 1, "cases assessed"),
            (
                "cruise:margin_ratio:sizable_min",
                None,
                1,
                "smallest margin / ρ_ref over the sizable surface locks (0 if none): constrain ≥ 0",
            ),
            (
                "hover:thrust_weight_ratio:margin",
                None,
                1,
                "lift T/W − the T/W the sizable rotor losses need (0 if none): constrain ≥ 0",
            ),
            (
                "margin_ratio:sizable_min",
                None,
                1,
                "smallest margin / ρ_ref over the sizable cases (0 if none): constrain ≥ 0",
            ),
            (
                "hover:thrust_scale:required",
                None,
                1,
                "lift thrust scale making every sizable rotor loss pass (0 if none)",
            ),
            ("hover:propeller:thrust:required", "N", 1, "lift rotor max thrust that scale gives"),
            ("hover:thrust_weight_ratio:required", None, 1, "lift T/W that scale gives"),
            ("hover:thrust_weight_ratio", None, 1, "lift T/W of the design, N T_to / (MTOW g)"),
            ("hover:driving_rotor", None, 1, "lift rotor (1-based) setting the scale (0: none)"),
        ):
            self.add_output(f"{FT}:{name}", val=np.zeros(shape), units=units, desc=desc)
        self._cache = (None, None)

    def setup_partials(self):
        self._declared = {}
        hover = [*_HOVER_INPUTS, ALPHA]
        cruise = [n for n in self._continuous if n not in _HOVER_INPUTS[:-2]] + [COG_X, ALPHA]
        for names, wrt in (
            (
                (
                    "hover:reference_index",
                    "hover:rotor_loss:index",
                    "hover:rotor_loss:margin",
                    "hover:rotor_loss:margin_ratio",
                    "hover:thrust_scale:required",
                    "hover:propeller:thrust:required",
                    "hover:thrust_weight_ratio:required",
                ),
                hover,
            ),
            (
                (
                    "cruise:reference_index",
                    "cruise:surface_lock:index",
                    "cruise:surface_lock:margin",
                    "cruise:surface_lock:margin_ratio",
                ),
                cruise,
            ),
            (("margin_ratio:sizable_min",), [*self._continuous, ALPHA]),
            (("cruise:margin_ratio:sizable_min",), cruise),
            (("hover:thrust_weight_ratio:margin",), hover),
            (("hover:thrust_weight_ratio",), [f"{_MR}:thrust:takeoff", MTOW]),
        ):
            for name in names:
                self._declared[name] = set(wrt)
                self.declare_partials(f"{FT}:{name}", sorted(set(wrt)))
        self.declare_partials(f"{FT}:cruise:air_density", [CRUISE_ALTITUDE, DISA])
        self.declare_partials(f"{FT}:hover:air_density", [TAKEOFF_ALTITUDE, DISA])

    # ------------------------------------------------------------------ the model
    def _efforts(self, x: dict) -> dict:
        """(B, u0) in hover and cruise, surface area and mass, from FAST-UAV's values (complex safe)."""
        cfg = self._config
        v = _config_values(x)
        xy = _rotor_xy(x, self._lift)
        rho = isa_air_density(x[CRUISE_ALTITUDE], x[DISA])
        speed = x[CRUISE_SPEED]
        B_c = cfg.effectiveness(v, speed=speed, density=rho, rotor_xy=xy)[:, self._fw_cols]
        B_h = cfg.effectiveness(v, speed=0.0, density=rho, rotor_xy=xy)[:, self._lift_cols]
        u0_c = np.zeros(6, dtype=B_c.dtype)
        u0_c[0] = est.cruise_drag(
            x[MTOW],
            G,
            speed,
            rho,
            x[f"{_W}:surface"],
            x[f"{_W}:span"],
            x["data:aerodynamics:CD0"],
            x["data:aerodynamics:CDi:e"],
        )
        u0_h = np.zeros(6, dtype=B_h.dtype)
        u0_h[2] = -x[MTOW] * G
        return {"B_c": B_c, "u0_c": u0_c, "B_h": B_h, "u0_h": u0_h, "rho": rho}

    def _values(self, inputs) -> dict:
        x = {k: float(inputs[k][0]) for k in self._continuous}
        bad = [k for k in FASTUAV_INPUTS if not np.isfinite(x[k])]
        if bad:
            raise InputError(
                f"FAST-UAV gave no value for {bad[0]} (NaN): is the block in a FAST-UAV "
                "hybrid configuration (fastuav.*.hybrid systems)?",
                field=bad[0],
            )
        n = float(inputs[PROP_NUMBER][0])
        if round(n) != len(self._lift):
            raise InputError(
                f"{n:g} lift propellers, but the option spin_pattern "
                f"{self.options['spin_pattern']!r} names {len(self._lift)}: give one letter "
                "per rotor",
                field=PROP_NUMBER,
            )
        for k in SURFACE_DEFAULTS:
            if k.endswith("chord_ratio") and not 0.0 < x[k] <= 1.0 + _TOL:
                raise InputError(f"expected 0 < chord ratio <= 1, got {x[k]}", field=k)
        for p in ("wing:aileron", "tail:horizontal:elevator", "tail:vertical:rudder"):
            lo, hi = x[f"data:geometry:{p}:span_ratio:inner"], x[f"data:geometry:{p}:span_ratio:outer"]
            if not -_TOL <= lo < hi <= 1.0 + _TOL:  # (a finite-difference step may cross 0 or 1)
                raise InputError(
                    f"expected 0 <= inner < outer <= 1, got {lo}, {hi}",
                    field=f"data:geometry:{p}:span_ratio:inner",
                )
        if x[CRUISE_SPEED] <= 0.0:
            raise InputError(f"expected a cruise speed > 0 m/s, got {x[CRUISE_SPEED]}", field=CRUISE_SPEED)
        return x

    def _vehicles(self, e):
        t_h, t_c = self._hover_t, self._cruise_t
        hover = vehicle_from_arrays(
            t_h, np.real(e["B_h"]), np.real(e["B_h"]), t_h.lower, t_h.upper, np.real(e["u0_h"])
        )
        cruise = vehicle_from_arrays(
            t_c, np.real(e["B_c"]), np.real(e["B_c"]), t_c.lower, t_c.upper, np.real(e["u0_c"])
        )
        return hover, cruise

    def _evaluate(self, inputs):
        x = self._values(inputs)
        key = tuple(x.values()) + (float(inputs[ALPHA][0]),)
        if self._cache[0] == key:
            return self._cache[1]
        alpha = float(inputs[ALPHA][0])
        e = self._efforts(x)
        hover, cruise = self._vehicles(e)
        opt = self.options
        res = {"x": x, "e": e, "alpha": alpha, "hover": hover, "cruise": cruise}
        res["g_h"] = [case_index_gradient(hover, c, index=opt["index"]) for c in self._hover_cases]
        res["ref_h"] = reference_index_gradient(hover, np.ones(hover.m, bool), index=opt["index"])
        res["g_c"] = [case_index_gradient(cruise, c, index=opt["cruise_index"]) for c in self._cruise_cases]
        res["ref_c"] = reference_index_gradient(cruise, np.ones(cruise.m, bool), index=opt["cruise_index"])
        thrust = x[f"{_MR}:thrust:takeoff"]
        rows = [2, 3, 4, 5]
        res["search"] = rotor_loss_margins(
            hover.Bl_full[rows] / thrust,
            np.full(hover.m, thrust),
            hover.u0_full[rows],
            alpha=alpha,
            k_cap=opt["k_cap"],
            index=opt["index"],
        )
        res["sizable_c"] = np.array(
            [self._cruise_sizable(cruise, c, alpha * res["ref_c"].value) for c in self._cruise_cases]
        )
        self._cache = (key, res)
        return res

    def _cruise_sizable(self, vehicle, case, required) -> bool:
        fs = case.failed_system(vehicle)
        frozen = case.frozen(vehicle)[fs.live]
        k = self.options["k_cap"]
        rec = get_index(self.options["cruise_index"])
        best = rec.maximum(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, k_cap=k, frozen=frozen).value
        return bool(best > 0.0 and best >= required - 1e-9 * max(1.0, abs(required)))

    def compute(self, inputs, outputs):
        r = self._evaluate(inputs)
        alpha, e, x = r["alpha"], r["e"], r["x"]
        out = {
            "hover:air_density": float(isa_air_density(float(inputs[TAKEOFF_ALTITUDE][0]), x[DISA])),
            "cruise:air_density": float(np.real(e["rho"])),
        }
        ratios, counts = [], {"tolerated": 0, "sizable": 0}
        for tag, kind, grads, ref, sizable in (
            ("hover", "rotor_loss", r["g_h"], r["ref_h"], r["search"]["sizable"]),
            ("cruise", "surface_lock", r["g_c"], r["ref_c"], r["sizable_c"]),
        ):
            index = np.array([g.value for g in grads])
            margin = index - alpha * ref.value
            ratio = margin / ref.value if ref.value > 0 else np.full_like(margin, -1.0)
            out.update(
                {
                    f"{tag}:reference_index": ref.value,
                    f"{tag}:{kind}:index": index,
                    f"{tag}:{kind}:margin": margin,
                    f"{tag}:{kind}:margin_ratio": ratio,
                    f"{tag}:{kind}:sizable": sizable.astype(float),
                }
            )
            ratios.extend(ratio[sizable])
            if tag == "cruise":
                out["cruise:margin_ratio:sizable_min"] = ratio[sizable].min() if sizable.any() else 0.0
            # tolerated: the failed vehicle keeps α of a healthy authority that exists (ρ_ref > 0)
            counts["tolerated"] += int(np.sum((margin >= 0.0) & (index > 0.0))) if ref.value > 0 else 0
            counts["sizable"] += int(sizable.sum())
        s = r["search"]
        k = s["k_required"] if s["sizable"].any() else 0.0
        thrust = x[f"{_MR}:thrust:takeoff"]
        tw = len(self._lift) * thrust / (x[MTOW] * G)
        out.update(
            {
                "tolerated_count": counts["tolerated"],
                "sizable_count": counts["sizable"],
                "case_count": len(self._hover_cases) + len(self._cruise_cases),
                "margin_ratio:sizable_min": min(ratios) if ratios else 0.0,
                "hover:thrust_scale:required": k,
                "hover:propeller:thrust:required": k * thrust,
                "hover:thrust_weight_ratio:required": k * tw,
                "hover:thrust_weight_ratio": tw,
                "hover:thrust_weight_ratio:margin": tw - k * tw if k > 0 else 0.0,
                "hover:driving_rotor": s["driver"] + 1,
            }
        )
        for name, value in out.items():
            outputs[f"{FT}:{name}"] = value

    # ------------------------------------------------------------------ partials
    def _jacobian_of_efforts(self, x):
        """∂(B_h, u0_h, B_c, u0_c, area, mass)/∂x by complex step, one column per continuous input."""
        h = 1e-30
        out = {}
        for name in self._continuous:
            xc = {k: complex(v) for k, v in x.items()}
            xc[name] += 1j * h
            e = self._efforts(xc)
            out[name] = {k: np.imag(v) / h for k, v in e.items()}
        return out

    @staticmethod
    def _dot(g, dB, du0):
        """dρ = Σ g_Bl dB_lin + g_Bnl dB_even + g_u0 du0 (B given as the linear + even sum)."""
        return float(np.sum(g.Bl * dB) + np.sum(g.Bnl * dB) + g.u0 @ du0)

    def _scaled_hover_gradients(self, e, k, j):
        """ρ_ref and ρ_j in hover, the lift thrust scaled by ``k``, with their gradients on (B, u0)."""
        t = self._hover_t
        B = k * np.real(e["B_h"])
        hover = vehicle_from_arrays(t, B, B, t.lower, t.upper, np.real(e["u0_h"]))
        index = self.options["index"]
        return (
            reference_index_gradient(hover, np.ones(hover.m, bool), index=index),
            case_index_gradient(hover, self._hover_cases[j], index=index),
        )

    def _column(self, D, g, which):
        return np.array([self._dot(g, D[n][f"B_{which}"], D[n][f"u0_{which}"]) for n in self._continuous])

    def compute_partials(self, inputs, partials):
        r = self._evaluate(inputs)
        x, alpha = r["x"], r["alpha"]
        D = self._jacobian_of_efforts(x)
        nx = len(self._continuous)
        rows, rows_alpha, sizable = [], [], []
        for tag, kind, grads, ref, which, siz in (
            ("hover", "rotor_loss", r["g_h"], r["ref_h"], "h", r["search"]["sizable"]),
            ("cruise", "surface_lock", r["g_c"], r["ref_c"], "c", r["sizable_c"]),
        ):
            rho = ref.value
            index = np.array([g.value for g in grads])
            dref = self._column(D, ref, which)
            dI = np.array([self._column(D, g, which) for g in grads]).reshape(len(grads), nx)
            margin = index - alpha * rho
            dm = dI - alpha * dref[None, :]
            if rho > 0:
                dratio = dm / rho - np.outer(margin, dref) / rho**2
                dratio_alpha = -np.ones(len(grads))
            else:
                dratio, dratio_alpha = np.zeros_like(dm), np.zeros(len(grads))
            for of, value, d_alpha in (
                (f"{tag}:reference_index", dref[None, :], 0.0),
                (f"{tag}:{kind}:index", dI, np.zeros(len(grads))),
                (f"{tag}:{kind}:margin", dm, -rho * np.ones(len(grads))),
                (f"{tag}:{kind}:margin_ratio", dratio, dratio_alpha),
            ):
                self._set(partials, of, value, d_alpha)
            rows.extend(dratio[siz])
            rows_alpha.extend(dratio_alpha[siz])
            ratio = np.asarray(margin / rho if rho > 0 else -np.ones(len(grads)))
            sizable.extend(ratio[siz])
            if tag == "cruise":
                j = int(np.argmin(np.where(siz, ratio, np.inf))) if siz.any() else None
                self._set(
                    partials,
                    "cruise:margin_ratio:sizable_min",
                    dratio[j][None, :] if j is not None else np.zeros((1, nx)),
                    dratio_alpha[j] if j is not None else 0.0,
                )
        worst = int(np.argmin(sizable)) if sizable else None
        self._set(
            partials,
            "margin_ratio:sizable_min",
            rows[worst][None, :] if sizable else np.zeros((1, nx)),
            rows_alpha[worst] if sizable else 0.0,
        )
        self._thrust_partials(partials, r, D)
        for of, h in (("cruise:air_density", CRUISE_ALTITUDE), ("hover:air_density", TAKEOFF_ALTITUDE)):
            alt, dt = float(inputs[h][0]), x[DISA]
            partials[f"{FT}:{of}", h] = np.imag(isa_air_density(alt + 1e-30j, dt)) / 1e-30
            partials[f"{FT}:{of}", DISA] = np.imag(isa_air_density(alt, dt + 1e-30j)) / 1e-30

    def _set(self, partials, of, value, d_alpha):
        """Rows ``value`` (p, nx) over the continuous inputs and ∂/∂α (p,)."""
        value = np.atleast_2d(value)
        declared = self._declared.get(of, set())
        for k, n in enumerate(self._continuous):
            if n in declared:
                partials[f"{FT}:{of}", n] = value[:, k]
        if ALPHA in declared:
            partials[f"{FT}:{of}", ALPHA] = d_alpha

    def _thrust_partials(self, partials, r, D):
        """T/W of the design, and the required scale k* by the implicit function theorem."""
        x, alpha, s = r["x"], r["alpha"], r["search"]
        n, T, m = len(self._lift), x[f"{_MR}:thrust:takeoff"], x[MTOW]
        tw = n * T / (m * G)
        dtw = np.zeros(len(self._continuous))
        dtw[self._continuous.index(f"{_MR}:thrust:takeoff")] = tw / T
        dtw[self._continuous.index(MTOW)] = -tw / m
        self._set(partials, "hover:thrust_weight_ratio", dtw[None, :], 0.0)
        dk, dk_alpha, k = np.zeros(len(self._continuous)), 0.0, 0.0
        if s["sizable"].any():
            k = s["k_required"]
            j = s["driver"]

            # at the scaled design B_k = k B_h: dm/dk = ∇m · B_h, dm/dx = ∇m · (k dB_h/dx, du0/dx)
            ref, case = self._scaled_hover_gradients(r["e"], k, j)
            B_h = np.real(r["e"]["B_h"])
            no_u0 = np.zeros_like(ref.u0)
            dF_dk = self._dot(case, B_h, no_u0) - alpha * self._dot(ref, B_h, no_u0)
            if dF_dk > 0:
                D_k = {n: {"B_h": k * d["B_h"], "u0_h": d["u0_h"]} for n, d in D.items()}
                dm = self._column(D_k, case, "h") - alpha * self._column(D_k, ref, "h")
                dk, dk_alpha = -dm / dF_dk, ref.value / dF_dk
        iT = self._continuous.index(f"{_MR}:thrust:takeoff")
        dthrust = dk * T
        dthrust[iT] += k
        self._set(partials, "hover:thrust_scale:required", dk[None, :], dk_alpha)
        self._set(partials, "hover:propeller:thrust:required", dthrust[None, :], dk_alpha * T)
        self._set(partials, "hover:thrust_weight_ratio:required", (dk * tw + k * dtw)[None, :], dk_alpha * tw)
        dmargin = (dtw - dk * tw - k * dtw) if k > 0 else np.zeros_like(dtw)
        self._set(
            partials, "hover:thrust_weight_ratio:margin", dmargin[None, :], -dk_alpha * tw if k > 0 else 0.0
        )
