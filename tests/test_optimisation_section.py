"""The optimisation problem is the scenario's ``mdao.optimisation:`` section, not library code."""

from types import SimpleNamespace

import numpy as np
import openmdao.api as om
import pytest
from pydantic import ValidationError

from ftsizing.io.errors import InputError
from ftsizing.mdao import load_setup
from ftsizing.mdao.boxes.constraints import KS
from ftsizing.mdao.drivers.optimisation import design_problem, optimisation_section
from ftsizing.mdao.groups.fault_tolerant_design import FaultTolerantDesign
from ftsizing.mdao.variables import MTOW
from ftsizing.model.sections import OptimisationSection

#: The trade as the library stated it before it moved into paper_case_study: name -> bounds.
FORMER_BOUNDS = {
    "data:geometry:vtol:rotor:x_arm": (0.3, 0.9),
    "data:propulsion:vtol:thrust_to_weight": (1.0, 4.0),
    "data:geometry:tail:vertical:surface": (0.015, 0.08),
}


def _former_problem(setup):
    """The trade built the way the library built it: SLSQP, tol 1e-6, maxiter 100, ρ_ref an input."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("design", FaultTolerantDesign(setup=setup, reference="input"), promotes=["*"])
    prob.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-6, maxiter=100, disp=False)
    for name, (lo, hi) in FORMER_BOUNDS.items():
        prob.model.add_design_var(name, lower=lo, upper=hi)
    prob.model.add_objective(MTOW)
    prob.model.add_constraint(KS, lower=0.0)
    prob.setup()
    return prob


@pytest.fixture(scope="module")
def setup():
    return load_setup("paper_case_study")


def _bounds(metadata: dict) -> dict:
    return {
        m["name"]: (float(np.ravel(m["lower"])[0]), float(np.ravel(m["upper"])[0])) for m in metadata.values()
    }


def test_the_scenario_states_the_problem_the_library_held(setup):
    new, old = design_problem(setup), _former_problem(setup)
    for prob in (new, old):
        prob.final_setup()
    assert _bounds(new.model.get_design_vars()) == _bounds(old.model.get_design_vars())
    assert [m["name"] for m in new.model.get_objectives().values()] == [MTOW]
    assert _bounds(new.model.get_constraints()) == _bounds(old.model.get_constraints())
    assert new.model.design.options["reference"] == "input"
    for key in ("optimizer", "tol", "maxiter", "disp"):
        assert new.driver.options[key] == old.driver.options[key], key


def test_the_section_overrides_are_the_driver_options(setup):
    prob = design_problem(setup, "COBYLA", maxiter=7, tol=1e-3)
    assert (prob.driver.options["optimizer"], prob.driver.options["maxiter"]) == ("COBYLA", 7)
    assert prob.driver.options["tol"] == 1e-3


@pytest.mark.slow
def test_the_scenario_problem_reaches_the_former_optimum(setup):
    new, old = design_problem(setup), _former_problem(setup)
    for prob in (new, old):
        prob.run_driver()
        assert prob.driver.result.success
    for name in [*FORMER_BOUNDS, MTOW, KS]:
        np.testing.assert_allclose(
            new.get_val(name).ravel(), old.get_val(name).ravel(), rtol=1e-9, atol=1e-12
        )


def test_a_scenario_without_the_section_is_told_so():
    stub = SimpleNamespace(study=SimpleNamespace(mdao=SimpleNamespace(optimisation=None), source="s.yaml"))
    with pytest.raises(InputError, match=r"s\.yaml: no mdao\.optimisation: section"):
        optimisation_section(stub)


_SECTION = {
    "reference": "input",
    "design_variables": [{"name": "x", "lower": 0.0, "upper": 1.0}],
    "objective": {"name": "f"},
    "constraints": [{"name": "g", "lower": 0.0}],
    "driver": {"optimizer": "SLSQP"},
}


def test_the_section_reads_a_minimal_problem():
    spec = OptimisationSection.model_validate(_SECTION)
    assert spec.design_variables[0].units is None and spec.driver.options == {}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"constraints": [{"name": "g"}]}, "give lower, upper or both"),
        ({"design_variables": [{"name": "x", "lower": 1.0, "upper": 1.0}]}, "expected lower < upper"),
        ({"design_variables": []}, "at least 1 item"),
        ({"driver": None}, "driver"),
        ({"reference": None}, "reference"),
        ({"objective": {"name": "f", "scaler": 2.0}}, "scaler"),
    ],
)
def test_the_section_refuses_a_planted_mistake(change, message):
    bad = {**_SECTION, **change}
    bad = {k: v for k, v in bad.items() if v is not None}
    with pytest.raises(ValidationError, match=message):
        OptimisationSection.model_validate(bad)
