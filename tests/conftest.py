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
