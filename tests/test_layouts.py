"""Layouts: every control surface's column is what its lifting surface's geometry gives.

Hand-checked columns (an elevon on a swept wing, a ruddervator on a V-tail), the
canard's sign, twin fins against one fin, the type name not entering the column,
the bad-input messages of surfaces, and every bundled configuration model giving
the same matrices as the code before the columns were made geometry-driven
(``tests/data/configuration_columns.json``: hex floats, written from that code's
output; never regenerate it to make a test pass).
"""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from ftsizing.io.errors import InputError
from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.vehicle import rigid_body_state_matrix

ROOT = Path(__file__).resolve().parents[1]
SNAPSHOT = json.loads((ROOT / "tests" / "data" / "configuration_columns.json").read_text(encoding="utf-8"))
AXES = ("X", "Y", "Z", "L", "M", "N")
RHO, SPEED = 1.225, 20.0
Q = 0.5 * RHO * SPEED**2


def _slope(aspect_ratio):
    """Helmholtz/DATCOM lift slope with η = 0.95, written out (Raymer ch. 12)."""
    return 2 * math.pi * aspect_ratio / (2 + math.sqrt(4 + aspect_ratio**2 / 0.95**2))


def _tau(chord_ratio):
    """Glauert's flap effectiveness, written out."""
    theta = math.acos(2 * chord_ratio - 1)
    return 1 - (theta - math.sin(theta)) / math.pi


def _q(value, units=None, **kw):
    out = {"value": value, **kw}
    if units:
        out["units"] = units
    return out


def _base(**inputs):
    """A fixed-wing design with a rectangular wing of 2 m x 0.25 m and a pusher."""
    data = {
        "configuration": "fixed_wing",
        "name": "layout_test",
        "inputs": {
            "data:weight:mtow": _q(2.0, "kg"),
            "data:weight:inertia:Ixx": _q(0.1, "kg*m**2"),
            "data:weight:inertia:Iyy": _q(0.1, "kg*m**2"),
            "data:weight:inertia:Izz": _q(0.2, "kg*m**2"),
            "data:geometry:wing:surface": _q(0.5, "m**2"),
            "data:geometry:wing:span": _q(2.0, "m"),
            "data:geometry:wing:MAC:length": _q(0.25, "m"),
            "data:aerodynamics:CD0": _q(0.03),
            "data:aerodynamics:CDi:e": _q(0.8),
            "data:propulsion:fixedwing:propeller:thrust:max": _q(8.0, "N"),
            "data:propulsion:fixedwing:propeller:torque_to_thrust": _q(0.02, "m"),
        },
        "surfaces": [],
        "rotors": [{"name": "prop", "role": "forward", "spin": 1}],
        "conditions": [{"name": "cruise", "speed_m_s": SPEED}],
    }
    data["inputs"].update({k: (v if isinstance(v, dict) else _q(v)) for k, v in inputs.items()})
    return data


def _fractions(prefix, chord, inner, outer):
    return {
        f"{prefix}:chord_ratio": chord,
        f"{prefix}:span_ratio:inner": inner,
        f"{prefix}:span_ratio:outer": outer,
    }


def _columns(data):
    config = configuration_from_data(data, "layout.yaml")
    vehicle = config.at(SPEED, air_density=RHO)
    return {e.name: e for e in vehicle.effectors}, vehicle


def _htail(arm=0.8, **extra):
    return {
        "data:geometry:tail:horizontal:surface": _q(0.08, "m**2"),
        "data:geometry:tail:horizontal:span": _q(0.6, "m"),
        "data:geometry:tail:horizontal:arm": _q(arm, "m"),
        "data:aerodynamics:tail:efficiency": _q(0.9),
        **extra,
    }


# ------------------------------------------------------------ bundled models unchanged
@pytest.mark.parametrize("key", sorted(SNAPSHOT))
def test_bundled_configurations_unchanged(key):
    path, condition = key.split("::")
    data = yaml.safe_load((ROOT / path).read_text(encoding="utf-8"))
    config = configuration_from_data(data, path)
    cond = next(c for c in config.conditions if c.name == condition)
    vehicle = config.at_condition(cond)
    want = SNAPSHOT[key]
    assert list(vehicle.names) == want["names"]
    B = np.column_stack([e.derivatives for e in vehicle.effectors])
    expected = np.array([[float.fromhex(x) for x in row] for row in want["B"]])
    assert np.array_equal(B, expected), np.argwhere(B != expected)
    assert [list(e.even) for e in vehicle.effectors] == want["even"]
    assert {k: float(a) for k, a in config.surface_areas().items()} == {
        k: float.fromhex(a) for k, a in want["areas"].items()
    }
    assert np.array_equal(vehicle.u0_full, [float.fromhex(x) for x in want["u0"]])
    assert np.array_equal(vehicle.A, rigid_body_state_matrix(cond.speed, vehicle.flight.g))


def test_snapshot_comparison_catches_a_one_ulp_change():
    key = "models/fixed_wing_design.yaml::cruise"
    data = yaml.safe_load((ROOT / key.split("::")[0]).read_text(encoding="utf-8"))
    arm = data["inputs"]["data:geometry:tail:horizontal:arm"]
    arm["value"] = float(np.nextafter(arm["value"], 1.0))
    vehicle = configuration_from_data(data, "planted.yaml").at(19.0)
    B = np.column_stack([e.derivatives for e in vehicle.effectors])
    expected = np.array([[float.fromhex(x) for x in row] for row in SNAPSHOT[key]["B"]])
    assert not np.array_equal(B, expected)


def test_snapshot_covers_every_bundled_configuration():
    files = [*ROOT.glob("models/*.yaml"), *ROOT.glob("models/templates/configuration_*.yaml")]
    designs = {
        str(p.relative_to(ROOT))
        for p in files
        if "configuration" in (yaml.safe_load(p.read_text(encoding="utf-8")) or {})
    }
    # the layouts added with the geometry-driven columns have their own tests below; the
    # Ultra Stick 25e from its AVL geometry has the vortex-lattice source's (tests/test_vlm.py)
    new = {
        "models/flying_wing_x8_design.yaml",
        "models/vtail_design.yaml",
        "models/ultrastick25e_design.yaml",
    }
    assert {k.split("::")[0] for k in SNAPSHOT} == designs - new


# ------------------------------------------------------------ hand-checked columns
def test_elevon_column_by_hand():
    """Rectangular wing, quarter chord swept 0.3 m at the tip, AC 0.05 m behind the CG."""
    s, c, arm, sweep = 1.0, 0.25, 0.05, 0.3
    E, inner, outer = 0.25, 0.4, 0.9
    data = _base(
        **{
            "data:geometry:wing:arm": _q(arm, "m"),
            "data:geometry:wing:tip:quarter_chord:x:local": _q(sweep, "m"),
            **_fractions("data:geometry:wing:elevon", E, inner, outer),
        }
    )
    data["surfaces"] = [
        {"name": "el_r", "type": "elevon", "side": "right"},
        {"name": "el_l", "type": "elevon", "side": "left"},
    ]
    eff, _ = _columns(data)
    strip = c * (outer - inner) * s
    t = s * (inner + outer) / 2  # the strip's centroid along the panel
    x = -arm - (t - s / 2) * sweep / s  # quarter-chord line, MAC at mid semi-span
    lift = Q * _slope(2.0**2 / 0.5) * _tau(E) * strip
    right = eff["el_r"].derivatives
    assert right[[1, 2, 3, 4]] == pytest.approx([0.0, -lift, -t * lift, x * lift], rel=1e-12, abs=1e-12)
    assert x < 0 and right[4] < 0  # behind the CG: trailing edge down pitches the nose down
    left = eff["el_l"].derivatives
    assert left[[2, 3, 4]] == pytest.approx([-lift, t * lift, x * lift], rel=1e-12)
    assert eff["el_r"].even == ("X", "N")
    drag = 0.0144 * E * strip / 0.5 * (25 - 10) / math.radians(25) * 0.5
    assert right[[0, 5]] == pytest.approx([-Q * drag, t * Q * drag], rel=1e-12)  # drag yaws right


def test_ruddervator_column_by_hand():
    """V-tail of 40° dihedral: the force splits into Z and Y, the moments follow the arm."""
    gamma, arm, E = math.radians(40.0), 0.8, 0.3
    data = _base(**_htail(arm), **_fractions("data:geometry:tail:horizontal:ruddervator", E, 0.0, 1.0))
    data["lifting_surfaces"] = {"horizontal_tail": {"dihedral_deg": 40.0}}
    data["surfaces"] = [
        {"name": "rv_r", "type": "ruddervator", "side": "right"},
        {"name": "rv_l", "type": "ruddervator", "side": "left"},
    ]
    eff, _ = _columns(data)
    s, area = 0.3, 0.04  # one panel
    lift = Q * 0.9 * _slope(0.6**2 / 0.08) * _tau(E) * area
    t = s / 2
    y, z = t * math.cos(gamma), -t * math.sin(gamma)
    F = (0.0, -lift * math.sin(gamma), -lift * math.cos(gamma))
    expected = [F[1], F[2], y * F[2] - z * F[1], arm * F[2], -arm * F[1]]
    right = eff["rv_r"].derivatives
    assert right[1:] == pytest.approx(expected, rel=1e-12)
    assert right[1] / right[2] == pytest.approx(math.tan(gamma), rel=1e-12)  # Y/Z = tan Γ
    assert right[3] == pytest.approx(-t * lift, rel=1e-12)  # roll: lift times its distance
    assert right[4] < 0 and right[5] > 0  # pitch down, and the tail pushed left yaws the nose right
    left = eff["rv_l"].derivatives
    assert left[[1, 2, 4, 5]] == pytest.approx([-right[1], right[2], right[4], -right[5]], rel=1e-12)
    # together (pitch) the side forces cancel; against each other (yaw) the lifts do
    both = right + left
    assert both[[1, 3, 5]] == pytest.approx([0, 0, 0], abs=1e-9) and both[4] == pytest.approx(2 * right[4])
    assert eff["rv_r"].even == ("X",)  # the lift moves M and N: there they are linear


def test_canard_pitches_the_other_way():
    E = 0.3
    columns = {}
    for arm in (0.8, -0.8):
        data = _base(**_htail(arm), **_fractions("data:geometry:tail:horizontal:elevator", E, 0.0, 1.0))
        data["surfaces"] = [{"name": "elev", "type": "elevator"}]
        columns[arm] = _columns(data)[0]["elev"].derivatives
    tail, canard = columns[0.8], columns[-0.8]
    assert tail[4] < 0 < canard[4]  # trailing edge down: nose down behind the CG, nose up ahead
    assert canard[4] == -tail[4] and canard[2] == tail[2]


def _fins(twin: bool):
    area, height = (0.03, 0.2) if twin else (0.06, 0.2 * math.sqrt(2))  # same aspect ratio
    inputs = {
        "data:geometry:tail:vertical:surface": _q(area, "m**2"),
        "data:geometry:tail:vertical:span": _q(height, "m"),
        "data:geometry:tail:vertical:arm": _q(0.8, "m"),
        **_fractions("data:geometry:tail:vertical:rudder", 0.4, 0.0, 1.0),
    }
    data = _base(**inputs)
    if twin:
        data["lifting_surfaces"] = {"vertical_tail": {"fins": 2, "fin_spacing_m": 0.5}}
        data["surfaces"] = [
            {"name": "rud_r", "type": "rudder", "side": "right"},
            {"name": "rud_l", "type": "rudder", "side": "left"},
            {"name": "rud_both", "type": "rudder"},
        ]
    else:
        data["surfaces"] = [{"name": "rud", "type": "rudder"}]
    return _columns(data)[0]


def test_twin_fins_are_one_fin_of_twice_the_area_at_the_same_arm():
    twin, one = _fins(True), _fins(False)
    pair = twin["rud_r"].derivatives + twin["rud_l"].derivatives
    single = one["rud"].derivatives
    # side force and yaw (Y, N) and the drag (X): twice one twin fin's, the single fin's
    assert pair[[0, 1, 5]] == pytest.approx(single[[0, 1, 5]], rel=1e-12, abs=1e-12)
    assert single[5] == pytest.approx(-0.8 * single[1], rel=1e-12)  # N = x Y, the fin at x = -arm
    # each fin's drag pitches (it acts above the CG); its yaw is the lift's (linear)
    assert twin["rud_r"].even == ("X", "M") and one["rud"].even == ("X", "M")
    assert twin["rud_r"].derivatives[5] == pytest.approx(twin["rud_l"].derivatives[5], rel=1e-12)
    # both fins' rudders as one effector: the pair's sum on the linear axes
    both = twin["rud_both"].derivatives
    assert both[[1, 3]] == pytest.approx(pair[[1, 3]], rel=1e-12)
    assert both[5] == pytest.approx(-0.8 * both[1], rel=1e-12)


def test_the_column_comes_from_the_geometry_not_the_type():
    """An aileron, an elevon and a flaperon at the same place give the same column."""
    got = {}
    for kind in ("aileron", "elevon", "flaperon"):
        data = _base(
            **{
                "data:geometry:wing:arm": _q(0.04, "m"),
                "data:geometry:wing:tip:quarter_chord:x:local": _q(0.2, "m"),
                **_fractions(f"data:geometry:wing:{kind}", 0.25, 0.5, 0.95),
            }
        )
        data["surfaces"] = [{"name": "s", "type": kind, "side": "right"}]
        got[kind] = _columns(data)[0]["s"]
    assert np.array_equal(got["aileron"].derivatives, got["elevon"].derivatives)
    assert np.array_equal(got["aileron"].derivatives, got["flaperon"].derivatives)
    assert got["aileron"].derivatives[4] != 0  # a swept wing's aileron pitches too
    assert got["elevon"].basis["type"] == "aileron"  # sized with the wing's surfaces
    assert got["elevon"].basis["surface_type"] == "elevon"


def test_static_stability_enters_the_state_matrix():
    data = _base(
        **{
            "data:aerodynamics:aircraft:cruise:CmAlpha": _q(-0.4),
            "data:aerodynamics:aircraft:cruise:CnBeta": _q(0.05),
            **_fractions("data:geometry:wing:elevon", 0.25, 0.4, 0.9),
        }
    )
    data["surfaces"] = [
        {"name": "el_r", "type": "elevon", "side": "right"},
        {"name": "el_l", "type": "elevon", "side": "left"},
    ]
    _, vehicle = _columns(data)
    rigid = rigid_body_state_matrix(SPEED, 9.80665)
    diff = vehicle.A - rigid
    assert diff[4, 2] == pytest.approx(Q * 0.5 * 0.25 * -0.4 / (0.1 * SPEED), rel=1e-12)  # M_w
    assert diff[5, 1] == pytest.approx(Q * 0.5 * 2.0 * 0.05 / (0.2 * SPEED), rel=1e-12)  # N_v
    diff[4, 2] = diff[5, 1] = 0.0
    assert not diff.any()


def test_no_tail_needed_without_tail_surfaces():
    data = _base(**_fractions("data:geometry:wing:elevon", 0.25, 0.4, 0.9))
    data["surfaces"] = [{"name": "el_r", "type": "elevon", "side": "right"}]
    config = configuration_from_data(data, "layout.yaml")
    assert not any("tail" in name for name in config.inputs)
    assert not any("tail" in name for name in config.assumed)


# ------------------------------------------------------------ bad input
def _elevon_wing():
    data = _base(**_fractions("data:geometry:wing:elevon", 0.25, 0.4, 0.9))
    data["surfaces"] = [{"name": "el_r", "type": "elevon", "side": "right"}]
    return data


def _error(data) -> InputError:
    with pytest.raises(InputError) as exc:
        configuration_from_data(data, "bad_layout.yaml")
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith("bad_layout.yaml: "), msg
    return exc.value


@pytest.mark.parametrize("value", [0.0, -0.2, 1.2])
def test_hinge_fraction_outside_the_chord(value):
    data = _elevon_wing()
    data["inputs"]["data:geometry:wing:elevon:chord_ratio"] = _q(value)
    err = _error(data)
    # the physical domain of a hinge fraction refuses it at load, at the input's value
    assert err.field == "inputs.data:geometry:wing:elevon:chord_ratio.value"
    assert "(0, 1]" in err.reason and f"= {value:g} " in err.reason


@pytest.mark.parametrize("edge, value", [("outer", 1.1), ("inner", -0.1), ("inner", 1.0), ("outer", 0.3)])
def test_span_fraction_beyond_its_panel(edge, value):
    data = _elevon_wing()
    data["inputs"][f"data:geometry:wing:elevon:span_ratio:{edge}"] = _q(value)
    err = _error(data)
    field = f"inputs.data:geometry:wing:elevon:span_ratio:{edge}"
    if 0.0 <= value <= 1.0:  # a fraction, but not of this panel: the layout refuses it
        assert err.field == field and "panel" in err.reason
    else:  # not a fraction at all: its physical domain refuses it first, at its value
        assert err.field == f"{field}.value" and "[0, 1]" in err.reason


def test_control_surface_on_a_missing_panel():
    data = _elevon_wing()
    data["inputs"].update(
        {k: _q(v) for k, v in _fractions("data:geometry:tail:horizontal:elevator", 0.3, 0, 1).items()}
    )
    data["surfaces"].append({"name": "elev", "type": "elevator"})
    err = _error(data)
    assert err.field == "surfaces.1.type"
    assert "elev" in err.reason and "horizontal_tail" in err.reason


def test_layout_of_a_missing_panel_and_misplaced_fields():
    data = _elevon_wing()
    data["lifting_surfaces"] = {"horizontal_tail": {"dihedral_deg": 40}}
    assert _error(data).field == "lifting_surfaces.horizontal_tail"
    data = _elevon_wing()
    data["lifting_surfaces"] = {"wing": {"fins": 2, "fin_spacing_m": 0.3}}
    assert _error(data).field == "lifting_surfaces.wing"


def test_a_single_fin_has_no_sides():
    data = copy.deepcopy(_base(**_htail()))
    data["inputs"].update(
        {
            "data:geometry:tail:vertical:surface": _q(0.03, "m**2"),
            "data:geometry:tail:vertical:span": _q(0.2, "m"),
            "data:geometry:tail:vertical:arm": _q(0.8, "m"),
            **{k: _q(v) for k, v in _fractions("data:geometry:tail:vertical:rudder", 0.4, 0, 1).items()},
        }
    )
    data["surfaces"] = [{"name": "rud", "type": "rudder", "side": "right"}]
    assert _error(data).field == "surfaces.0.side"


# ------------------------------------------------------------ derivatives for the loop
@pytest.mark.parametrize(
    "name",
    [
        "data:geometry:wing:arm",
        "data:geometry:wing:tip:quarter_chord:x:local",
        "data:geometry:wing:elevon:chord_ratio",
        "data:geometry:wing:elevon:span_ratio:outer",
        "data:geometry:wing:span",
        "data:geometry:wing:lambda",
    ],
)
def test_the_flying_wing_columns_are_complex_step_safe(name):
    """The loop differentiates the columns by complex step: it must match finite differences."""
    config = configuration_from_data(
        yaml.safe_load((ROOT / "models" / "flying_wing_x8_design.yaml").read_text(encoding="utf-8")),
        "flying_wing_x8_design.yaml",
    )
    v = dict(config.inputs)

    def B(x):
        return config.effectiveness({**v, name: x}, speed=18.0, density=1.225)

    x0, h = v[name], 1e-6 * max(1.0, abs(v[name]))
    cs = np.imag(B(x0 + 1e-30j)) / 1e-30
    fd = (np.real(B(x0 + h)) - np.real(B(x0 - h))) / (2 * h)
    assert np.any(cs != 0), name
    np.testing.assert_allclose(cs, fd, rtol=1e-6, atol=1e-6 * np.max(np.abs(fd)))


def test_vtail_model_pitches_together_and_yaws_apart():
    import ftsizing as fts

    vehicle = fts.load_vehicle("vtail_design")
    right, left = vehicle.effector("rv_r").derivatives, vehicle.effector("rv_l").derivatives
    together, apart = right + left, right - left
    scale = np.max(np.abs(right))
    # together: Z and M, no side force, roll or yaw; apart: Y, L and N, no lift or pitch
    assert np.allclose(together[[1, 3, 5]], 0, atol=1e-12 * scale) and together[4] < 0
    assert np.allclose(apart[[2, 4]], 0, atol=1e-12 * scale) and apart[5] != 0
    assert right[1] / right[2] == pytest.approx(math.tan(math.radians(40.0)), rel=1e-12)
    assert vehicle.authority_axes == ("X", "L", "M", "N")
