"""Labels in scripts no installed font has: drawn as '?', one warning line, no matplotlib noise."""

import os
import subprocess
import sys
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest

from ftsizing.plots import text as glyphs

ROOT = Path(__file__).resolve().parents[1]
CJK, EMOJI = "电", "🚁"


def _undrawable(char: str) -> bool:
    return bool(glyphs.drawable(char)[1])


needs_missing = pytest.mark.skipif(
    not (_undrawable(CJK) and _undrawable(EMOJI)), reason="a font with these glyphs is installed"
)


@pytest.fixture(autouse=True)
def fresh_warnings(monkeypatch):
    monkeypatch.setattr(glyphs, "_WARNED", set())


def test_the_project_labels_are_drawable():
    """Greek effector labels, ✕ and the units the figures use are in the bundled fonts."""
    text = "ρ1 τp η2 ζ ✕ K − 1 α ≥ N·m Δ Φ Π → …"
    assert glyphs.drawable(text) == (text, set())


def _figure():
    fig, ax = plt.subplots()
    ax.bar([0, 1], [1.0, 2.0], label=f"case {EMOJI}")
    ax.set_xticks([0, 1], [f"{CJK}1", "m2"])
    ax.set_title(f"{CJK} study")
    ax.legend()
    return fig, ax


@needs_missing
def test_undrawable_characters_become_question_marks_with_one_warning(tmp_path):
    fig, ax = _figure()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        glyphs.savefig(fig, tmp_path / "a.png")
        fig2, _ = _figure()
        glyphs.savefig(fig2, tmp_path / "b.png")  # the same characters: no second warning
    assert [w.category for w in caught] == [glyphs.GlyphWarning]  # none of matplotlib's
    message = str(caught[0].message)
    assert "'电' (U+7535)" in message and "'🚁' (U+1F681)" in message
    assert ax.get_title() == "? study"
    assert [t.get_text() for t in ax.get_xticklabels()] == ["?1", "m2"]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["case ?"]
    plt.close("all")


def test_user_settings_are_left_alone(tmp_path):
    before = list(matplotlib.rcParams["font.sans-serif"])
    fig, _ = plt.subplots()
    glyphs.savefig(fig, tmp_path / "c.png")
    assert matplotlib.rcParams["font.sans-serif"] == before
    plt.close(fig)


@needs_missing
def test_size_with_cjk_and_emoji_labels_prints_one_warning_line(tmp_path):
    model = (ROOT / "models" / "templates" / "multirotor_hover.yaml").read_text(encoding="utf-8")
    model = model.replace("{name: m1, kind: rotor,", f'{{name: m1, label: "{CJK}1", kind: rotor,')
    model = model.replace("{name: m2, kind: rotor,", f'{{name: m2, label: "{EMOJI}2", kind: rotor,')
    (tmp_path / "quad.yaml").write_text(model, encoding="utf-8")
    scenario = tmp_path / "study.yaml"
    scenario.write_text(
        "name: glyphs\nvehicle: quad.yaml\nreference: {vehicle: quad.yaml}\n"
        "requirement: {k_cap: 3, alpha_min: 0.25}\nfailures: [m1:loss=0.3]\nsizing:\n  cases: [0.25]\n",
        encoding="utf-8",
    )
    proc = subprocess.run(
        [sys.executable, "-m", "ftsizing.cli", "size", str(scenario), "--out", str(tmp_path / "run")],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
        timeout=300,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("ftsizing: warning: no installed font draws"), lines
    assert (tmp_path / "run" / "figures" / "kmax.png").exists()
