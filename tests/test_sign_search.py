"""Branch and bound over the sign patterns (module sign_search) against full enumeration.

Exactness claim under test (sign_search module docstring): the value found is
one of the patterns' own exact solves, so J_bb ≥ J_enum, and no pattern better
than J_bb − τ was pruned, τ = max(ATOL, RTOL·|J|), so J_bb ≤ J_enum + τ. With
λ > 0 (and ε > 0 for the sizing) every pattern's convex problem is strictly
convex, so on random data the optimum is unique and δ (and K) must match too.
"""

import itertools
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import ftsizing as fts
from ftsizing.controllability import trim as trim_module
from ftsizing.controllability.sign_search import (
    ATOL,
    RTOL,
    Relaxation,
    RelaxationFailed,
    search,
    secant,
    tolerance,
)
from ftsizing.controllability.trim import _solve_pattern, sign_patterns
from ftsizing.io.errors import InputError
from ftsizing.sizing import EPSILON, LAMBDA, size_case
from ftsizing.sizing import problem as sizing_problem
from ftsizing.sizing.cut_pool import initial_pool
from ftsizing.sizing.exact import solve_pattern as solve_sizing_pattern
from ftsizing.sizing.problem import bind

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from baselines import random_vehicle

VTOL = ("tau1", "tau2", "tau3", "tau4")


def _close(j_bb, j_enum):
    """J_enum − 1e-15 ≤ J_bb ≤ J_enum + τ (module docstring)."""
    assert j_bb >= j_enum - 1e-15 - 1e-12 * abs(j_enum)
    assert j_bb <= j_enum + tolerance(j_enum) + 1e-12 * abs(j_enum)


# ---------------------------------------------------------------- the pieces
@settings(max_examples=30)
@given(lo=st.floats(-5, -1e-3), hi=st.floats(1e-3, 5), k=st.floats(0.5, 4))
def test_secant_is_the_chord_of_abs_on_the_box_and_scales_with_k(lo, hi, k):
    a, b = secant(lo, hi)
    for x in (lo, hi):
        assert a * x + b == pytest.approx(abs(x), rel=1e-12, abs=1e-12)
    d = np.linspace(lo, hi, 101)
    assert np.all(np.abs(d) <= a * d + b + 1e-12)
    # on [k lo, k hi] the chord is a w + b k (sizing.sign_bnb module docstring)
    for w in (k * lo, k * hi):
        assert a * w + b * k == pytest.approx(abs(w), rel=1e-12, abs=1e-12)


def _brute(values):
    k = int(np.log2(len(values)))
    pats = list(itertools.product((1.0, -1.0), repeat=k))
    return pats, {p: v for p, v in zip(pats, values)}


@settings(max_examples=40)
@given(seed=st.integers(0, 2**31 - 1), k=st.integers(1, 7), fail=st.floats(0, 0.5))
def test_search_finds_the_best_pattern_with_any_valid_bound(seed, k, fail):
    """Synthetic leaves and bounds (valid but loose, some relaxations failing, some infeasible)."""
    rng = np.random.default_rng(seed)
    values = rng.normal(size=2**k)
    values[rng.random(2**k) < 0.2] = np.inf  # infeasible patterns
    pats, value = _brute(values)

    def below(fix):
        return [p for p in pats if all(f == 0 or f == s for f, s in zip(fix, p))]

    def relax(fix):
        if rng.random() < fail:
            raise RelaxationFailed("synthetic")
        sub = below(fix)
        best = min(value[p] for p in sub)
        if not np.isfinite(best):
            return None
        guess = np.array(sub[rng.integers(len(sub))])
        return Relaxation(best - rng.exponential(0.5), guess, rng.random(k))

    def leaf(signs):
        v = value[tuple(signs)]
        return None if not np.isfinite(v) else (v, tuple(signs))

    res = search(k, relax, leaf)
    if np.all(np.isinf(values)):
        assert res.solution is None and res.value == np.inf
        return
    j = int(np.argmin(values))
    assert res.value == values[j]
    assert res.solution == pats[j]  # ties impossible on continuous data


# ------------------------------------------------------------- trim, random
def _random_trim(rng, s, rotors, scale, density):
    n, m = 4, s + rotors
    Bl = rng.normal(size=(n, m)) * 2
    Bnl = np.zeros((n, m))
    mask = rng.random((n, s)) < density
    Bnl[:, :s] = np.where(mask, rng.normal(size=(n, s)) * 2, 0.0)
    lower = np.r_[-rng.uniform(0.1, 1, s), np.zeros(rotors)]
    upper = np.r_[rng.uniform(0.1, 1, s), np.ones(rotors)]
    return Bl, Bnl, lower, upper, rng.normal(size=n) * scale


def _all_patterns(Bl, Bnl, lower, upper, u, lam):
    return [_solve_pattern(Bl, Bnl, u, lam, *p) for p in sign_patterns(Bnl, lower, upper)]


@settings(max_examples=60)
@given(
    seed=st.integers(0, 2**31 - 1),
    s=st.integers(0, 8),
    rotors=st.integers(0, 4),
    scale=st.sampled_from([0.3, 2.0, 8.0]),
    density=st.sampled_from([0.3, 0.7, 1.0]),
    lam=st.sampled_from([1e-6, 1e-3, 0.0]),
)
def test_trim_bnb_same_optimum_as_enumeration(seed, s, rotors, scale, density, lam):
    rng = np.random.default_rng(seed)
    P = _random_trim(rng, s, max(rotors, 3 - s), scale, density)  # m ≥ n − 1
    bb = fts.trim(*P, lam=lam, sign_search="bnb")
    en = fts.trim(*P, lam=lam, sign_search="enumerate")
    _close(bb.objective, en.objective)
    assert np.all(bb.delta >= P[2] - 1e-12) and np.all(bb.delta <= P[3] + 1e-12)
    r = P[0] @ bb.delta + P[1] @ np.abs(bb.delta) - P[4]
    assert bb.residual == pytest.approx(np.linalg.norm(r), rel=1e-12, abs=1e-15)
    assert bb.patterns <= en.patterns
    if lam > 0:
        _same_delta_where_unique(P, lam, bb, en)


def _same_delta_where_unique(P, lam, bb, en):
    """δ_bb = δ_enum unless another pattern with a different δ is within 2τ of the optimum."""
    sols = _all_patterns(*P, lam)
    assert min(o for o, _, _ in sols) == pytest.approx(en.objective, rel=1e-15, abs=1e-15)
    others = [o for o, _, d in sols if np.abs(d - en.delta).max() > 1e-7]
    if not others or min(others) > en.objective + 2 * tolerance(en.objective):
        np.testing.assert_allclose(bb.delta, en.delta, atol=1e-9)
        return True
    return False


def test_trim_bnb_is_sub_exponential_on_16_surfaces():
    rng = np.random.default_rng(16)
    for _ in range(3):
        P = _random_trim(rng, 16, 4, 2.0, 0.5)
        r = fts.trim(*P)  # default: branch and bound
        assert r.patterns + r.nodes < 2**10  # against 2^16 = 65536 patterns
        assert np.all(r.delta >= P[2]) and np.all(r.delta <= P[3])


# ---------------------------------------------------------- sizing, random
def _pattern_optima(veh, case, kw):
    """Every sign pattern's eq 52 optimum against the initial pool: (J, [K, w]) per pattern."""
    b = bind(veh, case, **{k: v for k, v in kw.items() if k != "sign_search"})
    pool = initial_pool(b)
    out = []
    for p in sign_patterns(b.Bnl, b.lower, b.upper):
        sol = solve_sizing_pattern(b, p, pool, "weighted", LAMBDA, EPSILON)[0]
        if sol is not None:
            out.append((sol.objective(LAMBDA, EPSILON), np.r_[sol.K, sol.w]))
    return out


def _same_sizing(bb, en, veh, case, kw):
    """Same status and optimum; same K and δ unless the optimum is a tie (checked then)."""
    assert bb.status == en.status, (bb.reason, en.reason)
    if not en.ok:
        return True
    _close(bb.objective, en.objective)
    assert bb.authority >= bb.required - 1e-9
    if np.allclose(bb.K, en.K, atol=1e-6) and np.allclose(bb.delta0, en.delta0, atol=1e-6):
        return True
    # a different optimum: only allowed when two patterns with different (K, w) tie within 2τ
    assert bb.cuts == en.cuts == 0
    near = [x for J, x in _pattern_optima(veh, case, kw) if J <= en.objective + 2 * tolerance(en.objective)]
    assert any(np.abs(x - near[0]).max() > 1e-6 for x in near), str(case)
    return False


@settings(max_examples=25)
@given(
    seed=st.integers(0, 2**31 - 1),
    n_surf=st.integers(2, 8),
    n_rot=st.integers(2, 4),
    alpha=st.sampled_from([0.25, 0.5, 1.0]),
    failure=st.sampled_from(["rotor", "lock"]),
    cap=st.sampled_from([None, 3.0]),
)
def test_sizing_bnb_same_optimum_as_enumeration(seed, n_surf, n_rot, alpha, failure, cap):
    rng = np.random.default_rng(seed)
    veh = random_vehicle(rng, n_surf, n_rot, random_limits=True)
    rho = fts.xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0).value
    assume(rho >= 0)  # a reference that cannot hold its u0 is refused (rho_ref >= 0, as assess)
    case = f"e{n_surf}:loss" if failure == "rotor" else f"e0:lock@{veh.upper[0] * 0.8:.3f}"
    kw = {"alpha": alpha, "rho_ref": rho, "k_caps": cap}
    _same_sizing(
        size_case(veh, case, sign_search="bnb", **kw),
        size_case(veh, case, sign_search="enumerate", **kw),
        veh,
        case,
        kw,
    )


# ----------------------------------------------------------- bundled models
def _paper_cases(study):
    veh = study.vehicle
    name = next(iter(study.vehicles))
    seen = {}
    for entry in study.entries_for(name):
        for case in entry.case.variants(veh):
            seen.setdefault(str(case), case)
    return list(seen.values())


@pytest.fixture(scope="module")
def paper():
    study = fts.load_scenario("paper_sizing")
    return study, _paper_cases(study)


def test_paper_sizing_failure_cases_are_all_there(paper):
    assert len(paper[1]) == 66


@pytest.mark.parametrize("model", ["hybrid_fw_vtol", "fixed_wing_ultrastick25e"])
def test_trim_bnb_matches_enumeration_on_the_bundled_models(model, paper):
    veh = fts.load_vehicle(model)
    cases = [fts.FailureCase()]
    if model == "hybrid_fw_vtol":
        cases += paper[1]
    else:
        cases += [
            c for f in fts.enumerate_cases(veh, modes=("loss", "lock"), orders=(1,)) for c in f.variants(veh)
        ]
    unique = 0
    for case in cases:
        bb = fts.trim_case(veh, case, sign_search="bnb")
        en = fts.trim_case(veh, case, sign_search="enumerate")
        _close(bb.objective, en.objective)
        fs = case.failed_system(veh)
        live = fs.live
        bb_l, en_l = (replace(t, delta=t.delta[live]) for t in (bb, en))
        unique += _same_delta_where_unique((fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0), 1e-6, bb_l, en_l)
        np.testing.assert_array_equal(bb.delta[~live], en.delta[~live])
    assert unique >= len(cases) // 2  # e.g. the uncontrollable ones have a whole set of optima


@pytest.mark.parametrize("index", ["xacai", "acai"])
def test_sizing_bnb_matches_enumeration_on_paper_sizing(paper, rho_ref, index, hybrid):
    _, cases = paper
    ref = hybrid.without(list(VTOL))
    rho = rho_ref if index == "xacai" else fts.acai(ref.Bl, ref.lower, ref.upper, ref.u0).value
    statuses, ties = set(), set()
    for case in cases:
        for alpha in (1.0, 0.25):
            kw = {"alpha": alpha, "rho_ref": rho, "index": index}
            bb = size_case(hybrid, case, sign_search="bnb", **kw)
            en = size_case(hybrid, case, sign_search="enumerate", **kw)
            if not _same_sizing(bb, en, hybrid, case, kw):
                ties.add(str(case))
            statuses.add(bb.status)
    assert "optimal" in statuses
    # ties (checked above) only where the rudder is locked, the 18 uncontrollable scenarios
    # (Table 4) that the study does not size: the 48 sized ones have the very same K and δ
    assert all("zeta" in t for t in ties), ties


def test_default_is_branch_and_bound_and_lexicographic_keeps_enumeration(hybrid, rho_ref, monkeypatch):
    calls = []
    for module, name in ((trim_module, "trim_bnb"), (sizing_problem, "solve_exact_bnb")):
        fn = getattr(module, name)
        monkeypatch.setattr(module, name, lambda *a, _fn=fn, _n=name, **k: calls.append(_n) or _fn(*a, **k))
    case = "rho1:lock@+25deg, rho2:lock@-25deg"
    default = size_case(hybrid, case, alpha=1.0, rho_ref=rho_ref)
    assert calls == ["solve_exact_bnb"]
    en = size_case(hybrid, case, alpha=1.0, rho_ref=rho_ref, sign_search="enumerate")
    assert calls == ["solve_exact_bnb"]
    assert default.patterns <= en.patterns
    _same_sizing(default, en, hybrid, case, {"alpha": 1.0, "rho_ref": rho_ref})
    lex = size_case(hybrid, case, alpha=1.0, rho_ref=rho_ref, mode="lexicographic")
    assert calls == ["solve_exact_bnb"] and lex.patterns == en.patterns
    t = fts.trim_case(hybrid, case)
    assert calls[-1] == "trim_bnb" and t.nodes > 0
    assert fts.trim_case(hybrid, case, sign_search="enumerate").nodes == 0


def test_bad_sign_search(hybrid, rho_ref):
    with pytest.raises(InputError, match="sign_search"):
        fts.trim(np.eye(2), None, -np.ones(2), np.ones(2), np.zeros(2), sign_search="bfs")
    with pytest.raises(InputError, match="sign_search"):
        size_case(hybrid, "eta1:lock@+25deg", alpha=1.0, rho_ref=rho_ref, sign_search="all")
    with pytest.raises(InputError, match="weighted"):
        size_case(
            hybrid, "eta1:lock@+25deg", alpha=1.0, rho_ref=rho_ref, sign_search="bnb", mode="lexicographic"
        )


def test_tolerances_are_the_documented_ones():
    assert (RTOL, ATOL) == (1e-12, 1e-15)
    assert tolerance(1.0) == 1e-12 and tolerance(0.0) == 1e-15
