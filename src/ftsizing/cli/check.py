"""``ftsizing check FILE``: the set-up of every command a scenario supports, and nothing else.

The scenario is loaded (every section typed, every name checked against its
vehicles), then each command it supports runs its own set-up
(:func:`ftsizing.cli.preflight.preflight`, the very function the command calls
before it starts): ``assess`` and ``size`` their ρ_ref, ``run`` the MDAO loop's
set-up and the scenarios it assesses, ``doe`` its variables' names and units
against the loop, ``evaluate`` its speeds and allocators, ``audit`` the scenarios
it names; and the output paths (``--out``, or the default ``ftsizing-runs/``) are
checked as the commands that write a run directory check them. Whatever ``check``
passes, a command never refuses after its work has started. Nothing is written.

A model file (plain, with ``effectors:``, or a configuration, with ``configuration:``)
is loaded as a vehicle, with its plausibility warnings.
"""

from __future__ import annotations

import sys

from ftsizing.cli.preflight import preflight, preflight_outputs
from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource, read_yaml

__all__ = ["add_parser", "check_scenario"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "check",
        help="validate a scenario (or a model) before any work",
        description="Load FILE and run the set-up of each command it supports (what the "
        "command itself checks before it starts: sections, rho_ref, the MDAO loop's set-up, "
        "DOE variables, output paths), without writing anything; print the commands it "
        "supports. A model file is checked as a vehicle.",
    )
    p.add_argument("file", metavar="FILE", help="bundled scenario name, or a scenario or model YAML")
    p.add_argument(
        "--out", metavar="DIR", help="the --out the commands will be given (default: ./ftsizing-runs/)"
    )
    p.add_argument("--force", action="store_true", help="as the commands' --force: a non-empty --out")
    p.set_defaults(func=_check)


#: The commands that write a run directory (``--out``), whose path ``check`` checks.
RUN_DIRECTORY_COMMANDS = ("size", "run", "doe", "evaluate", "audit")


def check_scenario(study, out: str | None = None, force: bool = False) -> list[str]:
    """Run the set-up of each of ``study``'s commands (InputError on the first problem).

    ``out``, ``force``: the run directory the commands will be given (default: a fresh
    one under ``ftsizing-runs/``), checked when a command writes one. Returns the commands.
    """
    for command in study.commands:
        preflight(study, command)
    if set(study.commands) & set(RUN_DIRECTORY_COMMANDS):
        preflight_outputs(out, force)
    return study.commands


def _check(args) -> int:
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.model.load import load_vehicle

    try:
        path = find_resource(args.file, "scenarios")
    except InputError as exc:  # maybe a bundled model's name
        try:
            path = find_resource(args.file, "models")
        except InputError:
            raise exc from None
    data = read_yaml(path)
    is_model = isinstance(data, dict) and ("effectors" in data or "configuration" in data)
    if is_model and not {"vehicle", "vehicles"} & set(data):
        veh = load_vehicle(path)
        from ftsizing.model.plausibility import plausibility_warnings

        for line in plausibility_warnings(veh):
            print(f"ftsizing: warning: {path}: {line}", file=sys.stderr)
        print(f"{path}: model {veh.name!r} is valid ({veh.m} effectors, axes {' '.join(veh.authority_axes)})")
        return 0
    study = load_scenario(path)
    commands = check_scenario(study, args.out, args.force)
    from ftsizing.cli.finish import warn_implausible

    warn_implausible(study)
    print(f"{path}: scenario {study.name!r} is valid; commands it supports: {', '.join(commands) or 'none'}")
    return 0
