r"""Required sets: what each authority axis must still deliver about the trim, in physical units.

A required set R is a set of effort increments about the trim effort u0: the
vehicle meets it when every ``u0 + r`` (r ∈ R) is attainable. Two shapes:

* a **box** (independent axes), ``R = {r : -a_i ≤ r_i ≤ b_i}`` with extents
  ``a_i, b_i > 0`` that may differ (more up-thrust than down-thrust);
* an axis-aligned **ellipsoid** (coupled axes: the full demand on two axes at
  once is not required), ``R = {r : Σ_i (r_i / a_i)² ≤ 1}``.

Its support function, which the required-set index reads (eq. (1) of
docs/required_sets.md), is

.. math::

    h_R(\xi) = \max_{r\in R} \xi^\top r =
    \begin{cases} \sum_i \max(b_i \xi_i, -a_i \xi_i) & \text{box} \\
                  \lVert \operatorname{diag}(a)\,\xi \rVert_2 & \text{ellipsoid.} \end{cases}

Each axis is given either as an effort (N on X Y Z, N·m on L M N) or as an
acceleration that the vehicle's mass and inertia convert:

.. math::

    \Delta F = m\,a \;(X, Y, Z), \qquad \Delta L = I_{xx}\dot p,\quad
    \Delta M = I_{yy}\dot q,\quad \Delta N = I_{zz}\dot r,

the principal moments only (the product of inertia ``Ixz`` couples roll and yaw
accelerations; a box asks for each axis independently, so it is left out, and
docs/required_sets.md says so). A multirotor's ``thrust_headroom`` h asks for
``h m g`` more thrust (−Z: body z points down) than the weight.

A set given as accelerations or headroom follows the design: every built set keeps
its :class:`RequiredSetRule` (the validated section, the axes, g and the inertia), and
:meth:`RequiredSet.at` rebuilds it at another mass (the MDAO loop's MTOW as it
converges), with the extents' rates :meth:`RequiredSet.mass_rates` (the extents are
linear in m). A set given in N and N·m stays as it is.

This is Durham's required moment set (W. C. Durham, "Constrained control
allocation", J. Guidance 16(4), 1993) and the required set of Zhang, Söpper,
Holzapfel and Zhang (Aerospace 11(12):990, 2024), relative to the trim.
:data:`TEMPLATES` holds defaults per family, each with its source.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from ftsizing.io.errors import InputError
from ftsizing.io.resources import FieldError, StrictModel
from ftsizing.io.units import AXIS_UNITS

__all__ = [
    "AXIS_UNITS",
    "TEMPLATES",
    "ConditionRequiredSet",
    "RequiredSet",
    "RequiredSetRule",
    "RequiredSetSpec",
    "build_required_set",
    "required_set_from_mapping",
    "required_set_of",
]

_AXES = ("X", "Y", "Z", "L", "M", "N")
_FORCE = ("X", "Y", "Z")


class _Extent(StrictModel):
    """An asymmetric extent: ``minus`` along −axis, ``plus`` along +axis (both > 0)."""

    minus: float
    plus: float


class ConditionRequiredSet(StrictModel):
    """One required set: per-axis increments about the trim (a condition's, or the whole section).

    Give each authority axis once, in ``efforts`` (N, N·m) or ``accelerations``
    (m/s², rad/s²): a number (symmetric) or ``{minus, plus}``. ``thrust_headroom``
    gives the −Z (up) extent as a fraction of the weight, and ``template`` starts
    from a family's defaults (:data:`TEMPLATES`), which the other fields override.
    """

    shape: Literal["box", "ellipsoid"] = Field("box", description="box: independent axes; ellipsoid: coupled")
    template: str | None = Field(
        None, description="a family's defaults: multirotor_hover, fixed_wing_cruise, quadplane_cruise"
    )
    efforts: dict[str, float | _Extent] = Field({}, description="per axis, N (X Y Z) or N·m (L M N)")
    accelerations: dict[str, float | _Extent] = Field({}, description="per axis, m/s² or rad/s²")
    thrust_headroom: float | None = Field(None, description="−Z extent as a fraction of the weight m g")
    source: str = Field("", description="where the requirement comes from")

    @model_validator(mode="after")
    def _axes(self):
        _check_axes(self)
        return self


class RequiredSetSpec(ConditionRequiredSet):
    """A scenario's ``required_set:``: one set, or one per flight condition (``by_condition``).

    As :class:`ConditionRequiredSet`, or ``by_condition: {hover: {...}, cruise: {...}}`` alone
    (hover and cruise ask different things).
    """

    by_condition: dict[str, ConditionRequiredSet] | None = Field(
        None, description="one set per flight condition (hover and cruise ask different things), instead"
    )

    @model_validator(mode="after")
    def _one_or_per_condition(self):
        if self.by_condition is not None:
            fields = ("template", "efforts", "accelerations", "thrust_headroom")
            given = [k for k in fields if getattr(self, k)]
            if given:
                raise FieldError(given[0], "give either by_condition or one set, not both")
            if not self.by_condition:
                raise FieldError("by_condition", "expected at least one condition")
        return self


def _check_axes(spec: ConditionRequiredSet) -> None:
    """Known axes and template, extents > 0, each axis given once (FieldError otherwise)."""
    if spec.template is not None and spec.template not in TEMPLATES:
        raise FieldError("template", f"unknown template {spec.template!r}; known: {', '.join(TEMPLATES)}")
    for kind in ("efforts", "accelerations"):
        for ax, ext in getattr(spec, kind).items():
            if ax not in _AXES:
                raise FieldError(f"{kind}.{ax}", f"unknown axis {ax!r}; expected one of {', '.join(_AXES)}")
            for side, v in _sides(ext):
                if not v > 0:
                    raise FieldError(f"{kind}.{ax}", f"the {side} extent must be > 0, got {v:g}")
    both = set(spec.efforts) & set(spec.accelerations)
    if both:
        ax = sorted(both)[0]
        raise FieldError(f"accelerations.{ax}", f"axis {ax} is given as an effort and as an acceleration")
    if spec.thrust_headroom is not None and not spec.thrust_headroom > 0:
        raise FieldError("thrust_headroom", f"must be > 0, got {spec.thrust_headroom:g}")


def _sides(ext) -> list[tuple[str, float]]:
    if isinstance(ext, _Extent):
        return [("minus", ext.minus), ("plus", ext.plus)]
    return [("minus", ext), ("plus", ext)]


#: Defaults per family: ``(fields, source)``. Each states where its numbers come from.
TEMPLATES: dict[str, dict] = {
    "multirotor_hover": {
        "fields": {
            "thrust_headroom": 0.2,
            "efforts": {},
            "accelerations": {"L": 2.0, "M": 2.0, "N": 0.5},
        },
        "source": (
            "20 % thrust above the weight (a common multirotor design margin, this package's choice); "
            "roll and pitch 2 rad/s², yaw 0.5 rad/s² after a failure (post-failure agility as a designer "
            "states it, this package's choice: ADS-33E-PRF gives hover agility as attitude quickness, "
            "not as accelerations, so no figure of it is claimed); as much thrust decrease as increase"
        ),
    },
    "fixed_wing_cruise": {
        "fields": {"efforts": {}, "accelerations": {"L": 2.5, "M": 1.0, "N": 0.5}},
        "source": (
            "roll 2.5 rad/s²: the roll performance of MIL-F-8785C (carried into MIL-STD-1797A) for "
            "Class I aircraft, Level 1, bank 60 deg in 1.3 s (Category A; 1.7 s in Category B), read "
            "as a rest-to-rest bang-bang roll, p_dot = 4 phi / t² = 2.48 rad/s² (1.45 in Category B), "
            "a lower bound since roll damping is neglected; pitch 1 rad/s² and yaw 0.5 rad/s²: this "
            "package's choice (the standards state pitch and yaw as responses, not accelerations)"
        ),
    },
    "quadplane_cruise": {
        "fields": {"efforts": {}, "accelerations": {"L": 2.5, "M": 1.0, "N": 0.5}},
        "source": "as fixed_wing_cruise: in cruise a quadplane flies as a fixed wing",
    },
}


@dataclass(frozen=True)
class RequiredSet:
    """A required set on a vehicle's authority axes, SI efforts (N, N·m), about u0.

    Attributes
    ----------
    axes : tuple of str
        The authority axes, in the vehicle's order.
    shape : {'box', 'ellipsoid'}
    minus, plus : ndarray (n,)
        Extents along −axis and +axis (equal for an ellipsoid), > 0.
    given : tuple of str
        How each axis was given, for reports: ``'effort'``, ``'acceleration'`` or
        ``'thrust headroom'``.
    source : str
    rule : RequiredSetRule or None
        How the set was built (:func:`build_required_set`), to rebuild it at another
        mass (:meth:`at`); None for a set written as numbers, or scaled.
    """

    axes: tuple[str, ...]
    shape: str
    minus: np.ndarray
    plus: np.ndarray
    given: tuple[str, ...] = ()
    source: str = ""
    rule: RequiredSetRule | None = dataclasses.field(default=None, repr=False, compare=False)

    @property
    def follows_mass(self) -> bool:
        """Whether an extent is proportional to the mass (accelerations on X Y Z, thrust headroom)."""
        return self.rule is not None and self.rule.follows_mass

    def at(self, mass: float, inertia=None) -> RequiredSet:
        r"""The same requirement on a vehicle of mass ``mass`` (kg): rebuilt by its rule.

        The extents given as forces per unit mass scale with it (ΔF = m a, the headroom
        h m g); the moments given as angular accelerations (:math:`I_{xx}\dot p`) take
        ``inertia``, by default the one the set was built with; those given in N or N·m
        stay. A set with no rule, or that follows neither, is returned as it is.

        Parameters
        ----------
        mass : float
            kg, > 0.
        inertia : array_like (3, 3), optional
            kg·m² (default: the set's own).

        Returns
        -------
        RequiredSet
        """
        if self.rule is None or not (self.follows_mass or inertia is not None):
            return self
        return self.rule.at(mass, inertia)

    def mass_rates(self) -> tuple[np.ndarray, np.ndarray]:
        """∂(minus, plus)/∂m, N/kg per axis: the extents are linear in the mass (zeros when fixed).

        Returns
        -------
        d_minus, d_plus : ndarray (n,)
        """
        if self.rule is None:
            zero = np.zeros(len(self.axes))
            return zero, zero.copy()
        return self.rule.mass_rates()

    @property
    def units(self) -> tuple[str, ...]:
        """The effort unit of each axis (N or N·m)."""
        return tuple(AXIS_UNITS[a] for a in self.axes)

    def support(self, xi) -> np.ndarray:
        r"""Support function h_R(ξ) = max over r ∈ R of ξ·r, for rows ξ (..., n).

        Box: :math:`\sum_i \max(b_i\xi_i, -a_i\xi_i)`; ellipsoid: :math:`\lVert a\circ\xi\rVert`.
        """
        xi = np.asarray(xi, dtype=float)
        if self.shape == "box":
            return np.sum(np.maximum(self.plus * xi, -self.minus * xi), axis=-1)
        return np.linalg.norm(self.plus * xi, axis=-1)

    def support_point(self, xi) -> np.ndarray:
        """A point r* of R with ξ·r* = h_R(ξ) (for a box, the vertex on ξ's side; ξ_i = 0 takes +)."""
        xi = np.asarray(xi, dtype=float)
        if self.shape == "box":
            return np.where(xi >= 0, self.plus, -self.minus)
        a2 = self.plus**2 * xi
        return a2 / max(float(np.linalg.norm(self.plus * xi)), 1e-300)

    def axis_shares(self, xi) -> np.ndarray:
        """Each axis's part of h_R(ξ) (a box: ``max(b_i ξ_i, -a_i ξ_i) / h``; sums to 1)."""
        xi = np.asarray(xi, dtype=float)
        if self.shape == "box":
            part = np.maximum(self.plus * xi, -self.minus * xi)
        else:
            part = (self.plus * xi) ** 2
        total = float(np.sum(part))
        return part / total if total > 0 else np.zeros_like(part)

    def vertices(self) -> np.ndarray:
        """The 2^n vertices of a box (rows); for an ellipsoid, ± each semi-axis."""
        n = len(self.axes)
        if self.shape == "box":
            signs = np.array(np.meshgrid(*[[0, 1]] * n, indexing="ij")).reshape(n, -1).T
            return np.where(signs == 1, self.plus, -self.minus)
        eye = np.eye(n) * self.plus
        return np.vstack([eye, -eye])

    def rescaled(self, factors) -> RequiredSet:
        """The same set with axis i's unit divided by ``factors[i]`` (numbers times the factor).

        The result is fixed (no rule): its numbers are no longer SI efforts.
        """
        f = np.asarray(factors, dtype=float)
        return RequiredSet(self.axes, self.shape, self.minus * f, self.plus * f, self.given, self.source)

    def scaled(self, factor: float) -> RequiredSet:
        """The set λ R for a scalar λ > 0 (fixed: no rule)."""
        return self.rescaled(np.full(len(self.axes), float(factor)))

    def as_dict(self) -> dict:
        """JSON-ready: axes, shape, units, extents and how each axis was given."""
        return {
            "axes": list(self.axes),
            "shape": self.shape,
            "units": list(self.units),
            "minus": self.minus.tolist(),
            "plus": self.plus.tolist(),
            "given": list(self.given),
            "source": self.source,
        }


def _merged(spec: ConditionRequiredSet) -> tuple[dict, dict, float | None, str]:
    """The spec's efforts, accelerations, headroom and source over its template's."""
    efforts, accelerations, headroom, source = {}, {}, None, spec.source
    if spec.template is not None:
        tpl = TEMPLATES[spec.template]
        efforts.update(tpl["fields"].get("efforts", {}))
        accelerations.update(tpl["fields"].get("accelerations", {}))
        headroom = tpl["fields"].get("thrust_headroom")
        source = source or tpl["source"]
    for ax, ext in spec.efforts.items():
        accelerations.pop(ax, None)
        efforts[ax] = ext
    for ax, ext in spec.accelerations.items():
        efforts.pop(ax, None)
        accelerations[ax] = ext
    if spec.thrust_headroom is not None:
        headroom = spec.thrust_headroom
    return efforts, accelerations, headroom, source


def _extent(ext) -> tuple[float, float]:
    if isinstance(ext, dict):
        return float(ext["minus"]), float(ext["plus"])
    if isinstance(ext, _Extent):
        return ext.minus, ext.plus
    return float(ext), float(ext)


def _per_unit(axis: str, mass, inertia, source, field) -> float:
    """The effort per unit acceleration on ``axis``: m on X Y Z, the principal moment on L M N."""
    if axis in _FORCE:
        if mass is None or not mass > 0:
            raise InputError(
                f"an acceleration on {axis} needs the vehicle's mass", source=source, field=field
            )
        return float(mass)
    k = "LMN".index(axis)
    if inertia is None:
        raise InputError(f"an acceleration on {axis} needs the vehicle's inertia", source=source, field=field)
    I = float(np.asarray(inertia, dtype=float)[k, k])
    if not I > 0:
        raise InputError(
            f"an acceleration on {axis} needs the vehicle's inertia (I{'xyz'[k] * 2} = {I:g})",
            source=source,
            field=field,
        )
    return I


def _extents(spec: ConditionRequiredSet, axes, convert, *, source, field):
    """Per authority axis, the extents (minus, plus) of ``spec`` and how each axis was given.

    Every number of the merged fields becomes ``convert(kind, axis, number, where)``, kind
    ``'efforts'``, ``'accelerations'`` or ``'thrust_headroom'``: the efforts themselves
    (:func:`build_required_set`) or their rates in the mass (:meth:`RequiredSetRule.mass_rates`).
    The headroom sets −Z (and +Z when Z is not given otherwise).
    """
    efforts, accelerations, headroom, _ = _merged(spec)
    minus, plus, given = {}, {}, {}
    for kind, table in (("efforts", efforts), ("accelerations", accelerations)):
        for ax, ext in table.items():
            where = f"{field}.{kind}.{ax}"
            if ax not in axes:
                raise InputError(
                    f"axis {ax} is not among the vehicle's authority axes {', '.join(axes)}",
                    source=source,
                    field=where,
                )
            lo, hi = _extent(ext)
            minus[ax] = convert(kind, ax, lo, where)
            plus[ax] = convert(kind, ax, hi, where)
            given[ax] = kind[:-1]
    if headroom is not None:
        where = f"{field}.thrust_headroom"
        if "Z" not in axes:
            raise InputError(
                f"thrust headroom is on Z, not among the authority axes {', '.join(axes)}",
                source=source,
                field=where,
            )
        minus["Z"], given["Z"] = convert("thrust_headroom", "Z", headroom, where), "thrust headroom"
        plus.setdefault("Z", minus["Z"])
    missing = [a for a in axes if a not in minus]
    if missing:
        raise InputError(
            f"no extent for authority axis {', '.join(missing)} (give every one of {', '.join(axes)})",
            source=source,
            field=field,
        )
    lo = np.array([minus[a] for a in axes])
    hi = np.array([plus[a] for a in axes])
    return lo, hi, tuple(given[a] for a in axes)


def build_required_set(
    spec: ConditionRequiredSet,
    axes,
    *,
    mass: float | None = None,
    inertia=None,
    g: float = 9.80665,
    source: str | None = None,
    field: str = "required_set",
) -> RequiredSet:
    r"""The required set of ``spec`` on the authority ``axes`` of a vehicle, in SI efforts.

    The one conversion of a section into efforts: ΔF = m a on X Y Z, ΔL = I_xx ṗ,
    ΔM = I_yy q̇, ΔN = I_zz ṙ, the headroom h m g on −Z (module docstring). The set
    keeps its :class:`RequiredSetRule`, so that :meth:`RequiredSet.at` rebuilds it at
    another mass.

    Parameters
    ----------
    spec : ConditionRequiredSet
        The validated set (a section without ``by_condition``, or one of its conditions).
    axes : sequence of str
        The vehicle's authority axes; the set must give each of them, and no other.
    mass : float, optional
        kg, for accelerations on X Y Z and for ``thrust_headroom``.
    inertia : array_like (3, 3), optional
        kg·m², for accelerations on L M N (principal moments).
    g : float
        Gravity, m/s² (``thrust_headroom`` is of the weight m g).
    source, field : str, optional
        The scenario file and the section's field, for errors.

    Returns
    -------
    RequiredSet

    Raises
    ------
    InputError
        An axis the vehicle's authority axes lack, an authority axis without extent,
        accelerations without mass or inertia, headroom without a Z axis.
    """
    axes = tuple(axes)
    inertia = None if inertia is None else np.array(inertia, dtype=float)

    def effort(kind, ax, number, where):
        if kind == "efforts":
            return number * 1.0
        if kind == "accelerations":
            return number * _per_unit(ax, mass, inertia, source, where)
        if mass is None or not mass > 0:
            raise InputError("thrust headroom needs the vehicle's mass", source=source, field=where)
        return number * mass * g

    lo, hi, given = _extents(spec, axes, effort, source=source, field=field)
    if spec.shape == "ellipsoid" and not np.allclose(lo, hi, rtol=1e-12, atol=0):
        k = int(np.argmax(np.abs(lo - hi)))
        raise InputError(
            f"an ellipsoid is symmetric: axis {axes[k]} has minus {lo[k]:g} != plus {hi[k]:g}",
            source=source,
            field=field,
        )
    rule = RequiredSetRule(spec, axes, inertia, g, source, field)
    return RequiredSet(axes, spec.shape, lo, hi, given, _merged(spec)[3], rule)


@dataclass(frozen=True)
class RequiredSetRule:
    """How a required set is built from a vehicle: the validated section, axes, inertia and g.

    What :meth:`RequiredSet.at` needs to rebuild a set at another mass by
    :func:`build_required_set` (the same conversion), and the extents' rates in the
    mass. The inertia is the one the set was built with: the moments given as angular
    accelerations stay fixed.

    Attributes
    ----------
    spec : ConditionRequiredSet
        The section (a condition's, or the whole).
    axes : tuple of str
        The authority axes.
    inertia : ndarray (3, 3) or None
        kg·m².
    g : float
        m/s².
    source : str or None
        The scenario file, for errors.
    field : str
        The section's field, for errors.
    """

    spec: ConditionRequiredSet
    axes: tuple[str, ...]
    inertia: np.ndarray | None
    g: float
    source: str | None = None
    field: str = "required_set"

    def at(self, mass: float, inertia=None) -> RequiredSet:
        """:func:`build_required_set` of the section at ``mass`` (kg) and ``inertia``.

        Parameters
        ----------
        mass : float
            kg, > 0.
        inertia : array_like (3, 3), optional
            kg·m² (default: :attr:`inertia`).

        Returns
        -------
        RequiredSet
        """
        return build_required_set(
            self.spec,
            self.axes,
            mass=float(mass),
            inertia=self.inertia if inertia is None else inertia,
            g=self.g,
            source=self.source,
            field=self.field,
        )

    def mass_rates(self) -> tuple[np.ndarray, np.ndarray]:
        r"""∂(minus, plus)/∂m per axis, N/kg: a on an acceleration on X Y Z, h g on the headroom.

        The extents are linear in m (ΔF = m a, h m g), so the rates hold at every mass.

        Returns
        -------
        d_minus, d_plus : ndarray (n,)
        """

        def rate(kind, ax, number, where):
            if kind == "thrust_headroom":
                return number * self.g
            return float(number) if kind == "accelerations" and ax in _FORCE else 0.0

        lo, hi, _ = _extents(self.spec, self.axes, rate, source=self.source, field=self.field)
        return lo, hi

    @property
    def follows_mass(self) -> bool:
        """Whether an extent is proportional to the mass."""
        lo, hi = self.mass_rates()
        return bool(np.any(lo) or np.any(hi))


def required_set_from_mapping(
    data: dict, axes, *, mass=None, inertia=None, g=9.80665, source=None
) -> RequiredSet:
    """:func:`build_required_set` of a plain mapping (a scenario's section, or written in Python).

    Parameters
    ----------
    data : dict
        The section, as in a scenario's ``required_set:``.
    axes : sequence of str
        The vehicle's authority axes.
    mass, inertia, g :
        As :func:`build_required_set`.
    source : str, optional
        Where the mapping came from, for errors.

    Returns
    -------
    RequiredSet

    Raises
    ------
    InputError
        Naming ``source`` and the field under ``required_set``.
    """
    from ftsizing.io.resources import validate

    spec = validate(RequiredSetSpec, data, source, prefix="required_set")
    return build_required_set(spec, axes, mass=mass, inertia=inertia, g=g, source=source)


def required_set_of(section, vehicle, condition: str | None = None, *, source: str | None = None):
    """The required set a scenario's ``required_set:`` section asks of ``vehicle`` at ``condition``.

    Parameters
    ----------
    section : RequiredSetSpec or None
        The section (one set, or one per condition with ``by_condition``).
    vehicle : Vehicle
        Its authority axes, mass, inertia and gravity convert the section.
    condition : str, optional
        The flight condition's name (a per-condition section needs it).
    source : str, optional
        The scenario file, for errors.

    Returns
    -------
    RequiredSet or None
        None when the scenario has no section.

    Raises
    ------
    InputError
        A per-condition section without this condition, or a set the vehicle cannot take.
    """
    if section is None:
        return None
    field = "required_set"
    spec = section
    if section.by_condition is not None:
        if condition is None or condition not in section.by_condition:
            raise InputError(
                f"no required set for condition {condition!r}; by_condition gives "
                f"{', '.join(section.by_condition)}",
                source=source,
                field="required_set.by_condition",
            )
        spec = section.by_condition[condition]
        field = f"required_set.by_condition.{condition}"
    return build_required_set(
        spec,
        vehicle.authority_axes,
        mass=vehicle.mass,
        inertia=vehicle.inertia,
        g=vehicle.flight.g,
        source=source,
        field=field,
    )
