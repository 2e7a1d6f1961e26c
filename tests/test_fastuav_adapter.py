"""The FAST-UAV multirotor adapter's numerics (no FAST-UAV needed): ISA, eqs 34-36, margins, thrust."""

import re

import numpy as np
import openmdao.api as om
import pytest

import ftsizing as fts
from ftsizing.io.errors import InputError
from ftsizing.model.physics.atmosphere import isa_air_density
from ftsizing.plugin.fastuav import (
    FT,
    IsaAirDensity,
    MultirotorFaultTolerance,
    multirotor_hover_effectiveness,
    rotor_loss_margins,
    spins_from_pattern,
)

# Du et al. (JGCD 2015) hexacopter, its published ACAI after single-rotor losses (PPNNPN)
DU_PPNNPN_LOST = [0.7221, 0.4510, 0.4510, 0.7221]


def test_isa_density_matches_the_standard_atmosphere_table():
    # ICAO standard atmosphere by geopotential height: 1.2250 kg/m³ at sea level, 0.36392 at the
    # tropopause (11 km), and 0.73612 at 5 km
    assert isa_air_density(0.0) == pytest.approx(1.2250, abs=1e-4)
    assert isa_air_density(5000.0) == pytest.approx(0.73612, abs=1e-5)
    assert isa_air_density(11000.0) == pytest.approx(0.36392, abs=1e-5)
    # a hot day changes the temperature only: rho scales with 288.15 / (288.15 + 15)
    assert isa_air_density(0.0, 15.0) == pytest.approx(isa_air_density(0.0) * 288.15 / 303.15, rel=1e-12)


def test_isa_component_partials_are_exact():
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("isa", IsaAirDensity(), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    prob.set_val("mission:sizing:main_route:takeoff:altitude", 1200.0)
    prob.set_val("mission:sizing:dISA", 10.0)
    prob.run_model()
    data = prob.check_partials(method="cs", out_stream=None)
    for (of, wrt), d in data["isa"].items():
        np.testing.assert_allclose(d["J_fwd"], d["J_fd"], rtol=1e-10, err_msg=f"{of} / {wrt}")


@pytest.mark.parametrize("tag", ["pnpnpn", "ppnnpn"])
def test_effectiveness_is_du_hexacopter_model(tag):
    """Eqs 34-36 from arm, thrust and torque ratio give models/hexacopter_*.yaml (Du's script)."""
    h = fts.load_vehicle(f"hexacopter_{tag}")
    Bl, lower, upper, _ = multirotor_hover_effectiveness(
        arm_length=0.275, n_arms=6, thrust=6.125, torque_ratio=0.1, spins=spins_from_pattern(tag), mass=h.mass
    )
    np.testing.assert_allclose(Bl, h.Bl, atol=1e-12)
    np.testing.assert_array_equal(lower, h.lower)
    np.testing.assert_array_equal(upper, h.upper)


def _du(tag):
    h = fts.load_vehicle(f"hexacopter_{tag}")
    return h.Bl, h.upper, h.u0


def test_pnpnpn_tolerates_no_single_rotor_loss_at_any_thrust():
    Bl, upper, u0 = _du("pnpnpn")
    res = rotor_loss_margins(Bl, upper, u0, alpha=0.25, k_cap=10.0)
    np.testing.assert_array_equal(res["index"], 0.0)  # Du et al.: ACAI 0 after any loss
    assert not res["sizable"].any() and np.isnan(res["k_required"]) and res["driver"] == -1


def test_ppnnpn_losses_are_du_values_and_rotors_5_6_never_pass():
    Bl, upper, u0 = _du("ppnnpn")
    res = rotor_loss_margins(Bl, upper, u0, alpha=0.25, k_cap=10.0)
    np.testing.assert_allclose(res["index"][:4], DU_PPNNPN_LOST, atol=1e-4)
    assert (res["index"][4:] <= 0.0).all()
    np.testing.assert_array_equal(res["sizable"], [True, True, True, True, False, False])
    np.testing.assert_allclose(res["margin"], res["index"] - 0.25 * res["reference"], rtol=1e-12)


def _worst(Bl, upper, u0, alpha, sizable, k):
    ref = fts.acai(Bl, 0 * upper, k * upper, u0).value
    keep = ~np.eye(Bl.shape[1], dtype=bool)
    rho = np.array([fts.acai(Bl[:, j], 0 * upper[j], k * upper[j], u0).value for j in keep])
    return (rho - alpha * ref)[sizable].min()


@pytest.mark.parametrize("pattern, alpha", [("PPNNPN", 0.25), ("PNPNPNPN", 0.5), ("PPNNPPNN", 0.25)])
def test_required_thrust_scale_is_the_first_passing_scale(pattern, alpha):
    """Cross-check against a dense scan with the other index (ACAI of Du et al.).

    ACAI and the exact index agree in sign everywhere and in value with u0 inside the
    attainable set; the scan starts just above T/W = 1, where ACAI's outside value (Du's
    sign rule, not a distance) is exactly 0 while the failed vehicle cannot hover.
    """
    spins = spins_from_pattern(pattern)
    Bl, _, upper, u0 = multirotor_hover_effectiveness(
        arm_length=0.49,
        n_arms=spins.size,
        thrust=300.0 / spins.size,
        torque_ratio=0.025,
        spins=spins,
        mass=15.4,
    )
    res = rotor_loss_margins(Bl, upper, u0, alpha=alpha)
    k = res["k_required"]
    sizable = res["sizable"]
    assert sizable.any()
    assert _worst(Bl, upper, u0, alpha, sizable, k * (1 + 1e-6)) >= -1e-9
    exact = rotor_loss_margins(Bl, k * upper, u0, alpha=alpha, index="exact")  # the other index
    assert exact["margin"][sizable].min() == pytest.approx(0.0, abs=1e-8 * exact["reference"])
    scan = np.linspace(-u0[0] / upper.sum() * (1 + 1e-3), k * (1 - 1e-4), 400)
    assert all(_worst(Bl, upper, u0, alpha, sizable, s) < 0 for s in scan)


def test_octocopter_every_single_loss_is_sizable():
    spins = spins_from_pattern("PNPNPNPN")
    Bl, _, upper, u0 = multirotor_hover_effectiveness(
        arm_length=0.49, n_arms=8, thrust=37.5, torque_ratio=0.025, spins=spins, mass=15.4
    )
    res = rotor_loss_margins(Bl, upper, u0, alpha=0.5)
    assert res["sizable"].all() and res["k_required"] > 1.0


def test_bad_spin_pattern_is_named():
    with pytest.raises(InputError, match="one letter P or N"):
        spins_from_pattern("PNX")


def _group(pattern="PPNNPN", **values):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("ft", MultirotorFaultTolerance(spin_pattern=pattern), promotes=["*"])
    prob.setup()
    defaults = {
        "data:geometry:arms:length": 0.489,
        "data:geometry:arms:number": 6.0,
        "data:propulsion:multirotor:propeller:number": 6.0,
        "data:propulsion:multirotor:propeller:thrust:takeoff": 49.66,
        "data:propulsion:multirotor:propeller:torque:takeoff": 1.245,
        "data:weight:mtow": 15.42,
    }
    for name, value in {**defaults, **values}.items():
        prob.set_val(name, value)
    return prob


def test_group_outputs_are_consistent_and_finite():
    prob = _group()
    prob.run_model()
    get = prob.get_val
    assert get(f"{FT}:case_count")[0] == 6 and get(f"{FT}:tolerated_count")[0] == 4
    assert get(f"{FT}:sizable_count")[0] == 4
    tw = get(f"{FT}:thrust_weight_ratio")[0]
    assert tw == pytest.approx(6 * 49.66 / (15.42 * 9.80665), rel=1e-12)
    k = get(f"{FT}:thrust_scale:required")[0]
    assert get(f"{FT}:thrust_weight_ratio:required")[0] == pytest.approx(k * tw, rel=1e-12)
    assert get(f"{FT}:propeller:thrust:required")[0] == pytest.approx(k * 49.66, rel=1e-12)
    assert get(f"{FT}:air_density")[0] == pytest.approx(1.225, abs=1e-4)
    margins = get(f"{FT}:rotor_loss:margin")
    assert get(f"{FT}:margin_ratio:sizable_min")[0] == pytest.approx(
        margins[:4].min() / get(f"{FT}:reference_index")[0], rel=1e-12
    )


def test_analytic_partials_give_finite_totals():
    prob = _group()
    prob.run_model()
    J = prob.compute_totals(
        of=[f"{FT}:margin_ratio:sizable_min", f"{FT}:thrust_weight_ratio:required"],
        wrt=["data:propulsion:multirotor:propeller:thrust:takeoff", "data:weight:mtow"],
    )
    assert all(np.isfinite(v).all() for v in J.values())
    # more thrust per rotor (same weight): more authority left after a loss
    assert J[f"{FT}:margin_ratio:sizable_min", "data:propulsion:multirotor:propeller:thrust:takeoff"] > 0


def test_rotor_count_mismatch_names_the_option():
    prob = _group(**{"data:propulsion:multirotor:propeller:number": 8.0})
    with pytest.raises(InputError, match="spin_pattern"):
        prob.run_model()


def test_ci_installs_the_fastuav_extra_as_readme_says():
    """CI runs README's test command, which installs [fastuav] so tests/test_fastuav.py runs."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    ci = [line for line in (root / ".ci" / "run").read_text().splitlines() if "pip install" in line]
    assert len(ci) == 1
    extras = re.search(r"'\.\[([\w,]+)\]'", ci[0])
    assert extras and "fastuav" in extras[1].split(",")
    assert ci[0].strip() in (root / "README.md").read_text()


def test_no_hexacopter_spin_pattern_tolerates_every_single_loss():
    """On the M600's geometry at most 4 of 6 losses are sizable (PPNNPN among them), T/W up to 10x."""
    import itertools

    best = {}
    for spins in itertools.product([1.0, -1.0], repeat=5):
        Bl, _, upper, u0 = multirotor_hover_effectiveness(
            arm_length=0.489, n_arms=6, thrust=49.66, torque_ratio=0.025, spins=(1.0, *spins), mass=15.42
        )
        best[(1.0, *spins)] = rotor_loss_margins(Bl, upper, u0, alpha=0.25, k_cap=10.0)["sizable"].sum()
    assert max(best.values()) == 4
    assert best[tuple(spins_from_pattern("PPNNPN"))] == 4 and best[tuple(spins_from_pattern("PNPNPN"))] == 0


def _private_imports(source: str) -> list[str]:
    """Names starting with ``_`` that ``source`` imports from a module (``from m import _x``)."""
    import ast

    return [
        f"{node.module}.{alias.name}"
        for node in ast.walk(ast.parse(source))
        if isinstance(node, ast.ImportFrom)
        for alias in node.names
        if alias.name.startswith("_") and not alias.name.startswith("__")
    ]


def test_the_adapters_import_no_private_name():
    """Every module of the FAST-UAV package uses only the public names of the others."""
    from pathlib import Path

    import ftsizing.plugin.fastuav as package

    modules = sorted(Path(package.__file__).parent.glob("*.py"))
    assert {"names.py", "multirotor.py", "hybrid.py", "control_surfaces.py", "files.py"} <= {
        m.name for m in modules
    }
    found = {m.name: _private_imports(m.read_text(encoding="utf-8")) for m in modules}
    assert not any(found.values()), found


def test_the_private_import_check_catches_a_planted_one():
    planted = "from ftsizing.plugin.fastuav.quadplane import _ARMS, SURFACES\n"
    assert _private_imports(planted) == ["ftsizing.plugin.fastuav.quadplane._ARMS"]
    assert _private_imports("from __future__ import annotations\nimport numpy as np\n") == []
