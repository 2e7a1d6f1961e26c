"""Effector failures: loss of effectiveness and lock-in-place (sizing paper §III.C).

A :class:`FailureCase` is written and read as text::

    FailureCase.parse("rho1:lock@+25deg, tau2:loss")
    FailureCase.parse("eta1:loss=0.4")        # 40 % of eta1's effectiveness lost
    FailureCase.parse("rho1:lock@limits")     # both limits: expands to two cases

``str(case)`` gives the canonical form, which :meth:`FailureCase.parse` reads
back. Bound to a :class:`~ftsizing.model.vehicle.Vehicle` a case gives the failure
matrix H (eq 13), the revised nominal effort u0' (eq 16) and the live columns.
"""

from __future__ import annotations

import functools
import itertools
import math
import re
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.io.errors import InputError
from ftsizing.io.units import EFFECTOR_UNIT_WORDS
from ftsizing.model.vehicle import Vehicle

__all__ = [
    "EffectorFailure",
    "FailedSystem",
    "FailureCase",
    "RepeatedFailureWarning",
    "enumerate_cases",
    "failure_state_matrix",
    "lock_variants",
    "warn_repeated_failures",
]


_ITEM = re.compile(
    r"^(?P<name>[A-Za-z_][A-Za-z0-9_]*)\s*:\s*"
    r"(?:(?P<loss>loss)(?:\s*=\s*(?P<frac>[-+0-9.eE]+))?"
    r"|(?P<lock>lock)\s*@\s*(?P<pos>limits|max|min|[-+]?[0-9.]+(?:[eE][-+]?\d+)?)\s*(?P<unit>deg|rad)?)$"
)


@dataclass(frozen=True)
class EffectorFailure:
    """One failed effector.

    Attributes
    ----------
    effector : str
        Effector name.
    mode : {'loss', 'lock'}
        Loss of effectiveness (eq 13) or lock-in-place (eq 15-16).
    fraction : float
        For ``loss``: the fraction of effectiveness lost, in (0, 1]; H_ii = 1 - fraction.
    position : float or None
        For ``lock``: the locked input in SI (rad for surfaces), or None for a
        symbolic bound.
    bound : {'limits', 'max', 'min'} or None
        For ``lock`` at a limit of the effector, resolved when bound to a vehicle.
    unit : str
        ``'deg'`` when the position is shown in degrees, else ``''`` (SI).
    angle : bool
        The position was written as an angle (``deg`` or ``rad``): only an effector
        whose limits are angles may take it (:meth:`FailureCase.check`).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 13 (eta_i of a loss of effectiveness) and eq 16 (delta'_0
    of a lock-in-place).

    Examples
    --------
    >>> import ftsizing as fts
    >>> str(fts.EffectorFailure("rho1", "loss"))
    'rho1:loss'
    """

    effector: str
    mode: str
    fraction: float = 1.0
    position: float | None = None
    bound: str | None = None
    unit: str = ""
    angle: bool = field(default=False, compare=False)

    def __str__(self) -> str:
        if self.mode == "loss":
            full = self.fraction == 1.0
            return f"{self.effector}:loss" if full else f"{self.effector}:loss={self.fraction:g}"
        if self.bound is not None:
            return f"{self.effector}:lock@{self.bound}"
        value = math.degrees(self.position) if self.unit == "deg" else self.position
        return f"{self.effector}:lock@{value:+.6g}{self.unit}"

    @property
    def effectiveness(self) -> float:
        """The remaining effectiveness H_ii (eq 13)."""
        return 1.0 - self.fraction if self.mode == "loss" else 0.0


def _parse_item(text: str, source: str | None) -> EffectorFailure:
    m = _ITEM.match(text.strip())
    if m is None:
        raise InputError(
            f"cannot read failure {text.strip()!r}; expected NAME:loss, NAME:loss=F (0<F<=1), "
            "NAME:lock@VALUE[deg|rad] or NAME:lock@limits|max|min",
            source=source,
            field="failure",
        )
    name = m["name"]
    if m["loss"]:
        frac = 1.0 if m["frac"] is None else _number(m["frac"], text, source)
        if not 0.0 < frac <= 1.0:
            raise InputError(
                f"{text.strip()!r}: loss fraction must be in (0, 1], got {frac:g}",
                source=source,
                field="failure",
            )
        return EffectorFailure(name, "loss", fraction=frac)
    pos = m["pos"]
    if pos in ("limits", "max", "min"):
        return EffectorFailure(name, "lock", bound=pos, unit="deg" if m["unit"] == "deg" else "")
    value = _number(pos, text, source)
    unit = m["unit"] or ""
    return EffectorFailure(
        name,
        "lock",
        position=math.radians(value) if unit == "deg" else value,
        unit="deg" if unit == "deg" else "",
        angle=bool(unit),
    )


def _number(text: str, whole: str, source: str | None) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(
            f"{whole.strip()!r}: {text!r} is not a number", source=source, field="failure"
        ) from None
    if not math.isfinite(value):
        raise InputError(f"{whole.strip()!r}: expected a finite number", source=source, field="failure")
    return value


@dataclass(frozen=True)
class FailedSystem:
    """The effectors that still act under a failure case, as the indices see them.

    Attributes
    ----------
    live : ndarray of bool, shape (m,)
        Effectors with H_ii > 0.
    names : tuple of str
        Their names.
    Bl, Bnl : ndarray, shape (n, m_live)
        Their effectiveness on the authority axes, scaled by H (eq 14), times K if given.
    Bf_full : ndarray, shape (6, m_live)
        All six axes, linear and even parts together (the rank test's input matrix).
    lower, upper : ndarray, shape (m_live,)
        Their limits.
    u0 : ndarray, shape (n,)
        The revised nominal effort u0' (eq 16).
    """

    live: np.ndarray
    names: tuple[str, ...]
    Bl: np.ndarray
    Bnl: np.ndarray
    Bf_full: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    u0: np.ndarray


@dataclass(frozen=True)
class FailureCase:
    """A set of simultaneous effector failures (empty: nominal).

    Attributes
    ----------
    failures : tuple of EffectorFailure
        The failed effectors, one record each (``FailureCase.parse`` reads the string form).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 13-18 (loss of effectiveness and lock-in-place: H, B'_f,
    u'_0 and A').

    Examples
    --------
    >>> import ftsizing as fts
    >>> case = fts.FailureCase.parse("rho1:lock@+25deg, tau2:loss")
    >>> str(case), len(case.failures)
    ('rho1:lock@+25deg, tau2:loss', 2)
    """

    failures: tuple[EffectorFailure, ...] = ()

    # -- text --------------------------------------------------------------
    @classmethod
    def parse(cls, text: str | FailureCase, *, source: str | None = None) -> FailureCase:
        """Read ``"rho1:lock@+25deg, tau2:loss"``; ``""`` or ``"none"`` is nominal.

        Parameters
        ----------
        text : str or FailureCase
            Failures joined by ``,`` (``NAME:loss``, ``NAME:loss=0.4``, ``NAME:lock@+25deg``,
            ``NAME:lock@0.3``, ``NAME:lock@limits``); a FailureCase is returned as it is.
        source : str, optional
            The file the text comes from, named in errors.

        Returns
        -------
        FailureCase

        Raises
        ------
        InputError
            A malformed item or an effector failing twice (field ``failure``).
        """
        if isinstance(text, FailureCase):
            return text
        if not isinstance(text, str):
            raise InputError(f"expected a failure string, got {text!r}", source=source, field="failure")
        parts = [p for p in re.split(r"[,&]", text) if p.strip()]
        if not parts or (len(parts) == 1 and parts[0].strip().lower() in ("none", "nominal")):
            return cls(())
        items = tuple(_parse_item(p, source) for p in parts)
        names = [f.effector for f in items]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise InputError(f"{text!r}: effector {dup[0]!r} fails twice", source=source, field="failure")
        return cls(items)

    def __str__(self) -> str:
        return ", ".join(str(f) for f in self.failures) if self.failures else "none"

    def __len__(self) -> int:
        return len(self.failures)

    @property
    def effectors(self) -> tuple[str, ...]:
        return tuple(f.effector for f in self.failures)

    @property
    def is_symbolic(self) -> bool:
        """True while a lock is at a symbolic bound (``limits``, ``max``, ``min``)."""
        return any(f.bound is not None for f in self.failures)

    # -- binding to a vehicle --------------------------------------------------
    def check(self, vehicle: Vehicle, *, source: str | None = None) -> FailureCase:
        """Validate the case against ``vehicle``: names exist, locks within limits.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).
        source : str, optional
            The file the case comes from, named in errors.

        Returns
        -------
        FailureCase
            This case, unchanged, when it is valid.

        Raises
        ------
        InputError
            An unknown effector, a lock outside the limits or written in the wrong unit.
        """
        for f in self.failures:
            if f.effector not in vehicle.names:
                raise InputError(
                    f"unknown effector {f.effector!r} in failure {str(self)!r}; "
                    f"{vehicle.name} has {', '.join(vehicle.names)}",
                    source=source,
                    field="failure",
                )
            if f.mode == "lock" and f.position is not None:
                e = vehicle.effector(f.effector)
                if f.angle and e.unit != "deg":
                    raise InputError(
                        f"lock position of {f.effector} in {str(self)!r} is written as an angle "
                        f"(deg or rad), but {f.effector}'s limits are "
                        f"{EFFECTOR_UNIT_WORDS.get(e.unit, e.unit)}: give the position as a number "
                        "in that unit",
                        source=source,
                        field="failure",
                    )
                tol = 1e-12 * max(1.0, abs(e.lower), abs(e.upper))
                if not e.lower - tol <= f.position <= e.upper + tol:
                    lo, hi = e.to_display(e.lower), e.to_display(e.upper)
                    raise InputError(
                        f"lock position of {f.effector} in {str(self)!r} is outside its limits "
                        f"[{lo:g}, {hi:g}] {e.unit}",
                        source=source,
                        field="failure",
                    )
        return self

    def H(self, vehicle: Vehicle) -> np.ndarray:
        """Diagonal of the failure matrix H (eq 13): remaining effectiveness per effector.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).

        Returns
        -------
        numpy.ndarray, shape (m,)
            1 for a healthy effector, 1 − F for a fraction F lost, 0 for a loss or a lock.
        """
        return self._layout(vehicle)[0].copy()

    def live(self, vehicle: Vehicle) -> np.ndarray:
        """Mask of the effectors that still act (H_ii > 0).

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).

        Returns
        -------
        numpy.ndarray of bool, shape (m,)
        """
        return self._layout(vehicle)[1].copy()

    def _layout(self, vehicle):
        """(diag H, live mask, live names) on ``vehicle``, shared read-only (:func:`_live_columns`)."""
        layout = _live_columns(self, vehicle.names)
        if layout is None:
            for f in self.failures:
                vehicle.index(f.effector)  # raises the vehicle's error for the unknown effector
        return layout

    def failed_system(self, vehicle: Vehicle, K: ArrayLike | None = None) -> FailedSystem:
        """The live effectors, scaled by H (and by sizing factors ``K``, shape (m,)), and u0'.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).
        K : array_like, shape (m,), optional
            Sizing factors applied with H (eq 49); None for 1.

        Returns
        -------
        FailedSystem
            The live columns of ``Bl``, ``Bnl``, ``Bf_full`` scaled by H K (eq 14), their
            limits and u0' (eq 16).
        """
        h, live, names = self._layout(vehicle)
        scale = h[live] if K is None else (h * np.asarray(K, dtype=float))[live]
        ro = vehicle.readonly
        return FailedSystem(
            live=live.copy(),
            names=names,
            Bl=ro("Bl")[:, live] * scale,
            Bnl=ro("Bnl")[:, live] * scale,
            Bf_full=ro("Bf_full")[:, live] * scale,
            lower=ro("lower")[live],
            upper=ro("upper")[live],
            u0=self.u0_prime(vehicle),
        )

    def locked_inputs(self, vehicle: Vehicle) -> np.ndarray:
        """δ of the locked effectors (zero elsewhere), SI.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).

        Returns
        -------
        numpy.ndarray, shape (m,)

        Raises
        ------
        InputError
            When a lock is still at a symbolic bound (resolve it with :meth:`variants`).
        """
        self._require_concrete()
        d = np.zeros(vehicle.m)
        for f in self.failures:
            if f.mode == "lock":
                d[vehicle.index(f.effector)] = f.position
        return d

    def locked_effort(self, vehicle: Vehicle, *, full: bool = False) -> np.ndarray:
        """Effort of the locked surfaces, ``Bl δ0' + Bnl |δ0'|`` over locked columns.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).
        full : bool
            On all six axes instead of the authority axes.

        Returns
        -------
        numpy.ndarray, shape (n,) or (6,)
        """
        return vehicle.effort(self.locked_inputs(vehicle), full=full)

    def lost_increments(self, vehicle: Vehicle) -> np.ndarray:
        """Δ at which lost effectors stop in an increment model (zero elsewhere), SI.

        A vehicle whose inputs are increments about trim (a scheduled vehicle at a
        speed: each effector's ``basis["trim"]``) keeps a lost effector's trim
        effort in its origin. Lost, the effector's absolute output is zero: it is
        locked at Δ = −u_trim (a fraction F lost: −F u_trim, the remaining 1 − F
        re-trimmed), as the allocation paper's lost lift rotor. Without a trim
        (absolute inputs) a lost effector produces nothing already: zero.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).

        Returns
        -------
        numpy.ndarray, shape (m,)
        """
        d = np.zeros(vehicle.m)
        for f in self.failures:
            if f.mode == "loss":
                i = vehicle.index(f.effector)
                d[i] = -f.fraction * float(vehicle.effectors[i].basis.get("trim", 0.0))
        return d

    def u0_prime(self, vehicle: Vehicle, *, full: bool = False) -> np.ndarray:
        """Revised nominal effort u0' = u0 - Bf (I - H) δ0' (eq 16).

        Lost effectors produce nothing at trim, so only the locked surfaces' efforts
        (even terms included) move into the demand. For a partial loss this drops
        eq 16's (1 − η_i) Bf δ0'_i term: the remaining fraction of that effector is
        re-trimmed with the others instead of keeping its nominal share (exact when
        its nominal input is zero, as for the surfaces in cruise). In an increment
        model a lost effector stops at absolute zero (:meth:`lost_increments`), so
        its trim effort moves into the demand too.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).
        full : bool
            On all six axes instead of the authority axes.

        Returns
        -------
        numpy.ndarray, shape (n,) or (6,)
        """
        u0 = vehicle.u0_full if full else vehicle.readonly("u0")
        lost = self.lost_increments(vehicle)
        if lost.any():
            return u0 - vehicle.effort(self.locked_inputs(vehicle) + lost, full=full)
        return u0 - self.locked_effort(vehicle, full=full)

    def frozen(self, vehicle: Vehicle, partners: bool = True) -> np.ndarray:
        """Effectors not to be resized: failed ones and, for surfaces, their partners.

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).
        partners : bool
            Also freeze the partner of each failed surface (its twin of the same role).

        Returns
        -------
        numpy.ndarray of bool, shape (m,)
        """
        mask = np.zeros(vehicle.m, dtype=bool)
        for f in self.failures:
            i = vehicle.index(f.effector)
            mask[i] = True
            partner = vehicle.effectors[i].partner
            if partners and partner is not None:
                mask[vehicle.index(partner)] = True
        return mask

    def variants(self, vehicle: Vehicle) -> list[FailureCase]:
        """Concrete cases: every symbolic lock bound resolved (``limits`` gives both).

        Parameters
        ----------
        vehicle : Vehicle
            The vehicle the case applies to (its effector names and limits).

        Returns
        -------
        list of FailureCase
            One case per combination of lock positions (a single case when none is symbolic).
        """
        self.check(vehicle)
        options = []
        for f in self.failures:
            if f.mode != "lock" or f.bound is None:
                options.append([f])
                continue
            e = vehicle.effector(f.effector)
            unit = "deg" if e.unit == "deg" else ""
            ends = {"max": [e.upper], "min": [e.lower], "limits": [e.upper, e.lower]}[f.bound]
            options.append([EffectorFailure(f.effector, "lock", position=p, unit=unit) for p in ends])
        return [FailureCase(tuple(combo)) for combo in itertools.product(*options)]

    def _require_concrete(self):
        if self.is_symbolic:
            raise InputError(
                f"failure {str(self)!r} has a symbolic lock bound; expand it with variants(vehicle) first",
                field="failure",
            )


@functools.lru_cache(maxsize=4096)
def _live_columns(case: FailureCase, names: tuple[str, ...]):
    """(diag H, live mask, live names) of ``case`` on effectors ``names`` (read-only, shared).

    None if the case names an effector that ``names`` lacks.
    """
    index = {n: i for i, n in reversed(list(enumerate(names)))}
    h = np.ones(len(names))
    for f in case.failures:
        if f.effector not in index:
            return None
        h[index[f.effector]] = f.effectiveness
    live = h > 0
    h.flags.writeable = live.flags.writeable = False
    return h, live, tuple(n for n, keep in zip(names, live) if keep)


def failure_state_matrix(vehicle, case: FailureCase, delta0: np.ndarray) -> np.ndarray:
    """A' = A + (2/u_b0) [B Bf δ0', 0_{9×8}] (eq 17-18, 77-80).

    ``Bf δ0'`` is the effort of every effector at the revised trim, even terms
    included (locked surfaces at their lock, lost effectors at zero). As the
    paper does ("generalizing to all effectors", eq 77), the 2/u_b0 airspeed
    dependence derived for surfaces (eq 69-76) is applied to rotors too. In hover
    (u_b0 = 0) the effort does not scale with airspeed and A' = A.
    """
    if vehicle.flight.u_b0 <= 0:
        return vehicle.A.copy()
    locked = [f.effector for f in case.failures if f.mode == "lock"]
    gain = np.where(np.isin(vehicle.names, locked), 1.0, case.H(vehicle))
    effort = vehicle.effort(delta0 * gain, full=True)
    A = vehicle.A.copy()
    A[:, 0] += 2.0 / vehicle.flight.u_b0 * (vehicle.B @ effort)
    return A


def lock_variants(vehicle, case: FailureCase | str) -> list[FailureCase]:
    """Shorthand for ``FailureCase.parse(case).variants(vehicle)``."""
    return FailureCase.parse(case).variants(vehicle)


def enumerate_cases(
    vehicle: Vehicle,
    *,
    modes: Sequence[str] = ("loss",),
    orders: Iterable[int] = (1, 2),
    effectors: Sequence[str] | None = None,
    kinds: Sequence[str] | None = None,
) -> list[FailureCase]:
    """All single/double/... failures of the chosen effectors, per mode.

    Locks are at both limits (symbolic ``lock@limits``; expand with
    :meth:`FailureCase.variants`). By default only surfaces lock in place; a rotor
    locks (its thrust stuck at a limit, as ``t1:lock@max`` writes it) when it is
    named in ``effectors`` or its kind is in ``kinds``. Combinations mix modes: an
    aileron lock with a rotor loss.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle whose effectors fail.
    modes : sequence of {'loss', 'lock'}
        Failure modes to combine.
    orders : iterable of int
        Numbers of simultaneous failures (1: single, 2: double, ...).
    effectors : sequence of str, optional
        Effectors that may fail (default: all).
    kinds : sequence of {'surface', 'rotor'}, optional
        Effector kinds that may fail (default: every kind).

    Returns
    -------
    list of FailureCase
        By order, then by combination in vehicle order.

    References
    ----------
    Pollet et al. 2023, the sizing paper, Tables 3 and 4 (every single and double failure of the
    surfaces).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> [str(c) for c in fts.enumerate_cases(veh, orders=[1], effectors=["rho1", "rho2"])]
    ['rho1:loss', 'rho2:loss']
    """
    bad_modes = sorted(set(modes) - {"loss", "lock"})
    if bad_modes:
        raise InputError(f"unknown failure modes {bad_modes}; expected 'loss' and/or 'lock'", field="modes")
    orders = list(orders)
    if any(not isinstance(k, (int, np.integer)) or k < 1 for k in orders):
        raise InputError(f"expected failure orders >= 1, got {orders}", field="orders")
    names = list(effectors) if effectors is not None else list(vehicle.names)
    for n in names:
        vehicle.index(n)
    options = []
    for n in names:
        e = vehicle.effector(n)
        if kinds is not None and e.kind not in kinds:
            continue
        if "loss" in modes:
            options.append(EffectorFailure(n, "loss"))
        if "lock" in modes and _locks(e, effectors, kinds):
            options.append(EffectorFailure(n, "lock", bound="limits"))
    cases = []
    for k in orders:
        for combo in itertools.combinations(options, k):
            if len({f.effector for f in combo}) == k:
                cases.append(FailureCase(combo))
    return cases


def _locks(effector, effectors, kinds) -> bool:
    """Whether :func:`enumerate_cases` locks ``effector``: a surface always, a rotor when asked for.

    A rotor is asked for by name (``effectors``) or by kind (``kinds: [rotor]``).
    """
    if effector.kind == "surface":
        return True
    return (effectors is not None and effector.name in effectors) or (
        kinds is not None and effector.kind in kinds
    )


class RepeatedFailureWarning(UserWarning):
    """A scenario lists the same failure case more than once; it is assessed once."""


def warn_repeated_failures(source, repeats) -> None:
    """One warning for every repeated failure case of a scenario file.

    ``repeats``: (case, where, where first) for each repeat, fields as ``failures[3]``.
    """
    shown = "; ".join(f"{case} ({where}, as {first})" for case, where, first in repeats[:5])
    more = f"; and {len(repeats) - 5} more" if len(repeats) > 5 else ""
    warnings.warn(
        f"{source}: {len(repeats)} failure case(s) listed twice, each assessed once: {shown}{more}",
        RepeatedFailureWarning,
        stacklevel=3,
    )
