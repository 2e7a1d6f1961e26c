"""Packaging: one version, the type-hint marker shipped, deprecated names that warn."""

import importlib.metadata
import warnings
from pathlib import Path

import pytest

import ftsizing
from ftsizing.model import scenario

ROOT = Path(__file__).resolve().parents[1]


def test_one_version():
    """The installed distribution reports the package's own ``__version__``."""
    assert importlib.metadata.version("ftsizing") == ftsizing.__version__


def test_pyproject_reads_the_version_from_the_package():
    """pyproject.toml holds no version of its own: setuptools reads ``ftsizing.__version__``."""
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "version" not in project["project"]
    assert "version" in project["project"]["dynamic"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "ftsizing.__version__"}


def test_type_hints_are_shipped():
    """``py.typed`` (PEP 561) sits in the package and is listed as package data."""
    import tomllib

    assert (Path(ftsizing.__file__).parent / "py.typed").is_file()
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    assert "py.typed" in data["ftsizing"]


@pytest.mark.parametrize(
    ("module", "path"),
    [(ftsizing, "ftsizing.Study"), (scenario, "ftsizing.model.scenario.Study")],
)
def test_study_is_deprecated_for_scenario(module, path):
    """``Study`` still gives the scenario class, with a warning naming its replacement."""
    with pytest.warns(DeprecationWarning, match=rf"{path} is deprecated: use .*Scenario"):
        cls = module.Study
    assert cls is scenario.Scenario


def test_loading_a_scenario_does_not_warn():
    """The package itself uses no deprecated name: loading a scenario raises no warning of ours."""
    with warnings.catch_warnings():
        warnings.filterwarnings("error", message="ftsizing", category=DeprecationWarning)
        study = ftsizing.load_scenario("paper_lock_in_place")
    assert isinstance(study, ftsizing.Scenario)
    assert "Study" not in ftsizing.__all__


def unannotated(func) -> list[str]:
    """The parameters (and ``return``) of ``func``'s signature that carry no type hint.

    Parameters
    ----------
    func : callable

    Returns
    -------
    list of str
    """
    import inspect

    sig = inspect.signature(func)
    missing = [n for n, p in sig.parameters.items() if n not in ("self", "cls") and p.annotation is p.empty]
    return missing + (["return"] if sig.return_annotation is sig.empty else [])


def test_public_signatures_are_annotated():
    """Every function and public method of ``ftsizing.__all__`` has type hints (py.typed promises them)."""
    from test_docstrings import PUBLIC

    assert {name: miss for name, func in PUBLIC if (miss := unannotated(func))} == {}


def test_the_annotation_check_catches_a_planted_gap():
    def planted(a: int, b, *, c=1) -> int:
        return a

    def complete(a: int) -> None:
        del a

    assert unannotated(planted) == ["b", "c"]
    assert unannotated(complete) == []


def _listed_and_actual_packages():
    import tomllib

    root = Path(__file__).resolve().parents[1]
    listed = set(
        tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]["packages"]
    )
    src = root / "src"
    actual = {".".join(p.parent.relative_to(src).parts) for p in (src / "ftsizing").rglob("__init__.py")}
    data = {"ftsizing._models", "ftsizing._scenarios"}  # mapped from models/ and scenarios/
    return listed - data, actual - data


def test_every_subpackage_is_in_the_wheel():
    """pyproject lists the packages by name: a subpackage left out would be missing from a wheel."""
    listed, actual = _listed_and_actual_packages()
    assert sorted(actual - listed) == [] and sorted(listed - actual) == []
