"""``run-info.json``: how a run directory was made (command, scenario, timings, versions)."""

from __future__ import annotations

import platform
import time
from pathlib import Path

from ftsizing.io.results import json_text

__all__ = ["VERSIONED", "collect_versions", "write_run_info"]

#: Distributions whose versions a report lists.
VERSIONED = ("ftsizing", "numpy", "scipy", "openmdao", "fast-oad-core", "matplotlib", "highspy", "numba")


def collect_versions() -> dict:
    """Python and the versions of the packages a run depends on (None if not installed)."""
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": platform.python_version()}
    for name in VERSIONED:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def write_run_info(
    folder: str | Path,
    *,
    command: str,
    scenario=None,
    times_s: dict | None = None,
    argv: list[str] | None = None,
    started: float | None = None,
) -> Path:
    """``run-info.json``: the command, its scenario, start time, timings and versions."""
    folder = Path(folder)
    name = getattr(scenario, "name", scenario)
    source = getattr(scenario, "source", None)
    text = None
    if source and Path(source).is_file():
        text = Path(source).read_text(encoding="utf-8")
    doc = {
        "command": command,
        "argv": argv,
        "scenario_name": name,
        "scenario_source": str(source) if source else None,
        "scenario_text": text,
        "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(started or time.time())),
        "times_s": times_s or {},
        "versions": collect_versions(),
    }
    path = folder / "run-info.json"
    path.write_text(json_text(doc), encoding="utf-8")
    return path
