"""Write docs/required_sets.md: Table 5 under required sets, the Y6 case and the unit test numbers.

Sizes the sizing paper's Table 5 scenarios (``paper_sizing``) three ways:

1. the paper's: XACAI ≥ α ρ_ref (the bundled scenario as it is);
2. a box required set of half-width ρ_ref on every axis, λ ≥ α: the requirement
   "α ρ_ref on each axis" of the paper, read per axis (the box holds the ball of
   radius ρ_ref and its corners, so it asks more);
3. a required set in physical terms (``PHYSICAL`` below): the fixed_wing_cruise
   template (MIL-F-8785C roll, this package's pitch and yaw) and 0.1 g along X.

and the Y6 coaxial hexacopter's bundled scenario. Run from the repository root::

    PYTHONPATH=src python tools/make_required_set_tables.py [--out docs/required_sets.md]

It takes about ten minutes (two required-set sizings of 66 scenarios at four α).
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np
import yaml

import ftsizing as fts
from ftsizing.controllability.indices.required_set import axis_margins, required_set_index
from ftsizing.io.resources import find_resource
from ftsizing.io.units import ACCELERATION_UNITS
from ftsizing.model.required_sets import TEMPLATES

#: The physical required set of the hybrid in cruise (item 3 of the module docstring).
PHYSICAL = {"template": "fixed_wing_cruise", "accelerations": {"X": 0.981}}


#: The page's section on the set in the loop and the FAST-UAV blocks: text, not computed.
LOOP_AND_FASTUAV = """## In the MDAO loop and the FAST-UAV blocks

### The loop: `ftsizing run`

A scenario asks for the required-set index in its requirement and gives the set, one for
every condition or one per flight condition (`scenarios/hybrid_required_hover_cruise.yaml`):

```yaml
reference: {value: 1.0}     # rho_ref of a set index is 1: the set states the requirement
requirement: {k_cap: 3, alpha_min: 1.0, index: required_set}
required_set:
  by_condition:
    hover: {template: multirotor_hover}
    cruise: {template: fixed_wing_cruise, accelerations: {X: 0.981}}
sizing:
  cases: [{alpha: 1.0, label: the required set of each condition}]
  index: required_set
```

`ftsizing run hybrid_required_hover_cruise` runs the loop of Fig. 2 with λ in place of XACAI.
Each box evaluates the index with its own condition's set in force, converted with the
vehicle's mass and inertia: the XACAI box gives λ_j of every failure case as sized
(`as_sized`, K = 1) and its largest value within 1 ≤ K ≤ k_cap (`max_resized`), ρ_ref = 1 and
the requirement α (`required`); a case is sized when that largest λ_j reaches α_min; the
sizing allocation sizes it to λ_j ≥ α (one linear inequality in K per facet of each branch, as
for the exact index), and K_max is taken over the cases and the conditions. The margins are
λ_j − α: ≥ 0 meets the set scaled by α.

The constraint form (`ftsizing.fault_tolerant_design`, `ftsizing.fault_tolerance_constraints`)
measures the current design (K = 1) under the same index: `data:fault_tolerance:index` is λ_j
of each case with its condition's set, `data:fault_tolerance:reference` is 1,
`data:fault_tolerance:margin` and `:margin:relative` are both λ_j − α, `:margin:ks` their
Kreisselmeier–Steinhauser lower bound and `:tolerated` the count of cases with λ_j ≥ α. Its
gradient is λ's active facet's (`required_set_gradient`); ρ_ref, a constant, has none.

### The FAST-UAV blocks

The multirotor, hybrid and fixed-wing blocks take the set as options, in the fields of the
scenario's `required_set:` section (`template`, `efforts` in N and N·m, `accelerations` in
m/s² and rad/s², `thrust_headroom`, `shape`, or `by_condition`):

| option | block | meaning |
|---|---|---|
| `index: required_set` | multirotor, hybrid (hover; the cruise follows) | measure λ |
| `cruise_index: required_set` | fixed wing; hybrid (to set the cruise alone) | measure λ in cruise |
| `alpha` | all | λ_j ≥ α passes (1.0: the set itself) |
| `required_set` | all | one set, or `by_condition: {hover: ..., cruise: ...}` (hybrid) |
| `inertia` | all | Ixx, Iyy, Izz in kg·m², for accelerations on L, M, N |

The mass is FAST-UAV's `data:weight:mtow` at every condition, read as the block's input, so
the set follows the design: in hover it is the weight the thrust headroom is a fraction of;
in cruise too, because FAST-UAV's aircraft fly on batteries (the mass does not change along
the mission) and its cruise scenario sizes the cruise thrust on the same MTOW, which the
cruise box's drag u0 already uses. FAST-UAV computes no inertia: the option gives it (for the
hybrid, `models/fastuav_hybrid.yaml`'s estimate below). A set index makes `reference_index`
1, each case's `index` λ_j, its `margin` and `margin_ratio` λ_j − α; `sizable`, the hover
thrust scale k* and the smallest sizable ratio are computed on λ as on a ball index. Partials:
finite differences in hover (the multirotor block and the hybrid's hover box: λ of the lift
rotors is a closed form, cheap to difference); analytic in cruise, λ's active-facet gradient
chained with the estimate's, plus the set's own move with the MTOW (extents given as a
fraction of the weight or as linear accelerations scale with it).

Multirotor (axes Z L M N):

```yaml
  fault_tolerance:
    id: ftsizing.fastuav.multirotor_fault_tolerance
    spin_pattern: PNPNPN
    index: required_set
    alpha: 1.0
    required_set: {template: multirotor_hover}
    inertia: [0.4028, 0.4028, 0.6883]
```

Hybrid, one set per condition (hover on Z L M N, cruise on X L M N):

```yaml
  fault_tolerance:
    id: ftsizing.fastuav.hybrid_fault_tolerance
    spin_pattern: NPPNNPPN
    index: required_set          # the cruise follows; cruise_index: xacai keeps XACAI there
    alpha: 1.0
    required_set:
      by_condition:
        hover: {template: multirotor_hover, accelerations: {N: 0.1}}
        cruise: {template: quadplane_cruise, accelerations: {X: 0.981}}
    inertia: [4.262, 1.392, 5.200]
```

The lift rotors yaw by their reactive torques alone, so the hover yaw asked here is 0.1 rad/s²
rather than the template's 0.5 (2.6 N·m at this inertia, out of reach after a rotor loss).

Fixed wing (cruise, axes X L M N):

```yaml
  fault_tolerance:
    id: ftsizing.fastuav.fixedwing_fault_tolerance
    cruise_index: required_set
    alpha: 1.0
    required_set: {template: fixed_wing_cruise, accelerations: {X: 0.981}}
    inertia: [4.262, 1.392, 5.200]
```

A set index without `required_set`, a condition `by_condition` lacks, an axis the condition
lacks (Z in cruise), an authority axis without extent or accelerations without `inertia` is
one error naming the options and the field (at set-up for the hybrid and fixed-wing blocks,
at the first evaluation for the multirotor's), for instance:

```text
options: required_set.by_condition.cruise.accelerations.L: an acceleration on L needs the vehicle's inertia
```

tests/test_required_set_fastuav.py runs each block in a FAST-OAD problem and checks λ against
the library's.
"""


def box_of(rho: float) -> dict:
    """Half-width ρ on each of the hybrid's axes X L M N (efforts, N and N·m)."""
    return {"efforts": {a: rho for a in ("X", "L", "M", "N")}, "source": "alpha rho_ref on each axis"}


def scenario_file(folder: Path, required_set: dict) -> Path:
    """paper_sizing with a required set and λ as both indices (verdict and sizing)."""
    data = yaml.safe_load(find_resource("paper_sizing", "scenarios").read_text(encoding="utf-8"))
    data["required_set"] = required_set
    data["requirement"] = {**data["requirement"], "index": "required_set"}
    data["sizing"] = {**data["sizing"], "index": "required_set", "compare": [], "mode": "lexicographic"}
    path = folder / "paper_sizing.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def kmax_rows(result) -> list[dict]:
    """Per α: K_max of every effector, its driver, and how many scenarios were sized / not met."""
    rows = []
    for c in result.cases:
        rows.append(
            {
                "alpha": c.alpha,
                "kmax": {k: float(v) for k, v in c.kmax.items()},
                "drivers": {k: ("" if v is None else str(v)) for k, v in c.kmax_driver.items()},
                "sized": sum(r.ok for r in c.results),
                "not_met": len(c.results) - sum(r.ok for r in c.results),
            }
        )
    return rows


def table5(folder: Path) -> dict:
    """The three sizings of Table 5's scenarios."""
    paper = fts.load_scenario("paper_sizing")
    rho = fts.size(paper, cases=1).rho_ref
    out = {"rho_ref": rho, "paper": kmax_rows(fts.size(paper))}
    for name, section in (("box", box_of(rho)), ("physical", PHYSICAL)):
        sub = folder / name
        sub.mkdir()
        st = fts.load_scenario(scenario_file(sub, section))
        out[name] = kmax_rows(fts.size(st))
        veh = st.sizing_vehicle()
        out[f"{name}_set"] = st.required_set_for(veh).as_dict()
    return out


def y6() -> dict:
    """The Y6 sized to its bundled required set: partner K, throttle, λ's binding axis per loss."""
    st = fts.load_scenario("y6_coaxial_hover")
    veh = st.sizing_vehicle()
    R = st.required_set_for(veh)
    res = fts.size(st)
    rows = []
    for r in res.cases[0].results:
        fs = r.failure.failed_system(veh)
        lost = next(n for n in veh.names if n not in fs.names)
        partner = lost[0] + ("l" if lost[1] == "u" else "u")
        j = veh.index(partner)
        K = r.K[fs.live]
        lam = required_set_index(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0, R)
        rows.append(
            {
                "failure": str(r.failure),
                "partner": partner,
                "K": float(r.K[j]),
                "throttle": float(r.delta0[j] / veh.upper[j]),
                "lambda": lam.value,
                "binding": list(lam.binding_axes),
                "margins": [
                    m.as_dict() for m in axis_margins(fs.Bl * K, fs.Bnl * K, fs.lower, fs.upper, fs.u0, R)
                ],
            }
        )
    rho = fts.xacai(veh.Bl, veh.Bnl, veh.lower, veh.upper, veh.u0).value
    ball = fts.size_case(veh, "au:loss", alpha=0.25, rho_ref=rho, index="xacai", mode="lexicographic")
    j = veh.index("al")
    f = np.array([1.0, 100.0, 100.0, 100.0])
    rho_cm = fts.xacai(veh.Bl * f[:, None], veh.Bnl * f[:, None], veh.lower, veh.upper, veh.u0 * f).value
    return {
        "set": R.as_dict(),
        "rows": rows,
        "ball": {
            "rho_ref": rho,
            "rho_ref_Ncm": rho_cm,
            "K": float(ball.K[j]),
            "throttle": float(ball.delta0[j] / veh.upper[j]),
        },
    }


def _kmax_table(rows: list[dict], names) -> list[str]:
    head = "| α | " + " | ".join(names) + " | sized | not met |"
    sep = "|" + "---|" * (len(names) + 3)
    lines = [head, sep]
    for r in rows:
        ks = " | ".join(f"{r['kmax'].get(n, 1.0):.3f}" for n in names)
        lines.append(f"| {r['alpha']:g} | {ks} | {r['sized']} | {r['not_met']} |")
    return lines


def _template_text(t: dict) -> str:
    f = t["fields"]
    parts = []
    if f.get("thrust_headroom"):
        parts.append(f"thrust headroom {100 * f['thrust_headroom']:g} % of the weight")
    parts += [f"{a} {v:g} {ACCELERATION_UNITS[a]}" for a, v in f.get("accelerations", {}).items()]
    return ", ".join(parts)


def render(data: dict) -> str:
    t5, y = data["table5"], data["y6"]
    names = list(t5["paper"][0]["kmax"])
    phys = t5["physical_set"]
    lines = [
        "# Required sets in physical units",
        "",
        "<!-- generated by tools/make_required_set_tables.py; do not edit -->",
        "",
        "ACAI, XACAI and the exact index measure a *ball* about the trim u0 in a space whose",
        "axes carry N and N·m: the radius depends on the units, and one number bounds every",
        "axis alike. A required set R states per axis what must still be available after a",
        "failure, in physical units, and the index λ is the largest scale with u0 + λR",
        "attainable (λ ≥ 1: met). λ is a ratio of efforts on every axis: it does not change",
        "when an axis's unit does.",
        "",
        "## The index",
        "",
        "On one convex branch zonotope with facets ξ_f·x ≤ d_f (eq 1 of",
        "`ftsizing.controllability.indices.required_set`):",
        "",
        "    λ = min_f (d_f − ξ_f·u0) / h_R(ξ_f),   h_R(ξ) = Σ_i max(b_i ξ_i, −a_i ξ_i) (box)",
        "",
        "Why: a convex set Z holds u0 + λR (λ ≥ 0) exactly when its support function dominates",
        "that of u0 + λR in every direction, ξ·u0 + λ h_R(ξ) ≤ h_Z(ξ); for a polytope the facet",
        "normals suffice, and each facet gives λ ≤ (d_f − ξ_f·u0)/h_R(ξ_f). h_R > 0 because R holds",
        "0 inside (every extent > 0). With u0 outside Z some numerator is negative and so is λ:",
        "−λ is then the smallest μ for which u0 − μR reaches every facet's half-space, each on its",
        "own (a lower bound on the R-gauge distance from u0 to Z, equal to it when the nearest point",
        "lies on one facet). The formula is continuous across the boundary, Lipschitz in u0 with",
        "constant max_f 1/h_R(ξ_f), and its gradient is that of the active facet (envelope theorem):",
        "∂λ/∂u0 = −ξ/h_R(ξ), ∂λ/∂B_l,j = ξ δ*_j / h_R(ξ), with δ* the efforts at the touching point.",
        "",
        "On eq 33's nonlinear set (the union of branch zonotopes) λ is bracketed. The upper",
        "bound is the first exit of rays from u0 along R's vertices, the support points of the",
        "tightest facets, dense directions and a pattern search on the boundary of R. The lower",
        "bound is certified for a box R by subtracting the branches from u0 + λR one at a time",
        "along their own facets (an LP and a vertex enumeration per remaining piece; two branches",
        "that meet only along a shared face, the two arms of one surface at δ = 0, are covered",
        "together): it is tried just below the upper bound, and a piece left uncovered is a point",
        "outside the union, whose ray lowers the upper bound before the next try. An ellipsoid R",
        "keeps the older certificate, R split into boxes each inside one branch, with bisection.",
        "Where the bracket does not close to its tolerance the result says so (`exact` false, with",
        "the upper bound). Verdicts and sizing read the lower bound. The binding axes are those",
        "carrying at least 10 % of h_R at the binding",
        "facet, with the side of R (`Z-`: the up-thrust, body z pointing down).",
        "",
        "## Units",
        "",
        "Rescaling axis i (moments in N·cm: rows L, M, N of the model, of u0 and of R times 100)",
        "leaves every inclusion u0 + λR ⊂ A as it is, so λ, its binding axes, the verdicts and the",
        "sizing factors do not change (tests/test_required_set.py). A ball does change: the Y6's",
        f"nominal XACAI is {y['ball']['rho_ref']:.4f} in N·m, stopped by the yaw moments, and",
        f"{y['ball']['rho_ref_Ncm']:.3f} in N·cm, where thrust and yaw share the binding direction",
        f"({y['ball']['rho_ref_Ncm'] / y['ball']['rho_ref']:.1f} times larger).",
        "",
        "## Templates",
        "",
        "A scenario's `required_set:` may start from a family's defaults (`template:`) and",
        "override any axis. Each template and its source:",
        "",
        *[f"- `{name}`: {_template_text(t)}. Source: {t['source']}." for name, t in TEMPLATES.items()],
        "",
        LOOP_AND_FASTUAV,
        "## The Y6 coaxial hexacopter",
        "",
        f"Ball requirement (the papers'): ρ_ref = {y['ball']['rho_ref']:.3f} with moments in N·m "
        f"(set by yaw), {y['ball']['rho_ref_Ncm']:.2f} in N·cm. Sized to α = 0.25 after the loss "
        f"of `au`, the partner `al` gets K = {y['ball']['K']:.4f} and hovers at "
        f"{100 * y['ball']['throttle']:.1f} % throttle: no headroom.",
        "",
        "Required set (`scenarios/y6_coaxial_hover.yaml`, template `multirotor_hover`): 20 % "
        "thrust headroom, roll and pitch 2 rad/s², yaw 0.5 rad/s²; sized so that λ ≥ 1 after "
        "any single-rotor loss:",
        "",
        "| failure | partner | K | throttle in hover | λ | binding |",
        "|---|---|---|---|---|---|",
    ]
    for r in y["rows"]:
        lines.append(
            f"| {r['failure']} | {r['partner']} | {r['K']:.4f} | {100 * r['throttle']:.1f} % | "
            f"{r['lambda']:.4f} | {' '.join(r['binding'])} |"
        )
    lines += [
        "",
        "The throttle stays below 1/1.2 = 83.3 %: the 20 % headroom is there "
        "(tests/test_required_set.py checks it on the trim of the failed, resized vehicle).",
        "",
        "## Table 5 under required sets",
        "",
        f"The sizing paper's scenarios (`paper_sizing`), ρ_ref = {t5['rho_ref']:.4f}. K_max per "
        "effector for each α:",
        "",
        "**The paper's requirement**, XACAI ≥ α ρ_ref:",
        "",
        *_kmax_table(t5["paper"], names),
        "",
        "**α ρ_ref on each axis**: a box of half-width ρ_ref on X, L, M and N, λ ≥ α. On every "
        "facet normal the box asks h(ξ) = ρ_ref Σ|ξ_i| ≥ ρ_ref, more than the ball; but λ is "
        "measured in eq 33's nonlinear set (its branch zonotopes, as the exact index is) where "
        "XACAI measures the linearised one, so the two tables differ by the set as well as by the "
        "shape (the rudder needs less here at α = 1, the VTOL rotors more):",
        "",
        *_kmax_table(t5["box"], names),
        "",
        "**In physical terms**: "
        + ", ".join(f"{a} ±{p:.3g} {u}" for a, p, u in zip(phys["axes"], phys["plus"], phys["units"]))
        + " (0.1 g along X: a climb or acceleration margin in cruise; roll 2.5 rad/s² from "
        "MIL-F-8785C Class I, Category A, Level 1, 60° in 1.3 s read as a bang-bang roll; pitch "
        "1 rad/s² and yaw 0.5 rad/s²: this package's choice, the standards give those as "
        "responses, not accelerations), λ ≥ α. Chosen to show what the ball hides: it asks the "
        "same N·m of margin on roll and yaw whatever the inertias, where a designer asks for "
        "accelerations:",
        "",
        *_kmax_table(t5["physical"], names),
        "",
        "## Conclusions side by side",
        "",
        "| α | paper: largest K_max | box α ρ_ref: largest K_max | physical: largest K_max |",
        "|---|---|---|---|",
    ]
    for p, b, q in zip(t5["paper"], t5["box"], t5["physical"]):

        def top(r):
            k = max(r["kmax"], key=r["kmax"].get)
            return f"{k} {r['kmax'][k]:.3f} ({r['drivers'].get(k, '')})"

        lines.append(f"| {p['alpha']:g} | {top(p)} | {top(b)} | {top(q)} |")
    p1, q1 = t5["paper"][0], t5["physical"][0]

    def lead(r):
        k = max(r["kmax"], key=r["kmax"].get)
        return k, r["kmax"][k], r["drivers"].get(k, "")

    (pk, pv, pd), (qk, qv, qd) = lead(p1), lead(q1)
    resized = [n for n in names if p1["kmax"][n] >= 1.0005]  # as the tables round: 1.001 and up
    kept = [n for n in resized if q1["kmax"][n] < 1.0005]
    lines += [
        "",
        f"At α = 1 the paper's requirement resizes {', '.join(resized)}, led by {pk} "
        f"(K_max {pv:.3f}, driven by {pd}). Stated in physical terms the requirement asks "
        "moments in proportion to the inertias and a force margin along X of its own: the largest "
        f"K_max is {qk} {qv:.3f} (driven by {qd})"
        + (f", and {', '.join(kept)} {'needs' if len(kept) == 1 else 'need'} no resizing" if kept else "")
        + ". The binding failure and the size of the resizing both move: a ball in mixed "
        "units does not rank failures the way per-axis requirements do.",
        "",
        "The numbers above are recomputed by `tools/make_required_set_tables.py`;",
        "tests/test_required_set_docs.py recomputes some of them and compares with this page.",
        "",
        "<!-- data",
        json.dumps(data, sort_keys=True),
        "-->",
        "",
    ]
    return "\n".join(lines)


def page_data(text: str) -> dict:
    """The data block a rendered page closes with."""
    start = text.index("<!-- data\n") + len("<!-- data\n")
    return json.loads(text[start : text.index("\n-->", start)])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/required_sets.md")
    ap.add_argument("--render-only", action="store_true", help="re-render the page from its own data block")
    args = ap.parse_args(argv)
    if args.render_only:
        data = page_data(Path(args.out).read_text(encoding="utf-8"))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            data = {"table5": table5(Path(tmp)), "y6": y6()}
    Path(args.out).write_text(render(data), encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
