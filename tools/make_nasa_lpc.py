"""Write models/nasa_lpc.yaml from NASA GUAM's Lift+Cruise tables.

Input: ``guam_lpc_effectiveness.json`` (the shared data folder; see its
README): GUAM v1.1's trim and linearised control-effectiveness tables at the
level-flight slice for 28 forward speeds, GUAM's allocation weights and the
mass properties. Output: the 14-effector per-surface model of the allocation
paper (Asper & Woolsey 2025, Fig. 2) in SI, one value per table speed.

Run: python tools/make_nasa_lpc.py [path/to/guam_lpc_effectiveness.json]
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

FT = 0.3048  # m
SLUG = 14.593902937  # kg
SLUG_FT2 = SLUG * FT**2  # kg m²
RPM = 2 * math.pi / 60  # rad/s per rpm

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_DATA = ROOT.parent / "shared" / "data" / "guam_lpc_effectiveness.json"
OUT = ROOT / "models" / "nasa_lpc.yaml"

LIFT = [f"n{i}" for i in range(1, 9)]
SURFACES = ["aileron_left", "aileron_right", "elevator_left", "elevator_right", "rudder"]

HEADER = """\
# NASA Lift+Cruise (LPC) eVTOL: the vehicle of the allocation paper
# (Asper & Woolsey 2025, Fig. 2): lift rotors n1..n8, pusher n9, left/right
# aileron, left/right elevator, rudder. Written by tools/make_nasa_lpc.py from
# NASA GUAM v1.1 (NASA Open Source Agreement 1.3): trim and linearised control
# effectiveness at the level-flight slice (WH = 0) for 28 forward speeds
# (trim_table_Poly_ConcatVer4p0.mat), mass properties (LpC_model_parameters.m).
# Do not edit the numbers by hand: rerun the script.
#
# Modelling choices (the loader, ftsizing.model.scheduled, applies them):
# 1. Per-surface model. GUAM gangs its surfaces (δflap symmetric flaperon, δa
#    differential flaperon, δe both elevators, δr rudder). Each of a left/right
#    pair takes half of the ganged effect: aileron_left/right = (B_flap -/+ B_δa)/2,
#    elevator_left/right = B_δe/2, so that equal deflections give GUAM's ganged
#    effect. Deflections are positive trailing edge down, as GUAM's flap; GUAM's
#    δa rolls left (its L per rad is negative), so the left aileron is
#    δflap - δa: a left trailing edge down rolls right. Trims follow:
#    aileron_left/right = δflap0 -/+ δa0 (the flaperon carries GUAM's scheduled
#    flap, -25° at hover), elevators = δe0, rudder = δr0.
# 2. GUAM's attitude pseudo-effectors θ and φ are dropped.
# 3. Forces = mass × acceleration, moments = inertia × angular acceleration
#    (diagonal inertia: GUAM gives no products). GUAM's tables are decoupled:
#    the longitudinal one (u̇, ẇ, q̇) has no rudder column, the lateral one
#    (v̇, ṗ, ṙ) no pusher or elevator column; those derivatives are 0 here.
# 4. Rotor inputs are shaft speeds; derivatives per rad/s, limits in rpm.
# 5. Limits. The paper's (lift 550-1550 rpm, pusher 0-1750 rpm, surfaces ±30°)
#    put GUAM's trim outside the box from 41 to 48.8 m/s, where the rear lift
#    rotors turn at 414-466 rpm. Default: GUAM's own engine limits (lift
#    0-1600 rpm, pusher 0-2000 rpm, setup/setupEngines.m) with the paper's ±30°
#    surfaces, so that the trim is inside the box at every speed. The other set
#    is one line away: `limits: paper`.
# 6. Increments about trim: at a speed, the inputs are u - u_trim and their
#    limits u_min - u_trim, u_max - u_trim (the paper's eq 3). Between table
#    speeds, derivatives and trim are linearly interpolated.
# 7. From 48.87 m/s GUAM stops the lift rotors (trim 0 rpm) and zeroes their
#    columns ("lift motor effectiveness set to zero"). A stopped rotor with no
#    effect is parked: its increment limits are [0, 0]. There, the lateral set
#    (ΔY, ΔL, ΔN) has only the ailerons (parallel) and the rudder: it is flat (2-D).
"""


def _num(x: float) -> str:
    return f"{x:.10g}"


def _row(values) -> str:
    return "[" + ", ".join(_num(v) for v in values) + "]"


def build(data: dict) -> dict:
    """Per-effector SI tables from the GUAM data (see the header for the choices)."""
    K = len(data["UH_ft_s"])
    mass = data["mass_properties"]["mass_slug"] * SLUG
    Ixx, Iyy, Izz = (i * SLUG_FT2 for i in data["mass_properties"]["inertia_slug_ft2"])
    lon = data["B_lon"]
    lat = data["B_lat"]
    ci = {c: i for i, c in enumerate(lon["columns"])}
    cj = {c: i for i, c in enumerate(lat["columns"])}
    xu = {c: i for i, c in enumerate(data["XU0"]["layout"])}

    def lon_col(k, col):  # X, Z, M per unit input
        if col is None:
            return 0.0, 0.0, 0.0
        u, w, q = (lon["values"][k][r][ci[col]] for r in range(3))
        return mass * u * FT, mass * w * FT, Iyy * q

    def lat_col(k, col):  # Y, L, N
        if col is None:
            return 0.0, 0.0, 0.0
        v, p, r = (lat["values"][k][i][cj[col]] for i in range(3))
        return mass * v * FT, Ixx * p, Izz * r

    sign_a = _aileron_sign(lat, cj)
    if sign_a > 0:  # the header's "aileron_left = (B_flap - B_δa)/2" assumes GUAM's δa rolls left
        raise SystemExit("GUAM's aileron now rolls right: update the header and check the signs")

    def per_speed(fn):
        return [fn(k) for k in range(K)]

    effectors = []
    for i, name in enumerate([*LIFT, "n9"]):
        col = f"om{i + 1}" if i < 8 else "om9_pusher"
        lat_name = col if i < 8 else None
        d = per_speed(lambda k, c=col, cl=lat_name: _xyzlmn(lon_col(k, c), lat_col(k, cl)))
        trim = [data["XU0"]["values"][k][xu[col]] / RPM for k in range(K)]
        effectors.append(
            {
                "name": name,
                "kind": "rotor",
                "group": "lift" if i < 8 else "pusher",
                "trim_rpm": trim,
                "d": d,
                "per": "rad_s",
            }
        )
    flap0 = [data["XU0"]["values"][k][xu["del_flap"]] for k in range(K)]
    ail0 = [data["XU0"]["values"][k][xu["del_aileron"]] for k in range(K)]
    elev0 = [data["XU0"]["values"][k][xu["del_elevator"]] for k in range(K)]
    rud0 = [data["XU0"]["values"][k][xu["del_rudder"]] for k in range(K)]
    for side, s in (("left", sign_a), ("right", -sign_a)):  # left TE down rolls right

        def d_ail(k, s=s):
            X, Z, M = lon_col(k, "del_flap")
            Y, L, N = lat_col(k, "del_aileron")
            return 0.5 * X, 0.5 * s * Y, 0.5 * Z, 0.5 * s * L, 0.5 * M, 0.5 * s * N

        effectors.append(
            {
                "name": f"aileron_{side}",
                "kind": "surface",
                "group": "surface",
                "partner": f"aileron_{'right' if side == 'left' else 'left'}",
                "trim_deg": [math.degrees(f + s * a) for f, a in zip(flap0, ail0)],
                "d": per_speed(d_ail),
                "per": "rad",
            }
        )
    for side in ("left", "right"):

        def d_elev(k):
            X, Z, M = lon_col(k, "del_elevator")
            return 0.5 * X, 0.0, 0.5 * Z, 0.0, 0.5 * M, 0.0

        effectors.append(
            {
                "name": f"elevator_{side}",
                "kind": "surface",
                "group": "surface",
                "partner": f"elevator_{'right' if side == 'left' else 'left'}",
                "trim_deg": [math.degrees(e) for e in elev0],
                "d": per_speed(d_elev),
                "per": "rad",
            }
        )

    def d_rudder(k):
        Y, L, N = lat_col(k, "del_rudder")
        return 0.0, Y, 0.0, L, 0.0, N

    effectors.append(
        {
            "name": "rudder",
            "kind": "surface",
            "group": "surface",
            "trim_deg": [math.degrees(r) for r in rud0],
            "d": per_speed(d_rudder),
            "per": "rad",
        }
    )
    weights = _weights(data, ci, cj)
    return {
        "K": K,
        "speeds": [u * FT for u in data["UH_ft_s"]],
        "mass": mass,
        "inertia": (Ixx, Iyy, Izz),
        "effectors": effectors,
        "weights": weights,
    }


def _xyzlmn(lon, lat) -> tuple:
    """(X, Z, M) and (Y, L, N) interleaved as X Y Z L M N."""
    return lon[0], lat[0], lon[1], lat[1], lon[2], lat[2]


def _aileron_sign(lat, cj) -> float:
    """Sign of GUAM's δa roll derivative (must be one sign wherever it is non-zero)."""
    p = [row[1][cj["del_aileron"]] for row in lat["values"]]
    signs = {math.copysign(1.0, x) for x in p if x != 0.0}
    if len(signs) != 1:
        raise SystemExit(f"GUAM's aileron roll derivative changes sign: {p}")
    return signs.pop()


def _weights(data, ci, cj) -> dict:
    """GUAM's diagonal allocation weights per effector, per axis set (constant over speed)."""

    def const(block, col, idx):
        vals = {row[idx[col]] for row in data[block]["values"]}
        if len(vals) != 1:
            raise SystemExit(f"{block} weight of {col} varies with speed: {sorted(vals)}")
        return vals.pop()

    lon = {n: const("W_lon_diag", f"om{i + 1}", ci) for i, n in enumerate(LIFT)}
    lon["n9"] = const("W_lon_diag", "om9_pusher", ci)
    lon.update(
        {
            "aileron_left": const("W_lon_diag", "del_flap", ci),
            "aileron_right": const("W_lon_diag", "del_flap", ci),
            "elevator_left": const("W_lon_diag", "del_elevator", ci),
            "elevator_right": const("W_lon_diag", "del_elevator", ci),
        }
    )
    lat = {n: const("W_lat_diag", f"om{i + 1}", cj) for i, n in enumerate(LIFT)}
    lat.update(
        {
            "aileron_left": const("W_lat_diag", "del_aileron", cj),
            "aileron_right": const("W_lat_diag", "del_aileron", cj),
            "rudder": const("W_lat_diag", "del_rudder", cj),
        }
    )
    return {"longitudinal": lon, "lateral": lat}


def render(model: dict) -> str:
    out = [HEADER]
    out.append("name: nasa_lpc")
    out.append(
        "description: >-\n  NASA Lift+Cruise eVTOL (GUAM v1.1), 14 effectors, linear model "
        "about trim scheduled on airspeed 0-66.9 m/s."
    )
    out.append("source: NASA GUAM v1.1 Lift+Cruise tables; Asper & Woolsey 2025, Fig. 2")
    out.append("schedule:")
    out.append("  variable: airspeed")
    out.append(f"  speeds_m_s: {_row(model['speeds'])}")
    out.append("# Which limit set applies (choice 5): guam or paper.")
    out.append("limits: guam")
    out.append("limit_sets:")
    out.append("  guam: {lift_rpm: [0, 1600], pusher_rpm: [0, 2000], surface_deg: [-30, 30]}")
    out.append("  paper: {lift_rpm: [550, 1550], pusher_rpm: [0, 1750], surface_deg: [-30, 30]}")
    out.append(f"mass_kg: {_num(model['mass'])}")
    Ixx, Iyy, Izz = model["inertia"]
    out.append(f"inertia_kg_m2: {{Ixx: {_num(Ixx)}, Iyy: {_num(Iyy)}, Izz: {_num(Izz)}}}")
    out.append("# Per effector: trim per table speed, derivatives on X Y Z L M N per table speed")
    out.append("# (N or N·m per rad/s for rotors, per rad for surfaces).")
    out.append("effectors:")
    for e in model["effectors"]:
        out.append(f"  - name: {e['name']}")
        out.append(f"    kind: {e['kind']}")
        out.append(f"    group: {e['group']}")
        if "partner" in e:
            out.append(f"    partner: {e['partner']}")
        key = "trim_rpm" if "trim_rpm" in e else "trim_deg"
        out.append(f"    {key}: {_row(e[key])}")
        out.append(f"    derivatives_per_{e['per']}:")
        for a, axis in enumerate("XYZLMN"):
            out.append(f"      {axis}: {_row([d[a] for d in e['d']])}")
    out.append("# GUAM's own allocation weights (cost weights, larger = used less), per axis set,")
    out.append("# on SI inputs; an effector absent from a set has no effect on it.")
    out.append("allocation_weights:")
    for axes, w in model["weights"].items():
        out.append(f"  {axes}: {{{', '.join(f'{k}: {_num(v)}' for k, v in w.items())}}}")
    return "\n".join(out) + "\n"


def main(argv: list[str]) -> int:
    path = Path(argv[1]) if len(argv) > 1 else DEFAULT_DATA
    data = json.loads(path.read_text(encoding="utf-8"))
    OUT.write_text(render(build(data)), encoding="utf-8")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
