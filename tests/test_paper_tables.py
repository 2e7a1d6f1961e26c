"""Sizing paper Tables 3, 4 and 5, and Du et al.'s hexacopters, computed from the models."""

import numpy as np
import pytest

import ftsizing as fts

# Expected verdicts, transcribed from the sizing paper (Pollet et al. 2023).
# Each key is a row label; the value is (fixed-wing, hybrid); None = N/A.
TABLE3 = {
    "ρ1 or ρ2": (True, True),
    "η1 or η2": (True, True),
    "ζ": (False, True),
    "ρ1 & ρ2": (False, True),
    "η1 & η2": (False, True),
    "ρ & η": (True, True),
    "ρ1 & τ": (None, True),
    "ρ2 & τ": (None, True),
}
TABLE4 = {
    "ρ1 or ρ2": (False, True),
    "η1 or η2": (False, True),
    "ζ": (False, False),
    "ρ1 & ρ2": (False, True),
    "η1 & η2": (False, True),
    "ρ & η": (False, True),
    "ρ1 & τ": (None, True),
    "ρ2 & τ": (None, True),
}
VEHICLES = ("fixed_wing_ultrastick25e", "hybrid_fw_vtol")


def _verdicts(scenario):
    table = fts.run_assessment(fts.load_scenario(scenario))
    got = {}
    for row in table:
        key = (row["label"], row["vehicle"])
        got.setdefault(key, []).append(row["controllable"])
    return table, got


@pytest.mark.parametrize(
    "scenario, expected",
    [
        ("paper_loss_of_effectiveness", TABLE3),
        ("paper_lock_in_place", TABLE4),
    ],
)
def test_every_cell(scenario, expected):
    table, got = _verdicts(scenario)
    assert table.meta["k_cap"] == 3 and table.meta["alpha_min"] == 0.25
    for label, cells in expected.items():
        for veh, cell in zip(VEHICLES, cells):
            verdicts = got.get((label, veh))
            if cell is None:
                assert verdicts is None, (label, veh)
            else:
                # a cell "ρ1 or ρ2" holds for each of its failures
                assert verdicts and all(v == cell for v in verdicts), (scenario, label, veh, verdicts)


def test_table5_reference_xacai(rho_ref, fixed_wing):
    assert rho_ref == pytest.approx(1.76, abs=0.01)
    # the hybrid without VTOL rotors is the fixed-wing's effector set
    fw = fts.xacai(fixed_wing.Bl, fixed_wing.Bnl, fixed_wing.lower, fixed_wing.upper, fixed_wing.u0)
    assert fw.value == pytest.approx(rho_ref, rel=1e-12)
    assert {fixed_wing.names[i] for i in fw.binding} == {"rho1", "rho2", "tau_p"}


def test_skipping_degenerate_subsets_changes_the_reference(fixed_wing):
    v = fixed_wing
    skip = fts.xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0, degenerate="skip").value
    assert skip == pytest.approx(2.44, abs=0.01)


def test_table5_requirements(rho_ref):
    for alpha, published in [(1.0, 1.76), (0.75, 1.32), (0.5, 0.88), (0.25, 0.44)]:
        assert alpha * rho_ref == pytest.approx(published, abs=0.01)


def test_rudder_lock_needs_more_than_three(hybrid, rho_ref):
    # Table 4 note (1): a stuck rudder would need factors > 3 on ailerons and VTOL rotors.
    capped = fts.assess(hybrid, "zeta:lock@limits", k_cap=3, alpha_min=0.25, rho_ref=rho_ref)
    assert not capped.controllable and capped.max_xacai < 0.25 * rho_ref
    larger = fts.assess(hybrid, "zeta:lock@limits", k_cap=10, alpha_min=0.25, rho_ref=rho_ref)
    assert larger.controllable


DU_PNPNPN, DU_PPNNPN = 1.4861, 1.1295
DU_PPNNPN_LOST = [0.7221, 0.4510, 0.4510, 0.7221]


def _hex(tag):
    return fts.load_vehicle(f"hexacopter_{tag}")


def _acai_lost(h, i):
    keep = [j for j in range(h.m) if j != i]
    return fts.acai(h.Bl[:, keep], h.lower[keep], h.upper[keep], h.u0).value


def test_du_pnpnpn():
    h = _hex("pnpnpn")
    assert fts.acai(h.Bl, h.lower, h.upper, h.u0).value == pytest.approx(DU_PNPNPN, abs=1e-4)
    for i in range(6):
        assert _acai_lost(h, i) == 0.0
        assert not fts.assess(h, f"f{i + 1}:loss").controllable


def test_du_ppnnpn():
    h = _hex("ppnnpn")
    assert fts.acai(h.Bl, h.lower, h.upper, h.u0).value == pytest.approx(DU_PPNNPN, abs=1e-4)
    for i, expected in enumerate(DU_PPNNPN_LOST):
        assert _acai_lost(h, i) == pytest.approx(expected, abs=1e-4)
        assert fts.assess(h, f"f{i + 1}:loss").controllable
    for i in (4, 5):
        assert _acai_lost(h, i) <= 0.0
        assert not fts.assess(h, f"f{i + 1}:loss").controllable


def test_du_scenario_rows_match_direct_calls():
    table = fts.run_assessment(fts.load_scenario("du2015_hexacopter"))
    rows = {(r["vehicle"], r["failure"]): r for r in table}
    assert rows[("hexacopter_ppnnpn", "f2:loss")]["xacai"] == pytest.approx(0.4510, abs=1e-4)
    assert rows[("hexacopter_pnpnpn", "none")]["controllable"]


def test_fixed_wing_both_elevators_rank_is_full_but_authority_zero(fixed_wing):
    # The paper reports "not full rank" here; with matrix powers (not A**i element-wise)
    # the PBH test finds full rank, and the XACAI is 0 anyway (no pitch authority).
    a = fts.assess(fixed_wing, "eta1:loss, eta2:loss", k_cap=3)
    assert a.rank_full and a.xacai == 0.0 and not a.controllable


def test_locked_surface_effort_enters_u0_prime(hybrid):
    case = fts.FailureCase.parse("rho1:lock@+25deg")
    d = np.radians(25)
    expected = hybrid.u0 - (hybrid.Bl[:, 0] * d + hybrid.Bnl[:, 0] * abs(d))
    np.testing.assert_allclose(case.u0_prime(hybrid), expected)
    assert case.u0_prime(hybrid)[1] == pytest.approx(6.19 * d)  # L: roll to compensate
