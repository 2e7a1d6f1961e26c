"""Drawing independent figures in forked processes while the parent goes on.

Rendering is the slow part of the figures (text layout and rasterisation in
matplotlib, seconds for a large heat map in PNG and SVG; docs/performance.md),
single-threaded and independent from figure to figure. :func:`start_jobs` forks
one process per job (each inherits the imported modules and the results in
memory: nothing is pickled, nothing is imported again); :func:`finish_jobs` waits
for them. The files are the ones the same calls would write in the parent.

Serial (each job run in the parent by :func:`finish_jobs`) where forking is not
safe or not useful: no ``fork`` start method (Windows, macOS default), a process
under MPI (``mpi4py.MPI`` imported: forking an MPI process is undefined), or a
single usable core.
"""

from __future__ import annotations

import multiprocessing
import os
import sys

__all__ = ["can_fork", "finish_jobs", "start_jobs"]


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def can_fork() -> bool:
    """Whether :func:`start_jobs` runs its jobs in forked processes (see the module notes)."""
    return (
        "fork" in multiprocessing.get_all_start_methods() and "mpi4py.MPI" not in sys.modules and _cores() > 1
    )


def _quiet(job) -> None:
    """Run ``job`` in the child; on failure exit with status 1, the parent runs it again."""
    try:
        job()
    except BaseException:  # reported by the parent's run of the same job
        os._exit(1)


def start_jobs(jobs) -> list:
    """Start every job (a function of no argument) in a forked process; the handles.

    Where :func:`can_fork` is false nothing starts: :func:`finish_jobs` runs them.
    """
    if not can_fork():
        return [(job, None) for job in jobs]
    context = multiprocessing.get_context("fork")
    handles = []
    for job in jobs:
        process = context.Process(target=_quiet, args=(job,), daemon=True)
        process.start()
        handles.append((job, process))
    return handles


def finish_jobs(handles) -> None:
    """Wait for the jobs of :func:`start_jobs`; a job whose process failed runs again here.

    Run again in this process, a failing job raises its own error (with its
    traceback) where the caller can report it; a job not started runs here too.
    """
    for job, process in handles:
        if process is not None:
            process.join()
            if process.exitcode == 0:
                continue
        job()
