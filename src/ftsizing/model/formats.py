"""The file formats, from the schemas that validate them: JSON Schema and a Markdown reference.

``ftsizing schema model|scheduled-model|scenario`` prints the JSON Schema (for editor
completion); ``tools/make_format_docs.py`` writes ``docs/formats.md`` from
:func:`markdown_reference`, and a test fails when the two differ, so the reference
cannot drift from the code.
"""

from __future__ import annotations

import json

from ftsizing.io.errors import InputError
from ftsizing.model.design_inputs import UNITS, VARIABLES
from ftsizing.model.scenario import COMMANDS
from ftsizing.model.schema import ConfigurationSpec, ScenarioSpec, ScheduledSpec, VehicleSpec

__all__ = ["KINDS", "json_schema", "markdown_reference"]

#: Each file kind and the schema of its top level.
KINDS = {
    "model": VehicleSpec,
    "scheduled-model": ScheduledSpec,
    "configuration-model": ConfigurationSpec,
    "scenario": ScenarioSpec,
}

_TITLES = {
    "model": "Vehicle model (`models/*.yaml`)",
    "scheduled-model": "Speed-scheduled vehicle model (a model file with `schedule:`)",
    "configuration-model": "Configuration model (a model file with `configuration:`: a design)",
    "scenario": "Scenario (`scenarios/*.yaml`)",
}

#: Sub-tables of these kinds are named with a prefix, so that headings (anchors) stay unique.
_PREFIX = {"scheduled-model": "Scheduled", "configuration-model": "Configuration"}

_CONVENTIONS = """\
## Conventions

* **Units are in the field names** (`mass_kg`, `limits_deg`, `u_b0_m_s`); every value is
  converted once to SI on load. Numbers must be finite (`.nan`, `.inf` are refused); a
  boolean or a quoted number (`"1.2"`) is not a number. A key given twice in one mapping
  is refused with its line.
* **Physical domains**: lengths, masses, areas, thrusts and moments of inertia are
  positive, ratios lie in [0, 1], positions are signed; a configuration's inputs and a
  DOE's bounds are checked against the table of `ftsizing.model.domains`
  (`ftsizing variables SCENARIO` and docs/variables.md show each variable's domain).
* **Effector inputs**: surfaces in rad inside (files in deg), rotors in the unit of their
  limits (`limits`: a 0-1 thrust setting, `limits_N`: N, `limits_rpm`: rpm, rad/s inside).
  Derivatives are per unit of that input. A failure position (`rho1:lock@+25deg`,
  `tau1:lock@0.3`) is in the same unit.
* **Axes** X Y Z L M N are body axes (X forward, Y right, Z down; L, M, N roll, pitch,
  yaw moments). `even:` names the axes on which an effect is d·|δ| (drag, eq 33 of the
  sizing paper). Rotor thrust along −Z is written as a negative Z derivative (Du's
  hexacopters); the sizing paper's hybrid writes it as +Z with u0 to match: keep one
  convention within a model.
* **Rotor positions** for sizing go in `basis` as `x_m`/`y_m` (body axes, m) or
  `azimuth_deg`/`arm_m`, with `spin` +1/−1. The azimuth ψ is measured from the nose
  (+x) towards the right (+y): x = arm cos ψ, y = arm sin ψ (Du et al.'s hexacopters).
  `spin` +1 makes the reactive torque on the airframe positive: a lift rotor turning
  counter-clockwise seen from above yaws the nose right (+N); a forward rotor turning
  counter-clockwise seen from behind rolls the right wing down (+L).
* **Shorthands** in a scenario: `failures: [none]` is the healthy vehicle (no failure),
  and `sizing: {cases: [0.25]}` a requirement case given by its α alone
  (`{alpha: 0.25}`).
* **Paths** in a scenario (a `vehicle:` given as a path) are read relative to the
  scenario's own folder; the vehicle is then known by the model's `name:`.
* **Names**: a scenario's `name` becomes part of file and folder names, so it is a plain
  name (no `/`, `\\`, `:` or leading `.`). Effectors are partners only in pairs of one kind
  that name each other.
* **Templates**: `models/templates/` holds commented files to copy: plain models
  (multirotor in hover; fixed wing and quadplane in cruise) with a scenario that uses one,
  and one configuration model per family (`configuration_multirotor.yaml`,
  `configuration_quadplane.yaml`, `configuration_fixed_wing.yaml`) with a scenario each.
"""


def json_schema(kind: str) -> dict:
    """The JSON Schema of a file kind: ``model``, ``scheduled-model`` or ``scenario``."""
    if kind not in KINDS:
        raise InputError(f"unknown file kind {kind!r}; expected one of {', '.join(KINDS)}", field="kind")
    schema = KINDS[kind].model_json_schema()
    schema["title"] = _TITLES[kind]
    return schema


def _type(prop: dict, prefix: str = "") -> str:
    """A short type string of a JSON Schema property; ``prefix`` names the kind's sub-tables."""
    if "$ref" in prop:
        name = prefix + _display(prop["$ref"].rsplit("/", 1)[-1])
        return f"[{name}](#{name.lower()})"
    if "enum" in prop:
        return " | ".join(f"`{v}`" for v in prop["enum"])
    if "const" in prop:
        return f"`{prop['const']}`"
    if "anyOf" in prop:
        return " or ".join(_type(p, prefix) for p in prop["anyOf"] if p.get("type") != "null")
    t = prop.get("type", "any")
    if t == "array":
        if "prefixItems" in prop:
            return "[" + ", ".join(_type(p, prefix) for p in prop["prefixItems"]) + "]"
        return f"list of {_type(prop.get('items', {}), prefix)}"
    if t == "object":
        extra = prop.get("additionalProperties")
        return f"mapping of {_type(extra, prefix)}" if isinstance(extra, dict) else "mapping"
    return t


_BOUNDS = (
    ("minimum", "≥"),
    ("exclusiveMinimum", ">"),
    ("maximum", "≤"),
    ("exclusiveMaximum", "<"),
    ("minItems", "items ≥"),
    ("minLength", "length ≥"),
    ("pattern", "matches"),
)


def _display(name: str) -> str:
    """A schema class's name as the reference shows it (``_InertiaSpec`` -> ``Inertia``)."""
    name = name.lstrip("_")
    return name[:-4] if name.endswith("Spec") and len(name) > 4 else name


def _constraints(prop: dict) -> str:
    parts = []
    for p in [prop, *prop.get("anyOf", [])]:
        parts += [f"{sym} `{p[key]}`" for key, sym in _BOUNDS if key in p]
    return ", ".join(parts)


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _table(name: str, schema: dict, level: str, prefix: str) -> list[str]:
    lines = [f"{level} {name}", ""]
    if schema.get("description"):
        lines += [" ".join(schema["description"].split()), ""]
    required = set(schema.get("required", ()))
    lines += [
        "| field | type | required / default | constraints | meaning |",
        "| --- | --- | --- | --- | --- |",
    ]
    for field, prop in schema.get("properties", {}).items():
        need = "required" if field in required else f"`{json.dumps(prop.get('default'))}`"
        lines.append(
            f"| `{field}` | {_cell(_type(prop, prefix))} | {_cell(need)} | "
            f"{_cell(_constraints(prop))} | {_cell(prop.get('description', ''))} |"
        )
    return [*lines, ""]


def _kind_section(kind: str) -> list[str]:
    schema = json_schema(kind)
    lines = [f"## {schema['title']}", ""]
    prefix = _PREFIX.get(kind, "")
    lines += _table("top level", {k: v for k, v in schema.items() if k != "title"}, "###", prefix)[2:]
    for name, sub in schema.get("$defs", {}).items():
        lines += _table(prefix + _display(name), sub, "###", prefix)
    return lines


def _configuration_inputs() -> list[str]:
    """The ``inputs:`` names a configuration model accepts, with their quantity and units."""
    by_kind: dict[str, list[str]] = {}
    for unit, (kind, _) in UNITS.items():
        by_kind.setdefault(kind, []).append(f"`{unit}`")
    lines = [
        "### Configuration inputs",
        "",
        "The `inputs:` names a configuration model reads (FAST-UAV's where it has them, "
        "ftsizing's where marked), and the units each accepts (`ftsizing.model.design_inputs`).",
        "",
        "| input | quantity | units | meaning |",
        "| --- | --- | --- | --- |",
    ]
    for name, (kind, desc) in VARIABLES.items():
        units = ", ".join(by_kind[kind]) + (" or none" if kind == "dimensionless" else "")
        lines.append(f"| `{name}` | {kind} | {units} | {_cell(desc)} |")
    return [*lines, ""]


def _commands() -> list[str]:
    lines = [
        "## Which commands need which scenario sections",
        "",
        "| command | sections it needs besides vehicles, failures and requirement |",
        "| --- | --- |",
    ]
    lines += [
        f"| `ftsizing {c}` | {', '.join(f'`{s}:`' for s in needs) or '–'} |" for c, needs in COMMANDS.items()
    ]
    return [*lines, "", "`ftsizing scenarios` lists the commands each bundled scenario supports.", ""]


def markdown_reference() -> str:
    """The file-format reference (``docs/formats.md``), generated from the schemas."""
    lines = [
        "# File formats",
        "",
        "Generated by `python tools/make_format_docs.py` from the pydantic schemas that "
        "validate the files (`tests/test_formats.py` fails when it is out of date). "
        "`ftsizing schema KIND` prints the JSON Schema of a kind for editor completion.",
        "",
        _CONVENTIONS,
        *_commands(),
    ]
    for kind in KINDS:
        lines += _kind_section(kind)
        if kind == "configuration-model":
            lines += _configuration_inputs()
    return "\n".join(lines).rstrip() + "\n"
