"""User-facing wording: the spin convention with its viewpoint, documented shorthands, no issue numbers."""

import re
from pathlib import Path

import numpy as np
import pytest

from ftsizing.model.design_inputs import SPIN_DESCRIPTION
from ftsizing.model.estimation import rotor_column
from ftsizing.model.formats import markdown_reference

ROOT = Path(__file__).resolve().parents[1]
AXES = "XYZLMN"


def _seen_from(viewpoint_axis: np.ndarray, counter_clockwise: bool) -> np.ndarray:
    """The angular velocity of a rotor turning as seen by a viewer looking along ``viewpoint_axis``.

    Looking along a vector, a positive (right-handed) rotation about it appears clockwise.
    """
    return -viewpoint_axis if counter_clockwise else viewpoint_axis


@pytest.mark.parametrize(
    "thrust_axis, looking_along, moment",
    [("-Z", np.array([0.0, 0.0, 1.0]), "N"), ("+X", np.array([1.0, 0.0, 0.0]), "L")],
    ids=["lift rotor seen from above", "forward rotor seen from behind"],
)
def test_spin_plus_one_is_the_documented_rotation(thrust_axis, looking_along, moment):
    """+1: counter-clockwise seen from above (from behind); its reaction is the code's torque sign.

    From above one looks along +Z (body Z down), from behind along +X. The airframe's
    reactive torque opposes the rotor's angular velocity.
    """
    assert "counter-clockwise seen from above" in SPIN_DESCRIPTION
    assert "counter-clockwise seen from behind" in SPIN_DESCRIPTION
    omega = _seen_from(looking_along, counter_clockwise=True)
    reaction = -omega
    col = rotor_column(thrust_axis, 10.0, 0.0, 0.0, +1, 0.02)
    k = AXES.index(moment)
    assert np.sign(col[k]) == np.sign(reaction[k - 3]) == 1.0


def test_the_format_reference_documents_the_template_shorthands():
    text = markdown_reference()
    assert "`none` is the healthy vehicle" in text
    assert "`cases: [0.25]`" in text
    assert "counter-clockwise seen from above" in text
    assert "+1 clockwise, -1 counter-clockwise" not in text  # no rotation without a viewpoint


def test_templates_give_the_spin_viewpoint():
    for path in (ROOT / "models" / "templates").glob("configuration_*.yaml"):
        text = path.read_text(encoding="utf-8")
        assert "+1 clockwise" not in text, path.name
        assert "seen from" in text, path.name


ISSUE = re.compile(r"\bissue\s*#?\d+", re.IGNORECASE)


def _user_files():
    for folder in ("scenarios", "models"):
        yield from sorted((ROOT / folder).rglob("*.yaml"))
        yield from sorted((ROOT / folder).rglob("*.md"))


def test_no_issue_number_in_bundled_files_or_their_listing(capsys):
    from ftsizing.cli.main import main

    found = [p.name for p in _user_files() if ISSUE.search(p.read_text(encoding="utf-8"))]
    assert found == []
    main(["scenarios"])
    main(["models"])
    assert not ISSUE.search(capsys.readouterr().out)


def test_no_issue_number_in_the_command_help():
    import argparse

    from ftsizing.cli.main import build_parser

    parser = build_parser()
    texts = [parser.format_help()]
    subs = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    texts += [p.format_help() for p in subs.choices.values()]
    assert [t for t in texts if ISSUE.search(t)] == []


# Built from parts, so that the repository's own check does not find them in this file.
@pytest.mark.parametrize(
    "planted", ["Iss" + "ue 13's audit", "study (iss" + "ue 10 item 3)", "see iss" + "ue #27"]
)
def test_the_issue_number_check_catches_a_planted_one(planted):
    assert ISSUE.search(planted)
    assert not ISSUE.search("issues of the user; an issue with 3 rotors")
