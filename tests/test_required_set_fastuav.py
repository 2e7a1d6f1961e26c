"""The FAST-UAV blocks under the required-set index, their sets given as options.

The multirotor's set in hover; the hybrid's per condition (hover and cruise, one set or
``by_condition``); the fixed wing's in cruise. Each λ is checked against the library's
:func:`required_set_index` on the same efforts and a set written out by hand here.
"""

import numpy as np
import openmdao.api as om
import pytest
from scipy.constants import g as G

from ftsizing.controllability.indices.required_set import required_set_index
from ftsizing.io.errors import InputError
from ftsizing.mdao import vehicle_from_arrays
from ftsizing.model.required_sets import RequiredSet
from ftsizing.plugin.fastuav import conditions, names
from ftsizing.plugin.fastuav import files as fastuav_files
from ftsizing.plugin.fastuav.conditions import CruiseSurfaceLocks, HoverRotorLosses
from ftsizing.plugin.fastuav.fixedwing import FT as FIXEDWING
from ftsizing.plugin.fastuav.fixedwing import (
    FixedwingFaultTolerance,
    FixedwingSurfaceLocks,
    with_fixedwing_system,
)
from ftsizing.plugin.fastuav.hybrid import FT as HYBRID
from ftsizing.plugin.fastuav.hybrid import HybridFaultTolerance, with_hybrid_systems
from ftsizing.plugin.fastuav.multirotor import FT, MultirotorHoverRotorLoss, multirotor_hover_effectiveness
from ftsizing.plugin.fastuav.names import CRUISE_AIR_DENSITY, SURFACE_DEFAULTS
from ftsizing.plugin.fastuav.quadplane import HOVER_INPUTS, cruise_efforts, hover_efforts
from test_fastuav_hybrid import DESIGN  # FAST-UAV's hybrid MDO design, as the blocks' inputs

#: 20 % thrust headroom, and 1 N·m in roll and pitch, 0.3 N·m in yaw (efforts: no inertia needed).
HEADROOM = {"thrust_headroom": 0.2, "efforts": {"L": 1.0, "M": 1.0, "N": 0.3}}
M600 = {"arm": 0.56, "arms": 6, "thrust": 50.0, "torque": 1.2, "mtow": 15.42}


def _block(**options):
    prob = om.Problem(reports=False)
    box = MultirotorHoverRotorLoss(spin_pattern="PPNNPN", index="required_set", alpha=1.0, **options)
    prob.model.add_subsystem("b", box, promotes=["*"])
    prob.setup()
    for name, value in (
        (names.ARMS_LENGTH, M600["arm"]),
        (names.ARMS_NUMBER, M600["arms"]),
        (names.PROP_NUMBER, 6),
        (names.LIFT_THRUST, M600["thrust"]),
        (names.LIFT_TORQUE, M600["torque"]),
        (names.MTOW, M600["mtow"]),
    ):
        prob.set_val(name, value)
    return prob


def _by_hand(thrust=M600["thrust"], mtow=M600["mtow"]):
    """The M600 in hover and the set of HEADROOM, built here from eqs 34-36 and the definitions."""
    spins = np.array([1, 1, -1, -1, 1, -1], dtype=float)
    Bl, _, upper, u0 = multirotor_hover_effectiveness(
        arm_length=M600["arm"],
        n_arms=M600["arms"],
        thrust=thrust,
        torque_ratio=M600["torque"] / M600["thrust"],
        spins=spins,
        mass=mtow,
    )
    w = mtow * G
    R = RequiredSet(
        axes=("Z", "L", "M", "N"),
        shape="box",
        minus=np.array([0.2 * w, 1.0, 1.0, 0.3]),  # −Z: up-thrust, the headroom
        plus=np.array([0.2 * w, 1.0, 1.0, 0.3]),
    )
    return Bl, upper, u0, R


def _lambdas(Bl, upper, u0, R):
    keep = ~np.eye(Bl.shape[1], dtype=bool)
    return np.array(
        [
            required_set_index(Bl[:, k], np.zeros_like(Bl[:, k]), np.zeros(5), upper[k], u0, R).value
            for k in keep
        ]
    )


def test_block_index_is_lambda_of_each_rotor_loss():
    prob = _block(required_set=HEADROOM)
    prob.run_model()
    Bl, upper, u0, R = _by_hand()
    lam = _lambdas(Bl, upper, u0, R)
    np.testing.assert_allclose(prob.get_val(f"{FT}:rotor_loss:index"), lam, rtol=1e-9)
    assert prob.get_val(f"{FT}:reference_index")[0] == 1.0
    np.testing.assert_allclose(prob.get_val(f"{FT}:rotor_loss:margin"), lam - 1.0, rtol=1e-9, atol=1e-12)
    np.testing.assert_array_equal(prob.get_val(f"{FT}:rotor_loss:sizable"), [1, 1, 1, 1, 0, 0])


def test_required_thrust_meets_the_set_on_every_sizable_loss():
    """At the thrust scale k* the worst sizable loss has λ = 1, and just below it λ < 1."""
    prob = _block(required_set=HEADROOM)
    prob.run_model()
    k = prob.get_val(f"{FT}:thrust_scale:required")[0]
    assert k > 1.0
    sizable = prob.get_val(f"{FT}:rotor_loss:sizable") > 0.5
    Bl, upper, u0, R = _by_hand()
    at_k = _lambdas(Bl, k * upper, u0, R)[sizable]
    below = _lambdas(Bl, (k - 1e-4) * upper, u0, R)[sizable]
    assert at_k.min() == pytest.approx(1.0, abs=1e-8) and below.min() < 1.0
    assert prob.get_val(f"{FT}:propeller:thrust:required")[0] == pytest.approx(k * M600["thrust"], rel=1e-12)


def test_the_set_follows_the_design_mass():
    """The headroom is a fraction of the weight: a heavier design asks for more thrust."""
    prob = _block(required_set=HEADROOM)
    prob.set_val(names.MTOW, 1.1 * M600["mtow"])
    prob.run_model()
    Bl, upper, u0, R = _by_hand(mtow=1.1 * M600["mtow"])
    np.testing.assert_allclose(prob.get_val(f"{FT}:rotor_loss:index"), _lambdas(Bl, upper, u0, R), rtol=1e-9)


def test_a_template_with_accelerations_takes_the_inertia_option():
    prob = _block(required_set={"template": "multirotor_hover"}, inertia=[0.4028, 0.4028, 0.6883])
    prob.run_model()
    Bl, upper, u0, _ = _by_hand()
    w = M600["mtow"] * G
    ext = np.array([0.2 * w, 0.4028 * 2.0, 0.4028 * 2.0, 0.6883 * 0.5])  # 2, 2, 0.5 rad/s²
    R = RequiredSet(axes=("Z", "L", "M", "N"), shape="box", minus=ext, plus=ext)
    np.testing.assert_allclose(prob.get_val(f"{FT}:rotor_loss:index"), _lambdas(Bl, upper, u0, R), rtol=1e-9)


@pytest.mark.parametrize(
    "options, field, words",
    [
        ({}, "required_set", "needs the option required_set"),
        ({"required_set": {"template": "multirotor_hover"}}, "required_set", "needs the vehicle's inertia"),
        ({"required_set": {"efforts": {"Z": -1.0}}}, "required_set.efforts", ""),
        (
            {"required_set": {"template": "multirotor_hover"}, "inertia": [1.0, 2.0]},
            "inertia",
            "Ixx, Iyy, Izz",
        ),
    ],
)
def test_bad_required_set_options_are_named(options, field, words):
    with pytest.raises(InputError) as exc:
        _block(**options).run_model()
    # OpenMDAO re-raises what compute raises with the system's name first: the field is in the text
    assert field in str(exc.value) and words in str(exc.value)


# ---------------------------------------------------------------- in a FAST-OAD problem
BLOCK = {
    "fault_tolerance": {
        "id": "ftsizing.fastuav.multirotor_fault_tolerance",
        "spin_pattern": "PPNNPN",
        "index": "required_set",
        "alpha": 1.0,
        "required_set": HEADROOM,
    }
}


@pytest.mark.skipif(not fastuav_files.available(), reason="FAST-UAV is not installed")
def test_m600_block_in_a_fastoad_problem(tmp_path):
    """FAST-UAV's M600 MDO design evaluated with the block: λ per loss from the problem's own values."""
    import fastoad.api as oad
    from fastoad.io import DataFile

    conf = fastuav_files.write_configuration(tmp_path / "conf.yaml", "multirotor_mdo.yaml", add_model=BLOCK)
    source = fastuav_files.source_file("problem_outputs_DJI_M600_mdo.xml")
    oad.generate_inputs(str(conf), str(source), overwrite=True)
    oad.evaluate_problem(str(conf), overwrite=True)
    out = DataFile(str(tmp_path / "problem_outputs.xml"))

    def val(name, units):
        return float(out[name].value[0]) if out[name].units == units else float("nan")

    thrust, torque = val(names.LIFT_THRUST, "N"), val(names.LIFT_TORQUE, "N*m")
    mtow = val(names.MTOW, "kg")
    spins = np.array([1, 1, -1, -1, 1, -1], dtype=float)
    Bl, _, upper, u0 = multirotor_hover_effectiveness(
        arm_length=val(names.ARMS_LENGTH, "m"),
        n_arms=round(float(out[names.ARMS_NUMBER].value[0])),
        thrust=thrust,
        torque_ratio=torque / thrust,
        spins=spins,
        mass=mtow,
    )
    ext = np.array([0.2 * mtow * G, 1.0, 1.0, 0.3])
    R = RequiredSet(axes=("Z", "L", "M", "N"), shape="box", minus=ext, plus=ext)
    assert out[f"{FT}:case_count"].value[0] == 6
    np.testing.assert_allclose(out[f"{FT}:rotor_loss:index"].value, _lambdas(Bl, upper, u0, R), rtol=1e-9)
    np.testing.assert_array_equal(out[f"{FT}:rotor_loss:sizable"].value, [1, 1, 1, 1, 0, 0])
    assert out[f"{FT}:reference_index"].value[0] == 1.0


# ---------------------------------------------------------------- hybrid and fixed wing
#: Principal inertias of FAST-UAV's 15 kg hybrid (models/fastuav_hybrid.yaml's estimate), kg·m².
INERTIA = (4.262, 1.392, 5.200)
#: Hover and cruise ask different things: the multirotor template in hover, the quadplane's
#: cruise accelerations and 0.1 g along X in cruise.
BY_CONDITION = {
    "by_condition": {
        "hover": {"template": "multirotor_hover"},
        "cruise": {"template": "quadplane_cruise", "accelerations": {"X": 0.981}},
    }
}
COAXIAL = "NPPNNPPN"


def _hover_set(mtow, headroom=0.2, yaw=0.5):
    """multirotor_hover by hand: headroom of the weight on Z, 2, 2, 0.5 rad/s² times Ixx, Iyy, Izz."""
    ext = np.array([headroom * mtow * G, 2.0 * INERTIA[0], 2.0 * INERTIA[1], yaw * INERTIA[2]])
    return RequiredSet(axes=("Z", "L", "M", "N"), shape="box", minus=ext, plus=ext)


def _cruise_set(mtow):
    """quadplane_cruise with X by hand: 0.981 m/s² times the mass; 2.5, 1, 0.5 rad/s² times I."""
    ext = np.array([0.981 * mtow, 2.5 * INERTIA[0], 1.0 * INERTIA[1], 0.5 * INERTIA[2]])
    return RequiredSet(axes=("X", "L", "M", "N"), shape="box", minus=ext, plus=ext)


def _hover_box(pattern=COAXIAL, **options):
    options = {"required_set": BY_CONDITION, "inertia": list(INERTIA), **options}
    prob = om.Problem(reports=False)
    box = HoverRotorLosses(spin_pattern=pattern, index="required_set", alpha=1.0, **options)
    prob.model.add_subsystem("b", box, promotes=["*"])
    prob.setup()
    prob.set_val(names.PROP_NUMBER, float(len(pattern)))
    for name in HOVER_INPUTS:
        prob.set_val(name, DESIGN[name])
    return prob, box


def _hover_lambdas(box, x, R, scale=1.0):
    """λ of every lift-rotor loss in hover (Z L M N, thrust settings 0..1), by the library."""
    B, u0 = hover_efforts(box._config, x, box._lift)
    B, u0 = scale * B[2:6], u0[2:6]
    keep = ~np.eye(B.shape[1], dtype=bool)
    n = B.shape[1] - 1
    return np.array(
        [required_set_index(B[:, k], np.zeros((4, n)), np.zeros(n), np.ones(n), u0, R).value for k in keep]
    )


def test_hybrid_hover_index_is_lambda_of_each_lift_rotor_loss():
    prob, box = _hover_box()
    prob.run_model()
    lam = _hover_lambdas(box, DESIGN, _hover_set(DESIGN[names.MTOW]))
    np.testing.assert_allclose(prob.get_val(f"{HYBRID}:hover:rotor_loss:index"), lam, rtol=1e-9)
    assert prob.get_val(f"{HYBRID}:hover:reference_index")[0] == 1.0
    np.testing.assert_allclose(
        prob.get_val(f"{HYBRID}:hover:rotor_loss:margin"), lam - 1.0, rtol=1e-9, atol=1e-12
    )
    np.testing.assert_allclose(prob.get_val(f"{HYBRID}:hover:rotor_loss:margin_ratio"), lam - 1.0, atol=1e-12)


def test_hybrid_hover_thrust_scale_meets_the_set_on_the_worst_loss():
    """At the required lift-thrust scale k* the worst sizable loss has λ = 1; just below, λ < 1.

    The lift rotors yaw by their reactive torques alone: 0.5 rad/s² of yaw (2.6 N·m) is out of
    reach within k_cap, 0.1 rad/s² is not."""
    gentle = {"template": "multirotor_hover", "accelerations": {"N": 0.1}}
    prob, box = _hover_box(required_set={"by_condition": {"hover": gentle}})
    prob.run_model()
    k = prob.get_val(f"{HYBRID}:hover:thrust_scale:required")[0]
    sizable = prob.get_val(f"{HYBRID}:hover:rotor_loss:sizable") > 0.5
    assert sizable.all() and k > 0
    R = _hover_set(DESIGN[names.MTOW], yaw=0.1)
    assert _hover_lambdas(box, DESIGN, R, k)[sizable].min() == pytest.approx(1.0, abs=1e-8)
    assert _hover_lambdas(box, DESIGN, R, k * (1 - 1e-4))[sizable].min() < 1.0


def test_a_larger_required_set_lowers_lambda():
    """40 % thrust headroom instead of 20 %: every λ drops; and it follows the design's MTOW."""
    lam = {}
    for headroom in (0.2, 0.4):
        rs = {"by_condition": {"hover": {"template": "multirotor_hover", "thrust_headroom": headroom}}}
        prob, box = _hover_box(required_set=rs)
        prob.run_model()
        lam[headroom] = prob.get_val(f"{HYBRID}:hover:rotor_loss:index")
        np.testing.assert_allclose(
            lam[headroom], _hover_lambdas(box, DESIGN, _hover_set(DESIGN[names.MTOW], headroom)), rtol=1e-9
        )
    assert np.all(lam[0.4] < lam[0.2])


def _cruise_x(values, density):
    return {**SURFACE_DEFAULTS, **values, CRUISE_AIR_DENSITY: density}


def _cruise_lambdas(box, x, R):
    """λ of every surface lock in cruise, by the library, on the block's estimate of the efforts."""
    B, u0 = cruise_efforts(box._config, x, x[CRUISE_AIR_DENSITY])
    t = box._template
    vehicle = vehicle_from_arrays(t, B, B, t.lower, t.upper, u0)
    out = []
    for case in box._cases:
        fs = case.failed_system(vehicle)
        out.append(required_set_index(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, R))
    return out


@pytest.fixture(scope="module")
def fixed_wing():
    """FAST-UAV's optimised hybrid airframe flown as a fixed wing, λ of its cruise set."""
    prob = om.Problem(reports=False)
    rs = {"by_condition": {"cruise": BY_CONDITION["by_condition"]["cruise"]}}
    ft = FixedwingFaultTolerance(
        cruise_index="required_set", alpha=1.0, required_set=rs, inertia=list(INERTIA)
    )
    prob.model.add_subsystem("ft", ft, promotes=["*"])
    prob.setup()
    for name, value in DESIGN.items():
        if "multirotor" not in name and "takeoff" not in name:  # the hybrid's lift rotors
            prob.set_val(name, value)
    prob.run_model()
    return prob, prob.model.ft.cruise


def test_fixed_wing_index_is_lambda_of_each_surface_lock(fixed_wing):
    prob, box = fixed_wing
    x = _cruise_x(DESIGN, prob.get_val(f"{FIXEDWING}:cruise:air_density")[0])
    lam = [r.value for r in _cruise_lambdas(box, x, _cruise_set(DESIGN[names.MTOW]))]
    np.testing.assert_allclose(prob.get_val(f"{FIXEDWING}:cruise:surface_lock:index"), lam, rtol=1e-9)
    assert prob.get_val(f"{FIXEDWING}:cruise:reference_index")[0] == 1.0
    margin = prob.get_val(f"{FIXEDWING}:cruise:surface_lock:margin")
    np.testing.assert_allclose(margin, np.array(lam) - 1.0, rtol=1e-9, atol=1e-12)
    # an aileron locked against the roll side that binds leaves part of the set (0 < λ < 1),
    # locked the other way it leaves all of it (λ > 1); a rudder lock no yaw at all (λ < 0)
    assert 0.0 < min(lam[:4]) < 1.0 < max(lam[:4]) and max(lam[8:]) < 0.0
    assert prob.get_val(f"{FIXEDWING}:tolerated_count")[0] == sum(value >= 1.0 for value in lam)


def test_fixed_wing_mtow_partials_where_lambda_is_exact(fixed_wing, monkeypatch):
    """dλ/dMTOW (the efforts' chain rule and the set's move: X is 0.981 m/s² times the mass)
    against a central difference, on the locks whose bracket on λ is closed (exact); where it
    is open λ is a certified lower bound, not a smooth function of the design."""
    prob, box = fixed_wing
    of = f"{FIXEDWING}:cruise:surface_lock:index"
    x = _cruise_x(DESIGN, prob.get_val(f"{FIXEDWING}:cruise:air_density")[0])
    exact = np.array([r.exact for r in _cruise_lambdas(box, x, _cruise_set(DESIGN[names.MTOW]))])
    assert exact.sum() >= 4
    J = prob.compute_totals(of=[of], wrt=[names.MTOW])[of, names.MTOW].ravel()
    m, h = DESIGN[names.MTOW], 1e-4 * DESIGN[names.MTOW]
    sides = []
    for step in (h, -h):
        prob.set_val(names.MTOW, m + step)
        prob.run_model()
        sides.append(prob.get_val(of).copy())
    prob.set_val(names.MTOW, m)
    prob.run_model()
    fd = (sides[0] - sides[1]) / (2 * h)
    np.testing.assert_allclose(J[exact], fd[exact], rtol=1e-4, atol=1e-7)
    assert np.any(np.abs(fd[exact]) > 1e-3)
    # planted: without the set's own move the chain rule through B and u0 alone misses it
    monkeypatch.setattr(conditions, "set_mass_derivative", lambda *args: 0.0)
    missed = prob.compute_totals(of=[of], wrt=[names.MTOW])[of, names.MTOW].ravel()
    assert not np.allclose(missed[exact], fd[exact], rtol=1e-4, atol=1e-7)


@pytest.mark.parametrize(
    "cls, options, field, words",
    [
        (HoverRotorLosses, {"required_set": None}, "required_set", "needs the option required_set"),
        (CruiseSurfaceLocks, {"required_set": None}, "required_set", "needs the option required_set"),
        (FixedwingSurfaceLocks, {"required_set": None}, "required_set", "needs the option required_set"),
        (
            CruiseSurfaceLocks,
            {"required_set": {"by_condition": {"hover": {"template": "multirotor_hover"}}}},
            "required_set.by_condition",
            "no required set for condition 'cruise'",
        ),
        (
            FixedwingSurfaceLocks,
            {"required_set": {"template": "fixed_wing_cruise", "efforts": {"X": 2.0, "Z": 5.0}}},
            "required_set.efforts.Z",
            "not among the vehicle's authority axes",
        ),
        (
            CruiseSurfaceLocks,
            {"required_set": {"template": "quadplane_cruise", "efforts": {"X": 2.0}}},
            "required_set.accelerations.L",
            "needs the vehicle's inertia",
        ),
        (
            HoverRotorLosses,
            {"required_set": {"template": "multirotor_hover"}, "inertia": list(INERTIA)[:2]},
            "inertia",
            "Ixx, Iyy, Izz",
        ),
        (
            HoverRotorLosses,
            {"required_set": {"efforts": {"Z": 1.0, "L": 1.0, "M": 1.0}}},
            "required_set",
            "no extent for authority axis N",
        ),
    ],
)
def test_bad_required_sets_of_the_hybrid_and_fixed_wing_are_one_named_error_at_set_up(
    cls, options, field, words
):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("b", cls(index="required_set", **options), promotes=["*"])
    with pytest.raises(InputError) as exc:
        prob.setup()
    assert exc.value.field == field and exc.value.source == "options" and words in str(exc.value)


def test_the_hybrid_cruise_follows_a_set_index_unless_told_otherwise():
    def cruise_index(**options):
        prob = om.Problem(reports=False)
        prob.model.add_subsystem("ft", HybridFaultTolerance(**options), promotes=["*"])
        prob.setup()
        return prob.model.ft.cruise.options["index"]

    assert cruise_index() == "xacai"
    given = {"index": "required_set", "required_set": BY_CONDITION, "inertia": list(INERTIA)}
    assert cruise_index(**given) == "required_set"
    assert cruise_index(**given, cruise_index="xacai") == "xacai"


# ---------------------------------------------------------------- in FAST-OAD problems
def _in_fastuav(folder, configuration, source, add):
    """FAST-UAV's ``configuration`` with the block added by ``add``, evaluated from ``source``.

    FAST-UAV's hybrid and fixed wing do not converge from their source inputs (FAST-UAV sizes
    them by ``fastoad optim``): the values a box was computed at are its own inputs, read from
    the problem, not the output file's upstream values.
    """
    import fastoad.api as oad
    from fastoad.io import DataFile
    from ruamel.yaml import YAML

    folder.mkdir()
    conf = folder / "conf.yaml"
    with conf.open("w") as stream:
        YAML(typ="safe").dump(add(fastuav_files.resolved_configuration(configuration)), stream)
    oad.generate_inputs(str(conf), str(fastuav_files.source_file(source)), overwrite=True)
    problem = oad.evaluate_problem(str(conf), overwrite=True)
    return problem, DataFile(str(folder / "problem_outputs.xml"))


def _box(problem, cls):
    """The one ``cls`` box of the problem and the values of its inputs, by their local names."""
    (box,) = [s for s in problem.model.system_iter(recurse=True) if type(s) is cls]
    read = box.list_inputs(out_stream=None, return_format="dict")
    return box, {name.removeprefix(box.pathname + "."): float(v["val"][0]) for name, v in read.items()}


@pytest.mark.skipif(not fastuav_files.available(), reason="FAST-UAV is not installed")
def test_hybrid_block_in_a_fastoad_problem(tmp_path):
    """FAST-UAV's hybrid MDO problem with the block under the set index, by_condition: λ in hover
    and in cruise as the library computes it at the boxes' inputs, each condition with its set."""
    options = {"index": "required_set", "alpha": 1.0, "required_set": BY_CONDITION, "inertia": list(INERTIA)}
    problem, out = _in_fastuav(
        tmp_path / "hybrid",
        "hybrid_mdo.yaml",
        "problem_inputs_hybrid.xml",
        lambda conf: with_hybrid_systems(conf, **options),
    )
    hover, x = _box(problem, HoverRotorLosses)
    lam = _hover_lambdas(hover, x, _hover_set(x[names.MTOW]))
    np.testing.assert_allclose(out[f"{HYBRID}:hover:rotor_loss:index"].value, lam, rtol=1e-9)
    cruise, x = _box(problem, CruiseSurfaceLocks)
    lam = [r.value for r in _cruise_lambdas(cruise, x, _cruise_set(x[names.MTOW]))]
    np.testing.assert_allclose(out[f"{HYBRID}:cruise:surface_lock:index"].value, lam, rtol=1e-9)
    for tag in ("hover", "cruise"):
        assert out[f"{HYBRID}:{tag}:reference_index"].value[0] == 1.0
    assert out[f"{HYBRID}:case_count"].value[0] == 14


@pytest.mark.skipif(not fastuav_files.available(), reason="FAST-UAV is not installed")
def test_fixed_wing_block_in_a_fastoad_problem(tmp_path):
    """FAST-UAV's fixed-wing MDO problem with the block under the set index: λ per lock."""
    cruise = BY_CONDITION["by_condition"]["cruise"]
    options = {"cruise_index": "required_set", "alpha": 1.0, "required_set": cruise, "inertia": list(INERTIA)}
    problem, out = _in_fastuav(
        tmp_path / "fixedwing",
        "fixedwing_mdo.yaml",
        "problem_inputs_FW.xml",
        lambda conf: with_fixedwing_system(conf, **options),
    )
    box, x = _box(problem, FixedwingSurfaceLocks)
    lam = [r.value for r in _cruise_lambdas(box, x, _cruise_set(x[names.MTOW]))]
    np.testing.assert_allclose(out[f"{FIXEDWING}:cruise:surface_lock:index"].value, lam, rtol=1e-9)
    assert out[f"{FIXEDWING}:cruise:reference_index"].value[0] == 1.0
