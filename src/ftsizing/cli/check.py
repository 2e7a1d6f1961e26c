"""``ftsizing check FILE``: validate a scenario (or a model) for every command it declares.

Nothing is computed and nothing written: the scenario is loaded (every section
typed, every name checked against its vehicles), then each command it supports
checks what it alone needs — ``doe`` its variables' names and units against the
loop, ``evaluate`` its speeds and allocators, ``audit`` the scenarios it names.
A model file (plain, with ``effectors:``, or a configuration, with ``configuration:``)
is loaded as a vehicle, with its plausibility warnings.
"""

from __future__ import annotations

import sys

from ftsizing.io.errors import InputError
from ftsizing.io.resources import find_resource, read_yaml

__all__ = ["add_parser", "check_scenario"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "check",
        help="validate a scenario (or a model) before any work",
        description="Load FILE and check everything each command it supports needs, "
        "without computing or writing anything; print the commands it "
        "supports. A model file is checked as a vehicle.",
    )
    p.add_argument("file", metavar="FILE", help="bundled scenario name, or a scenario or model YAML")
    p.set_defaults(func=_check)


def check_scenario(study) -> list[str]:
    """Check ``study`` for each of its commands (InputError on the first problem); its commands."""
    from ftsizing.controllability.indices.scenario import load_scenario

    for command in study.commands:
        if command == "doe":
            from ftsizing.mdao.drivers.doe import check_doe

            check_doe(study)
        elif command == "evaluate":
            from ftsizing.allocation.study import load_evaluation

            load_evaluation(study)
        elif command == "audit":
            for name in [*study.audit.scenarios, *([study.audit.sizing] if study.audit.sizing else [])]:
                load_scenario(name)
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
    commands = check_scenario(study)
    from ftsizing.cli.finish import warn_implausible

    warn_implausible(study)
    print(f"{path}: scenario {study.name!r} is valid; commands it supports: {', '.join(commands) or 'none'}")
    return 0
