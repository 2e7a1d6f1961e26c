"""The report names the uncontrollable cases beside the sized ones, in its first sentence."""

from __future__ import annotations

import json

from ftsizing.cli.main import main


def test_size_report_counts_and_names_the_uncontrollable_cases(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "fw"
    assert main(["size", "flying_wing_x8", "--out", str(out), "--no-figures"]) == 3
    doc = json.loads((out / "sizing.json").read_text(encoding="utf-8"))
    bad = [s["failure"] for s in doc["screened"] if not s["controllable"]]
    assert bad  # one elevon or the pusher lost: no authority left
    html = (out / "report.html").read_text(encoding="utf-8")
    assert f"{len(bad)} uncontrollable (not sized): " in html
    assert all(name in html.split("uncontrollable (not sized): ", 1)[1][:2000] for name in bad)
