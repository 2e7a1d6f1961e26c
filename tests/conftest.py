"""Shared fixtures: the bundled models, loaded once per session."""

import matplotlib
import pytest

matplotlib.use("Agg")

import ftsizing as fts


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
