"""Failures in time: an onset, an optional end, and what the effector does.

The static failure strings (:mod:`ftsizing.model.failures`) say what is broken; a
timed failure also says when, and how the effector gets there. The types follow
NASA GUAM's failure generator (``Challenge_Problems/Generate_Failures.m``):

=================  ==========================  =============================================
type               text                        what happens from the onset
=================  ==========================  =============================================
hold               ``NAME:hold``               holds the position it had at the onset
runaway            ``NAME:runaway@max``        runs at its rate limit to a limit (``max``,
                                               ``min``) or to a position, and stays there
lock               ``NAME:lock@+10deg``        goes to the position at its rate limit, stays
post-actuator      ``NAME:loss=0.6``           loses a fraction F of its effect (eq 13's
loss                                           H = 1 − F; ``NAME:loss`` is F = 1)
pre-actuator       ``NAME:preloss=0.6``        its command is scaled by 1 − F before the
loss                                           actuator
reduced limits     ``NAME:limits@-5..+5deg``   new position limits
reduced rate       ``NAME:rate@20deg``         new rate limit (per second; ``deg`` for
                                               deg/s, otherwise the limits' unit per s)
reversal           ``NAME:reversal``           its command changes sign
=================  ==========================  =============================================

Times follow the item, in seconds: ``t=0.5`` (or with an ``s`` after the number) is
the onset (default 0, the static meaning: failed from the start) and ``end=1.5`` the
end of a temporary fault (default: permanent). Items are joined by ``,`` as static
ones; a time written after a comma (``rho1:runaway@+25deg,t=1``) belongs to the item
before it::

    TimedFailureCase.parse("rho1:runaway@max t=0.5, tau_p:loss=0.4 t=1 end=3")

Positions without a unit are in the effector's SI unit (a thrust setting, N, rad/s).
A YAML scenario may give the same as a mapping (:meth:`TimedFailure.from_mapping`):
``{effector: rho1, type: runaway, to: max, onset_s: 0.5}``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from ftsizing.io.errors import InputError

__all__ = ["FAILURE_TYPES", "TimedFailure", "TimedFailureCase"]

#: The failure types in time, in the order of the table above.
FAILURE_TYPES = ("hold", "runaway", "lock", "loss", "preloss", "limits", "rate", "reversal")

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_ITEM = re.compile(
    rf"^(?P<name>[A-Za-z_][A-Za-z0-9_]*)\s*:\s*(?P<type>[a-z]+)"
    rf"(?:\s*@\s*(?P<at>max|min|{_NUMBER}(?:\s*\.\.\s*{_NUMBER})?)\s*(?P<unit>deg|rad)?)?"
    rf"(?:\s*=\s*(?P<frac>{_NUMBER}))?"
    rf"(?P<times>(?:\s+(?:t|end)\s*=\s*{_NUMBER}\s*s?)*)\s*$"
)
_TIME = re.compile(rf"(?P<key>t|end)\s*=\s*(?P<value>{_NUMBER})\s*s?")
_TIME_ONLY = re.compile(rf"^\s*(?:(?:t|end)\s*=\s*{_NUMBER}\s*s?\s*)+$")

_EXPECTED = "expected NAME:TYPE[@POSITION|=FRACTION] [t=ONSET] [end=END] with TYPE one of " + ", ".join(
    FAILURE_TYPES
)


@dataclass(frozen=True)
class TimedFailure:
    """One effector failure with its onset and, for a temporary fault, its end.

    Attributes
    ----------
    effector : str
        Effector name.
    type : str
        One of :data:`FAILURE_TYPES`.
    onset : float
        Time of the onset, s (≥ 0).
    end : float or None
        End of a temporary fault, s (> onset); None: permanent.
    fraction : float or None
        ``loss`` and ``preloss``: the fraction F of effect (or command) lost, in (0, 1].
    position : float or None
        ``runaway`` and ``lock``: the target position, SI (rad for angles).
    bound : {'max', 'min'} or None
        ``runaway`` and ``lock``: a limit as the target instead of a position.
    limits : tuple of float or None
        ``limits``: the new (lower, upper) position limits, SI.
    rate : float or None
        ``rate``: the new rate limit, SI per second.
    angle : bool
        The values were written as angles (``deg`` or ``rad``): surfaces only.

    References
    ----------
    NASA's Generic Urban Air Mobility (GUAM) simulation, its failure types (hold, runaway, lock, loss,
    reduced limits, reversal) with onset and end.

    Examples
    --------
    >>> import ftsizing as fts
    >>> failure = fts.TimedFailureCase.parse("rho1:runaway@max t=0.5").failures[0]
    >>> failure.effector, failure.type, failure.onset
    ('rho1', 'runaway', 0.5)
    """

    effector: str
    type: str
    onset: float = 0.0
    end: float | None = None
    fraction: float | None = None
    position: float | None = None
    bound: str | None = None
    limits: tuple[float, float] | None = None
    rate: float | None = None
    angle: bool = False

    @property
    def permanent(self) -> bool:
        """The fault lasts to the end of the run."""
        return self.end is None

    def active(self, t: float) -> bool:
        """Whether the fault acts at time ``t`` (onset ≤ t < end).

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        bool
        """
        return self.onset <= t and (self.end is None or t < self.end)

    def __str__(self) -> str:
        body = f"{self.effector}:{self.type}"
        if self.type in ("runaway", "lock"):
            body += f"@{self.bound}" if self.bound else f"@{_show(self.position, self.angle)}"
        elif self.type in ("loss", "preloss"):
            body += "" if (self.type == "loss" and self.fraction == 1.0) else f"={self.fraction:g}"
        elif self.type == "limits":
            lo, hi = self.limits
            body += f"@{_show(lo, self.angle, unit=False)}..{_show(hi, self.angle)}"
        elif self.type == "rate":
            body += f"@{_show(self.rate, self.angle)}"
        body += f" t={self.onset:g}s"
        return body + ("" if self.end is None else f" end={self.end:g}s")

    @classmethod
    def parse(cls, text: str, *, source: str | None = None, field: str = "failure") -> TimedFailure:
        """Read one item, ``"rho1:runaway@max t=0.5"``.

        Parameters
        ----------
        text : str
            The item (see the module docstring for every form).
        source : str, optional
            The file the text comes from, named in errors.
        field : str
            The field named in errors.

        Returns
        -------
        TimedFailure

        Raises
        ------
        InputError
            A malformed item, an unknown type, a fraction outside (0, 1], a negative
            onset or an end not after the onset.
        """
        m = _ITEM.match(text.strip())
        if m is None:
            raise InputError(f"cannot read failure {text.strip()!r}; {_EXPECTED}", source=source, field=field)
        kind = m["type"]
        if kind not in FAILURE_TYPES:
            raise InputError(
                f"{text.strip()!r}: unknown failure type {kind!r}; "
                f"expected one of {', '.join(FAILURE_TYPES)}",
                source=source,
                field=field,
            )
        times = {t["key"]: float(t["value"]) for t in _TIME.finditer(m["times"] or "")}
        values = _values(kind, m, text.strip(), source, field)
        failure = cls(m["name"], kind, onset=times.get("t", 0.0), end=times.get("end"), **values)
        return failure.checked(source=source, field=field)

    @classmethod
    def from_mapping(cls, data: dict, *, source: str | None = None, field: str = "failure") -> TimedFailure:
        """Read the mapping form ``{effector, type, to | fraction | limits | rate, onset_s, end_s}``.

        ``to`` is ``max``, ``min`` or a position in the effector's SI unit; ``to_deg``,
        ``limits_deg`` and ``rate_deg_s`` take degrees.

        Parameters
        ----------
        data : dict
            The mapping.
        source : str, optional
            The file, named in errors.
        field : str
            The field named in errors.

        Returns
        -------
        TimedFailure

        Raises
        ------
        InputError
            Unknown or missing keys, or a value the text form would refuse.
        """
        allowed = {
            "effector",
            "type",
            "to",
            "to_deg",
            "fraction",
            "limits",
            "limits_deg",
            "rate",
            "rate_deg_s",
            "onset_s",
            "end_s",
        }
        if not isinstance(data, dict) or "effector" not in data or "type" not in data:
            raise InputError("expected a mapping with effector and type", source=source, field=field)
        unknown = sorted(set(data) - allowed)
        if unknown:
            raise InputError(
                f"unknown field {unknown[0]!r}; expected {', '.join(sorted(allowed))}",
                source=source,
                field=f"{field}.{unknown[0]}",
            )
        text = f"{data['effector']}:{data['type']}"
        deg = any(k in data for k in ("to_deg", "limits_deg", "rate_deg_s"))
        unit = "deg" if deg else ""
        if "to" in data or "to_deg" in data:
            text += f"@{data.get('to', data.get('to_deg'))}{unit if 'to_deg' in data else ''}"
        elif "limits" in data or "limits_deg" in data:
            lo, hi = data.get("limits", data.get("limits_deg"))
            text += f"@{lo}..{hi}{unit}"
        elif "rate" in data or "rate_deg_s" in data:
            text += f"@{data.get('rate', data.get('rate_deg_s'))}{unit}"
        if "fraction" in data:
            text += f"={data['fraction']}"
        text += f" t={data.get('onset_s', 0.0)}"
        if data.get("end_s") is not None:
            text += f" end={data['end_s']}"
        return cls.parse(text, source=source, field=field)

    def checked(self, *, source: str | None = None, field: str = "failure") -> TimedFailure:
        """This failure, once its times are checked (onset ≥ 0, end after onset).

        Parameters
        ----------
        source : str, optional
            The file, named in errors.
        field : str
            The field named in errors.

        Returns
        -------
        TimedFailure

        Raises
        ------
        InputError
            A negative or non-finite onset, or an end not after the onset.
        """
        if not (math.isfinite(self.onset) and self.onset >= 0.0):
            raise InputError(
                f"{self}: expected an onset t >= 0, got {self.onset:g}", source=source, field=field
            )
        if self.end is not None and not (math.isfinite(self.end) and self.end > self.onset):
            raise InputError(
                f"{self.effector}:{self.type}: the onset t={self.onset:g}s is not before the end "
                f"end={self.end:g}s; expected end > t",
                source=source,
                field=field,
            )
        return self

    def in_si(self, to_si: Callable[[float], float]) -> TimedFailure:
        """The failure with the values written without a unit converted by ``to_si``.

        Parameters
        ----------
        to_si : callable
            The effector's conversion from its display unit to SI (rpm → rad/s).

        Returns
        -------
        TimedFailure
        """
        if self.angle:
            return self
        return replace(
            self,
            position=None if self.position is None else to_si(self.position),
            limits=None if self.limits is None else (to_si(self.limits[0]), to_si(self.limits[1])),
            rate=None if self.rate is None else to_si(self.rate),
        )


def _show(value: float, angle: bool, unit: bool = True) -> str:
    return f"{math.degrees(value):+.6g}{'deg' if unit else ''}" if angle else f"{value:+.6g}"


def _values(kind: str, m: re.Match, text: str, source, field) -> dict:
    """The type's own values from a matched item; refuse what the type does not take."""
    at, frac, unit = m["at"], m["frac"], m["unit"]
    scale = math.radians if unit == "deg" else float
    wants_at = kind in ("runaway", "lock", "limits", "rate")
    if wants_at != (at is not None) or (frac is not None and kind not in ("loss", "preloss")):
        form = {
            "runaway": "NAME:runaway@max|min|POSITION",
            "lock": "NAME:lock@POSITION|max|min",
            "limits": "NAME:limits@LOWER..UPPER",
            "rate": "NAME:rate@RATE",
            "loss": "NAME:loss or NAME:loss=F",
            "preloss": "NAME:preloss=F",
        }.get(kind, f"NAME:{kind}")
        raise InputError(f"{text!r}: a {kind} failure is written {form}", source=source, field=field)
    out: dict = {"angle": unit is not None}
    if kind in ("loss", "preloss"):
        if frac is None and kind == "preloss":
            raise InputError(
                f"{text!r}: a preloss failure is written NAME:preloss=F", source=source, field=field
            )
        f = 1.0 if frac is None else float(frac)
        if not 0.0 < f <= 1.0:
            raise InputError(f"{text!r}: fraction must be in (0, 1], got {f:g}", source=source, field=field)
        out["fraction"] = f
    elif kind in ("runaway", "lock"):
        if at in ("max", "min"):
            out["bound"] = at
        else:
            out["position"] = scale(float(at))
    elif kind == "limits":
        if ".." not in at:
            raise InputError(f"{text!r}: expected NAME:limits@LOWER..UPPER", source=source, field=field)
        lo, hi = (scale(float(x)) for x in at.split(".."))
        if not lo < hi:
            raise InputError(f"{text!r}: expected lower < upper", source=source, field=field)
        out["limits"] = (lo, hi)
    elif kind == "rate":
        rate = scale(float(at))
        if not rate > 0:
            raise InputError(f"{text!r}: expected a rate limit > 0, got {at}", source=source, field=field)
        out["rate"] = rate
    return out


@dataclass(frozen=True)
class TimedFailureCase:
    """Failures in time that act in one run (empty: no failure).

    Attributes
    ----------
    failures : tuple of TimedFailure

    References
    ----------
    NASA's Generic Urban Air Mobility (GUAM) simulation, its failure types with onset and end.

    Examples
    --------
    >>> import ftsizing as fts
    >>> case = fts.TimedFailureCase.parse("rho1:runaway@max t=0.5, rho2:hold t=1")
    >>> [(f.effector, f.type, f.onset) for f in case.failures]
    [('rho1', 'runaway', 0.5), ('rho2', 'hold', 1.0)]
    """

    failures: tuple[TimedFailure, ...] = ()

    def __str__(self) -> str:
        return ", ".join(map(str, self.failures)) or "none"

    def __len__(self) -> int:
        return len(self.failures)

    @classmethod
    def parse(
        cls,
        text: str | TimedFailureCase | TimedFailure | list,
        *,
        source: str | None = None,
        field: str = "failure",
    ) -> TimedFailureCase:
        """Read ``"rho1:runaway@max t=0.5, tau_p:loss=0.4 t=1 end=3"``; ``""``/``"none"``: no failure.

        Parameters
        ----------
        text : str, TimedFailureCase, TimedFailure or list
            The items joined by ``,`` (a list may mix strings, mappings and failures).
        source : str, optional
            The file, named in errors.
        field : str
            The field named in errors.

        Returns
        -------
        TimedFailureCase

        Raises
        ------
        InputError
            A malformed item (:meth:`TimedFailure.parse`).
        """
        if isinstance(text, TimedFailureCase):
            return text
        if isinstance(text, TimedFailure):
            return cls((text,))
        if isinstance(text, list):
            items = []
            for i, item in enumerate(text):
                where = f"{field}[{i}]"
                if isinstance(item, TimedFailure):
                    items.append(item)
                elif isinstance(item, dict):
                    items.append(TimedFailure.from_mapping(item, source=source, field=where))
                else:
                    items.extend(cls.parse(str(item), source=source, field=where).failures)
            return cls(tuple(items))
        if not isinstance(text, str):
            raise InputError(
                f"expected failures as text, got {type(text).__name__}", source=source, field=field
            )
        if text.strip().lower() in ("", "none", "nominal"):
            return cls()
        pieces: list[str] = []
        for piece in text.split(","):
            if pieces and _TIME_ONLY.match(piece):
                pieces[-1] += " " + piece.strip()
            else:
                pieces.append(piece)
        return cls(tuple(TimedFailure.parse(p, source=source, field=field) for p in pieces))

    def check(
        self, names: Sequence[str], *, source: str | None = None, field: str = "failure"
    ) -> TimedFailureCase:
        """Refuse effectors the vehicle does not have.

        Parameters
        ----------
        names : sequence of str
            The vehicle's effector names.
        source : str, optional
            The file, named in errors.
        field : str
            The field named in errors.

        Returns
        -------
        TimedFailureCase
        """
        for f in self.failures:
            if f.effector not in names:
                raise InputError(
                    f"unknown effector {f.effector!r} in {f}; the vehicle has {', '.join(names)}",
                    source=source,
                    field=field,
                )
        return self
