"""Write the M600-class multirotor study: models/m600_*.yaml and scenarios/m600_*.yaml.

An M600-class hexacopter as FAST-UAV 0.2.0b0 sizes the DJI M600 (its M600 MDO case,
/work/shared/data/fastuav_variables.md): MTOW 15.42 kg, 6 rotors on 0.489 m arms,
49.7 N takeoff thrust per rotor (T/W = 6 · 49.7 / (15.42 · 9.81) = 1.97), motor max
torque 1.245 N·m, so a reactive torque over thrust of 1.245 / 49.7 = 0.025 m; one
rotor's propeller, motor and ESC weigh 0.080, 0.285 and 0.033 kg (the reference of the
mass model's scaling laws, mdao/boxes/mass.py).

ASSUMED (not in FAST-UAV): the inertia, the spin patterns, the octocopter.

* Inertia: the six propulsion units as point masses at the arm tip, the rest of the
  mass as a uniform sphere of radius 0.15 m at the centre of gravity. It enters only
  the rank test (the 9-state hover model), never the authority index.
* Spin patterns: PNPNPN (alternating, the M600's own) and PPNNPN (Du et al. 2015's
  fault-tolerant arrangement), rotor i at azimuth (i-1)·60° from the nose towards the
  right (x = arm cos ψ, y = arm sin ψ, :func:`ftsizing.model.physics.rotor_polar_position`).
* Octocopter: 8 rotors at (i-1)·45°, alternating spins PNPNPNPN (the usual octo
  pattern), the same MTOW (15.42 kg) and the same total thrust (T/W 1.97, so
  6 · 49.7 / 8 = 37.3 N per rotor). Its propellers shrink as D ∝ f^½ (fixed tip speed,
  the law of mdao/boxes/mass.py): D = 0.489 · (37.3 / 49.7)^½ = 0.424 m, and its arms are the
  shortest that keep neighbouring propellers apart, arm = D / (2 sin 22.5°) = 0.553 m.
  Same reactive torque ratio 0.025 m.

Rotor inputs are thrust settings in [0, 1]; a rotor's derivatives per unit setting are
f_max · [Z: -1, L: -y, M: x, N: 0.025 · spin] (eq 34-36; z down, thrust along -z:
:func:`ftsizing.model.physics.rotor_column`).
Run: python tools/make_m600.py
"""

import math
from pathlib import Path

from ftsizing.model.physics.rotor import rotor_column, rotor_polar_position

MTOW, G, RHO = 15.42, 9.81, 1.225
ARM6, F6, K_TORQUE = 0.489, 49.7, 0.025
PROP_D6 = 0.489  # FAST-UAV M600 propeller diameter, m
UNIT = {"propeller_kg": 0.080, "motor_kg": 0.285, "esc_kg": 0.033}
BODY_RADIUS = 0.15  # assumed
SPINS = {
    "pnpnpn": (1, -1, 1, -1, 1, -1),
    "ppnnpn": (1, 1, -1, -1, 1, -1),
    "octo": (1, -1, 1, -1, 1, -1, 1, -1),
}


def layout(tag: str) -> tuple[float, float, tuple[int, ...]]:
    """(arm m, max thrust per rotor N, spins) of a layout."""
    spins = SPINS[tag]
    if len(spins) == 6:
        return ARM6, F6, spins
    f = 6 * F6 / len(spins)
    d = PROP_D6 * math.sqrt(f / F6)
    return round(d / (2 * math.sin(math.pi / len(spins))), 4), round(f, 4), spins


def inertia(arm: float, n: int, f: float) -> tuple[float, float, float]:
    """Ixx, Iyy, Izz (kg m²): point-mass propulsion units at the arm, a sphere for the rest."""
    unit = sum(UNIT.values()) * (f / F6)  # unit mass ~ thrust (ESC law), an estimate
    body = MTOW - n * unit
    sphere = 0.4 * body * BODY_RADIUS**2
    izz = n * unit * arm**2 + sphere
    return (round(0.5 * n * unit * arm**2 + sphere, 4),) * 2 + (round(izz, 4),)


def _hover_A(g: float) -> list[list[float]]:
    A = [[0.0] * 9 for _ in range(9)]
    A[0][7], A[1][6] = -g, g
    A[6][3] = A[7][4] = A[8][5] = 1.0
    return A


def model_text(tag: str) -> str:
    arm, f, spins = layout(tag)
    n = len(spins)
    ixx, iyy, izz = inertia(arm, n, f)
    pattern = "".join("P" if s > 0 else "N" for s in spins)
    lines = [
        f"# M600-class multirotor, {n} rotors, spin pattern {pattern} (written by tools/make_m600.py;",
        "# the tool's docstring says which numbers are FAST-UAV's and which are ASSUMED).",
        f"name: m600_{tag}",
        f"description: M600-class {'hexa' if n == 6 else 'octo'}copter, spins {pattern}, hover.",
        "source: FAST-UAV 0.2.0b0 DJI M600 MDO case (mass, arms, thrust, torque); inertia, "
        "spins and the octocopter assumed",
        f"mass_kg: {MTOW}",
        f"inertia_kg_m2: {{Ixx: {ixx}, Iyy: {iyy}, Izz: {izz}}}   # ASSUMED (tool docstring)",
        f"flight_condition: {{u_b0_m_s: 0.0, air_density_kg_m3: {RHO}, g_m_s2: {G}}}",
        "state_matrix:  # hover: u_dot = -g theta, v_dot = g phi, kinematics",
    ]
    lines += [f"  - {row}" for row in _hover_A(G)]
    lines += [
        "authority_axes: [Z, L, M, N]",
        "nominal_effort: {method: weight}   # u0: Z = -m g",
        "effectors:",
    ]
    for i, w in enumerate(spins):
        az = 360.0 / n * i
        x, y = rotor_polar_position(arm, math.radians(az))
        column = rotor_column("-Z", f, x, y, w, K_TORQUE)  # X Y Z L M N
        d = dict(zip(("Z", "L", "M", "N"), column[2:].tolist()))
        ds = ", ".join(f"{k}: {round(v, 10) + 0.0:.10g}" for k, v in d.items())
        lines.append(
            f"  - {{name: f{i + 1}, kind: rotor, limits: [0, 1], derivatives: {{{ds}}},"
            f" basis: {{azimuth_deg: {az:g}, arm_m: {arm:g}, spin: {w}, max_thrust_N: {f:g}}}}}"
        )
    lines.append(
        f"extras: {{reactive_torque_to_thrust_m: {K_TORQUE}, "
        f"propeller_diameter_m: {PROP_D6 * math.sqrt(f / F6):.4f}}}"
    )
    return "\n".join(lines) + "\n"


def _unit_masses() -> str:
    return ", ".join(f"{k}: {v}" for k, v in UNIT.items())


def scenario_text(tag: str) -> str:
    arm, f, spins = layout(tag)
    n = len(spins)
    names = ", ".join(f"f{i + 1}" for i in range(n))
    tw = n * f / (MTOW * G)
    return f"""\
# M600 multirotor study (written by tools/make_m600.py): every single-rotor
# loss in hover, through the loop (docs/m600_study.md compares the layouts).
name: m600_{tag}
description: >-
  M600-class {"hexa" if n == 6 else "octo"}copter ({"".join("P" if s > 0 else "N" for s in spins)}) in hover:
  every single-rotor loss, sized so that half the nominal authority remains (alpha 0.5).
vehicle: m600_{tag}
# rho_ref: the nominal authority of all rotors in hover
reference: {{vehicle: m600_{tag}}}
requirement: {{k_cap: 3, alpha_min: 0.25}}
conditions:
  - {{name: hover, speed_m_s: 0}}
failures:
  - {{enumerate: {{modes: [loss], orders: [1]}}}}
sizing:
  cases:
    - {{alpha: 0.5, label: 50% deterioration}}
mdao:
  effector groups:
    multirotor_rotor: [{names}]
  design:
    thrust_to_weight: {{multirotor_rotor: {tw:.4f}}}   # {n} x {f:.4g} N over {MTOW} kg
  mass_model:
    # one FAST-UAV M600 propulsion unit (propeller, motor, ESC) at its takeoff thrust
    rotor: {{max_thrust_N: {F6}, {_unit_masses()}}}
  solver: {{maxiter: 20, atol: 1.0e-6, rtol: 1.0e-8}}
doe:
  generator: full_factorial
  levels: 2
  design_variables:
    - {{name: "data:geometry:arms:length", lower: {0.9 * arm:.3f}, upper: {1.1 * arm:.3f}, units: m}}
  responses: ["data:weight:mtow", "data:sizing:K_max", "data:sizing:unmet_cases"]
"""


if __name__ == "__main__":
    root = Path(__file__).resolve().parents[1]
    for tag in SPINS:
        (root / "models" / f"m600_{tag}.yaml").write_text(model_text(tag), encoding="utf-8")
        (root / "scenarios" / f"m600_{tag}.yaml").write_text(scenario_text(tag), encoding="utf-8")
