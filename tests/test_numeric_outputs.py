"""Every output FAST-OAD sees is numeric (XML round trip), and no box fails under perturbation."""

import numpy as np
import openmdao.api as om
import pytest

from conftest import few_case_setup
from ftsizing.io.errors import InputError
from ftsizing.mdao import FaultTolerantSizing
from ftsizing.mdao.boxes.constraints import FaultToleranceConstraints
from ftsizing.mdao.boxes.failure_rank import FailureTrimAndRank
from ftsizing.mdao.boxes.sizing_allocation import SizingAllocation
from ftsizing.mdao.boxes.xacai import XACAIPerFailure
from ftsizing.mdao.variables import BL, BNL, STATUS, U0, status_name

FEW = ["rho1:lock@+25deg", "eta1:lock@limits", "rho1:lock@-25deg, tau2:loss", "zeta:lock@+25deg"]


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    return few_case_setup(tmp_path_factory, FEW)


@pytest.fixture(scope="module")
def loop(small):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("ft", FaultTolerantSizing(setup=small), promotes=["*"])
    prob.setup()
    prob.run_model()
    return prob


def test_fastoad_xml_round_trip_has_no_nan(small, loop, tmp_path):
    from fastoad.io import VariableIO
    from fastoad.openmdao.variables import VariableList

    variables = VariableList.from_problem(loop)
    path = tmp_path / "outputs.xml"
    VariableIO(str(path)).write(variables)
    back = VariableIO(str(path)).read()
    assert sorted(back.names()) == sorted(variables.names())
    nan = [v.name for v in back if np.any(np.isnan(np.asarray(v.value, dtype=float)))]
    assert not nan, nan
    for v in back:
        np.testing.assert_allclose(
            np.asarray(v.value, dtype=float).ravel(),
            np.asarray(variables[v.name].value, dtype=float).ravel(),
            rtol=1e-12,
            err_msg=v.name,
        )
    codes = back[STATUS].value
    assert {status_name(c) for c in codes} <= {"optimal", "unbalanced", "not sized"}
    rudder = small.case_names.index("zeta:lock@+25deg")
    assert status_name(codes[rudder]) == "not sized"  # a stuck rudder is not sized (Table 4)


def _free_inputs(prob):
    """The box's inputs that no output inside it feeds (a group's internal links are not inputs)."""
    outs = {
        m["prom_name"]
        for m in prob.model.list_outputs(out_stream=None, prom_name=True, return_format="dict").values()
    }
    ins = prob.model.list_inputs(out_stream=None, prom_name=True, return_format="dict").values()
    return [m for m in ins if m["prom_name"] not in outs]


def _perturbed(prob, rng, scale=1e-6):
    """Every input moved by a small random relative step, zeros made small non-zeros."""
    for meta in _free_inputs(prob):
        val = np.asarray(meta["val"], dtype=float)
        size = max(np.abs(val).max(initial=0.0), 1.0)
        step = scale * size * rng.standard_normal(val.shape)
        prob.set_val(meta["prom_name"], val * (1 + scale * rng.standard_normal(val.shape)) + step)


@pytest.mark.parametrize(
    "box", [XACAIPerFailure, SizingAllocation, FailureTrimAndRank, FaultToleranceConstraints]
)
def test_no_box_fails_under_a_perturbation_of_its_inputs(small, loop, box):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("box", box(setup=small), promotes=["*"])
    prob.setup()
    for name in _free_inputs(prob):
        prom = name["prom_name"]
        prob.set_val(prom, loop.get_val(prom))
    prob.run_model()  # the set-up point: the pattern is checked here
    rng = np.random.default_rng(0)
    for _ in range(3):
        _perturbed(prob, rng)
        prob.run_model()
        for meta in prob.model.list_outputs(out_stream=None, return_format="dict").values():
            assert np.all(np.isfinite(np.asarray(meta["val"], dtype=float)))


def test_a_wrong_pattern_at_the_set_up_point_is_still_reported(small, loop):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("box", XACAIPerFailure(setup=small), promotes=["*"])
    prob.setup()
    Bnl = loop.get_val(BNL).copy()
    Bl = loop.get_val(BL).copy()
    Bl[5, 0] = Bnl[5, 0]  # ρ1's N effect is even (drag): a linear value there is a different model
    prob.set_val(BL, Bl)
    prob.set_val(BNL, Bnl)
    prob.set_val(U0, loop.get_val(U0))
    with pytest.raises(InputError, match="linear/even pattern differs"):
        prob.run_model()
