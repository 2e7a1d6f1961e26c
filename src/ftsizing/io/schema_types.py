"""Building blocks of the output schemas (:mod:`ftsizing.io.output_schemas`).

JSON documents are described by JSON Schemas (draft 2020-12) built from the
helpers below; every property carries a ``description`` and, when it is a
quantity, a ``unit`` annotation (``1``: dimensionless, ``SI``: the mixed SI of
the generalised-force space, N on X Y Z and N·m on L M N; ``effector``: the SI
unit of each effector's input, see ``effector_units``). Objects are closed
(``additionalProperties: false``) and every property is required unless named
optional: a value that does not exist is written ``null``, never left out.

CSV files are described by :class:`Column` lists; the header is built from them
(:func:`ftsizing.io.writers.csv_text`), so a file cannot hold a column the
documentation does not name.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ftsizing.io.units import CSV_SUFFIX

__all__ = [
    "GLOSSARY",
    "Column",
    "OutputFile",
    "boolean",
    "by_effector",
    "by_name",
    "column_regex",
    "integer",
    "names",
    "num",
    "obj",
    "one_of",
    "string",
    "unit_suffix",
]

#: The fields whose names do not say it all, and the units of the schemas.
GLOSSARY = {
    "group": "the failure entry as the scenario writes it (``rho1:lock@limits``); a symbolic entry "
    "stands for several concrete cases (``variants``), the row reports the worst one",
    "variants": "how many concrete cases the entry stands for (a lock at ``limits`` is two: both "
    "signs); the row is the worst of them",
    "K_authority": "sizing factors (1 ≤ K ≤ k_cap) at which the largest XACAI of the verdict "
    "(``max_xacai``) is reached, one per live effector: the caps where they are "
    "proved to reach it, else the linear program's optimum (one maximiser among "
    "possibly many); with ``index: exact`` the caps, where the exact index is largest",
    "max_xacai_status": "the status of the linear program behind ``max_xacai``: ``optimal``, "
    "``rank deficient`` (fewer independent columns than axes: index 0) or the "
    "solver's failure, which makes the case uncontrollable",
    "unmet": "the requirement α ρ_ref of a case could not be met by some failure scenario "
    "(sizing infeasible or failed); K_max then holds over the scenarios that met it",
    "effector_units": "the SI unit of each effector's input: ``rad`` for surfaces, ``N``, "
    "``rad/s`` or ``1`` (a 0-1 setting) for rotors; the unit of ``delta0``",
    "SI": "the generalised forces in SI: N on the force axes X Y Z, N·m on the moment axes L M N; "
    "an index (XACAI, exact) is a distance in that space, so one number mixes N and N·m "
    "when the controlled axes mix forces and moments",
}


def unit_suffix(unit: str | None) -> str:
    """``_<unit>`` for a CSV header (``m/s`` -> ``_m_s``, ``kg`` -> ``_kg``); '' when dimensionless."""
    if unit in CSV_SUFFIX:
        token = CSV_SUFFIX[unit]
    else:
        token = re.sub(r"[^A-Za-z0-9]+", "_", str(unit).replace("**", "")).strip("_")
    return f"_{token}" if token else ""


def _typed(kind, description: str, *, unit: str | None = None, null: bool = False, **extra) -> dict:
    out = {"type": [kind, "null"] if null else kind, "description": description}
    if unit is not None:
        out["unit"] = unit
    out.update(extra)
    return out


def num(description: str, unit: str = "1", *, null: bool = False) -> dict:
    """A number (``null`` allowed when ``null``) with its unit."""
    return _typed("number", description, unit=unit, null=null)


def integer(description: str, *, null: bool = False) -> dict:
    return _typed("integer", description, null=null)


def string(description: str, *, null: bool = False, enum=None) -> dict:
    extra = {"enum": [*enum, *([None] if null else [])]} if enum else {}
    return _typed("string", description, null=null, **extra)


def boolean(description: str, *, null: bool = False) -> dict:
    return _typed("boolean", description, null=null)


def names(description: str, *, null: bool = False) -> dict:
    """A list of names (effectors, failures, files)."""
    return _typed("array", description, null=null, items={"type": "string"})


def by_name(item: dict, description: str, key: str, *, null: bool = False) -> dict:
    """An object keyed by names of one kind (``key``: effector, case, axis, ...)."""
    return _typed("object", description, null=null, additionalProperties=item, **{"x-keys": key})


def by_effector(item: dict, description: str, *, null: bool = False) -> dict:
    """An object keyed by effector name."""
    return by_name(item, description, "effector", null=null)


def one_of(description: str, *schemas: dict) -> dict:
    return {"description": description, "anyOf": list(schemas)}


def obj(description: str, properties: dict, *, optional=(), null: bool = False) -> dict:
    """A closed object: every property required except the ``optional`` ones."""
    out = _typed(
        "object",
        description,
        null=null,
        properties=properties,
        required=[k for k in properties if k not in optional],
        additionalProperties=False,
    )
    return out


@dataclass(frozen=True)
class Column:
    """One CSV column, or one family of columns (``per``).

    Attributes
    ----------
    header : str
        The header; a family's is a template: ``{effector}`` (one column per
        effector), ``{unit}`` (the effector's unit suffix, '' when dimensionless),
        ``{variable}`` (a FAST-OAD name of the DOE).
    key : str
        The row field the value comes from (a dict keyed by effector for ``per='effector'``).
    type : str
        ``number``, ``integer``, ``string`` or ``boolean`` (written ``True``/``False``).
    unit : str
        As in the JSON Schemas (``1``, ``SI``, ``effector``, ``kg``, ...).
    description : str
    per : str or None
        ``'effector'``: one column per effector of the table.
    optional : bool
        Written only when some row has the field.
    """

    header: str
    key: str
    type: str
    unit: str
    description: str
    per: str | None = None
    optional: bool = False

    def headers(self, effectors=(), effector_units=None) -> list[str]:
        """The concrete headers of this column for a table's effectors."""
        if self.per != "effector":
            return [self.header]
        units = effector_units or {}
        return [self.header.format(effector=n, unit=unit_suffix(units.get(n, "1"))) for n in effectors]


def column_regex(header: str) -> re.Pattern:
    """A regular expression matching the concrete headers of a column (template)."""
    parts = re.split(r"(\{effector\}|\{unit\}|\{variable\})", header)
    pattern = {"{effector}": r"[A-Za-z0-9_]+?", "{unit}": r"(?:_[A-Za-z0-9_]+)?", "{variable}": r".+?"}
    return re.compile("".join(pattern.get(p, re.escape(p)) for p in parts) + r"\Z")


@dataclass(frozen=True)
class OutputFile:
    """A file kind a command writes.

    ``pattern``: the file name (``<scenario>`` stands for a scenario name, ``<n>`` for a number);
    ``commands``: which commands write it; ``schema`` (JSON) or ``columns`` (CSV).
    """

    pattern: str
    commands: tuple[str, ...]
    description: str
    schema: dict | None = None
    columns: tuple[Column, ...] = ()

    def matches(self, name: str) -> bool:
        rx = (
            re.escape(self.pattern)
            .replace(re.escape("<scenario>"), r"[^/]+")
            .replace(re.escape("<n>"), r"\d+")
        )
        return re.fullmatch(rx, name) is not None
