"""The closed loop obeys its physics: trim holds, the linear response is exact, sweeps order.

Each test computes what it asserts from the model: the matrix exponential of the
sampled-data loop, the exact index of the failed system, runs that differ only in the
swept quantity.
"""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
from scipy.linalg import expm

import ftsizing as fts
from ftsizing.dynamics import Step, linear_plant, lqr_gain, simulate, simulate_many
from ftsizing.model.effector_dynamics import EffectorDynamics


def with_dynamics(vehicle, **fields):
    """``vehicle`` with every effector given ``EffectorDynamics(**fields)``."""
    dyn = EffectorDynamics(**fields)
    return dataclasses.replace(
        vehicle, effectors=tuple(dataclasses.replace(e, dynamics=dyn) for e in vehicle.effectors)
    )


@pytest.fixture(scope="module")
def fixed_wing():
    return fts.load_vehicle("fixed_wing_ultrastick25e")


@pytest.fixture(scope="module")
def hexacopter():
    return fts.load_vehicle("hexacopter_ppnnpn")


# ------------------------------------------------------------------ trim holds
@pytest.mark.parametrize("name", ["fixed_wing_ultrastick25e", "hexacopter_ppnnpn", "hybrid_fw_vtol"])
@pytest.mark.parametrize("allocator", ["pseudoinverse", "weighted_pseudoinverse", "wls_active_set"])
def test_without_failure_or_disturbance_the_state_stays_at_trim(name, allocator):
    vehicle = fts.load_vehicle(name)
    run = simulate(vehicle, "", allocator=allocator, duration=2.0, latency=0.0)
    assert np.max(np.abs(run.states)) <= 1e-12
    assert np.max(np.abs(run.positions - linear_plant(vehicle).delta0)) <= 1e-12
    assert run.verdict.passed


def test_the_trim_check_sees_a_disturbed_run(fixed_wing):
    """The same measure is far from zero once something moves the aircraft."""
    run = simulate(
        fixed_wing, "rho1:hold t=0.1", commands=[Step("phi", 0.05, 0.2)], duration=1.0, latency=0.0
    )
    assert np.max(np.abs(run.states)) > 1e-3


# ------------------------------------------------- linear step response, exactly
def analytic_step(vehicle, amplitude, start, duration, dt, tau=None, delay_steps=0, second=None):
    """The healthy loop by matrix exponential: ZOH plant (+ actuator), LQR, pseudoinverse, delay.

    States ``z = (x, δ − δ0[, δ̇])`` with ``ẋ = A x + M B_f (δ − δ0)`` and, with a lag,
    ``τ δ̇ = c − δ``, or with a second order ``(ω, ζ)``, ``δ̈ = ω² (c − δ) − 2ζω δ̇``; the
    command ``c − δ0 = B⁺ ν``, ``ν = −K (x − x_ref)``, is held over a step and applied
    ``delay_steps`` later. Exact discretisation: ``expm([[F, G], [0, 0]] dt)``.
    """
    plant = linear_plant(vehicle)
    K = lqr_gain(plant)
    P = np.linalg.pinv(plant.B_alloc)
    m = plant.m
    Bf = plant.M @ plant.Bl  # the rotors have no even term
    if second is not None:
        w, z = second
        Z, I = np.zeros((m, m)), np.eye(m)
        F = np.block(
            [
                [plant.A, Bf, np.zeros((9, m))],
                [np.zeros((m, 9)), Z, I],
                [np.zeros((m, 9)), -w * w * I, -2 * z * w * I],
            ]
        )
        G = np.vstack([np.zeros((9 + m, m)), w * w * I])
    elif tau is None:
        F, G = plant.A, Bf
    else:
        F = np.block([[plant.A, Bf], [np.zeros((m, 9)), -np.eye(m) / tau]])
        G = np.vstack([np.zeros((9, m)), np.eye(m) / tau])
    N = F.shape[0]
    E = expm(np.block([[F, G], [np.zeros((m, N + m))]]) * dt)
    Phi, Gam = E[:N, :N], E[:N, N:]
    T = round(duration / dt) + 1
    ref = np.zeros((T, 9))
    ref[np.arange(T) * dt >= start, 6] = amplitude
    z = np.zeros(N)
    history = [np.zeros(m)] * (delay_steps + 1)
    out = np.empty((T, 9))
    for k in range(T):
        out[k] = z[:9]
        history = [P @ (-K @ (z[:9] - ref[k])), *history[:-1]]
        z = Phi @ z + Gam @ history[-1]
    return out


@pytest.mark.parametrize(
    "dynamics, tau, delay_steps, dt, second",
    [
        ({}, None, 0, 0.005, None),
        ({"time_constant": 0.05}, 0.05, 0, 0.005, None),
        ({"time_constant": 0.05, "delay": 0.005}, 0.05, 2, 0.0025, None),
        ({"bandwidth": 80.0, "damping": 0.8}, None, 0, 0.00125, (80.0, 0.8)),
    ],
    ids=["ideal", "lag", "lag and delay", "second order"],
)
def test_a_healthy_step_response_equals_the_matrix_exponential(
    hexacopter, dynamics, tau, delay_steps, dt, second
):
    """RK4's error is (dt/τ)⁵ or (dt ω)⁵ per step: the delayed loop, nearer its margin, and the
    fast second-order actuator take a finer step."""
    vehicle = with_dynamics(hexacopter, **dynamics)
    amplitude, start, duration = math.radians(2.0), 0.1, 3.0
    run = simulate(
        vehicle, "", commands=[Step("phi", amplitude, start)], duration=duration, dt=dt, latency=0.0
    )
    plant = linear_plant(vehicle)
    assert not run.saturated.any()  # before any limit is reached, commands included
    assert np.all((run.commands > plant.lower) & (run.commands < plant.upper))
    expected = analytic_step(vehicle, amplitude, start, duration, dt, tau, delay_steps, second)
    assert np.max(np.abs(expected)) > 1e-2  # the step moves the aircraft
    np.testing.assert_allclose(run.states, expected, rtol=0, atol=1e-6 * np.max(np.abs(expected)))


def test_the_matrix_exponential_check_sees_a_wrong_lag(hexacopter):
    """The reference is sharp enough to tell a 50 ms lag from a 55 ms one."""
    vehicle = with_dynamics(hexacopter, time_constant=0.055)
    run = simulate(vehicle, "", commands=[Step("phi", math.radians(2.0), 0.1)], duration=3.0, latency=0.0)
    expected = analytic_step(vehicle, math.radians(2.0), 0.1, 3.0, 0.005, 0.05)
    assert np.max(np.abs(run.states - expected)) > 1e-6 * np.max(np.abs(expected)) * 10


# ------------------------------------------- a failure that cannot trim never recovers
@pytest.mark.parametrize(
    "name, failure",
    [
        ("fixed_wing_ultrastick25e", "tau_p:loss"),
        ("hexacopter_ppnnpn", "f1:loss, f2:loss"),
        ("hexacopter_pnpnpn", "f1:loss, f2:loss"),
    ],
)
def test_a_failure_with_a_negative_exact_index_is_never_judged_recovered(name, failure):
    vehicle = fts.load_vehicle(name)
    failed = fts.FailureCase.parse(failure).check(vehicle).failed_system(vehicle)
    assert float(fts.exact_index(failed.Bl, failed.Bnl, failed.lower, failed.upper, failed.u0)) < 0
    timed = ", ".join(f"{item.strip()} t=0.5" for item in failure.split(","))
    for allocator in ("pseudoinverse", "wls_active_set", "direct_allocation"):
        runs = simulate_many(vehicle, [timed] * 3, latency=[0.0, 0.1, 0.5], allocator=allocator, duration=6.0)
        assert [r.verdict.passed for r in runs] == [False] * 3, allocator
        assert not any(r.verdict.trimmed for r in runs)


def test_the_effort_rule_is_what_refuses_a_glide(fixed_wing):
    """Without thrust the linear model settles in a glide: bands and trim are met, the effort is not."""
    run = simulate(fixed_wing, "tau_p:loss t=0.5", latency=0.1, duration=10.0)
    m = run.metrics
    assert run.verdict.within_envelope and run.verdict.recovered and math.isfinite(m.trim_time)
    assert m.effort_deficit > 10 * fts.dynamics.Bounds().effort_tolerance
    assert not run.verdict.trimmed


def test_a_failure_that_can_trim_is_judged_recovered(fixed_wing):
    run = simulate(fixed_wing, "tau_p:loss=0.3 t=0.5", latency=0.1, duration=6.0)
    assert run.verdict.passed


# ----------------------------------------------------------------------- sweeps
def test_peak_deviation_does_not_decrease_as_detection_latency_grows(hexacopter):
    vehicle = with_dynamics(hexacopter, time_constant=0.05, rate_limit=30.0)
    latencies = [0.0, 0.02, 0.05, 0.1, 0.2, 0.4]
    runs = simulate_many(vehicle, ["f1:loss t=0.5"] * len(latencies), latency=latencies, duration=4.0)
    peaks = [r.metrics.peak_attitude for r in runs]
    assert peaks[-1] > 2 * peaks[0]  # the sweep is not flat
    assert all(b >= a * (1 - 1e-9) for a, b in itertools.pairwise(peaks)), peaks


def test_peak_deviation_does_not_decrease_as_the_rate_limit_shrinks(hexacopter):
    peaks = []
    for rate in (None, 120.0, 60.0, 40.0, 30.0, 25.0):
        vehicle = with_dynamics(hexacopter, time_constant=0.05, rate_limit=rate)
        peaks.append(simulate(vehicle, "f1:loss t=0.5", latency=0.05, duration=4.0).metrics.peak_attitude)
    assert peaks[-1] > 1.05 * peaks[0]
    assert all(b >= a * (1 - 1e-9) for a, b in itertools.pairwise(peaks)), peaks
