"""Write models/lilium_class*.yaml: a Lilium-class eVTOL in hover, 36 (or fewer) tilted ducted fans.

The vehicle is a canard-and-wing jet whose electric ducted fans sit in flaps
along both lifting surfaces, as Lilium's does (12 fans on the canard, 24 on
the main wing). In hover the flaps stand vertical and every fan thrusts
upwards. Nothing here is the manufacturer's data; every number is **assumed**,
chosen to be plausible for a 3.2 t eVTOL, and stated in the model's header:

* mass 3175 kg, inertia (Ixx, Iyy, Izz) = (12000, 9000, 20000) kg m²;
* canard fans at x = +3.2 m, 0.5 m apart from |y| = 0.9 m outwards; wing fans at
  x = -1.6 m, 0.5 m apart from |y| = 1.2 m outwards (with 12 canard and 24 wing
  fans, the two rows hold the same moment about the centre of gravity, x = 0);
* each fan's thrust 0 to T_max with thrust-to-weight 1.35 for all the fans together
  (1170 N with 36; the smaller variants, 18 and 24 fans, have larger fans);
* thrust directions: along each row the fans alternate 10° forward and 10° aft
  of vertical (flap angles), and pairs of fans alternate a 5° outward and inward
  cant (exit vanes): this is what gives X and Y authority in hover;
* spin directions alternate fan by fan, mirrored left to right; reactive torque
  about the thrust axis 0.03 N·m per N of thrust.

Column of fan j (per newton of thrust t_j along the unit direction e_j, at
position r_j, spin σ_j, torque ratio k): forces e_j, moments r_j × e_j + σ_j k e_j,
on the six axes X Y Z L M N (z down).

Run: python tools/make_lilium_class.py
"""

import math
from pathlib import Path

MASS, G = 3175.0, 9.81
INERTIA = {"Ixx": 12000.0, "Iyy": 9000.0, "Izz": 20000.0}
THRUST_TO_WEIGHT, K_TORQUE = 1.35, 0.03
X_CANARD, X_WING = 3.2, -1.6
Y0_CANARD, Y0_WING, PITCH_Y = 0.9, 1.2, 0.5
FLAP_TILT, CANT = math.radians(10.0), math.radians(5.0)

#: Variants: fans per side on the canard and on the wing (the full vehicle and two smaller ones).
VARIANTS = {"lilium_class": (6, 12), "lilium_class_24": (4, 8), "lilium_class_18": (3, 6)}


def fans(canard: int, wing: int) -> list[dict]:
    """Name, position, thrust direction and spin of every fan, left side then right, canard first."""
    out = []
    for row, x, y0, count in (("c", X_CANARD, Y0_CANARD, canard), ("w", X_WING, Y0_WING, wing)):
        for side, sy in (("l", -1.0), ("r", 1.0)):
            for i in range(count):
                tilt = FLAP_TILT if i % 2 == 0 else -FLAP_TILT
                cant = CANT if (i // 2) % 2 == 0 else -CANT
                e = (math.tan(tilt), sy * math.tan(cant), -1.0)
                norm = math.sqrt(sum(c * c for c in e))
                spin = (1 if i % 2 == 0 else -1) * (1 if sy > 0 else -1)
                out.append(
                    {
                        "name": f"{row}{side}{i + 1}",
                        "x": x,
                        "y": sy * (y0 + PITCH_Y * i),
                        "e": tuple(c / norm for c in e),
                        "spin": spin,
                    }
                )
    return out


def column(fan: dict) -> dict:
    """The fan's derivatives per newton on X Y Z L M N: e, then r × e + σ k e."""
    ex, ey, ez = fan["e"]
    x, y, z = fan["x"], fan["y"], 0.0
    moment = (y * ez - z * ey, z * ex - x * ez, x * ey - y * ex)
    L, Mm, N = (mo + fan["spin"] * K_TORQUE * c for mo, c in zip(moment, fan["e"]))
    return dict(zip("X Y Z L M N".split(), (ex, ey, ez, L, Mm, N)))


def _hover_A(g: float) -> list[list[float]]:
    A = [[0.0] * 9 for _ in range(9)]
    A[0][7] = -g  # u_dot = -g theta
    A[1][6] = g  # v_dot = g phi
    A[6][3] = A[7][4] = A[8][5] = 1.0  # phi_dot = p, theta_dot = q, psi_dot = r
    return A


def model_text(name: str) -> str:
    canard, wing = VARIANTS[name]
    m = 2 * (canard + wing)
    t_max = round(THRUST_TO_WEIGHT * MASS * G / m, 0)
    lines = [
        f"# Lilium-class eVTOL in hover, {m} tilted ducted fans (written by tools/make_lilium_class.py).",
        "# ASSUMED geometry, not the manufacturer's data (the script's docstring gives every choice):",
        f"# canard fans at x = {X_CANARD} m, wing fans at x = {X_WING} m, 0.5 m apart; flaps tilted",
        f"# +/-10 deg fore/aft, fans canted +/-5 deg sideways; thrust 0-{t_max:g} N each; reactive torque",
        "# 0.03 N m per N, spins alternating; mass 3175 kg. Do not edit the numbers by hand.",
        f"name: {name}",
        f"description: Lilium-class eVTOL, {m} tilted ducted fans, hover, six axes (assumed geometry).",
        "source: assumed geometry of a canard-and-wing ducted-fan eVTOL (tools/make_lilium_class.py)",
        f"mass_kg: {MASS}",
        "inertia_kg_m2: {" + ", ".join(f"{k}: {v}" for k, v in INERTIA.items()) + "}",
        f"flight_condition: {{u_b0_m_s: 0.0, g_m_s2: {G}}}",
        "state_matrix:  # hover: u_dot = -g theta, v_dot = g phi, kinematics",
    ]
    lines += [f"  - {row}" for row in _hover_A(G)]
    lines += [
        "authority_axes: [X, Y, Z, L, M, N]",
        "nominal_effort: {method: weight}   # u0: Z = -m g",
        "effectors:",
    ]
    for fan in fans(canard, wing):
        d = ", ".join(f"{k}: {round(v, 12) + 0.0:.12g}" for k, v in column(fan).items())
        lines.append(
            f"  - {{name: {fan['name']}, kind: rotor, limits_N: [0, {t_max:g}], derivatives: {{{d}}},"
            f" basis: {{x_m: {fan['x']}, y_m: {fan['y']:.3f}, spin: {fan['spin']}}}}}"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    root = Path(__file__).resolve().parents[1] / "models"
    for name in VARIANTS:
        (root / f"{name}.yaml").write_text(model_text(name))
        print(f"wrote models/{name}.yaml")
