"""The Skywalker-X8-class flying wing through every command, with its physical verdicts.

Two elevons, one pusher, no tail (``models/flying_wing_x8_design.yaml``,
``scenarios/flying_wing_x8.yaml``). Healthy, it is controllable on X L M; with
one elevon lost or locked it is not: the remaining elevon moves it along one
line of the roll-pitch plane, so neither pure roll nor pure pitch survives
(computed below, as docs/layouts.md says).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linprog

import ftsizing as fts
from ftsizing.cli import main

SCENARIO = "flying_wing_x8"
ELEVON_CASES = [
    "elevon_r:loss",
    "elevon_l:loss",
    "elevon_r:lock@+5deg",
    "elevon_r:lock@-5deg",
    "elevon_l:lock@+5deg",
    "elevon_l:lock@-5deg",
]
DOCS = Path(__file__).resolve().parents[1] / "docs" / "layouts.md"


@pytest.fixture(scope="module")
def vehicle():
    return fts.load_vehicle("flying_wing_x8_design")


def _linear(vehicle) -> np.ndarray:
    """(6, m) linear part of the effectiveness (the even axes zeroed)."""
    cols = []
    for e in vehicle.effectors:
        even = np.isin(("X", "Y", "Z", "L", "M", "N"), e.even)
        cols.append(np.where(even, 0.0, e.derivatives))
    return np.column_stack(cols)


def _pure_moment(vehicle, live, axis, other, sign=1.0):
    """Largest moment ``sign`` × ``axis`` with none on ``other``, the ``live`` effectors in their limits."""
    B = _linear(vehicle)
    a, o = "XYZLMN".index(axis), "XYZLMN".index(other)
    cols = [vehicle.index(n) for n in live]
    bounds = [(vehicle.effectors[i].lower, vehicle.effectors[i].upper) for i in cols]
    res = linprog(-sign * B[a, cols], A_eq=B[[o]][:, cols], b_eq=[0.0], bounds=bounds)
    assert res.status == 0
    return -res.fun


def test_the_design_has_no_tail_and_its_elevons_act_in_roll_and_pitch(vehicle):
    design = vehicle.design
    assert not any("tail" in name for name in design.inputs)
    right, left = vehicle.effector("elevon_r").derivatives, vehicle.effector("elevon_l").derivatives
    # trailing edge down: lift up (-Z), roll left on the right wing, nose down (behind the CG)
    assert right[2] < 0 and right[3] < 0 and right[4] < 0
    assert left[3] == pytest.approx(-right[3]) and left[4] == pytest.approx(right[4])
    assert abs(right[3] / right[4]) > 5  # far more roll than pitch from one elevon
    assert vehicle.authority_axes == ("X", "L", "M")


def test_one_elevon_left_keeps_neither_pure_roll_nor_pure_pitch(vehicle):
    both = ["elevon_r", "elevon_l", "pusher"]
    kept = {"M": [], "L": []}
    for axis, other in (("M", "L"), ("L", "M")):
        for sign in (1.0, -1.0):
            healthy = _pure_moment(vehicle, both, axis, other, sign)
            assert healthy > 1.0  # N m: the healthy aircraft pitches and rolls both ways
            for lost in ("elevon_r", "elevon_l"):
                live = [n for n in both if n != lost]
                kept[axis].append(_pure_moment(vehicle, live, axis, other, sign) / healthy)
    for axis, shares in kept.items():
        # only the pusher's reactive torque, one way, can balance the remaining elevon's roll
        assert min(shares) == pytest.approx(0.0, abs=1e-12) and 0 < max(shares) < 0.01, (axis, shares)
    text = " ".join(DOCS.read_text(encoding="utf-8").split())
    assert f"pure pitch: at most {100 * max(kept['M']):.1f} %" in text
    assert f"pure roll: at most {100 * max(kept['L']):.1f} %" in text


def test_check(capsys):
    assert main(["check", SCENARIO]) == 0
    assert "commands it supports: assess, size, run, doe" in capsys.readouterr().out


def test_assess_verdicts(tmp_path, capsys):
    out = tmp_path / "assess.json"
    # answered, with uncontrollable cases (one elevon, the pusher): exit status 3
    assert main(["assess", SCENARIO, "--json", str(out)]) == 3
    rows = {r["failure"]: r for r in json.loads(out.read_text(encoding="utf-8"))["rows"]}
    assert rows["none"]["controllable"] and rows["none"]["rank_full"]
    for case in ELEVON_CASES:
        r = rows[case]
        # full rank (the other elevon still reaches roll and pitch) but no authority
        assert not r["controllable"] and r["rank_full"] and r["max_xacai"] == pytest.approx(0, abs=1e-9)
    assert not rows["pusher:loss"]["controllable"]  # nothing else pushes forward
    for case in ("elevon_r:loss=0.5", "elevon_l:loss=0.5"):
        assert rows[case]["controllable"] and rows[case]["max_xacai"] >= rows[case]["required"]
    assert rows["elevon_r:loss=0.5"]["max_xacai"] == pytest.approx(rows["elevon_l:loss=0.5"]["max_xacai"])


def test_size(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "size.json"
    assert main(["size", SCENARIO, "--json", str(out), "--out", str(tmp_path / "r"), "--no-figures"]) == 3
    result = json.loads(out.read_text(encoding="utf-8"))
    assert result["controllable"] == 3  # healthy and the two half-lost elevons
    for case in result["cases"]:
        sized = {s["failure"] for s in case["scenarios"]}
        assert sized == {"none", "elevon_r:loss=0.5", "elevon_l:loss=0.5"}
        assert all(math.isfinite(s["xacai"]) and s["xacai"] >= case["required"] for s in case["scenarios"])


def test_run(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["run", SCENARIO, "--out", str(tmp_path / "r"), "--no-figures", "--quiet"]) == 3
    mdao = json.loads((tmp_path / "r" / "mdao.json").read_text(encoding="utf-8"))
    assert mdao["converged"] and set(mdao["kmax"]) == {"elevon_r", "elevon_l", "pusher"}
    assert mdao["MTOW_kg"] == pytest.approx(3.4, rel=0.05)
    summary = json.loads((tmp_path / "r" / "summary.json").read_text(encoding="utf-8"))
    verdicts = {v["failures"]: v["flying_wing_x8_design"] for v in summary["assessment"][0]["verdicts"]}
    assert verdicts["none"] and not any(verdicts[c] for c in ELEVON_CASES)


def test_doe(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["doe", SCENARIO, "--out", str(tmp_path / "r"), "--no-figures", "--quiet"]) == 0
    doe = json.loads((tmp_path / "r" / "doe.json").read_text(encoding="utf-8"))
    assert doe["cases"] == 4 and len(doe["rows"]) == 4
    # bigger elevons weigh more: the DOE moves the design through the elevons' geometry
    mtow = {}
    for row in doe["rows"]:
        key = next(k for k in row if k.endswith("elevon:chord_ratio"))
        mtow.setdefault(row[key], []).append(row["data:weight:mtow"])
    small, large = sorted(mtow)
    assert min(mtow[large]) > max(mtow[small])
