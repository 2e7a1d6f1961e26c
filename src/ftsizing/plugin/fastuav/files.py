"""FAST-UAV's configuration, mission and source files, found in the installed package.

FAST-UAV (``fastuav``, GPL-3.0, the ``[fastuav]`` extra) ships its configurations in
``fastuav/configurations`` and writes mission paths relative to that folder
(``file_path: ../missions/missions_multirotor.yaml``); its problem inputs (the DJI M600,
the hybrid VTOL, the fixed-wing) are only in ``fastuav/notebooks/data/source_files``.
FAST-OAD makes an option whose name ends in ``path`` absolute from the configuration's
folder, so these paths hold inside the installed package; but ``fastoad gen_conf -p
fastuav`` copies the YAML alone, and its relative mission path then breaks.

Nothing of FAST-UAV is copied into ftsizing: this module locates the files with
:mod:`importlib.resources` and writes configurations whose mission and input paths are
absolute, so they run from any folder as they are. Shipped ftsizing configurations name
a FAST-UAV mission as ``fastuav::missions_multirotor.yaml`` (as FAST-OAD writes
``::sizing_mission`` for its own), read by the system ``ftsizing.fastuav.mission``.

Examples
--------
>>> from ftsizing.plugin.fastuav.files import write_configuration  # doctest: +SKIP
>>> write_configuration("m600.yaml", "multirotor_mdo.yaml")          # doctest: +SKIP
"""

from __future__ import annotations

import importlib.resources
import importlib.util
from pathlib import Path

from ruamel.yaml import YAML

from ftsizing.io.errors import InputError

__all__ = [
    "FASTUAV_PREFIX",
    "available",
    "configuration_file",
    "fastuav_root",
    "mission_file",
    "resolve_mission",
    "resolved_configuration",
    "source_file",
    "write_configuration",
]

#: How ftsizing's shipped configurations name a mission file of the installed FAST-UAV.
FASTUAV_PREFIX = "fastuav::"
_INSTALL = "pip install 'ftsizing[fastuav]'"


def available() -> bool:
    """Whether FAST-UAV is installed (without importing it)."""
    return importlib.util.find_spec("fastuav") is not None


def fastuav_root() -> Path:
    """The folder of the installed ``fastuav`` package.

    Raises
    ------
    InputError
        FAST-UAV is not installed.
    """
    if not available():
        raise InputError(f"FAST-UAV is not installed ({_INSTALL})", field="fastuav")
    return Path(str(importlib.resources.files("fastuav")))


def _find(name: str, folders: tuple[str, ...], kind: str) -> Path:
    root = fastuav_root()
    for folder in folders:
        path = root / folder / name
        if path.is_file():
            return path
    known = sorted(
        {
            p.name
            for f in folders
            if (root / f).is_dir()
            for p in (root / f).iterdir()
            if p.suffix in (".yaml", ".yml", ".xml")
        }
    )
    raise InputError(f"no FAST-UAV {kind} named {name!r} in {root}; expected one of {known}", field=kind)


def configuration_file(name: str) -> Path:
    """FAST-UAV's configuration ``name`` (e.g. ``multirotor_mdo.yaml``), as ``gen_conf`` copies it."""
    return _find(name, ("configurations", "notebooks/data/configurations"), "configuration")


def mission_file(name: str) -> Path:
    """FAST-UAV's mission definition ``name`` (e.g. ``missions_multirotor.yaml``)."""
    return _find(name, ("missions", "notebooks/data/missions"), "mission")


def source_file(name: str) -> Path:
    """FAST-UAV's problem inputs ``name`` (e.g. ``problem_inputs_DJI_M600.xml``)."""
    return _find(name, ("notebooks/data/source_files",), "source file")


def resolve_mission(file_path: str, *, base: Path | None = None) -> str:
    """An absolute mission path from ``fastuav::NAME``, a path relative to ``base``, or a path.

    ``fastuav::NAME`` is FAST-UAV's installed mission NAME; ``../missions/NAME`` (how
    FAST-UAV's own configurations write it) is taken relative to ``base`` and, if no
    such file exists there, looked up by name among FAST-UAV's missions.
    """
    if FASTUAV_PREFIX in file_path:  # FAST-OAD may have put the configuration's folder before it
        return mission_file(file_path.rpartition(FASTUAV_PREFIX)[2]).as_posix()
    path = Path(file_path)
    if not path.is_absolute() and base is not None:
        path = (base / path).resolve()
    if path.is_file():
        return path.as_posix()
    return mission_file(path.name).as_posix()


def _yaml() -> YAML:
    """YAML 1.2, as FAST-OAD reads configurations (``1e-1`` is a number, not a string)."""
    yaml = YAML(typ="safe")
    yaml.default_flow_style = False
    yaml.sort_base_mapping_type_on_output = False
    return yaml


def _resolve_missions(node, base: Path):
    """Every ``file_path`` option of the model tree made absolute, in place."""
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "file_path" and isinstance(value, str):
                node[key] = resolve_mission(value, base=base)
            else:
                _resolve_missions(value, base)


def resolved_configuration(
    name: str,
    *,
    input_file: str = "./problem_inputs.xml",
    output_file: str = "./problem_outputs.xml",
    add_model: dict | None = None,
) -> dict:
    """FAST-UAV's configuration ``name`` as a dict, mission paths absolute.

    Parameters
    ----------
    name : str
        A FAST-UAV configuration file name (``fastoad plugin_info`` lists them).
    input_file, output_file : str
        The problem's XML files (relative to the written configuration's folder).
    add_model : dict, optional
        Systems appended to the top of ``model:`` (e.g. the fault-tolerance block).

    Returns
    -------
    dict
        The configuration, ready for ``yaml.safe_dump``.
    """
    path = configuration_file(name)
    conf = _yaml().load(path.read_text(encoding="utf-8"))
    conf["input_file"] = input_file
    conf["output_file"] = output_file
    _resolve_missions(conf.get("model", {}), path.parent)
    if add_model:
        clash = sorted(set(add_model) & set(conf["model"]))
        if clash:
            raise InputError(
                f"the added systems {clash} already name systems of {name}", source=str(path), field="model"
            )
        conf["model"].update(add_model)
    return conf


def write_configuration(
    dest: str | Path,
    name: str,
    *,
    add_model: dict | None = None,
    input_file: str = "./problem_inputs.xml",
    output_file: str = "./problem_outputs.xml",
) -> Path:
    """Write FAST-UAV's configuration ``name`` to ``dest`` so that it runs as it is.

    Mission paths become absolute paths into the installed FAST-UAV; the input and
    output files are ``input_file`` and ``output_file`` beside ``dest``. Returns ``dest``.
    """
    dest = Path(dest)
    conf = resolved_configuration(name, input_file=input_file, output_file=output_file, add_model=add_model)
    dest.parent.mkdir(parents=True, exist_ok=True)
    header = (
        f"# FAST-UAV's {name} (installed at {fastuav_root()}), written by\n"
        "# ftsizing.plugin.fastuav.files.write_configuration: mission paths resolved.\n"
    )
    with dest.open("w", encoding="utf-8") as stream:
        stream.write(header)
        _yaml().dump(conf, stream)
    return dest
