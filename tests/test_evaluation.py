"""The evaluation framework: coverage (both methods), effort, timing, the LPC study and its CLI."""

import json
from pathlib import Path

import numpy as np
import pytest

from ftsizing import FailureCase, Zonotope, coverage, evaluate_allocators, load_vehicle
from ftsizing.allocation import get_allocator
from ftsizing.allocation.attainable import LinearReproducedSet, afms
from ftsizing.allocation.evaluation import (
    _radial,
    control_effort,
    coverage_details,
    sample_uniform,
    solve_times,
)
from ftsizing.io.errors import InputError
from output_validation import check_file, check_run_directory

FTCA = ("sign_preserving", "direct_allocation", "mixed_l1")
CASES = {
    "nominal": "none",
    "n1+aL": "n1:loss, aileron_left:loss",
    "n1+n4+n8+aR": "n1:loss, n4:loss, n8:loss, aileron_right:loss",
}


def _problem(seed, n=3, m=8):
    rng = np.random.default_rng(seed)
    return rng.normal(size=(n, m)), -rng.uniform(0.2, 1.0, m), rng.uniform(0.2, 1.0, m)


@pytest.fixture(scope="module")
def lpc():
    return load_vehicle("nasa_lpc")


def test_optimal_allocators_cover_phi_both_ways():
    B, lo, hi = _problem(0)
    for name in (*FTCA, "wls_active_set"):
        assert coverage(B, lo, hi, name, "paper") == pytest.approx(1.0, abs=1e-12)
        r = coverage_details(B, lo, hi, name, "exact", directions=200)
        assert r.method == "radial" and r.fraction == pytest.approx(1.0) and r.stderr == 0.0


def test_linear_allocator_exact_and_paper_methods():
    B, lo, hi = _problem(1)
    P = np.linalg.pinv(B)
    exact = LinearReproducedSet(B, lo, hi, P).volume / Zonotope(B, lo, hi).volume
    r = coverage_details(B, lo, hi, "pseudoinverse", "exact")
    assert r.method == "exact" and r.fraction == pytest.approx(exact, rel=1e-12)
    # the paper's hull of reproduced candidates lies inside the convex Π: below exact, close to it
    paper = coverage(B, lo, hi, "pseudoinverse", "paper", candidates=20000)
    assert exact * 0.9 < paper <= exact + 1e-12


def test_radial_estimator_against_the_exact_volume():
    B, lo, hi = _problem(2)
    exact = coverage(B, lo, hi, "pseudoinverse", "exact")
    Z = Zonotope(B, lo, hi)
    r = _radial(Z, get_allocator("pseudoinverse"), {}, 1e-9, 4000, 20, np.random.default_rng(0))
    assert 0 < r.stderr < 0.02
    assert abs(r.fraction - exact) < 4 * r.stderr


def test_flat_set_coverage_is_an_area_ratio():
    rng = np.random.default_rng(3)
    B2 = rng.normal(size=(2, 6))
    B = np.r_[B2, [B2[0] + 2 * B2[1]]]
    lo, hi = -np.ones(6), np.ones(6)
    r = coverage_details(B, lo, hi, "direct_allocation", "paper")
    assert r.degenerate and r.dim == 2 and r.fraction == pytest.approx(1.0)
    e = coverage_details(B, lo, hi, "pseudoinverse", "exact")
    Q = np.linalg.svd(B)[0][:, :2]
    Bq = Q.T @ B  # the same problem in the plane's coordinates
    assert e.fraction == pytest.approx(coverage(Bq, lo, hi, "pseudoinverse", "exact"), rel=1e-9)
    point = coverage_details(np.zeros((3, 2)), -np.ones(2), np.ones(2), "pseudoinverse")
    assert np.isnan(point.fraction) and point.dim == 0


def test_effort_definitions():
    B, lo, hi = _problem(4)
    Z = Zonotope(B, lo, hi)
    C = sample_uniform(Z, 300, np.random.default_rng(0))
    assert Z.contains(C).all()
    e = control_effort(B, lo, hi, "direct_allocation", C)
    U = get_allocator("direct_allocation").allocate_many(B, lo, hi, C).U
    assert e["effort_commands"] == 300
    assert e["effort"] == pytest.approx(np.mean(np.abs(U) / (hi - lo)))
    assert e["effort_paper"] == pytest.approx(np.mean((U.mean(axis=0) - lo) / (hi - lo)))
    # inside Φ the sign-preserving QP is the weighted minimum-norm allocation (weights
    # 1/(upper − lower)): command by command it spends no more weighted L2 effort than DA
    s = control_effort(B, lo, hi, "sign_preserving", C)
    assert s["effort_commands"] == 300
    Usp = get_allocator("sign_preserving").allocate_many(B, lo, hi, C).U
    norm = lambda U: np.linalg.norm(U / (hi - lo), axis=1)  # noqa: E731
    assert np.all(norm(Usp) <= norm(U) + 1e-7)
    t = solve_times(B, lo, hi, "mixed_l1", C[:20], solves=5)
    assert t["time_solves"] == 5 and 0 < t["time_median_s"] < 1 and t["time_batch_s"] > 0


def test_bad_coverage_method():
    B, lo, hi = _problem(5)
    with pytest.raises(InputError, match="unknown coverage method"):
        coverage(B, lo, hi, "pseudoinverse", "hull")


# ------------------------------------------------------------------ NASA Lift+Cruise
def _lpc_sets(veh, speed, case):
    B6 = veh.effectiveness(speed) * FailureCase.parse(case).H(veh)
    lo, hi = veh.increment_limits(speed)
    return [(axes, afms(B6, lo, hi, axes)) for axes in ("longitudinal", "lateral")]


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("name", FTCA)
def test_lpc_ftca_allocators_reproduce_all_of_phi(lpc, name, case):
    """Every vertex reproduced: the paper's coverage is exactly 100 %, at every speed."""
    for speed in lpc.speeds:
        for axes, Z in _lpc_sets(lpc, speed, CASES[case]):
            res = get_allocator(name).allocate_many(Z.B, Z.lower, Z.upper, Z.vertices, rtol_v=1e-5)
            assert res.success.all(), (speed, axes, case)


@pytest.mark.parametrize("name", ["pseudoinverse", "weighted_pseudoinverse"])
def test_lpc_pseudoinverses_fall_short_in_transition(lpc, name):
    opts = {}
    transition = [s for s in lpc.speeds if 5 < s < 48]
    for axes in ("longitudinal", "lateral"):
        if name == "weighted_pseudoinverse":
            opts = {"weights": lpc.allocation_weights(axes)}
        for s in transition:
            lo, hi = lpc.increment_limits(s)
            B = afms(lpc.effectiveness(s), lo, hi, axes).B
            assert coverage(B, lo, hi, name, "exact", options=opts) < 0.9, (axes, s)


def _mini_scenario(tmp_path, **over):
    text = """
name: mini
vehicle: nasa_lpc
failures:
  - {case: "n1:loss, aileron_left:loss", label: "n1+aL"}
evaluation:
  speeds_m_s: [0.0, 30.8667, 60.0]
  axes: [longitudinal, lateral]
  allocators: [pseudoinverse, direct_allocation, redistributed_pseudoinverse]
  coverage: {candidates: 300, directions: 60, bisection_steps: 6}
  effort: {samples: 50}
  timing: {solves: 3}
"""
    for k, v in over.items():
        text = text.replace(k, v)
    path = tmp_path / "mini.yaml"
    path.write_text(text)
    return path


def test_evaluate_allocators_rows_and_exports(tmp_path):
    table = evaluate_allocators(_mini_scenario(tmp_path))
    assert len(table) == 3 * 2 * 2 * 3  # speeds × cases × axes × allocators
    da = [r for r in table if r["allocator"] == "direct_allocation"]
    assert all(r["coverage_paper"] == pytest.approx(1.0) for r in da)
    flat = [r for r in table if r["speed_m_s"] == 60.0 and r["axes"] == "lateral"]
    assert all(r["degenerate"] and r["dim"] == 2 for r in flat)
    doc = json.loads(table.to_json())
    assert doc["scenario"] == "mini" and len(doc["rows"]) == len(table)
    header = table.to_csv().splitlines()[0].split(",")
    assert {"coverage_paper", "coverage_exact", "effort", "time_median_s"} <= set(header)


@pytest.mark.parametrize(
    ("old", "new", "match"),
    [
        ("[pseudoinverse, direct_allocation, redistributed_pseudoinverse]", "[magic]", "unknown allocator"),
        ("[0.0, 30.8667, 60.0]", "[0.0, 90.0]", "outside the table"),
        ('"n1:loss, aileron_left:loss"', '"rudder:lock@5deg"', "loss of effectiveness only"),
        ("timing: {solves: 3}", "timing: {solves: -1}", "evaluation.timing"),
        ("axes: [longitudinal, lateral]", "axes: [vertical]", "evaluation.axes"),
    ],
)
def test_bad_scenarios(tmp_path, old, new, match):
    path = _mini_scenario(tmp_path, **{old: new})
    with pytest.raises(InputError, match=match) as err:
        evaluate_allocators(path)
    assert str(Path(path)) in str(err.value)


@pytest.mark.slow
def test_paper_scenario_full(tmp_path):
    table = evaluate_allocators("paper_lpc_envelope", workers=2)
    for r in table:
        if r["allocator"] in FTCA:
            assert r["coverage_paper"] == pytest.approx(1.0)
            assert r["coverage_exact"] == pytest.approx(1.0, abs=3 * r["coverage_exact_se"] + 1e-9)


# ------------------------------------------------------------------ CLI and figures
def _cli(argv):
    import argparse

    from ftsizing.cli import evaluate as cli_evaluate

    parser = argparse.ArgumentParser(prog="ftsizing")
    cli_evaluate.add_parser(parser.add_subparsers())
    args = parser.parse_args(argv)
    return args.func(args)


def test_cli_writes_a_run_directory_and_figures(tmp_path, capsys):
    scen = _mini_scenario(
        tmp_path,
        **{
            "timing: {solves: 3}": "timing: {solves: 3}\n  figures: "
            "{speeds_m_s: [0.0, 60.0], hull_case: n1+aL, formats: [png]}"
        },
    )
    out = tmp_path / "run"
    assert (
        _cli(
            [
                "evaluate",
                str(scen),
                "--out",
                str(out),
                "--no-progress",
                "--json",
                str(tmp_path / "extra.json"),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "direct_allocation" in text and "36 rows" in text
    assert json.loads((out / "results.json").read_text())["scenario"] == "mini"
    assert (tmp_path / "extra.json").is_file() and (out / "summary.txt").is_file()
    assert check_run_directory(out) == ["results.csv", "results.json", "run-info.json"]
    check_file(tmp_path / "extra.json", "results.json")
    pngs = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert pngs == [
        "afms_fault.png",
        "afms_nominal.png",
        "coverage_exact.png",
        "coverage_paper.png",
        "effort.png",
        "time_per_solve.png",
    ]
    assert all(p.stat().st_size > 10_000 for p in (out / "figures").glob("*.png"))
    report = (out / "report.html").read_text(encoding="utf-8")
    assert "Allocation coverage: mini" in report and report.count("<img ") == len(pngs)
    assert 'id="rotor-stop">From 48.87 m/s the model stops rotors n1–n8' in report  # the jump
    for case in ("nominal", "n1+aL"):
        for axes in ("longitudinal", "lateral"):
            assert f"<caption>{case}, {axes}</caption>" in report
    assert f"results in {out}/" in text
    # never over user files silently
    with pytest.raises(InputError, match="is not empty"):
        _cli(["evaluate", str(scen), "--out", str(out), "--no-progress", "--no-figures"])
    with pytest.raises(InputError, match="exists already"):
        _cli(
            [
                "evaluate",
                str(scen),
                "--out",
                str(tmp_path / "run2"),
                "--no-progress",
                "--no-figures",
                "--json",
                str(tmp_path / "extra.json"),
            ]
        )
    assert _cli(["evaluate", str(scen), "--out", str(out), "--no-progress", "--no-figures", "--force"]) == 0


def test_cli_bad_scenario_names_file_and_field(tmp_path):
    scen = _mini_scenario(tmp_path, **{"effort: {samples: 50}": "effort: {samples: zero}"})
    with pytest.raises(InputError) as err:
        _cli(["evaluate", str(scen), "--out", str(tmp_path / "r"), "--no-progress"])
    assert str(scen) in str(err.value) and err.value.field == "evaluation.effort.samples"


def test_coverage_does_not_depend_on_allocator_order(tmp_path):
    """Every allocator is measured on the same samples, whatever its place in the list."""
    from dataclasses import replace

    from ftsizing.allocation.study import _task, load_evaluation

    cfg = load_evaluation(_mini_scenario(tmp_path))
    rev = replace(cfg, allocators=tuple(reversed(cfg.allocators)))
    key = ("axes", "allocator")
    a = {tuple(r[k] for k in key): r for r in _task(cfg, 30.8667, 1)}
    b = {tuple(r[k] for k in key): r for r in _task(rev, 30.8667, 1)}
    assert a.keys() == b.keys()
    for k in a:
        assert a[k]["coverage_exact"] == b[k]["coverage_exact"], k
        assert a[k]["coverage_paper"] == b[k]["coverage_paper"], k


@pytest.mark.parametrize(
    "old, new, field",
    [
        (
            "timing: {solves: 3}",
            "timing: {solves: 3}\n  allocator_options: {direct_allocation: {foo: 1}}",
            "evaluation.allocator_options.direct_allocation",
        ),
        (
            "timing: {solves: 3}",
            "timing: {solves: 3}\n  figures: {hull_case: nope}",
            "evaluation.figures.hull_case",
        ),
        (
            "timing: {solves: 3}",
            "timing: {solves: 3}\n  figures: {effort_case: nope}",
            "evaluation.figures.effort_case",
        ),
        (
            "timing: {solves: 3}",
            "timing: {solves: 3}\n  figures: {speeds_m_s: [12345]}",
            "evaluation.figures.speeds_m_s",
        ),
    ],
)
def test_scenario_settings_checked_on_load(tmp_path, old, new, field):
    from ftsizing.allocation.study import load_evaluation

    path = _mini_scenario(tmp_path, **{old: new})
    with pytest.raises(InputError) as err:
        load_evaluation(path)
    assert err.value.field == field and err.value.source == str(path)


def test_unknown_allocator_option_is_named():
    rng = np.random.default_rng(0)
    B = rng.normal(size=(3, 6))
    with pytest.raises(InputError, match="pseudoinverse has no option 'foo'"):
        coverage(B, -np.ones(6), np.ones(6), "pseudoinverse", options={"foo": 1})


def test_rotor_stop_explains_the_coverage_jump_at_48_87_m_s():
    """NASA LPC stops its lift rotors from 48.87 m/s; past it, no allocator has a real choice."""
    from ftsizing.allocation.attainable import axis_rows
    from ftsizing.allocation.study import _model, distinct_directions, rotor_stop, rotor_stop_note

    lpc = load_vehicle("nasa_lpc")
    stop = rotor_stop(lpc)
    assert stop["speed_m_s"] == pytest.approx(48.87222222)
    assert stop["rotors"] == [f"n{i}" for i in range(1, 9)]
    assert stop["axes"] == {
        "longitudinal": {"dim": 3, "directions": 3},
        "lateral": {"dim": 2, "directions": 2},
    }
    assert "48.87 m/s" in rotor_stop_note(stop) and "flat there (lateral)" in rotor_stop_note(stop)
    assert rotor_stop(load_vehicle("hybrid_fw_vtol")) is None
    # the claim, computed: the pseudo-inverse covers a few % before the stop and ~all after it
    for speed, low, high in ((46.3, 0.0, 0.2), (60.0, 0.98, 1.0 + 1e-9)):
        B6, lo, hi = _model(lpc, speed)
        for axes in ("longitudinal", "lateral"):
            f = coverage_details(B6[axis_rows(axes)], lo, hi, "pseudoinverse", "exact").fraction
            assert low <= f <= high, (speed, axes, f)
    # twin columns count once, a column and its negative once, a zero column not at all
    B = np.array([[1.0, 1.0, -1.0, 0.0, 0.0], [2.0, 2.0, -2.0, 0.0, 1.0]])
    assert distinct_directions(B) == 2
