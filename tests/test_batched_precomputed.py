"""The XACAI of loss and lock cases from the healthy vehicle's shared facets, against the per-call path."""

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.authority import ZERO_TOL
from ftsizing.controllability.batched import vehicle_cases, xacai_cases
from ftsizing.controllability.facets import RANK_TOL
from ftsizing.controllability.kernel import ARRAY_PATH, OK
from ftsizing.controllability.shared_facets import NOT_SHARED, xacai_shared
from ftsizing.model.failures import FailureCase


def _per_call(Bl, Bnl, lower, upper, H, U0, degenerate):
    """xacai of every case's failed system: values, bindings as healthy columns, rank flags."""
    out = []
    for q in range(H.shape[0]):
        live = np.flatnonzero(H[q] > 0)
        h = H[q, live]
        idx = fts.xacai(
            Bl[:, live] * h, Bnl[:, live] * h, lower[live], upper[live], U0[q], degenerate=degenerate
        )
        out.append((idx.value, tuple(live[list(idx.binding)].tolist()), idx.full_rank))
    return out


def _assert_same(Bl, Bnl, lower, upper, H, U0, degenerate="min"):
    got = xacai_cases(Bl, Bnl, lower, upper, H, U0, degenerate=degenerate)
    for q, (value, binding, full) in enumerate(_per_call(Bl, Bnl, lower, upper, H, U0, degenerate)):
        assert got.values[q] == value, q  # to the last bit
        assert got.binding[q] == binding, q
        assert got.full_rank[q] == full, q


def _paper_sizing():
    study = fts.load_scenario("paper_sizing")
    vehicle = next(iter(study.vehicles.values()))
    cases = [c for e in study.entries for c in FailureCase.parse(e.case).check(vehicle).variants(vehicle)]
    return vehicle, vehicle_cases(vehicle, cases)


@pytest.mark.parametrize("degenerate", ["min", "skip"])
def test_paper_sizing_cases_take_the_shared_facets(degenerate):
    """All 66 cases (locks and losses: H of 0 and 1) answered by the shared pass, values as per call."""
    vehicle, (H, U0) = _paper_sizing()
    model = (vehicle.Bl, vehicle.Bnl, vehicle.lower, vehicle.upper)
    status = xacai_shared(*model, H, U0, skip=degenerate == "skip", rank_tol=RANK_TOL, zero_tol=ZERO_TOL)[0]
    assert (status == OK).all() and len(status) == 66
    _assert_same(*model, H, U0, degenerate)


def _random_vehicle(rng, m, twins):
    """Four axes, m effectors, even terms on some, ``twins`` parallel pairs (degenerate subsets)."""
    Bl = rng.normal(size=(4, m))
    Bnl = np.where(rng.random((4, m)) < 0.3, rng.normal(size=(4, m)), 0.0)
    for t in range(twins):
        a, b = 2 * t, 2 * t + 1
        f = rng.uniform(0.5, 2.0)
        Bl[:, b], Bnl[:, b] = f * Bl[:, a], f * Bnl[:, a]
    Bl *= 2.0 ** rng.integers(-6, 7, size=m)  # columns of very different sizes: effort scales differ by case
    lower = -rng.uniform(0.1, 1.0, m)
    upper = rng.uniform(0.1, 1.0, m)
    upper[-1], lower[-1] = 1.0, 0.0  # a rotor-like column
    return Bl, Bnl, lower, upper


def _loss_cases(rng, Bl, Bnl, lower, upper, c):
    """Random single and double failures, u0' from locked columns (H = 0) and random offsets."""
    m = Bl.shape[1]
    H = np.ones((c, m))
    U0 = np.zeros((c, 4))
    for q in range(c):
        dead = rng.choice(m, size=rng.integers(0, 3), replace=False)
        H[q, dead] = 0.0
        locked = rng.uniform(lower[dead], upper[dead])
        U0[q] = Bl[:, dead] @ locked + Bnl[:, dead] @ np.abs(locked)
        U0[q] += rng.normal(scale=0.2 * np.abs(Bl).max(), size=4) * (
            q % 3 == 0
        )  # some outside: negative index
    return H, U0


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("degenerate", ["min", "skip"])
def test_random_loss_and_lock_cases_equal_the_per_call_path(seed, degenerate):
    """Parallel pairs (degenerate subsets, some left out by their bound), mixed scales, u0' in and out."""
    rng = np.random.default_rng(seed)
    model = _random_vehicle(rng, int(rng.integers(6, 11)), twins=int(rng.integers(0, 3)))
    H, U0 = _loss_cases(rng, *model, 30)
    _assert_same(*model, H, U0, degenerate)


def test_a_partial_loss_and_too_few_columns_are_left_to_the_whole_kernel():
    """0 < H < 1 scales a column (its normals are its own); < 3 live columns is refused as per call."""
    rng = np.random.default_rng(3)
    model = _random_vehicle(rng, 7, twins=1)
    H, U0 = _loss_cases(rng, *model, 6)
    H[1, 2] = 0.4
    status = xacai_shared(*model, H, U0, skip=False, rank_tol=RANK_TOL, zero_tol=1e-9)[0]
    assert status[1] == NOT_SHARED and (status[[0, 2, 3, 4, 5]] != NOT_SHARED).all()
    _assert_same(*model, H, U0)
    H[4] = 0.0
    H[4, :2] = 1.0
    assert xacai_shared(*model, H, U0, skip=False, rank_tol=RANK_TOL, zero_tol=1e-9)[0][4] == NOT_SHARED
    with pytest.raises(fts.InputError):
        xacai_cases(*model, H, U0)


def test_a_rank_one_subset_is_handed_to_the_array_code():
    """Three parallel columns: a null space of dimension 3, which the compiled pass hands back."""
    rng = np.random.default_rng(5)
    Bl, Bnl, lower, upper = _random_vehicle(rng, 7, twins=0)
    Bl[:, 1], Bl[:, 2] = 2.0 * Bl[:, 0], -0.5 * Bl[:, 0]
    Bnl[:, :3] = 0.0
    H, U0 = _loss_cases(rng, Bl, Bnl, lower, upper, 8)
    H[0] = 1.0
    H[1, :] = 1.0
    H[1, 1] = 0.0
    status = xacai_shared(Bl, Bnl, lower, upper, H, U0, skip=False, rank_tol=RANK_TOL, zero_tol=1e-9)[0]
    assert status[0] == ARRAY_PATH and status[1] == OK  # without column 1 no three are parallel
    _assert_same(Bl, Bnl, lower, upper, H, U0)


def test_a_non_finite_effort_is_refused_as_per_call():
    rng = np.random.default_rng(1)
    model = _random_vehicle(rng, 6, twins=0)
    H, U0 = np.ones((2, 6)), np.zeros((2, 4))
    U0[1, 2] = np.inf
    with pytest.raises(fts.InputError, match="u0"):
        xacai_cases(*model, H, U0)


def test_a_vehicle_beyond_the_pair_table_size_runs_the_whole_kernel():
    """m = 26 at n = 4: its degenerate subsets' pair tables could pass 32 MB; the per-case kernel answers."""
    rng = np.random.default_rng(7)
    model = _random_vehicle(rng, 26, twins=1)
    H, U0 = _loss_cases(rng, *model, 3)
    status = xacai_shared(*model, H, U0, skip=False, rank_tol=RANK_TOL, zero_tol=ZERO_TOL)[0]
    assert (status == NOT_SHARED).all()
    _assert_same(*model, H, U0)


def test_case_authorities_are_the_same_batched_or_call_by_call(monkeypatch):
    """The study loops' XACAI: one call per case below BATCH_MIN_CASES, the batched pass from it on."""
    import ftsizing.controllability.assessment as assessment
    import ftsizing.controllability.batched as batched

    study = fts.load_scenario("paper_sizing")
    vehicle = next(iter(study.vehicles.values()))
    cases = [c for e in study.entries for c in FailureCase.parse(e.case).check(vehicle).variants(vehicle)]
    per_call = assessment.case_authorities(vehicle, cases, degenerate=study.degenerate)
    passes, xacai_of_cases = [], batched.xacai_of_cases

    def counted(*args, **kwargs):
        passes.append(1)
        return xacai_of_cases(*args, **kwargs)

    monkeypatch.setattr(batched, "xacai_of_cases", counted)
    assert len(cases) < assessment.BATCH_MIN_CASES
    monkeypatch.setattr(assessment, "BATCH_MIN_CASES", len(cases))
    batch = assessment.case_authorities(vehicle, cases, degenerate=study.degenerate)
    assert passes == [1] and len(batch) == 66
    assert batch == per_call  # values to the last bit and binding names, case by case
