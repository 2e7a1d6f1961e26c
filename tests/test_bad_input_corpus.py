"""A corpus of bad inputs through the command line: at least 150 cases.

Every case writes its files into a fresh folder, runs ``ftsizing`` in-process
there, and asserts the promise: the documented exit status (2 for bad input),
no traceback, one line naming the file that holds the mistake and the field
inside it (or the command-line option), and nothing written or changed on disk.

The cases are mutations of two bundled models (the hexacopter PNPNPN, hover, and
the hybrid FW-VTOL, cruise) and of small scenarios written around them.
"""

from __future__ import annotations

import copy
import hashlib
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import yaml

import ftsizing as fts
from ftsizing.cli import main

ROOT = Path(fts.__file__).resolve().parents[2]
NAN, INF = float("nan"), float("inf")


def _read(kind: str, name: str) -> dict:
    return yaml.safe_load((ROOT / kind / f"{name}.yaml").read_text(encoding="utf-8"))


HEX = _read("models", "hexacopter_pnpnpn")
HYB = _read("models", "hybrid_fw_vtol")
CASE_STUDY = _read("scenarios", "paper_case_study")


@dataclass
class Case:
    """One bad input: files to write (name -> mapping or raw text), the command, the verdict.

    ``where``: the text the error line must hold, ``<file>: <field>``, or the option.
    """

    id: str
    files: dict
    argv: list
    where: str
    status: int = 2
    also: list = field(default_factory=list)


CASES: list[Case] = []


def _add(*args, **kwargs) -> None:
    CASES.append(Case(*args, **kwargs))


def _edit(base: dict, edit) -> dict:
    data = copy.deepcopy(base)
    edit(data)
    return data


def _set(path: str, value):
    """An edit setting the dotted ``path`` (list indices as numbers) to ``value``."""

    def edit(data):
        *head, last = [int(p) if p.isdigit() else p for p in path.split(".")]
        for p in head:
            data = data[p]
        data[last] = value

    return edit


def _drop(path: str):
    def edit(data):
        *head, last = [int(p) if p.isdigit() else p for p in path.split(".")]
        for p in head:
            data = data[p]
        del data[last]

    return edit


def _scenario(**fields) -> dict:
    return {"name": "s", "vehicle": "v.yaml", "failures": ["none"], **fields}


# --------------------------------------------------------------- model files
def model_case(id_, edit, where, base=HEX, failures=("none",)):
    """A model mutation, named by a scenario through a relative path: the model file is blamed."""
    files = {
        "v.yaml": _edit(base, edit) if callable(edit) else edit,
        "s.yaml": _scenario(failures=list(failures)),
    }
    _add(f"model-{id_}", files, ["assess", "s.yaml"], where)


MODEL_EDITS = [
    ("mass-missing", _drop("mass_kg"), "v.yaml: mass_kg"),
    ("mass-misspelt", lambda d: d.update(mass_kgs=d.pop("mass_kg")), "v.yaml: mass_kgs"),
    ("mass-bool", _set("mass_kg", True), "v.yaml: mass_kg"),
    ("mass-negative", _set("mass_kg", -1.0), "v.yaml: mass_kg"),
    ("mass-zero", _set("mass_kg", 0.0), "v.yaml: mass_kg"),
    ("mass-nan", _set("mass_kg", NAN), "v.yaml: mass_kg"),
    ("mass-inf", _set("mass_kg", INF), "v.yaml: mass_kg"),
    ("mass-text", _set("mass_kg", "1.5 kg"), "v.yaml: mass_kg"),
    ("mass-list", _set("mass_kg", [1.5]), "v.yaml: mass_kg"),
    ("name-missing", _drop("name"), "v.yaml: name"),
    ("unknown-top-field", _set("wingspan_m", 1.0), "v.yaml: wingspan_m"),
    ("inertia-missing", _drop("inertia_kg_m2"), "v.yaml: inertia_kg_m2"),
    ("ixx-inf", _set("inertia_kg_m2.Ixx", INF), "v.yaml: inertia_kg_m2.Ixx"),
    ("ixx-nan", _set("inertia_kg_m2.Ixx", NAN), "v.yaml: inertia_kg_m2.Ixx"),
    ("ixx-zero", _set("inertia_kg_m2.Ixx", 0.0), "v.yaml: inertia_kg_m2.Ixx"),
    ("ixx-bool", _set("inertia_kg_m2.Ixx", True), "v.yaml: inertia_kg_m2.Ixx"),
    ("izz-missing", _drop("inertia_kg_m2.Izz"), "v.yaml: inertia_kg_m2.Izz"),
    ("inertia-unknown", _set("inertia_kg_m2.Ixy", 0.0), "v.yaml: inertia_kg_m2.Ixy"),
    ("theta0-nan", _set("flight_condition.theta0_deg", NAN), "v.yaml: flight_condition.theta0_deg"),
    ("g-inf", _set("flight_condition.g_m_s2", INF), "v.yaml: flight_condition.g_m_s2"),
    ("g-zero", _set("flight_condition.g_m_s2", 0.0), "v.yaml: flight_condition.g_m_s2"),
    ("speed-negative", _set("flight_condition.u_b0_m_s", -1.0), "v.yaml: flight_condition.u_b0_m_s"),
    ("speed-missing", _drop("flight_condition.u_b0_m_s"), "v.yaml: flight_condition.u_b0_m_s"),
    ("speed-bool", _set("flight_condition.u_b0_m_s", False), "v.yaml: flight_condition.u_b0_m_s"),
    (
        "density-zero",
        _set("flight_condition.air_density_kg_m3", 0.0),
        "v.yaml: flight_condition.air_density_kg_m3",
    ),
    ("flight-unknown", _set("flight_condition.speed", 3.0), "v.yaml: flight_condition.speed"),
    ("a-short", lambda d: d["state_matrix"].pop(), "v.yaml: state_matrix"),
    ("a-narrow", lambda d: [r.pop() for r in d["state_matrix"]], "v.yaml: state_matrix"),
    ("a-ragged", lambda d: d["state_matrix"][3].pop(), "v.yaml: state_matrix"),
    ("a-nan", _set("state_matrix.0.0", NAN), "v.yaml: state_matrix"),
    ("a-inf", _set("state_matrix.2.1", -INF), "v.yaml: state_matrix"),
    ("a-bool", _set("state_matrix.1.1", True), "v.yaml: state_matrix"),
    ("a-text", _set("state_matrix.1.1", "x"), "v.yaml: state_matrix"),
    ("a-flat", _set("state_matrix", [0.0] * 81), "v.yaml: state_matrix"),
    ("axes-unknown", _set("authority_axes", ["Q", "L", "M", "N"]), "v.yaml: authority_axes"),
    ("axes-empty", _set("authority_axes", []), "v.yaml: authority_axes"),
    ("axes-one", _set("authority_axes", ["Z"]), "v.yaml: authority_axes"),
    ("axes-twice", _set("authority_axes", ["Z", "Z", "L", "M"]), "v.yaml: authority_axes"),
    ("axes-text", _set("authority_axes", "Z L M N"), "v.yaml: authority_axes"),
    ("effort-method", _set("nominal_effort.method", "thrust"), "v.yaml: nominal_effort.method"),
    (
        "effort-axis",
        _set("nominal_effort", {"method": "explicit", "efforts": {"Q": 1.0}}),
        "v.yaml: nominal_effort.efforts",
    ),
    (
        "effort-nan",
        _set("nominal_effort", {"method": "explicit", "efforts": {"Z": NAN}}),
        "v.yaml: nominal_effort.efforts",
    ),
    (
        "effort-drag-no-area",
        _set("nominal_effort", {"method": "cruise_drag", "cd0": 0.03}),
        "v.yaml: nominal_effort",
    ),
    ("effectors-empty", _set("effectors", []), "v.yaml: effectors"),
    ("effectors-too-few", lambda d: d.update(effectors=d["effectors"][:2]), "v.yaml: effectors"),
    ("effectors-mapping", _set("effectors", {"f1": {}}), "v.yaml: effectors"),
    ("effector-name-missing", _drop("effectors.0.name"), "v.yaml: effectors[0].name"),
    ("effector-name-space", _set("effectors.1.name", "f 2"), "v.yaml: effectors[1].name"),
    ("effector-name-digit", _set("effectors.1.name", "2f"), "v.yaml: effectors[1].name"),
    ("effector-duplicate", _set("effectors.1.name", "f1"), "v.yaml: effectors"),
    ("effector-kind", _set("effectors.0.kind", "flap"), "v.yaml: effectors[0].kind"),
    ("effector-unknown-field", _set("effectors.2.gain", 1.0), "v.yaml: effectors[2].gain"),
    ("limits-reversed", _set("effectors.0.limits_N", [6.0, 0.0]), "v.yaml: effectors[0]"),
    ("limits-equal", _set("effectors.0.limits_N", [2.0, 2.0]), "v.yaml: effectors[0]"),
    ("limits-nan", _set("effectors.0.limits_N", [0.0, NAN]), "v.yaml: effectors[0].limits_N"),
    ("limits-inf", _set("effectors.0.limits_N", [0.0, INF]), "v.yaml: effectors[0].limits_N"),
    ("limits-bool", _set("effectors.0.limits_N", [False, True]), "v.yaml: effectors[0].limits_N"),
    ("limits-three", _set("effectors.0.limits_N", [0.0, 1.0, 2.0]), "v.yaml: effectors[0].limits_N"),
    ("limits-one", _set("effectors.0.limits_N", [1.0]), "v.yaml: effectors[0].limits_N"),
    ("limits-two-units", _set("effectors.0.limits_deg", [-1.0, 1.0]), "v.yaml: effectors[0]"),
    ("limits-none", _drop("effectors.0.limits_N"), "v.yaml: effectors[0]"),
    (
        "limits-rad",
        lambda d: d["effectors"][0].update(limits_rad=d["effectors"][0].pop("limits_N")),
        "v.yaml: effectors[0].limits_rad",
    ),
    ("derivative-axis", _set("effectors.0.derivatives.Q", 1.0), "v.yaml: effectors[0].derivatives"),
    ("derivative-nan", _set("effectors.3.derivatives.Z", NAN), "v.yaml: effectors[3].derivatives"),
    ("derivative-inf", _set("effectors.3.derivatives.N", INF), "v.yaml: effectors[3].derivatives"),
    ("derivative-bool", _set("effectors.3.derivatives.N", True), "v.yaml: effectors[3].derivatives"),
    ("derivative-text", _set("effectors.3.derivatives.N", "0.1 Nm"), "v.yaml: effectors[3].derivatives"),
    ("derivatives-missing", _drop("effectors.4.derivatives"), "v.yaml: effectors[4].derivatives"),
    ("even-axis", _set("effectors.0.even", ["W"]), "v.yaml: effectors[0].even"),
    ("partner-self", _set("effectors.0.partner", "f1"), "v.yaml: effectors[0].partner"),
    ("partner-unknown", _set("effectors.0.partner", "f9"), "v.yaml: effectors[0].partner"),
    ("partner-one-way", _set("effectors.0.partner", "f4"), "v.yaml: effectors[0].partner"),
    ("mass-quoted", _set("mass_kg", "1.2"), "v.yaml: mass_kg"),
    ("limits-quoted", _set("effectors.0.limits_N", ["0", "7.85"]), "v.yaml: effectors[0].limits_N"),
    ("derivative-quoted", _set("effectors.0.derivatives.Z", "-1"), "v.yaml: effectors[0].derivatives"),
    ("basis-arm-zero", _set("effectors.0.basis.arm_m", 0.0), "v.yaml: effectors[0].basis.arm_m"),
    ("basis-arm-negative", _set("effectors.0.basis.arm_m", -0.225), "v.yaml: effectors[0].basis.arm_m"),
    ("basis-spin-two", _set("effectors.0.basis.spin", 2), "v.yaml: effectors[0].basis.spin"),
    ("basis-azimuth-moved", _set("effectors.0.basis.azimuth_deg", 90.0), "v.yaml: effectors[0].derivatives"),
]
for _id, _e, _w in MODEL_EDITS:
    model_case(_id, _e, _w)

HYB_EDITS = [
    ("hyb-partner-rotor", _set("effectors.0.partner", "tau1"), "v.yaml: effectors[0].partner"),
    ("hyb-partner-self", _set("effectors.2.partner", "eta1"), "v.yaml: effectors[2].partner"),
    ("hyb-partner-not-mutual", _set("effectors.0.partner", "eta1"), "v.yaml: effectors[0].partner"),
    ("hyb-limits-reversed-deg", _set("effectors.1.limits_deg", [25, -25]), "v.yaml: effectors[1]"),
    ("hyb-wing-area-zero", _set("nominal_effort.wing_area_m2", 0.0), "v.yaml: nominal_effort.wing_area_m2"),
    ("hyb-cd0-inf", _set("nominal_effort.cd0", INF), "v.yaml: nominal_effort.cd0"),
    ("hyb-even-unknown", _set("effectors.0.even", ["X", "Q"]), "v.yaml: effectors[0].even"),
    ("hyb-derivative-1e308", _set("effectors.0.derivatives.L", 1e308), "v.yaml: effectors[0].derivatives"),
    (
        "hyb-derivative-over-inertia",
        _set("effectors.4.derivatives.N", 1.7e308),
        "v.yaml: effectors[4].derivatives",
    ),
    (
        "hyb-surface-limits-N",
        lambda d: d["effectors"][0].update(limits_N=d["effectors"][0].pop("limits_deg")),
        "v.yaml: effectors[0]",
    ),
]
for _id, _e, _w in HYB_EDITS:
    model_case(_id, _e, _w, base=HYB)

# raw text model files: syntax errors keep their line and column
model_case("yaml-unclosed", "name: v\neffectors: [\n  {name: a,\n", "v.yaml: line 4, column 1")
model_case("yaml-tab", "name: v\n\tmass_kg: 1\n", "v.yaml: line 2, column 1")
model_case("yaml-bad-indent", "name: v\nmass_kg: 1\n  inertia_kg_m2: 2\n", "v.yaml: line 3")
model_case("yaml-empty", "", "v.yaml: empty file")
model_case("yaml-list", "- name: v\n", "v.yaml: expected a mapping")
model_case("yaml-scalar", "just text\n", "v.yaml: expected a mapping")

# failure strings against the model (the scenario holds the mistake)
FAILURES = [
    ("unknown-effector", "f9:loss", "s.yaml: failures[0]"),
    ("unreadable", "f1:stuck", "s.yaml: failures[0]"),
    ("loss-above-one", "f1:loss=1.5", "s.yaml: failures[0]"),
    ("loss-negative", "f1:loss=-0.1", "s.yaml: failures[0]"),
    ("twice", "f1:loss, f1:lock@1N", "s.yaml: failures[0]"),
    ("lock-deg-on-newtons", "f1:lock@+25deg", "s.yaml: failures[0]"),
    ("lock-rad-on-newtons", "f1:lock@0.5rad", "s.yaml: failures[0]"),
    ("lock-outside", "f1:lock@9N", "s.yaml: failures[0]"),
    ("lock-nan", "f1:lock@nan", "s.yaml: failures[0]"),
    ("lock-inf", "f1:lock@inf", "s.yaml: failures[0]"),
    ("lock-no-position", "f1:lock@", "s.yaml: failures[0]"),
    ("lock-unit-unknown", "f1:lock@3parsec", "s.yaml: failures[0]"),
]
for _id, _f, _w in FAILURES:
    _add(f"failure-{_id}", {"v.yaml": HEX, "s.yaml": _scenario(failures=[_f])}, ["assess", "s.yaml"], _w)
for _id, _f in [
    ("hyb-lock-outside", "rho1:lock@+40deg"),
    ("hyb-lock-newtons", "rho1:lock@2N"),
    ("hyb-lock-setting-rad", "tau1:lock@0.5rad"),
    ("hyb-lock-setting-deg", "tau1:lock@5deg"),
    ("hyb-lock-setting-above", "tau1:lock@1.5"),
]:
    _add(
        f"failure-{_id}",
        {"v.yaml": HYB, "s.yaml": _scenario(failures=[_f])},
        ["assess", "s.yaml"],
        "s.yaml: failures[0]",
    )


# --------------------------------------------------------------- scenario files
def scenario_case(id_, scenario, where, argv=("assess",), model=HEX, extra=None):
    files = {"v.yaml": model, "s.yaml": scenario, **(extra or {})}
    _add(f"scenario-{id_}", files, [*argv, "s.yaml"], where)


SIZED = dict(reference={"vehicle": "v.yaml"}, sizing={"cases": [1.0]})
SCENARIOS = [
    ("name-missing", {"vehicle": "v.yaml"}, "s.yaml: name"),
    ("name-path", _scenario(name="x/../../../escaped"), "s.yaml: name"),
    ("name-backslash", _scenario(name="x\\..\\escaped"), "s.yaml: name"),
    ("name-dot", _scenario(name=".hidden"), "s.yaml: name"),
    ("name-empty", _scenario(name=""), "s.yaml: name"),
    ("name-number", _scenario(name=3), "s.yaml: name"),
    ("no-vehicle", {"name": "s", "failures": ["none"]}, "s.yaml: vehicle"),
    ("vehicle-and-vehicles", _scenario(vehicles=["v.yaml"]), "s.yaml: vehicle"),
    ("vehicles-empty", {"name": "s", "vehicles": [], "failures": ["none"]}, "s.yaml: vehicles"),
    ("vehicle-unknown", _scenario(vehicle="no_such_plane"), "s.yaml: vehicle"),
    ("vehicle-missing-file", _scenario(vehicle="sub/none.yaml"), "s.yaml: vehicle"),
    ("vehicle-number", _scenario(vehicle=5), "s.yaml: vehicle"),
    ("unknown-field", _scenario(sizng={"cases": [1.0]}), "s.yaml: sizng"),
    ("failures-text", _scenario(failures="f1:loss"), "s.yaml: failures"),
    ("entry-both", _scenario(failures=[{"case": "f1:loss", "enumerate": {}}]), "s.yaml: failures[0]"),
    ("entry-neither", _scenario(failures=[{"label": "x"}]), "s.yaml: failures[0]"),
    (
        "entry-vehicle",
        _scenario(failures=[{"case": "f1:loss", "vehicles": ["other"]}]),
        "s.yaml: failures[0].vehicles",
    ),
    (
        "entry-unknown-field",
        _scenario(failures=[{"case": "f1:loss", "vehicel": ["v"]}]),
        "s.yaml: failures[0].vehicel",
    ),
    (
        "enumerate-order-11",
        _scenario(failures=[{"enumerate": {"orders": [11]}}]),
        "s.yaml: failures[0].enumerate",
    ),
    (
        "enumerate-order-0",
        _scenario(failures=[{"enumerate": {"orders": [0]}}]),
        "s.yaml: failures[0].enumerate.orders",
    ),
    (
        "enumerate-order-bool",
        _scenario(failures=[{"enumerate": {"orders": [True]}}]),
        "s.yaml: failures[0].enumerate.orders",
    ),
    (
        "enumerate-mode",
        _scenario(failures=[{"enumerate": {"modes": ["lok"]}}]),
        "s.yaml: failures[0].enumerate.modes",
    ),
    (
        "enumerate-kind",
        _scenario(failures=[{"enumerate": {"kinds": ["wing"]}}]),
        "s.yaml: failures[0].enumerate.kinds",
    ),
    (
        "enumerate-no-surface",
        _scenario(failures=[{"enumerate": {"kinds": ["surface"]}}]),
        "s.yaml: failures[0].enumerate",
    ),
    ("enumerate-effector", _scenario(failures=[{"enumerate": {"effectors": ["zz"]}}]), "s.yaml: failures[0]"),
    (
        "enumerate-effectors-empty",
        _scenario(failures=[{"enumerate": {"effectors": []}}]),
        "s.yaml: failures[0]",
    ),
    ("k-cap-below-one", _scenario(requirement={"k_cap": 0.5}), "s.yaml: requirement.k_cap"),
    ("k-cap-inf", _scenario(requirement={"k_cap": INF}), "s.yaml: requirement.k_cap"),
    ("k-cap-bool", _scenario(requirement={"k_cap": True}), "s.yaml: requirement.k_cap"),
    ("alpha-min-two", _scenario(requirement={"alpha_min": 2.0}), "s.yaml: requirement.alpha_min"),
    ("alpha-min-nan", _scenario(requirement={"alpha_min": NAN}), "s.yaml: requirement.alpha_min"),
    ("rank-tol-inf", _scenario(requirement={"rank_tol": INF}), "s.yaml: requirement.rank_tol"),
    ("rank-tol-zero", _scenario(requirement={"rank_tol": 0.0}), "s.yaml: requirement.rank_tol"),
    ("degenerate", _scenario(requirement={"degenerate": "max"}), "s.yaml: requirement.degenerate"),
    ("index", _scenario(requirement={"index": "acia"}), "s.yaml: requirement.index"),
    ("requirement-unknown", _scenario(requirement={"kcap": 2}), "s.yaml: requirement.kcap"),
    ("reference-both", _scenario(reference={"vehicle": "v.yaml", "value": 1.0}), "s.yaml: reference"),
    ("reference-none", _scenario(reference={}), "s.yaml: reference"),
    ("reference-value-inf", _scenario(reference={"value": INF}), "s.yaml: reference.value"),
    ("reference-value-negative", _scenario(reference={"value": -1.0}), "s.yaml: reference.value"),
    ("reference-value-bool", _scenario(reference={"value": True}), "s.yaml: reference.value"),
    ("reference-vehicle", _scenario(reference={"vehicle": "no_such_plane"}), "s.yaml: reference.vehicle"),
    ("reference-exclude", _scenario(reference={"vehicle": "v.yaml", "exclude": ["zz"]}), "s.yaml: reference"),
    ("reference-only", _scenario(reference={"vehicle": "v.yaml", "only": ["zz"]}), "s.yaml: reference"),
]
for _id, _s, _w in SCENARIOS:
    scenario_case(_id, _s, _w)

SIZING = [
    ("cases-empty", {"cases": []}, "s.yaml: sizing.cases"),
    ("cases-missing", {"lam": 1e-6}, "s.yaml: sizing.cases"),
    ("alpha-inf", {"cases": [INF]}, "s.yaml: sizing.cases[0]"),
    ("alpha-nan", {"cases": [{"alpha": NAN}]}, "s.yaml: sizing.cases[0].alpha"),
    ("alpha-bool", {"cases": [True]}, "s.yaml: sizing.cases[0]"),
    ("alpha-negative", {"cases": [{"alpha": -0.5}]}, "s.yaml: sizing.cases[0].alpha"),
    ("lam-inf", {"cases": [1.0], "lam": INF}, "s.yaml: sizing.lam"),
    ("eps-nan", {"cases": [1.0], "eps": NAN}, "s.yaml: sizing.eps"),
    ("mode", {"cases": [1.0], "mode": "greedy"}, "s.yaml: sizing.mode"),
    ("index", {"cases": [1.0], "index": "acia"}, "s.yaml: sizing.index"),
    ("compare", {"cases": [1.0], "compare": ["foo"]}, "s.yaml: sizing.compare"),
    ("k-cap-inf", {"cases": [1.0], "k_cap": INF}, "s.yaml: sizing.k_cap"),
    ("k-cap-effector", {"cases": [1.0], "k_cap": {"zz": 2.0}}, "s.yaml: sizing.k_cap"),
    ("k-cap-effector-inf", {"cases": [1.0], "k_cap": {"f1": INF}}, "s.yaml: sizing.k_cap"),
    ("frozen", {"cases": [1.0], "frozen": ["zz"]}, "s.yaml: sizing.frozen"),
    ("vehicle", {"cases": [1.0], "vehicle": "other"}, "s.yaml: sizing.vehicle"),
    ("unknown-field", {"cases": [1.0], "alpah": 1.0}, "s.yaml: sizing.alpah"),
]
for _id, _sz, _w in SIZING:
    scenario_case(f"sizing-{_id}", _scenario(reference={"vehicle": "v.yaml"}, sizing=_sz), _w, argv=("size",))
scenario_case("sizing-no-reference", _scenario(sizing={"cases": [1.0]}), "s.yaml: reference", argv=("size",))

# the loop's sections, on a copy of the case study whose model sits next to it
HYB_STUDY = {
    **CASE_STUDY,
    "vehicle": "v.yaml",
    "reference": {"vehicle": "v.yaml", "exclude": ["tau1", "tau2", "tau3", "tau4"]},
    "outputs": {"assessment": None},
}


def _study(**sections):
    data = copy.deepcopy(HYB_STUDY)
    for key, value in sections.items():
        data[key] = {**data.get(key, {}), **value} if isinstance(value, dict) else value
    return data


MDAO = [
    ("alpha-inf", dict(mdao={"alpha": INF}), "s.yaml: mdao.alpha"),
    ("case-9", dict(mdao={"case": 9}), "s.yaml: mdao.case"),
    (
        "effector-group-unknown-effector",
        dict(mdao={"effector_groups": {"aileron": ["rho1", "zz"]}}),
        "s.yaml: mdao",
    ),
    ("oswald-inf", dict(mdao={"design": {"wing": {"area_m2": 0.31, "oswald": INF}}}), "s.yaml: mdao.design"),
    ("solver-maxiter", dict(mdao={"solver": {"maxiter": 0}}), "s.yaml: mdao.solver"),
    ("mdao-unknown", dict(mdao={"cases": 1}), "s.yaml: mdao.cases"),
]
for _id, _kw, _w in MDAO:
    scenario_case(f"mdao-{_id}", _study(**_kw), _w, argv=("run", "--out", "r"), model=HYB)

DOE_VAR = {"name": "data:geometry:vtol:rotor:x_arm", "lower": 0.35, "upper": 0.6, "units": "m"}
DOE = [
    ("units-parsec", {**DOE_VAR, "units": "parsec"}, "s.yaml: doe.design_variables[0]"),
    ("units-seconds", {**DOE_VAR, "units": "s"}, "s.yaml: doe.design_variables[0].units"),
    ("reversed", {**DOE_VAR, "lower": 0.6, "upper": 0.35}, "s.yaml: doe.design_variables[0]"),
    ("lower-inf", {**DOE_VAR, "lower": -INF}, "s.yaml: doe.design_variables[0].lower"),
    ("arm-negative", {**DOE_VAR, "lower": -0.5, "upper": 0.3}, "s.yaml: doe.design_variables[0].lower"),
    ("lower-quoted", {**DOE_VAR, "lower": "0.35"}, "s.yaml: doe.design_variables[0].lower"),
    (
        "unknown-variable",
        {**DOE_VAR, "name": "data:geometry:nothing"},
        "s.yaml: doe.design_variables[0].name",
    ),
]
for _id, _v, _w in DOE:
    scenario_case(
        f"doe-{_id}",
        _study(doe={"generator": "lhs", "samples": 2, "design_variables": [_v]}),
        _w,
        argv=("doe", "--out", "r"),
        model=HYB,
    )
scenario_case(
    "doe-no-variables",
    _study(doe={"design_variables": []}),
    "s.yaml: doe.design_variables",
    argv=("doe", "--out", "r"),
    model=HYB,
)
scenario_case(
    "doe-generator",
    _study(doe={"generator": "sobol", "design_variables": [DOE_VAR]}),
    "s.yaml: doe.generator",
    argv=("doe", "--out", "r"),
    model=HYB,
)

# raw text scenarios
for _id, _text, _w in [
    ("yaml-unclosed", "name: s\nvehicle: v.yaml\nfailures: [none\n", "s.yaml: line 4, column 1"),
    ("yaml-duplicate-colon", "name: s: t\nvehicle: v.yaml\n", "s.yaml: line 1"),
    ("yaml-empty", "", "s.yaml: empty file"),
    ("yaml-list", "- name: s\n", "s.yaml: expected a mapping"),
    ("yaml-key-twice", "name: s\nvehicle: v.yaml\nname: t\n", "s.yaml: line 3, column 1"),
]:
    scenario_case(_id, _text, _w)
_add("scenario-is-a-model", {"v.yaml": HEX}, ["assess", "v.yaml"], "v.yaml: this is a model file")
_add(
    "scenario-two-models-one-name",
    {"v.yaml": HEX, "w.yaml": HEX, "s.yaml": {"name": "s", "vehicles": ["v.yaml", "w.yaml"]}},
    ["assess", "s.yaml"],
    "s.yaml: vehicles[1]",
)
_add(
    "scenario-model-in-subfolder",
    {"sub/v.yaml": _edit(HEX, _drop("mass_kg")), "sub/s.yaml": _scenario()},
    ["assess", "sub/s.yaml"],
    "v.yaml: mass_kg",
)
_add("scenario-no-such-file", {}, ["assess", "nothing.yaml"], "nothing.yaml")
_add("check-no-such-file", {}, ["check", "nothing.yaml"], "nothing.yaml")
_add(
    "check-bad-model",
    {"v.yaml": _edit(HEX, _set("effectors.0.partner", "f1"))},
    ["check", "v.yaml"],
    "v.yaml: effectors[0].partner",
)
_add(
    "check-bad-doe",
    {"v.yaml": HYB, "s.yaml": _study(doe={"design_variables": [{**DOE_VAR, "units": "parsec"}]})},
    ["check", "s.yaml"],
    "s.yaml: doe.design_variables[0].units",
)
_add(
    "check-bad-audit",
    {"v.yaml": HEX, "s.yaml": _scenario(audit={"scenarios": ["nothing.yaml"]})},
    ["check", "s.yaml"],
    "nothing.yaml",
)
_add("scenario-unknown-name", {}, ["assess", "no_such_scenario"], "no_such_scenario")

# --------------------------------------------------------------- commands and options
GOOD = {"v.yaml": HEX, "s.yaml": _scenario(**SIZED)}
for _cmd, _where in [
    ("run", "s.yaml: mdao"),
    ("doe", "s.yaml: mdao"),
    ("evaluate", "s.yaml: evaluation"),
    ("audit", "s.yaml: audit"),
]:
    _add(f"command-{_cmd}-undeclared", GOOD, [_cmd, "s.yaml"], _where, also=["supports: assess, size"])
_add(
    "command-size-undeclared",
    {"v.yaml": HEX, "s.yaml": _scenario()},
    ["size", "s.yaml"],
    "s.yaml: sizing",
    also=["supports: assess"],
)
_add(
    "command-size-bundled-undeclared", {}, ["size", "paper_lock_in_place"], "paper_lock_in_place.yaml: sizing"
)
_add("command-assess-scheduled", {}, ["assess", "paper_lpc_envelope"], "paper_lpc_envelope.yaml: vehicles")

OPTIONS = [
    ("case-5", ["size", "s.yaml", "--case", "5"], "--case"),
    ("case-0", ["size", "s.yaml", "--case", "0"], "--case"),
    ("case-negative", ["size", "s.yaml", "--case", "-1"], "--case"),
    ("case-twice", ["size", "s.yaml", "--case", "1", "--case", "1"], "--case"),
    ("index", ["size", "s.yaml", "--index", "acia"], "--index"),
    ("assess-index", ["assess", "s.yaml", "--index", "acai"], "--index: "),
    ("json-proc", ["assess", "s.yaml", "--json", "/proc/x.json"], "x.json: --json"),
    ("csv-proc", ["assess", "s.yaml", "--csv", "/proc/x.csv"], "x.csv: --csv"),
    ("json-under-file", ["assess", "s.yaml", "--json", "v.yaml/x.json"], "x.json: --json"),
    ("json-deep-under-file", ["assess", "s.yaml", "--json", "v.yaml/a/b/x.json"], "x.json: --json"),
    ("json-directory", ["assess", "s.yaml", "--json", ".", "--force"], ".: --json"),
    ("json-dev-full", ["assess", "s.yaml", "--json", "/dev/full", "--force"], "/dev/full: --json"),
    ("json-exists", ["assess", "s.yaml", "--json", "v.yaml"], "v.yaml: --json"),
    ("json-equals-csv", ["assess", "s.yaml", "--json", "o.txt", "--csv", "o.txt"], "o.txt: --csv"),
    ("json-equals-csv-spelt", ["assess", "s.yaml", "--json", "o.txt", "--csv", "./o.txt"], "o.txt: --csv"),
    ("size-json-equals-csv", ["size", "s.yaml", "--json", "o", "--csv", "o", "--out", "r"], "o: --csv"),
    ("size-out-proc", ["size", "s.yaml", "--out", "/proc/run"], "/proc/run: --out"),
    ("size-out-under-file", ["size", "s.yaml", "--out", "v.yaml/run"], "run: --out"),
    ("size-out-file", ["size", "s.yaml", "--out", "v.yaml"], "v.yaml: --out"),
    ("size-out-not-empty", ["size", "s.yaml", "--out", "."], ".: --out"),
    ("size-json-proc", ["size", "s.yaml", "--json", "/proc/s.json", "--out", "r"], "s.json: --json"),
    (
        "size-csv-dev-full",
        ["size", "s.yaml", "--csv", "/dev/full", "--force", "--out", "r"],
        "/dev/full: --csv",
    ),
    (
        "size-json-inside-out",
        ["size", "s.yaml", "--out", "r", "--json", "r/sizing.json"],
        "sizing.json: --json",
    ),
    ("size-csv-inside-out", ["size", "s.yaml", "--out", "r", "--csv", "r/sub/t.csv"], "t.csv: --csv"),
    ("size-json-exists", ["size", "s.yaml", "--json", "s.yaml", "--out", "r"], "s.yaml: --json"),
    ("evaluate-workers", ["evaluate", "s.yaml", "--workers", "0"], "--workers"),
    ("report-missing", ["report", "nowhere"], "nowhere: RUN_DIR"),
    ("report-not-a-run", ["report", "."], ".: RUN_DIR"),
]
for _id, _argv, _w in OPTIONS:
    _add(f"option-{_id}", GOOD, _argv, _w)

# a default run root that is a regular file: refused before the run, nothing written
_add(
    "option-default-root-is-a-file",
    {**GOOD, "ftsizing-runs": "a file\n"},
    ["size", "s.yaml"],
    "ftsizing-runs: --out",
)
_add("option-run-out-proc", {}, ["run", "paper_case_study", "--out", "/proc/run"], "/proc/run: --out")

# argparse's own refusals (usage line, then one error line; status 2)
for _id, _argv in [
    ("case-text", ["size", "s.yaml", "--case", "one"]),
    ("unknown-option", ["assess", "s.yaml", "--bogus"]),
    ("no-scenario", ["size"]),
    ("unknown-command", ["sise", "s.yaml"]),
    ("schema-kind", ["schema", "vehicle"]),
    ("workers-text", ["evaluate", "s.yaml", "--workers", "many"]),
]:
    _add(f"argparse-{_id}", GOOD, _argv, "error:")


# --------------------------------------------------------------- the runner
def _snapshot(folder: Path) -> dict:
    """Every file and folder under ``folder``: its size, mtime and content hash."""
    out = {}
    for p in sorted(folder.rglob("*")):
        rel = str(p.relative_to(folder))
        if p.is_dir():
            out[rel] = "dir"
        else:
            st = p.stat()
            out[rel] = (st.st_size, st.st_mtime_ns, hashlib.sha1(p.read_bytes()).hexdigest())
    return out


def _write(folder: Path, files: dict) -> None:
    for name, content in files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        text = (
            content
            if isinstance(content, str)
            else yaml.safe_dump(content, allow_unicode=True, sort_keys=False)
        )
        path.write_text(text, encoding="utf-8")


def run_case(case: Case, folder: Path, capsys) -> tuple[int, str, str]:
    _write(folder, case.files)
    before = _snapshot(folder)
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        try:
            status = main(list(case.argv))
        except SystemExit as exc:  # argparse
            status = exc.code
    finally:
        os.chdir(cwd)
    out, err = capsys.readouterr()
    assert _snapshot(folder) == before, "files written or changed on disk"
    return status, out, err


def test_corpus_is_large_and_ids_unique():
    assert len(CASES) >= 150
    assert len({c.id for c in CASES}) == len(CASES)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input(case, tmp_path, capsys):
    status, out, err = run_case(case, tmp_path, capsys)
    assert status == case.status, err or out
    assert "Traceback" not in out + err
    assert case.where in err, err
    for text in case.also:
        assert text in err, err
    if case.id.startswith("argparse-"):
        lines = [line for line in err.splitlines() if line.strip()]
        assert lines[-1].startswith("ftsizing") and "error:" in lines[-1]
    else:  # one line of ours (a progress bar may have been drawn with carriage returns)
        lines = re.findall(r"ftsizing: [^\r\n]*", err)
        assert len(lines) == 1 and lines[0].startswith("ftsizing: error: "), err
