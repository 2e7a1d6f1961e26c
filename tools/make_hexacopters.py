"""Write models/hexacopter_*.yaml from Du et al. (2015)'s parameters.

Du, Quan, Yang, Cai, "Controllability Analysis for Multirotor Helicopter Rotor
Degradation and Failure", JGCD 38(5), 2015: m = 1.535 kg, g = 9.80 m/s², arm
d = 0.275 m, k_mu = 0.1, f_i in [0, 6.125] N, rotor i at azimuth (i-1)·60°,
Bf column [1; -d sin φ_i; d cos φ_i; k_mu w_i] on (T, L, M, N).

ftsizing's axes are X Y Z L M N with z down, so T = -Z: the Z derivative is -1
and u0 = (Z = -m g). ACAI is unchanged by that reflection of one axis.
Run: python tools/make_hexacopters.py
"""

import math
from pathlib import Path

SPINS = {"pnpnpn": (+1, -1, +1, -1, +1, -1), "ppnnpn": (+1, +1, -1, -1, +1, -1)}
M, G, D, K_MU, F_MAX = 1.535, 9.80, 0.275, 0.1, 6.125
# Du et al.'s hexacopter inertia (their published script); it enters only the
# 9-state model used by the rank test, never the ACAI.
IXX, IYY, IZZ = 0.0411, 0.0478, 0.0599


def _hover_A(g: float) -> list[list[float]]:
    A = [[0.0] * 9 for _ in range(9)]
    A[0][7] = -g  # u_dot = -g theta
    A[1][6] = g  # v_dot = g phi
    A[6][3] = A[7][4] = A[8][5] = 1.0  # phi_dot = p, theta_dot = q, psi_dot = r
    return A


def model_text(tag: str) -> str:
    spins = SPINS[tag]
    lines = [
        f"# Hexacopter {tag.upper()} of Du et al., JGCD 38(5), 2015 (written by tools/make_hexacopters.py).",
        f"name: hexacopter_{tag}",
        f"description: Hexacopter, rotor spin pattern {tag.upper()}, hover.",
        "source: Du, Quan, Yang, Cai, JGCD 38(5) 2015, section V",
        f"mass_kg: {M}",
        f"inertia_kg_m2: {{Ixx: {IXX}, Iyy: {IYY}, Izz: {IZZ}}}",
        f"flight_condition: {{u_b0_m_s: 0.0, g_m_s2: {G}}}",
        "state_matrix:  # hover: u_dot = -g theta, v_dot = g phi, kinematics",
    ]
    lines += [f"  - {row}" for row in _hover_A(G)]
    lines += [
        "authority_axes: [Z, L, M, N]   # Du's T = -Z",
        "nominal_effort: {method: weight}   # u0: Z = -m g",
        "effectors:",
    ]
    for i, w in enumerate(spins):
        phi = math.radians(60 * i)
        L, Mm, N = (round(x, 12) + 0.0 for x in (-D * math.sin(phi), D * math.cos(phi), K_MU * w))
        lines.append(
            f"  - {{name: f{i + 1}, label: 'f{i + 1}', kind: rotor, limits_N: [0, {F_MAX}],"
            f" derivatives: {{Z: -1.0, L: {L:.12g}, M: {Mm:.12g}, N: {N:.12g}}},"
            f" basis: {{azimuth_deg: {60 * i}, arm_m: {D}, spin: {w}}}}}"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    out = Path(__file__).resolve().parents[1] / "models"
    for tag in SPINS:
        (out / f"hexacopter_{tag}.yaml").write_text(model_text(tag), encoding="utf-8")
