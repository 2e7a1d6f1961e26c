"""The documentation site's sources: every page reachable, every public name and figure in it.

The site itself is built by ``.ci/run`` (``sphinx-build -W``: a page in no toctree, a broken
link or a docstring that does not render fails it). These tests check, without building, what
the build could not tell: that a page added to ``docs/`` reaches the navigation, that every
name of ``ftsizing.__all__`` has its API page, that the gallery draws every figure kind, and
the text helpers ``docs/conf.py`` applies to the pages and docstrings.
"""

import importlib.util
import inspect
import re
from pathlib import Path

import pytest

import ftsizing

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _conf():
    spec = importlib.util.spec_from_file_location("docs_conf", DOCS / "conf.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


conf = _conf()


def test_every_top_level_page_is_in_a_toctree():
    """A section page names each top-level page, or the user guide's marker lists it."""
    guide = (DOCS / "guide.md").read_text(encoding="utf-8")
    assert conf.UNLISTED_MARKER in guide
    named = set().union(*(conf._toctree_entries((DOCS / f"{s}.md").read_text()) for s in conf.SECTIONS))
    pages = {p.stem for p in DOCS.glob("*.md")} - {"index"}
    assert pages <= named | set(conf.unlisted_guide_pages())
    assert {"guide", "reference", "api/index", "theory/index", "howto/index", "gallery/index"} <= named
    assert {"architecture", "formats", "outputs", "variables", "exit_status"} <= named


def test_a_new_page_appears_in_the_user_guide(tmp_path, monkeypatch):
    """A page nobody listed is appended to the user guide's toctree (a planted page)."""
    for name in ("listed", "brand_new_page", "changelog", "formats"):
        (tmp_path / f"{name}.md").write_text(f"# {name}\n")
    (tmp_path / "index.md").write_text("```{toctree}\nguide\nreference\n```\n")
    (tmp_path / "guide.md").write_text("```{toctree}\nlisted\n" + conf.UNLISTED_MARKER + "\n```\n")
    (tmp_path / "reference.md").write_text("```{toctree}\nformats\nchangelog\n```\n")
    monkeypatch.setattr(conf, "DOCS", tmp_path)
    assert conf.unlisted_guide_pages() == ["brand_new_page"]
    source = [(tmp_path / "guide.md").read_text()]
    conf._fill_unlisted(None, "guide", source)
    assert "listed\nbrand_new_page\n```" in source[0]


@pytest.mark.parametrize("folder", ["theory", "howto", "notebooks"])
def test_every_page_of_a_section_is_in_its_toctree(folder):
    """Theory and the tutorials are globbed; the how-tos are named in their index."""
    root = ROOT / "notebooks" if folder == "notebooks" else DOCS / folder
    pages = {p.stem for p in root.iterdir() if not p.name.startswith(".")} - {"index"}
    assert pages
    index = (root / "index.md").read_text(encoding="utf-8")
    if folder == "howto":
        assert pages <= conf._toctree_entries(index)
    else:
        assert ":glob:\n" in index and "\n*\n```" in index


def test_the_howtos_the_site_promises():
    howto = {p.stem for p in (DOCS / "howto").glob("*.md")}
    assert {"add_index", "add_allocator", "add_layout", "add_xdsm_box"} <= howto


def _api_listed() -> set[str]:
    return set(re.findall(r"^ {3}(\w+)$", (DOCS / "api" / "index.md").read_text(encoding="utf-8"), re.M))


def test_every_public_name_has_its_api_page():
    """Each name of ``ftsizing.__all__`` is in one of the API page's autosummary groups."""
    assert set(ftsizing.__all__) - _api_listed() == set()
    assert conf.unlisted_public_names((DOCS / "api" / "index.md").read_text(encoding="utf-8")) == []


def test_a_public_name_no_group_lists_is_still_shown(monkeypatch):
    monkeypatch.setattr(conf.ftsizing, "__all__", [*ftsizing.__all__, "planted_name"])
    text = (DOCS / "api" / "index.md").read_text(encoding="utf-8")
    assert conf.unlisted_public_names(text) == ["planted_name"]
    source = [text]
    conf._fill_unlisted(None, "api/index", source)
    assert "   planted_name" in source[0]


def _figure_functions() -> set[str]:
    """Every public figure-drawing function of ``ftsizing.plots`` (not the savers and helpers)."""
    from ftsizing.plots import conditions, evaluation, mdao, sizing

    names = set()
    for module in (conditions, evaluation, mdao, sizing):
        for name in module.__all__:
            func = getattr(module, name)
            if not inspect.isfunction(func) or name.startswith("save") or name in HELPERS:
                continue
            names.add(name)
    return names


#: Public functions of the plot modules that draw no figure of their own.
HELPERS = {"residual_floor", "grouped_kmax_bars", "figure_builders", "k_text", "spec_name"}


def test_the_gallery_draws_every_figure_kind():
    gallery = (DOCS / "gallery" / "index.md").read_text(encoding="utf-8")
    drawn = set(re.findall(r"show\((\w+)\(", gallery))
    assert _figure_functions() - drawn == set()
    assert {"kmax_bars", "afms_hulls", "convergence", "doe_scatter"} <= _figure_functions()
    assert 'method="exact"' in gallery and 'method="paper"' in gallery  # both coverage figures


def test_absolute_values_in_docstrings_are_text():
    lines = [
        "Sum of |δ_i| and ||Bu - v||, with ``|a|`` and :math:`|b|` kept.",
        ".. math::",
        "",
        "    d = |ξᵀ b| Δ",
        "after the block |y|",
        "| a grid | row |",
    ]
    out = conf.escape_docstring_bars(lines)
    assert out[0] == r"Sum of \|δ_i\| and \|\|Bu - v\|\|, with ``|a|`` and :math:`|b|` kept."
    assert out[1:4] == lines[1:4]  # the math block as written
    assert out[4] == r"after the block \|y\|"
    assert out[5] == lines[5]


def test_placeholders_in_headings_stay_text():
    text = "### assessment-<scenario>.json\n```\n# <not> a heading\n```\nbody <b>\n"
    assert conf.escape_heading_placeholders(text) == (
        "### assessment-\\<scenario\\>.json\n```\n# <not> a heading\n```\nbody <b>\n"
    )


def test_markup_filter_lists_module_docstrings_only():
    """Module docstrings' markup problems are listed; the public API's and the pages' are not."""
    import logging

    markup = conf.ModuleDocstringMarkup(Path("/dev/null"))

    def record(location):
        rec = logging.LogRecord("sphinx", logging.WARNING, "", 0, "Malformed table.", None, None)
        rec.location, rec.type = location, "docutils"
        return rec

    module = "src/ftsizing/mdao/__init__.py:docstring of ftsizing.mdao:15"
    public = "src/ftsizing/sizing/problem.py:docstring of ftsizing.sizing.problem.size_case:6"
    page = "docs/howto/add_index.md:12"
    assert markup.filter(record(module)) is False
    assert markup.filter(record(public)) is True
    assert markup.filter(record(page)) is True
    assert len(markup.found) == 1


def test_the_build_is_checked_by_ci_and_not_committed():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert re.search(r"sphinx-build -W .*-b html docs docs/_build/html", ci)
    ignored = (ROOT / ".gitignore").read_text(encoding="utf-8").splitlines()
    assert "docs/_build/" in ignored and "docs/api/generated/" in ignored


def test_the_internal_link_check_catches_planted_breaks(tmp_path):
    """A missing page and a missing anchor are reported; links that resolve, external ones and
    docutils' own problem markers are not."""
    (tmp_path / "api").mkdir()
    (tmp_path / "api" / "x.html").write_text('<h1 id="top">x</h1><a href="#top">ok</a>')
    (tmp_path / "index.html").write_text(
        '<p id="here"></p>'
        '<a href="api/x.html#top">ok</a> <a href="#here">ok</a> <a href="https://example.org/a.html">out</a>'
        '<a href="api/x.html#gone">anchor</a> <a href="missing.html">page</a>'
        '<a href="#id2"><span class="problematic" id="id1">[1]_</span></a>'
    )
    assert conf.broken_internal_links(tmp_path) == ["index.html: api/x.html#gone", "index.html: missing.html"]
