"""nasa_lpc: the model file against GUAM's tables, the schedule, limits and the loader's checks."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from ftsizing import FailureCase, load_vehicle
from ftsizing.allocation.attainable import afms
from ftsizing.io.errors import InputError
from ftsizing.model.scheduled import ScheduledVehicle, scheduled_vehicle_from_data

DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "guam_lpc_effectiveness.json"
FT, SLUG = 0.3048, 14.593902937
RPM = 2 * np.pi / 60
NAMES = (
    "n1",
    "n2",
    "n3",
    "n4",
    "n5",
    "n6",
    "n7",
    "n8",
    "n9",
    "aileron_left",
    "aileron_right",
    "elevator_left",
    "elevator_right",
    "rudder",
)


@pytest.fixture(scope="module")
def veh():
    return load_vehicle("nasa_lpc")


@pytest.fixture(scope="module")
def guam():
    if not DATA.is_file():
        pytest.skip("shared GUAM data not found")
    return json.loads(DATA.read_text())


def test_effectors_and_speeds(veh):
    assert isinstance(veh, ScheduledVehicle)
    assert veh.names == NAMES
    assert len(veh.speeds) == 28 and veh.speeds[0] == 0.0
    assert veh.speeds[-1] == pytest.approx(219.41528142315542 * FT)
    assert veh.limits == "guam"


def test_derivatives_and_trim_follow_guam(veh, guam):
    mass = guam["mass_properties"]["mass_slug"] * SLUG
    Ixx, Iyy, Izz = (i * SLUG * FT**2 for i in guam["mass_properties"]["inertia_slug_ft2"])
    lon, lat = np.array(guam["B_lon"]["values"]), np.array(guam["B_lat"]["values"])
    cl = guam["B_lon"]["columns"]
    ct = guam["B_lat"]["columns"]
    X0 = np.array(guam["XU0"]["values"])
    lay = guam["XU0"]["layout"]
    for k in (0, 9, 19, 27):
        D = veh.derivatives[k]
        i = veh.index
        # rotors: forces = mass × acceleration, moments = inertia × angular acceleration
        assert D[0, i("n3")] == pytest.approx(mass * lon[k, 0, cl.index("om3")] * FT, rel=1e-8)
        assert D[2, i("n3")] == pytest.approx(mass * lon[k, 1, cl.index("om3")] * FT, rel=1e-8)
        assert D[4, i("n9")] == pytest.approx(Iyy * lon[k, 2, cl.index("om9_pusher")], rel=1e-8)
        assert D[3, i("n6")] == pytest.approx(Ixx * lat[k, 1, ct.index("om6")], rel=1e-8, abs=1e-9)
        assert D[5, i("n6")] == pytest.approx(Izz * lat[k, 2, ct.index("om6")], rel=1e-8, abs=1e-9)
        # per-surface halves add up to GUAM's ganged surfaces
        ail = D[:, i("aileron_left")] + D[:, i("aileron_right")]
        flap = lon[k, :, cl.index("del_flap")] * [mass * FT, mass * FT, Iyy]
        assert np.allclose(ail[[0, 2, 4]], flap, rtol=1e-8, atol=1e-9)
        da = lat[k, :, ct.index("del_aileron")] * [mass * FT, Ixx, Izz]
        diff = D[:, i("aileron_right")] - D[:, i("aileron_left")]
        assert np.allclose(diff[[1, 3, 5]], da, rtol=1e-8, atol=1e-9)
        elev = D[:, i("elevator_left")] + D[:, i("elevator_right")]
        de = lon[k, :, cl.index("del_elevator")] * [mass * FT, mass * FT, Iyy]
        assert np.allclose(elev[[0, 2, 4]], de, rtol=1e-8, atol=1e-9)
        assert np.all(D[[1, 3, 5], i("n9")] == 0) and np.all(D[[0, 2, 4], i("rudder")] == 0)
        # trims: rotors from rad/s, flaperons carry the flap
        assert veh.trim[k, i("n5")] == pytest.approx(X0[k, lay.index("om5")], rel=1e-8)
        flap0, a0 = X0[k, lay.index("del_flap")], X0[k, lay.index("del_aileron")]
        assert veh.trim[k, i("aileron_left")] == pytest.approx(flap0 - a0, abs=1e-9)
        assert veh.trim[k, i("aileron_right")] == pytest.approx(flap0 + a0, abs=1e-9)


def test_left_aileron_trailing_edge_down_rolls_right(veh):
    B = veh.effectiveness(40.0)
    assert B[3, veh.index("aileron_left")] > 0 > B[3, veh.index("aileron_right")]


def test_lift_rotor_columns_vanish_from_48_87(veh):
    lift = [veh.index(f"n{i}") for i in range(1, 9)]
    cut = veh.speeds >= 48.87
    assert cut.sum() == 8 and veh.speeds[cut][0] == pytest.approx(160.34193642461358 * FT)
    for s in veh.speeds[cut]:
        assert not veh.effectiveness(s)[:, lift].any()
        lo, hi = veh.increment_limits(s)
        assert np.all(lo[lift] == 0) and np.all(hi[lift] == 0)  # parked
    for s in veh.speeds[~cut]:
        assert np.all(np.abs(veh.effectiveness(s)[:, lift]).max(axis=0) > 0)


def test_lateral_set_is_flat_at_cruise(veh):
    for s in (veh.speeds[20], 60.0, veh.speeds[-1]):
        lo, hi = veh.increment_limits(s)
        assert afms(veh.effectiveness(s), lo, hi, "lateral").dim == 2
        assert afms(veh.effectiveness(s), lo, hi, "longitudinal").dim == 3
    lo, hi = veh.increment_limits(20.0)
    assert afms(veh.effectiveness(20.0), lo, hi, "lateral").dim == 3


def test_interpolation_between_table_speeds(veh):
    a, b = veh.speeds[5], veh.speeds[6]
    mid = 0.5 * (a + b)
    assert np.allclose(veh.effectiveness(mid), 0.5 * (veh.derivatives[5] + veh.derivatives[6]))
    assert np.allclose(veh.trim_at(mid), 0.5 * (veh.trim[5] + veh.trim[6]))
    assert np.allclose(veh.effectiveness(a), veh.derivatives[5])
    with pytest.raises(InputError, match="outside the table"):
        veh.at(80.0)


def test_at_gives_increments_about_trim(veh):
    s = 30.0
    v = veh.at(s)
    u0 = veh.trim_at(s)
    assert np.allclose(v.lower, veh.lower - u0) and np.allclose(v.upper, veh.upper - u0)
    assert np.allclose(v.Bl_full, veh.effectiveness(s))
    assert np.all(v.lower <= 0) and np.all(v.upper >= 0)
    assert v.effector("n1").unit == "rpm" and v.effector("rudder").unit == "deg"
    assert v.extras["speed_m_s"] == s


def test_limit_sets_switch(veh):
    assert veh.upper[veh.index("n1")] == pytest.approx(1600 * RPM)
    paper = veh.with_limits("paper")
    assert paper.lower[veh.index("n1")] == pytest.approx(550 * RPM)
    assert paper.upper[veh.index("n9")] == pytest.approx(1750 * RPM)
    assert paper.upper[veh.index("rudder")] == pytest.approx(np.radians(30))
    lift = slice(0, 8)
    # the paper's 550 rpm puts the trim outside its limits exactly where GUAM trims a running
    # lift rotor below 550 rpm; GUAM's own limits contain the trim everywhere
    below = [
        s
        for k, s in enumerate(veh.speeds)
        if np.any((veh.trim[k, lift] > 0) & (veh.trim[k, lift] < 550 * RPM))
    ]
    outside = [s for s in veh.speeds if not paper.trim_inside(s).all()]
    assert outside == below and len(below) == 4 and 41 < below[0] < below[-1] < 48.87
    assert all(veh.trim_inside(s).all() for s in veh.speeds)
    with pytest.raises(InputError, match="unknown limit set"):
        veh.with_limits("tight")


def test_failure_cases_bind(veh):
    H = FailureCase.parse("n1:loss, n4:loss, n8:loss, aileron_right:loss").H(veh)
    assert np.flatnonzero(H == 0).tolist() == [0, 3, 7, 10]


def _data():
    path = Path(__file__).resolve().parents[1] / "models" / "nasa_lpc.yaml"
    return yaml.safe_load(path.read_text())


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d["effectors"][0]["derivatives_per_rad_s"].__setitem__("X", [1.0, 2.0]), "effectors"),
        (lambda d: d.__setitem__("limits", "tight"), "limits"),
        (lambda d: d["schedule"].__setitem__("speeds_m_s", [0.0, 5.0, 3.0]), "schedule"),
        (lambda d: d["effectors"][9].__setitem__("trim_rpm", d["effectors"][9]["trim_deg"]), "effectors"),
        (lambda d: d["limit_sets"]["guam"].__setitem__("lift_rpm", [1600, 0]), "limit_sets"),
    ],
)
def test_bad_model_files(edit, field):
    data = _data()
    edit(data)
    with pytest.raises(InputError) as err:
        scheduled_vehicle_from_data(data, source="nasa_lpc.yaml")
    assert "nasa_lpc.yaml" in str(err.value)
    assert err.value.field is None or err.value.field.startswith(field) or field in str(err.value)
