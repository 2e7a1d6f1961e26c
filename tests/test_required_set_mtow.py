"""In the MDAO loop the required set follows the design's MTOW; a set in N and N·m stays fixed."""

import numpy as np
import openmdao.api as om
import pytest

from conftest import scenario_with
from ftsizing.controllability.indices.required_set import required_set_index
from ftsizing.controllability.indices.required_set_partials import (
    required_set_extent_rate,
    required_set_mass_partial,
)
from ftsizing.io.variables import AS_SIZED, MTOW
from ftsizing.mdao import run_mdao, setup_from_study
from ftsizing.mdao._base import condition_required_set, point_vehicle
from ftsizing.mdao.boxes.constraints import FaultToleranceMarginsComp
from ftsizing.mdao.boxes.sizing_allocation import SizingAllocationComp
from ftsizing.mdao.boxes.xacai import XACAIComp
from ftsizing.mdao.points import point_name
from ftsizing.model.required_sets import required_set_from_mapping

#: The hybrid in hover (20 % thrust headroom) and cruise (1.4 m/s² along X): both sets
#: have a force axis that scales with the mass, and the cruise set makes the loop resize.
REQUIRED = {
    "by_condition": {
        "hover": {"template": "multirotor_hover"},
        "cruise": {"template": "fixed_wing_cruise", "accelerations": {"X": 1.4}},
    }
}
FAILURES = ["tau1:loss", "rho1:lock@limits"]


def _study(folder, required=REQUIRED):
    from ftsizing.io.resources import find_resource, read_yaml

    loop = read_yaml(find_resource("hybrid_hover_cruise", "scenarios"))["mdao"]
    sections = {"required_set": required, "failures": FAILURES, "mdao": loop}
    return scenario_with(folder, "hybrid_required_hover_cruise", **sections)


@pytest.fixture(scope="module")
def su(tmp_path_factory):
    return setup_from_study(_study(tmp_path_factory.mktemp("rsmtow")))


def _in_efforts(su):
    """REQUIRED with every extent converted at the initial design, given in N and N·m."""
    out = {}
    for c, cond in enumerate(su.conditions):
        R = condition_required_set(su, c)
        out[cond.name] = {
            "efforts": {
                a: {"minus": float(lo), "plus": float(hi)} for a, lo, hi in zip(R.axes, R.minus, R.plus)
            }
        }
    return {"by_condition": out}


def _problem(box, vehicle):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", box, promotes=["*"])
    prob.setup()
    for name, value in (
        ("Bl", vehicle.Bl_full),
        ("Bnl", vehicle.Bnl_full),
        ("lower", vehicle.lower),
        ("upper", vehicle.upper),
        ("u0", vehicle.u0_full),
    ):
        prob.set_val(name, value)
    return prob


def _lambdas(vehicle, cases, required):
    out = []
    for case in cases:
        fs = case.failed_system(vehicle)
        out.append(required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, required).value)
    return np.array(out)


# ---------------------------------------------------------------- the set and its rule
def test_accelerations_and_headroom_scale_with_the_mass_and_moments_do_not():
    data = {"thrust_headroom": 0.2, "accelerations": {"L": 2.0, "M": 2.0, "N": 0.5}}
    inertia = np.diag([0.1, 0.2, 0.3])
    R = required_set_from_mapping(data, ("Z", "L", "M", "N"), mass=2.0, inertia=inertia, g=9.81)
    R3 = R.at(3.0)
    np.testing.assert_allclose(R3.minus, [0.2 * 3.0 * 9.81, 0.2, 0.4, 0.15], rtol=1e-15)
    np.testing.assert_array_equal(R3.minus[1:], R.minus[1:])  # I ṗ: the inertia it was built with
    d_minus, d_plus = R.mass_rates()
    np.testing.assert_allclose(d_minus, (R3.minus - R.minus) / 1.0, rtol=1e-12, atol=0)
    np.testing.assert_allclose(d_plus, (R3.plus - R.plus) / 1.0, rtol=1e-12, atol=0)
    assert R.follows_mass and R3.follows_mass
    # the rebuilt set at the same mass is the same set, bit for bit
    np.testing.assert_array_equal(R.at(2.0).minus, R.minus)
    # another inertia moves the moments only
    R_I = R.at(2.0, inertia=2 * inertia)
    np.testing.assert_allclose(R_I.minus, [R.minus[0], *(2 * R.minus[1:])], rtol=1e-15)


def test_a_set_in_efforts_does_not_follow_the_mass():
    R = required_set_from_mapping({"efforts": {"Z": 3.0, "L": 0.2, "M": 0.2, "N": 0.1}}, "ZLMN", mass=2.0)
    assert not R.follows_mass
    assert R.at(5.0) is R
    assert not np.any(R.mass_rates()[0]) and not np.any(R.mass_rates()[1])
    # a scaled set is fixed, whatever it came from
    moving = required_set_from_mapping(
        {"thrust_headroom": 0.2, "efforts": {"L": 1, "M": 1, "N": 1}}, "ZLMN", mass=2.0
    )
    assert moving.follows_mass and not moving.scaled(2.0).follows_mass


def test_the_extent_rate_is_the_derivative_of_lambda_in_each_extent():
    """∂λ/∂e_k from the active facet against central differences, each extent of a random box."""
    from ftsizing.model.required_sets import RequiredSet

    rng = np.random.default_rng(3)
    Bl = rng.normal(size=(3, 6))
    lower, upper = -np.ones(6), np.ones(6)
    u0 = 0.1 * rng.normal(size=3)
    minus, plus = rng.uniform(0.2, 1.0, 3), rng.uniform(0.2, 1.0, 3)
    R = RequiredSet(("L", "M", "N"), "box", minus, plus)
    r = required_set_index(Bl, None, lower, upper, u0, R)
    h = 1e-6
    for side in ("minus", "plus"):
        for k in range(3):
            e = np.zeros(3)
            e[k] = 1.0
            d = {"minus": np.zeros(3), "plus": np.zeros(3)}
            d[side] = e
            predicted = required_set_extent_rate(r, d["minus"], d["plus"])

            def lam(t, side=side, e=e):
                ext = {"minus": minus, "plus": plus}
                ext = {**ext, side: ext[side] + t * e}
                return required_set_index(
                    Bl, None, lower, upper, u0, RequiredSet(R.axes, "box", ext["minus"], ext["plus"])
                ).value

            fd = (lam(h) - lam(-h)) / (2 * h)
            assert predicted == pytest.approx(fd, rel=1e-6, abs=1e-9), (side, k)


# ---------------------------------------------------------------- the boxes
@pytest.mark.parametrize("c", [0, 1])
def test_xacai_box_lambda_is_the_librarys_at_its_mtow(su, c):
    """λ at MTOW m equals λ of the set built at m (rel 1e-9), not the initial design's set."""
    box = XACAIComp.from_setup(su, c)
    assert box.fastoad_names(su.keys[c])["mtow"] == MTOW
    veh = point_vehicle(su.vehicle, su.conditions[c])
    prob = _problem(box, veh)
    initial = box.options["required_set"]
    m0 = su.design[MTOW]
    prob.set_val("mtow", m0)
    prob.run_model()
    np.testing.assert_allclose(prob.get_val("as_sized"), _lambdas(veh, su.cases, initial), rtol=1e-9)
    m = 1.05 * m0
    prob.set_val("mtow", m)
    prob.run_model()
    expected = _lambdas(veh, su.cases, initial.at(m))
    np.testing.assert_allclose(prob.get_val("as_sized"), expected, rtol=1e-9, atol=1e-15)
    if c == 1:  # cruise: λ > 0, and the heavier vehicle is asked for more X
        assert np.all(np.abs(expected - _lambdas(veh, su.cases, initial)) > 1e-3 * np.abs(expected))


def _assert_mtow_totals(prob, outputs):
    """The outputs' analytic totals in MTOW against central differences (rel step 1e-5), and nonzero."""
    data = prob.check_totals(
        of=outputs, wrt=["mtow"], method="fd", form="central", step=1e-5, step_calc="rel", out_stream=None
    )
    for (of, _), d in data.items():
        assert np.abs(d["J_fwd"]).max() > 0.1, of  # λ moves with MTOW
        np.testing.assert_allclose(d["J_fwd"], d["J_fd"], rtol=1e-5, atol=1e-8, err_msg=of)


def test_xacai_box_partial_in_mtow_is_central_differences(su):
    box = XACAIComp.from_setup(su, 1)
    prob = _problem(box, point_vehicle(su.vehicle, su.conditions[1]))
    prob.run_model()
    _assert_mtow_totals(prob, ["as_sized", "max_resized"])


def test_constraint_box_follows_mtow_with_its_partials(su):
    box = FaultToleranceMarginsComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _problem(box, veh)
    m = 0.9 * su.design[MTOW]
    prob.set_val("mtow", m)
    prob.run_model()
    lam = _lambdas(veh, su.cases, box.options["required_set"].at(m))
    np.testing.assert_allclose(prob.get_val("index"), lam, rtol=1e-9)
    np.testing.assert_allclose(prob.get_val("margin"), lam - su.alpha, rtol=1e-9)
    _assert_mtow_totals(prob, ["index", "margin", "relative"])


def test_the_sizing_allocation_sizes_to_the_set_at_its_mtow(su):
    """K of each case at MTOW m is size_cases' with the set built at m, not at the initial mass."""
    from ftsizing.controllability.indices.required_set import requiring
    from ftsizing.mdao.boxes.sizing_allocation import size_cases

    box = SizingAllocationComp.from_setup(su, 1)
    veh = point_vehicle(su.vehicle, su.conditions[1])
    prob = _problem(box, veh)
    m = 1.1 * su.design[MTOW]
    prob.set_val("mtow", m)
    prob.run_model()
    K = {}
    for mass in (m, su.design[MTOW]):
        with requiring(box.options["required_set"].at(mass)):
            results = size_cases(
                veh, su.cases, 1.0, [True] * su.p, alpha=su.alpha, sizing_options=su.sizing_options
            )
        K[mass] = np.array([r.K if r.ok else np.ones(veh.m) for r in results])
    np.testing.assert_allclose(prob.get_val("K"), K[m], rtol=1e-9)
    assert np.abs(K[m] - K[su.design[MTOW]]).max() > 1e-3  # the heavier design is resized more


def test_the_mass_partial_is_lambdas_over_mass_on_an_all_force_set():
    """A set every extent of which scales with m: λ ∝ 1/m, so ∂λ/∂m = −λ/m exactly."""
    rng = np.random.default_rng(0)
    Bl = rng.normal(size=(3, 5))
    R = required_set_from_mapping(
        {"accelerations": {"X": 0.5, "Y": 0.7, "Z": {"minus": 1.2, "plus": 0.4}}}, "XYZ", mass=3.0
    )
    args = (Bl, None, -np.ones(5), np.ones(5), 0.05 * rng.normal(size=3))
    lam = required_set_index(*args, R).value
    assert lam > 0
    assert required_set_mass_partial(*args, R) == pytest.approx(-lam / 3.0, rel=1e-12)


def test_a_set_in_newtons_reads_no_mtow(su, tmp_path):
    """Given in N and N·m, the set declares no MTOW input in any box, and keeps its numbers."""
    fixed_su = setup_from_study(_study(tmp_path, _in_efforts(su)))
    for cls in (XACAIComp, FaultToleranceMarginsComp, SizingAllocationComp):
        box = cls.from_setup(fixed_su, 1)
        assert "mtow" not in box.fastoad_names(fixed_su.keys[1]), cls.__name__
        prob = _problem(box, point_vehicle(fixed_su.vehicle, fixed_su.conditions[1]))
        assert "mtow" not in prob.model.c._var_rel_names["input"], cls.__name__
    fixed, moving = condition_required_set(fixed_su, 1), condition_required_set(su, 1)
    np.testing.assert_allclose(fixed.minus, moving.minus, rtol=1e-15)
    assert not fixed.follows_mass and fixed.at(2 * su.design[MTOW]) is fixed
    # planted: the same box on the moving set does read the MTOW
    assert "mtow" in XACAIComp.from_setup(su, 1).fastoad_names(su.keys[1])


# ---------------------------------------------------------------- the loop
@pytest.fixture(scope="module")
def result(su):
    return run_mdao(su)


def test_the_loop_measures_lambda_with_the_set_at_the_converged_mtow(result, su):
    """The converged loop's λ is the library's with the set at the converged MTOW.

    To 1e-6: the last Gauss-Seidel pass read the MTOW of the pass before it, which differs
    from the converged one within the solver's atol (1e-6 on about 2 kg; λ goes about as
    1/m), while a single box at a given MTOW holds 1e-9 (above). The initial design's set
    is 1e-3 away or more in cruise.
    """
    assert result.converged
    m0, m = su.design[MTOW], result.MTOW
    assert abs(m - m0) > 1e-3 * m0  # the design moved
    for c, cond in enumerate(su.conditions):
        veh = result.point_vehicles[cond.name]
        initial = condition_required_set(su, c)
        now = _lambdas(veh, su.cases, initial.at(m))
        loop = np.asarray(result.values[point_name(AS_SIZED, su.keys[c])], dtype=float)
        np.testing.assert_allclose(loop, now, rtol=1e-6, atol=1e-12, err_msg=cond.name)
        if cond.name == "cruise":
            before = _lambdas(veh, su.cases, initial)
            assert np.all(np.abs(now - before) > 1e-3 * np.abs(now))
