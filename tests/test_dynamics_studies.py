"""The studies in time: Tables 3 and 4 flown, the LPC's allocators in closed loop, the campaign.

The documented tables (docs/dynamics_studies.md) are compared with fresh runs: a quick
subset by default, every row under ``-m slow``. The sentences that explain a difference
are shown to say what the metrics say, on runs built to break one bound each.
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import pytest
import yaml

import ftsizing as fts
from ftsizing.dynamics import simulate_many
from ftsizing.dynamics.studies import (
    MOTOR,
    SERVO,
    ClosedLoopSettings,
    first_exceedance,
    nominal_gain,
    tables_in_time,
    timed_failure,
    verdict_line,
    verdict_table,
    why_they_differ,
    with_actuators,
)
from ftsizing.dynamics.studies_campaign import campaign_table, run_campaign, summarise
from ftsizing.dynamics.studies_lpc import (
    allocators_in_closed_loop,
    faults_in_time,
    lpc_vehicle,
    ranking_table,
)
from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource
from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.scheduled import scheduled_vehicle_from_data

ROOT = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location(
        "make_dynamics_tables", ROOT / "tools" / "make_dynamics_tables.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


TOOL = _tool()


# ------------------------------------------------------------------ settings
def test_a_static_failure_gets_its_onset_item_by_item():
    assert timed_failure("rho1:lock@-25deg, tau1:loss", 1.0) == "rho1:lock@-25deg t=1, tau1:loss t=1"
    assert timed_failure("none", 0.5) == ""


def test_the_studies_actuators_replace_every_effectors(hybrid):
    v = with_actuators(hybrid, ClosedLoopSettings())
    for e in v.effectors:
        expected = (SERVO if e.kind == "surface" else MOTOR).to_dynamics(e.unit, e.kind)
        assert e.dynamics == expected
    assert v.effectors[0].dynamics.rate_limit == pytest.approx(math.radians(500.0))
    kept = with_actuators(hybrid, ClosedLoopSettings(surface=None, rotor=None))
    assert all(a.dynamics == b.dynamics for a, b in zip(kept.effectors, hybrid.effectors))


def test_the_nominal_gain_keeps_a_resized_loop_stable(fixed_wing):
    """Why the studies fly resized vehicles with the unresized gain: the resized plant's own
    LQR, blind to the 50 ms of actuator lag and delay, loses an aileron it could hold."""
    s = ClosedLoopSettings()
    K = {"zeta": 3.0, "tau_p": 3.0}
    sized = with_actuators(fixed_wing.scaled(K), s)
    own = simulate_many(sized, ["rho1:loss t=1"], **s.run_options())[0]
    nominal = simulate_many(
        sized, ["rho1:loss t=1"], gain=nominal_gain(with_actuators(fixed_wing, s)), **s.run_options()
    )[0]
    assert not own.verdict.recovered
    assert nominal.verdict.passed


# ------------------------------------------------------------ why they differ
def test_an_envelope_left_before_detection_is_said_so(fixed_wing):
    s = ClosedLoopSettings(latency=2.0)
    v = with_actuators(fixed_wing, s)
    both = "rho1:runaway@min t=1, rho2:runaway@max t=1"  # a full roll moment, undetected for 2 s
    run = simulate_many(v, [both], gain=nominal_gain(v), **s.run_options())[0]
    hit = first_exceedance(run, s.bounds.max_attitude)
    assert not run.verdict.within_envelope and hit is not None and hit[0] < s.onset + s.latency
    reason = why_they_differ(True, 1.0, 0.5, run, s)
    assert f"at t = {hit[0]:.2f} s, before the detection at 3.00 s" in reason
    assert "exceeds 30.0°" in reason and hit[1] in reason


def test_agreeing_verdicts_need_no_sentence(fixed_wing):
    s = ClosedLoopSettings()
    v = with_actuators(fixed_wing, s)
    run = simulate_many(v, ["rho1:loss t=1"], gain=nominal_gain(v), **s.run_options())[0]
    assert run.verdict.passed
    assert why_they_differ(True, 1.0, 0.5, run, s) == ""
    below = why_they_differ(False, 0.2, 0.44, run, s)
    assert "0.200" in below and "below the static requirement" in below
    outside = why_they_differ(False, -0.006, 0.44, run, s)
    assert "just outside the attainable set (index -0.006)" in outside


def test_a_run_with_no_new_trim_names_its_deficit(fixed_wing):
    s = ClosedLoopSettings()
    v = with_actuators(fixed_wing, s)
    run = simulate_many(v, ["tau_p:loss t=1"], gain=nominal_gain(v), **s.run_options())[0]
    assert not run.verdict.trimmed
    reason = why_they_differ(True, 1.0, 0.5, run, s)
    assert f"{run.metrics.effort_deficit:.1%}" in reason and "tolerance 1%" in reason


# ------------------------------------------------------ Tables 3 and 4 in time
def test_the_first_rows_of_tables_3_and_4_are_as_documented():
    rows = tables_in_time(limit=2)
    assert [r.table for r in rows] == ["Table 3"] * 2 + ["Table 4"] * 2
    table = TOOL.documented("verdicts")
    for r in rows:
        assert verdict_line(r) in table.splitlines()
    # the static column is the paper's (Table 4: an aileron lock fails on the fixed-wing only)
    assert [r.static for r in rows] == [True, True, False, True]


@pytest.mark.slow
def test_the_verdict_table_is_as_documented():
    assert verdict_table(tables_in_time()) == TOOL.documented("verdicts")


def test_the_table_check_sees_a_stale_row(tmp_path):
    text = (ROOT / "docs" / "dynamics_studies.md").read_text(encoding="utf-8")
    line = TOOL.documented("verdicts", text).splitlines()[2]
    planted = text.replace(line, line.replace("| yes |", "| no |", 1))
    assert TOOL.documented("verdicts", planted) != TOOL.documented("verdicts", text)


# ---------------------------------------------------------------- NASA LPC
def test_lpc_faults_in_time_stop_rotors_and_hold_surfaces():
    study = fts.load_scenario("paper_lpc_envelope")
    lpc = fts.load_vehicle("nasa_lpc")
    text = faults_in_time(study.entries[0].case, lpc, 1.0)
    assert text == "n1:runaway@min t=1, aileron_left:hold t=1"


def test_the_lpc_model_flies_with_its_kinematics_and_actuators():
    lpc = fts.load_vehicle("nasa_lpc")
    v = lpc_vehicle(lpc, 30.86666667)
    assert v.A[6, 3] == v.A[7, 4] == v.A[8, 5] == 1.0 and v.A[2, 4] == pytest.approx(30.86666667)
    assert all(not e.dynamics.ideal for e in v.effectors)
    run = simulate_many(
        v,
        [faults_in_time(fts.load_scenario("paper_lpc_envelope").entries[0].case, lpc, 1.0)],
        gain=nominal_gain(v),
        duration=3.0,
    )[0]
    n1 = v.names.index("n1")
    lo = v.lower[n1]
    assert run.positions[-1, n1] == pytest.approx(lo)  # the rotor spun down to rest
    assert run.positions[int(0.9 / 0.005), n1] == pytest.approx(0.0)  # at trim before the onset


def test_a_quick_lpc_ranking_is_consistent():
    rows = allocators_in_closed_loop(speeds=[30.86666667], allocators=["pseudoinverse", "wls_active_set"])
    assert sorted(r.rank for r in rows) == [1, 2] and sorted(r.static_rank for r in rows) == [1, 2]
    assert all(r.runs == 2 and 0 <= r.passed <= r.runs for r in rows)
    first, second = rows
    assert (first.passed, -first.tracking) >= (second.passed, -second.tracking)
    by_cover = sorted(rows, key=lambda r: -r.coverage)
    assert [r.static_rank for r in by_cover] == [1, 2]


@pytest.mark.slow
def test_the_lpc_ranking_is_as_documented():
    assert ranking_table(allocators_in_closed_loop()) == TOOL.documented("lpc")


# --------------------------------------------------------------- the campaign
def test_the_campaign_is_reproducible_and_every_run_is_counted():
    a = summarise(run_campaign(count=40, seed=3))
    b = summarise(run_campaign(count=40, seed=3))
    assert campaign_table(a) == campaign_table(b)
    for by in ("type", "effector"):
        assert sum(g.runs for g in a if g.by == by) == 40
    other = summarise(run_campaign(count=40, seed=4))
    assert campaign_table(other) != campaign_table(a)


@pytest.mark.slow
def test_the_campaign_table_is_as_documented():
    assert campaign_table(summarise(run_campaign())) == TOOL.documented("campaign")


# ------------------------------------------- dynamics in speed-scheduled models
def _lpc_data():
    return yaml.safe_load(find_resource("nasa_lpc", "models").read_text(encoding="utf-8"))


def test_a_scheduled_model_takes_dynamics_per_group_and_per_effector():
    data = _lpc_data()
    data["dynamics"] = {
        "lift": {"rate_limit_per_s": 3000, "spin_up_s": 0.1, "spin_down_s": 0.2},
        "surface": {"rate_limit_per_s": 60, "time_constant_s": 0.05},
    }
    data["effectors"][0]["dynamics"] = {"time_constant_s": 0.07}
    v = scheduled_vehicle_from_data(data).at(20.0)
    n1, n2 = v.effector(v.names[0]), v.effector(v.names[1])
    assert n1.dynamics.time_constant == 0.07 and n1.dynamics.spin_up is None
    assert n2.dynamics.spin_up == 0.1 and n2.dynamics.rate_limit == pytest.approx(3000 * 2 * math.pi / 60)
    aileron = v.effector("aileron_left")
    assert (
        aileron.dynamics.rate_limit == pytest.approx(math.radians(60))
        and aileron.dynamics.time_constant == 0.05
    )
    assert v.effector("n9").dynamics.ideal  # the pusher's group gives none
    assert all(e.dynamics.ideal for e in fts.load_vehicle("nasa_lpc").at(20.0).effectors)


@pytest.mark.parametrize(
    "where, value, field",
    [
        ("group", {"lift": {"rate_limit_per_s": -5}}, "dynamics.lift.rate_limit_per_s"),
        ("group", {"surface": {"spin_up_s": 0.1, "spin_down_s": 0.1}}, "dynamics.surface.spin_up_s"),
        ("group", {"wing": {"time_constant_s": 0.1}}, "dynamics.wing.[key]"),
        ("effector", {"delay_s": -0.01}, "effectors[0].dynamics.delay_s"),
    ],
)
def test_bad_scheduled_dynamics_are_refused_by_field(where, value, field):
    data = _lpc_data()
    if where == "group":
        data["dynamics"] = value
    else:
        data["effectors"][0]["dynamics"] = value
    with pytest.raises(InputError) as err:
        scheduled_vehicle_from_data(data, source="lpc.yaml")
    assert err.value.field == field and "lpc.yaml" in str(err.value)


# -------------------------------------------- dynamics in configuration models
def _design_data():
    return yaml.safe_load(find_resource("fixed_wing_design", "models").read_text(encoding="utf-8"))


def test_a_configuration_takes_dynamics_per_surface_and_rotor():
    data = _design_data()
    data["surfaces"][0]["dynamics"] = {"rate_limit_per_s": 300, "time_constant_s": 0.03, "delay_s": 0.02}
    data["rotors"][0]["dynamics"] = {"spin_up_s": 0.1, "spin_down_s": 0.2}
    config = configuration_from_data(data, source="design.yaml")
    v = config.at_condition(config.conditions[0])
    rho1, tau_p = v.effector("rho1"), v.effector("tau_p")
    assert rho1.dynamics.rate_limit == pytest.approx(math.radians(300)) and rho1.dynamics.delay == 0.02
    assert tau_p.dynamics.lag_constants() == (0.1, 0.2)
    assert v.effector("rho2").dynamics.ideal  # none given: ideal, as before
    default = configuration_from_data(_design_data())
    assert all(e.dynamics.ideal for e in default.at_condition(default.conditions[0]).effectors)


@pytest.mark.parametrize(
    "kind, value, field",
    [
        ("surfaces", {"rate_limit_per_s": 0}, "surfaces[0].dynamics.rate_limit_per_s"),
        ("surfaces", {"spin_up_s": 0.1, "spin_down_s": 0.1}, "surfaces[0].dynamics.spin_up_s"),
        ("rotors", {"bandwidth_rad_s": 50}, "rotors[0].dynamics.damping"),
    ],
)
def test_bad_configuration_dynamics_are_refused_by_field(kind, value, field):
    data = _design_data()
    data[kind][0]["dynamics"] = value
    with pytest.raises(InputError) as err:
        configuration_from_data(data, source="design.yaml")
    assert err.value.field == field and "design.yaml" in str(err.value)
