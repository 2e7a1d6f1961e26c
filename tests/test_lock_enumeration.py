"""Lock enumeration on rotors: a rotor named (or a kind asked for) locks as a written case does."""

import pytest

import ftsizing as fts
from ftsizing.model.failures import enumerate_cases


def test_named_rotor_locks_at_both_limits(hybrid):
    cases = enumerate_cases(hybrid, modes=["lock"], orders=[1], effectors=["tau1"])
    assert [str(c) for c in cases] == ["tau1:lock@limits"]
    written = fts.FailureCase.parse("tau1:lock@limits").variants(hybrid)
    assert cases[0].variants(hybrid) == written


def test_rotor_kind_asked_for_locks(hybrid):
    cases = enumerate_cases(hybrid, modes=["lock"], orders=[1], kinds=["rotor"])
    rotors = [e.name for e in hybrid.effectors if e.kind == "rotor"]
    assert [c.effectors for c in cases] == [(n,) for n in rotors]


def test_default_locks_surfaces_only(hybrid):
    cases = enumerate_cases(hybrid, modes=["lock"], orders=[1])
    surfaces = [e.name for e in hybrid.effectors if e.kind == "surface"]
    assert [c.effectors for c in cases] == [(n,) for n in surfaces]


@pytest.mark.parametrize("entry", [{"effectors": ["tau1"]}, {"kinds": ["rotor"], "orders": [1]}])
def test_scenario_lock_enumeration_on_rotors(tmp_path, entry):
    """The scenario's ``{enumerate: {modes: [lock], effectors: [t1]}}`` gives t1's lock, not a refusal."""
    from tests.conftest import scenario_with

    failures = [{"enumerate": {"modes": ["lock"], **entry}}]
    study = scenario_with(tmp_path, "paper_case_study", failures=failures)
    failed = {e for entry in study.entries for e in entry.case.effectors}
    assert "tau1" in failed
    assert all(f.mode == "lock" for entry in study.entries for f in entry.case.failures)
