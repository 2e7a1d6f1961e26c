"""Flight conditions in studies: parsing, named errors, the vehicle at a condition,
assess and size over conditions × failures, the increment model's loss, the LPC study."""

from __future__ import annotations

import copy
import csv
import json
import math

import numpy as np
import pytest
import yaml

from ftsizing.controllability.assessment import run_assessment
from ftsizing.controllability.authority import xacai
from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource, read_yaml
from ftsizing.model.at_condition import rigid_body_state_matrix
from ftsizing.model.conditions import Condition
from ftsizing.model.failures import FailureCase
from ftsizing.model.load import load_vehicle
from ftsizing.model.scenario import load_scenario
from ftsizing.sizing import size
from ftsizing.sizing.study import size as size_one_condition
from output_validation import check_run_directory

HYBRID_STUDY = {
    "name": "hybrid_hover_cruise",
    "vehicle": "hybrid_fw_vtol",
    "reference": {"vehicle": "hybrid_fw_vtol"},
    "requirement": {"k_cap": 3, "alpha_min": 0.25},
    "conditions": [{"name": "hover", "speed_m_s": 0}, {"name": "cruise", "speed_m_s": 19}],
    "failures": ["rho1:lock@limits", "tau1:loss=0.1"],
    "sizing": {"cases": [1.0, 0.5]},
}


def _write(tmp_path, data, name="s.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def _error(tmp_path, data) -> InputError:
    with pytest.raises(InputError) as exc:
        load_scenario(_write(tmp_path, data))
    return exc.value


# ------------------------------------------------------------------ parsing, errors
def test_conditions_are_read_in_order_with_their_fields(tmp_path):
    s = load_scenario(_write(tmp_path, HYBRID_STUDY))
    assert [c.name for c in s.conditions] == ["hover", "cruise"]
    assert s.conditions[0].is_hover and s.conditions[1].speed == 19.0
    assert s.condition_fields == {"hover": "conditions[0]", "cruise": "conditions[1]"}
    assert "size" in s.commands


def test_a_scenario_without_conditions_has_none():
    assert load_scenario("paper_sizing").conditions == ()


def test_condition_table_expands_to_every_table_speed():
    s = load_scenario("lpc_fault_tolerance")
    speeds = load_vehicle("nasa_lpc").speeds
    assert [c.speed for c in s.conditions] == pytest.approx(list(speeds))
    assert len({c.name for c in s.conditions}) == 28
    assert s.conditions[0].name == "v0" and s.conditions[19].name == "v48.77"
    assert s.conditions[19].axes == ("X", "Z", "L", "M", "N")
    assert s.conditions[20].axes == ("X", "L", "M", "N")  # wing-borne, lift rotors parked


def test_condition_table_range_and_stride(tmp_path):
    data = {
        "name": "t",
        "vehicle": "nasa_lpc",
        "failures": ["n1:loss"],
        "condition_table": {"speeds_m_s": [10, 50], "every": 5},
    }
    s = load_scenario(_write(tmp_path, data))
    table = [v for v in load_vehicle("nasa_lpc").speeds if 10 <= v <= 50][::5]
    assert [c.speed for c in s.conditions] == pytest.approx(table)


def test_negative_speed_is_named(tmp_path):
    data = {
        **HYBRID_STUDY,
        "conditions": [{"name": "hover", "speed_m_s": 0}, {"name": "back", "speed_m_s": -3}],
    }
    err = _error(tmp_path, data)
    assert err.field == "conditions[1].speed_m_s" and err.source == str(tmp_path / "s.yaml")
    assert "greater than or equal to 0" in str(err)


def test_speed_outside_a_scheduled_table_is_named(tmp_path):
    data = {
        "name": "t",
        "vehicle": "nasa_lpc",
        "failures": ["n1:loss"],
        "conditions": [{"name": "fast", "speed_m_s": 80}],
    }
    err = _error(tmp_path, data)
    assert err.field == "conditions[0].speed_m_s"
    assert "outside the table" in err.reason and "nasa_lpc" in err.reason


def test_fewer_effectors_than_axes_in_hover_is_named(tmp_path):
    data = {
        "name": "t",
        "vehicle": "fixed_wing_ultrastick25e",
        "failures": [],
        "conditions": [{"name": "hover", "speed_m_s": 0}],
    }
    err = _error(tmp_path, data)
    assert err.field == "conditions[0]"
    assert "cannot hover" in err.reason


def test_a_tricopter_in_hover_is_named(tmp_path):
    model = read_yaml(find_resource("hexacopter_pnpnpn", "models"))
    model["effectors"] = model["effectors"][:3]
    model["name"] = "tri"
    _write(tmp_path, model, "tri.yaml")
    err = _error(
        tmp_path,
        {
            "name": "t",
            "vehicle": "tri.yaml",
            "failures": [],
            "conditions": [{"name": "hover", "speed_m_s": 0}],
        },
    )
    assert "only 3 effectors" in err.reason and "Z L M N" in err.reason


def test_a_hover_model_cannot_be_moved_to_cruise(tmp_path):
    err = _error(
        tmp_path,
        {
            "name": "t",
            "vehicle": "hexacopter_pnpnpn",
            "failures": [],
            "conditions": [{"name": "fwd", "speed_m_s": 10, "axes": ["Z", "L", "M", "N"]}],
        },
    )
    assert err.field == "conditions[0]" and "nominal_effort.method weight" in err.reason


def test_duplicate_condition_names_and_a_table_without_schedule(tmp_path):
    dup = {**HYBRID_STUDY, "conditions": [{"name": "a", "speed_m_s": 0}, {"name": "a", "speed_m_s": 19}]}
    assert "two conditions are named 'a'" in _error(tmp_path, dup).reason
    table = {**HYBRID_STUDY, "conditions": [], "condition_table": {}}
    assert _error(tmp_path, table).field == "condition_table.vehicle"


def test_scheduled_vehicle_without_conditions_still_refused_by_assess():
    s = load_scenario("paper_lpc_envelope")
    with pytest.raises(InputError, match="condition_table"):
        s.require("assess")


# ------------------------------------------------------------------ the vehicle at a condition
def test_hybrid_rescaled_to_hover_and_to_twice_its_speed(tmp_path):
    s = load_scenario(_write(tmp_path, HYBRID_STUDY))
    base = s.vehicle
    hover = s.vehicle_at("hybrid_fw_vtol", s.conditions[0])
    assert hover.authority_axes == ("Z", "L", "M", "N")
    surf = base.is_surface
    assert not np.any(hover.Bf_full[:, surf])
    assert np.array_equal(hover.Bf_full[:, ~surf], base.Bf_full[:, ~surf])
    assert np.allclose(hover.u0_full, [0, 0, base.mass * base.flight.g, 0, 0, 0])
    assert np.array_equal(hover.A, rigid_body_state_matrix(0.0, base.flight.g))
    own = s.vehicle_at("hybrid_fw_vtol", s.conditions[1])  # its own condition: unchanged
    assert np.array_equal(own.Bf_full, base.Bf_full) and np.array_equal(own.u0, base.u0)
    assert np.array_equal(own.A, base.A) and own.authority_axes == base.authority_axes
    fast = s.vehicle_at("hybrid_fw_vtol", Condition("fast", 38.0))
    assert np.allclose(fast.Bf_full[:, surf], 4 * base.Bf_full[:, surf])
    assert np.allclose(fast.u0_full, 4 * base.u0_full)  # cruise drag ∝ V²
    assert np.allclose(fast.A[:6, :6], 2 * base.A[:6, :6]) and np.array_equal(fast.A[:, 6:], base.A[:, 6:])


# ------------------------------------------------------------------ increment model: loss = zero
def _absolute(sv, speed, axes):
    """Slow obvious construction: absolute inputs and limits, u0 = B u_trim (the trim effort)."""
    v = sv.at(speed, increments=False).with_axes(axes)
    return v.with_u0(v.Bf_full @ sv.trim_at(speed))


@pytest.mark.parametrize("speed", [0.0, 23.15, 56.58888889])
@pytest.mark.parametrize("failure", ["n1:loss", "n6:loss", "n3:loss=0.4", "n9:loss"])
def test_a_lost_effector_of_the_increment_model_stops_at_absolute_zero(speed, failure):
    sv = load_vehicle("nasa_lpc")
    axes = ("X", "Z", "L", "M", "N")
    inc = sv.at(speed).with_axes(axes)
    ab = _absolute(sv, speed, axes)
    case = FailureCase.parse(failure)
    fi, fa = case.failed_system(inc), case.failed_system(ab)
    assert np.array_equal(fa.u0, ab.u0)  # absolute inputs: a lost effector already gives 0
    lost = inc.index(case.effectors[0])
    # the demand on the others: the lost fraction of the effector's trim effort
    frac = case.failures[0].fraction
    assert np.allclose(fi.u0, frac * inc.Bf_full[inc.axis_rows, lost] * sv.trim_at(speed)[lost])
    a = xacai(fi.Bl, fi.Bnl, fi.lower, fi.upper, fi.u0, degenerate="skip").value
    # by hand: the remaining effectors at absolute inputs must hold the whole trim effort
    live = fa.live
    Bh = ab.Bf_full[ab.axis_rows][:, live] * case.H(ab)[live]
    lo, hi = ab.lower[live], ab.upper[live]
    parked = sv.parked(speed)[live]
    lo, hi = np.where(parked, 0.0, lo), np.where(parked, 0.0, hi)
    slow = xacai(Bh, np.zeros_like(Bh), lo, hi, ab.u0, degenerate="skip").value
    assert a == pytest.approx(slow, rel=1e-9, abs=1e-9 * max(1.0, abs(slow)))


def test_a_parked_rotor_loss_is_the_nominal_vehicle():
    sv = load_vehicle("nasa_lpc")
    v = sv.at(56.58888889).with_axes(("X", "L", "M", "N"))
    fs = FailureCase.parse("n1:loss").failed_system(v)
    assert np.array_equal(fs.u0, v.u0)
    nominal = xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0, degenerate="skip").value
    assert xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate="skip").value == nominal


# ------------------------------------------------------------------ assess over conditions
def test_assess_runs_every_case_at_every_condition(tmp_path):
    s = load_scenario(_write(tmp_path, HYBRID_STUDY))
    table = run_assessment(s)
    assert [(r["condition"], r["group"]) for r in table] == [
        (c, f) for c in ("hover", "cruise") for f in ("rho1:lock@limits", "tau1:loss=0.1")
    ]
    hover_lock = table[0]
    assert hover_lock["controllable"] and hover_lock["xacai"] == pytest.approx(table.meta["rho_ref"]["hover"])
    assert set(table.meta["rho_ref"]) == {"hover", "cruise"}
    worst = table.meta["driver"]
    margins = {(r["condition"], r["failure"]): (r["max_xacai"] - r["required"]) / r["rho_ref"] for r in table}
    assert (worst["condition"], worst["failure"]) == min(margins, key=margins.get)
    assert "condition" in table.to_csv().splitlines()[0].split(",")


# ------------------------------------------------------------------ size over conditions
def _one_condition_model(tmp_path, condition: str):
    """The hybrid written by hand at one condition: a model file with no conditions at all."""
    model = read_yaml(find_resource("hybrid_fw_vtol", "models"))
    if condition == "hover":
        model["flight_condition"]["u_b0_m_s"] = 0.0
        model["authority_axes"] = ["Z", "L", "M", "N"]
        model["nominal_effort"] = {
            "method": "explicit",
            "efforts": {"Z": model["mass_kg"] * model["flight_condition"]["g_m_s2"]},
        }
        model["state_matrix"] = rigid_body_state_matrix(0.0, 9.8).tolist()
        for e in model["effectors"]:
            if e["kind"] == "surface":
                e["derivatives"], e["even"] = {}, []
    model["name"] = f"hybrid_{condition}"
    return _write(tmp_path, model, f"hybrid_{condition}.yaml")


def test_kmax_over_conditions_matches_sizing_each_condition_alone(tmp_path):
    s = load_scenario(_write(tmp_path, HYBRID_STUDY))
    both = size(s)
    alone = {}
    for c in ("hover", "cruise"):
        path = _one_condition_model(tmp_path, c)
        data = {
            **copy.deepcopy(HYBRID_STUDY),
            "name": f"alone_{c}",
            "vehicle": path.name,
            "reference": {"vehicle": path.name},
        }
        del data["conditions"]
        alone[c] = size_one_condition(load_scenario(_write(tmp_path, data, f"alone_{c}.yaml")))
    for number in (1, 2):
        km, drv = both.kmax(number)
        for n in both.names:
            by_hand = max(
                (alone[c].case(number).kmax[n], c) for c in alone if alone[c].case(number).kmax[n] is not None
            )
            assert km[n] == pytest.approx(by_hand[0], rel=1e-9)
            if by_hand[0] > 1 + 1e-9:
                assert drv[n]["condition"] == by_hand[1]
                assert drv[n]["failure"] == alone[by_hand[1]].case(number).kmax_driver[n]
    # hover: the aileron lock costs nothing, the VTOL-rotor loss drives
    hover = both.per_condition["hover"].case(1)
    for r in hover.results:
        if str(r.failure).startswith("rho1"):
            assert np.allclose(r.K, 1.0)
    km, drv = both.kmax(1)
    assert drv["tau3"] == {"condition": "hover", "failure": "tau1:loss=0.1"}
    assert drv["zeta"]["condition"] == "cruise" and drv["zeta"]["failure"].startswith("rho1")
    _check_bars_by_condition(both)


def _check_bars_by_condition(study):
    """Two conditions are drawn as grouped bars (one series per condition), heights = K_max there."""
    from matplotlib.patches import Rectangle

    from ftsizing.plots.conditions import kmax_against_condition

    fig = kmax_against_condition(study, 1)
    ax = fig.axes[0]
    assert not ax.get_lines() or all(len(ln.get_xdata()) == 2 for ln in ax.get_lines())  # K = 1 only
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert [t.split(" (")[0] for t in legend] == ["hover", "cruise"]
    bars = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_facecolor()[3] > 0]
    by = study.kmax_by_condition(1)
    expected = [by[c][n] for c in ("hover", "cruise") for n in study.names if by[c][n] is not None]
    assert sorted(b.get_height() for b in bars) == pytest.approx(sorted(expected), rel=1e-12)


def test_size_cli_writes_conditions_into_the_run_directory(tmp_path):
    from ftsizing.cli.main import main

    path = _write(tmp_path, HYBRID_STUDY)
    out = tmp_path / "run"
    assert main(["size", str(path), "--out", str(out), "--no-figures"]) == 0
    rows = list(csv.DictReader((out / "kmax.csv").open()))
    assert {"condition", "kmax_driver"} <= set(rows[0])
    tau3 = next(r for r in rows if r["effector"] == "tau3" and r["case"] == "1")
    assert (tau3["condition"], tau3["kmax_driver"]) == ("hover", "tau1:loss=0.1")
    assert next(iter(csv.DictReader((out / "scenarios.csv").open())))["condition"] == "hover"
    assert (out / "conditions" / "hover" / "sizing.json").exists()
    checked = check_run_directory(out, "size")  # every file against its documented schema
    assert {"sizing.json", "kmax_by_condition.csv", "scenarios.csv"} <= set(checked)
    assert "sizing.json" in check_run_directory(out / "conditions" / "hover", "size")
    doc = json.loads((out / "sizing.json").read_text())
    assert doc["cases"][0]["kmax_condition"]["tau3"] == "hover"
    speeds = list(csv.DictReader((out / "kmax_by_condition.csv").open()))
    assert [r["condition"] for r in speeds if r["case"] == "1"] == ["hover", "cruise"]


def test_single_condition_size_refuses_a_scenario_with_conditions(tmp_path):
    with pytest.raises(InputError, match="has conditions"):
        size_one_condition(load_scenario(_write(tmp_path, HYBRID_STUDY)))


# ------------------------------------------------------------------ nasa_lpc across speeds
def _lpc(tmp_path, **table):
    data = read_yaml(find_resource("lpc_fault_tolerance", "scenarios"))
    data["condition_table"] = [{**t, **table} for t in data["condition_table"]]
    return load_scenario(_write(tmp_path, data))


def test_lpc_study_on_a_few_speeds(tmp_path):
    s = _lpc(tmp_path, every=7)  # v0, v18.01, v36.01 | v48.87, v66.88 (wing-borne)
    assert [c.name for c in s.conditions] == ["v0", "v18.01", "v36.01", "v48.87", "v66.88"]
    r = size(s)
    for number in (1, 2):
        km, _ = r.kmax(number)
        for n in r.names:
            per = [st.case(number).kmax[n] for st in r.per_condition.values()]
            assert km[n] == max(k for k in per if k is not None)
    wing = r.per_condition["v66.88"]
    lift = [f"n{i}" for i in range(1, 9)]
    losses = [x for x in wing.case(1).results if str(x.failure).split(":")[0] in lift]
    assert len(losses) == 8 and all(np.allclose(x.K, 1.0) for x in losses)  # parked: no-ops
    assert all(x.authority == pytest.approx(wing.rho_ref) for x in losses)
    assert r.per_condition["v0"].case(1).kmax["n4"] > 1  # hover: a lift-rotor loss costs


@pytest.mark.parametrize("speed", [0.0, 23.15])
def test_skipping_degenerate_subsets_is_exact_on_the_lpc(speed):
    """No even terms: the XACAI is a zonotope's boundary distance, its facets have regular subsets."""
    sv = load_vehicle("nasa_lpc")
    v = sv.at(speed).with_axes(("X", "Z", "L", "M", "N"))
    for failure in ("none", "n1:loss", "elevator_left:lock@max"):
        fs = FailureCase.parse(failure).variants(v)[0].failed_system(v)
        skip = xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate="skip").value
        full = xacai(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate="min").value
        assert skip == pytest.approx(full, rel=1e-9)


@pytest.mark.slow
def test_lpc_full_study_across_28_speeds():
    r = size(load_scenario("lpc_fault_tolerance"))
    assert len(r.per_condition) == 28
    rows = r.kmax_speed_rows()
    assert len(rows) == 28 * len(r.case_keys())
    km, _ = r.kmax(1)
    assert all(math.isfinite(k) and k >= 1 for k in km.values())


def test_air_density_scales_surfaces_and_drag(tmp_path):
    s = load_scenario(_write(tmp_path, HYBRID_STUDY))
    base = s.vehicle
    thin = s.vehicle_at("hybrid_fw_vtol", Condition("thin", 19.0, base.flight.air_density / 2))
    surf = base.is_surface
    assert np.allclose(thin.Bf_full[:, surf], base.Bf_full[:, surf] / 2)
    assert np.array_equal(thin.Bf_full[:, ~surf], base.Bf_full[:, ~surf])
    assert np.allclose(thin.u0_full, base.u0_full / 2)


def test_a_vehicle_with_a_design_is_rebuilt_from_it():
    """The interface of the design branch: ``vehicle.design.at(speed, air_density=...)``."""
    from types import SimpleNamespace

    from ftsizing.model.at_condition import vehicle_at

    calls = []
    base = load_vehicle("hybrid_fw_vtol")

    def at(speed, *, air_density=None):
        calls.append((speed, air_density))
        return base

    designed = SimpleNamespace(name="d", design=SimpleNamespace(at=at))
    v = vehicle_at(designed, Condition("hover", 0.0, 1.1))
    assert calls == [(0.0, 1.1)] and v.authority_axes == ("Z", "L", "M", "N")


def test_the_linear_model_doubles_a_stopped_rotors_lift():
    """Why a lift-rotor loss at Δ = −trim is conservative: T ∝ ω² has dT/dω·ω = 2T, so the lift
    rotors' linear trim effort at hover is about twice the weight they carry (docs/conditions.md)."""
    sv = load_vehicle("nasa_lpc")
    v = sv.at(0.0)
    lift = [v.index(f"n{i}") for i in range(1, 9)]
    linear = -float(v.Bf_full[2, lift] @ sv.trim_at(0.0)[lift])
    weight = sv.mass * v.flight.g
    assert 1.8 < linear / weight < 2.2


def test_assess_cli_prints_conditions_and_the_driving_pair(tmp_path, capsys):
    from ftsizing.cli.main import main

    path = _write(tmp_path, HYBRID_STUDY)
    assert main(["assess", str(path), "--json", str(tmp_path / "a.json")]) == 0
    out = capsys.readouterr().out
    assert "2 failure cases x 2 conditions (hover, cruise)" in out
    assert "driving (condition, failure): (hover, tau1:loss=0.1)" in out
    doc = json.loads((tmp_path / "a.json").read_text())
    assert doc["driver"] == {"condition": "hover", "failure": "tau1:loss=0.1"}
    assert [r["condition"] for r in doc["rows"]] == ["hover", "hover", "cruise", "cruise"]


def test_vehicle_at_follows_replaced_vehicles(tmp_path):
    from dataclasses import replace

    s = load_scenario(_write(tmp_path, HYBRID_STUDY))
    hover = s.conditions[0]
    before = s.vehicle_at("hybrid_fw_vtol", hover)
    assert s.vehicle_at("hybrid_fw_vtol", hover) is before  # cached
    heavier = replace(s.vehicle, mass=2 * s.vehicle.mass)
    s2 = replace(s, vehicles={"hybrid_fw_vtol": heavier})
    assert s2.vehicle_at("hybrid_fw_vtol", hover).u0_full[2] == pytest.approx(2 * before.u0_full[2])


def test_a_reference_without_authority_at_a_condition_is_named(tmp_path):
    """The paper's fixed-wing reference (no VTOL rotors) cannot hover: ρ_ref ≤ 0 asks nothing."""
    data = {
        **HYBRID_STUDY,
        "reference": {"vehicle": "hybrid_fw_vtol", "exclude": ["tau1", "tau2", "tau3", "tau4"]},
    }
    s = load_scenario(_write(tmp_path, data))
    for run in (run_assessment, size):
        with pytest.raises(InputError, match="no authority at condition hover") as exc:
            run(s)
        assert exc.value.field == "reference"
