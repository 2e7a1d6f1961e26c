"""report.html: built from a real run directory, checked as files and in headless Chromium.

The browser test needs Debian's ``chromium`` (``.ci/run`` installs it). Without it
the test skips, unless ``CI`` is set: in CI a missing browser is a failure.
"""

from __future__ import annotations

import base64
import html
import io
import json
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from conftest import scenario_with
from ftsizing.cli import main
from ftsizing.controllability.assessment import run_assessment
from ftsizing.report.html import uncontrollable_reason, verdict_grid

DATA = Path(__file__).parent / "data"
SMALL = DATA / "doe_small.yaml"
#: doe_small's three cases and two that fail: a lock of the rudder (no authority left in
#: yaw, Table 4's ζ) and a lock of both ailerons with a rotor lost.
FAILURES = [
    "rho1:lock@limits, rho2:lock@limits",
    "eta1:lock@-25deg, eta2:lock@-25deg",
    "rho1:lock@-25deg, tau2:loss",
    {"case": "zeta:lock@-25deg", "label": "ζ locked"},
]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """``ftsizing run`` of the small study with a rudder lock added, figures and all."""
    folder = tmp_path_factory.mktemp("report")
    study = scenario_with(folder, SMALL, failures=FAILURES)
    out = folder / "run"
    assert main(["run", str(study.source), "--out", str(out)]) == 3  # the rudder lock: uncontrollable
    return out, study


class _Cells(HTMLParser):
    """The verdict cells (``td[data-verdict]``) and the images of a page."""

    def __init__(self):
        super().__init__()
        self.cells, self.images, self.body = [], [], {}
        self.external = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "td" and "data-verdict" in a and a["data-verdict"] != "na":
            self.cells.append((a.get("data-failures"), a.get("data-vehicle"), a["data-verdict"]))
        if tag == "img":
            self.images.append(a.get("src", ""))
        if tag == "body":
            self.body = a
        for key in ("src", "href"):
            if re.match(r"^(https?:)?//", a.get(key) or ""):
                self.external.append(a[key])


def _parse(text: str) -> _Cells:
    p = _Cells()
    p.feed(text)
    return p


def _expected_cells(study) -> set:
    """Verdict per (label, vehicle), computed from the models by the assessment itself."""
    table = run_assessment(study)
    out: dict = {}
    for row in table:
        key = (row.get("label") or row["group"], row["vehicle"])
        out[key] = out.get(key, True) and bool(row["controllable"])
    return {(k[0], k[1], "controllable" if v else "uncontrollable") for k, v in out.items()}


def test_report_is_written_and_self_contained(run_dir):
    out, study = run_dir
    text = (out / "report.html").read_text(encoding="utf-8")
    page = _parse(text)
    assert not page.external, page.external  # offline: no CDN, no remote image
    assert "<script src" not in text and "stylesheet" not in text
    assert 'href="n2.html"' in text and (out / "n2.html").is_file()
    pngs = sorted((out / "figures").rglob("*.png"))
    assert len(page.images) == len(pngs) >= 4  # every figure inlined, once
    assert all(src.startswith("data:image/png;base64,") for src in page.images)
    for section in (
        "Assessment: doe_small",
        "Sizing: doe_small",
        "MDAO loop",
        "K_max",
        "heat map",
        "convergence",
        "versions of the run",
        "timings",
        study.name,
    ):
        assert section in text, section


def test_verdict_grid_holds_the_assessments_cells_with_reasons(run_dir):
    out, study = run_dir
    page = _parse((out / "report.html").read_text(encoding="utf-8"))
    expected = _expected_cells(study)
    assert set(page.cells) == expected
    assert ("ζ locked", "hybrid_fw_vtol", "uncontrollable") in expected  # the test has a red cell
    doc = json.loads((out / "assessment-doe_small.json").read_text())
    _, grid = verdict_grid(doc)
    bad = [r for r in doc["rows"] if not r["controllable"]]
    assert bad and all(uncontrollable_reason(r) for r in bad)
    zeta = next(g for g in grid if g["failures"] == "ζ locked")["cells"]["hybrid_fw_vtol"]
    assert "max XACAI" in zeta["reason"] and "required" in zeta["reason"]
    assert html.escape(zeta["reason"]) in (out / "report.html").read_text(encoding="utf-8")


def test_report_command_rebuilds_the_same_page(run_dir, capsys):
    out, _ = run_dir
    before = (out / "report.html").read_text(encoding="utf-8")
    (out / "report.html").unlink()
    assert main(["report", str(out)]) == 0
    assert f"{out}/report.html" in capsys.readouterr().out
    strip = lambda t: re.sub(r"report built [^<]*UTC", "", t)  # noqa: E731
    assert strip((out / "report.html").read_text(encoding="utf-8")) == strip(before)


def test_report_command_refuses_what_is_not_a_run_directory(tmp_path, capsys):
    assert main(["report", str(tmp_path / "nowhere")]) == 2
    assert "is not a directory" in capsys.readouterr().err
    assert main(["report", str(tmp_path)]) == 2
    assert "not a run directory" in capsys.readouterr().err


# ------------------------------------------------------------------ headless Chromium
def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        path = shutil.which(name)
        if path:
            return path
    if os.environ.get("CI"):
        pytest.fail("CI is set but no chromium found: .ci/run installs Debian's chromium package")
    pytest.skip("no chromium on PATH (apt-get install chromium); CI is not set, so not required")


def _browser(exe: str, url: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [
            exe,
            "--headless",
            "--disable-gpu",
            "--no-sandbox",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=10000",
            *args,
            url,
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def _console(stderr: str) -> list[str]:
    """The page's console messages (Chromium logs them as ``INFO:CONSOLE``); the report has none."""
    return [line for line in stderr.splitlines() if ":CONSOLE" in line or "Uncaught" in line]


def _image(data: bytes) -> np.ndarray:
    """Pixels of a PNG (Pillow comes with matplotlib)."""
    from PIL import Image

    with Image.open(io.BytesIO(data)) as im:
        im.load()
        return np.asarray(im.convert("RGB"))


def test_report_in_headless_chromium(run_dir, tmp_path):
    exe = _chromium()
    out, study = run_dir
    url = (out / "report.html").resolve().as_uri()
    dom = _browser(exe, url, "--dump-dom")
    assert dom.returncode == 0, dom.stderr[-2000:]
    assert not _console(dom.stderr), _console(dom.stderr)
    page = _parse(dom.stdout)
    assert page.body.get("data-ready") == "1"  # the inline script ran to its end
    n = len(page.images)
    assert n >= 4 and page.body.get("data-images-decoded") == str(n), page.body
    assert page.body.get("data-images-broken") == "0"
    assert set(page.cells) == _expected_cells(study)  # the grid the browser shows
    for src in page.images:  # and each image decodes outside the browser too
        pixels = _image(base64.b64decode(src.split(",", 1)[1]))
        assert pixels.shape[0] > 100 and pixels.shape[1] > 100 and pixels.std() > 5

    # sorting: a click on the K_max header (twice: descending) orders the rows by their values
    clicks = """<script>window.addEventListener("load", function () {
      var th = Array.prototype.filter.call(document.querySelectorAll("table.sortable th"),
                                           function (h) { return h.textContent === "K_max"; })[0];
      var col = Array.prototype.indexOf.call(th.parentNode.children, th);
      th.click(); th.click();
      var v = Array.prototype.map.call(th.closest("table").tBodies[0].rows, function (r) {
        return parseFloat(r.cells[col].getAttribute("data-v")); });
      var ok = v.length > 3 && v.every(function (x, i) { return i === 0 || v[i - 1] >= x; });
      document.body.setAttribute("data-sort-check", ok ? "descending" : "unsorted " + v.join(" "));
    });</script></body>"""
    sorted_page = out / "report-sort-check.html"
    sorted_page.write_text((out / "report.html").read_text(encoding="utf-8").replace("</body>", clicks))
    try:
        res = _browser(exe, sorted_page.resolve().as_uri(), "--dump-dom")
    finally:
        sorted_page.unlink()
    assert not _console(res.stderr), _console(res.stderr)
    assert _parse(res.stdout).body.get("data-sort-check") == "descending"

    shot = tmp_path / "report.png"
    res = _browser(exe, url, "--window-size=1280,1600", f"--screenshot={shot}")
    assert res.returncode == 0 and shot.is_file(), res.stderr[-2000:]
    pixels = _image(shot.read_bytes())
    assert pixels.shape[:2] == (1600, 1280)
    colours = np.unique(pixels.reshape(-1, 3)[::97], axis=0)
    assert pixels.std() > 10 and len(colours) > 20  # text, tables and colours, not a blank page
    green = np.all(np.abs(pixels.astype(int) - [0xD8, 0xF0, 0xD8]) < 4, axis=-1)
    red = np.all(np.abs(pixels.astype(int) - [0xF6, 0xD2, 0xD2]) < 4, axis=-1)
    assert green.sum() > 500 and red.sum() > 500  # both verdict colours are on screen


def test_verdict_grid_has_a_column_per_condition():
    """A loss fatal in hover and harmless in cruise shows both verdicts, not the worst one."""

    def row(condition, ok):
        return {
            "vehicle": "v",
            "condition": condition,
            "failure": "tau1:loss",
            "group": "tau1:loss",
            "controllable": ok,
            "max_xacai": 1.0 if ok else 0.0,
            "required": 0.5,
            "rank_full": True,
        }

    columns, grid = verdict_grid({"vehicles": ["v"], "rows": [row("hover", False), row("cruise", True)]})
    assert columns == ["v @ hover", "v @ cruise"]
    cells = grid[0]["cells"]
    assert (cells["v @ hover"]["controllable"], cells["v @ cruise"]["controllable"]) == (False, True)
    assert cells["v @ hover"]["condition"] == "hover" and "required" in cells["v @ hover"]["reason"]
    single, _ = verdict_grid({"vehicles": ["v"], "rows": [{**row(None, True)}]})
    assert single == ["v"]
