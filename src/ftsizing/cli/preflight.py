"""What each command validates before its work starts: one set-up, shared with ``check``.

Every command calls :func:`preflight` on its loaded scenario (and
:func:`preflight_outputs` on its output paths) before it computes or writes
anything; ``ftsizing check`` calls the same functions for every command the
scenario supports. Whatever ``check`` passes, a command therefore never refuses
(exit status 2) after its work has started.

=============  =====================================================================
command        its set-up, beyond loading the scenario (every section typed, every
               name checked against its vehicles)
=============  =====================================================================
``assess``     the sections it needs; ρ_ref of the reference (the nominal index)
``size``       the sections it needs; ρ_ref of every index it sizes on
``run``        as ``size``; every scenario ``outputs.assessment`` names; the MDAO
               loop's set-up (effector groups, initial design, mass model, conditions)
``doe``        the MDAO loop's set-up, built; the DOE variables' names and units
``evaluate``   speeds, limits, allocators and fault sets of ``evaluation:``
``audit``      every scenario the ``audit:`` section names
``simulate``   the ``simulation:`` section: allocator and options, failures against
               the vehicle, the control law's gain
=============  =====================================================================
"""

from __future__ import annotations

from ftsizing.io.rundir import check_new_files, check_out

__all__ = ["COMMAND_SETUPS", "preflight", "preflight_outputs"]


def _assessment_reference(study, index=None) -> None:
    """The assessment's ρ_ref (one, or one per condition), refused as ``assess`` would refuse it."""
    from ftsizing.controllability.assessment import condition_reference, reference_index

    if not study.reference:
        return
    if not study.conditions:
        reference_index(study, index)
        return
    for c in study.conditions:
        condition_reference(study, c, index or study.index)


def _assess(study, options) -> None:
    study.require("assess")
    index = options.get("index")
    if index is not None:
        from ftsizing.controllability.assessment import verdict_index

        verdict_index(index, field="--index")
    _assessment_reference(study, index)


def _size(study, options) -> None:
    from ftsizing.sizing.study import check_references

    study.require("size")
    check_references(study, options.get("index"))


def _run(study, options) -> None:
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.mdao import setup_from_study
    from ftsizing.sizing.study import check_references

    study.require("run")
    _assessment_reference(study)
    for name in study.outputs.assessment or []:
        sub = load_scenario(name)
        sub.require("assess")
        _assessment_reference(sub)
    check_references(study)
    setup_from_study(study)


def _doe(study, options) -> None:
    from ftsizing.mdao.drivers.doe import check_doe

    study.require("doe")
    check_doe(study)


def _evaluate(study, options) -> None:
    from ftsizing.allocation.study import load_evaluation

    load_evaluation(study)


def _audit(study, options) -> None:
    from ftsizing.controllability.indices.scenario import load_scenario
    from ftsizing.sizing.study import check_references

    study.require("audit")
    spec = study.audit
    indices = list(dict.fromkeys(spec.indices))
    for name in spec.scenarios:
        sub = load_scenario(name)
        sub.require("assess")
        for ix in indices:
            _assessment_reference(sub, ix)
    if spec.sizing:
        sized = load_scenario(spec.sizing)
        for ix in indices:
            check_references(sized, ix)


def _simulate(study, options) -> None:
    from ftsizing.dynamics.scenario_runs import prepare

    prepare(study)


#: Command -> its set-up ``f(study, options)``, raising InputError on the first problem.
COMMAND_SETUPS = {
    "assess": _assess,
    "size": _size,
    "run": _run,
    "doe": _doe,
    "evaluate": _evaluate,
    "audit": _audit,
    "simulate": _simulate,
}


def preflight(study, command: str, **options) -> None:
    """Validate everything ``command`` needs of ``study`` before it starts (InputError if not).

    ``options``: the command-line options the set-up depends on (``index``), checked
    by the command first.
    Nothing is computed beyond the set-up and nothing is written.
    """
    COMMAND_SETUPS[command](study, options)


def preflight_outputs(out=None, force: bool = False, json=None, csv=None) -> None:
    """The output paths of a command: ``--out`` (or the default root) and ``--json``/``--csv``."""
    check_out(out, force)
    check_new_files(json, csv, force=force, out=out)
