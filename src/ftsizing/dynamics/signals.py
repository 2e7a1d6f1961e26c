"""Commands and disturbances: a step, a doublet and a gust.

A command moves the reference ``x_ref`` of one state (``phi``, ``theta``, ``p`` ...,
in SI: rad, rad/s, m/s); a gust is a body-axis wind velocity ``w_g`` on u, v or w in
the "1 − cosine" shape of the airworthiness standards (EASA CS-25.341; MIL-F-8785C
§3.7.3 for its use in flight-control design):

.. math::

    w_g(t) = \\frac{A}{2}\\left(1 - \\cos\\frac{2\\pi (t - t_0)}{T}\\right),\\quad t_0 \\le t \\le t_0 + T.

A doublet is ``+A`` for half its duration and ``−A`` for the other half.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.model.vehicle import STATES

__all__ = ["Doublet", "Gust", "Step", "reference", "wind"]


def _state(name: str, field: str, allowed=STATES) -> int:
    if name not in allowed:
        raise InputError(f"unknown state {name!r}; expected one of {', '.join(allowed)}", field=field)
    return STATES.index(name)


@dataclass(frozen=True)
class Step:
    """A step of ``amplitude`` (SI) in the reference of ``state`` at ``start`` (s)."""

    state: str
    amplitude: float
    start: float = 0.0

    def value(self, t: np.ndarray) -> np.ndarray:
        """The signal at times ``t``.

        Parameters
        ----------
        t : ndarray
            Times, s.

        Returns
        -------
        ndarray
            ``amplitude`` where ``t ≥ start``, else 0.
        """
        return np.where(t >= self.start, self.amplitude, 0.0)


@dataclass(frozen=True)
class Doublet:
    """``+amplitude`` from ``start`` for ``duration/2``, then ``−amplitude`` for ``duration/2``."""

    state: str
    amplitude: float
    start: float = 0.0
    duration: float = 1.0

    def value(self, t: np.ndarray) -> np.ndarray:
        """The signal at times ``t``.

        Parameters
        ----------
        t : ndarray
            Times, s.

        Returns
        -------
        ndarray
        """
        half = self.start + 0.5 * self.duration
        up = (t >= self.start) & (t < half)
        down = (t >= half) & (t < self.start + self.duration)
        return self.amplitude * (up.astype(float) - down.astype(float))


@dataclass(frozen=True)
class Gust:
    """A "1 − cosine" gust of peak ``amplitude`` (m/s) on body axis ``axis`` (u, v or w)."""

    axis: str
    amplitude: float
    start: float = 0.0
    duration: float = 1.0

    def value(self, t: np.ndarray) -> np.ndarray:
        """The gust velocity at times ``t`` (module docstring).

        Parameters
        ----------
        t : ndarray
            Times, s.

        Returns
        -------
        ndarray
        """
        inside = (t >= self.start) & (t <= self.start + self.duration)
        shape = 0.5 * self.amplitude * (1.0 - np.cos(2.0 * math.pi * (t - self.start) / self.duration))
        return np.where(inside, shape, 0.0)


def _check(signal, field: str) -> None:
    for name in ("amplitude", "start", "duration"):
        value = getattr(signal, name, 0.0)
        if not math.isfinite(value):
            raise InputError(f"expected a finite {name}, got {value}", field=f"{field}.{name}")
    if getattr(signal, "start", 0.0) < 0 or getattr(signal, "duration", 1.0) <= 0:
        raise InputError("expected start >= 0 and duration > 0", field=field)


def reference(commands, t: np.ndarray) -> np.ndarray:
    """The state reference ``x_ref(t)`` of the commands, shape ``t.shape + (9,)``.

    Parameters
    ----------
    commands : sequence of Step or Doublet
        Commands; those on one state add up.
    t : ndarray
        Times, s.

    Returns
    -------
    ndarray
    """
    out = np.zeros(np.shape(t) + (9,))
    for i, c in enumerate(commands):
        if not isinstance(c, (Step, Doublet)):
            raise InputError(f"expected a Step or a Doublet, got {type(c).__name__}", field=f"commands[{i}]")
        _check(c, f"commands[{i}]")
        out[..., _state(c.state, f"commands[{i}].state")] += c.value(t)
    return out


def wind(disturbances, t: np.ndarray) -> np.ndarray:
    """The body-axis wind velocity ``w_g(t)`` on u v w, shape ``t.shape + (3,)``.

    Parameters
    ----------
    disturbances : sequence of Gust
        Gusts; those on one axis add up.
    t : ndarray
        Times, s.

    Returns
    -------
    ndarray
    """
    out = np.zeros(np.shape(t) + (3,))
    for i, g in enumerate(disturbances):
        if not isinstance(g, Gust):
            raise InputError(f"expected a Gust, got {type(g).__name__}", field=f"disturbances[{i}]")
        _check(g, f"disturbances[{i}]")
        out[..., _state(g.axis, f"disturbances[{i}].axis", ("u", "v", "w"))] += g.value(t)
    return out
