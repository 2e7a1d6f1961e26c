"""Configuration models: derivatives estimated from a design (multirotor, quadplane, fixed-wing)."""

import math

import numpy as np
import pytest
import yaml
from scipy.integrate import quad

import ftsizing as fts
from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource
from ftsizing.model import estimation as est
from ftsizing.model.configuration import Configuration

AXES = ("X", "Y", "Z", "L", "M", "N")


def _design(name):
    return yaml.safe_load(find_resource(name, "models").read_text())


def _write(tmp_path, data, name="design.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False))
    return path


def _error(tmp_path, data) -> InputError:
    path = _write(tmp_path, data)
    with pytest.raises(InputError) as info:
        fts.load_vehicle(path)
    assert str(path) in str(info.value)
    return info.value


# ------------------------------------------------------------------ loading
@pytest.mark.parametrize(
    "name, family, axes",
    [
        ("m600_hexacopter", "multirotor", ("Z", "L", "M", "N")),
        ("fastuav_hybrid", "quadplane", ("X", "L", "M", "N")),
        ("fixed_wing_design", "fixed_wing", ("X", "L", "M", "N")),
        ("hybrid_fw_vtol_design", "quadplane", ("X", "L", "M", "N")),
    ],
)
def test_bundled_designs_load_at_their_first_condition(name, family, axes):
    veh = fts.load_vehicle(name)
    assert isinstance(veh.design, Configuration) and veh.design.family == family
    assert veh.authority_axes == axes
    assert veh.flight.u_b0 == veh.design.conditions[0].speed
    # the design re-estimated at the same condition is the same vehicle
    again = veh.design.at_condition(veh.design.conditions[0])
    np.testing.assert_array_equal(again.Bf_full, veh.Bf_full)
    np.testing.assert_array_equal(again.u0_full, veh.u0_full)
    for e in veh.effectors:
        keys = {"area_m2"} if e.kind == "surface" else {"x_m", "y_m", "spin", "max_thrust_N", "role"}
        assert keys <= set(e.basis)


def test_calibrated_vehicles_have_no_design(hybrid):
    assert hybrid.design is None


def test_units_are_converted(tmp_path):
    data = _design("fixed_wing_design")
    data["inputs"]["data:geometry:wing:surface"] = {"value": 3100.0, "units": "cm**2"}
    data["inputs"]["data:geometry:wing:span"] = {"value": 1270.0, "units": "mm"}
    data["inputs"]["data:weight:mtow"] = {"value": 1959.0, "units": "g"}
    veh = fts.load_vehicle(_write(tmp_path, data))
    ref = fts.load_vehicle("fixed_wing_design")
    np.testing.assert_allclose(veh.Bf_full, ref.Bf_full, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(veh.u0_full, ref.u0_full, rtol=1e-12)


def test_assumed_values_are_listed():
    veh = fts.load_vehicle("m600_hexacopter")
    assert "data:propulsion:multirotor:propeller:torque_to_thrust" in veh.design.assumed
    assert "data:geometry:arms:length" not in veh.design.assumed


# ------------------------------------------------------------------ multirotor (eq 34-36)
def test_multirotor_columns_are_eq_34_to_36():
    veh = fts.load_vehicle("m600_hexacopter")
    arm, f, k = 0.489, 49.7, 0.025
    for i, e in enumerate(veh.effectors):
        az = math.radians(30 + 60 * i)
        x, y = arm * math.cos(az), arm * math.sin(az)
        spin = 1 if i % 2 == 0 else -1
        expected = [0, 0, -f, -y * f, x * f, spin * k * f]
        np.testing.assert_allclose(e.derivatives, expected, atol=1e-12)
    np.testing.assert_allclose(veh.u0_full, [0, 0, -15.42 * 9.80665, 0, 0, 0])
    # PNPNPN loses all authority with one rotor out (Du et al. 2015)
    assert fts.assess(veh, "f1:loss").xacai == pytest.approx(0.0, abs=1e-9)


def test_multirotor_inertia_point_masses_and_sphere():
    """Planar parts give Izz = Ixx + Iyy; the body sphere adds 2/5 m r² to each axis."""
    veh = fts.load_vehicle("m600_hexacopter")
    I = veh.inertia
    body = 15.42 - 6 * (0.080 + 0.285 + 0.033) - 0.156
    assert I[2, 2] - I[0, 0] - I[1, 1] == pytest.approx(-0.4 * body * 0.15**2, rel=1e-12)
    units = 6 * (0.080 + 0.285 + 0.033) * 0.489**2 + 0.156 * 0.489**2 / 3
    assert I[2, 2] == pytest.approx(units + 0.4 * body * 0.15**2, rel=1e-12)


# ------------------------------------------------------------------ textbook formulas
@pytest.mark.parametrize("E", [0.1, 0.25, 0.4, 0.7])
def test_flap_effectiveness_against_the_thin_airfoil_integral(E):
    """τ = -∂α_L0/∂δ, α_L0 = -(1/π)∫ dz/dx (cos θ - 1) dθ with dz/dx = -δ behind the hinge."""
    theta_h = math.acos(1 - 2 * (1 - E))
    integral, _ = quad(lambda t: -(math.cos(t) - 1), theta_h, math.pi)
    assert est.flap_effectiveness(E) == pytest.approx(integral / math.pi, rel=1e-10)


def test_strip_integrals_against_quadrature():
    span, area, taper, a, b = 2.1, 0.6, 0.55, 0.3, 0.9
    root = 2 * area / (span * (1 + taper))
    chord = lambda y: root * (1 - (1 - taper) * y / span)  # noqa: E731
    I0, I1 = est.strip_integrals(span, area, taper, a, b)
    assert I0 == pytest.approx(quad(chord, a * span, b * span)[0], rel=1e-12)
    assert I1 == pytest.approx(quad(lambda y: chord(y) * y, a * span, b * span)[0], rel=1e-12)
    assert est.strip_integrals(span, area, taper, 0, 1)[0] == pytest.approx(area, rel=1e-12)


def test_lift_curve_slope_limits():
    assert est.lift_curve_slope(1e6) == pytest.approx(2 * math.pi * est.AIRFOIL_EFFICIENCY, rel=1e-5)
    assert est.lift_curve_slope(1e-4) == pytest.approx(math.pi * 1e-4 / 2, rel=1e-3)  # slender wing


def test_elevator_and_rudder_are_nelsons_tail_volume_formulas():
    """A surface spanning its whole tail: C_mδe = -V_H η τ C_Lα,t and C_nδr = -V_V η τ C_Lα,v."""
    veh = fts.load_vehicle("hybrid_fw_vtol_design")
    v = veh.design.inputs
    q = 0.5 * 1.225 * 19.0**2
    w = "data:geometry:wing"
    S, c, b = v[f"{w}:surface"], v[f"{w}:MAC:length"], v[f"{w}:span"]
    eta = v["data:aerodynamics:tail:efficiency"]
    ht = "data:geometry:tail:horizontal"
    VH = v[f"{ht}:arm"] * v[f"{ht}:surface"] / (S * c)
    slope_h = est.lift_curve_slope(v[f"{ht}:span"] ** 2 / v[f"{ht}:surface"])
    Cm = -VH * eta * est.flap_effectiveness(0.4) * slope_h
    both = veh.effector("eta1").derivatives[4] + veh.effector("eta2").derivatives[4]
    assert both == pytest.approx(q * S * c * Cm, rel=1e-12)
    vt = "data:geometry:tail:vertical"
    VV = v[f"{vt}:arm"] * v[f"{vt}:surface"] / (S * b)
    slope_v = est.lift_curve_slope(v[f"{vt}:span"] ** 2 / v[f"{vt}:surface"])
    Cn = -VV * eta * est.flap_effectiveness(0.5) * slope_v
    assert veh.effector("zeta").derivatives[5] == pytest.approx(q * S * b * Cn, rel=1e-12)


def test_derivatives_follow_the_inputs():
    design = fts.load_vehicle("fastuav_hybrid").design
    base = design.at(16.0)
    ht = "data:geometry:tail:horizontal:surface"
    bigger = design.at(16.0, inputs={ht: 1.5 * design.inputs[ht]})
    m = base.index("elev_r")
    assert abs(bigger.Bf_full[4, m]) > abs(base.Bf_full[4, m])
    fast = design.at(20.0)
    assert fast.Bf_full[4, m] == pytest.approx(base.Bf_full[4, m] * (20 / 16) ** 2, rel=1e-12)


def test_hover_surfaces_carry_no_effort():
    veh = fts.load_vehicle("fastuav_hybrid").design.at(0.0)
    assert veh.authority_axes == ("Z", "L", "M", "N")
    assert not np.any(veh.Bf_full[:, veh.is_surface])
    np.testing.assert_allclose(veh.u0_full, [0, 0, -15.0 * 9.80665, 0, 0, 0])


def test_cruise_effort_is_the_drag_polar():
    veh = fts.load_vehicle("fastuav_hybrid")
    v = veh.design.inputs
    q = 0.5 * 1.207 * 16.0**2
    S, b = v["data:geometry:wing:surface"], v["data:geometry:wing:span"]
    CL = 15.0 * 9.80665 / (q * S)
    CD = v["data:aerodynamics:CD0"] + CL**2 / (math.pi * v["data:aerodynamics:CDi:e"] * b**2 / S)
    assert veh.u0_full[0] == pytest.approx(q * S * CD, rel=1e-12)


def test_complex_step_through_the_estimate():
    """The estimate is complex-step safe: its complex-step derivative matches a central difference."""
    design = fts.load_vehicle("fastuav_hybrid").design
    name, h = "data:geometry:tail:horizontal:arm", 1e-30
    v = dict(design.inputs)
    cs = np.imag(design.effectiveness({**v, name: v[name] + 1j * h}, speed=16.0, density=1.2)) / h
    d = 1e-6
    fd = (
        design.effectiveness({**v, name: v[name] + d}, speed=16.0, density=1.2)
        - design.effectiveness({**v, name: v[name] - d}, speed=16.0, density=1.2)
    ) / (2 * d)
    np.testing.assert_allclose(cs, fd, rtol=1e-7, atol=1e-7)
    assert np.any(cs != 0)


# ------------------------------------------------------------------ estimated vs published (eq 83)
def test_estimated_versus_published_table(capsys):
    """Eq 83 beside the estimate on the paper's geometry (printed with pytest -s).

    Not tuned: what must hold is that every derivative eq 83 gives is estimated
    with the same sign and a finite, non-zero ratio; the ratios themselves are
    recorded in docs/estimation.md.
    """
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "derivative_table", Path(__file__).parents[1] / "tools" / "derivative_table.py"
    )
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    rows = tool.table_rows()
    with capsys.disabled():
        print("\n" + tool.format_table(rows))
    published = [r for r in rows if r["published"] != 0]
    assert len(published) == np.count_nonzero(fts.load_vehicle("hybrid_fw_vtol").Bf_full)
    for r in published:
        assert math.isfinite(r["ratio"]) and r["ratio"] > 0, r
    # the rotors' thrust and arms are eq 34-35 on Table 2's data: equal to print precision
    # (their reactive torques use an assumed propeller torque ratio)
    thrust_and_arms = {("tau_p", "X")} | {(f"tau{i}", a) for i in range(1, 5) for a in "ZLM"}
    for r in published:
        if (r["effector"], r["axis"]) in thrust_and_arms:
            assert r["ratio"] == pytest.approx(1.0, abs=0.01), r


# ------------------------------------------------------------------ named bad-input errors
def test_negative_speed(tmp_path):
    data = _design("fastuav_hybrid")
    data["conditions"][0]["speed_m_s"] = -5.0
    err = _error(tmp_path, data)
    assert err.field == "conditions[0].speed_m_s"
    with pytest.raises(InputError, match="speed"):
        fts.load_vehicle("fastuav_hybrid").design.at(-1.0)


def test_fewer_rotors_than_axes_in_hover(tmp_path):
    data = _design("fastuav_hybrid")
    data["rotors"] = data["rotors"][:4]  # pusher + 3 lift rotors, with a hover condition
    err = _error(tmp_path, data)
    assert err.field == "rotors" and "at least 4 lift rotors" in err.reason
    mr = _design("m600_hexacopter")
    mr["rotors"] = mr["rotors"][:3]
    assert "at least 4" in _error(tmp_path, mr).reason


def test_missing_geometry_for_the_family(tmp_path):
    data = _design("fastuav_hybrid")
    del data["inputs"]["data:geometry:tail:horizontal:arm"]
    err = _error(tmp_path, data)
    assert err.field == "inputs.data:geometry:tail:horizontal:arm" and "quadplane" in err.reason
    mr = _design("m600_hexacopter")
    del mr["inputs"]["data:geometry:arms:length"]
    assert _error(tmp_path, mr).field == "inputs.data:geometry:arms:length"


def test_surfaces_on_a_hover_only_vehicle(tmp_path):
    data = _design("fastuav_hybrid")
    data["conditions"] = [{"name": "hover", "speed_m_s": 0.0}]
    err = _error(tmp_path, data)
    assert err.field == "surfaces" and "hover-only" in err.reason
    mr = _design("m600_hexacopter")
    mr["surfaces"] = [{"name": "rho1", "type": "aileron", "side": "right"}]
    err = _error(tmp_path, mr)
    assert err.field == "surfaces" and "multirotor" in err.reason


@pytest.mark.parametrize("units, expect", [("furlong", "unknown units"), ("kg", "measure a mass")])
def test_units_are_checked(tmp_path, units, expect):
    data = _design("fixed_wing_design")
    data["inputs"]["data:geometry:wing:span"] = {"value": 1.27, "units": units}
    err = _error(tmp_path, data)
    assert err.field == "inputs.data:geometry:wing:span.units" and expect in err.reason


def test_unknown_input_and_effector_group_mismatches(tmp_path):
    data = _design("fixed_wing_design")
    data["inputs"]["data:geometry:wing:area"] = {"value": 0.31, "units": "m**2"}
    assert "unknown input" in _error(tmp_path, data).reason
    fw = _design("fixed_wing_design")
    fw["rotors"].append({"name": "lift", "role": "vtol", "x_m": 0.5, "y_m": 0.3, "spin": 1})
    assert "no lift rotors" in _error(tmp_path, fw).reason
    mr = _design("m600_hexacopter")
    mr["conditions"] = [{"name": "cruise", "speed_m_s": 10.0}]
    with pytest.raises(InputError, match="hover only"):
        fts.load_vehicle(_write(tmp_path, mr))
    both = _design("fastuav_hybrid")
    both["inputs"]["data:propulsion:multirotor:propeller:torque_to_thrust"] = {"value": 0.02, "units": "m"}
    assert "not both" in _error(tmp_path, both).reason


def test_cli_reports_a_bad_design_with_status_2(tmp_path, capsys):
    from ftsizing.cli import main

    data = _design("fastuav_hybrid")
    del data["inputs"]["data:geometry:tail:vertical:arm"]
    model = _write(tmp_path, data, "bad_design.yaml")
    scen = tmp_path / "s.yaml"
    scen.write_text(yaml.safe_dump({"name": "s", "vehicle": str(model), "failures": ["ail_r:loss"]}))
    assert main(["assess", str(scen)]) == 2
    assert "data:geometry:tail:vertical:arm" in capsys.readouterr().err


def test_multirotor_reproduces_du_et_al_hexacopter(tmp_path):
    """Du et al.'s hexacopter (models/hexacopter_pnpnpn.yaml, per newton) from its design data."""
    du = fts.load_vehicle("hexacopter_pnpnpn")
    f_max = 6.125
    data = {
        "configuration": "multirotor",
        "name": "du_hexacopter",
        "inputs": {
            "data:weight:mtow": {"value": 1.535, "units": "kg"},
            "data:environment:gravity": {"value": 9.8, "units": "m/s**2"},
            "data:geometry:arms:length": {"value": 0.275, "units": "m"},
            "data:propulsion:multirotor:propeller:thrust:takeoff": {"value": f_max, "units": "N"},
            "data:propulsion:multirotor:propeller:torque_to_thrust": {"value": 0.1, "units": "m"},
            **{
                f"data:weight:inertia:{k}": {"value": v, "units": "kg*m**2"}
                for k, v in (("Ixx", 0.0411), ("Iyy", 0.0478), ("Izz", 0.0599))
            },
        },
        "rotors": [
            {"name": f"f{i + 1}", "azimuth_deg": 60 * i, "spin": 1 if i % 2 == 0 else -1} for i in range(6)
        ],
        "conditions": [{"name": "hover", "speed_m_s": 0.0}],
    }
    veh = fts.load_vehicle(_write(tmp_path, data))
    # per unit thrust setting here, per newton there
    np.testing.assert_allclose(veh.Bf_full, f_max * du.Bf_full, atol=1e-9)
    np.testing.assert_allclose(veh.u0_full, du.u0_full, rtol=1e-12)
    for case in ("f1:loss", "f2:loss, f5:loss"):
        assert fts.assess(veh, case).xacai == pytest.approx(fts.assess(du, case).xacai, abs=1e-9)
