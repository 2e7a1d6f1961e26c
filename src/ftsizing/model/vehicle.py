"""Vehicles: effectors, mass properties, flight condition, linear model.

A vehicle is read from a YAML file in ``models/`` (or any path) and validated on
load: every field has its unit in its name (``limits_deg``, ``u_b0_m_s``) and is
converted once to SI. What the rest of ftsizing sees is numpy arrays:

``Bl``, ``Bnl``
    The linear and even-term ("drag", ``|δ|``) parts of the control
    effectiveness on the vehicle's authority axes, eq 40-42 of the sizing paper
    (Pollet et al. 2023): ``u = Bl δ + Bnl |δ|``.
``Bl_full``, ``Bnl_full``
    The same on all six axes X Y Z L M N (eq 4).
``A``, ``B``
    The 9-state model (u v w p q r φ θ ψ) of eq 10/81 and the control matrix of
    eq 82, ``B = [J⁻¹; 0]``.
``u0``
    The nominal effort the effectors must supply at equilibrium (eq 11).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import FieldError, StrictModel
from ftsizing.model.effector_dynamics import EffectorDynamics, EffectorDynamicsSpec

__all__ = [
    "AXES",
    "STATES",
    "Effector",
    "FlightCondition",
    "Vehicle",
    "axis_indices",
    "axis_rows",
    "rigid_body_state_matrix",
]

AXES = ("X", "Y", "Z", "L", "M", "N")
LONGITUDINAL = ("X", "Z", "M")
LATERAL = ("Y", "L", "N")
FULL = AXES
_AXIS_SETS = {
    "longitudinal": LONGITUDINAL,
    "lon": LONGITUDINAL,
    "lateral": LATERAL,
    "lat": LATERAL,
    "full": FULL,
    "6d": FULL,
}
STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")
_FORCE_AXES = ("X", "Y", "Z")


def axis_indices(axes: Sequence[str], *, source: str | None = None, field: str = "axes") -> list[int]:
    """Row indices of ``axes`` in X Y Z L M N; unknown names raise InputError."""
    out = []
    for name in axes:
        if name not in AXES:
            raise InputError(
                f"unknown axis {name!r}; expected one of {', '.join(AXES)}", source=source, field=field
            )
        out.append(AXES.index(name))
    if len(set(out)) != len(out):
        raise InputError(f"axes repeat: {list(axes)}", source=source, field=field)
    return out


def axis_rows(axes: str | Sequence[str]) -> list[int]:
    """Rows of X Y Z L M N for ``'longitudinal'``, ``'lateral'``, ``'full'`` or axis names."""
    names = _AXIS_SETS.get(axes.lower(), None) if isinstance(axes, str) else tuple(axes)
    if names is None:
        raise InputError(
            f"unknown axis set {axes!r}; expected longitudinal, lateral, full or a list of X Y Z L M N",
            field="axes",
        )
    bad = [a for a in names if a not in AXES]
    if bad or len(set(names)) != len(names):
        raise InputError(f"expected distinct axes among X Y Z L M N, got {list(names)}", field="axes")
    return [AXES.index(a) for a in names]


# --------------------------------------------------------------------------- model
@dataclass(frozen=True)
class Effector:
    """One control effector.

    Attributes
    ----------
    name : str
        Identifier used in failure strings (``rho1``, ``tau_p``).
    kind : {'surface', 'rotor'}
        Surfaces have even (drag) terms and may lock in place.
    lower, upper : float
        Input limits in SI (rad for surfaces; thrust setting, N or rad/s for rotors).
    derivatives : ndarray, shape (6,)
        Control derivatives on X Y Z L M N per unit input (N/rad, N·m/rad, ...).
    even : tuple of str
        Axes on which the effect is even in the input, ``d·|δ|`` (eq 33).
    unit : str
        The unit people use for this input (``deg``, ``rpm``, ``N``, ``-``); used
        for display and for failure strings.
    partner : str or None
        Symmetric partner (left/right aileron); not resized when this one fails.
    label : str
        Pretty name (``ρ1``).
    basis : dict
        Optional physical basis for sizing (area, max thrust, position, spin).
    dynamics : EffectorDynamics
        Rate limit, lag and delay of the effector (default: ideal), read by the
        closed loop of :mod:`ftsizing.dynamics` only.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 33 (the linear and even terms of each effector's column)
    and eq 34-37.

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> aileron = veh.effector("rho1")
    >>> aileron.kind, round(aileron.upper, 4)  # limits in SI: +25 deg
    ('surface', 0.4363)
    """

    name: str
    kind: Literal["surface", "rotor"]
    lower: float
    upper: float
    derivatives: np.ndarray
    even: tuple[str, ...] = ()
    unit: str = "-"
    partner: str | None = None
    label: str = ""
    basis: dict = field(default_factory=dict)
    dynamics: EffectorDynamics = field(default_factory=EffectorDynamics)

    @property
    def even_mask(self) -> np.ndarray:
        """Boolean mask over X Y Z L M N of the even-term axes."""
        return np.array([ax in self.even for ax in AXES])

    @property
    def bl(self) -> np.ndarray:
        """Linear part of the derivatives on the six axes."""
        return np.where(self.even_mask, 0.0, self.derivatives)

    @property
    def bnl(self) -> np.ndarray:
        """Even-term part of the derivatives on the six axes."""
        return np.where(self.even_mask, self.derivatives, 0.0)

    def to_display(self, value: float) -> float:
        """Convert an SI input value to this effector's display unit.

        Parameters
        ----------
        value : float
            An input value in SI (rad, thrust setting, rad/s).

        Returns
        -------
        float
            The value in the effector's display unit (degrees, rpm, or SI unchanged).
        """
        return math.degrees(value) if self.unit == "deg" else _from_si(value, self.unit)

    def from_display(self, value: float) -> float:
        """Convert a value in this effector's display unit to SI.

        Parameters
        ----------
        value : float
            A value in the effector's display unit (degrees, rpm, or SI).

        Returns
        -------
        float
            The value in SI.
        """
        return math.radians(value) if self.unit == "deg" else _to_si(value, self.unit)

    def scaled(self, k: float) -> Effector:
        """The same effector with its effectiveness multiplied by ``k`` (eq 49).

        Parameters
        ----------
        k : float
            Sizing factor of this effector.

        Returns
        -------
        Effector
            A copy whose six derivatives are ``k`` times these.
        """
        return replace(self, derivatives=self.derivatives * k)


def _to_si(value: float, unit: str) -> float:
    return value * (2 * math.pi / 60) if unit == "rpm" else value


def _from_si(value: float, unit: str) -> float:
    return value / (2 * math.pi / 60) if unit == "rpm" else value


@dataclass(frozen=True)
class FlightCondition:
    """Reference flight condition (steady, straight, level; eq 6).

    Attributes
    ----------
    u_b0 : float
        Airspeed along the body x axis, m/s (0: hover).
    air_density : float
        kg/m^3.
    theta0 : float
        Pitch angle of the trim, rad.
    g : float
        Gravity, m/s^2.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 6 (the steady, straight and level reference) and eq 10
    (``u_b0``, ``theta0``).

    Examples
    --------
    >>> import ftsizing as fts
    >>> fts.FlightCondition(u_b0=16.0).air_density
    1.225
    """

    u_b0: float
    air_density: float = 1.225
    theta0: float = 0.0
    g: float = 9.80665


@dataclass(frozen=True)
class Vehicle:
    """An over-actuated aircraft and its linear model about a reference condition.

    Build it with :func:`load_vehicle`. All arrays are SI. Use :meth:`subset`,
    :meth:`scaled` and :meth:`with_u0` to derive variants; the vehicle itself is
    immutable.

    Attributes
    ----------
    name : str
        The name scenarios and results know the vehicle by.
    effectors : tuple of Effector
        In the order of B's columns.
    mass : float
        kg.
    inertia : (3, 3) ndarray
        About the body axes, kg m^2.
    flight : FlightCondition
        The reference condition of the linear model.
    A : (9, 9) ndarray
        State matrix, states u v w p q r phi theta psi (eq 10).
    authority_axes : tuple of str
        The axes (of X Y Z L M N) the authority index is measured on.
    u0_full : (6,) ndarray
        The effort to hold on all six axes (u0 is its authority-axes part).
    description, source : str
        What the model is and where its numbers come from.
    extras : dict
        Further fields of the model file.
    design : Configuration or None
        The configuration the vehicle was estimated from (None: given by its derivatives).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 10-12 (the linear model) and eq 40 (``Bl``, ``Bnl``).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> veh.Bl.shape, veh.names[:3]
    ((4, 10), ('rho1', 'rho2', 'eta1'))
    >>> veh.without(["tau1", "tau2", "tau3", "tau4"]).m
    6
    """

    name: str
    effectors: tuple[Effector, ...]
    mass: float
    inertia: np.ndarray
    flight: FlightCondition
    A: np.ndarray
    authority_axes: tuple[str, ...]
    u0_full: np.ndarray
    description: str = ""
    source: str | None = None
    extras: dict = field(default_factory=dict)
    #: The configuration (:class:`ftsizing.model.configuration.Configuration`) this vehicle was
    #: estimated from, or None for a vehicle given by its derivatives (the calibrated route).
    design: Any = None

    # -- basic views -------------------------------------------------------
    @property
    def m(self) -> int:
        """Number of effectors."""
        return len(self.effectors)

    @property
    def n(self) -> int:
        """Number of authority axes."""
        return len(self.authority_axes)

    def _memo(self, key, build):
        """A derived value computed once per (immutable) vehicle, kept in the instance dict."""
        memo = self.__dict__.get("_memo_")
        if memo is None:
            memo = {}
            object.__setattr__(self, "_memo_", memo)
        if key not in memo:
            memo[key] = build()
        return memo[key]

    def readonly(self, name: str) -> np.ndarray:
        """The array property ``name`` (``"Bl"``, ``"u0"``, ...) itself, read-only, uncopied.

        The properties return copies, which the caller may change; hot paths that only
        read (a failed system's slices, an effort) take the memoised array instead.

        Parameters
        ----------
        name : str
            Name of an array property of the vehicle.

        Returns
        -------
        numpy.ndarray
            The memoised array, flagged read-only.
        """
        memo = self.__dict__.get("_memo_")
        if memo is None or name not in memo:
            getattr(self, name)
            memo = self.__dict__["_memo_"]
        a = memo[name]
        a.flags.writeable = False
        return a

    @property
    def names(self) -> tuple[str, ...]:
        return self._memo("names", lambda: tuple(e.name for e in self.effectors))

    @property
    def labels(self) -> tuple[str, ...]:
        return tuple(e.label or e.name for e in self.effectors)

    @property
    def axis_rows(self) -> list[int]:
        return list(self._memo("axis_rows", lambda: axis_indices(self.authority_axes)))

    def index(self, name: str) -> int:
        """Column of effector ``name``; unknown names raise InputError.

        Parameters
        ----------
        name : str
            Effector name.

        Returns
        -------
        int
            Its column in ``Bl``, ``Bnl``, ``lower``, ``upper``.

        Raises
        ------
        InputError
            When the vehicle has no effector ``name`` (field ``effector``).
        """
        columns = self._memo("columns", lambda: {n: i for i, n in reversed(list(enumerate(self.names)))})
        column = columns.get(name)
        if column is not None:
            return column
        try:
            return self.names.index(name)
        except ValueError:
            raise InputError(
                f"unknown effector {name!r}; {self.name} has {', '.join(self.names)}",
                source=self.source,
                field="effector",
            ) from None

    def effector(self, name: str) -> Effector:
        """The effector called ``name``.

        Parameters
        ----------
        name : str
            Effector name; unknown names raise InputError, as in :meth:`index`.

        Returns
        -------
        Effector
        """
        return self.effectors[self.index(name)]

    @property
    def lower(self) -> np.ndarray:
        return self._memo("lower", lambda: np.array([e.lower for e in self.effectors])).copy()

    @property
    def upper(self) -> np.ndarray:
        return self._memo("upper", lambda: np.array([e.upper for e in self.effectors])).copy()

    @property
    def is_surface(self) -> np.ndarray:
        return np.array([e.kind == "surface" for e in self.effectors])

    @property
    def Bl_full(self) -> np.ndarray:
        """Linear effectiveness, shape (6, m), rows X Y Z L M N."""
        return self._memo(
            "Bl_full",
            lambda: np.column_stack([e.bl for e in self.effectors]) if self.effectors else np.zeros((6, 0)),
        ).copy()

    @property
    def Bnl_full(self) -> np.ndarray:
        """Even-term effectiveness, shape (6, m)."""
        return self._memo(
            "Bnl_full",
            lambda: np.column_stack([e.bnl for e in self.effectors]) if self.effectors else np.zeros((6, 0)),
        ).copy()

    @property
    def Bf_full(self) -> np.ndarray:
        """All derivatives, linear and even, shape (6, m): eq 83's matrix."""
        return self._memo("Bf_full", lambda: self.Bl_full + self.Bnl_full).copy()

    @property
    def Bl(self) -> np.ndarray:
        """Linear effectiveness on the authority axes, shape (n, m) (eq 41)."""
        return self._memo("Bl", lambda: self.Bl_full[self.axis_rows]).copy()

    @property
    def Bnl(self) -> np.ndarray:
        """Even-term effectiveness on the authority axes, shape (n, m) (eq 42)."""
        return self._memo("Bnl", lambda: self.Bnl_full[self.axis_rows]).copy()

    @property
    def u0(self) -> np.ndarray:
        """Nominal effort on the authority axes."""
        return self._memo("u0", lambda: self.u0_full[self.axis_rows]).copy()

    @property
    def B(self) -> np.ndarray:
        """Control matrix of the 9-state model, ``[J⁻¹; 0]`` (eq 82)."""
        J = np.zeros((6, 6))
        J[:3, :3] = self.mass * np.eye(3)
        J[3:, 3:] = self.inertia
        return np.vstack([np.linalg.inv(J), np.zeros((3, 6))])

    def effort(self, delta: np.ndarray, *, full: bool = False) -> np.ndarray:
        """Effort ``Bl δ + Bnl |δ|`` (eq 40) on the authority axes (or all six).

        Parameters
        ----------
        delta : array_like, shape (m,)
            Inputs, SI.
        full : bool
            All six axes X Y Z L M N instead of the authority axes.

        Returns
        -------
        numpy.ndarray, shape (n,) or (6,)
        """
        delta = np.asarray(delta, dtype=float)
        Bl, Bnl = ("Bl_full", "Bnl_full") if full else ("Bl", "Bnl")
        return self.readonly(Bl) @ delta + self.readonly(Bnl) @ np.abs(delta)

    # -- variants ----------------------------------------------------------
    def subset(self, names: Sequence[str], *, name: str | None = None) -> Vehicle:
        """The vehicle with only the effectors ``names`` (in vehicle order).

        Parameters
        ----------
        names : sequence of str
            Effectors to keep; unknown names raise InputError.
        name : str, optional
            Name of the new vehicle (default: this one's).

        Returns
        -------
        Vehicle
        """
        keep = {self.index(n) for n in names}
        effs = tuple(e for i, e in enumerate(self.effectors) if i in keep)
        return replace(self, effectors=effs, name=name or self.name)

    def without(self, names: Sequence[str]) -> Vehicle:
        """The vehicle without the effectors ``names``.

        Parameters
        ----------
        names : sequence of str
            Effectors to drop; unknown names raise InputError.

        Returns
        -------
        Vehicle
        """
        drop = {self.index(n) for n in names}
        return self.subset([e.name for i, e in enumerate(self.effectors) if i not in drop])

    def scaled(self, K: Sequence[float] | dict) -> Vehicle:
        """The vehicle resized by sizing factors ``K`` (eq 49, ``B̃f = Bf K``).

        Parameters
        ----------
        K : sequence of float, shape (m,), or dict of str to float
            Positive finite sizing factors, in column order or by effector name (1 for
            effectors a dict leaves out).

        Returns
        -------
        Vehicle

        Raises
        ------
        InputError
            Unknown names, a wrong count, or factors that are not positive and finite (field ``K``).
        """
        if isinstance(K, dict):
            unknown = set(K) - set(self.names)
            if unknown:
                raise InputError(f"unknown effectors {sorted(unknown)}", field="K")
            K = [K.get(n, 1.0) for n in self.names]
        try:
            K = np.asarray(K, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"expected {self.m} sizing factors, got {K!r}", field="K") from None
        if K.shape != (self.m,) or not np.all(np.isfinite(K)) or np.any(K <= 0):
            raise InputError(f"expected {self.m} positive finite sizing factors, got {K!r}", field="K")
        return replace(self, effectors=tuple(e.scaled(k) for e, k in zip(self.effectors, K)))

    def with_axes(self, axes: Sequence[str]) -> Vehicle:
        """The vehicle with other authority axes (the rows the indices use).

        Parameters
        ----------
        axes : sequence of str
            Axis names among X Y Z L M N, e.g. ``["X", "Z", "M"]``.

        Returns
        -------
        Vehicle
        """
        axis_indices(axes, field="authority_axes")
        return replace(self, authority_axes=tuple(axes))

    def with_u0(self, u0_full: np.ndarray) -> Vehicle:
        """The vehicle with the nominal effort ``u0_full`` on X Y Z L M N.

        Parameters
        ----------
        u0_full : array_like, shape (6,)
            Nominal effort on the six axes, SI (N, N m).

        Returns
        -------
        Vehicle
        """
        from ftsizing.io.checks import as_vector

        return replace(self, u0_full=as_vector(u0_full, 6, "u0_full"))

    def __repr__(self) -> str:  # numpy arrays make the dataclass repr unreadable
        return (
            f"Vehicle({self.name!r}, m={self.m}, axes={list(self.authority_axes)}, "
            f"effectors={list(self.names)})"
        )


# ------------------------------------------------------------ file schema (pydantic)
def _finite(v: float) -> float:
    if not math.isfinite(v):
        raise ValueError(f"must be a finite number, got {v}")
    return v


class _EffectorSpec(StrictModel):
    """One control effector: a surface (deflection) or a rotor (thrust setting, thrust or speed).

    Give exactly one of ``limits_deg``, ``limits_rpm``, ``limits_N``, ``limits``; the
    unit of the limits is the unit of the derivatives' denominator and of failure
    positions (``rho1:lock@+25deg``).
    """

    name: str = Field(
        pattern=r"^[A-Za-z_][A-Za-z0-9_]*$",
        description="identifier used in failure strings and scenario fields",
    )
    label: str = Field("", description="pretty name for tables and figures (ρ1, τp)")
    kind: Literal["surface", "rotor"] = Field(
        description="surfaces may lock in place and carry even (drag) terms"
    )
    limits_deg: tuple[float, float] | None = Field(None, description="[lower, upper] deflection, deg")
    limits_rpm: tuple[float, float] | None = Field(None, description="[lower, upper] speed, rpm")
    limits_N: tuple[float, float] | None = Field(None, description="[lower, upper] thrust, N")
    limits: tuple[float, float] | None = Field(
        None, description="[lower, upper], dimensionless (a thrust setting, usually [0, 1])"
    )
    derivatives: dict[str, float] = Field(
        description="effect per unit input on the axes X Y Z L M N (N or N·m per rad for "
        "surfaces, per unit of the limits for rotors); axes left out are 0. Body "
        "axes: X forward, Y right, Z down, so rotor thrust is negative on Z (Du's "
        "hexacopters: -1 N/N); the sizing paper's hybrid (eq 83) writes VTOL thrust "
        "as +Z. Keep one convention in a model: u0 and the derivatives must agree"
    )
    even: list[str] = Field([], description="axes on which the effect is d·|δ| (drag, eq 33)")
    partner: str | None = Field(
        None, description="symmetric partner (left/right aileron), not resized when this one fails"
    )
    basis: dict[str, Any] = Field(
        {},
        description="physical basis for sizing: role (forward/vtol), max_thrust_N, x_m, y_m "
        "(body axes, m) or azimuth_deg and arm_m, spin (+1/-1), area_m2. max_thrust_N, "
        "area_m2 and arm_m are > 0; a position must agree with the moment derivatives "
        "(r x F across the thrust, within 2 % of |r| |F|)",
    )
    dynamics: EffectorDynamicsSpec | None = Field(
        None, description="rate limit, lag and delay (ftsizing.model.effector_dynamics); omitted: ideal"
    )

    @model_validator(mode="after")
    def _one_limit(self):
        keys = ("limits_deg", "limits_rpm", "limits_N", "limits")
        given = [k for k in keys if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of {', '.join(keys)}; got {given or 'none'}")
        lo, hi = getattr(self, given[0])
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise ValueError(f"{given[0]} must be finite, got [{lo}, {hi}]")
        if not lo < hi:
            raise ValueError(f"{given[0]}: expected lower < upper, got [{lo}, {hi}]")
        wrong = {"surface": ("limits_N", "limits_rpm"), "rotor": ("limits_deg",)}[self.kind]
        if given[0] in wrong:
            expected = (
                "limits_deg (a deflection)"
                if self.kind == "surface"
                else "limits_N, limits_rpm or limits (a thrust setting)"
            )
            raise FieldError(
                given[0],
                f"a {self.kind}'s limits are not given in "
                f"{given[0].removeprefix('limits_')}; expected {expected}",
            )
        return self

    @model_validator(mode="after")
    def _physical_basis(self):
        _check_basis(self.basis)
        _check_moment_arm(self.derivatives, self.basis)
        return self

    @field_validator("derivatives")
    @classmethod
    def _axes(cls, v):
        for ax, val in v.items():
            if ax not in AXES:
                raise ValueError(f"unknown axis {ax!r}; expected one of {', '.join(AXES)}")
            _finite(val)
        return v

    @field_validator("even")
    @classmethod
    def _even_axes(cls, v):
        for ax in v:
            if ax not in AXES:
                raise ValueError(f"unknown axis {ax!r}; expected one of {', '.join(AXES)}")
        return v

    def unit_and_limits(self) -> tuple[str, float, float]:
        if self.limits_deg is not None:
            return "deg", math.radians(self.limits_deg[0]), math.radians(self.limits_deg[1])
        if self.limits_rpm is not None:
            return "rpm", _to_si(self.limits_rpm[0], "rpm"), _to_si(self.limits_rpm[1], "rpm")
        if self.limits_N is not None:
            return "N", *self.limits_N
        return "-", *self.limits


#: ``basis`` entries that are positive (a thrust, an area, an arm length) and those that
#: are signed numbers (a position, an azimuth).
_BASIS_POSITIVE = ("max_thrust_N", "area_m2", "arm_m")
_BASIS_SIGNED = ("x_m", "y_m", "z_m", "azimuth_deg", "trim")
#: Tolerance of :func:`_check_moment_arm`, relative to |r| |F|: the bundled models,
#: derivatives rounded to 3 digits, agree with their positions within 0.2 %.
MOMENT_ARM_RTOL = 0.02


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _check_basis(basis: dict) -> None:
    """Numbers where the basis holds numbers, positive where physics says so, spin ±1."""
    for key in (*_BASIS_POSITIVE, *_BASIS_SIGNED):
        if key in basis and not _is_number(basis[key]):
            raise FieldError(f"basis.{key}", f"expected a finite number, got {basis[key]!r}")
    for key in _BASIS_POSITIVE:
        if key in basis and not basis[key] > 0:
            what = "an arm length" if key == "arm_m" else key.rsplit("_", 1)[0].replace("_", " ")
            raise FieldError(f"basis.{key}", f"expected > 0 ({what} is positive), got {basis[key]!r}")
    if "spin" in basis and (not _is_number(basis["spin"]) or basis["spin"] not in (1, -1)):
        raise FieldError("basis.spin", f"expected +1 or -1, got {basis['spin']!r}")
    if "azimuth_deg" in basis and ("x_m" in basis or "y_m" in basis):
        raise FieldError("basis", "give x_m/y_m or azimuth_deg (with arm_m), not both")


def _basis_position(basis: dict) -> np.ndarray | None:
    """The rotor's (x, y, z), m, from ``x_m``/``y_m``/``z_m`` or ``azimuth_deg`` and ``arm_m``."""
    if "x_m" in basis or "y_m" in basis:
        return np.array([float(basis.get(k, 0.0)) for k in ("x_m", "y_m", "z_m")])
    if "azimuth_deg" in basis and "arm_m" in basis:
        az = math.radians(basis["azimuth_deg"])
        return float(basis["arm_m"]) * np.array([math.cos(az), math.sin(az), 0.0])
    return None


def _check_moment_arm(derivatives: dict, basis: dict) -> None:
    """Refuse derivatives whose moment contradicts the position given in ``basis``.

    A force F applied at r has the moment r × F (eq 34-35 of the sizing paper); a
    rotor adds its reactive torque along F (eq 36). The moment's part across F,
    M⊥ = M − (M·F̂) F̂, is therefore r × F. Each component of M⊥ must match
    r × F in magnitude within :data:`MOMENT_ARM_RTOL` × |r| |F|. Signs are not
    compared: the sizing paper's hybrid (eq 83) writes its VTOL thrust as +Z
    with the moments of a thrust along −Z.
    """
    r = _basis_position(basis)
    if r is None:
        return
    F = np.array([derivatives.get(ax, 0.0) for ax in _FORCE_AXES], dtype=float)
    M = np.array([derivatives.get(ax, 0.0) for ax in AXES[3:]], dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):  # huge values: _check_range refuses them
        scale = float(np.linalg.norm(r) * np.linalg.norm(F))
        if scale == 0.0 or not math.isfinite(scale):
            return
        f = F / np.linalg.norm(F)
        across = M - (M @ f) * f
        gap = np.abs(np.abs(across) - np.abs(np.cross(r, F)))
    if not np.all(np.isfinite(gap)) or np.all(gap <= MOMENT_ARM_RTOL * scale):
        return
    expected = np.cross(r, F)
    k = int(np.argmax(gap))
    raise FieldError(
        f"derivatives.{AXES[3 + k]}",
        f"{AXES[3 + k]} = {M[k]:.4g} contradicts the basis position (x, y, z) = "
        f"({r[0]:.4g}, {r[1]:.4g}, {r[2]:.4g}) m: a force (X, Y, Z) = ({F[0]:.4g}, {F[1]:.4g}, "
        f"{F[2]:.4g}) there has the moment r x F with |{AXES[3 + k]}| = {abs(expected[k]):.4g} "
        f"(tolerance {MOMENT_ARM_RTOL:g} |r| |F| = {MOMENT_ARM_RTOL * scale:.3g}); correct the "
        "derivatives or the position",
    )


class _InertiaSpec(StrictModel):
    """Moments of inertia about the body axes, kg·m²."""

    Ixx: float = Field(gt=0)
    Iyy: float = Field(gt=0)
    Izz: float = Field(gt=0)
    Ixz: float = 0.0


class _FlightSpec(StrictModel):
    """The flight condition of the linear model."""

    u_b0_m_s: float = Field(ge=0, description="airspeed, m/s (0: hover)")
    air_density_kg_m3: float = Field(1.225, gt=0)
    theta0_deg: float = Field(0.0, description="pitch attitude, deg")
    g_m_s2: float = Field(9.80665, gt=0)


class _NominalEffort(StrictModel):
    """How u0 is obtained.

    ``cruise_drag``: X = ½ ρ S u_b0² C_D0 (the sizing paper's supplemental script);
    ``weight``: Z = -m g (hover, thrust along -z); ``explicit``: given per axis.
    """

    method: Literal["cruise_drag", "weight", "explicit", "zero"]
    wing_area_m2: float | None = Field(None, gt=0)
    cd0: float | None = Field(None, ge=0)
    efforts: dict[str, float] = {}

    @model_validator(mode="after")
    def _needs(self):
        if self.method == "cruise_drag" and (self.wing_area_m2 is None or self.cd0 is None):
            raise ValueError("method cruise_drag needs wing_area_m2 and cd0")
        for ax, val in self.efforts.items():
            if ax not in AXES:
                raise FieldError("efforts", f"unknown axis {ax!r}; expected one of {', '.join(AXES)}")
            _finite(val)
        return self


class VehicleSpec(StrictModel):
    """A vehicle model file (``models/*.yaml``): effectors, mass properties, flight condition."""

    name: str = Field(description="the vehicle's name; scenarios and results know it by this")
    description: str = ""
    source: str = Field("", description="where the numbers come from")
    mass_kg: float = Field(gt=0)
    inertia_kg_m2: _InertiaSpec
    flight_condition: _FlightSpec
    state_matrix: list[list[float]] | None = Field(
        None,
        description="9x9, states u v w p q r phi theta psi; if omitted, gravity and "
        "kinematics at the flight condition's speed, no aerodynamic derivative",
    )
    authority_axes: list[str] = Field(
        description="axes of the authority index, e.g. [X, L, M, N] in cruise, [Z, L, M, N] in hover"
    )
    nominal_effort: _NominalEffort
    effectors: list[_EffectorSpec] = Field(min_length=1)
    extras: dict[str, Any] = Field({}, description="free data read by the MDAO set-up (wing_span_m, ...)")

    @field_validator("state_matrix")
    @classmethod
    def _shape(cls, v):
        if v is None:
            return v
        if len(v) != 9 or any(len(row) != 9 for row in v):
            shape = f"{len(v)} rows of lengths {sorted({len(r) for r in v})}"
            raise ValueError(f"expected a 9x9 matrix (states u v w p q r phi theta psi), got {shape}")
        for row in v:
            for x in row:
                _finite(x)
        return v

    @field_validator("authority_axes")
    @classmethod
    def _auth(cls, v):
        if len(v) < 2:
            raise ValueError(f"expected at least two axes (the authority index needs n >= 2), got {v}")
        for ax in v:
            if ax not in AXES:
                raise ValueError(f"unknown axis {ax!r}; expected one of {', '.join(AXES)}")
        if len(set(v)) != len(v):
            raise ValueError(f"axes repeat: {v}")
        return v

    @model_validator(mode="after")
    def _names(self):
        names = [e.name for e in self.effectors]
        for j, n in enumerate(names):
            if n in names[:j]:
                raise FieldError(
                    f"effectors[{j}].name",
                    f"duplicate effector names {[n]} (effectors[{names.index(n)}] has that name too)",
                )
        by_name = {e.name: e for e in self.effectors}
        for i, e in enumerate(self.effectors):
            _check_partner(e, by_name, f"effectors[{i}].partner")
        n, m = len(self.authority_axes), len(self.effectors)
        if m < n - 1:
            raise FieldError(
                "effectors",
                f"{m} effectors for the {n} authority axes "
                f"{self.authority_axes}: the index needs at least n - 1 = {n - 1}",
            )
        return self


def _check_partner(e, by_name: dict, field: str) -> None:
    """Partners are two distinct effectors of one kind that name each other."""
    if e.partner is None:
        return
    other = by_name.get(e.partner)
    if other is None:
        raise FieldError(field, f"effector {e.name!r}: partner {e.partner!r} is not an effector")
    if other is e:
        raise FieldError(field, f"effector {e.name!r} is its own partner")
    if other.kind != e.kind:
        raise FieldError(
            field,
            f"effector {e.name!r} ({e.kind}): partner {e.partner!r} is a "
            f"{other.kind}; partners are of one kind",
        )
    if other.partner != e.name:
        raise FieldError(
            field,
            f"effector {e.name!r}: partner {e.partner!r} has partner "
            f"{other.partner!r}; partners name each other (give {e.partner} "
            f"partner: {e.name})",
        )


def _nominal_effort(spec: VehicleSpec) -> np.ndarray:
    ne = spec.nominal_effort
    fc = spec.flight_condition
    u0 = np.zeros(6)
    if ne.method == "cruise_drag":
        try:
            u0[0] = 0.5 * fc.air_density_kg_m3 * ne.wing_area_m2 * fc.u_b0_m_s**2 * ne.cd0
        except OverflowError:  # a speed near 1e308 m/s: _check_range refuses the infinite effort
            u0[0] = math.inf
    elif ne.method == "weight":
        u0[2] = -spec.mass_kg * fc.g_m_s2
    for ax, val in ne.efforts.items():
        u0[AXES.index(ax)] += val
    return u0


def rigid_body_state_matrix(speed: float, g: float) -> np.ndarray:
    """The 9-state A of straight level flight (θ0 = 0) without aerodynamic derivatives.

    States u v w p q r φ θ ψ (eq 10): u̇ = −g θ, v̇ = g φ − V r, ẇ = V q, and the
    kinematics φ̇ = p, θ̇ = q, ψ̇ = r (Etkin & Reid, *Dynamics of Flight*, eq 4.9,18
    with every stability derivative zero). With it the PBH test of eq 17-18 asks
    the effectors for full rank on Z L M N, X and Y being reached through the
    attitude (Du et al. 2015's hover model; the bundled hexacopters use it). It is
    a vehicle file's A when it gives no ``state_matrix``.
    """
    A = np.zeros((9, 9))
    A[0, 7] = -g
    A[1, 6] = g
    A[1, 5] = -speed
    A[2, 4] = speed
    A[6, 3] = A[7, 4] = A[8, 5] = 1.0
    return A


def vehicle_from_spec(spec: VehicleSpec, source: str | None = None) -> Vehicle:
    """Build a :class:`Vehicle` from a validated file specification."""
    effectors = []
    for i, e in enumerate(spec.effectors):
        unit, lo, hi = e.unit_and_limits()
        dynamics = EffectorDynamics()
        if e.dynamics is not None:
            try:
                dynamics = e.dynamics.to_dynamics(unit, e.kind, field=f"effectors[{i}].dynamics")
            except InputError as exc:
                raise exc.located(source) from None
        d = np.array([e.derivatives.get(ax, 0.0) for ax in AXES], dtype=float)
        effectors.append(
            Effector(
                name=e.name,
                kind=e.kind,
                lower=lo,
                upper=hi,
                derivatives=d,
                even=tuple(e.even),
                unit=unit,
                partner=e.partner,
                label=e.label or e.name,
                basis=dict(e.basis),
                dynamics=dynamics,
            )
        )
    I = spec.inertia_kg_m2
    inertia = np.array([[I.Ixx, 0, -I.Ixz], [0, I.Iyy, 0], [-I.Ixz, 0, I.Izz]], dtype=float)
    fc = spec.flight_condition
    A = (
        rigid_body_state_matrix(fc.u_b0_m_s, fc.g_m_s2)
        if spec.state_matrix is None
        else np.array(spec.state_matrix, dtype=float)
    )
    vehicle = Vehicle(
        name=spec.name,
        effectors=tuple(effectors),
        mass=spec.mass_kg,
        inertia=inertia,
        flight=FlightCondition(fc.u_b0_m_s, fc.air_density_kg_m3, math.radians(fc.theta0_deg), fc.g_m_s2),
        A=A,
        authority_axes=tuple(spec.authority_axes),
        u0_full=_nominal_effort(spec),
        description=spec.description,
        source=source,
        extras=dict(spec.extras),
    )
    _check_range(vehicle, source)
    return vehicle


def _check_range(vehicle: Vehicle, source: str | None) -> None:
    """Refuse numbers that overflow once combined: accelerations ``J⁻¹ B_f`` (eq 82), u0.

    Each value of the file is finite, but a derivative of 1e308 divided by an inertia
    of 0.09 is not; the rank test and the indices would then see inf and NaN.
    """
    with np.errstate(all="ignore"):
        accel = vehicle.B[:6] @ vehicle.Bf_full
        effort = vehicle.u0_full
        span = vehicle.upper * 0.5 - vehicle.lower * 0.5
        reach = np.abs(vehicle.Bf_full) * span
    if not np.all(np.isfinite(effort)):
        raise InputError(
            "the nominal effort overflows the floating-point range (mass, g, speed or wing area too large)",
            source=source,
            field="nominal_effort",
        )
    bad = ~(np.all(np.isfinite(accel), axis=0) & np.all(np.isfinite(reach), axis=0))
    if bad.any():
        j = int(np.flatnonzero(bad)[0])
        raise InputError(
            f"effector {vehicle.names[j]!r}: its derivatives, divided by the mass and inertia or "
            "multiplied by its range, overflow the floating-point range; expected derivatives and "
            "limits whose products stay below 1e308 (write them in SI units)",
            source=source,
            field=f"effectors[{j}].derivatives",
        )
