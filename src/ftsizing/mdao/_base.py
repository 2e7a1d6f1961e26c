"""What the ftsizing OpenMDAO systems share: local variable names, their options, the set-up.

**Boxes** (the loop's components) use local variable names (``Bl``, ``mtow``,
``k_max``, ``<group>:initial_spec``) and take what they need as declared options
(the vehicle, the failure cases, k_cap, the index, ...; objects with
``recordable=False``), so that a box is built and tested from a vehicle alone.
Each box says which FAST-OAD name each local name stands for
(:meth:`LocalNames.fastoad_names`, at one flight condition's key,
:func:`~ftsizing.mdao.points.point_name`); a group adds it with
``promotes=box.promotes(key)``, OpenMDAO's ``(local, promoted)`` aliases. One
subgroup per condition promoting its boxes to that condition's names is the
multipoint model.

**Groups** take the scenario (option ``scenario``, the one a FAST-OAD
configuration sets) or an already resolved
:class:`~ftsizing.mdao.design.MdaoSetup` (keyword ``setup=...``), resolve it once
(:class:`ScenarioOptions`) and pass the boxes their options
(``Box.from_setup(su, c)``). A system of one flight condition also gets
``condition=c`` (the index of the setup's condition) or, as an option a FAST-OAD
configuration sets, ``condition: cruise`` (the condition's name); by default the
first (often the only) condition.
"""

from __future__ import annotations

import numpy as np

from ftsizing.controllability.indices.required_set import is_set_index, requiring, study_required_set
from ftsizing.controllability.indices.required_set_partials import required_set_mass_partial
from ftsizing.io.errors import InputError
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao.design import MdaoSetup, load_setup
from ftsizing.mdao.points import point_name
from ftsizing.mdao.variables import BL, BNL, LOWER, MODEL_DESC, MTOW, U0, UPPER
from ftsizing.model.vehicle import rigid_body_state_matrix

__all__ = [
    "MODEL_NAMES",
    "MTOW_DIFFERENCES",
    "FastoadNames",
    "LocalNames",
    "RequiredSetOption",
    "ScenarioOptions",
    "VehicleModelInputs",
    "check_pattern",
    "condition_required_set",
    "for_case",
    "hover_state_matrix",
    "point_vehicle",
    "vehicle_from_arrays",
]


class ScenarioOptions:
    """Mix-in for the groups: option ``scenario``, keyword ``setup``.

    ``setup`` is a constructor keyword kept as an attribute, not an OpenMDAO option:
    options that cannot be recorded are dropped when a problem is deep-copied (as
    FAST-OAD does to analyse it), attributes are not.
    """

    def __init__(self, *, setup: MdaoSetup | None = None, condition: int | str | None = None, **kwargs):
        if setup is not None and not isinstance(setup, MdaoSetup):
            raise InputError(f"expected an MdaoSetup, got {type(setup).__name__}", field="setup")
        self._ft_setup = setup
        if isinstance(condition, str):  # a name: the OpenMDAO option
            kwargs["condition"], condition = condition, None
        self._ft_condition = None if condition is None else int(condition)
        super().__init__(**kwargs)

    def _declare_scenario_options(self):
        self.options.declare(
            "scenario",
            default="paper_case_study",
            types=str,
            desc="scenario name or path whose mdao: section sets the study up",
        )
        self.options.declare(
            "condition",
            default=None,
            allow_none=True,
            types=str,
            desc="flight condition of a per-condition box (a name of the "
            "scenario's conditions:); default the first",
        )

    def initialize(self):
        self._declare_scenario_options()

    @property
    def su(self) -> MdaoSetup:
        """The resolved set-up (read from ``scenario`` on first use unless given)."""
        if self._ft_setup is None:
            self._ft_setup = load_setup(self.options["scenario"])
        return self._ft_setup

    @property
    def condition_index(self) -> int:
        """Index of this box's condition in the set-up's (keyword, else option by name, else 0)."""
        if self._ft_condition is not None:
            return self._ft_condition
        name = self.options["condition"] if "condition" in self.options else None
        if name is None:
            return 0
        names = self.su.condition_names
        if name not in names:
            raise InputError(
                f"unknown condition {name!r}; the scenario's conditions are {names}",
                source=self.su.study.source,
                field="condition",
            )
        return names.index(name)


class LocalNames:
    """Mix-in of a box with local variable names: their FAST-OAD names, the options it needs.

    A box declares its options in ``initialize`` (:meth:`declare_defaults` among
    them), names its variables locally and maps each local name to its FAST-OAD
    name in :meth:`fastoad_names`. :meth:`from_setup` builds the box from a
    resolved set-up, its inputs' initial values the set-up's initial design.
    """

    def fastoad_names(self, key: str | None = None) -> dict[str, str]:
        """Local name -> FAST-OAD name of every variable, at the condition ``key``.

        Parameters
        ----------
        key : str or None
            The condition's key (:func:`~ftsizing.mdao.points.condition_key`); None
            for the one-point names of the sizing paper's loop.

        Returns
        -------
        dict
            The aliases, in declaration order.
        """
        raise NotImplementedError

    def promotes(self, key: str | None = None) -> list[tuple[str, str]]:
        """The ``promotes=`` list that gives the box its FAST-OAD names at ``key``.

        Parameters
        ----------
        key : str or None
            As in :meth:`fastoad_names`.

        Returns
        -------
        list of (str, str)
            ``(local, FAST-OAD)`` pairs, OpenMDAO's promotion aliases.
        """
        return list(self.fastoad_names(key).items())

    @classmethod
    def options_from_setup(cls, su: MdaoSetup, c: int) -> dict:
        """The box's options for condition ``c`` of the set-up ``su`` (keyword arguments)."""
        raise NotImplementedError

    @classmethod
    def from_setup(cls, su: MdaoSetup, c: int = 0, **kwargs):
        """The box for condition ``c`` of ``su``, its inputs' initial values the initial design.

        Parameters
        ----------
        su : MdaoSetup
            The resolved set-up.
        c : int
            Index of the flight condition in ``su.conditions``.
        **kwargs
            Further options of the box.

        Returns
        -------
        LocalNames
            The box, not yet set up.
        """
        box = cls(**cls.options_from_setup(su, c), **kwargs)
        names = box.fastoad_names(su.keys[c])
        box.options["defaults"] = {k: su.design[n] for k, n in names.items() if n in su.design}
        return box

    def declare_defaults(self) -> None:
        """Declare the option ``defaults`` (local name -> initial value of an input)."""
        self.options.declare(
            "defaults",
            default={},
            types=dict,
            recordable=False,
            desc="local input name -> its initial value (the initial design); absent: a neutral value",
        )

    def default(self, name: str, fallback):
        """The initial value of the input ``name``: the option ``defaults``' or ``fallback``."""
        return self.options["defaults"].get(name, fallback)


#: Local names of the linear model's arrays (:class:`VehicleModelInputs`) -> FAST-OAD names.
MODEL_NAMES = {"Bl": BL, "Bnl": BNL, "lower": LOWER, "upper": UPPER, "u0": U0}


class VehicleModelInputs(LocalNames):
    """Mix-in of a box that reads the linear model the effectiveness box produces.

    Options ``vehicle`` (the template: names, linear/even pattern, flight
    condition of its model) and ``condition`` (the flight condition the box is at;
    None: the vehicle's own). Inputs ``Bl``, ``Bnl`` (6, m), ``lower``, ``upper``
    (m,) and ``u0`` (6,).
    """

    def declare_vehicle_options(self) -> None:
        """Declare the options ``vehicle`` and ``condition``."""
        self.options.declare(
            "vehicle", recordable=False, desc="the vehicle: effector names, linear/even pattern, limits"
        )
        self.options.declare(
            "condition",
            default=None,
            allow_none=True,
            recordable=False,
            desc="flight condition of the box (ftsizing.model.conditions.Condition); None: the vehicle's own",
        )

    def model_names(self, key: str | None) -> dict[str, str]:
        """The linear model's local names -> FAST-OAD names at the condition ``key``."""
        return {local: point_name(name, key) for local, name in MODEL_NAMES.items()}

    def add_vehicle_inputs(self) -> None:
        """Declare the inputs ``Bl``, ``Bnl``, ``lower``, ``upper``, ``u0``."""
        veh = self.options["vehicle"]
        for local, val in (
            ("Bl", np.zeros((6, veh.m))),
            ("Bnl", np.zeros((6, veh.m))),
            ("lower", veh.lower),
            ("upper", veh.upper),
            ("u0", veh.u0_full),
        ):
            self.add_input(local, val=val, units=None, desc=MODEL_DESC[MODEL_NAMES[local]])

    @property
    def point(self):
        """The box's flight condition (the vehicle's own when the option is None)."""
        from ftsizing.mdao.points import default_condition

        cond = self.options["condition"]
        return default_condition(self.options["vehicle"]) if cond is None else cond

    def vehicle_from_inputs(self, inputs, mass=None):
        """The vehicle at the box's condition with the model of the inputs (and mass).

        The inputs' linear/even pattern is checked on the first call only (the point
        a model is set up at); later calls mask the entries outside the pattern
        (:func:`vehicle_from_arrays`), so that no perturbation makes a box fail.
        """
        template = self.options["vehicle"]
        if not getattr(self, "_ft_pattern_checked", False):
            check_pattern(template, inputs["Bl"], inputs["Bnl"])
            self._ft_pattern_checked = True
        return vehicle_from_arrays(
            point_vehicle(template, self.point),
            inputs["Bl"],
            inputs["Bnl"],
            inputs["lower"],
            inputs["upper"],
            inputs["u0"],
            mass=mass,
        )


#: The partials in the required set's MTOW that are not analytic (the maximum over K, the
#: sizing): central differences, step 1e-4 of the MTOW (the solvers are accurate to ~1e-10).
MTOW_DIFFERENCES = {"method": "fd", "form": "central", "step": 1e-4, "step_calc": "rel"}


class RequiredSetOption:
    """Mix-in of a box that evaluates an index: option ``required_set``, in force in its calls.

    A set index (``required_set``) measures the set it is given; the box holds it as
    an option (the set of its flight condition, :func:`condition_required_set`) and
    puts it in force only around its own evaluations (:meth:`requirement_in_force`),
    so that nothing outside the box sees it. None (the default, and every ball
    index): nothing is put in force.

    A set that follows the mass (accelerations on X Y Z, thrust headroom:
    :attr:`~ftsizing.model.required_sets.RequiredSet.follows_mass`) is rebuilt at the
    box's input ``mtow`` (the loop's MTOW, :meth:`add_required_set_inputs`) at every
    evaluation, so that the requirement follows the design as the loop converges;
    ∂λ/∂MTOW is :meth:`required_set_mass_partials`. The moments given as angular
    accelerations stay at the model's inertia: the loop computes no inertia. A set
    given in N and N·m declares no ``mtow`` and stays as it is.
    """

    def declare_required_set_option(self) -> None:
        """Declare the option ``required_set`` (a RequiredSet, or None)."""
        self.options.declare(
            "required_set",
            default=None,
            allow_none=True,
            recordable=False,
            desc="the required set a set index measures (ftsizing.model.required_sets.RequiredSet; "
            "rebuilt at the input mtow when it follows the mass); None: none",
        )

    @property
    def set_follows_mtow(self) -> bool:
        """Whether the box's required set follows the mass (and the box reads ``mtow``)."""
        req = self.options["required_set"]
        return req is not None and req.follows_mass

    def required_set_names(self) -> dict[str, str]:
        """``{'mtow': MTOW}`` when the set follows the mass, else nothing (local -> FAST-OAD)."""
        return {"mtow": MTOW} if self.set_follows_mtow else {}

    def add_required_set_inputs(self) -> None:
        """Declare the input ``mtow`` (kg) when the set follows the mass."""
        if self.set_follows_mtow:
            mass = self.default("mtow", self.options["vehicle"].mass)
            desc = "maximum takeoff weight (the mass the required set is taken at)"
            self.add_input("mtow", val=mass, units="kg", desc=desc)

    def required_set_at(self, inputs=None):
        """The box's required set at the input ``mtow`` (the option itself without inputs).

        Parameters
        ----------
        inputs : Vector, optional
            The box's inputs.

        Returns
        -------
        RequiredSet or None
        """
        req = self.options["required_set"]
        if inputs is None or not self.set_follows_mtow:
            return req
        return req.at(float(np.asarray(inputs["mtow"]).reshape(-1)[0]))

    def requirement_in_force(self, inputs=None):
        """A context in which the box's required set is the one the ``required_set`` index reads.

        Parameters
        ----------
        inputs : Vector, optional
            The box's inputs: a set that follows the mass is taken at their ``mtow``.

        Returns
        -------
        contextlib.AbstractContextManager
            :func:`~ftsizing.controllability.indices.required_set.requiring` of
            :meth:`required_set_at`.
        """
        return requiring(self.required_set_at(inputs))

    def required_set_mass_partials(self, vehicle, inputs):
        """∂λ_j/∂MTOW of every failure case of the option ``cases``, model and u0 held.

        The set's part of the derivative (its extents scale with the mass,
        :func:`~ftsizing.controllability.indices.required_set_partials.required_set_mass_partial`);
        u0's dependence on MTOW reaches λ through the input ``u0``.

        Parameters
        ----------
        vehicle : Vehicle
            The current design at the box's condition.
        inputs : Vector
            The box's inputs (their ``mtow``).

        Returns
        -------
        ndarray (p, 1)
        """
        req = self.required_set_at(inputs)
        out = []
        for case in self.options["cases"]:
            fs = case.failed_system(for_case(vehicle, case))
            out.append(required_set_mass_partial(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, req))
        return np.array(out)[:, None]


def condition_required_set(su: MdaoSetup, c: int, index: str | None = None):
    """The required set the set-up's scenario asks at condition ``c``, for a set index.

    The scenario's ``required_set:`` section (its ``by_condition`` entry for a loop
    with ``conditions:``) on the initial design at that condition: accelerations are
    converted with the initial design's mass and inertia. The set keeps its rule, so
    that a box rebuilds it at its MTOW (:class:`RequiredSetOption`).

    Parameters
    ----------
    su : MdaoSetup
        The resolved set-up.
    c : int
        Index of the flight condition in ``su.conditions``.
    index : str, optional
        The index the box evaluates (default: the loop's, ``su.index``).

    Returns
    -------
    RequiredSet or None
        None when the index is not a set index or the scenario has no section.
    """
    if not is_set_index(su.index if index is None else index):
        return None
    cond = su.conditions[c]
    return study_required_set(su.study, point_vehicle(su.vehicle, cond), cond.name if su.multipoint else None)


class FastoadNames(ScenarioOptions, om.Group):
    """A box under its FAST-OAD names: what FAST-OAD registers, and a box used alone.

    The group builds its box from the scenario (``box_class.from_setup``) and
    promotes the box's local names under their FAST-OAD names at the group's
    condition; a subclass sets ``box_class`` (and may add boxes, :meth:`boxes`).
    """

    box_class: type | None = None

    def boxes(self, c: int) -> list:
        """(name, box) pairs of condition ``c``: the ``box_class`` box alone."""
        return [("box", self.box_class.from_setup(self.su, c))]

    def setup(self):
        c = self.condition_index
        for name, box in self.boxes(c):
            self.add_subsystem(name, box, promotes=box.promotes(self.su.keys[c]))


def point_vehicle(vehicle, condition):
    """``vehicle`` flown at ``condition``: its authority axes, speed and density.

    The state matrix stays the model's own, except in hover when the model is not a
    hover model: there A is the hover kinematics (u̇ = -g θ, v̇ = g φ, φ̇ = p, θ̇ = q,
    ψ̇ = r; no aerodynamic damping at speed 0), the model of Du et al.'s hexacopters.
    At another speed than the model's, A is the model's (an approximation: only the
    2/u_b0 effort term of eq 17-18 follows the condition's speed). The vehicle itself
    is returned when nothing changes (the one-point loop).
    """
    from dataclasses import replace

    fc = vehicle.flight
    axes = tuple(condition.axes or vehicle.authority_axes)
    rho = fc.air_density if condition.air_density is None else condition.air_density
    if axes == tuple(vehicle.authority_axes) and condition.speed == fc.u_b0 and rho == fc.air_density:
        return vehicle
    changes = {"authority_axes": axes, "flight": replace(fc, u_b0=condition.speed, air_density=rho)}
    if condition.is_hover and fc.u_b0 != 0:
        changes["A"] = hover_state_matrix(fc.g)
    return replace(vehicle, **changes)


def hover_state_matrix(g: float) -> np.ndarray:
    """9-state hover model (u v w p q r φ θ ψ): u̇ = -g θ, v̇ = g φ and the kinematics."""
    return rigid_body_state_matrix(0.0, g)


def vehicle_from_arrays(template, Bl_full, Bnl_full, lower, upper, u0_full, mass=None):
    """``template`` with the effectiveness, limits, nominal effort (and mass) given as arrays.

    The even-term pattern of every effector is the template's (checked once, by
    :func:`check_pattern`, on the first evaluation of a component): an effector's
    derivative on an axis is read from ``Bl_full`` where the template's effect is
    linear and from ``Bnl_full`` where it is even; the other entries are ignored.
    A perturbation of an entry outside the pattern (a finite-difference step, an
    optimiser's move) therefore leaves the vehicle unchanged, with zero derivative,
    instead of failing inside ``compute``.
    """
    from dataclasses import replace

    Bl_full = np.asarray(Bl_full, dtype=float).reshape(6, template.m)
    Bnl_full = np.asarray(Bnl_full, dtype=float).reshape(6, template.m)
    effs = []
    for i, e in enumerate(template.effectors):
        effs.append(
            replace(
                e,
                derivatives=np.where(e.even_mask, Bnl_full[:, i], Bl_full[:, i]),
                lower=float(lower[i]),
                upper=float(upper[i]),
            )
        )
    changes = {"effectors": tuple(effs), "u0_full": np.asarray(u0_full, dtype=float).reshape(6)}
    if mass is not None:
        changes["mass"] = float(np.asarray(mass).reshape(-1)[0])
    return replace(template, **changes)


def check_pattern(template, Bl_full, Bnl_full) -> None:
    """Raise :class:`InputError` unless B_l / B_nl follow ``template``'s linear/even pattern.

    ``Bnl_full`` must be zero wherever the template's effect is linear, and
    ``Bl_full`` where it is even.
    """
    Bl_full = np.asarray(Bl_full, dtype=float).reshape(6, template.m)
    Bnl_full = np.asarray(Bnl_full, dtype=float).reshape(6, template.m)
    for i, e in enumerate(template.effectors):
        mask = e.even_mask
        if np.any(Bl_full[mask, i]) or np.any(Bnl_full[~mask, i]):
            raise InputError(
                f"{e.name}: linear/even pattern differs from {template.name}'s", field="effectiveness"
            )


def for_case(vehicle, case):
    """``vehicle`` with each locked effector's limits widened to hold its lock position, if needed.

    The concrete failure cases are checked against the scenario's limits when it is
    loaded. A perturbation of the limits in a box's inputs (a finite-difference step on
    an upper limit at which a surface is locked) must not make the box fail: a locked
    effector is not live in the failed system (eq 13-16), so its own limits enter
    nothing but that check, and widening them changes no result.
    """
    from dataclasses import replace

    effs = list(vehicle.effectors)
    changed = False
    for f in case.failures:
        if f.mode != "lock" or f.position is None:
            continue
        i = vehicle.index(f.effector)
        e = effs[i]
        if not e.lower <= f.position <= e.upper:
            effs[i] = replace(e, lower=min(e.lower, f.position), upper=max(e.upper, f.position))
            changed = True
    return replace(vehicle, effectors=tuple(effs)) if changed else vehicle
