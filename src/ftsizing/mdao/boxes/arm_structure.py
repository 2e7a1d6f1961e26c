r"""What longer lift-rotor arms and larger tails cost: structural mass, drag, battery mass.

Lift-rotor arms (Budinger, Reysset, Ochotorena, Delbecq, "Scaling laws and
similarity models for the preliminary design of multirotor drones", Aerospace
Science and Technology 98, 2020, §4.3; FAST-UAV's arm model): each rotor sits at
the end of a cantilever tube of length ℓ_i = √(x_i² + y_i²) from the fuselage,
sized so that the bending stress at its root under the rotor's max thrust f_i
equals the allowable stress σ (safety factor included), with a fixed ratio
k = d/D of inner to outer diameter:

.. math::

    \sigma = \frac{f_i\,\ell_i\,D/2}{\tfrac{\pi}{64}D^4(1-k^4)}
    \;\Rightarrow\; D_i = \Big(\frac{32\,f_i\,\ell_i}{\pi\,\sigma\,(1-k^4)}\Big)^{1/3},
    \qquad m_i = \rho_m\,\tfrac{\pi}{4}D_i^2(1-k^2)\,\ell_i \;\propto f_i^{2/3}\ell_i^{5/3}.

Parasitic drag (component build-up, Raymer, *Aircraft Design: A Conceptual
Approach*, 6th ed., 2018, eq 12.24): ΔC_D0 = C_f FF S_wet / S_ref with the
arms' wetted area π D_i ℓ_i and the tails' 2.05 S (thin surfaces, Raymer eq 7.11's
2(1 + 0.2 t/c) S at t/c ≈ 0.12). The calibrated C_D0 of the initial design
(:mod:`ftsizing.mdao.boxes.nominal_trim`) already holds the initial arms and tails, so
the box adds the change: C_D0 = C_D0,cal + ΔC_D0(design) − ΔC_D0(initial).

Energy (electric cruise): the battery holds E = D R / η for range R at drag D and
total efficiency η (Hepperle, "Electric flight — potential and limitations",
NATO STO-MP-AVT-209, 2012, eq 5 solved for the battery mass), m_bat = D R/(η e)
with e the specific energy. The tails' structure (what the control surfaces do
not cover) weighs σ_t (1 − r) S_tail.

MTOW = fixed mass + effector masses + arms + tail structure + battery, each of the
last three less its initial-design value (the calibrated fixed mass holds them):
:class:`~ftsizing.mdao.boxes.mass.MaximumTakeoffWeight` with the terms of
:func:`mtow_terms`.
All laws are smooth power laws: partials are analytic.
"""

from __future__ import annotations

import math

import numpy as np

from ftsizing.io.variables import (
    ARM_DENSITY,
    ARM_DIAMETER_RATIO,
    ARM_STRESS,
    ARMS_DIAMETER,
    ARMS_FORM_FACTOR,
    ARMS_MASS,
    BATTERY_MASS,
    CRUISE_EFFICIENCY,
    CRUISE_RANGE,
    HORIZONTAL_TAIL_AREA,
    OSWALD,
    SKIN_FRICTION,
    SPAN,
    SPECIFIC_ENERGY,
    TAILS_AREAL_DENSITY,
    TAILS_FORM_FACTOR,
    TAILS_MASS,
    VERTICAL_TAIL_AREA,
)
from ftsizing.io.variables import ARMS_ARM_LENGTH as ARMS_LENGTH
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao._base import FastoadNames, LocalNames
from ftsizing.mdao.boxes.nominal_trim import AREA, CD0, DRAG
from ftsizing.mdao.disciplines.physics import cruise_drag, initial_specifications
from ftsizing.mdao.variables import DENSITY, EFFECTORS_MASS, MTOW, SPEED, group_desc

__all__ = [
    "ARMS_MASS",
    "BATTERY_MASS",
    "TAILS_MASS",
    "AirframeTrade",
    "AirframeTradeComp",
    "ArmStructure",
    "ArmStructureComp",
    "arm_tubes",
    "initial_airframe",
    "mtow_terms",
]

#: name -> (default, units, description) of the arm material inputs
ARM_MATERIAL = {
    ARM_DENSITY: (1550.0, "kg/m**3", "arm tube density (CFRP)"),
    ARM_STRESS: (30e6, "Pa", "allowable bending stress, safety factor included"),
    ARM_DIAMETER_RATIO: (0.9, None, "inner over outer diameter of the arm tubes"),
}
#: name -> (default, units, description) of the drag and energy inputs (assumptions)
TRADE = {
    SKIN_FRICTION: (0.006, None, "turbulent flat-plate C_f"),
    ARMS_FORM_FACTOR: (1.2, None, "form factor FF of the arm tubes"),
    TAILS_FORM_FACTOR: (1.3, None, "form factor FF of the tails"),
    CRUISE_RANGE: (20e3, "m", "cruise range the battery is sized for"),
    CRUISE_EFFICIENCY: (0.5, None, "battery-to-thrust power efficiency"),
    SPECIFIC_ENERGY: (540e3, "J/kg", "battery specific energy (150 Wh/kg)"),
    TAILS_AREAL_DENSITY: (1.0, "kg/m**2", "tail structure per unit area"),
}
_TAILS = (HORIZONTAL_TAIL_AREA, VERTICAL_TAIL_AREA)
#: local name -> FAST-OAD name of the arm material inputs (:class:`ArmStructureComp`)
_MATERIAL_LOCAL = dict(zip(("material_density", "allowable_stress", "diameter_ratio"), ARM_MATERIAL))
#: local name -> FAST-OAD name of the trade's assumptions (:class:`AirframeTradeComp`)
_TRADE_LOCAL = dict(
    zip(
        (
            "skin_friction",
            "arms_form_factor",
            "tails_form_factor",
            "cruise_range",
            "cruise_efficiency",
            "battery_specific_energy",
            "tails_areal_density",
        ),
        TRADE,
    )
)
_TAILS_LOCAL = dict(zip(("horizontal_tail_area", "vertical_tail_area"), _TAILS))
#: wetted over planform area of a thin tail (Raymer eq 7.11 at t/c ≈ 0.12)
WETTED_RATIO = 2.05


def arm_tubes(f, ell, rho_m, sigma, k):
    """Outer diameter D (m) and mass (kg) of each arm tube, and d/df, d/dℓ of both."""
    c = 32.0 / (math.pi * sigma * (1.0 - k**4))
    D = (c * f * ell) ** (1.0 / 3.0)
    a = rho_m * math.pi / 4.0 * (1.0 - k**2)
    mass = a * D**2 * ell
    dD_df, dD_dl = D / (3.0 * f), D / (3.0 * ell)
    return D, mass, dD_df, dD_dl, 2 * a * D * ell * dD_df, 2 * a * D * ell * dD_dl + a * D**2


def _vtol(su):
    fams = [f for f in su.layout.rotors if f.has_position]
    if len(fams) != 1:
        from ftsizing.io.errors import InputError

        raise InputError(
            "the arm model needs exactly one rotor effector group with positions",
            source=su.study.source,
            field="mdao.effector_groups",
        )
    return fams[0]


class ArmStructureComp(LocalNames, om.ExplicitComponent):
    """Arm tubes of the positioned rotor effector group: lengths, diameters, total mass (see module).

    Options
    -------
    group : EffectorGroup
        The rotor effector group with positions (its arms' pattern).
    defaults : dict
        Initial values of the inputs by local name.

    Inputs: ``x_arm`` / ``y_arm`` (m), ``initial_max_thrust`` (N, K = 1), the arm
    material (``material_density``, ``allowable_stress``, ``diameter_ratio``).
    Outputs: ``arm_length`` and ``arm_diameter`` (m, one per rotor), ``arms_mass`` (kg).
    """

    def initialize(self):
        self.options.declare("group", recordable=False, desc="the rotor effector group with positions")
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        return {"group": _vtol(su)}

    def fastoad_names(self, key=None):
        f = self.options["group"]
        return {
            "x_arm": f.arm_name("x"),
            "y_arm": f.arm_name("y"),
            "initial_max_thrust": f.initial_spec_name,
            **_MATERIAL_LOCAL,
            "arm_length": ARMS_LENGTH,
            "arm_diameter": ARMS_DIAMETER,
            "arms_mass": ARMS_MASS,
        }

    def setup(self):
        f = self.options["group"]
        for axis in ("x", "y"):
            arm = f"{axis}_arm"
            self.add_input(arm, val=self.default(arm, 1.0), units="m", desc=group_desc(f, "arm"))
        self.add_input(
            "initial_max_thrust", val=np.ones(f.size), units="N", desc=group_desc(f, "initial_spec")
        )
        for local, name in _MATERIAL_LOCAL.items():
            val, units, desc = ARM_MATERIAL[name]
            self.add_input(local, val=val, units=units, desc=desc)
        self.add_output("arm_length", val=np.ones(f.size), units="m", desc="length of each rotor arm")
        self.add_output(
            "arm_diameter", val=np.full(f.size, 0.01), units="m", desc="outer diameter of each rotor arm tube"
        )
        self.add_output("arms_mass", val=0.1, units="kg", desc="mass of the rotor arms")

    def setup_partials(self):
        f = self.options["group"]
        ar = np.arange(f.size)
        material = list(_MATERIAL_LOCAL)
        self.declare_partials("arm_length", ["x_arm", "y_arm"])
        self.declare_partials("arm_diameter", ["x_arm", "y_arm", *material])
        self.declare_partials("arm_diameter", "initial_max_thrust", rows=ar, cols=ar)
        self.declare_partials("arms_mass", ["x_arm", "y_arm", "initial_max_thrust", *material])

    def _values(self, inputs):
        f = self.options["group"]
        x = inputs["x_arm"][0] * f.pattern_x
        y = inputs["y_arm"][0] * f.pattern_y
        mat = [inputs[n][0] for n in _MATERIAL_LOCAL]
        return x, y, np.hypot(x, y), inputs["initial_max_thrust"], mat

    def compute(self, inputs, outputs):
        _, _, ell, thrust, (rho_m, sigma, k) = self._values(inputs)
        D, mass, *_ = arm_tubes(thrust, ell, rho_m, sigma, k)
        outputs["arm_length"] = ell
        outputs["arm_diameter"] = D
        outputs["arms_mass"] = mass.sum()

    def compute_partials(self, inputs, partials):
        f = self.options["group"]
        x, y, ell, thrust, (rho_m, sigma, k) = self._values(inputs)
        D, mass, dD_df, dD_dl, dm_df, dm_dl = arm_tubes(thrust, ell, rho_m, sigma, k)
        for axis, coord, pat in (("x", x, f.pattern_x), ("y", y, f.pattern_y)):
            dl = coord * pat / ell  # dℓ/d(arm)
            partials["arm_length", f"{axis}_arm"] = dl.reshape(-1, 1)
            partials["arm_diameter", f"{axis}_arm"] = (dD_dl * dl).reshape(-1, 1)
            partials["arms_mass", f"{axis}_arm"] = float(np.sum(dm_dl * dl))
        partials["arm_diameter", "initial_max_thrust"] = dD_df
        partials["arms_mass", "initial_max_thrust"] = dm_df.reshape(1, -1)
        names = list(_MATERIAL_LOCAL)
        c = 1.0 - k**4
        # D ∝ (σ (1-k⁴))^(-1/3); mass ∝ ρ_m (1-k²) D²
        dD = {names[0]: 0.0 * D, names[1]: -D / (3 * sigma), names[2]: D * (4 * k**3) / (3 * c)}
        for n in names:
            partials["arm_diameter", n] = dD[n].reshape(-1, 1)
        a_ratio = -2 * k / (1 - k**2)
        partials["arms_mass", names[0]] = float(mass.sum() / rho_m)
        partials["arms_mass", names[1]] = float(np.sum(2 * mass * dD[names[1]] / D))
        partials["arms_mass", names[2]] = float(np.sum(mass * (a_ratio + 2 * dD[names[2]] / D)))


class ArmStructure(FastoadNames):
    """:class:`ArmStructureComp` under its FAST-OAD names, built from the scenario."""

    box_class = ArmStructureComp


def _tail_shares(su) -> dict:
    """Tail area share of the control surfaces on each tail (initial design)."""
    out = {t: 0.0 for t in _TAILS}
    for f in su.layout.surfaces:
        if f.parent_area_name in out:
            out[f.parent_area_name] += su.design[f.ratio_name] * f.size
    return out


def _battery_mass(drag, t):
    """m_bat = D R / (η e) (Hepperle 2012, eq 5 solved for the battery mass)."""
    return drag * t[CRUISE_RANGE] / (t[CRUISE_EFFICIENCY] * t[SPECIFIC_ENERGY])


def initial_airframe(su) -> dict:
    """Arm and tail wetted areas (m²), arm, tail structure and battery masses (kg) of the initial design."""
    d = su.design
    f = _vtol(su)
    spec, x, y = initial_specifications(su.layout, d, su.vehicle.flight.g)
    cols = list(f.columns)
    mat = [v for v, _, _ in ARM_MATERIAL.values()]
    D, mass, *_ = arm_tubes(spec[cols], np.hypot(x[cols], y[cols]), *mat)
    t = {k: v for k, (v, _, _) in TRADE.items()}
    ratios = _tail_shares(su)
    tails = sum(t[TAILS_AREAL_DENSITY] * (1 - ratios[s]) * d[s] for s in _TAILS)
    drag = cruise_drag(
        d[MTOW],
        su.vehicle.flight.g,
        d[SPEED],
        d[DENSITY],
        d[AREA],
        d[SPAN],
        su.calibration.cd0,
        d[OSWALD],
    )
    return {
        "arms_wet": float(np.sum(math.pi * D * np.hypot(x[cols], y[cols]))),
        "tails_wet": WETTED_RATIO * sum(d[s] for s in _TAILS),
        "arms_mass": float(mass.sum()),
        "tails_mass": float(tails),
        "battery": _battery_mass(drag, t),
    }


def mtow_terms(su) -> dict:
    """The constraint form's MTOW terms (name -> initial-design value, kg), in summation order.

    Effector masses, arms, tail structure, battery: the terms of
    :class:`~ftsizing.mdao.boxes.mass.MaximumTakeoffWeight` (the module notes).
    """
    i0 = initial_airframe(su)
    return {
        EFFECTORS_MASS: 0.0,
        ARMS_MASS: i0["arms_mass"],
        TAILS_MASS: i0["tails_mass"],
        BATTERY_MASS: i0["battery"],
    }


class AirframeTradeComp(LocalNames, om.ExplicitComponent):
    """C_D0 with the arms' and tails' drag, and the tail structure and battery masses.

    Options
    -------
    n_arms : int
        Number of rotor arms.
    cd0 : float
        The calibrated parasitic drag coefficient of the initial airframe.
    tail_shares : dict
        Per tail (``horizontal_tail_area``, ``vertical_tail_area``), the area share of
        its control surfaces (initial design).
    initial : dict
        :func:`initial_airframe` of the initial design (wetted areas and masses).
    defaults : dict
        Initial values of the inputs by local name.

    Inputs: ``arm_length`` and ``arm_diameter`` (m), the tail and wing areas (m**2),
    the cruise ``drag`` (N, from the nominal trim box) and the assumptions of
    :data:`TRADE`. Outputs: ``cd0``, ``tails_mass`` and ``battery_mass`` (kg). The
    MTOW they feed is closed by :class:`~ftsizing.mdao.boxes.mass.MaximumTakeoffWeightComp`
    with the terms of :func:`mtow_terms`.
    """

    def initialize(self):
        self.options.declare("n_arms", types=int, desc="number of rotor arms")
        self.options.declare("cd0", default=0.0, types=float, desc="calibrated parasitic drag coefficient")
        self.options.declare(
            "tail_shares", default={}, types=dict, desc="control-surface share of each tail's area"
        )
        self.options.declare(
            "initial", default={}, types=dict, desc="wetted areas and masses of the initial airframe"
        )
        self.declare_defaults()

    @classmethod
    def options_from_setup(cls, su, c):
        shares = _tail_shares(su)
        return {
            "n_arms": _vtol(su).size,
            "cd0": float(su.calibration.cd0),
            "tail_shares": {local: shares[name] for local, name in _TAILS_LOCAL.items()},
            "initial": initial_airframe(su),
        }

    def fastoad_names(self, key=None):
        return {
            **_TRADE_LOCAL,
            "arm_length": ARMS_LENGTH,
            "arm_diameter": ARMS_DIAMETER,
            **_TAILS_LOCAL,
            "wing_area": AREA,
            "drag": DRAG,
            "cd0": CD0,
            "tails_mass": TAILS_MASS,
            "battery_mass": BATTERY_MASS,
        }

    def setup(self):
        n = self.options["n_arms"]
        for local, name in _TRADE_LOCAL.items():
            val, units, desc = TRADE[name]
            self.add_input(local, val=val, units=units, desc=desc)
        self.add_input("arm_length", val=np.ones(n), units="m", desc="length of each rotor arm")
        self.add_input(
            "arm_diameter", val=np.full(n, 0.01), units="m", desc="outer diameter of each rotor arm tube"
        )
        for t in _TAILS_LOCAL:
            self.add_input(t, val=self.default(t, 0.0), units="m**2", desc="tail area")
        self.add_input(
            "wing_area", val=self.default("wing_area", 1.0), units="m**2", desc="wing reference area"
        )
        self.add_input("drag", val=1.0, units="N", desc="cruise drag (nominal trim)")
        self.add_output(
            "cd0",
            val=self.options["cd0"],
            units=None,
            desc="parasitic drag coefficient, arms and tails included",
        )
        self.add_output(
            "tails_mass", val=0.0, units="kg", desc="tail structure mass (control surfaces excluded)"
        )
        self.add_output("battery_mass", val=0.0, units="kg", desc="battery mass the cruise drag needs")

    def setup_partials(self):
        self.declare_partials(
            "cd0",
            [
                "skin_friction",
                "arms_form_factor",
                "tails_form_factor",
                "arm_length",
                "arm_diameter",
                *_TAILS_LOCAL,
                "wing_area",
            ],
        )
        self.declare_partials("tails_mass", ["tails_areal_density", *_TAILS_LOCAL])
        self.declare_partials(
            "battery_mass", ["cruise_range", "cruise_efficiency", "battery_specific_energy", "drag"]
        )

    def _terms(self, inputs):
        t = {name: inputs[local][0] for local, name in _TRADE_LOCAL.items()}
        ratios = self.options["tail_shares"]
        arms_wet = float(np.sum(math.pi * inputs["arm_diameter"] * inputs["arm_length"]))
        tails_wet = WETTED_RATIO * sum(inputs[s][0] for s in _TAILS_LOCAL)
        tails = sum(t[TAILS_AREAL_DENSITY] * (1 - ratios[s]) * inputs[s][0] for s in _TAILS_LOCAL)
        return t, ratios, arms_wet, tails_wet, tails

    def compute(self, inputs, outputs):
        i0 = self.options["initial"]
        t, _, arms_wet, tails_wet, tails = self._terms(inputs)
        cf = t[SKIN_FRICTION]
        ffa, fft = t[ARMS_FORM_FACTOR], t[TAILS_FORM_FACTOR]
        S = inputs["wing_area"][0]
        outputs["cd0"] = (
            self.options["cd0"]
            + cf * (ffa * (arms_wet - i0["arms_wet"]) + fft * (tails_wet - i0["tails_wet"])) / S
        )
        battery = _battery_mass(inputs["drag"][0], t)
        outputs["tails_mass"] = tails
        outputs["battery_mass"] = battery

    def compute_partials(self, inputs, partials):
        i0 = self.options["initial"]
        t, ratios, arms_wet, tails_wet, _ = self._terms(inputs)
        cf = t[SKIN_FRICTION]
        ffa, fft = t[ARMS_FORM_FACTOR], t[TAILS_FORM_FACTOR]
        S = inputs["wing_area"][0]
        da, dt = arms_wet - i0["arms_wet"], tails_wet - i0["tails_wet"]
        partials["cd0", "skin_friction"] = (ffa * da + fft * dt) / S
        partials["cd0", "arms_form_factor"] = cf * da / S
        partials["cd0", "tails_form_factor"] = cf * dt / S
        partials["cd0", "arm_length"] = (cf * ffa * math.pi * inputs["arm_diameter"] / S).reshape(1, -1)
        partials["cd0", "arm_diameter"] = (cf * ffa * math.pi * inputs["arm_length"] / S).reshape(1, -1)
        partials["cd0", "wing_area"] = -cf * (ffa * da + fft * dt) / S**2
        sigma_t = t[TAILS_AREAL_DENSITY]
        for s in _TAILS_LOCAL:
            partials["cd0", s] = cf * fft * WETTED_RATIO / S
            partials["tails_mass", s] = sigma_t * (1 - ratios[s])
        dsig = sum((1 - ratios[s]) * inputs[s][0] for s in _TAILS_LOCAL)
        partials["tails_mass", "tails_areal_density"] = dsig
        D = inputs["drag"][0]
        R, eta, e = (
            t[CRUISE_RANGE],
            t[CRUISE_EFFICIENCY],
            t[SPECIFIC_ENERGY],
        )
        mb = D * R / (eta * e)
        for name, val in (
            ("drag", mb / D),
            ("cruise_range", mb / R),
            ("cruise_efficiency", -mb / eta),
            ("battery_specific_energy", -mb / e),
        ):
            partials["battery_mass", name] = val


class AirframeTrade(FastoadNames):
    """:class:`AirframeTradeComp` under its FAST-OAD names, built from the scenario."""

    box_class = AirframeTradeComp
