"""The end of every command that writes a run directory: ``run-info.json``, ``report.html``, one line."""

from __future__ import annotations

from pathlib import Path

__all__ = ["finish_line", "finish_run_directory", "warn_implausible"]


def warn_implausible(study) -> list[str]:
    """Print one ``ftsizing: warning:`` line per plausibility warning of the study's vehicles.

    Returns the lines (file: vehicle: what), for the results' ``warnings`` field.
    """
    import sys

    from ftsizing.model.plausibility import plausibility_warnings

    lines = [
        f"{v.source}: {w}" if getattr(v, "source", None) else w
        for v in study.vehicles.values()
        for w in plausibility_warnings(v)
    ]
    for line in lines:
        print(f"ftsizing: warning: {line}", file=sys.stderr)
    return lines


def finish_run_directory(
    folder, command: str, scenario, times_s: dict, started: float, argv: list[str] | None = None
) -> Path:
    """Write ``run-info.json`` (command, scenario, timings, versions) and ``report.html``.

    The run is then complete: its ``INCOMPLETE`` marker is removed
    (:func:`ftsizing.io.rundir.complete_run`). Returns the report's path.
    """
    from ftsizing.io.rundir import complete_run
    from ftsizing.report import write_report, write_run_info

    write_run_info(
        folder,
        command=command,
        scenario=scenario,
        times_s=times_s,
        argv=["ftsizing", *argv] if argv is not None else None,
        started=started,
    )
    report = write_report(folder)
    complete_run(folder)
    return report


def finish_line(folder, report) -> str:
    """The one line every command ends with: the folder and the report to open."""
    return f"done: results in {folder}/ ; open {report} in a browser"
