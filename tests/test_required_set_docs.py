"""docs/required_sets.md holds what tools/make_required_set_tables.py computes.

The page keeps its numbers as JSON in a closing comment; this test renders the page
from them (so the text is the tool's) and recomputes the Y6 rows, the paper's own
Table 5 K_max and, for the largest K_max of each required-set sizing, its driving
scenario, comparing with the page.
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.controllability.indices import requiring

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "required_sets.md"


def _tool():
    spec = importlib.util.spec_from_file_location(
        "make_required_set_tables", ROOT / "tools" / "make_required_set_tables.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def data():
    text = PAGE.read_text(encoding="utf-8")
    m = re.search(r"<!-- data\n(.*)\n-->", text, re.S)
    assert m, "the page has no data block: run tools/make_required_set_tables.py"
    return json.loads(m.group(1))


def test_the_page_is_the_tools_rendering_of_its_data(data):
    assert PAGE.read_text(encoding="utf-8") == _tool().render(data)


def test_the_y6_rows_are_recomputed(data):
    fresh = _tool().y6()
    for a, b in zip(data["y6"]["rows"], fresh["rows"], strict=True):
        assert a["failure"] == b["failure"] and a["partner"] == b["partner"] and a["binding"] == b["binding"]
        for k in ("K", "throttle", "lambda"):
            assert a[k] == pytest.approx(b[k], rel=1e-6)
        assert a["throttle"] <= 1 / 1.2
    for k in ("rho_ref", "rho_ref_Ncm", "K", "throttle"):
        assert data["y6"]["ball"][k] == pytest.approx(fresh["ball"][k], rel=1e-6)


def test_the_papers_table5_kmax_is_recomputed(data):
    study = fts.size(fts.load_scenario("paper_sizing"))
    for row, case in zip(data["table5"]["paper"], study.cases, strict=True):
        assert row["alpha"] == case.alpha
        for n, k in case.kmax.items():
            assert row["kmax"][n] == pytest.approx(k, rel=1e-9)


@pytest.mark.parametrize("kind", ["box", "physical"])
def test_the_largest_kmax_of_each_required_set_sizing_is_its_drivers_k(data, kind):
    """The effector with the largest K_max at the smallest α: size its driving scenario alone."""
    t5 = data["table5"]
    row = t5[kind][-1]
    name = max(row["kmax"], key=row["kmax"].get)
    if row["kmax"][name] <= 1.0:
        pytest.skip("nothing resized")
    st = fts.load_scenario("paper_sizing")
    veh = st.sizing_vehicle()
    s = t5[f"{kind}_set"]
    from ftsizing.model.required_sets import RequiredSet

    R = RequiredSet(tuple(s["axes"]), s["shape"], np.array(s["minus"]), np.array(s["plus"]))
    with requiring(R):
        r = fts.size_case(
            veh,
            row["drivers"][name],
            alpha=row["alpha"],
            rho_ref=1.0,
            index="required_set",
            mode="lexicographic",
        )
    assert r.ok and r.K[veh.index(name)] == pytest.approx(row["kmax"][name], rel=1e-6)
