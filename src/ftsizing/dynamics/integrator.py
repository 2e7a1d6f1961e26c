"""The batched closed loop: a fixed-step integrator over many runs at once.

Every step ``dt`` (the flight computer's period) of every run of the batch:

1. failures start or end, and the fault detection learns or forgets them
   (:mod:`ftsizing.dynamics.faults`);
2. the control law gives ``ν = −K (x − x_ref)`` (:mod:`ftsizing.dynamics.control_law`)
   and the allocator the desired positions (:mod:`ftsizing.dynamics.allocation_loop`);
3. the command goes through each effector's transport delay (whole steps), its
   before-actuator gain, and its position limits;
4. ideal and failure-driven effectors move at once, within their rate limit, and hold
   over the step (a zero-order hold); lagged and second-order ones are states;
5. the plant (:mod:`ftsizing.dynamics.plant`) and the actuator states are integrated
   over the step by the classical fourth-order Runge–Kutta method (Hairer, Nørsett &
   Wanner, *Solving Ordinary Differential Equations I*, §II.1), with the command held
   and the gust evaluated at the stage times.

The actuators follow

.. math::

    \\text{lag: } \\dot δ = \\mathrm{sat}_R\\!\\left(\\frac{c - δ}{τ}\\right), \\qquad
    \\text{second order: } \\ddot δ = ω^2 (c - δ) - 2ζω\\dot δ,\\ |\\dot δ| \\le R,

``τ`` being the spin-up or spin-down time of a rotor as the command is above or below
its setting. All runs share the vehicle, the controller, the commands and the gusts;
their failures and detection latencies differ. Everything is numpy over the batch, so
the cost of a step hardly grows with the number of runs (linear allocators are one
matrix product; the others are called once per step for the undetected runs together
and once per detected run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ftsizing.allocation import Allocator
from ftsizing.dynamics import signals
from ftsizing.dynamics.allocation_loop import AllocationModel, command_offset, healthy_model, revised_model
from ftsizing.dynamics.faults import FIXED, ActuatorState, acts_at, effector_state, events
from ftsizing.dynamics.metrics import MetricsAccumulator
from ftsizing.dynamics.plant import LinearPlant
from ftsizing.io.errors import InputError

__all__ = ["Histories", "run_batch"]


@dataclass(frozen=True)
class Histories:
    """Time histories of a batch of S runs over T steps (SI).

    Attributes
    ----------
    t : ndarray, shape (T,)
        Times, s.
    x : ndarray, shape (S, T, 9)
        States u v w p q r φ θ ψ, deviations from trim.
    x_ref : ndarray, shape (T, 9)
        The commanded reference.
    xdot : ndarray, shape (S, T, 9)
        State derivatives at the start of each step.
    delta : ndarray, shape (S, T, m)
        Effector positions.
    command : ndarray, shape (S, T, m)
        Positions the allocator asks for (before delay and failures).
    nu_cmd, nu_achieved : ndarray, shape (S, T, n)
        Commanded and achieved virtual control, ``F(δ) − F(δ0)`` on the authority axes.
    saturated : ndarray of bool, shape (S, T, m)
        Effector at a position limit or moving at its rate limit.
    detected : ndarray of bool, shape (S, T)
        The allocator uses a failure-revised model.
    """

    t: np.ndarray
    x: np.ndarray
    x_ref: np.ndarray
    xdot: np.ndarray
    delta: np.ndarray
    command: np.ndarray
    nu_cmd: np.ndarray
    nu_achieved: np.ndarray
    saturated: np.ndarray
    detected: np.ndarray


def _actuator_constants(plant: LinearPlant, dt: float) -> dict:
    dyn = [e.dynamics for e in plant.vehicle.effectors]
    up, down = np.array([d.lag_constants() for d in dyn]).T
    return {
        "order": np.array([d.order for d in dyn]),
        "tau_up": np.where(up > 0, up, 1.0),
        "tau_down": np.where(down > 0, down, 1.0),
        "omega": np.array([d.bandwidth or 0.0 for d in dyn]),
        "zeta": np.array([d.damping or 0.0 for d in dyn]),
        "rate": np.array([math.inf if d.rate_limit is None else d.rate_limit for d in dyn]),
        "delay": np.array([round(d.delay / dt) for d in dyn]),
    }


class _Batch:
    """The mutable arrays of a batch (one row per run)."""

    def __init__(self, plant, S, const):
        m = plant.m
        self.nominal = ActuatorState(
            np.zeros(m, bool),
            plant.delta0.copy(),
            np.ones(m),
            np.ones(m),
            plant.lower.copy(),
            plant.upper.copy(),
            const["rate"].copy(),
        )
        self.act = {k: np.tile(v, (S, 1)) for k, v in self.nominal.__dict__.items()}

    def set_actuators(self, run: int, state: ActuatorState) -> None:
        for k, v in state.__dict__.items():
            self.act[k][run] = v


def run_batch(
    plant: LinearPlant,
    K: np.ndarray,
    failures: list,
    latency: np.ndarray,
    allocator: Allocator,
    options: dict,
    *,
    duration: float,
    dt: float,
    commands=(),
    disturbances=(),
    method: str = "rk4",
    accumulator: MetricsAccumulator | None = None,
    keep_histories: bool = True,
) -> Histories | None:
    """Simulate S runs of the closed loop (module docstring).

    Parameters
    ----------
    plant : LinearPlant
        The plant about its healthy trim.
    K : ndarray, shape (n, 9)
        The control law's gain.
    failures : list of tuple of TimedFailure
        Per run, its failures in SI (:func:`ftsizing.dynamics.faults.resolve`).
    latency : ndarray, shape (S,)
        Per run, the detection latency, s.
    allocator : Allocator
        The allocator in the loop.
    options : dict
        Its options.
    duration, dt : float
        Length of the runs and the step, s.
    commands : sequence of Step or Doublet
        Reference commands.
    disturbances : sequence of Gust
        Gusts.
    method : {'rk4', 'solve_ivp'}
        The fixed-step RK4 of the module docstring, or, as a reference, the same loop with
        each step integrated by ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10, atol
        1e-12) over the whole batch, the gust evaluated where the solver asks.
    accumulator : MetricsAccumulator, optional
        Takes every step of every run (:mod:`ftsizing.dynamics.metrics`).
    keep_histories : bool
        Keep the time histories (memory S × T × (27 + 3 m + 2 n) numbers); a campaign
        that needs only the metrics passes False.

    Returns
    -------
    Histories or None
        None when ``keep_histories`` is False.
    """
    if method not in ("rk4", "solve_ivp"):
        raise InputError(f"unknown integration method {method!r}; expected rk4 or solve_ivp", field="method")
    S, m, n = len(failures), plant.m, len(plant.rows)
    accumulator = accumulator or MetricsAccumulator(S, m, n)
    T = round(duration / dt) + 1
    t = np.arange(T) * dt
    const = _actuator_constants(plant, dt)
    x_ref = signals.reference(commands, t)
    gust = [signals.wind(disturbances, t + c * dt) @ (-plant.A[:, :3].T) for c in (0.0, 0.5, 1.0)]

    batch = _Batch(plant, S, const)
    healthy = healthy_model(plant, allocator, options)
    models: list[AllocationModel] = [healthy] * S
    stacked = _Stacked(healthy, S) if allocator.linear else None
    schedule: dict[int, list] = {}
    for s, fs in enumerate(failures):
        for ev in events(fs, float(latency[s]), dt, T, s):
            schedule.setdefault(ev.step, []).append(ev)
    acting = [dict() for _ in range(S)]  # failure index -> position at onset
    known = [set() for _ in range(S)]

    order = const["order"]
    lag = order == 1
    second = order == 2
    omega2, two_zw = const["omega"] ** 2, 2 * const["zeta"] * const["omega"]
    BlM = plant.Bl.T @ plant.M.T
    BnlM = plant.Bnl.T @ plant.M.T
    F0M = plant.M @ plant.F0
    AT = plant.A.T
    rows = plant.rows
    Bl_a, Bnl_a = plant.Bl[rows].T, plant.Bnl[rows].T

    x = np.zeros((S, 9))
    d = np.tile(plant.delta0, (S, 1))
    r = np.zeros((S, m))
    maxd = int(const["delay"].max(initial=0))
    buffer = np.tile(plant.delta0, (maxd + 1, S, 1))
    cols = np.arange(m)

    H = (
        None
        if not keep_histories
        else {
            "x": np.empty((S, T, 9)),
            "xdot": np.empty((S, T, 9)),
            "delta": np.empty((S, T, m)),
            "command": np.empty((S, T, m)),
            "nu_cmd": np.empty((S, T, n)),
            "nu_achieved": np.empty((S, T, n)),
            "saturated": np.zeros((S, T, m), bool),
            "detected": np.zeros((S, T), bool),
        }
    )
    dead = np.zeros((S, m), bool)
    kgain = np.ones((S, m))
    kpre = np.ones((S, m))
    detected = np.zeros(S, bool)

    stateful = bool(lag.any() or second.any())
    still = np.zeros((S, m))

    def rates(xs, ds, rs, tgt, post, rate, g):
        xdot = xs @ AT + (post * ds) @ BlM + (post * np.abs(ds)) @ BnlM
        xdot += g - F0M
        if not stateful:  # every actuator ideal: nothing but the airframe to integrate
            return xdot, still, still
        tau = np.where(tgt >= ds, const["tau_up"], const["tau_down"])
        ddot = np.where(lag, np.clip((tgt - ds) / tau, -rate, rate), 0.0)
        ddot = np.where(second, np.clip(rs, -rate, rate), ddot)
        rdot = np.where(second, omega2 * (tgt - ds) - two_zw * rs, 0.0)
        return xdot, ddot, rdot

    for k in range(T):
        for ev in schedule.get(k, ()):
            s = ev.run
            fs = failures[s]
            if ev.kind in ("onset", "end"):
                _update_acting(acting[s], fs, k, dt, d[s], plant)
                state = effector_state(batch.nominal, [(fs[i], h, j) for i, (h, j) in acting[s].items()])
                batch.set_actuators(s, state)
            else:
                known[s] = {i for i, f in enumerate(fs) if acts_at(f, k, dt, float(latency[s]))}
                models[s] = _known_model(plant, allocator, options, [fs[i] for i in sorted(known[s])])
                dead[s], kgain[s], kpre[s] = models[s].dead, models[s].gain, models[s].pre
                if stacked is not None:
                    stacked.set(s, models[s])
                detected[s] = bool(known[s])
        act = batch.act

        # control law and allocation
        nu = -(x - x_ref[k]) @ K.T
        V = nu
        if detected.any():  # the offset is zero for a run whose allocator knows no failure
            V = nu.copy()
            V[detected] -= command_offset(plant, dead[detected], kgain[detected], d[detected])
        want = _allocate(plant, allocator, options, models, healthy, detected, V, stacked)
        c = np.clip(
            np.where(kpre != 1.0, want / np.where(kpre == 0.0, 1.0, kpre), want), plant.lower, plant.upper
        )

        # delay, before-actuator gain, limits
        buffer = np.roll(buffer, 1, axis=0)
        buffer[0] = c
        applied = buffer[const["delay"], :, cols].T if maxd else c
        tgt = np.clip(act["pre"] * applied, act["lower"], act["upper"])
        tgt = np.where(act["driven"], act["target"], tgt)

        # effectors that move at once (ideal, or driven by a failure)
        jump = (order == 0) | act["driven"]
        step = np.clip(tgt - d, -act["rate"] * dt, act["rate"] * dt)
        d_before = d.copy()
        d = np.where(jump, d + step, d)
        r = np.where(jump, 0.0, r)

        # the state at t_k, with the inputs that act over the step
        post, rate = act["post"], act["rate"]
        achieved = (post * d) @ Bl_a + (post * np.abs(d)) @ Bnl_a - plant.F0[rows]
        k1 = rates(x, d, r, tgt, post, rate, gust[0][k])
        x_k = x
        if k == T - 1:
            saturated = _saturated(d, d_before, act, dt)
        else:
            if method == "solve_ivp":
                x, d_new, r = _reference_step(
                    rates, (x, d, r), (tgt, post, rate), t[k], dt, plant, disturbances
                )
            elif not stateful:
                x, d_new = _rk4_airframe(x, AT, k1[0] - x @ AT - gust[0][k], [g[k] for g in gust], dt), d
            else:
                x, d_new, r = _rk4_step(rates, (x, d, r), k1, (tgt, post, rate), [g[k] for g in gust], dt)
            r = np.where(second, np.clip(r, -rate, rate), 0.0)
            saturated = _saturated(np.where(jump, d, d_new), d_before, act, dt) | _saturated(
                d_new, d, act, dt
            )
        accumulator.update(k, x_k, x_ref[k], k1[0], nu, achieved, saturated)
        if H is not None:
            for name, value in (
                ("x", x_k),
                ("xdot", k1[0]),
                ("delta", d),
                ("command", want),
                ("nu_cmd", nu),
                ("nu_achieved", achieved),
                ("saturated", saturated),
                ("detected", detected),
            ):
                H[name][:, k] = value
        if k < T - 1:
            d = np.where(jump, d, np.clip(d_new, plant.lower, plant.upper))

    return None if H is None else Histories(t=t, x_ref=x_ref, **H)


def _rk4_airframe(x, AT, force, gust, dt):
    """RK4 of ``ẋ = A x + f + g(t)`` with the effectors' forcing ``f`` held over the step.

    With ideal actuators the positions do not move within a step, so their forces and
    moments are computed once, not at every stage.
    """
    k1 = x @ AT + force + gust[0]
    k2 = (x + 0.5 * dt * k1) @ AT + force + gust[1]
    k3 = (x + 0.5 * dt * k2) @ AT + force + gust[1]
    k4 = (x + dt * k3) @ AT + force + gust[2]
    return x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def _rk4_step(rates, y, k1, held, gust, dt):
    """One classical Runge–Kutta step of ``y = (x, δ, δ̇)`` with the inputs held."""
    k2 = rates(*[a + 0.5 * dt * b for a, b in zip(y, k1)], *held, gust[1])
    k3 = rates(*[a + 0.5 * dt * b for a, b in zip(y, k2)], *held, gust[1])
    k4 = rates(*[a + dt * b for a, b in zip(y, k3)], *held, gust[2])
    return tuple(a + dt / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(y, k1, k2, k3, k4))


def _reference_step(rates, y, held, t0, dt, plant, disturbances):
    """The same step by ``solve_ivp`` (DOP853) over the flattened batch."""
    shapes = [a.shape for a in y]
    sizes = np.cumsum([a.size for a in y])[:-1]
    A_uvw = -plant.A[:, :3].T

    def f(t, flat):
        parts = [p.reshape(s) for p, s in zip(np.split(flat, sizes), shapes)]
        g = signals.wind(disturbances, np.array(t)) @ A_uvw
        return np.concatenate([r.ravel() for r in rates(*parts, *held, g)])

    sol = solve_ivp(
        f, (t0, t0 + dt), np.concatenate([a.ravel() for a in y]), method="DOP853", rtol=1e-10, atol=1e-12
    )
    return tuple(p.reshape(s) for p, s in zip(np.split(sol.y[:, -1], sizes), shapes))


def _update_acting(acting: dict, failures, k: int, dt: float, position: np.ndarray, plant) -> None:
    """Failures of one run that act at step ``k``, each with its effector's position at its onset."""
    for i, f in enumerate(failures):
        if not acts_at(f, k, dt):
            acting.pop(i, None)
        elif i not in acting:
            j = plant.vehicle.index(f.effector)
            acting[i] = (position[j], j)


def _saturated(d, d_prev, act, dt) -> np.ndarray:
    """At a position limit, or moved at the rate limit over the last step."""
    span = act["upper"] - act["lower"]
    at_limit = (d <= act["lower"] + 1e-9 * span) | (d >= act["upper"] - 1e-9 * span)
    at_rate = np.abs(d - d_prev) >= (1.0 - 1e-6) * act["rate"] * dt
    return at_limit | at_rate


class _Stacked:
    """A linear allocator's matrices and limits of every run, as (S, m, n) and (S, m) arrays."""

    def __init__(self, healthy: AllocationModel, S: int):
        self.P = np.tile(healthy.P, (S, 1, 1))
        self.lower = np.tile(healthy.lower, (S, 1))
        self.upper = np.tile(healthy.upper, (S, 1))

    def set(self, s: int, model: AllocationModel) -> None:
        self.P[s], self.lower[s], self.upper[s] = model.P, model.lower, model.upper


def _allocate(plant, allocator, options, models, healthy, detected, V, stacked) -> np.ndarray:
    """Desired positions for every run: the healthy runs together, each detected run alone."""
    if stacked is not None:
        if not detected.any():
            return np.clip(plant.delta0 + V @ healthy.P.T, healthy.lower, healthy.upper)
        U = np.einsum("smn,sn->sm", stacked.P, V)
        return np.clip(plant.delta0 + U, stacked.lower, stacked.upper)
    out = np.empty((V.shape[0], plant.m))
    idle = ~detected
    if idle.any():
        out[idle] = healthy.allocate(plant, allocator, V[idle], options)
    for s in np.flatnonzero(detected):
        out[s] = models[s].allocate(plant, allocator, V[s : s + 1], options)[0]
    return out


def _known_model(plant, allocator, options, known) -> AllocationModel:
    """The allocation model of what the fault detection knows about run ``s``."""
    if not known:
        return healthy_model(plant, allocator, options)
    m = plant.m
    dead, gain, pre = np.zeros(m, bool), np.ones(m), np.ones(m)
    lower, upper = plant.lower.copy(), plant.upper.copy()
    for f in known:
        j = plant.vehicle.index(f.effector)
        if f.type in FIXED:
            dead[j] = True
        elif f.type == "loss":
            gain[j] *= 1.0 - f.fraction
        elif f.type == "preloss":
            pre[j] *= 1.0 - f.fraction
        elif f.type == "reversal":
            pre[j] *= -1.0
        elif f.type == "limits":
            lower[j], upper[j] = f.limits
    dead |= pre == 0.0  # a command lost entirely: the effector sits at zero, as if locked there
    return revised_model(plant, allocator, options, dead=dead, gain=gain, pre=pre, lower=lower, upper=upper)
