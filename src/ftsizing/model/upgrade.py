"""Scenario files written for an older ftsizing: renamed keys and variable names, with a warning.

A scenario that still says ``mdao.families`` (now ``mdao.effector_groups``: the
effectors sized together, named so that "family" means only a configuration
family), or that names a FAST-OAD variable by its old name (``data:weight:aircraft:MTOW``, now
FAST-UAV's ``data:weight:mtow``: :data:`ftsizing.io.variables.RENAMED`) in
``mdao.optimisation`` or ``doe``, loads as if written with the new ones; each rename
warns once, with a :class:`DeprecationWarning` that names the file and the new key.
"""

from __future__ import annotations

import warnings

from ftsizing.io.errors import InputError
from ftsizing.io.variables import RENAMED

__all__ = ["RENAMED_KEYS", "upgrade_scenario"]

#: Old key of a scenario section -> its new key: (section, old, new).
RENAMED_KEYS = (("mdao", "families", "effector_groups"),)


def _warn(source, old: str, new: str) -> None:
    warnings.warn(f"{source}: {old} is now {new}", DeprecationWarning, stacklevel=4)


def _renamed_keys(data: dict, source) -> None:
    for section, old, new in RENAMED_KEYS:
        block = data.get(section)
        if not isinstance(block, dict) or old not in block:
            continue
        if new in block:
            raise InputError(
                f"give {section}.{new} only ({section}.{old} is its old name)",
                source=source,
                field=f"{section}.{old}",
            )
        _warn(source, f"{section}.{old}", f"{section}.{new}")
        data[section] = {(new if k == old else k): v for k, v in block.items()}


def _new_name(name, source, where: str):
    if isinstance(name, str) and name in RENAMED:
        _warn(source, f"{where} {name}", RENAMED[name])
        return RENAMED[name]
    return name


def _named_entries(block, source, where: str) -> None:
    """Rename ``block[i]["name"]`` (a list of mappings) or ``block["name"]`` (one mapping)."""
    entries = block if isinstance(block, list) else [block]
    for entry in entries:
        if isinstance(entry, dict) and "name" in entry:
            entry["name"] = _new_name(entry["name"], source, where)


def _renamed_variables(data: dict, source) -> None:
    mdao = data.get("mdao")
    optimisation = mdao.get("optimisation") if isinstance(mdao, dict) else None
    if isinstance(optimisation, dict):
        for key in ("design_variables", "objective", "constraints"):
            if key in optimisation:
                _named_entries(optimisation[key], source, f"mdao.optimisation.{key}")
    doe = data.get("doe")
    if isinstance(doe, dict):
        if "design_variables" in doe:
            _named_entries(doe["design_variables"], source, "doe.design_variables")
        if isinstance(doe.get("responses"), list):
            doe["responses"] = [_new_name(n, source, "doe.responses") for n in doe["responses"]]


def upgrade_scenario(data, source=None):
    """``data`` (a scenario file's mapping, changed in place) with its old keys and names renamed.

    Parameters
    ----------
    data : object
        The file's top-level YAML value; anything but a mapping is returned as it is
        (the schema reports it).
    source : str or Path, optional
        The file, named by each warning.

    Returns
    -------
    object
        ``data``, the renamed keys (:data:`RENAMED_KEYS`) and variable names
        (:data:`ftsizing.io.variables.RENAMED`) replaced by the new ones.

    Raises
    ------
    InputError
        A section gives both a key and its old name.
    """
    if isinstance(data, dict):
        _renamed_keys(data, source)
        _renamed_variables(data, source)
    return data
