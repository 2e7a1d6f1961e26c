"""The exact index wired in: assess, size_case, scenarios, CLI and the audit.

Everything is computed from the models; the published numbers (the
reference set's bracket, Table 5's XACAI K_max) are expected values only.
"""

import itertools
from pathlib import Path

import numpy as np
import pytest

import ftsizing as fts
from conftest import scenario_with
from ftsizing.cli import main
from ftsizing.controllability.assessment import reference_index
from ftsizing.controllability.exact_index import exact_index, max_exact_index
from ftsizing.controllability.trim import trim
from ftsizing.sizing.audit import audit_index
from output_validation import check_run_directory

TAUS = ["tau1", "tau2", "tau3", "tau4"]


@pytest.fixture(scope="module")
def rho_exact(hybrid):
    ref = hybrid.without(TAUS)
    return exact_index(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0).value


def _failed(vehicle, case):
    c = fts.FailureCase.parse(case).check(vehicle)
    return c, c.failed_system(vehicle)


# ------------------------------------------------------------------ assess
def test_reference_values(rho_exact):
    st = fts.load_scenario("paper_lock_in_place")
    assert rho_exact == pytest.approx(1.8838023, abs=1e-6)  # inside the bracket [1.8762, 1.8838]
    assert reference_index(st, "exact") == pytest.approx(rho_exact, rel=1e-12)
    assert reference_index(st, "xacai") == pytest.approx(1.7653, abs=1e-4)  # Table 5's 1.76


def test_assess_exact_matches_the_index_and_its_maximum(hybrid, rho_exact):
    case = "rho1:lock@+25deg, tau2:loss"
    a = fts.assess(hybrid, case, k_cap=3, alpha_min=0.25, rho_ref=rho_exact, index="exact")
    c, fs = _failed(hybrid, case)
    ex = exact_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0)
    K = np.where(c.frozen(hybrid)[fs.live], 1.0, 3.0)
    top = exact_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0)
    assert a.index == "exact" and a.exact == pytest.approx(ex.value, rel=1e-12)
    assert a.exact_lower <= a.exact <= a.exact_upper
    assert a.max_exact == pytest.approx(top.value, rel=1e-12)
    assert a.controllable == (a.rank_full and top.lower_bound >= 0.25 * rho_exact)
    assert a.row()["max_exact"] == a.max_exact
    # the XACAI verdict is untouched by default
    b = fts.assess(hybrid, case, k_cap=3, alpha_min=0.25, rho_ref=1.7653)
    assert b.index == "xacai" and b.exact is None and b.max_authority == b.max_xacai


@pytest.mark.parametrize("case", ["rho1:lock@+25deg", "zeta:lock@-25deg", "rho1:loss, tau3:loss"])
def test_exact_index_is_monotone_in_K(hybrid, case):
    """The claim max_exact_index rests on: K ≤ K' componentwise ⇒ ρ(K) ≤ ρ(K')."""
    c, fs = _failed(hybrid, case)
    rng = np.random.default_rng(0)
    m = fs.Bl.shape[1]
    for _ in range(15):
        K1 = 1 + 2 * rng.random(m)
        K2 = K1 + rng.random(m) * (rng.random(m) < 0.5)
        r1 = exact_index(fs.Bl * K1, fs.Bnl * K1, fs.lower, fs.upper, fs.u0).value
        r2 = exact_index(fs.Bl * K2, fs.Bnl * K2, fs.lower, fs.upper, fs.u0).value
        assert r2 >= r1 - 1e-9 * max(1.0, abs(r1))
    best = max_exact_index(
        fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, k_cap=3, frozen=c.frozen(hybrid)[fs.live]
    )
    for _ in range(10):  # no K inside the box beats the caps
        K = np.where(c.frozen(hybrid)[fs.live], 1.0, 1 + 2 * rng.random(m))
        assert exact_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0).value <= best.value + 1e-9


def test_max_exact_index_refuses_a_range_that_excludes_zero():
    Bl = np.array([[1.0, 0.0, -1.0], [0.0, 1.0, 1.0]])
    lower, upper = np.array([0.2, -1.0, -1.0]), np.array([1.0, 1.0, 1.0])
    with pytest.raises(fts.InputError) as exc:
        max_exact_index(Bl, None, lower, upper, np.zeros(2), k_cap=2)
    assert exc.value.field == "frozen" and "excludes 0" in str(exc.value)
    r = max_exact_index(Bl, None, lower, upper, np.zeros(2), k_cap=2, frozen=[True, False, False])
    assert r.K.tolist() == [1.0, 2.0, 2.0]
    with pytest.raises(fts.InputError) as exc:
        max_exact_index(Bl, None, lower, upper, np.zeros(2), k_cap=np.inf)
    assert exc.value.field == "k_cap"


def test_unknown_index_is_a_named_error(hybrid, tmp_path):
    for call in (
        lambda: fts.assess(hybrid, "rho1:loss", index="exakt"),
        lambda: fts.size_case(hybrid, "rho1:loss", alpha=1, rho_ref=1.8, index="exakt"),
        lambda: fts.run_assessment(fts.load_scenario("paper_lock_in_place"), index="exakt"),
    ):
        with pytest.raises(fts.InputError) as exc:
            call()
        assert exc.value.field == "index" and "exakt" in str(exc.value)
    with pytest.raises(fts.InputError) as exc:
        scenario_with(tmp_path, "paper_lock_in_place", requirement={"index": "exakt"})
    assert "requirement.index" in str(exc.value)
    with pytest.raises(fts.InputError) as exc:
        scenario_with(tmp_path, "paper_sizing", sizing={"index": "exakt"})
    assert "sizing.index" in str(exc.value)
    assert main(["assess", "paper_lock_in_place", "--index", "exakt"]) == 2


def test_scenario_index(tmp_path):
    st = scenario_with(tmp_path, "paper_lock_in_place", requirement={"index": "exact"})
    assert st.index == "exact"
    table = fts.run_assessment(st)
    assert table.meta["index"] == "exact"
    assert table.meta["rho_ref"] == pytest.approx(1.8838023, abs=1e-6)
    assert all(r["exact"] is not None for r in table.rows)


# ------------------------------------------------------------------ size_case
def _grid_optimum(vehicle, case, resize, r, grids, lam=fts.sizing.LAMBDA, eps=fts.sizing.EPSILON):
    """Slow check: eq 52 on a K grid, each point trimmed exactly, feasible by exact_index ≥ r."""
    _, fs = _failed(vehicle, case)
    names = list(fs.names)
    best = (np.inf, None)
    for ks in itertools.product(*grids):
        K = np.ones(len(names))
        for n, k in zip(resize, ks):
            K[names.index(n)] = k
        if exact_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0).value < r:
            continue
        # w = K δ: eq 52 at fixed K is the trim of (Bl, Bnl) over the scaled box
        J = trim(fs.Bl, fs.Bnl, fs.lower * K, fs.upper * K, fs.u0, lam=lam).objective + eps * np.sum(
            (K - 1) ** 2
        )
        if J < best[0]:
            best = (J, np.array(ks))
    return best


@pytest.mark.parametrize(
    "case, resize, alpha, n",
    [
        ("rho1:lock@+25deg, tau2:loss", ["zeta"], 1.0, 401),
        ("rho1:lock@+25deg, rho2:lock@-25deg", ["tau1", "tau2"], 0.5, 41),
    ],
)
def test_size_case_exact_against_a_grid(hybrid, rho_exact, case, resize, alpha, n):
    res = fts.size_case(
        hybrid,
        case,
        alpha=alpha,
        rho_ref=rho_exact,
        index="exact",
        frozen=[e for e in hybrid.names if e not in resize],
    )
    assert res.status == "optimal" and res.index == "exact"
    # feasible under the exact requirement, verified on the resized nonlinear set
    _, fs = _failed(hybrid, case)
    K = res.K[fs.live]
    ex = exact_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0)
    assert ex.lower_bound >= alpha * rho_exact * (1 - 1e-6)
    assert res.authority == pytest.approx(ex.value, rel=1e-9)
    lo, hi = res.authority_bracket
    assert lo <= res.authority <= hi
    # never worse than the slow grid, and within one grid step of its optimum
    g = np.linspace(1, 3, n)
    J, k_grid = _grid_optimum(hybrid, case, resize, alpha * rho_exact, [g] * len(resize))
    assert res.objective <= J + 1e-9
    step = g[1] - g[0]
    assert np.all(np.abs(np.array([res.K_dict[e] for e in resize]) - k_grid) <= step + 1e-9)
    # and locally optimal on a fine grid about it
    fine = [np.clip(res.K_dict[e] + np.linspace(-0.01, 0.01, 21), 1, None) for e in resize]
    Jf, _ = _grid_optimum(hybrid, case, resize, alpha * rho_exact, fine)
    assert res.objective <= Jf + 1e-9


def test_size_case_exact_equals_xacai_sizing_without_even_terms(hybrid):
    """No even terms: one branch, the exact index is the ACAI (= XACAI), the sizings coincide."""
    import dataclasses

    flat = dataclasses.replace(
        hybrid, effectors=type(hybrid.effectors)(dataclasses.replace(e, even=()) for e in hybrid.effectors)
    )
    assert not np.any(flat.Bnl)
    ref = flat.without(TAUS)
    rho = fts.acai(ref.Bl, ref.lower, ref.upper, ref.u0).value
    assert exact_index(ref.Bl, None, ref.lower, ref.upper, ref.u0).value == pytest.approx(rho)
    a = fts.size_case(flat, "zeta:lock@+5deg", alpha=1.0, rho_ref=rho, index="exact")
    b = fts.size_case(flat, "zeta:lock@+5deg", alpha=1.0, rho_ref=rho, index="xacai")
    assert np.max(b.K) > 1.5  # a sizing that the requirement drives
    assert a.status == b.status == "optimal" and a.branch == ()
    np.testing.assert_allclose(a.K, b.K, atol=1e-5)
    assert a.objective == pytest.approx(b.objective, rel=1e-6, abs=1e-12)


# ------------------------------------------------------------------ the audit
def test_audit_writes_its_run_directory(tmp_path):
    st = fts.load_scenario("audit_exact_index")
    assert "audit" in st.commands
    res = audit_index(st)
    names = {r["scenario"] for r in res.rows}
    assert names == {"paper_loss_of_effectiveness", "paper_lock_in_place", "paper_sizing"}
    for refs in res.rho_ref.values():
        assert refs["exact"] == pytest.approx(1.8838023, abs=1e-6)
        assert refs["xacai"] == pytest.approx(1.7653, abs=1e-4)
    for r in res.rows:
        assert r["changed"] == (r["controllable_xacai"] != r["controllable_exact"])
        assert r["exact_lower"] <= r["exact"] <= r["exact_upper"]
    assert len(res.kmax) == 4 * 10
    k = {(r["case"], r["effector"]): r for r in res.kmax}
    # Table 5 under the XACAI (paper: τ1 1.88, ζ 1.27 in case 1)
    assert k[1, "tau1"]["kmax_xacai"] == pytest.approx(1.881, abs=2e-3)
    assert k[1, "zeta"]["kmax_xacai"] == pytest.approx(1.269, abs=2e-3)
    assert all(r["kmax_exact"] >= 1 for r in res.kmax)
    folder = res.write(tmp_path / "run", command="ftsizing audit audit_exact_index")
    for f in ("assessment.csv", "assessment.json", "kmax.csv", "audit.json", "audit.md"):
        assert (folder / f).is_file()
    assert check_run_directory(folder, "audit") == [
        "assessment.csv",
        "assessment.json",
        "audit.json",
        "kmax.csv",
    ]
    md = (folder / "audit.md").read_text(encoding="utf-8")
    assert f"Verdicts that change: {len(res.changed)} of {len(res.rows)}" in md
    # the shipped note is this run's output (regenerate: ftsizing audit audit_exact_index --out DIR)
    note = Path(fts.__file__).resolve().parents[2] / "docs" / "exact_index_audit.md"
    assert note.read_text(encoding="utf-8") == md


def test_cli_audit(tmp_path, capsys):
    assert main(["audit", "audit_exact_index", "--out", str(tmp_path / "a")]) == 0
    assert (tmp_path / "a" / "audit.md").is_file()
    assert "verdicts that change" in capsys.readouterr().out
    assert main(["audit", "paper_lock_in_place", "--out", str(tmp_path / "b")]) == 2


def test_cli_size_exact(tmp_path, capsys):
    assert (
        main(
            [
                "size",
                "paper_sizing",
                "--index",
                "exact",
                "--case",
                "4",
                "--no-figures",
                "--out",
                str(tmp_path / "s"),
            ]
        )
        == 3  # answered; some of paper_sizing's enumerated cases are uncontrollable
    )
    out = capsys.readouterr().out
    assert "UNCONTROLLABLE:" in out
    assert "EXACT case 4" in out and "rho_ref = 1.8838" in out
    assert main(["size", "paper_sizing", "--index", "exakt", "--out", str(tmp_path / "t")]) == 2


# ------------------------------------------------------------------ the MDAO boxes
@pytest.fixture(scope="module")
def exact_setup(tmp_path_factory):
    from ftsizing.mdao import setup_from_study

    st = scenario_with(tmp_path_factory.mktemp("mdao"), "paper_case_study", sizing={"index": "exact"})
    return setup_from_study(st)


def test_mdao_xacai_box_on_the_exact_index(exact_setup, hybrid):
    import openmdao.api as om

    from ftsizing.mdao import XACAIPerFailure
    from ftsizing.mdao.variables import BL, BNL

    su = exact_setup
    assert su.index == "exact" and su.sizing_options["index"] == "exact"
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("x", XACAIPerFailure(setup=su), promotes=["*"])
    prob.setup()
    prob.set_val(BL, su.vehicle.Bl_full)
    prob.set_val(BNL, su.vehicle.Bnl_full)
    prob.run_model()
    ref = su.vehicle.without(TAUS)
    rho = exact_index(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0).value
    assert prob.get_val("data:control:xacai:reference")[0] == pytest.approx(rho, rel=1e-9)
    now = prob.get_val("data:control:xacai:as_sized")
    for j, case in enumerate(su.cases):
        fs = case.failed_system(su.vehicle)
        assert now[j] == pytest.approx(
            exact_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0).value, rel=1e-9, abs=1e-12
        )


@pytest.mark.slow
def test_mdao_loop_converges_on_the_exact_index(exact_setup):
    from ftsizing.mdao import run_mdao

    r = run_mdao(exact_setup)
    assert r.converged
    assert all(k >= 1 for k in dict(r.K_max).values())


@pytest.mark.parametrize(
    "case",
    [
        "rho1:lock@-25deg, rho2:lock@+25deg",  # drives τ2's K_max, case 1
        "rho1:lock@+25deg, tau2:loss",
    ],
)  # drives ζ's K_max, case 1
def test_size_case_exact_no_better_neighbour(hybrid, rho_exact, case):
    """Slow check in all resizable dimensions: random feasible moves about the sizing never improve eq 52."""
    res = fts.size_case(hybrid, case, alpha=1.0, rho_ref=rho_exact, index="exact")
    c, fs = _failed(hybrid, case)
    K0, fz = res.K[fs.live], c.frozen(hybrid)[fs.live]

    def objective(K):
        if exact_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0).value < rho_exact * (1 - 1e-9):
            return np.inf
        return trim(fs.Bl, fs.Bnl, fs.lower * K, fs.upper * K, fs.u0).objective + fts.sizing.EPSILON * np.sum(
            (K - 1) ** 2
        )

    j0 = objective(K0)
    assert j0 == pytest.approx(res.objective, rel=1e-6)
    rng = np.random.default_rng(1)
    for _ in range(100):
        d = rng.normal(size=K0.size) * ~fz
        d *= 0.02 * rng.random() / max(np.linalg.norm(d), 1e-12)
        assert objective(np.maximum(K0 + d, 1.0)) >= j0 - 1e-12
