"""Model and scenario files fuzzed from their own JSON Schemas, and mutated as users mistype.

Two sources of files:

* **The schemas.** ``hypothesis_jsonschema.from_schema`` draws files from each JSON
  Schema ``ftsizing schema KIND`` prints (model, scheduled model, configuration model,
  scenario): mostly nonsense that is well typed.
* **Semantic mutations** of good files (two bundled models, the configuration
  templates, a small scenario): a number's sign flipped, set to zero, to 1e-300 or
  1e300, quoted, made a boolean or null; a list reversed or an item duplicated; two
  sibling values swapped; a key dropped; a unit or a unit suffix changed; a value
  wrapped in another type; a key given twice in the YAML text.

Each file goes through the command line in-process (``check``, and ``assess`` on a
small hexacopter). The promise: either the command answers (status 0, or 3 for a
requirement not met), its results finite and every value it accepted inside its
physical domain; or it refuses (status 2) in one line naming the file and the field,
and writes nothing. Never a traceback, never a hang (each run has a deadline).

The default run has a fixed, derandomised budget (under a minute); ``pytest -m slow``
runs a longer, random one.
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import io
import json
import math
import os
import re
import tempfile
from datetime import timedelta
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis_jsonschema import from_schema

import ftsizing as fts
from ftsizing.cli import main
from ftsizing.model.design_inputs import UNITS
from ftsizing.model.domains import domain_of
from ftsizing.model.formats import KINDS, json_schema

ROOT = Path(fts.__file__).resolve().parents[2]
TEMPLATES = ROOT / "models" / "templates"

_COMMON = {
    "deadline": timedelta(seconds=60),
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
    "database": None,
    "phases": [Phase.explicit, Phase.generate] if os.environ.get("FUZZ_NO_SHRINK") else list(Phase),
}
#: The default run: fixed examples (derandomised), a small budget per property (files drawn
#: from a schema are slow to draw: fewer of them).
BUDGET = settings(max_examples=25, derandomize=True, **_COMMON)
SCHEMA_BUDGET = settings(max_examples=6, derandomize=True, **_COMMON)
#: ``pytest -m slow``: random examples, many more.
LONG = settings(max_examples=300, **_COMMON)


def _read(path: Path) -> dict:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


HEX = _read(ROOT / "models" / "hexacopter_pnpnpn.yaml")
HYB = _read(ROOT / "models" / "hybrid_fw_vtol.yaml")
CONFIGURATIONS = {p.stem: _read(p) for p in sorted(TEMPLATES.glob("configuration_*.yaml"))}


def _on_v(scenario: dict) -> dict:
    """A template scenario naming its model ``v.yaml``."""
    out = copy.deepcopy(scenario)
    out["vehicle"] = "v.yaml"
    if isinstance(out.get("reference"), dict) and "vehicle" in out["reference"]:
        out["reference"]["vehicle"] = "v.yaml"
    return out


#: Each configuration template with its scenario template, for ``assess``.
STUDIES = {
    name: (doc, _on_v(_read(TEMPLATES / f"scenario_{name}.yaml")))
    for name, doc in CONFIGURATIONS.items()
    if (TEMPLATES / f"scenario_{name}.yaml").is_file()
}
SCENARIO = {
    "name": "s",
    "vehicle": "v.yaml",
    "reference": {"vehicle": "v.yaml"},
    "requirement": {"k_cap": 3, "alpha_min": 0.25},
    "failures": ["none", {"enumerate": {"modes": ["loss"], "orders": [1]}}, "f1:loss=0.5"],
    "sizing": {"cases": [0.25]},
}


# --------------------------------------------------------------- running one file
def _snapshot(folder: Path) -> dict:
    return {
        str(p.relative_to(folder)): hashlib.sha1(p.read_bytes()).hexdigest() if p.is_file() else "dir"
        for p in sorted(folder.rglob("*"))
    }


def _text(content) -> str:
    return (
        content if isinstance(content, str) else yaml.safe_dump(content, allow_unicode=True, sort_keys=False)
    )


def run_files(files: dict, argv: list[str]) -> tuple[int, str, dict, dict]:
    """Write ``files`` in a fresh folder and run ``ftsizing argv`` there.

    Returns the status, stderr, what was answered (the JSON result ``o.json`` parsed, and
    the vehicle of ``check v.yaml`` loaded) and the folder's snapshots before and after.
    """
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for name, content in files.items():
            (folder / name).write_text(_text(content), encoding="utf-8")
        before = _snapshot(folder)
        out, err = io.StringIO(), io.StringIO()
        cwd = os.getcwd()
        os.chdir(folder)
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                status = main(list(argv))
        finally:
            os.chdir(cwd)
        written = _snapshot(folder)
        result = (
            json.loads((folder / "o.json").read_text(encoding="utf-8"))
            if (folder / "o.json").is_file()
            else None
        )
        vehicle = None
        if status in (0, 3) and argv[:2] == ["check", "v.yaml"]:  # a model file alone
            vehicle = fts.load_vehicle(folder / "v.yaml")
        return (
            status,
            err.getvalue(),
            {"result": result, "vehicle": vehicle},
            {"before": before, "after": written},
        )


#: ``<file>: <field>: <reason>``; the field may be a YAML position (``line 3, column 1``) and,
#: as drawn keys are any text, hold spaces.
_REFUSAL = re.compile(r"^ftsizing: error: (?P<file>\S*?[vs]\.yaml): (?P<field>\S.*?): \S")


def assert_promise(files: dict, argv: list[str]) -> int:
    """Run and assert the promise of the module docstring; the status."""
    status, err, got, disk = run_files(files, argv)
    assert "Traceback" not in err, err
    if status == 2:
        lines = re.findall(r"ftsizing: [^\r\n]*", err)
        assert len(lines) == 1, err
        assert _REFUSAL.match(lines[0]), lines[0]
        assert disk["after"] == disk["before"], "a refused file wrote something"
        return status
    assert status in (0, 3), err
    if got["vehicle"] is not None:
        _assert_physical(got["vehicle"])
    if got["result"] is not None:
        _assert_finite(got["result"])
    return status


def _assert_physical(vehicle) -> None:
    """Every value a command accepted lies in its physical domain."""
    if not hasattr(vehicle, "effectors") or not hasattr(vehicle, "mass"):
        return
    assert vehicle.mass > 0 and math.isfinite(vehicle.mass)
    assert np.all(np.diag(vehicle.inertia) > 0) and np.all(np.isfinite(vehicle.inertia))
    assert np.all(vehicle.lower < vehicle.upper)
    assert np.all(np.isfinite(vehicle.Bl_full)) and np.all(np.isfinite(vehicle.u0_full))
    for e in vehicle.effectors:
        for key in ("max_thrust_N", "area_m2", "arm_m"):
            if key in e.basis:
                assert e.basis[key] > 0, (e.name, key)
    design = getattr(vehicle, "design", None)
    if design is not None:
        for name, value in design.inputs.items():
            assert value in domain_of(name), (name, value)


def _assert_finite(doc) -> None:
    """Every number of a result is finite (null stands for 'not computed')."""
    if isinstance(doc, dict):
        for v in doc.values():
            _assert_finite(v)
    elif isinstance(doc, list):
        for v in doc:
            _assert_finite(v)
    elif isinstance(doc, float):
        assert math.isfinite(doc), doc


# --------------------------------------------------------------- files from the schemas
_KIND_FILE = {
    "model": "v.yaml",
    "scheduled-model": "v.yaml",
    "configuration-model": "v.yaml",
    "scenario": "s.yaml",
}


def _from_schema(kind: str):
    return from_schema(json_schema(kind))


def _schema_case(kind: str, doc: dict) -> None:
    name = _KIND_FILE[kind]
    assert_promise({name: doc, "v.yaml" if name == "s.yaml" else "s.yaml": HEX}, ["check", name])


@pytest.mark.parametrize("kind", list(KINDS))
@SCHEMA_BUDGET
@given(data=st.data())
def test_files_drawn_from_the_schema(kind, data):
    _schema_case(kind, data.draw(_from_schema(kind), label=kind))


@SCHEMA_BUDGET
@given(doc=_from_schema("scenario"))
def test_scenarios_drawn_from_the_schema_on_a_real_vehicle(doc):
    """The drawn scenario's vehicles replaced by a good model, so the checks reach its sections."""
    doc = {**doc, "vehicle": "v.yaml"}
    doc.pop("vehicles", None)
    if isinstance(doc.get("reference"), dict) and "vehicle" in doc["reference"]:
        doc["reference"] = {**doc["reference"], "vehicle": "v.yaml"}
    assert_promise({"s.yaml": doc, "v.yaml": HEX}, ["check", "s.yaml"])


# --------------------------------------------------------------- semantic mutations
def _paths(doc, prefix=()):
    """Every path to a value of ``doc`` (mappings and lists included)."""
    yield prefix
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _paths(v, (*prefix, i))


def _get(doc, path):
    for p in path:
        doc = doc[p]
    return doc


_UNIT_SUFFIXES = ("_deg", "_rpm", "_N", "_m", "_kg", "_m2", "_m_s", "_rad", "")
_UNIT_NAMES = [*UNITS, "parsec", "M", "", "kg/m", "deg/s"]


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _mutations(value, key):
    """The replacements a mutation may make of ``value`` (found under ``key``)."""
    out = [None, True, "text", [value], {"value": value}]
    if _number(value):
        out += [-value, 0, 0.0, 1e-300, 1e300, -1e300, str(value), value * 1000, float("nan")]
    if isinstance(value, list) and len(value) > 1:
        out += [value[::-1], [*value, value[0]], value[:1], [value[0], value[0]]]
    if isinstance(value, str) and key == "units":
        out += _UNIT_NAMES
    if isinstance(value, str):
        out += ["", value.upper(), f"{value}{value}"]
    return out


@st.composite
def mutated(draw, base: dict):
    """``base`` with one to three mutations: replacements, deletions, renamed unit suffixes,
    two sibling values swapped."""
    doc = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from([p for p in _paths(doc) if p]))
        parent, key = _get(doc, path[:-1]), path[-1]
        action = draw(st.sampled_from(["replace", "replace", "replace", "drop", "rename", "swap"]))
        if action == "drop":
            del parent[key]
        elif action == "swap" and len(parent) > 1:  # two siblings exchange their values
            keys = list(parent) if isinstance(parent, dict) else list(range(len(parent)))
            other = draw(st.sampled_from([k for k in keys if k != key]))
            parent[key], parent[other] = parent[other], parent[key]
        elif action == "rename" and isinstance(parent, dict):
            stem = re.sub(r"(_deg|_rpm|_N|_m2|_m_s|_m|_kg|_rad)$", "", str(key))
            new = stem + draw(st.sampled_from(_UNIT_SUFFIXES))
            parent[new] = parent.pop(key)
        else:
            parent[key] = draw(st.sampled_from(_mutations(parent[key], key)))
    return doc


_MODELS = {"hexacopter": HEX, "hybrid": HYB, **CONFIGURATIONS}


@pytest.mark.parametrize("base", list(_MODELS))
@BUDGET
@given(data=st.data())
def test_mutated_models_are_checked(base, data):
    doc = data.draw(mutated(_MODELS[base]), label=base)
    assert_promise({"v.yaml": doc}, ["check", "v.yaml"])


@BUDGET
@given(doc=mutated(HEX))
def test_mutated_models_are_assessed(doc):
    assert_promise({"v.yaml": doc, "s.yaml": SCENARIO}, ["assess", "s.yaml", "--json", "o.json"])


@pytest.mark.parametrize("study", list(STUDIES))
@BUDGET
@given(data=st.data())
def test_mutated_configurations_are_assessed(study, data):
    model, scenario = STUDIES[study]
    doc = data.draw(mutated(model), label=study)
    assert_promise({"v.yaml": doc, "s.yaml": scenario}, ["assess", "s.yaml", "--json", "o.json"])


@BUDGET
@given(doc=mutated(SCENARIO))
def test_mutated_scenarios_are_assessed(doc):
    assert_promise({"v.yaml": HEX, "s.yaml": doc}, ["assess", "s.yaml", "--json", "o.json"])


@st.composite
def duplicated_key(draw, base: dict):
    """The YAML text of ``base`` with one ``key: value`` line given twice."""
    lines = _text(base).splitlines()
    keyed = [i for i, t in enumerate(lines) if re.match(r"^\s*[A-Za-z_][\w:]*: \S", t)]
    i = draw(st.sampled_from(keyed))
    return "\n".join([*lines[: i + 1], lines[i], *lines[i + 1 :]]) + "\n", i + 2


@pytest.mark.parametrize("base", ["hexacopter", "hybrid", "configuration_multirotor"])
@BUDGET
@given(data=st.data())
def test_a_key_given_twice_is_refused_with_its_line(base, data):
    text, line = data.draw(duplicated_key(_MODELS[base]))
    status, err, _, _ = run_files({"v.yaml": text}, ["check", "v.yaml"])
    assert status == 2, err
    assert f"v.yaml: line {line}, column" in err and "duplicate key" in err, err


# --------------------------------------------------------------- what the fuzzing found
def _with(base: dict, path: str, value) -> dict:
    doc = copy.deepcopy(base)
    *head, last = [int(p) if p.isdigit() else p for p in path.split("/")]
    _get(doc, head)[last] = value
    return doc


_QUADPLANE, _QUADPLANE_STUDY = STUDIES["configuration_quadplane"]
_RADIUS = "inputs/data:geometry:body:radius/value"
#: Each crash the fuzzing found (a traceback instead of a refusal), kept as it was found:
#: id, files, command, and the ``<file>: <field>`` the refusal must name.
REGRESSIONS = [
    # float ** 2 raised OverflowError in the nominal effort (cruise drag) of a plain model
    (
        "plain-speed-1e300",
        {"v.yaml": _with(HYB, "flight_condition/u_b0_m_s", 1e300)},
        "v.yaml: nominal_effort",
    ),
    # the inertia estimate of a configuration squared a radius of 1e300 m
    (
        "configuration-radius-1e300",
        {"v.yaml": _with(CONFIGURATIONS["configuration_multirotor"], _RADIUS, 1e300)},
        "v.yaml: inputs.data:geometry:body:radius.value",
    ),
    # a scenario's condition at 1e300 m/s overflowed the dynamic pressure of the estimate
    (
        "scenario-condition-speed-1e300",
        {"v.yaml": _QUADPLANE, "s.yaml": _with(_QUADPLANE_STUDY, "conditions/1/speed_m_s", 1e300)},
        "s.yaml: conditions[1]",
    ),
    # vehicle: "" passed the schema, then list(None) raised TypeError
    (
        "scenario-empty-vehicle-name",
        {"v.yaml": HEX, "s.yaml": {**SCENARIO, "vehicle": ""}},
        "s.yaml: vehicle",
    ),
    # two effectors of one name in a configuration: refused without a field
    (
        "configuration-effector-twice",
        {"v.yaml": _with(_QUADPLANE, "rotors/0/name", _QUADPLANE["surfaces"][0]["name"])},
        "v.yaml: rotors[0].name",
    ),
    # cruise_axes with an axis twice: refused by the vehicle, without the file
    (
        "configuration-cruise-axes-twice",
        {"v.yaml": {**CONFIGURATIONS["configuration_fixed_wing"], "cruise_axes": ["X", "L", "M", "N", "X"]}},
        "v.yaml: cruise_axes",
    ),
    # a key holding a line separator split the one-line refusal in two
    ("key-with-a-line-break", {"v.yaml": {**HEX, "extra\u2028key": 1}}, "v.yaml: extra\\u2028key"),
]


@pytest.mark.parametrize(("files", "where"), [r[1:] for r in REGRESSIONS], ids=[r[0] for r in REGRESSIONS])
def test_found_by_fuzzing(files, where):
    target = "s.yaml" if "s.yaml" in files else "v.yaml"
    argv = ["assess", target, "--json", "o.json"] if target == "s.yaml" else ["check", target]
    status, err, _, _ = run_files(files, argv)
    assert status == 2, err
    assert assert_promise(files, argv) == 2
    assert f"{where}: " in err, err


# --------------------------------------------------------------- the longer run
@pytest.mark.slow
@pytest.mark.parametrize("kind", list(KINDS))
@LONG
@given(data=st.data())
def test_files_drawn_from_the_schema_long(kind, data):
    _schema_case(kind, data.draw(_from_schema(kind), label=kind))


@pytest.mark.slow
@pytest.mark.parametrize("base", list(_MODELS))
@LONG
@given(data=st.data())
def test_mutated_models_long(base, data):
    assert_promise({"v.yaml": data.draw(mutated(_MODELS[base]), label=base)}, ["check", "v.yaml"])


@pytest.mark.slow
@LONG
@given(doc=mutated(HEX))
def test_mutated_models_assessed_long(doc):
    assert_promise({"v.yaml": doc, "s.yaml": SCENARIO}, ["assess", "s.yaml", "--json", "o.json"])


@pytest.mark.slow
@pytest.mark.parametrize("study", list(STUDIES))
@LONG
@given(data=st.data())
def test_mutated_configurations_long(study, data):
    model, scenario = STUDIES[study]
    for doc, other in ((data.draw(mutated(model)), scenario), (model, data.draw(mutated(scenario)))):
        assert_promise({"v.yaml": doc, "s.yaml": other}, ["assess", "s.yaml", "--json", "o.json"])


@pytest.mark.slow
@LONG
@given(doc=mutated(SCENARIO))
def test_mutated_scenarios_long(doc):
    assert_promise({"v.yaml": HEX, "s.yaml": doc}, ["assess", "s.yaml", "--json", "o.json"])
