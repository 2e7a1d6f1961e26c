"""Figures drawn in forked processes (ftsizing.plots.parallel): same files, errors surface."""

from __future__ import annotations

import os
from functools import partial
from pathlib import Path

import pytest

from ftsizing.plots import parallel


def _write(path: Path, text: str) -> None:
    path.write_text(f"{text} from {os.getpid()}")


def test_jobs_run_in_other_processes_when_forking_is_possible(tmp_path):
    handles = parallel.start_jobs([partial(_write, tmp_path / f"{i}.txt", str(i)) for i in range(2)])
    parallel.finish_jobs(handles)
    texts = [(tmp_path / f"{i}.txt").read_text() for i in range(2)]
    assert [t.split(" from ")[0] for t in texts] == ["0", "1"]
    pids = {int(t.split(" from ")[1]) for t in texts}
    if parallel.can_fork():
        assert os.getpid() not in pids and len(pids) == 2
    else:
        assert pids == {os.getpid()}


def test_serial_when_forking_is_not_safe(tmp_path, monkeypatch):
    monkeypatch.setattr(parallel, "can_fork", lambda: False)
    handles = parallel.start_jobs([partial(_write, tmp_path / "a.txt", "a")])
    assert not (tmp_path / "a.txt").exists()  # nothing ran yet: finish_jobs runs it
    parallel.finish_jobs(handles)
    assert (tmp_path / "a.txt").read_text() == f"a from {os.getpid()}"


def _fail():
    raise ValueError("cannot draw this figure")


def test_a_failing_job_raises_its_own_error_in_the_parent():
    handles = parallel.start_jobs([_fail])
    with pytest.raises(ValueError, match="cannot draw this figure"):
        parallel.finish_jobs(handles)


def test_no_fork_under_mpi(monkeypatch):
    import sys
    import types

    monkeypatch.setitem(sys.modules, "mpi4py.MPI", types.ModuleType("mpi4py.MPI"))
    assert not parallel.can_fork()
