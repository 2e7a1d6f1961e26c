"""Write models/ultrastick25e_design.yaml from the Ultra Stick 25e's AVL model.

The University of Minnesota UAV Laboratories' AVL geometry of the E-flite Ultra
Stick 25e (``tests/data/ultrastick25e/UltraStick25e.avl``, unchanged, MIT licence, inches)
becomes a ``fixed_wing`` configuration model with a ``geometry:`` block: the wing
(its right half, mirrored), the horizontal tail (mirrored: elevator halves
separate) and the fin, every section and hinge line as the file has them; the
ailerons right (rho1) and left (rho2), the elevator halves (eta1 right, eta2
left) and the rudder (zeta). The flaps stay in the geometry, undeflected (the
configuration format has no flap effector). Moment reference: the CG of the
laboratory's JSBSim model (x = 8.740 in aft of the firewall, z = 1.811 in up).

The FAST-OAD inputs the textbook source reads (areas, spans, arms, chord and span
ratios) are derived from the same geometry, so that both sources describe one
airframe. Run: python tools/make_ultrastick_design.py
"""

from __future__ import annotations

import math
from itertools import pairwise
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
AVL = ROOT / "tests" / "data" / "ultrastick25e" / "UltraStick25e.avl"
OUT = ROOT / "models" / "ultrastick25e_design.yaml"
IN = 0.0254
ALL_MOVING = 0.001
CG = (8.740, 0.0, 1.811)
#: AVL control -> (ftsizing effector, side)
EFFECTORS = {
    "dailR": ("rho1", "right"),
    "dailL": ("rho2", "left"),
    "delev": ("eta", None),
    "drud": ("zeta", None),
}


def read_avl(path: Path) -> dict:
    """Surfaces of an AVL file: name -> translate, ydup flag, sections (x, y, z, c, {control: hinge})."""
    lines = [ln.split("!")[0].split("|")[0].strip() for ln in path.read_text().splitlines()]
    lines = [ln for ln in lines if ln and not ln.startswith("#")]
    header = {"Sref": None}
    sref, cref, bref = (float(t) for t in lines[3].split()[:3])
    header = {"Sref": sref, "Cref": cref, "Bref": bref}
    surfaces, cur, i = {}, None, 5
    while i < len(lines):
        key = lines[i].upper()
        if key.startswith("SURF"):
            cur = {"translate": (0.0, 0.0, 0.0), "ydup": False, "sections": []}
            surfaces[lines[i + 1]] = cur
            i += 3
            continue
        if key.startswith("YDUP"):
            cur["ydup"] = True
            i += 2
            continue
        if key.startswith("TRAN"):
            cur["translate"] = tuple(float(t) for t in lines[i + 1].split()[:3])
            i += 2
            continue
        if key.startswith("SECT"):
            fields = lines[i + 1].split()
            x, y, z, c = (float(t) for t in fields[:4])
            cur["sections"].append({"xyzc": (x, y, z, c), "controls": {}, "nspan": int(fields[5])})
            i += 2
            continue
        if key.startswith("CONT"):
            name, _gain, hinge = lines[i + 1].split()[:3]
            cur["sections"][-1]["controls"][name] = float(hinge)
            i += 2
            continue
        i += 1
    return {"header": header, "surfaces": surfaces}


def _fractions(sections):
    steps = [
        math.hypot(b["xyzc"][1] - a["xyzc"][1], b["xyzc"][2] - a["xyzc"][2]) for a, b in pairwise(sections)
    ]
    total, out = sum(steps), [0.0]
    for d in steps:
        out.append(out[-1] + d / total)
    return out


def _pieces(sections, control):
    """(inner, outer, hinge_inner, hinge_outer) of every interval a control spans."""
    f = _fractions(sections)
    out = []
    for k in range(len(sections) - 1):
        a, b = sections[k]["controls"], sections[k + 1]["controls"]
        if control in a and control in b:
            out.append((f[k], f[k + 1], a[control], b[control]))
    return out


def _merge(pieces):
    """Adjacent intervals whose hinge fraction is one linear law become one control surface."""
    merged = [list(pieces[0])]
    for p in pieces[1:]:
        m = merged[-1]
        same = (
            abs(m[1] - p[0]) < 1e-12
            and abs(m[2] - m[3]) < 1e-12
            and abs(p[2] - p[3]) < 1e-12
            and abs(m[2] - p[2]) < 1e-12
        )
        if same:
            m[1] = p[1]
        else:
            merged.append(list(p))
    return merged


def _trapezoid_mac(root, tip, height, x_root, x_tip):
    lam = tip / root
    mac = 2 / 3 * root * (1 + lam + lam**2) / (1 + lam)
    eta = (1 + 2 * lam) / (3 * (1 + lam))
    return mac, x_root + eta * (x_tip - x_root), eta * height


def model_text() -> str:
    """The model file's text, from the AVL file."""
    avl = read_avl(AVL)
    s = avl["surfaces"]
    wing = s["WingR"]
    tail, fin = s["HTail"], s["VTail"]
    # root first; AVL's Nspan of an interval is on its first section in the file's order
    top, root = fin["sections"]
    fin_sections = [{**root, "nspan": top["nspan"]}, top]
    # derived FAST-OAD inputs (inches until converted)
    h = avl["header"]
    tail_xyzc = [p["xyzc"] for p in tail["sections"]]
    tail_half_area = sum(0.5 * (a[3] + b[3]) * (b[1] - a[1]) for a, b in pairwise(tail_xyzc))
    tail_span = 2 * tail_xyzc[-1][1]
    tail_arm = tail["translate"][0] + 0.25 * tail_xyzc[0][3] - CG[0]
    (fx0, _, fz0, fc0), (fx1, _, fz1, fc1) = (p["xyzc"] for p in fin_sections)
    fin_area = 0.5 * (fc0 + fc1) * (fz1 - fz0)
    fin_mac, fin_xle, _ = _trapezoid_mac(fc0, fc1, fz1 - fz0, fx0, fx1)
    fin_arm = fin["translate"][0] + fin_xle + 0.25 * fin_mac - CG[0]
    rud = [p["controls"]["drud"] for p in fin_sections]
    rudder_ratio = ((1 - rud[0]) * fc0 + (1 - rud[1]) * fc1) / (fc0 + fc1)
    ail = _pieces(wing["sections"], "dailR")
    # the file's tip section hinges at x/c = 0 (the whole tip chord moves): a hinge fraction
    # is in (0, 1) here, so that edge is written as ALL_MOVING (a thousandth of the chord fixed)
    elev = [(a, b, h0 or ALL_MOVING, h1 or ALL_MOVING) for a, b, h0, h1 in _pieces(tail["sections"], "delev")]
    L = []
    w = L.append
    w("# Generated by tools/make_ultrastick_design.py from the University of Minnesota UAV")
    w("# Laboratories' AVL model of the E-flite Ultra Stick 25e (OpenFlightSim, MIT licence;")
    w("# UltraStick25e.avl, inches) and its JSBSim mass data: do not edit by hand.")
    w("# The geometry block is the AVL file's (flaps kept, undeflected); the FAST-OAD inputs")
    w("# are derived from it for the textbook source. Assumptions are marked.")
    w("configuration: fixed_wing")
    w("name: ultrastick25e_design")
    w("description: >-")
    w("  E-flite Ultra Stick 25e from its real geometry (the UAV lab's AVL model): two ailerons,")
    w("  two elevator halves, rudder, nose propeller; cruise at 19 m/s; vortex-lattice source.")
    w("source: University of Minnesota UAV Laboratories, OpenFlightSim UltraStick25e (AVL, JSBSim)")
    w("aero: vlm")
    w("inputs:")
    w("  data:weight:mtow: {value: 1.959, units: kg}")
    w("  data:environment:gravity: {value: 9.80, units: m/s**2, note: the sizing paper's}")
    w("  data:environment:air_density: {value: 1.225, units: kg/m**3}")
    for k, val in (("Ixx", 0.07151), ("Iyy", 0.08636), ("Izz", 0.15364)):
        w(f"  data:weight:inertia:{k}: {{value: {val}, units: kg*m**2}}")
    w("  data:weight:inertia:Ixz: {value: -0.014, units: kg*m**2, note: as the JSBSim Mass.xml gives it}")
    w(f"  data:geometry:wing:surface: {{value: {h['Sref'] * IN**2:.6g}, units: m**2, note: AVL Sref}}")
    w(f"  data:geometry:wing:span: {{value: {h['Bref'] * IN:.6g}, units: m, note: AVL Bref}}")
    w(f"  data:geometry:wing:MAC:length: {{value: {h['Cref'] * IN:.6g}, units: m, note: AVL Cref}}")
    w("  data:geometry:wing:lambda: {value: 1.0, note: rectangular but for the rounded tip}")
    w("  data:aerodynamics:CD0: {value: 0.03, note: the sizing paper's}")
    w("  data:aerodynamics:CDi:e: {value: 0.8, assumed: true}")
    w("  data:aerodynamics:tail:efficiency: {value: 0.9, assumed: true, note: Nelson's typical 0.8-1.2}")
    w(f"  data:geometry:tail:horizontal:surface: {{value: {2 * tail_half_area * IN**2:.6g}, units: m**2}}")
    w(f"  data:geometry:tail:horizontal:span: {{value: {tail_span * IN:.6g}, units: m}}")
    w(
        f"  data:geometry:tail:horizontal:arm: {{value: {tail_arm * IN:.6g}, units: m, note: CG to the root quarter chord}}"  # noqa: E501
    )
    w(f"  data:geometry:tail:horizontal:lambda: {{value: {tail_xyzc[-1][3] / tail_xyzc[0][3]:.6g}}}")
    w(f"  data:geometry:tail:vertical:surface: {{value: {fin_area * IN**2:.6g}, units: m**2}}")
    w(f"  data:geometry:tail:vertical:span: {{value: {(fz1 - fz0) * IN:.6g}, units: m}}")
    w(
        f"  data:geometry:tail:vertical:arm: {{value: {fin_arm * IN:.6g}, units: m, note: CG to the MAC quarter chord}}"  # noqa: E501
    )
    w(f"  data:geometry:tail:vertical:lambda: {{value: {fc1 / fc0:.6g}}}")
    w(f"  data:geometry:wing:aileron:chord_ratio: {{value: {1 - ail[0][2]:.6g}}}")
    w(f"  data:geometry:wing:aileron:span_ratio:inner: {{value: {ail[0][0]:.6g}}}")
    w(f"  data:geometry:wing:aileron:span_ratio:outer: {{value: {ail[-1][1]:.6g}}}")
    w(f"  data:geometry:tail:horizontal:elevator:chord_ratio: {{value: {1 - elev[0][2]:.6g}}}")
    w(f"  data:geometry:tail:horizontal:elevator:span_ratio:inner: {{value: {elev[0][0]:.6g}}}")
    w(f"  data:geometry:tail:horizontal:elevator:span_ratio:outer: {{value: {elev[-1][1]:.6g}}}")
    w(f"  data:geometry:tail:vertical:rudder:chord_ratio: {{value: {rudder_ratio:.6g}, note: area-weighted}}")
    w("  data:geometry:tail:vertical:rudder:span_ratio:inner: {value: 0.0}")
    w("  data:geometry:tail:vertical:rudder:span_ratio:outer: {value: 1.0}")
    w(
        "  data:propulsion:fixedwing:propeller:thrust:max: {value: 6.72, units: N, note: T/W 0.35 as the paper}"  # noqa: E501
    )
    w("  data:propulsion:fixedwing:propeller:torque_to_thrust: {value: 0.0165, units: m, assumed: true}")
    w("# rho1/eta1 on the right, as models/fixed_wing_design.yaml; the JSBSim servos' +-30 deg.")
    w("surfaces:")
    for name, label, typ, side in (
        ("rho1", "ρ1", "aileron", "right"),
        ("rho2", "ρ2", "aileron", "left"),
        ("eta1", "η1", "elevator", "right"),
        ("eta2", "η2", "elevator", "left"),
        ("zeta", "ζ", "rudder", None),
    ):
        sd = f", side: {side}" if side else ""
        w(f'  - {{name: {name}, label: "{label}", type: {typ}{sd}, limits_deg: [-30, 30]}}')
    w("rotors:")
    w('  - {name: tau_p, label: "τp", role: forward, spin: 1}')
    w("conditions:")
    w("  - {name: cruise, speed_m_s: 19.0}")
    w("geometry:")
    w("  length_units: in")
    w(
        f"  reference: {{area: {h['Sref']}, span: {h['Bref']}, chord: {h['Cref']}, point: [{CG[0]}, {CG[1]}, {CG[2]}]}}"  # noqa: E501
    )
    w("  surfaces:")

    def surface(name, src, sections, mirror):
        w(f"    - name: {name}")
        w(f"      mirror: {'true' if mirror else 'false'}")
        if name == "wing":
            w("      joined: false  # as the file: WingR and WingL are separate AVL surfaces")
        t = src["translate"]
        w(f"      translate: [{t[0]}, {t[1]}, {t[2]}]")
        counts = [p["nspan"] for p in sections[:-1]]
        w(f"      panels: {{chordwise: 11, spanwise: {counts}}}")
        w("      sections:")
        for p in sections:
            x, y, z, c = p["xyzc"]
            w(f"        - {{x: {x}, y: {y}, z: {z}, chord: {c}}}")

    surface("wing", wing, wing["sections"], True)
    surface("htail", tail, tail["sections"], True)
    surface("fin", fin, fin_sections, False)
    w("  controls:")

    def controls(effector, surf, side, pieces):
        for a, b, h0, h1 in _merge(pieces):
            hinge = f"{h0}" if abs(h0 - h1) < 1e-12 else f"[{h0}, {h1}]"
            sd = f", side: {side}" if side else ""
            w(
                f"    - {{effector: {effector}, surface: {surf}{sd}, hinge_fraction: {hinge}, span_fractions: [{a:.10g}, {b:.10g}]}}"  # noqa: E501
            )

    controls("rho1", "wing", "right", ail)
    controls("rho2", "wing", "left", ail)
    controls("eta1", "htail", "right", elev)
    controls("eta2", "htail", "left", elev)
    controls("zeta", "fin", None, _pieces(fin_sections, "drud"))
    return "\n".join(L) + "\n"


def main() -> None:
    OUT.write_text(model_text())
    print(f"wrote {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
