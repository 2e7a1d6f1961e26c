"""MDAO boxes with local names: aliases to the FAST-OAD names, options instead of a set-up."""

from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest

from ftsizing.controllability.indices import get_index, reference_index
from ftsizing.mdao import ControlEffectiveness, FaultTolerantSizing, load_setup
from ftsizing.mdao._base import LocalNames, for_case
from ftsizing.mdao.boxes.arm_structure import AirframeTradeComp, ArmStructureComp
from ftsizing.mdao.boxes.constraints import FaultToleranceMarginsComp
from ftsizing.mdao.boxes.effectiveness import ControlEffectivenessComp, EffectivenessCalibration
from ftsizing.mdao.boxes.estimated_effectiveness import EstimatedEffectivenessComp, SurfaceAreaRatiosComp
from ftsizing.mdao.boxes.failure_rank import FailureRankComp
from ftsizing.mdao.boxes.initial_sizing import InitialSizingComp
from ftsizing.mdao.boxes.kmax import KmaxComp, SizingOutcomeComp
from ftsizing.mdao.boxes.mass import EffectorMassComp, MaximumTakeoffWeightComp
from ftsizing.mdao.boxes.nominal_trim import NominalTrimComp
from ftsizing.mdao.boxes.required_ratios import RequiredRatiosComp
from ftsizing.mdao.boxes.sizing_allocation import SizingAllocationComp
from ftsizing.mdao.boxes.xacai import XACAIComp
from ftsizing.mdao.variables import BL, BNL, COEFFICIENTS

ROOT = Path(__file__).resolve().parents[1]
BOXES = [
    InitialSizingComp,
    EffectivenessCalibration,
    ControlEffectivenessComp,
    NominalTrimComp,
    XACAIComp,
    SizingAllocationComp,
    KmaxComp,
    SizingOutcomeComp,
    EffectorMassComp,
    MaximumTakeoffWeightComp,
    FailureRankComp,
    FaultToleranceMarginsComp,
    RequiredRatiosComp,
    ArmStructureComp,
    AirframeTradeComp,
]


def unaliased(box: LocalNames) -> list[str]:
    """Local variables of a set-up ``box`` that have no FAST-OAD name (they would leak)."""
    declared = {m["prom_name"] for m in box.get_io_metadata(metadata_keys=[]).values()}
    return sorted(declared - set(box.fastoad_names()))


def local_names_at_top(prob) -> list[str]:
    """Promoted names of a set-up problem that are not FAST-OAD names (``data:...``)."""
    meta = prob.model.get_io_metadata(metadata_keys=[])
    return sorted({m["prom_name"] for m in meta.values() if not m["prom_name"].startswith("data:")})


def _alone(box):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("box", box, promotes=box.promotes())
    prob.setup()
    return prob


@pytest.fixture(scope="module")
def su():
    return load_setup("paper_case_study")


@pytest.mark.parametrize("cls", BOXES)
def test_every_local_name_has_its_fastoad_name(su, cls):
    prob = _alone(cls.from_setup(su))
    assert unaliased(prob.model.box) == []
    assert local_names_at_top(prob) == []


@pytest.mark.parametrize("cls", [EstimatedEffectivenessComp, SurfaceAreaRatiosComp, InitialSizingComp])
def test_every_local_name_of_a_configuration_box_has_its_fastoad_name(cls):
    su = load_setup(ROOT / "scenarios" / "fixed_wing_design.yaml")
    prob = _alone(cls.from_setup(su))
    assert unaliased(prob.model.box) == []
    assert local_names_at_top(prob) == []


def test_the_alias_check_catches_a_planted_unaliased_variable(su):
    class Stray(KmaxComp):
        def setup(self):
            super().setup()
            self.add_output("stray", val=0.0, units=None, desc="a variable with no FAST-OAD name")

    box = Stray.from_setup(su)
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("box", box, promotes=["*"])  # promoted whole: the local names leak
    prob.setup()
    assert unaliased(prob.model.box) == ["stray"]
    assert "k_max" in local_names_at_top(prob) and "stray" in local_names_at_top(prob)


def test_the_multipoint_loop_exposes_only_each_conditions_names():
    su = load_setup("hybrid_hover_cruise")
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("fts", FaultTolerantSizing(setup=su), promotes=["*"])
    prob.setup()
    assert local_names_at_top(prob) == []
    meta = prob.model.get_io_metadata(iotypes="output", metadata_keys=[])
    source = {m["prom_name"]: name for name, m in meta.items()}
    for key in su.keys:  # each condition's box writes that condition's names
        assert source[f"data:control:{key}:effectiveness:linear"] == f"fts.loop.{key}.effectiveness.Bl"
        assert source[f"data:control:{key}:xacai:reference"] == f"fts.loop.{key}.xacai.rho_ref"


def test_a_box_is_built_from_a_vehicle_and_options_alone(su):
    """No scenario: the vehicle, its cases and the requirement as options; ρ_ref and the
    as-sized index are the registry's on the same model."""
    veh, cases = su.vehicle, su.cases[:3]
    box = XACAIComp(vehicle=veh, cases=cases, alpha=0.5, alpha_min=0.25, k_cap=3.0, index="xacai")
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("x", box, promotes=["*"])  # the local names, a box on its own
    prob.setup()
    for name, val in (
        ("Bl", veh.Bl_full),
        ("Bnl", veh.Bnl_full),
        ("lower", veh.lower),
        ("upper", veh.upper),
        ("u0", veh.u0_full),
    ):
        prob.set_val(name, val)
    prob.run_model()
    rho = reference_index(veh, np.ones(veh.m, dtype=bool), "xacai")
    assert prob.get_val("rho_ref")[0] == pytest.approx(rho, rel=1e-12)
    assert prob.get_val("required")[0] == pytest.approx(0.5 * rho, rel=1e-12)
    xacai = get_index("xacai")
    expected = []
    for c in cases:
        fs = c.failed_system(for_case(veh, c))
        expected.append(xacai.value(fs.Bl, fs.Bnl, fs.lower, fs.upper, fs.u0, degenerate="min"))
    np.testing.assert_allclose(prob.get_val("as_sized"), expected, rtol=1e-12)


def test_the_calibration_coefficients_are_an_input(su):
    """The effectiveness is C × the physical basis with C an input (units, desc), produced by
    the calibration component: the box used alone reads the set-up's C, and doubling C
    doubles B."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("e", ControlEffectiveness(setup=su), promotes=["*"])
    prob.setup()
    prob.run_model()
    np.testing.assert_array_equal(prob.get_val(COEFFICIENTS), su.calibration.coefficients)
    meta = prob.model.e.box.get_io_metadata(iotypes="input", metadata_keys=["units", "desc"])
    coefficients = next(m for m in meta.values() if m["prom_name"] == "coefficients")
    assert coefficients["desc"] and "units" in coefficients

    box = ControlEffectivenessComp.from_setup(su)
    alone = _alone(box)
    for f in su.layout.groups:
        alone.set_val(f.initial_spec_name, np.linspace(0.5, 1.5, f.size))
        for axis in ("x", "y") if f.has_position else ():
            alone.set_val(f.position_name(axis), np.linspace(-0.4, 0.4, f.size))
    B = {}
    for scale in (1.0, 2.0):
        alone.set_val(COEFFICIENTS, scale * su.calibration.coefficients)
        alone.run_model()
        B[scale] = alone.get_val(BL) + alone.get_val(BNL)
    assert np.abs(B[1.0]).max() > 0
    np.testing.assert_allclose(B[2.0], 2 * B[1.0], rtol=1e-12)
