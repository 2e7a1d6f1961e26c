"""``ftsizing report RUN_DIR``: rebuild ``report.html`` from the files of a run directory."""

from __future__ import annotations

from pathlib import Path

from ftsizing.io.errors import InputError

__all__ = ["add_parser"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "report",
        help="(re)build report.html of a run directory",
        description="Rebuild RUN_DIR/report.html (self-contained, offline) from the "
        "JSON, CSV and figures that run, size, doe or evaluate wrote there.",
    )
    p.add_argument("run_dir", metavar="RUN_DIR", help="a run directory of ftsizing run/size/doe/evaluate")
    p.set_defaults(func=_report)


KNOWN = ("summary.json", "sizing.json", "mdao.json", "doe.json", "results.json", "run-info.json")


def _report(args) -> int:
    from ftsizing.cli.finish import finish_line
    from ftsizing.report import write_report

    folder = Path(args.run_dir)
    if not folder.is_dir():
        raise InputError("is not a directory", source=str(folder), field="RUN_DIR")
    if not any((folder / name).is_file() for name in KNOWN) and not any(folder.glob("assessment-*.json")):
        raise InputError(
            f"holds none of {', '.join(KNOWN)}: not a run directory of ftsizing",
            source=str(folder),
            field="RUN_DIR",
        )
    print(finish_line(folder, write_report(folder)))
    return 0
