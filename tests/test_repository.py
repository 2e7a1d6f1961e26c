"""The repository stands alone, and its documents describe the code as it is.

* Nothing in the sources, tests, benchmarks or documents points outside the repository
  for what a reader needs: no design notes kept elsewhere, no shared folder beside it, no
  tracker issue numbers. (``tools/``, which regenerates bundled data from that folder,
  may name it.)
* Every ``ftsizing <command>`` that README.md and docs/ show exists, with every
  ``--option`` shown beside it; every ``python benchmarks/<script>.py --option`` too;
  every repository path they name exists; and the exit statuses they state for an unmet
  requirement and a failed write are the command's (``cli/main.EXIT_STATUS``).
"""

from __future__ import annotations

import argparse
import ast
import re
from pathlib import Path

import pytest

from ftsizing.cli.main import EXIT_STATUS, build_parser

ROOT = Path(__file__).resolve().parents[1]
#: Where the repository must stand alone.
CHECKED = ("src", "tests", "docs", "benchmarks", "README.md", "CHANGELOG.md")
#: What must not appear there (built from parts, so that this file does not match itself).
OUTSIDE = {
    "design notes kept outside the repository": re.compile(re.escape("DESIGN" + ".md")),
    "the shared folder beside the repository": re.compile(re.escape(".." + "/shared")),
    "a tracker issue number": re.compile(r"\b[Ii]ssues?\s*#?\d+|\(#\d+\)"),
}
#: The documents whose commands, options and paths are checked.
DOCUMENTS = (ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md")))


def _text_files():
    for name in CHECKED:
        path = ROOT / name
        paths = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
        for p in paths:
            if p.suffix in {".py", ".md", ".txt", ".yaml", ".yml", ".toml", ".cfg", ".html"}:
                yield p


def outside_references(text: str) -> list[str]:
    """What in ``text`` points outside the repository: one ``'line N: reason'`` per hit.

    Parameters
    ----------
    text : str
        A file's contents.

    Returns
    -------
    list of str
    """
    found = []
    for number, line in enumerate(text.splitlines(), 1):
        for reason, pattern in OUTSIDE.items():
            if pattern.search(line):
                found.append(f"line {number}: {reason}: {line.strip()[:80]}")
    return found


def test_the_repository_stands_alone():
    found = [
        f"{path.relative_to(ROOT)} {hit}"
        for path in _text_files()
        for hit in outside_references(path.read_text(encoding="utf-8", errors="replace"))
    ]
    assert found == []


@pytest.mark.parametrize(
    "planted",
    [
        "see " + "DESIGN" + ".md, Layout",
        "data in .." + "/shared/data",
        "as " + "issue" + " 13 asks",
        "(" + "issue" + " 11, item 3)",
        "the " + "Issues" + " 10 and 14",
        "fixed in (" + "#" + "42)",
    ],
)
def test_the_check_catches_a_planted_reference(planted):
    assert len(outside_references(f"clean line\n{planted}\n")) == 1


def test_the_check_leaves_ordinary_text_alone():
    ordinary = "an issue with the solver\nmdao.design.MdaoSetup\ncolour #333 in the report\n"
    assert outside_references(ordinary) == []


# -- what the documents say about the command line --------------------------------------


def _subparsers() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


def _options(parser: argparse.ArgumentParser) -> set[str]:
    return {o for a in parser._actions for o in a.option_strings}


def code_spans(text: str) -> list[str]:
    """The code a Markdown text shows: each inline span, and each line of a fenced block.

    Parameters
    ----------
    text : str
        Markdown.

    Returns
    -------
    list of str
    """
    spans, fenced = [], False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            spans.append(line.split(" #")[0])  # a shell comment is prose
        else:
            spans += re.findall(r"`([^`\n]+)`", line)
    return spans


def command_problems(spans: list[str], commands: dict[str, set[str]]) -> list[str]:
    """Commands and options shown in ``spans`` that the ``ftsizing`` parser does not have.

    Parameters
    ----------
    spans : list of str
        Code spans (:func:`code_spans`).
    commands : dict of str to set of str
        Sub-command -> its option strings.

    Returns
    -------
    list of str
        One message per unknown command or option.
    """
    found = []
    for span in spans:
        for match in re.finditer(r"(?<![\w./-])(?<!import )ftsizing\s+([a-z][\w-]*)([^|;&]*)", span):
            command, rest = match[1], match[2]
            if command not in commands:
                found.append(f"unknown command `ftsizing {command}` in `{span}`")
                continue
            for option in re.findall(r"(?<![\w-])--[a-z][\w-]*", rest):
                if option not in commands[command]:
                    found.append(f"`ftsizing {command}` has no option {option} (in `{span}`)")
    return found


def test_documented_commands_and_options_exist():
    commands = {name: _options(p) for name, p in _subparsers().items()}
    found = [
        f"{doc.relative_to(ROOT)}: {p}"
        for doc in DOCUMENTS
        for p in command_problems(code_spans(doc.read_text(encoding="utf-8")), commands)
    ]
    assert found == []


def test_the_command_check_catches_planted_mistakes():
    commands = {name: _options(p) for name, p in _subparsers().items()}
    spans = code_spans("Run `ftsizing size paper_sizing --cases 2` or\n```\nftsizing sizes paper\n```\n")
    assert command_problems(spans, commands) == [
        "`ftsizing size` has no option --cases (in `ftsizing size paper_sizing --cases 2`)",
        "unknown command `ftsizing sizes` in `ftsizing sizes paper`",
    ]
    assert command_problems(["ftsizing size paper_sizing --case 2 --out DIR"], commands) == []


def benchmark_problems(spans: list[str]) -> list[str]:
    """Benchmark scripts, and their options, shown in ``spans`` that do not exist.

    Parameters
    ----------
    spans : list of str
        Code spans (:func:`code_spans`).

    Returns
    -------
    list of str
    """
    found = []
    for span in spans:
        for match in re.finditer(r"(?:benchmarks/)?(bench_\w+)\.py([^|;&]*)", span):
            script = ROOT / "benchmarks" / f"{match[1]}.py"
            if not script.is_file():
                found.append(f"no benchmark {script.name}")
                continue
            source = script.read_text(encoding="utf-8")
            for option in re.findall(r"(?<![\w-])--[a-z][\w-]*", match[2]):
                if f'"{option}"' not in source:
                    found.append(f"{script.name} has no option {option}")
    return found


def test_documented_benchmark_commands_exist():
    found = [
        f"{doc.relative_to(ROOT)}: {p}"
        for doc in DOCUMENTS
        for p in benchmark_problems(code_spans(doc.read_text(encoding="utf-8")))
    ]
    assert found == []
    assert benchmark_problems(["python benchmarks/bench_scale.py --repeat 3 --faster"]) == [
        "bench_scale.py has no option --faster"
    ]
    assert benchmark_problems(["python benchmarks/bench_nothing.py"]) == ["no benchmark bench_nothing.py"]


#: A repository path as the documents write it (FAST-UAV's own ``models/...`` excluded below).
_PATH = re.compile(r"(?<![\w/.-])((?:src/ftsizing|docs|benchmarks|tools|tests|\.ci)/[\w./-]*\w)")


#: What a build writes (the documentation site, gitignored): named, but absent from a checkout.
_BUILT = ("docs/_build",)


def missing_paths(text: str, base: Path) -> list[str]:
    """Repository paths named in ``text`` that exist neither from the root nor from ``base``.

    Parameters
    ----------
    text : str
        A document.
    base : Path
        The document's folder (relative links).

    Returns
    -------
    list of str
    """
    return sorted(
        {
            p
            for p in _PATH.findall(text)
            if not p.startswith(_BUILT) and not (ROOT / p).exists() and not (base / p).exists()
        }
    )


def test_documented_paths_exist():
    found = {
        str(doc.relative_to(ROOT)): missing
        for doc in DOCUMENTS
        if (missing := missing_paths(doc.read_text(encoding="utf-8"), doc.parent))
    }
    assert found == {}
    assert missing_paths("see tests/test_gone.py and docs/outputs.md", ROOT) == ["tests/test_gone.py"]
    assert missing_paths("open docs/_build/html/index.html, not docs/_gone.md", ROOT) == ["docs/_gone.md"]


#: A sentence giving the exit status of an unmet requirement.
_UNMET = re.compile(r"(?:unmet|not met|NO CASE SIZED)[^.]*?exits? (?:with )?status (\d+)")


def unmet_statuses(text: str) -> list[str]:
    """The exit statuses ``text`` gives for an unmet requirement, in order.

    Parameters
    ----------
    text : str
        A document.

    Returns
    -------
    list of str
    """
    return [m[1] for line in text.splitlines() for m in _UNMET.finditer(line)]


def test_documented_exit_statuses_are_the_commands():
    """README and docs give 3 for an unmet requirement, as ``cli/main.EXIT_STATUS`` does."""
    assert "requirement is not met" in EXIT_STATUS[3] and "uncontrollable" in EXIT_STATUS[3]
    assert EXIT_STATUS[4].startswith("an output could not be written")
    stated = {str(d.relative_to(ROOT)): unmet_statuses(d.read_text(encoding="utf-8")) for d in DOCUMENTS}
    assert {doc: s for doc, s in stated.items() if set(s) - {"3"}} == {}
    assert sum(len(s) for s in stated.values()) >= 2  # the check reads real sentences


def test_the_exit_status_check_catches_a_planted_mistake():
    planted = "When none is met the outcome is unmet: `ftsizing run` says so and exits with status 4"
    assert unmet_statuses(planted) == ["4"]


# -- timings belong in docs/performance.md, not in docstrings -----------------------------

#: A measured time or speed-up: ``0.65 s``, ``13 µs``, ``4 ms``, ``10x faster`` (not ``s = 16``).
_TIMING = re.compile(
    r"\b\d+(?:\.\d+)?\s?(?:ms|µs|us|s|seconds?|minutes?)\b(?!\s*[=<>≤≥])"
    r"|\d+(?:\.\d+)?\s?[×x] (?:faster|slower)"
)


def docstring_timings(source: str) -> list[str]:
    """Measured timings in the docstrings of a module's source: one ``'name: text'`` per hit.

    Parameters
    ----------
    source : str
        Python source.

    Returns
    -------
    list of str
    """
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Module | ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            doc = ast.get_docstring(node, clean=False) or ""
            name = getattr(node, "name", "<module>")
            found += [f"{name}: {m[0]}" for m in _TIMING.finditer(doc)]
    return found


def test_docstrings_hold_no_measured_timings():
    """Timings go stale: docs/performance.md keeps them with the command that measures them."""
    found = {
        str(p.relative_to(ROOT)): hits
        for p in sorted((ROOT / "src").rglob("*.py"))
        if (hits := docstring_timings(p.read_text(encoding="utf-8")))
    }
    assert found == {}


def test_the_timing_check_catches_planted_timings():
    planted = '''"""Fast: 0.65 s against 0.26 s, 13 µs a call.

    For s = 16 surfaces.
    """


def f():
    """About 10x faster than before."""
'''
    assert docstring_timings(planted) == [
        "<module>: 0.65 s",
        "<module>: 0.26 s",
        "<module>: 13 µs",
        "f: 10x faster",
    ]
