"""The batched RK4 agrees with solve_ivp on a random sample of campaign scenarios."""

from __future__ import annotations

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.dynamics import Gust, simulate_many
from ftsizing.dynamics.campaign import random_failures
from ftsizing.model.failures_in_time import FAILURE_TYPES

#: Stated tolerance: the largest state difference, relative to the largest state deviation of
#: the sample. RK4's (dt λ)⁵ local error, with a rate-limit corner inside some steps.
TOLERANCE = 1e-5


@pytest.fixture(scope="module")
def sample():
    vehicle = fts.load_vehicle("fixed_wing_ultrastick25e")
    failures = random_failures(vehicle, 16, seed=7, duration=3.0, onset=(0.2, 1.0))
    options = {"latency": 0.05, "duration": 3.0, "disturbances": [Gust("w", 1.0, 0.3, 0.8)]}
    rk4 = simulate_many(vehicle, failures, **options)
    ref = simulate_many(vehicle, failures, method="solve_ivp", **options)
    return failures, rk4, ref


def test_the_sample_covers_the_failure_types(sample):
    failures, _, _ = sample
    drawn = {c.failures[0].type for c in failures}
    assert len(drawn) >= 6 and drawn <= set(FAILURE_TYPES)
    assert any(c.failures[0].permanent for c in failures) and not all(
        c.failures[0].permanent for c in failures
    )


def test_batch_rk4_agrees_with_solve_ivp(sample):
    _, rk4, ref = sample
    X = np.stack([r.states for r in rk4])
    Y = np.stack([r.states for r in ref])
    scale = np.max(np.abs(Y))
    assert scale > 1e-2  # the sample moves the aircraft
    assert np.max(np.abs(X - Y)) <= TOLERANCE * scale
    P = np.stack([r.positions for r in rk4]) - np.stack([r.positions for r in ref])
    assert np.max(np.abs(P)) <= TOLERANCE * np.pi


def test_the_agreement_check_sees_a_coarser_step():
    """Four times the step puts RK4 visibly off the reference: the tolerance is not slack."""
    vehicle = fts.load_vehicle("fixed_wing_ultrastick25e")
    failures = random_failures(vehicle, 4, seed=7, duration=3.0, onset=(0.2, 1.0))
    options = {"latency": 0.0, "duration": 3.0, "disturbances": [Gust("w", 1.0, 0.3, 0.8)]}
    coarse = simulate_many(vehicle, failures, dt=0.02, **options)
    ref = simulate_many(vehicle, failures, dt=0.02, method="solve_ivp", **options)
    X, Y = np.stack([r.states for r in coarse]), np.stack([r.states for r in ref])
    assert np.max(np.abs(X - Y)) > TOLERANCE * np.max(np.abs(Y))


def test_campaigns_are_reproducible():
    vehicle = fts.load_vehicle("fixed_wing_ultrastick25e")
    assert random_failures(vehicle, 50, seed=3) == random_failures(vehicle, 50, seed=3)
    assert random_failures(vehicle, 50, seed=3) != random_failures(vehicle, 50, seed=4)
