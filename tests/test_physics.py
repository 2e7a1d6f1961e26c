"""The one physics: the rotor column of eqs 34-36, rotor positions, the ISA atmosphere,
the calibration's basis built from the rotor column, and the thrust-scale search."""

import math

import numpy as np
import pytest

from ftsizing.mdao.disciplines.calibration import rotor_basis
from ftsizing.model.physics import (
    isa_air_density,
    isa_air_density_partials,
    moments,
    rotor_column,
    rotor_polar_position,
)
from ftsizing.sizing.scale_search import smallest_passing_scale

X, Y, Z, L, M, N = range(6)

# ---------------------------------------------------------------- rotor column
ARM, THRUST, RATIO = 0.25, 10.0, 0.02
#: a "+" quadrotor: front, right, back, left; spins P N P N
QUAD = [((ARM, 0.0), 1.0), ((0.0, ARM), -1.0), ((-ARM, 0.0), 1.0), ((0.0, -ARM), -1.0)]


def test_quadrotor_columns_by_hand():
    """Z = −f, L = −y f, M = x f, N = ω k f for each rotor of a '+' quadrotor."""
    B = np.column_stack([rotor_column("-Z", THRUST, x, y, s, RATIO) for (x, y), s in QUAD])
    f, a, k = THRUST, ARM, RATIO
    by_hand = np.array(
        [
            [0.0, 0.0, 0.0, 0.0],  # X
            [0.0, 0.0, 0.0, 0.0],  # Y
            [-f, -f, -f, -f],  # Z: thrust up, Z down
            [0.0, -a * f, 0.0, a * f],  # L = −y f: the right rotor rolls left
            [a * f, 0.0, -a * f, 0.0],  # M = x f: the front rotor pitches up
            [k * f, -k * f, k * f, -k * f],  # N = ω k f
        ]
    )
    np.testing.assert_array_equal(B, by_hand)
    # hover: all at half thrust, the spins cancel and the weight is held on Z alone
    np.testing.assert_allclose(B @ np.full(4, 0.5), [0, 0, -2 * f, 0, 0, 0], atol=1e-15)


def test_spin_flips_the_reactive_torque_only():
    up = rotor_column("-Z", THRUST, 0.3, -0.2, 1.0, RATIO)
    down = rotor_column("-Z", THRUST, 0.3, -0.2, -1.0, RATIO)
    np.testing.assert_array_equal((up - down)[:5], 0.0)
    assert up[N] == -down[N] == RATIO * THRUST


def test_pusher_column_by_hand():
    """A pusher at (x, y) thrusts along +X: X = f, N = −y f, its reactive torque on L."""
    col = rotor_column("+X", THRUST, -0.4, 0.1, -1.0, RATIO)
    np.testing.assert_array_equal(col, [THRUST, 0.0, 0.0, -RATIO * THRUST, 0.0, -0.1 * THRUST])


def test_rotor_column_is_force_and_r_cross_f():
    """The moments are r × F of the thrust vector (numpy's cross), z included."""
    rng = np.random.default_rng(1)
    for axis, t_hat in (("-Z", (0, 0, -1)), ("+X", (1, 0, 0)), ("+Y", (0, 1, 0)), ("-X", (-1, 0, 0))):
        r = rng.normal(size=3)
        col = rotor_column(axis, THRUST, r[0], r[1], 0.0, RATIO, z=r[2])
        F = THRUST * np.array(t_hat, float)
        np.testing.assert_allclose(col, np.concatenate([F, np.cross(r, F)]), rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose(moments(F, r)[3:], np.cross(r, F), rtol=1e-15, atol=1e-15)


def test_rotor_column_is_complex_step_safe():
    h = 1e-30
    col = rotor_column("-Z", THRUST + 1j * h, ARM, 0.1, 1.0, RATIO)
    np.testing.assert_allclose(col.imag / h, rotor_column("-Z", 1.0, ARM, 0.1, 1.0, RATIO), rtol=1e-15)


@pytest.mark.parametrize("axis", ["Z", "-z", "+W", "--Z", ""])
def test_rotor_column_refuses_an_unknown_thrust_axis(axis):
    with pytest.raises(ValueError, match="thrust axis"):
        rotor_column(axis, THRUST, 0.0, 0.0, 1.0, RATIO)


# ---------------------------------------------------------------- positions
def test_rotor_polar_positions_by_hand():
    assert rotor_polar_position(1.0, 0.0) == (1.0, 0.0)  # the nose
    x, y = rotor_polar_position(2.0, math.pi / 2)  # 90° towards the right
    assert x == pytest.approx(0.0, abs=1e-15) and y == 2.0
    x, y = rotor_polar_position(0.5, math.radians(60.0))
    assert (x, y) == pytest.approx((0.25, 0.5 * math.sqrt(3) / 2), rel=1e-15)
    x, y = rotor_polar_position(1.0, math.radians(-90.0))  # the left
    assert x == pytest.approx(0.0, abs=1e-15) and y == -1.0
    assert type(x) is float


def test_rotor_polar_positions_of_a_hexacopter_array():
    az = 2 * np.pi * np.arange(6) / 6
    x, y = rotor_polar_position(0.489, az)
    np.testing.assert_allclose(np.hypot(x, y), 0.489, rtol=1e-15)
    np.testing.assert_allclose([x[1], y[1]], [0.489 / 2, 0.489 * math.sqrt(3) / 2], rtol=1e-15)


# ---------------------------------------------------------------- atmosphere
@pytest.mark.parametrize(
    ("altitude", "density"),
    # ICAO Doc 7488/3, Table 1 (SI), density at geopotential altitude
    [(0.0, 1.2250), (1000.0, 1.1116), (5000.0, 0.73612), (11000.0, 0.36392)],
)
def test_isa_density_matches_the_icao_table(altitude, density):
    digits = len(f"{density}".split(".")[1])
    assert isa_air_density(altitude) == pytest.approx(density, abs=0.5 * 10.0**-digits)


def test_temperature_offset_changes_the_temperature_not_the_pressure():
    for h in (0.0, 1000.0, 5000.0):
        t = 288.15 - 0.0065 * h
        assert isa_air_density(h, 15.0) * (t + 15.0) == pytest.approx(isa_air_density(h) * t, rel=1e-15)


def test_isa_partials_match_complex_step():
    h, dt = 1234.5, -7.0
    d_h, d_t = isa_air_density_partials(h, dt)
    assert d_h == pytest.approx(np.imag(isa_air_density(h + 1e-30j, dt)) / 1e-30, rel=1e-12)
    assert d_t == pytest.approx(np.imag(isa_air_density(h, dt + 1e-30j)) / 1e-30, rel=1e-12)


# ---------------------------------------------------------------- calibration basis
@pytest.mark.parametrize(
    ("axis", "expected"),
    [
        # f, f·(position coordinate of eq 34-35), f·ω on the reactive axis (eq 36)
        ("Z", lambda f, x, y, w: [0, 0, f, f * y, f * x, f * w]),
        ("X", lambda f, x, y, w: [f, 0, 0, f * w, 0, f * y]),
        ("Y", lambda f, x, y, w: [0, f, 0, 0, f * w, f * x]),
    ],
)
def test_calibration_basis_is_the_rotor_column_turned_positive(axis, expected):
    for x, y, w in ((0.3, -0.7, 1.0), (-1.1, 0.4, -1.0), (0.0, 0.0, 1.0)):
        basis = rotor_basis(axis, 12.5, x, y, w)
        np.testing.assert_array_equal(basis, expected(12.5, x, y, w))
        assert not np.signbit(basis[basis == 0.0]).any()  # no −0.0 from a turned zero


# ---------------------------------------------------------------- thrust-scale search
def test_bisection_finds_the_first_passing_scale_of_a_monotone_margin():
    k, met = smallest_passing_scale(lambda k: k - 1.7, 1.0, 3.0, rtol=1e-9)
    assert met and 1.7 <= k <= 1.7 * (1 + 1e-9)
    assert smallest_passing_scale(lambda k: k - 0.5, 1.0, 3.0) == (1.0, True)
    assert smallest_passing_scale(lambda k: k - 4.0, 1.0, 3.0) == (3.0, False)


def test_grid_and_brent_find_the_first_pass_of_a_margin_that_is_not_monotone():
    """Passing only on (2, 4): bisection from [1, 5] sees k_cap fail; the grid finds 2."""

    def margin(k):
        return (k - 2.0) * (4.0 - k)

    assert smallest_passing_scale(margin, 1.0, 5.0) == (5.0, False)
    k, met = smallest_passing_scale(margin, 1.0, 5.0, grid=16, rtol=1e-12, xtol=1e-12)
    assert met and k == pytest.approx(2.0, abs=3e-12)
    assert smallest_passing_scale(margin, 2.5, 3.5, grid=4) == (2.5, True)
    assert smallest_passing_scale(lambda k: -1.0, 1.0, 5.0, grid=4) == (5.0, False)
