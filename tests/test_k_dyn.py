"""K_dyn, the time-aware sizing factor: its search, its table, and the box in a Problem.

The search is shown on a real loop (a runaway that only a bigger aileron recovers in
time: K_dyn passes, a scale below it fails) and on planted verdicts (a threshold, a
non-monotone pattern, nothing passing), so that each branch can fail.
"""

from __future__ import annotations

import csv
import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest

import ftsizing as fts
import ftsizing.dynamics.transient_sizing as ts_module
from ftsizing.cli import main
from ftsizing.dynamics import simulate_many
from ftsizing.dynamics.studies import ClosedLoopSettings, nominal_gain, timed_failure, with_actuators
from ftsizing.dynamics.transient_sizing import (
    RTOL,
    k_dyn,
    kdyn_line,
    kdyn_table,
    transient_passed,
    transient_sizing,
)
from ftsizing.io.errors import InputError
from ftsizing.mdao.boxes.transient_fault_tolerance import TransientFaultTolerance
from output_validation import check_run_directory

ROOT = Path(__file__).resolve().parents[1]
RUNAWAY = "rho1:runaway@max"
#: A detection 0.3 s late: the unresized Ultra Stick recovers from the runaway in 2.1 s (> 2 s).
LATE = ClosedLoopSettings(latency=0.3)
OTHERS = ["rho2", "eta1", "eta2", "zeta"]


def _tool():
    spec = importlib.util.spec_from_file_location(
        "make_dynamics_tables", ROOT / "tools" / "make_dynamics_tables.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _passes(vehicle, K, failure, settings):
    sized = with_actuators(vehicle.scaled(K), settings)
    gain = nominal_gain(with_actuators(vehicle, settings))
    run = simulate_many(sized, [timed_failure(failure, settings.onset)], gain=gain, **settings.run_options())[
        0
    ]
    return transient_passed(run.verdict)


# --------------------------------------------------------------- a real search
@pytest.fixture(scope="module")
def runaway(fixed_wing):
    return k_dyn(fixed_wing, [RUNAWAY], {}, LATE, resize=OTHERS)


def test_k_dyn_is_the_smallest_scale_that_recovers_the_runaway(fixed_wing, runaway):
    assert not _passes(fixed_wing, {}, RUNAWAY, LATE)  # the static sizing (K = 1) is not enough in time
    assert runaway.met and runaway.monotone and 1.0 < runaway.scale < 3.0
    assert _passes(fixed_wing, runaway.K_dyn, RUNAWAY, LATE)
    below = {n: k * (1 - 2 * RTOL) if n in OTHERS else k for n, k in runaway.K_dyn.items()}
    assert not _passes(fixed_wing, below, RUNAWAY, LATE)
    assert runaway.K_dyn["rho1"] == 1.0 and runaway.K_dyn["tau_p"] == 1.0  # only the named grow
    assert all(runaway.K_dyn[n] >= runaway.K_max[n] for n in fixed_wing.names)
    assert runaway.failing == () and runaway.driving == (RUNAWAY,) and runaway.row()["scale"] == runaway.scale


def test_a_prompt_detection_needs_nothing_more(fixed_wing):
    prompt = k_dyn(fixed_wing, [RUNAWAY], {}, ClosedLoopSettings(latency=0.0), resize=OTHERS)
    assert prompt.met and prompt.scale == 1.0 and prompt.K_dyn == prompt.K_max and prompt.driving == ()


# --------------------------------------------------------- planted verdicts
def _planted(monkeypatch, fails_at):
    def failing(vehicle, K, direction, failures, gain, settings, c):
        return list(failures) if fails_at(c) else []

    monkeypatch.setattr(ts_module, "_failing", failing)


def test_the_bisection_meets_its_tolerance(monkeypatch, fixed_wing):
    _planted(monkeypatch, lambda c: c < 1.7)
    r = k_dyn(fixed_wing, ["rho1:loss"], {"zeta": 1.5}, c_cap=3.0)
    assert r.met and r.monotone and 1.7 <= r.scale <= 1.7 * (1 + RTOL) and r.driving == ("rho1:loss",)
    # along the static sizing's direction: K = 1 + c (K_max - 1); what it left alone stays as built
    assert r.K_dyn["zeta"] == pytest.approx(1 + 0.5 * r.scale) and r.K_dyn["rho2"] == 1.0


def test_a_non_monotone_verdict_is_flagged(monkeypatch, fixed_wing):
    _planted(monkeypatch, lambda c: c < 1.2 or 2.0 < c < 2.5)
    r = k_dyn(fixed_wing, ["rho1:loss"], {}, c_cap=3.0)
    assert not r.monotone and [p for _, p in r.grid] == [False, True, True, False, True]


def test_nothing_passing_is_not_met(monkeypatch, fixed_wing):
    _planted(monkeypatch, lambda c: True)
    r = k_dyn(fixed_wing, ["rho1:loss"], {"zeta": 2.0}, c_cap=2.5)
    assert not r.met and r.scale == 2.5 and r.failing == ("rho1:loss",)
    assert r.K_dyn["zeta"] == pytest.approx(3.5) and r.K_dyn["rho2"] == 1.0


def test_without_a_resized_effector_every_one_grows(monkeypatch, fixed_wing):
    _planted(monkeypatch, lambda c: c < 2.0)
    r = k_dyn(fixed_wing, ["rho1:loss"], {}, c_cap=3.0)
    assert all(k == pytest.approx(r.scale) for k in r.K_dyn.values())


def test_named_effectors_grow_by_the_factor(monkeypatch, fixed_wing):
    _planted(monkeypatch, lambda c: c < 2.0)
    r = k_dyn(fixed_wing, ["rho1:loss"], {"zeta": 1.5}, c_cap=3.0, resize=["zeta", "rho2"])
    assert r.K_dyn["zeta"] == pytest.approx(1.5 * r.scale) and r.K_dyn["rho2"] == pytest.approx(r.scale)
    assert r.K_dyn["eta1"] == 1.0


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"c_cap": 0.5}, "c_cap >= 1"),
        ({"grid": 1}, "grid >= 2"),
        ({"resize": ["wing"]}, "unknown effectors"),
    ],
)
def test_bad_search_settings_are_refused(fixed_wing, kwargs, match):
    with pytest.raises(InputError, match=match):
        k_dyn(fixed_wing, ["rho1:loss"], {}, **kwargs)


def test_no_failure_is_refused(fixed_wing):
    with pytest.raises(InputError, match="no failure"):
        k_dyn(fixed_wing, [], {})


# ------------------------------------------------------------- Table 5's cases
@pytest.fixture(scope="module")
def paper_sizing():
    return fts.size(fts.load_scenario("paper_sizing"))


@pytest.fixture(scope="module")
def case4(paper_sizing):
    """Table 5's case 4 (α = 0.25) and its K_dyn, computed here."""
    case = paper_sizing.cases[3]
    fresh = k_dyn(
        fts.load_vehicle(paper_sizing.vehicle), [str(r.failure) for r in case.results if r.ok], case.kmax
    )
    return case, fresh


def test_table5_case_4_is_as_documented(case4):
    case, fresh = case4
    assert kdyn_line(case.number, case.alpha, fresh) in _tool().documented("kdyn").splitlines()


@pytest.mark.slow
def test_the_kdyn_table_is_as_documented(paper_sizing):
    assert kdyn_table(paper_sizing, transient_sizing(paper_sizing)) == _tool().documented("kdyn")


# --------------------------------------------------------------- the box
def _problem(vehicle, failures, settings):
    prob = om.Problem()
    prob.model.add_subsystem(
        "transient",
        TransientFaultTolerance(vehicle=vehicle, failures=failures, settings=settings),
        promotes=["*"],
    )
    prob.setup()
    return prob


def test_the_box_reports_the_worst_transient(fixed_wing):
    failures = [RUNAWAY, "eta1:runaway@max"]
    prob = _problem(fixed_wing, failures, LATE)
    K = np.array([1.0, 1.5, 1.2, 1.2, 1.0, 1.0])
    prob.set_val("K", K)
    prob.run_model()
    sized = with_actuators(fixed_wing.scaled(K), LATE)
    gain = nominal_gain(with_actuators(fixed_wing, LATE))
    runs = simulate_many(sized, [timed_failure(f, 1.0) for f in failures], gain=gain, **LATE.run_options())
    peak = max(r.metrics.peak_attitude for r in runs)
    recovery = min(max(r.metrics.recovery_time for r in runs), LATE.duration)
    assert prob.get_val("peak_attitude")[0] == pytest.approx(peak, rel=1e-12)
    assert prob.get_val("recovery_time")[0] == pytest.approx(recovery, rel=1e-12)
    assert prob.get_val("attitude_margin")[0] == pytest.approx(1 - peak / math.radians(30.0))
    assert prob.get_val("recovery_margin")[0] == pytest.approx(1 - recovery / 2.0)


def test_a_slower_servo_worsens_the_transient_a_bigger_surface_cures(fixed_wing):
    """The trade the box's design inputs are for: rate limit and lag against size."""
    prob = _problem(fixed_wing, [RUNAWAY], LATE)
    prob.run_model()
    fast = prob.get_val("peak_attitude")[0]
    prob.set_val("servo_rate_limit", 40.0, units="deg/s")
    prob.set_val("servo_time_constant", 0.08, units="s")
    prob.run_model()
    slow = prob.get_val("peak_attitude")[0]
    assert slow > fast
    prob.set_val("K", np.array([1.0, 2.0, 1.0, 1.0, 2.0, 1.0]))
    prob.run_model()
    assert prob.get_val("peak_attitude")[0] < slow


def test_the_box_partials_are_a_forward_difference(fixed_wing):
    """Declared ``method='fd'``: OpenMDAO's derivative is the forward difference of step 1e-6."""
    prob = _problem(fixed_wing, [RUNAWAY], LATE)
    prob.run_model()
    base = prob.get_val("peak_attitude")[0]
    J = prob.compute_totals(of=["peak_attitude"], wrt=["servo_rate_limit"])[
        "peak_attitude", "servo_rate_limit"
    ]
    rate = prob.get_val("servo_rate_limit")[0]
    prob.set_val("servo_rate_limit", rate + 1e-6)
    prob.run_model()
    assert J[0, 0] == pytest.approx((prob.get_val("peak_attitude")[0] - base) / 1e-6, rel=1e-6, abs=1e-9)


# ------------------------------------------------------------ ftsizing size --k-dyn
def test_size_reports_k_dyn_beside_k_max(tmp_path, capsys, case4):
    out = tmp_path / "run"
    assert main(["size", "paper_sizing", "--case", "4", "--out", str(out), "--no-figures", "--k-dyn"]) == 3
    text = capsys.readouterr().out
    assert "K_dyn = 1 + c* (K_max - 1)" in text and "case 4 (alpha 0.25):" in text
    assert {"kdyn.csv", "kdyn.json"} <= set(check_run_directory(out))
    doc = json.loads((out / "kdyn.json").read_text())
    case, fresh = case4
    [written] = doc["cases"]
    assert written["case"] == case.number == 4 and written["met"] == fresh.met
    assert written["scale"] == pytest.approx(fresh.scale)
    assert written["K_dyn"] == pytest.approx(fresh.K_dyn) and written["failing"] == list(fresh.failing)
    assert written["driving"] == list(fresh.driving)
    rows = list(csv.DictReader((out / "kdyn.csv").open()))
    assert [r["effector"] for r in rows] == list(fts.load_vehicle("hybrid_fw_vtol").names)
    assert all(float(r["kdyn"]) >= float(r["kmax"]) for r in rows)


def test_k_dyn_over_conditions_is_refused_before_any_work(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["size", "hybrid_hover_cruise", "--out", str(out), "--k-dyn"]) == 2
    assert "--k-dyn" in capsys.readouterr().err
    assert not out.exists()
