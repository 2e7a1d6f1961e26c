"""Analytic partials of the FAST-UAV multirotor block against central finite differences.

The designs: FAST-UAV's DJI M600 MDO output (``problem_outputs_DJI_M600_mdo.xml`` of
``fastuav==0.2.0b0``; its arm length, takeoff thrust and torque and MTOW, as inputs here)
with the M600's PNPNPN spins (every loss index 0) and with PPNNPN (four sizable losses),
and seeded random perturbations of it. No FAST-UAV needed.

The reference is central differences: the block cannot be complex-stepped (the index
runs compiled real kernels and an LP), and its outputs are smooth enough at these
designs for a relative step of 1e-6.
"""

import numpy as np
import openmdao.api as om
import pytest

from ftsizing.plugin.fastuav import (
    ALPHA,
    FT,
    MultirotorHoverRotorLoss,
    multirotor_hover_effectiveness,
    multirotor_hover_effectiveness_derivatives,
    spins_from_pattern,
)
from ftsizing.plugin.fastuav.names import ARMS_LENGTH, MTOW
from ftsizing.plugin.fastuav.names import LIFT_THRUST as THRUST_TO
from ftsizing.plugin.fastuav.names import LIFT_TORQUE as TORQUE_TO

#: FAST-UAV's M600 MDO design (problem_outputs_DJI_M600_mdo.xml)
M600 = {
    ARMS_LENGTH: 0.4887291312330075,
    THRUST_TO: 49.65991654319369,
    TORQUE_TO: 1.2447073823389894,
    MTOW: 15.423052396301784,
}
WRT = (ARMS_LENGTH, THRUST_TO, TORQUE_TO, MTOW, ALPHA)
SMOOTH = (
    "reference_index",
    "required_index",
    "rotor_loss:index",
    "rotor_loss:margin",
    "rotor_loss:margin_ratio",
    "margin_ratio:sizable_min",
    "thrust_weight_ratio",
    "thrust_scale:required",
    "propeller:thrust:required",
    "thrust_weight_ratio:required",
)


def _problem(pattern, design=M600, alpha=0.25, index="exact", arms=None):
    n = len(pattern)
    prob = om.Problem(reports=False)
    prob.model.add_subsystem(
        "rl", MultirotorHoverRotorLoss(spin_pattern=pattern, index=index), promotes=["*"]
    )
    prob.setup()
    prob.set_val("data:geometry:arms:number", float(arms or n))
    prob.set_val("data:propulsion:multirotor:propeller:number", float(n))
    for name, value in design.items():
        prob.set_val(name, value)
    prob.set_val(ALPHA, alpha)
    prob.run_model()
    return prob


def _check(prob, step=1e-6):
    """check_partials (compact, central FD): every sub-Jacobian within 1e-5 relative.

    Relative to the larger of the FD derivative and 1 % of the output's own scale over the
    input's (max(|output|, 1) / |input|), so that derivatives that are 0 (an index
    identically 0) are compared on their outputs' scale, not on FD noise.
    """
    data = prob.check_partials(
        method="fd", form="central", step=step, step_calc="rel_avg", compact_print=True, out_stream=None
    )["rl"]
    checked = set()
    for (of, wrt), d in data.items():
        name = of.removeprefix(f"{FT}:")
        if "J_fwd" not in d:  # not declared: a piecewise-constant output, or a count input
            if name != "driving_rotor":  # a tie of mirror rotors (2 and 3) flips it under a step
                np.testing.assert_array_equal(d["J_fd"], 0.0, err_msg=f"{name} / {wrt}")
            continue
        scale = max(np.abs(prob.get_val(of)).max(), 1.0) / abs(prob.get_val(wrt)[0])
        ref = max(np.abs(d["J_fd"]).max(), 1e-2 * scale)
        np.testing.assert_allclose(d["J_fwd"], d["J_fd"], rtol=0, atol=1e-5 * ref, err_msg=f"{name} / {wrt}")
        checked.add(name)
    assert checked == set(SMOOTH)
    return data


def _value(prob, name):
    return prob.get_val(f"{FT}:{name}")


def test_m600_pnpnpn_partials_and_zero_indices():
    """The M600 as it flies: every loss index is 0 (u0 on the boundary); its gradient is 0."""
    prob = _problem("PNPNPN")
    data = _check(prob)
    assert np.abs(_value(prob, "rotor_loss:index")).max() < 1e-12
    assert _value(prob, "sizable_count")[0] == 0
    for wrt in WRT[:4]:
        # an index that stays 0 along every design input: gradient 0 (exactly, where the
        # index is exactly 0; at rounding level where the kernel returns ~1e-16)
        np.testing.assert_allclose(data[f"{FT}:rotor_loss:index", wrt]["J_fwd"], 0.0, atol=1e-13)
        np.testing.assert_array_equal(data[f"{FT}:thrust_scale:required", wrt]["J_fwd"], 0.0)
        # the margins then move with the reference only: −α dρ_ref
        np.testing.assert_allclose(
            data[f"{FT}:rotor_loss:margin", wrt]["J_fwd"][:, 0],
            -0.25 * data[f"{FT}:reference_index", wrt]["J_fwd"][0, 0],
            rtol=1e-12,
            atol=1e-13,
        )


def test_m600_ppnnpn_partials_with_sizable_losses():
    prob = _problem("PPNNPN")
    _check(prob)
    np.testing.assert_array_equal(_value(prob, "rotor_loss:sizable"), [1, 1, 1, 1, 0, 0])
    assert _value(prob, "thrust_scale:required")[0] > 0


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
@pytest.mark.parametrize("pattern", ["PPNNPN", "PNPNPNPN", "PPNNPPNN"])
def test_random_perturbed_designs(pattern, seed):
    """FAST-UAV's M600 design, every input scaled by 0.6-1.6 (T/W 1.4 to 3.7), α 0.1-0.6."""
    rng = np.random.default_rng(seed)
    design = {name: value * rng.uniform(0.6, 1.6) for name, value in M600.items()}
    prob = _problem(pattern, design=design, alpha=rng.uniform(0.1, 0.6))
    _check(prob)


@pytest.mark.parametrize("index", ["exact", "xacai"])
@pytest.mark.parametrize("pattern", ["PNPNPN", "PPNNPN"])
def test_coaxial_design_partials(pattern, index):
    """Coaxial pairs (3 arms, 6 rotors) share their positions; PPNNPN's first pair spins
    the same way: two parallel columns, where XACAI's own gradient is not defined."""
    prob = _problem(pattern, arms=3, index=index, design={**M600, THRUST_TO: 80.0})
    _check(prob)


@pytest.mark.parametrize(
    "pattern, mtow, outside",
    [
        ("PPNNPN", M600[MTOW], [4, 5]),
        ("PPNNPN", 20.0, [1, 2, 4, 5]),
        ("PPNNPN", 32.0, [0, 1, 2, 3, 4, 5]),
        ("PNPNPNPN", 32.0, [0, 1, 2, 3, 4, 5, 6, 7]),
    ],
)
def test_xacai_option_partials(pattern, mtow, outside):
    """Where u0 is outside, XACAI is Du's sign rule (≤ 0, not a distance) and its own
    gradient is used (0 where its value is 0); at 32 kg the healthy PPNNPN cannot hover
    either (T/W 0.95: ρ_ref < 0)."""
    prob = _problem(pattern, index="xacai", design={**M600, MTOW: mtow})
    _check(prob)
    np.testing.assert_array_equal(np.flatnonzero(_value(prob, "rotor_loss:index") <= 0), outside)
    assert (_value(prob, "reference_index")[0] < 0) == (mtow == 32.0 and pattern == "PPNNPN")


def test_tied_smallest_margin_takes_the_first_rotor_and_ties_move_together():
    """PPNNPN: rotors 2 and 3 are mirror images, their margins tie at the minimum.

    The block reports rotor 2's gradient (the first of the tie); rotor 3's is the same,
    and so are one-sided differences on both sides, for every input (all keep the mirror).
    """
    prob = _problem("PPNNPN")
    ratio = _value(prob, "rotor_loss:margin_ratio").copy()
    assert ratio[1] == pytest.approx(ratio[2], rel=1e-12) and np.argmin(ratio[:4]) in (1, 2)
    assert int(_value(prob, "driving_rotor")[0]) in (2, 3)
    J = prob.compute_totals(
        of=[f"{FT}:rotor_loss:margin_ratio", f"{FT}:margin_ratio:sizable_min"], wrt=list(WRT)
    )
    for wrt in WRT:
        rows = J[f"{FT}:rotor_loss:margin_ratio", wrt][:, 0]
        assert rows[1] == pytest.approx(rows[2], rel=1e-9, abs=1e-12)
        assert J[f"{FT}:margin_ratio:sizable_min", wrt][0, 0] == rows[1]
        x = prob.get_val(wrt)[0]
        h = 1e-6 * x
        slopes = []
        for sign in (1.0, -1.0):
            prob.set_val(wrt, x + sign * h)
            prob.run_model()
            slopes.append(sign * (_value(prob, "margin_ratio:sizable_min")[0] - ratio[1:3].min()) / h)
        prob.set_val(wrt, x)
        prob.run_model()
        np.testing.assert_allclose(slopes, rows[1], rtol=1e-4, atol=1e-9)


def test_thrust_scale_is_the_implicit_function_of_the_root():
    """dk*/dθ by the implicit-function theorem against re-solving the root (the slow way)."""
    prob = _problem("PPNNPN")
    k = _value(prob, "thrust_scale:required")[0]
    of = [f"{FT}:thrust_scale:required", f"{FT}:thrust_weight_ratio:required"]
    J = prob.compute_totals(of=of, wrt=list(WRT))
    # The index is homogeneous of degree 1 in (thrust limits, weight) at a fixed torque
    # ratio Q/T: scaling T, Q and the MTOW together leaves k* unchanged (Euler's identity),
    # and the required T/W does not depend on the MTOW.
    euler = sum(M600[x] * J[of[0], x][0, 0] for x in (THRUST_TO, TORQUE_TO, MTOW))
    assert abs(euler) < 1e-9 * k
    assert abs(J[of[1], MTOW][0, 0]) < 1e-9 * k / M600[MTOW]
    # re-solving the root at a finite step along each input (second-order central difference)
    for wrt in WRT:
        x = prob.get_val(wrt)[0]
        h = 1e-3 * x
        roots = []
        for sign in (1.0, -1.0):
            prob.set_val(wrt, x + sign * h)
            prob.run_model()
            roots.append(_value(prob, "thrust_scale:required")[0])
        prob.set_val(wrt, x)
        prob.run_model()
        assert J[of[0], wrt][0, 0] == pytest.approx((roots[0] - roots[1]) / (2 * h), rel=1e-4, abs=1e-9)


def test_effectiveness_derivatives_are_exact():
    spins = spins_from_pattern("PPNNPN")
    d_arm, d_ratio = multirotor_hover_effectiveness_derivatives(n_arms=6, spins=spins)

    def Bl(arm, ratio):
        return multirotor_hover_effectiveness(
            arm_length=arm, n_arms=6, thrust=40.0, torque_ratio=ratio, spins=spins, mass=15.0
        )[0]

    np.testing.assert_allclose((Bl(0.5 + 1e-3, 0.02) - Bl(0.5, 0.02)) / 1e-3, d_arm, atol=1e-10)
    np.testing.assert_allclose((Bl(0.5, 0.02 + 1e-3) - Bl(0.5, 0.02)) / 1e-3, d_ratio, atol=1e-10)
    np.testing.assert_array_equal(d_ratio[3], spins)


def test_single_loss_index_gradients_match_differences_of_the_exact_index():
    """The helper's gradients, lifted on the full arrays, entry by entry.

    On Du's PPNNPN hexacopter with its entries perturbed at random: the mirror symmetry
    broken, no tie of active facets, so the index is differentiable in each entry (at the
    symmetric model a single entry splits the tied facets: a kink, see the tie test above).
    """
    import ftsizing as fts
    from ftsizing.controllability.exact_index import exact_index
    from ftsizing.mdao.disciplines.margins import single_loss_index_gradients

    h = fts.load_vehicle("hexacopter_ppnnpn")
    rng = np.random.default_rng(7)
    Bl = h.Bl * rng.uniform(0.9, 1.1, h.Bl.shape)
    lower, upper, u0 = h.lower, h.upper * rng.uniform(0.9, 1.1, 6), h.u0
    ref, losses = single_loss_index_gradients(Bl, lower, upper, u0)
    assert len(losses) == 6 and all(np.all(g.upper[j] == 0) for j, g in enumerate(losses))

    def rho(j, Bl, upper, u0):
        cols = np.arange(6) if j is None else np.delete(np.arange(6), j)
        return exact_index(Bl[:, cols], None, lower[cols], upper[cols], u0, rtol=0.0).value

    for j, g in [(None, ref), *enumerate(losses)]:
        assert g.value == pytest.approx(rho(j, Bl, upper, u0), rel=1e-12)
        for name, x, grad in (("Bl", Bl, g.Bl), ("upper", upper, g.upper), ("u0", u0, g.u0)):
            for idx in np.ndindex(x.shape):
                step = 1e-6 * max(1.0, abs(x[idx]))
                args = {"Bl": Bl, "upper": upper, "u0": u0}
                diffs = []
                for sign in (1.0, -1.0):
                    y = x.copy()
                    y[idx] += sign * step
                    diffs.append(rho(j, **{**args, name: y}))
                fd = (diffs[0] - diffs[1]) / (2 * step)
                assert grad[idx] == pytest.approx(fd, rel=1e-5, abs=1e-7), (j, name, idx)
