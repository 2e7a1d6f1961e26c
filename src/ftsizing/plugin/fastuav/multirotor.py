r"""FAST-UAV adapter, multirotor: single-rotor-loss tolerance in hover under FAST-UAV's names.

Added to a FAST-UAV multirotor configuration (``fastuav.*`` systems) as one block, with
no ``connections:`` and no renaming: its inputs are FAST-UAV's own variables, with
FAST-UAV's units, checked against ``fastuav==0.2.0b0``'s model files:

=================================================== ====== ==========================================
input                                               units  FAST-UAV system that writes it
=================================================== ====== ==========================================
``data:geometry:arms:length``                       m      geometry (D/2 / sin(π/N_arms))
``data:geometry:arms:number``                       –      geometry (N_pro / (1 + is_coaxial))
``data:propulsion:multirotor:propeller:number``     –      problem input
``data:propulsion:multirotor:propeller:thrust:takeoff`` N  scenarios (T/W · MTOW guess · g / N_pro)
``data:propulsion:multirotor:propeller:torque:takeoff`` N·m propulsion (propeller torque at takeoff)
``data:weight:mtow``                                kg     mtow
``mission:sizing:main_route:takeoff:altitude``      m      problem input (default 0)
``mission:sizing:dISA``                             K      problem input (default 0)
=================================================== ====== ==========================================

What FAST-UAV does not have, ftsizing supplies (documented defaults, ``FT`` names):

* ``{FT}:propeller:spin`` (one ±1 per rotor): the spin directions, from the option
  ``spin_pattern`` (default ``"PNPNPN"``, alternating, as the DJI M600 flies);
* ``{FT}:requirement:alpha`` (default 0.25, the sizing paper's weakest requirement of
  Table 5): the fraction of the nominal authority a failed vehicle must keep.

The vehicle (hover, axes Z L M N, z down) has one column per rotor from eqs 34-36 of the
sizing paper with a thrust along −Z: rotor i on arm a = i // (rotors per arm) at azimuth
2π a / N_arms and radius ``arms:length`` gives

.. math::

    \partial(Z, L, M, N)/\partial f_i = (-1,\ -y_i,\ x_i,\ \omega_i\,Q_{to}/T_{to}),
    \qquad 0 \le f_i \le T_{to},

(coaxial rotors share their arm's position), and the effort to hold is the weight,
u0 = (−MTOW g, 0, 0, 0). The reactive torque ratio Q/T of eq 36 is FAST-UAV's takeoff
torque over its takeoff thrust (``C_Q D / C_T``). The air density (ISA troposphere at the
takeoff altitude, ΔISA: :func:`ftsizing.model.physics.isa_air_density`) is reported; the
hover index does not need it, since FAST-UAV's takeoff thrust is already computed at that
density (eq 34: f_max ∝ ρ).

Outputs, all numeric with units (FAST-OAD's XML round-trips them): per single-rotor loss
j, the index ρ_j (exact index of :func:`ftsizing.exact_index`, which equals ACAI for
rotors; option ``index='xacai'`` for the paper's), the margin ρ_j − α ρ_ref (ρ_ref: the
healthy vehicle's index), the counts of cases tolerated and sizable, and the uniform thrust
scale k*, thrust per rotor and T/W that make every sizable case pass (ρ_ref recomputed at
the scaled design, so that a design built at that thrust meets the margins exactly). A
case is sizable when some scale up to ``k_cap`` makes it pass.

Partials: analytic, on the continuous inputs (arm length, takeoff thrust and torque,
MTOW, α), for every output an optimiser uses: the indices, margins and ratios, the
smallest sizable ratio, T/W, and k*, its thrust and T/W. They are the chain rule through
eqs 34-36 (:func:`multirotor_hover_effectiveness_derivatives`) and the exact index's
active-facet gradient (:func:`ftsizing.mdao.disciplines.margins.single_loss_index_gradients`), and the
implicit-function theorem at the root k*; the choices where the index is not
differentiable (an index 0, ties of mirror rotors) are stated in
:mod:`ftsizing.plugin.fastuav.partials`. The counts, sizable flags and driving rotor are
piecewise constant and the rotor counts and spins are not differentiated: no partials.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from scipy.constants import g as G

from ftsizing.controllability.indices import DEFAULT_INDEX, get_index, index_names, requiring
from ftsizing.io.errors import InputError
from ftsizing.model.physics.rotor import rotor_column, rotor_polar_position
from ftsizing.plugin.fastuav.atmosphere import IsaAirDensity
from ftsizing.plugin.fastuav.names import (
    ARMS_LENGTH,
    ARMS_NUMBER,
    MTOW,
    PROP_NUMBER,
)
from ftsizing.plugin.fastuav.names import FT_MULTIROTOR as FT
from ftsizing.plugin.fastuav.names import LIFT_THRUST as THRUST_TO
from ftsizing.plugin.fastuav.names import LIFT_TORQUE as TORQUE_TO
from ftsizing.plugin.fastuav.names import MULTIROTOR_ALPHA as ALPHA
from ftsizing.plugin.fastuav.names import MULTIROTOR_SPIN as SPIN
from ftsizing.plugin.fastuav.partials import rotor_loss_jacobian
from ftsizing.plugin.fastuav.required_sets import (
    block_required_set,
    declare_required_set_options,
    required_set_needed,
)
from ftsizing.sizing.scale_search import smallest_passing_scale

__all__ = [
    "ALPHA",
    "FT",
    "IsaAirDensity",
    "MultirotorFaultTolerance",
    "MultirotorHoverRotorLoss",
    "multirotor_hover_effectiveness",
    "multirotor_hover_effectiveness_derivatives",
    "rotor_loss_margins",
    "spins_from_pattern",
]


def spins_from_pattern(pattern: str) -> np.ndarray:
    """``'PNPNPN'`` → (+1, −1, +1, −1, +1, −1): P (+1) and N (−1) per rotor, as Du et al. write it."""
    letters = pattern.strip().upper()
    if not letters or set(letters) - {"P", "N"}:
        raise InputError(f"expected one letter P or N per rotor, got {pattern!r}", field="spin_pattern")
    return np.array([1.0 if c == "P" else -1.0 for c in letters])


def multirotor_hover_effectiveness(*, arm_length, n_arms, thrust, torque_ratio, spins, mass):
    r"""Hover effectiveness of a flat multirotor on Z L M N (sizing paper eqs 34-36).

    The columns are :func:`ftsizing.model.physics.rotor_column`'s (``'-Z'``: body
    axes, Z down; the same columns as the configuration models' multirotor family)
    per newton of thrust, kept on the hover rows Z L M N (rows 2-5 of X Y Z L M N).
    FAST-UAV's ``arms:length`` is the arm a and arm i sits at azimuth 2π i / N_arms
    (:func:`ftsizing.model.physics.rotor_polar_position`).

    Parameters
    ----------
    arm_length : float
        Rotor distance to the centre, m.
    n_arms : int
        Arms, equally spaced from azimuth 0 (the nose); the rotors share them equally.
    thrust : float
        Max thrust per rotor, N.
    torque_ratio : float
        Reactive torque over thrust, m (eq 36 over eq 34).
    spins : array_like (n,)
        +1 / −1 per rotor.
    mass : float
        kg; u0 is the weight on −Z.

    Returns
    -------
    Bl : ndarray (4, n)
    lower, upper : ndarray (n,)
    u0 : ndarray (4,)
    """
    spins = np.asarray(spins, dtype=float)
    n = spins.size
    per_arm = n // n_arms
    azimuth = 2.0 * np.pi * (np.arange(n) // per_arm) / n_arms
    x, y = rotor_polar_position(arm_length, azimuth)
    Bl = np.column_stack(
        [rotor_column("-Z", 1.0, xi, yi, s, torque_ratio) for xi, yi, s in zip(x, y, spins)]
    )[2:]
    return Bl, np.zeros(n), np.full(n, float(thrust)), np.array([-mass * G, 0.0, 0.0, 0.0])


def multirotor_hover_effectiveness_derivatives(*, n_arms, spins):
    r"""∂Bl/∂(arm length) and ∂Bl/∂(torque ratio) of :func:`multirotor_hover_effectiveness`.

    Bl is linear in each (rows L, M: (−y_i, x_i) ∝ the arm length; row N: ω_i Q/T), so
    both are differences of the model at unit and zero values, exactly; upper is the
    thrust (∂/∂thrust = 1) and u0 = (−m g, 0, 0, 0).

    Parameters
    ----------
    n_arms : int
    spins : array_like (n,)

    Returns
    -------
    dBl_darm, dBl_dratio : ndarray (4, n)
    """

    def Bl(arm, ratio):
        return multirotor_hover_effectiveness(
            arm_length=arm, n_arms=n_arms, thrust=1.0, torque_ratio=ratio, spins=spins, mass=0.0
        )[0]

    zero = Bl(0.0, 0.0)
    return Bl(1.0, 0.0) - zero, Bl(0.0, 1.0) - zero


def _index(Bl, upper, u0, kind):
    """The registered index ``kind`` of rotors alone (lower limits 0), to rounding."""
    return get_index(kind).value(Bl, np.zeros_like(Bl), np.zeros_like(upper), upper, u0, rtol=0.0)


def _margins(Bl, upper, u0, alpha, kind):
    """(ρ_ref, ρ_j per single loss, ρ_j − α ρ_ref); a set index's ρ_ref is its constant (1)."""
    fixed = getattr(get_index(kind), "reference", None)
    ref = _index(Bl, upper, u0, kind) if fixed is None else float(fixed)
    keep = ~np.eye(Bl.shape[1], dtype=bool)
    rho = np.array([_index(Bl[:, k], upper[k], u0, kind) for k in keep])
    return ref, rho, rho - alpha * ref


def rotor_loss_margins(Bl, upper, u0, *, alpha, k_cap=3.0, index="exact", grid=16):
    """Margins of every single-rotor loss and the thrust scale that makes the sizable ones pass.

    Parameters
    ----------
    Bl : ndarray (4, n)
        Hover effectiveness (Z L M N).
    upper : ndarray (n,)
        Max thrust per rotor, N (lower limits 0).
    u0 : ndarray (4,)
        The weight to hold.
    alpha : float
        Required fraction of ρ_ref (sizing paper eq 51).
    k_cap : float
        Largest uniform thrust scale searched.
    index : str
        A registered index with a gradient (``'exact'``, ``'xacai'``).
    grid : int
        Geometric grid of scales, from T/W = 1 to ``k_cap``, bracketing the first pass
        before Brent's method refines it (the margins need not be monotone in k;
        :func:`ftsizing.sizing.scale_search.smallest_passing_scale` with ``grid``).

    Returns
    -------
    dict
        ``reference``, ``index`` (n,), ``margin`` (n,), ``sizable`` (n, bool),
        ``k_required`` (NaN when no case is sizable), ``driver`` (rotor index, −1 if none).
    """
    ref, rho, margin = _margins(Bl, upper, u0, alpha, index)

    # The search uses the compiled XACAI (= ACAI here, cheaper than the exact index). A
    # case passes only if rho_ref > 0 and its margin >= 0, i.e. its index >= alpha rho_ref > 0:
    # u0 is then inside, where ACAI equals the exact index; outside, ACAI (Du's sign rule) is
    # <= 0, so its margins fail exactly when the exact index's do. The bracket and the root
    # are therefore the same (tests/test_fastuav_adapter.py checks the root with both).
    # A set index (λ of a required set in force) has no such stand-in: it searches on itself.
    search = index if getattr(get_index(index), "reference", None) is not None else DEFAULT_INDEX

    def passing(k):
        ref_k, _, m = _margins(Bl, k * upper, u0, alpha, search)
        return m if ref_k > 0.0 else np.minimum(m, 0.0) - 1.0

    sizable = passing(k_cap) >= 0.0
    out = {
        "reference": ref,
        "index": rho,
        "margin": margin,
        "sizable": sizable,
        "k_required": float("nan"),
        "driver": -1,
    }
    if not sizable.any():
        return out

    def worst(k):
        return float(passing(k)[sizable].min())

    k_hover = -u0[0] / upper.sum()  # T/W = 1
    # the margins need not be monotone in k: a geometric grid brackets the first pass, Brent
    # refines it (k_cap passes: every sizable case passes there by definition)
    k, _ = smallest_passing_scale(worst, min(k_hover, k_cap), k_cap, grid=grid, rtol=1e-12, xtol=1e-12)
    at_k = passing(k)
    out["k_required"] = float(k)
    out["driver"] = int(np.flatnonzero(sizable)[np.argmin(at_k[sizable])])
    return out


#: Outputs with analytic partials (the rest are piecewise constant).
_SMOOTH = (
    "reference_index",
    "required_index",
    "rotor_loss:index",
    "rotor_loss:margin",
    "rotor_loss:margin_ratio",
    "margin_ratio:sizable_min",
    "thrust_weight_ratio",
    "thrust_scale:required",
    "propeller:thrust:required",
    "thrust_weight_ratio:required",
)
_INPUTS = (ARMS_LENGTH, ARMS_NUMBER, PROP_NUMBER, THRUST_TO, TORQUE_TO, MTOW, SPIN, ALPHA)


class MultirotorHoverRotorLoss(om.ExplicitComponent):
    """Every single-rotor loss in hover: index, margin, counts, required thrust and T/W."""

    def initialize(self):
        self.options.declare(
            "spin_pattern",
            default="PNPNPN",
            types=str,
            desc="one letter P (+1) or N (−1) per rotor; sets the number of rotors "
            "and the default of the spin input",
        )
        self.options.declare(
            "alpha",
            default=0.25,
            types=float,
            desc="default of the required fraction of ρ_ref (input "
            f"{ALPHA}); 0.25 is the sizing paper's weakest (Table 5)",
        )
        self.options.declare(
            "k_cap",
            default=3.0,
            types=float,
            desc="largest uniform thrust scale a case may need to count as sizable",
        )
        self.options.declare(
            "index",
            default="exact",
            values=index_names("maximum", "gradient"),
            desc="authority index: exact (continuous, for optimisers), the "
            "paper's XACAI (equal to ACAI here), or required_set (with the option required_set)",
        )
        declare_required_set_options(self.options)

    def setup(self):
        spins = spins_from_pattern(self.options["spin_pattern"])
        n = self._n = spins.size
        self._set_index = required_set_needed(self.options)
        effort = None if self._set_index else "N"  # λ is a ratio, a ball index a radius in N
        self.add_input(ARMS_LENGTH, val=np.nan, units="m", desc="rotor arm length")
        self.add_input(ARMS_NUMBER, val=np.nan, units=None, desc="number of arms")
        self.add_input(PROP_NUMBER, val=np.nan, units=None, desc="number of propellers")
        self.add_input(THRUST_TO, val=np.nan, units="N", desc="max (takeoff) thrust per propeller")
        self.add_input(TORQUE_TO, val=np.nan, units="N*m", desc="propeller torque at takeoff thrust")
        self.add_input(MTOW, val=np.nan, units="kg", desc="maximum takeoff weight")
        self.add_input(SPIN, val=spins, units=None, desc="spin direction per rotor (+1 P, −1 N)")
        self.add_input(
            ALPHA,
            val=self.options["alpha"],
            units=None,
            desc="required fraction of the nominal authority after a failure",
        )
        for name, units, shape, desc in (
            ("reference_index", effort, 1, "ρ_ref: authority index of the healthy vehicle (1: a set's)"),
            ("required_index", effort, 1, "α ρ_ref"),
            ("rotor_loss:index", effort, n, "authority index with rotor j lost"),
            ("rotor_loss:margin", effort, n, "index with rotor j lost − α ρ_ref (≥ 0: tolerated)"),
            ("rotor_loss:margin_ratio", None, n, "margin / ρ_ref"),
            ("rotor_loss:sizable", None, n, "1 if some thrust scale ≤ k_cap makes the loss pass"),
            ("tolerated_count", None, 1, "single-rotor losses tolerated as designed"),
            ("sizable_count", None, 1, "single-rotor losses some thrust scale ≤ k_cap tolerates"),
            ("case_count", None, 1, "single-rotor losses assessed"),
            (
                "margin_ratio:sizable_min",
                None,
                1,
                "smallest margin / ρ_ref over the sizable losses (0 if none): constrain ≥ 0",
            ),
            (
                "thrust_scale:required",
                None,
                1,
                "uniform thrust scale that makes every sizable loss pass (0 if none)",
            ),
            ("propeller:thrust:required", "N", 1, "max thrust per propeller that scale gives"),
            ("thrust_weight_ratio:required", None, 1, "T/W ratio that scale gives"),
            ("thrust_weight_ratio", None, 1, "T/W ratio of the design: N T_to / (MTOW g)"),
            ("driving_rotor", None, 1, "rotor (1-based) whose loss sets the scale (0: none)"),
        ):
            self.add_output(f"{FT}:{name}", val=np.zeros(shape), units=units, desc=desc)
        design = [ARMS_LENGTH, THRUST_TO, TORQUE_TO, MTOW]
        # analytic (partials.py); counts, sizable flags, driving rotor: none
        self._wrt = {name: design + [ALPHA] for name in _SMOOTH}
        self._wrt["reference_index"] = self._wrt["rotor_loss:index"] = design  # no α in an index
        self._wrt["thrust_weight_ratio"] = [THRUST_TO, MTOW]
        # the set index: the required set moves with MTOW (thrust headroom, accelerations), a
        # term the active-facet chain rule of partials.py does not carry: finite differences
        method = "fd" if self._set_index else "exact"
        for name, wrt in self._wrt.items():
            self.declare_partials(f"{FT}:{name}", wrt, method=method)
        self._last = None

    def _vehicle(self, inputs):
        n = self._n
        props, arms = float(inputs[PROP_NUMBER][0]), float(inputs[ARMS_NUMBER][0])
        if round(props) != n:
            raise InputError(
                f"{props:g} propellers, but the option spin_pattern "
                f"{self.options['spin_pattern']!r} names {n}: give one letter per rotor",
                field=PROP_NUMBER,
            )
        if round(arms) < 1 or n % round(arms):
            raise InputError(
                f"expected a divisor of the {n} propellers, got {arms:g} arms", field=ARMS_NUMBER
            )
        thrust = float(inputs[THRUST_TO][0])
        return multirotor_hover_effectiveness(
            arm_length=float(inputs[ARMS_LENGTH][0]),
            n_arms=round(arms),
            thrust=thrust,
            torque_ratio=float(inputs[TORQUE_TO][0]) / thrust,
            spins=np.sign(inputs[SPIN]),
            mass=float(inputs[MTOW][0]),
        )

    def _margins(self, inputs):
        """The vehicle and :func:`rotor_loss_margins` at ``inputs`` (kept for compute_partials)."""
        key = tuple(inputs[name].tobytes() for name in _INPUTS)
        if self._last is None or self._last[0] != key:
            Bl, _, upper, u0 = self._vehicle(inputs)
            required = None
            if self._set_index:
                mass = float(inputs[MTOW][0])
                required = block_required_set(self.options, ("Z", "L", "M", "N"), mass=mass, g=G)
            with requiring(required):
                res = rotor_loss_margins(
                    Bl,
                    upper,
                    u0,
                    alpha=float(inputs[ALPHA][0]),
                    k_cap=self.options["k_cap"],
                    index=self.options["index"],
                )
            self._last = key, (Bl, upper, u0), res
        return self._last[1:]

    def compute(self, inputs, outputs):
        (_, upper, u0), res = self._margins(inputs)
        ref, margin, sizable = res["reference"], res["margin"], res["sizable"]
        ratio = margin / ref if ref > 0 else np.full_like(margin, -1.0)
        k = res["k_required"] if sizable.any() else 0.0
        tw = upper.sum() / -u0[0]
        for name, value in (
            ("reference_index", ref),
            ("required_index", float(inputs[ALPHA][0]) * ref),
            ("rotor_loss:index", res["index"]),
            ("rotor_loss:margin", margin),
            ("rotor_loss:margin_ratio", ratio),
            ("rotor_loss:sizable", sizable),
            ("tolerated_count", np.sum(margin >= 0.0)),
            ("sizable_count", sizable.sum()),
            ("case_count", self._n),
            ("margin_ratio:sizable_min", ratio[sizable].min() if sizable.any() else 0.0),
            ("thrust_scale:required", k),
            ("propeller:thrust:required", k * upper[0]),
            ("thrust_weight_ratio:required", k * tw),
            ("thrust_weight_ratio", tw),
            ("driving_rotor", res["driver"] + 1),
        ):
            outputs[f"{FT}:{name}"] = value

    def compute_partials(self, inputs, partials):
        """Chain rule through eqs 34-36 and the exact index's active facets, and the
        implicit-function theorem at k* (:func:`ftsizing.plugin.fastuav.partials.rotor_loss_jacobian`);
        none for a set index, whose partials are finite differences (declared in setup)."""
        if self._set_index:
            return
        (Bl, upper, u0), res = self._margins(inputs)
        thrust, torque = float(inputs[THRUST_TO][0]), float(inputs[TORQUE_TO][0])
        d_arm, d_ratio = multirotor_hover_effectiveness_derivatives(
            n_arms=round(float(inputs[ARMS_NUMBER][0])), spins=np.sign(inputs[SPIN])
        )
        zero_B, zero_u = np.zeros_like(Bl), np.zeros(self._n)
        # θ = (arm length, takeoff thrust, takeoff torque, MTOW); Q/T moves with both T and Q
        dBl = np.array([d_arm, -torque / thrust**2 * d_ratio, d_ratio / thrust, zero_B])
        dupper = np.array([zero_u, np.ones(self._n), zero_u, zero_u])
        du0 = np.zeros((4, 4))
        du0[3, 0] = -G
        jac = rotor_loss_jacobian(
            Bl,
            upper,
            u0,
            dBl,
            dupper,
            du0,
            alpha=float(inputs[ALPHA][0]),
            result=res,
            index=self.options["index"],
        )
        column = {ARMS_LENGTH: 0, THRUST_TO: 1, TORQUE_TO: 2, MTOW: 3, ALPHA: 4}
        for name, wrt in self._wrt.items():
            for var in wrt:
                partials[f"{FT}:{name}", var] = jac[name][:, column[var]]


class MultirotorFaultTolerance(om.Group):
    """FAST-UAV multirotor + ftsizing: ISA density, then every single-rotor loss in hover.

    The options are :class:`MultirotorHoverRotorLoss`'s (``spin_pattern``, ``alpha``,
    ``k_cap``, ``index``, and ``required_set`` and ``inertia`` for ``index='required_set'``,
    :mod:`ftsizing.plugin.fastuav.required_sets`).
    """

    def initialize(self):
        MultirotorHoverRotorLoss.initialize(self)

    def setup(self):
        self.add_subsystem("air_density", IsaAirDensity(), promotes=["*"])
        keys = ("spin_pattern", "alpha", "k_cap", "index", "required_set", "inertia")
        options = {k: self.options[k] for k in keys}
        self.add_subsystem("rotor_loss", MultirotorHoverRotorLoss(**options), promotes=["*"])
