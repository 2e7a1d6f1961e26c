"""The FAST-UAV multirotor block under the required-set index, its set given as options."""

import numpy as np
import openmdao.api as om
import pytest
from scipy.constants import g as G

from ftsizing.controllability.indices.required_set import required_set_index
from ftsizing.io.errors import InputError
from ftsizing.model.required_sets import RequiredSet
from ftsizing.plugin.fastuav import files as fastuav_files
from ftsizing.plugin.fastuav import names
from ftsizing.plugin.fastuav.multirotor import FT, MultirotorHoverRotorLoss, multirotor_hover_effectiveness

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


@pytest.mark.parametrize("block", ["hover", "cruise", "fixedwing"])
def test_the_hybrid_and_fixed_wing_blocks_refuse_the_set_index_by_name(block):
    """Their set would be per condition and need the cruise mass: refused at set-up, not deep inside."""
    from ftsizing.plugin.fastuav.conditions import CruiseSurfaceLocks, HoverRotorLosses
    from ftsizing.plugin.fastuav.fixedwing import FixedwingSurfaceLocks

    cls = {"hover": HoverRotorLosses, "cruise": CruiseSurfaceLocks, "fixedwing": FixedwingSurfaceLocks}[block]
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("b", cls(index="required_set"), promotes=["*"])
    with pytest.raises(InputError, match="ball index") as exc:
        prob.setup()
    assert "required_set" in str(exc.value)
    prob = om.Problem(reports=False)  # the same block on a ball index sets up
    prob.model.add_subsystem("b", cls(index="exact"), promotes=["*"])
    prob.setup()
