"""The batched XACAI of a study's failure cases against the per-call path, case by case."""

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.batched import vehicle_cases, xacai_cases, xacai_of_cases
from ftsizing.model.failures import FailureCase


def _concrete(study, vehicle):
    cases = []
    for entry in study.entries:
        if study.vehicles[entry.vehicle] is vehicle:
            cases += FailureCase.parse(entry.case).check(vehicle).variants(vehicle)
    return cases


@pytest.mark.parametrize("name", ["paper_sizing", "paper_loss_of_effectiveness", "m600_octo"])
def test_batched_equals_per_call(name):
    """Every case's value to the last bit, and its binding subset, as xacai on its failed system."""
    study = fts.load_scenario(name)
    for vehicle in study.vehicles.values():
        cases = _concrete(study, vehicle)
        got = xacai_of_cases(vehicle, cases, degenerate=study.degenerate)
        for q, case in enumerate(cases):
            fs = case.failed_system(vehicle)
            ref = fts.xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate=study.degenerate)
            assert got.values[q] == ref.value, str(case)
            assert got.binding[q] == tuple(np.flatnonzero(fs.live)[list(ref.binding)].tolist())
            assert got.full_rank[q] == ref.full_rank


def test_paper_sizing_has_its_66_cases():
    study = fts.load_scenario("paper_sizing")
    vehicle = next(iter(study.vehicles.values()))
    assert len(_concrete(study, vehicle)) == 66


def test_cases_the_kernel_hands_back_take_the_per_call_path():
    """Six axes (no compiled batch) and a planted NaN effort: answered or refused as xacai does."""
    rng = np.random.default_rng(0)
    Bl, Bnl = rng.normal(size=(6, 8)), np.zeros((6, 8))
    lower, upper = np.zeros(8), np.ones(8)
    H = np.ones((3, 8))
    H[1, 2] = 0.0
    H[2, 5] = 0.4
    U0 = np.tile(Bl @ (0.5 * upper), (3, 1))
    got = xacai_cases(Bl, Bnl, lower, upper, H, U0)
    for q in range(3):
        live = H[q] > 0
        ref = fts.xacai(Bl[:, live] * H[q, live], Bnl[:, live], lower[live], upper[live], U0[q])
        assert got.values[q] == ref.value
    B4 = rng.normal(size=(4, 6))
    U0 = np.zeros((2, 4))
    U0[1, 0] = np.nan
    with pytest.raises(fts.InputError, match="u0"):
        xacai_cases(B4, np.zeros((4, 6)), -np.ones(6), np.ones(6), np.ones((2, 6)), U0)


def test_vehicle_cases_are_the_failed_systems():
    study = fts.load_scenario("paper_lock_in_place")
    vehicle = next(iter(study.vehicles.values()))
    cases = _concrete(study, vehicle)
    H, U0 = vehicle_cases(vehicle, cases)
    for q, case in enumerate(cases):
        fs = case.failed_system(vehicle)
        np.testing.assert_array_equal(H[q] > 0, fs.live)
        np.testing.assert_array_equal(vehicle.Bl[:, fs.live] * H[q, fs.live], fs.Bl)
        np.testing.assert_array_equal(U0[q], fs.u0)
