"""Each failure type does to the effector what its definition says, and detection comes on time."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.dynamics import Doublet, linear_plant, simulate
from ftsizing.model.effector_dynamics import EffectorDynamics

DT = 0.005
RATE = math.radians(100.0)


@pytest.fixture(scope="module")
def vehicle():
    """The Ultra Stick with ideal, rate-limited servos (100 deg/s), the motor left ideal."""
    v = fts.load_vehicle("fixed_wing_ultrastick25e")
    servo = EffectorDynamics(rate_limit=RATE)
    effs = tuple(
        dataclasses.replace(e, dynamics=servo if e.kind == "surface" else EffectorDynamics())
        for e in v.effectors
    )
    return dataclasses.replace(v, effectors=effs)


ROLL = [Doublet("phi", math.radians(5.0), 0.2, 1.6)]


def column(run, name):
    return run.positions[:, run.effectors.index(name)]


def after(run, t0, t1=math.inf):
    return (run.times >= t0 - 1e-12) & (run.times < t1 - 1e-12)


def test_hold_keeps_the_position_of_the_onset(vehicle):
    run = simulate(vehicle, "rho1:hold t=0.5", commands=ROLL, duration=2.0, latency=0.2)
    rho1 = column(run, "rho1")
    k = round(0.5 / DT)
    assert np.all(rho1[after(run, 0.5)] == rho1[k - 1])
    assert abs(rho1[k - 1] - linear_plant(vehicle).delta0[0]) > 1e-4  # held away from trim


def test_runaway_goes_to_the_limit_at_the_rate_limit(vehicle):
    run = simulate(vehicle, "rho1:runaway@max t=0.5", duration=2.0, latency=0.1)
    rho1 = column(run, "rho1")
    moving = after(run, 0.5)[:-1] & (rho1[1:] < vehicle.effector("rho1").upper - 1e-12)
    steps = np.diff(rho1)[moving]
    assert steps.size > 10
    np.testing.assert_allclose(steps, RATE * DT, rtol=1e-12)
    assert rho1[-1] == vehicle.effector("rho1").upper


def test_lock_reaches_its_position_at_the_rate_limit(vehicle):
    target = math.radians(-10.0)
    run = simulate(vehicle, "eta1:lock@-10deg t=0.5", duration=2.0, latency=0.1)
    eta1 = column(run, "eta1")
    reach = abs(target - linear_plant(vehicle).delta0[2]) / RATE
    assert eta1[-1] == pytest.approx(target, abs=1e-15)
    assert np.all(eta1[after(run, 0.5 + reach + DT)] == eta1[-1])
    assert np.all(eta1[after(run, 0.5 + DT, 0.5 + reach - DT)] != eta1[-1])


def test_a_temporary_fault_ends(vehicle):
    run = simulate(vehicle, "rho1:hold t=0.3 end=0.8", commands=ROLL, duration=2.0, latency=0.1)
    rho1 = column(run, "rho1")
    held = after(run, 0.3, 0.8)
    assert np.ptp(rho1[held]) == 0.0
    assert np.ptp(rho1[after(run, 0.8, 1.9)]) > 1e-3  # it follows its commands again


def test_reversal_and_preloss_act_before_the_actuator(vehicle):
    """Before detection the servo goes to ``g c`` (within its rate limit)."""
    for text, g in (("rho1:reversal t=0.3", -1.0), ("rho1:preloss=0.6 t=0.3", 0.4)):
        run = simulate(vehicle, text, commands=ROLL, duration=1.0, latency=0.7)
        j = run.effectors.index("rho1")
        window = after(run, 0.3, 1.0)
        target = g * run.commands[window, j]
        moved = run.positions[window, j]
        free = ~run.saturated[window, j]
        assert free.sum() > 10
        np.testing.assert_allclose(moved[free], target[free], atol=1e-15)


def test_post_actuator_loss_scales_the_effect_not_the_position(vehicle):
    healthy = simulate(vehicle, "", commands=ROLL, duration=1.0)
    lost = simulate(vehicle, "rho1:loss=0.5 t=0.0", commands=ROLL, duration=1.0, latency=0.9)
    j = healthy.effectors.index("rho1")
    assert np.max(np.abs(lost.positions[:, j] - healthy.positions[:, j])) > 1e-4  # the loop reacts
    plant = linear_plant(vehicle)
    gain = np.ones(plant.m)
    gain[j] = 0.5
    achieved = plant.effort(lost.positions, gain)[:, plant.rows] - plant.F0[plant.rows]
    np.testing.assert_allclose(lost.nu_achieved, achieved, atol=1e-12)


def test_reduced_limits_bound_the_position(vehicle):
    run = simulate(vehicle, "rho2:limits@-2..+2deg t=0.4", commands=ROLL, duration=2.0, latency=0.1)
    rho2 = column(run, "rho2")[after(run, 0.4 + math.radians(25.0) / RATE)]
    assert np.max(np.abs(rho2)) <= math.radians(2.0) + 1e-15
    assert np.isclose(np.max(np.abs(rho2)), math.radians(2.0))


def test_a_reduced_rate_limit_slows_the_effector(vehicle):
    slow = math.radians(20.0)
    run = simulate(vehicle, "rho1:rate@20deg t=0.0", commands=ROLL, duration=2.0, latency=0.1)
    assert np.max(np.abs(np.diff(column(run, "rho1")))) <= slow * DT * (1 + 1e-12)
    assert np.isclose(np.max(np.abs(np.diff(column(run, "rho1")))), slow * DT)


@pytest.mark.parametrize("latency", [0.0, 0.05, 0.23])
def test_the_allocator_learns_of_the_failure_after_the_latency(vehicle, latency):
    run = simulate(vehicle, "rho1:hold t=0.5 end=1.5", duration=2.0, latency=latency)
    on = after(run, 0.5 + latency, 1.5 + latency)
    np.testing.assert_array_equal(run.detected, on)


def test_detection_changes_the_response(vehicle):
    """The revised allocator drives the healthy aileron; the healthy-model one does not know."""
    late = simulate(vehicle, "rho1:runaway@max t=0.5", duration=3.0, latency=2.4)
    soon = simulate(vehicle, "rho1:runaway@max t=0.5", duration=3.0, latency=0.0)
    assert soon.metrics.peak_attitude < late.metrics.peak_attitude


# ------------------------------------------------------------------------ metrics
def test_the_metrics_are_those_of_the_histories(vehicle):
    """Accumulated step by step, they equal their definitions applied to the kept histories."""
    runs = fts.simulate_many(
        vehicle, ["rho1:runaway@max t=0.5", "eta1:hold t=0.3 end=1", ""], commands=ROLL, duration=3.0
    )
    bounds = fts.dynamics.Bounds()
    for run in runs:
        e = run.states - run.reference
        att = np.max(np.abs(e[:, 6:8]), axis=1)
        rate = np.max(np.abs(e[:, 3:6]), axis=1)
        outside = np.flatnonzero((att > bounds.attitude_band) | (rate > bounds.rate_band))
        onset = min((f.onset for f in run.failures.failures), default=0.0)
        m = run.metrics
        assert m.peak_attitude == att.max() and m.peak_rate == rate.max()
        if outside.size == 0:
            assert m.recovery_time == 0.0
        elif outside[-1] == run.times.size - 1:
            assert m.recovery_time == math.inf
        else:
            assert m.recovery_time == pytest.approx(max(0.0, run.times[outside[-1] + 1] - onset), abs=1e-12)
        err = run.nu_commanded - run.nu_achieved
        np.testing.assert_allclose(m.allocation_error, np.sqrt(np.mean(err**2, axis=0)), rtol=1e-12)
        np.testing.assert_allclose(m.saturated_time, run.saturated.sum(axis=0) * DT, rtol=1e-12)
    assert runs[0].metrics.saturated_time[runs[0].effectors.index("rho1")] > 2.0  # ran away, stays at max


def test_a_campaign_without_histories_has_the_same_metrics(vehicle):
    failures = ["rho1:runaway@max t=0.5", "zeta:loss=0.5 t=0.2"]
    kept = fts.simulate_many(vehicle, failures, commands=ROLL, duration=2.0)
    lean = fts.simulate_many(vehicle, failures, commands=ROLL, duration=2.0, keep_histories=False)
    for a, b in zip(kept, lean):
        assert b.states is None
        assert a.metrics.peak_attitude == b.metrics.peak_attitude
        assert a.metrics.recovery_time == b.metrics.recovery_time
        assert a.verdict == b.verdict


@pytest.mark.parametrize("allocator", ["pseudoinverse", "weighted_pseudoinverse", "wls_active_set"])
def test_a_command_lost_entirely_leaves_the_effector_at_zero(vehicle, allocator):
    run = simulate(
        vehicle, "rho1:preloss=1 t=0.3", commands=ROLL, duration=2.0, latency=0.1, allocator=allocator
    )
    rho1 = column(run, "rho1")[after(run, 0.3 + math.radians(25.0) / RATE)]
    assert np.all(rho1 == 0.0)
    assert np.all(np.isfinite(run.states))
