"""Finding and reading the bundled models and scenarios, and user files.

A name (``hybrid_fw_vtol``) is looked up in ``$FTSIZING_PATH`` folders, then in
the models/ or scenarios/ folder installed with the package; anything that
looks like a path (has a suffix or a separator, or exists) is read as a path.
"""

from __future__ import annotations

import os
import re
from importlib import resources
from pathlib import Path
from types import UnionType
from typing import Annotated, Any, Literal, Union, get_args, get_origin

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from ftsizing.io.errors import InputError

__all__ = [
    "DuplicateKeyError",
    "FieldError",
    "StrictModel",
    "UniqueKeyLoader",
    "bundled_names",
    "find_resource",
    "read_yaml",
    "validate",
    "yaml_position",
]


class FieldError(ValueError):
    """Raised by a schema's validator to place its error at ``field`` (below the validator's own
    place: ``effectors[2].partner`` from the model's validator), so the message names it."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(message)


class StrictModel(BaseModel):
    """Base of every file schema.

    Unknown fields are errors (a misspelt unit suffix shows), numbers must be
    finite (``.nan``, ``.inf`` are refused on load), and a number is written as a
    number: a boolean (YAML's ``true`` would otherwise be read as 1) or a quoted
    string (``"1.2"``, which pydantic would otherwise convert) where the schema
    takes only numbers is refused, naming the field.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    @field_validator("*", mode="before")
    @classmethod
    def _numbers_are_numbers(cls, value, info):
        found = _not_a_number(cls.model_fields[info.field_name].annotation, value)
        if found is not None:
            where, what = found
            at = f" at {where}" if where else ""
            raise ValueError(f"expected a number{at}, got {what}")
        return value


def _arms(annotation) -> tuple:
    """The alternatives of a union (``X | None``), or the annotation itself, without ``Annotated``."""
    if get_origin(annotation) is Annotated:
        return _arms(get_args(annotation)[0])
    if get_origin(annotation) in (Union, UnionType):
        return tuple(a for arm in get_args(annotation) for a in _arms(arm))
    return (annotation,)


def _takes_as_is(arm, value) -> bool:
    """``arm`` takes the string or boolean ``value`` as it is (str, bool, Any, such a Literal, a model)."""
    if arm is Any or (isinstance(arm, type) and issubclass(arm, BaseModel)):
        return True
    if get_origin(arm) is Literal:
        return any(type(a) is type(value) for a in get_args(arm))
    return arm is type(value)


def _numeric(arm) -> bool:
    """``arm`` takes only numbers: float, int, or a Literal of numbers (``spin: 1 | -1``)."""
    if get_origin(arm) is Literal:
        return all(isinstance(a, (int, float)) and not isinstance(a, bool) for a in get_args(arm))
    return arm in (float, int)


def _describe(value) -> str:
    if isinstance(value, bool):
        return "a boolean (true/false)"
    return f"the string {value!r} (write numbers without quotes)"


def _not_a_number(annotation, value, where: str = "") -> tuple[str, str] | None:
    """Where ``value`` holds a boolean or a string that ``annotation`` takes only as a number.

    Walks lists, tuples and mappings alongside their annotation; returns
    ``(position, description)`` of the first such value, or None. Values of any
    other wrong type are left to pydantic's own message.
    """
    arms = _arms(annotation)
    if isinstance(value, (bool, str)):
        if any(_takes_as_is(a, value) for a in arms):
            return None
        return (where, _describe(value)) if any(_numeric(a) for a in arms) else None
    if isinstance(value, (list, tuple)):
        for arm in arms:
            origin, args = get_origin(arm), get_args(arm)
            if origin in (list, tuple, set, frozenset) and args:
                fixed = origin is tuple and args[-1] is not Ellipsis  # tuple[float, float]
                for i, item in enumerate(value):
                    item_type = args[min(i, len(args) - 1)] if fixed else args[0]
                    found = _not_a_number(item_type, item, f"{where}[{i}]")
                    if found is not None:
                        return found
                return None
        return None
    if isinstance(value, dict):
        for arm in arms:
            if get_origin(arm) is dict and len(get_args(arm)) == 2:
                for key, item in value.items():
                    found = _not_a_number(get_args(arm)[1], item, f"{where}.{key}" if where else str(key))
                    if found is not None:
                        return found
                return None
    return None


_PACKAGES = {"models": "ftsizing._models", "scenarios": "ftsizing._scenarios"}


def _bundled_dir(kind: str) -> Path:
    return Path(str(resources.files(_PACKAGES[kind])))


def _search_dirs(kind: str) -> list[Path]:
    extra = [Path(p) / kind for p in os.environ.get("FTSIZING_PATH", "").split(os.pathsep) if p]
    return [*extra, _bundled_dir(kind)]


def bundled_names(kind: str) -> list[str]:
    """Names of the bundled ``models`` or ``scenarios``."""
    names = set()
    for d in _search_dirs(kind):
        if d.is_dir():
            names.update(p.stem for p in d.glob("*.yaml"))
    return sorted(names)


def find_resource(name_or_path: str | Path, kind: str) -> Path:
    """Resolve a bundled name or a path to an existing YAML file."""
    text = str(name_or_path)
    path = Path(text)
    if path.exists() or path.suffix or os.sep in text or "/" in text:
        if not path.is_file():
            raise InputError(f"no such {kind[:-1]} file", source=text)
        return path
    for d in _search_dirs(kind):
        candidate = d / f"{text}.yaml"
        if candidate.is_file():
            return candidate
    known = ", ".join(bundled_names(kind)) or "none"
    raise InputError(f"unknown {kind[:-1]} {text!r}; bundled {kind}: {known}", source=text)


class DuplicateKeyError(yaml.constructor.ConstructorError):
    """A mapping of a YAML file gives one key twice (YAML 1.2 forbids it; PyYAML keeps the last)."""


class UniqueKeyLoader(yaml.SafeLoader):
    """YAML's safe loader that refuses a key given twice in one mapping, with both lines.

    ``yaml.safe_load`` silently keeps the last of ``mass_kg: 1`` ... ``mass_kg: 2``; a
    file with such a mapping is ambiguous, so it is refused.
    """

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            first = {}
            for key_node, _ in node.value:  # the mapping's own keys: a merge (<<) may be overridden
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    seen = first.get(key)
                except TypeError:  # an unhashable key: the base class reports it
                    break
                if seen is not None:
                    raise DuplicateKeyError(
                        None,
                        None,
                        f"duplicate key {key!r} (first given on line {seen.line + 1})",
                        key_node.start_mark,
                    )
                first[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


def read_yaml(path: str | Path):
    """Read a YAML file; syntax errors and keys given twice become InputError with the line."""
    path = Path(path)
    try:
        with path.open(encoding="utf-8") as fh:
            data = yaml.load(fh, Loader=UniqueKeyLoader)  # a SafeLoader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        if isinstance(exc, DuplicateKeyError):
            raise InputError(problem, source=str(path), field=where) from None
        raise InputError(f"malformed YAML: {problem}", source=str(path), field=where) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read: {exc}", source=str(path)) from None
    if data is None:
        raise InputError("empty file", source=str(path))
    return data


def _loc(loc: tuple) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part.startswith(("function-", "tuple[", "list[", "dict[")) or part in ("float", "int", "str"):
            continue
        else:
            out += f".{part}" if out else part
    return out


def yaml_position(path: str | Path | None, field: str | None) -> str | None:
    """``line L, column C`` of ``field`` (dotted, with ``[i]``) in the YAML file ``path``.

    The deepest part of the path the file holds is reported (a missing field: its
    mapping). None when the file cannot be read or the field is empty.
    """
    if not path or not field or not Path(path).is_file():
        return None
    try:
        node = yaml.compose(Path(path).read_text(encoding="utf-8"))
    except (yaml.YAMLError, OSError, UnicodeDecodeError):
        return None
    parts = re.findall(r"[^.\[\]]+|\[\d+\]", field)
    for part in parts:
        child = None
        if isinstance(node, yaml.MappingNode) and not part.startswith("["):
            child = next((v for k, v in node.value if getattr(k, "value", None) == part), None)
        elif isinstance(node, yaml.SequenceNode) and part.startswith("["):
            i = int(part[1:-1])
            child = node.value[i] if i < len(node.value) else None
        if child is None:
            break
        node = child
    if node is None:
        return None
    mark = node.start_mark
    return f"line {mark.line + 1}, column {mark.column + 1}"


#: pydantic error types whose message names a schema class ("instance of _Case").
_MAPPING_ERRORS = ("model_type", "model_attributes_type", "dataclass_type")
#: A private schema class name in a message (``_Case``, ``_InertiaSpec``).
_PRIVATE_NAME = re.compile(r"\b_[A-Z][A-Za-z0-9]*\b")


def _public_name(name: str) -> str:
    """A schema class as docs/formats.md heads its table: ``_InertiaSpec`` -> ``Inertia``."""
    name = name.lstrip("_")
    return name[:-4] if name.endswith("Spec") and len(name) > 4 else name


def validate(model: type[BaseModel], data, source: str | Path | None, prefix: str | None = None):
    """Validate ``data`` against a pydantic ``model``; the first error is an InputError."""
    if not isinstance(data, dict):
        raise InputError(
            f"expected a mapping of fields, got {type(data).__name__}",
            source=None if source is None else str(source),
            field=prefix,
        )
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        # with a union (a string or a mapping), the deepest error is the one the user meant
        err = max(exc.errors(), key=lambda e: len(_loc(e["loc"])))
        field = ".".join(p for p in (prefix, _loc(err["loc"])) if p) or None
        inner = (err.get("ctx") or {}).get("error")
        if isinstance(inner, FieldError):
            sub = inner.field
            field = sub if not field else (field + sub if sub.startswith("[") else f"{field}.{sub}")
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "missing":
            msg = "missing required field"
        elif err["type"] == "extra_forbidden":
            msg = "unknown field (check the spelling and the unit suffix)"
        elif err["type"] in _MAPPING_ERRORS:  # pydantic names the private schema class
            name = _public_name((err.get("ctx") or {}).get("class_name", ""))
            where = f"; {name} in docs/formats.md" if name else ""
            msg = f"expected a mapping of fields (a dictionary{where})"
            msg += f", got {err['input']!r}"
        elif "input" in err and err["type"] not in ("value_error",):
            msg = f"{msg}, got {err['input']!r}"
        msg = _PRIVATE_NAME.sub(lambda m: _public_name(m[0]), msg)
        n = exc.error_count()
        if n > 1:
            msg += f" (and {n - 1} more error{'s' if n > 2 else ''})"
        where = yaml_position(source, field)
        if where:
            msg += f" ({where})"
        raise InputError(msg, source=None if source is None else str(source), field=field) from None
