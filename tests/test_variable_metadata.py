"""Every variable and option of the MDAO groups says what it is (desc) and in what unit (units=)."""

import ast
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest

from ftsizing.mdao import FaultTolerantSizing, load_setup
from ftsizing.mdao.groups.fault_tolerant_design import FaultTolerantDesign

ROOT = Path(__file__).resolve().parents[1]
MDAO = ROOT / "src" / "ftsizing" / "mdao"
#: The calls that declare a variable: OpenMDAO's and the estimated box's wrappers of them.
DECLARING = {"add_input", "add_output", "_input", "_output"}


def undescribed(prob) -> list[str]:
    """Variables (but OpenMDAO's automatic sources) and options of a set-up problem without desc."""
    meta = prob.model.get_io_metadata(metadata_keys=["desc"], get_remote=True)
    out = [name for name, m in meta.items() if not m["desc"] and not name.startswith("_auto_ivc.")]
    for system in prob.model.system_iter(include_self=False, recurse=True):
        out += [f"{system.pathname} option {k}" for k, o in system.options._dict.items() if not o.get("desc")]
    return out


def unwritten(source: str, path: str = "<source>") -> list[str]:
    """Declarations in ``source`` that do not write out both ``units=`` and ``desc=``.

    ``units=None`` is written where a quantity is dimensionless (or mixed, as B's
    rows); a call forwarding ``**kw`` is the wrapper, checked at its callers.
    """
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call) and getattr(node.func, "attr", None) in DECLARING:
            given = {k.arg for k in node.keywords}
            if None not in given and not {"units", "desc"} <= given:
                out.append(f"{path}:{node.lineno}: {sorted({'units', 'desc'} - given)} not written")
    return out


def _problem(group, scenario):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("g", group(setup=load_setup(scenario)), promotes=["*"])
    prob.setup()
    return prob


@pytest.mark.parametrize(
    ("group", "scenario"),
    [
        (FaultTolerantSizing, "paper_case_study"),
        (FaultTolerantSizing, ROOT / "scenarios" / "fixed_wing_design.yaml"),
        (FaultTolerantDesign, "paper_case_study"),
    ],
)
def test_every_variable_and_option_is_described(group, scenario):
    assert undescribed(_problem(group, scenario)) == []


def test_every_declaration_writes_out_units_and_desc():
    found = [
        v for p in sorted(MDAO.rglob("*.py")) for v in unwritten(p.read_text(), str(p.relative_to(ROOT)))
    ]
    assert found == []


class _Planted(om.ExplicitComponent):
    def initialize(self):
        self.options.declare("gain", default=1.0)

    def setup(self):
        self.add_input("x", val=np.zeros(2), units="m", desc="")
        self.add_output("y", val=np.zeros(2), units="m", desc="twice x")


def test_the_checks_catch_a_planted_component():
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("planted", _Planted())
    prob.setup()
    assert undescribed(prob) == ["planted.x", "planted option gain"]
    source = 'self.add_input("x", val=1.0, desc="a length")\nself.add_output("y", val=1.0, units=None)\n'
    assert unwritten(source) == ["<source>:1: ['units'] not written", "<source>:2: ['desc'] not written"]
