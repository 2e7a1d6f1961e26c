"""``report.html`` of a run directory: one self-contained page built from the directory's files.

:func:`write_report` reads what the commands wrote (JSON, CSV, figures) and never
recomputes: ``ftsizing report RUN_DIR`` rebuilds the page of any run directory.
"""

from ftsizing.report.html import build_report, write_report
from ftsizing.report.run_info import write_run_info

__all__ = ["build_report", "write_report", "write_run_info"]
