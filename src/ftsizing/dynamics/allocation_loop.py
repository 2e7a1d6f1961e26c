"""The allocator in the loop: the model it uses before and after fault detection.

Before a failure is detected the allocator solves the healthy problem about trim,
``B u = ν`` with ``δ_min − δ0 ≤ u ≤ δ_max − δ0`` and ``B`` the healthy linearised
effectiveness (:attr:`ftsizing.dynamics.plant.LinearPlant.B_alloc`). After detection
and isolation it uses the failure-revised model, the dynamic counterpart of the
static failure matrix H (sizing paper eq 13-16):

- an effector that is held, ran away or locked is dropped from ``B``; its measured
  position's effect is moved to the command, as eq 16 moves a locked surface's effort
  into u0';
- a loss after the actuator scales its column by ``1 − F`` (eq 14), and the lost part
  of its trim effort is moved to the command;
- a loss before the actuator and a reversal are inverted in the command path (the
  command sent is ``δ_des / g``); the reachable positions shrink to ``g·[δ_min, δ_max]``;
- reduced position limits become the allocator's limits.

So the allocator solves ``B' u = ν − ν_off`` with

.. math::

    ν_{off} = \\left[\\sum_{j\\,\\text{dead}} g_j F_j(δ_j) + \\sum_{j\\,\\text{live}} g_j F_j(δ_{0,j})
              - F(δ_0)\\right]_{\\text{authority axes}}.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ftsizing.allocation import Allocator
from ftsizing.dynamics.plant import LinearPlant

__all__ = ["AllocationModel", "healthy_model", "revised_model"]


@dataclass(frozen=True)
class AllocationModel:
    """What the allocator knows about the effectors.

    Attributes
    ----------
    dead : ndarray of bool, shape (m,)
        Effectors whose position it no longer commands (held, ran away, locked).
    gain : ndarray, shape (m,)
        Their known after-actuator effect g (1 healthy).
    pre : ndarray, shape (m,)
        Known before-actuator gain, inverted in the command path (1 healthy).
    lower, upper : ndarray, shape (m,)
        Limits of the desired positions ``δ_des``, SI (dead effectors: their trim).
    P : ndarray, shape (m, n) or None
        The allocator matrix of a linear allocator (zero rows for dead effectors).
    """

    dead: np.ndarray
    gain: np.ndarray
    pre: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    P: np.ndarray | None = None

    def columns(self, plant: LinearPlant) -> np.ndarray:
        """The allocator's effectiveness ``B'`` of the live effectors (n, m_live).

        Parameters
        ----------
        plant : LinearPlant
            The plant (its healthy linearised model).

        Returns
        -------
        ndarray
        """
        return (plant.B_alloc * self.gain)[:, ~self.dead]

    def allocate(self, plant: LinearPlant, allocator: Allocator, V: np.ndarray, options: dict) -> np.ndarray:
        """Desired positions ``δ_des`` (N, m) for the commands ``V`` (N, n), within the limits.

        Parameters
        ----------
        plant : LinearPlant
            The plant.
        allocator : Allocator
            A registered allocator (``ftsizing.allocation.ALLOCATORS``).
        V : ndarray, shape (N, n)
            Commands ``ν − ν_off``.
        options : dict
            The allocator's options.

        Returns
        -------
        ndarray, shape (N, m)
        """
        delta0 = plant.delta0
        live = ~self.dead
        out = np.broadcast_to(delta0, (V.shape[0], delta0.size)).copy()
        if not live.any():
            return out
        lo, hi = self.lower[live] - delta0[live], self.upper[live] - delta0[live]
        if self.P is not None:
            U = V @ self.P[live].T
        else:
            U = allocator.allocate_many(self.columns(plant), lo, hi, V, **options).U
        out[:, live] += np.clip(U, lo, hi)
        return out


def _matrix(
    plant: LinearPlant, allocator: Allocator, model: AllocationModel, options: dict
) -> np.ndarray | None:
    if not allocator.linear:
        return None
    live = ~model.dead
    P = np.zeros((plant.m, len(plant.rows)))
    if live.any():
        lo, hi = model.lower[live] - plant.delta0[live], model.upper[live] - plant.delta0[live]
        P[live] = allocator.matrix(model.columns(plant), lo, hi, **options)
    return P


def healthy_model(plant: LinearPlant, allocator: Allocator, options: dict) -> AllocationModel:
    """The healthy allocation model (every effector live, nominal limits).

    Parameters
    ----------
    plant : LinearPlant
        The plant.
    allocator : Allocator
        The allocator in the loop.
    options : dict
        Its options.

    Returns
    -------
    AllocationModel
    """
    m = plant.m
    model = AllocationModel(np.zeros(m, bool), np.ones(m), np.ones(m), plant.lower.copy(), plant.upper.copy())
    return AllocationModel(**{**model.__dict__, "P": _matrix(plant, allocator, model, options)})


def revised_model(
    plant: LinearPlant,
    allocator: Allocator,
    options: dict,
    *,
    dead: np.ndarray,
    gain: np.ndarray,
    pre: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
) -> AllocationModel:
    """The failure-revised allocation model (module docstring).

    Parameters
    ----------
    plant : LinearPlant
        The plant.
    allocator : Allocator
        The allocator in the loop.
    options : dict
        Its options.
    dead, gain, pre : ndarray, shape (m,)
        Dropped effectors, known after- and before-actuator gains.
    lower, upper : ndarray, shape (m,)
        The actuators' position limits as known (reduced ones included).

    Returns
    -------
    AllocationModel
    """
    a, b = pre * plant.lower, pre * plant.upper
    lo = np.maximum(np.minimum(a, b), lower)
    hi = np.minimum(np.maximum(a, b), upper)
    lo = np.where(dead, plant.delta0, np.minimum(lo, hi))
    hi = np.where(dead, plant.delta0, hi)
    model = AllocationModel(dead.copy(), gain.copy(), pre.copy(), lo, hi)
    return AllocationModel(**{**model.__dict__, "P": _matrix(plant, allocator, model, options)})


def command_offset(plant: LinearPlant, dead: np.ndarray, gain: np.ndarray, delta: np.ndarray) -> np.ndarray:
    """``ν_off`` of the module docstring for rows of models and positions.

    Parameters
    ----------
    plant : LinearPlant
        The plant.
    dead, gain : ndarray, shape (S, m)
        Per run: dropped effectors and known after-actuator gains.
    delta : ndarray, shape (S, m)
        Measured positions.

    Returns
    -------
    ndarray, shape (S, n)
    """
    d0 = plant.delta0
    lin = np.where(dead, gain * delta, gain * d0) - d0
    even = np.where(dead, gain * np.abs(delta), gain * np.abs(d0)) - np.abs(d0)
    return lin @ plant.Bl[plant.rows].T + even @ plant.Bnl[plant.rows].T
