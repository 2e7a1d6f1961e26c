"""Today's paper_case_study loop against the branch-point reference (rel 1e-9).

tests/data/mdao_reference.json is written by tools/make_mdao_reference.py, which
runs the loop with the code of the commit the ``scale`` work started from. The
speed-ups made since (direct HiGHS, recording at the end, ...) must leave the
iteration count, the verdicts, the statuses and every number where they were.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ftsizing.mdao import run_mdao

REL = 1e-9
REFERENCE = json.loads((Path(__file__).parent / "data" / "mdao_reference.json").read_text())


@pytest.fixture(scope="module")
def result():
    return run_mdao(REFERENCE["scenario"])


def _close(a, b, rel=REL, abs_=0.0):
    return a == pytest.approx(b, rel=rel, abs=abs_)


def test_iterations_and_convergence(result):
    assert result.iterations == REFERENCE["iterations"]
    assert result.converged == REFERENCE["converged"]
    # residual norms are differences of converging outputs: compared to rel 1e-9 of the first one
    assert len(result.residuals) == len(REFERENCE["residuals"])
    assert _close(result.residuals, REFERENCE["residuals"], abs_=REL * REFERENCE["residuals"][0])


def test_kmax_mtow_drivers(result):
    assert _close(result.MTOW, REFERENCE["MTOW"])
    assert result.K_max.keys() == REFERENCE["K_max"].keys()
    for name, k in REFERENCE["K_max"].items():
        assert _close(result.K_max[name], k), name
    assert result.drivers == REFERENCE["drivers"]


def test_history(result):
    assert len(result.history) == len(REFERENCE["history"])
    for got, ref in zip(result.history, REFERENCE["history"]):
        assert _close(got["MTOW"], ref["MTOW"])
        for name, k in ref["K_max"].items():
            assert _close(got["K_max"][name], k), name
    assert _close(result.first_pass["MTOW"], REFERENCE["first_pass"]["MTOW"])


def test_cases(result):
    rows = result.cases.rows
    assert [r["failure"] for r in rows] == [r["failure"] for r in REFERENCE["cases"]]
    for got, ref in zip(rows, REFERENCE["cases"]):
        for key in ("potentially_controllable", "status", "rank_full", "controllable"):
            assert got[key] == ref[key], (ref["failure"], key)
        for key in ("xacai", "max_xacai", "K_max_of_case", "rank_margin"):
            assert _close(got[key], ref[key], abs_=1e-12), (ref["failure"], key)
        for name, k in ref["K"].items():
            assert _close(got["K"][name], k), (ref["failure"], name)
