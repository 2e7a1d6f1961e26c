"""Outputs say what their entries are by tags; the run keys them by tag, not by their names."""

import numpy as np
import openmdao.api as om

from ftsizing.mdao import load_setup
from ftsizing.mdao.drivers.run import named_values, output_keys
from ftsizing.mdao.variables import BY_CASE, BY_EFFECTOR, by_group, group_of_tags


class _Tagged(om.ExplicitComponent):
    """A case × effector matrix, a per-group array and an untagged array named like a case output."""

    def initialize(self):
        self.options.declare("p", types=int, desc="number of failure cases")
        self.options.declare("m", types=int, desc="number of effectors")

    def setup(self):
        p, m = self.options["p"], self.options["m"]
        self.add_output("data:sizing:cases:K", val=np.ones((p, m)), tags=[BY_CASE, BY_EFFECTOR])
        self.add_output(
            "data:weight:propulsion:vtol:rotor:mass", val=np.arange(4.0), tags=[by_group("vtol_rotor")]
        )
        self.add_output("data:sizing:cases:residual", val=np.zeros(p), tags=["unrelated"])


def _named(su):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("t", _Tagged(p=su.p, m=su.layout.m), promotes=["*"])
    prob.setup()
    prob.run_model()
    keys = output_keys(prob)
    values = {n: prob.get_val(n).tolist() for n in keys}
    return keys, named_values(values, {}, su, keys)


def test_arrays_are_keyed_by_their_tags_and_an_untagged_one_by_entry():
    su = load_setup("paper_case_study")
    keys, named = _named(su)
    assert keys["data:sizing:cases:residual"] == []  # other tags are not key tags
    assert named["data:sizing:cases:K"]["keys"] == "case×effector"
    assert list(named["data:sizing:cases:K"]["value"]) == su.case_names
    vtol = named["data:weight:propulsion:vtol:rotor:mass"]
    assert vtol["keys"] == "effector_group:vtol_rotor" and list(vtol["value"]) == [
        "tau1",
        "tau2",
        "tau3",
        "tau4",
    ]
    # named like the loop's per-case output, but untagged: its name is not read
    assert named["data:sizing:cases:residual"]["keys"] == "entry"


def test_family_tags_round_trip():
    assert group_of_tags(["x", by_group("aileron")]) == "aileron"
    assert group_of_tags([BY_CASE]) is None
