"""Sphinx configuration of the ftsizing documentation site.

Sphinx rather than MkDocs: ftsizing's users read the SciPy, python-control and FAST-OAD
sites, Sphinx with numpydoc (OpenMDAO's Jupyter Book is Sphinx underneath); the docstrings
are numpydoc, so autosummary and numpydoc render them as those projects render theirs,
doctests and cross-references included; and myst-parser / myst-nb read the existing
Markdown pages and the notebooks unchanged.

Build (warnings are errors; the notebooks are executed and cached unless told otherwise)::

    sphinx-build -W --keep-going -b html docs docs/_build/html
    sphinx-build -W -b linkcheck docs docs/_build/linkcheck   # internal links only
    sphinx-build -W -b html -D nb_execution_mode=off docs docs/_build/html   # as CI (the tests run them)
"""

import logging
import re
import sys
import types
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT / "src"))

import ftsizing  # noqa: E402

# ``python -m ftsizing.cli`` runs the command when its ``__main__`` module is imported; the
# recursive API pages import every module, so that one is marked as a stand-in they skip.
_entry = types.ModuleType("ftsizing.cli.__main__")
_entry.__sphinx_mock__ = True
sys.modules.setdefault("ftsizing.cli.__main__", _entry)

project = "ftsizing"
author = "the ftsizing developers"
copyright = "the ftsizing developers, MIT licence"
version = release = ftsizing.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_nb",
    "sphinx_copybutton",
    "matplotlib.sphinxext.plot_directive",
]

# .rst first: autosummary writes its generated pages with the first suffix, from rst templates.
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"
templates_path = ["_templates"]
exclude_patterns = ["_build", "**.ipynb_checkpoints", "README.md"]

# -- Markdown (MyST) ------------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist", "attrs_inline"]
myst_heading_anchors = 3

# -- Notebooks (myst-nb) --------------------------------------------------------------------
# The tests execute every notebook (tests/test_notebooks.py); a local build executes and caches
# them too, so that the pages show their outputs. CI passes -D nb_execution_mode=off.
nb_execution_mode = "cache"
nb_execution_cache_path = str(DOCS / "_build" / ".jupyter_cache")
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_merge_streams = True

# -- API reference (autosummary + numpydoc) -------------------------------------------------
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_typehints = "none"  # numpydoc's Parameters section carries the types
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_attributes_as_param_list = True

# -- Figures (the gallery's plot directives) ------------------------------------------------
plot_include_source = True
plot_html_show_source_link = False
plot_html_show_formats = False
plot_formats = [("png", 96)]
plot_rcparams = {"figure.dpi": 96}

# -- HTML -----------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"ftsizing {release}"
html_theme_options = {
    "navigation_depth": 2,
    "show_toc_level": 2,
    "header_links_before_dropdown": 8,
    "secondary_sidebar_items": ["page-toc"],
}
html_context = {"default_mode": "light"}
html_show_sourcelink = False
# numpydoc lists a docstring's References as citations; a bibliography entry the text does
# not cite by number is still a reference, not a broken link.
suppress_warnings = ["ref.citation"]

# -- Link check: internal links only --------------------------------------------------------
# The machines that build the site reach no web site; every external link is left to the
# reader. Internal links (pages, anchors, API objects) are checked by the html build with -W.
linkcheck_ignore = [r"^https?://", r"^mailto:"]
linkcheck_anchors = True

# -- New guide pages appear in the user guide without editing index.md ----------------------
#: The marker of guide.md's toctree that lists the guide pages no toctree names.
UNLISTED_MARKER = "<!-- unlisted guide pages -->"
#: The top-level pages whose toctrees place the others: home, user guide, reference.
SECTIONS = ("index", "guide", "reference")
#: Top-level pages the site places itself.
PLACED = {*SECTIONS, "changelog"}


def _toctree_entries(text: str) -> set[str]:
    """The document names the toctrees of a MyST page list (one entry per line)."""
    entries = set()
    for block in re.findall(r"```\{toctree\}\n(.*?)```", text, flags=re.DOTALL):
        for line in block.splitlines():
            line = line.strip()
            if line and not line.startswith(":") and not line.startswith("<!--"):
                entries.add(re.sub(r"^.*<(.+)>$", r"\1", line).removesuffix(".md"))
    return entries


def unlisted_guide_pages() -> list[str]:
    """The top-level Markdown pages of docs/ that no section page's toctree names, sorted."""
    named = set()
    for section in SECTIONS:
        path = DOCS / f"{section}.md"
        if path.is_file():
            named |= _toctree_entries(path.read_text(encoding="utf-8"))
    pages = {p.stem for p in DOCS.glob("*.md")} - PLACED
    return sorted(pages - named)


#: The marker of api/index.md's last autosummary, replaced by the public names no group lists.
UNLISTED_NAMES_MARKER = "<!-- unlisted public names -->"


def unlisted_public_names(api_text: str) -> list[str]:
    """The names of ``ftsizing.__all__`` that api/index.md's autosummary blocks do not list."""
    listed = set(re.findall(r"^ {3}(\w+)$", api_text, flags=re.MULTILINE))
    return sorted(set(ftsizing.__all__) - listed)


#: A placeholder such as ``<scenario>`` in a heading line, outside code spans.
_HEADING_PLACEHOLDER = re.compile(r"(?<![`\\])<(\w+)>(?![`])")


def escape_heading_placeholders(text: str) -> str:
    """Headings with ``<name>`` placeholders, escaped so that MyST reads them as text.

    The guide pages are written to read on GitHub too, where ``## assessment-<scenario>.json``
    is text and its anchor ``#assessment-scenariojson``; MyST would read ``<scenario>`` as an
    HTML tag, drop it from the heading and break the anchor the page links to.
    """
    lines = text.splitlines(keepends=True)
    fence = False
    for i, line in enumerate(lines):
        if line.lstrip().startswith(("```", "~~~")):
            fence = not fence
        elif not fence and re.match(r"#{1,6} ", line):
            lines[i] = _HEADING_PLACEHOLDER.sub(r"\\<\1\\>", line)
    return "".join(lines)


def _fill_unlisted(app, docname, source) -> None:
    source[0] = escape_heading_placeholders(source[0])
    if docname == "guide":
        source[0] = source[0].replace(UNLISTED_MARKER, "\n".join(unlisted_guide_pages()))
    elif docname == "api/index":
        names = unlisted_public_names(source[0])
        source[0] = source[0].replace(UNLISTED_NAMES_MARKER, "\n   ".join(names))


#: The parts of a docstring line where ``|`` is reST syntax: inline literals, roles, references.
_LITERAL = re.compile(r"(``.*?``|:\w+:`[^`]*`|`[^`]*`_{0,2})")


def escape_bars(line: str) -> str:
    """``|δ|`` in a docstring line as text: bars escaped outside literals and roles.

    The docstrings write absolute values and norms as plain text (``|δ|``, ``||Bu - v||``),
    as python-control's do; reST would read ``|δ|`` as a substitution reference.
    """
    parts = _LITERAL.split(line)
    return "".join(p if i % 2 else p.replace("|", "\\|") for i, p in enumerate(parts))


def escape_docstring_bars(lines: list[str]) -> list[str]:
    """Every line of a docstring through :func:`escape_bars`, except literal and math blocks.

    A block is the more-indented lines after a line ending with ``::`` (a literal block or a
    directive such as ``.. math::``); grid-table rows (``| a | b |``, ``+---+``) and line-block
    lines (``| text``) are kept as they are.
    """
    out, block_indent = [], None
    for line in lines:
        stripped = line.lstrip()
        indent = len(line) - len(stripped)
        if block_indent is not None and (not stripped or indent > block_indent):
            out.append(line)
            continue
        block_indent = None
        if stripped.startswith(("| ", "+")) or (stripped.startswith("|") and stripped.rstrip().endswith("|")):
            out.append(line)
        else:
            out.append(escape_bars(line))
        if stripped.endswith("::"):
            block_indent = indent
    return out


def _escape_docstring(app, what, name, obj, options, lines) -> None:
    lines[:] = escape_docstring_bars(lines)


class ModuleDocstringMarkup(logging.Filter):
    """Markup problems of the subpackages' module docstrings: written to a list, not raised.

    The subpackage pages render every module's docstring, which the modules' authors write
    for ``help()`` as much as for the site; a table that reST finds malformed there is listed
    in ``docs/_build/docstring-markup.txt`` (and counted at the end of the build) instead of
    failing it. Everything else stays an error under ``-W``: the site's own pages, the public
    API's docstrings (``ftsizing.__all__``), links, toctrees and imports.
    """

    def __init__(self, path: Path):
        super().__init__()
        self.path = path
        self.found: list[str] = []

    def filter(self, record: logging.LogRecord) -> bool:
        location = str(getattr(record, "location", "") or "")
        kind = getattr(record, "type", None)
        summary = "api/generated/ftsizing." in location and "<autosummary>" in location
        in_module = summary or ("docstring of ftsizing." in location and not _public_docstring(location))
        if kind == "docutils" and in_module and record.levelno >= logging.WARNING:
            self.found.append(f"{location}: {record.getMessage()}")
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.path.write_text("\n".join(self.found) + "\n", encoding="utf-8")
            return False
        return True


def _public_docstring(location: str) -> bool:
    """Whether a warning's location is the docstring of a public name (or one of its methods)."""
    name = location.rsplit("docstring of ", 1)[-1].split(":", 1)[0]
    for public in ftsizing.__all__:
        obj = getattr(ftsizing, public)
        qualified = f"{getattr(obj, '__module__', '')}.{getattr(obj, '__qualname__', public)}"
        if name == qualified or name.startswith(qualified + "."):
            return True
    return False


def _install_markup_filter(app) -> None:
    markup = ModuleDocstringMarkup(Path(app.outdir).parent / "docstring-markup.txt")
    markup.path.unlink(missing_ok=True)
    for handler in logging.getLogger("sphinx").handlers:
        handler.filters.insert(0, markup)
    app.connect("build-finished", lambda app, exc: _report_markup(markup))


def _report_markup(markup: ModuleDocstringMarkup) -> None:
    if markup.found:
        print(f"{len(markup.found)} markup problem(s) in module docstrings: {markup.path}")


#: An internal link of a built page: a relative page, an anchor, or both (no scheme).
_HREF = re.compile(r'href="(?P<page>[^"#:?]*\.html)?(?:#(?P<anchor>[^"]*))?"')
_ID = re.compile(r'\sid="([^"]+)"')


def broken_internal_links(outdir: Path) -> list[str]:
    """Every link of the built site to a page that does not exist or an anchor it lacks.

    Parameters
    ----------
    outdir : Path
        The html build's output folder.

    Returns
    -------
    list of str
        ``"page.html: target"`` per broken link, sorted.
    """
    from urllib.parse import unquote

    pages = {p.resolve(): p for p in outdir.rglob("*.html") if "_static" not in p.parts}
    ids: dict[Path, set[str]] = {}
    broken = set()
    for path in pages:
        text = path.read_text(encoding="utf-8", errors="replace")
        for match in _HREF.finditer(text):
            page, anchor = match["page"], match["anchor"]
            if not page and not anchor:
                continue
            if 'class="problematic"' in text[match.end() : text.find("</a>", match.end())]:
                continue  # docutils' own marker of a markup problem (ModuleDocstringMarkup)
            target = (path.parent / unquote(page)).resolve() if page else path
            if target not in pages:
                broken.add(f"{path.relative_to(outdir.resolve())}: {page}")
                continue
            if anchor:
                if target not in ids:
                    ids[target] = set(_ID.findall(target.read_text(encoding="utf-8", errors="replace")))
                if unquote(anchor) not in ids[target]:
                    broken.add(f"{path.relative_to(outdir.resolve())}: {page or ''}#{anchor}")
    return sorted(broken)


def _check_internal_links(app, exc) -> None:
    """After an html build: each broken internal link is a warning (an error under -W)."""
    if exc is not None or app.builder.format != "html":
        return
    for link in broken_internal_links(Path(app.outdir)):
        logging.getLogger("sphinx.ftsizing").warning("broken internal link: %s", link)


def setup(app) -> None:
    app.connect("build-finished", _check_internal_links)
    app.connect("builder-inited", _install_markup_filter)
    app.connect("source-read", _fill_unlisted)
    # before numpydoc (priority 500) turns its sections into reST
    app.connect("autodoc-process-docstring", _escape_docstring, priority=400)
