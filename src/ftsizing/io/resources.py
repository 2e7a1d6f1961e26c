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

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from ftsizing.io.errors import InputError

__all__ = [
    "FieldError",
    "StrictModel",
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
    finite (``.nan``, ``.inf`` are refused on load), and a boolean is not a number
    (YAML's ``true`` would otherwise be read as 1).
    """

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    @field_validator("*", mode="before")
    @classmethod
    def _no_booleans_for_numbers(cls, value, info):
        annotation = str(cls.model_fields[info.field_name].annotation)
        if _NUMERIC.search(annotation) and not _TAKES_BOOL.search(annotation) and _holds_bool(value):
            raise ValueError("expected a number, got a boolean (true/false)")
        return value


#: Annotations that take numbers, and those that may also take a boolean.
_NUMERIC = re.compile(r"\b(float|int)\b")
_TAKES_BOOL = re.compile(r"\b(bool|Any)\b")


def _holds_bool(value) -> bool:
    """A boolean, or a list, tuple or mapping holding one (at any depth)."""
    if isinstance(value, bool):
        return True
    if isinstance(value, (list, tuple)):
        return any(_holds_bool(v) for v in value)
    if isinstance(value, dict):
        return any(_holds_bool(v) for v in value.values())
    return False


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


def read_yaml(path: str | Path):
    """Read a YAML file; syntax errors become InputError with the line."""
    path = Path(path)
    try:
        with path.open(encoding="utf-8") as fh:
            data = yaml.safe_load(fh)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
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
