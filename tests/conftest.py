"""Shared fixtures: the bundled models, loaded once per session."""

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")
# the first xacai in a fresh environment compiles its numba kernel (seconds): no deadlines
settings.register_profile("ftsizing", deadline=None)
settings.load_profile("ftsizing")

import ftsizing as fts  # noqa: E402


@pytest.fixture(scope="session")
def hybrid():
    return fts.load_vehicle("hybrid_fw_vtol")


@pytest.fixture(scope="session")
def fixed_wing():
    return fts.load_vehicle("fixed_wing_ultrastick25e")


@pytest.fixture(scope="session")
def rho_ref(hybrid):
    ref = hybrid.without(["tau1", "tau2", "tau3", "tau4"])
    return fts.xacai(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0).value


def scenario_with(folder, scenario, **sections):
    """Load ``scenario`` (a name or path) with its sections changed, through a file.

    A mapping given for a mapping section is merged into it (one level); any other
    value replaces the section, and None removes it. The copy keeps the file's name,
    so that errors name it as they would the original.
    """
    import yaml

    from ftsizing.io.resources import find_resource

    path = find_resource(scenario, "scenarios")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    for name, value in sections.items():
        if value is None:
            data.pop(name, None)
        elif isinstance(value, dict) and isinstance(data.get(name), dict):
            data[name] = {**data[name], **value}
        else:
            data[name] = value
    copy = folder / path.name
    copy.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return fts.load_scenario(copy)


def few_case_setup(tmp_path_factory, failures):
    """The MDAO set-up of paper_case_study with only ``failures`` (fast enough for partials)."""
    from ftsizing.mdao.design import setup_from_study

    folder = tmp_path_factory.mktemp("scenario")
    return setup_from_study(
        scenario_with(folder, "paper_case_study", failures=failures, name="few_cases", doe=None, outputs=None)
    )
