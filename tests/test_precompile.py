"""Compiling the kernels ahead of their first use: same signatures, a fork only when it helps,
rank 0 first under MPI, and a package whose import does not pull in numba or OpenMDAO."""

import json
import os
import subprocess
import sys
import types

import numpy as np
import pytest

from ftsizing.controllability import _numba_cache, precompile


def _python(code: str, **env) -> str:
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env={**os.environ, **env}, timeout=600
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout.strip().splitlines()[-1]


def test_the_warm_up_compiles_what_a_real_call_uses():
    """After compile_kernels({4}) (xacai_kernel alone, then with balance), a real n = 4 call
    (the hybrid) adds no signature."""
    out = _python("""
import json
from ftsizing.controllability import kernel, precompile
from ftsizing.controllability.authority import xacai
from ftsizing.model.load import load_vehicle
precompile.compile_kernels({4}, balance=False)
assert not kernel.balance.signatures
precompile.compile_kernels({4})
before = [str(s) for s in kernel.xacai_kernel.signatures] + [str(s) for s in kernel.balance.signatures]
v = load_vehicle("hybrid_fw_vtol")
xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0, degenerate="skip")
xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0)
after = [str(s) for s in kernel.xacai_kernel.signatures] + [str(s) for s in kernel.balance.signatures]
print(json.dumps([before, after, precompile.kernels_cached({4})]))
""")
    before, after, cached = json.loads(out)
    assert before == after and len(before) == 2  # one xacai_kernel (n = 4 variant), one balance
    assert "none" in before[0]  # R = None: the written-out n = 4 pass alone
    assert cached


def test_the_helpers_compiled_beside_the_fork_are_the_ones_the_kernel_loads(tmp_path):
    """Empty cache: compile_last_helpers in one process, then xacai_kernel in another loads
    both helpers from the cache (the argument types match) and compiles the rest."""
    _python(
        "from ftsizing.controllability import precompile; precompile.compile_last_helpers(); print('ok')",
        NUMBA_CACHE_DIR=str(tmp_path),
    )
    out = _python(
        """
import json
from ftsizing.controllability import kernel, precompile
precompile.compile_kernels({4}, balance=False)
print(json.dumps({f.__name__: [sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values()),
                               len(f.signatures)]
                  for f in (kernel._null_terms, kernel._circle_min, kernel._null_basis4,
                            kernel.xacai_kernel)}))
""",
        NUMBA_CACHE_DIR=str(tmp_path),
    )
    stats = json.loads(out)
    assert stats["_null_terms"] == [1, 0, 1] and stats["_circle_min"] == [1, 0, 1]  # loaded
    assert stats["_null_basis4"][0] == 0 and stats["xacai_kernel"] == [0, 1, 1]  # compiled here


def test_kernel_axes_keeps_what_the_compiled_pass_answers(hybrid):
    many = types.SimpleNamespace(n=6)  # more than 5 axes: the array code
    assert precompile.kernel_axes([hybrid, many, object()]) == {4}
    assert precompile._variants({2, 3, 4, 5, 6}) == {"n4", "general"}


def test_nothing_forks_when_the_kernels_are_cached(hybrid):
    precompile.compile_kernels({4})  # compiled or loaded: now in the cache
    assert precompile.kernels_cached({4})
    assert not precompile.start_background_compile({4})
    assert not _numba_cache.background_compile_pending()


def test_no_fork_under_mpi(monkeypatch):
    monkeypatch.setitem(sys.modules, "mpi4py.MPI", types.ModuleType("mpi4py.MPI"))
    monkeypatch.setattr(precompile, "kernels_cached", lambda axes: False)
    assert not precompile._can_fork()
    assert not precompile.start_background_compile({4})


def test_nothing_to_compile_for_six_axes():
    assert not precompile.start_background_compile({6})


def test_the_first_kernel_call_waits_for_the_background_process(monkeypatch):
    """wait_for_background_compile joins the recorded process and reports its exit status."""
    import multiprocessing

    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("no fork")
    ctx = multiprocessing.get_context("fork")
    for status, ok in ((0, True), (3, False)):
        process = ctx.Process(target=os._exit, args=(status,))
        process.start()
        _numba_cache.set_background_compile(process)
        assert _numba_cache.background_compile_pending()
        assert _numba_cache.wait_for_background_compile() is ok
        assert not _numba_cache.background_compile_pending()
    assert _numba_cache.wait_for_background_compile() is False  # none pending


def test_a_stuck_background_process_is_stopped():
    import multiprocessing
    import time

    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("no fork")
    process = multiprocessing.get_context("fork").Process(target=time.sleep, args=(60,))
    process.start()
    _numba_cache.set_background_compile(process)
    assert _numba_cache.wait_for_background_compile(timeout=0.2) is False
    assert not process.is_alive()


class _Comm:
    def __init__(self, rank, size=2):
        self.rank, self.size, self.calls = rank, size, []

    def Barrier(self):  # mpi4py's name
        self.calls.append("barrier")


@pytest.mark.parametrize("rank", [0, 1])
def test_rank0_compiles_the_others_wait(monkeypatch, rank):
    compiled = []
    monkeypatch.setattr(precompile, "compile_kernels", lambda axes: compiled.append(axes))
    comm = _Comm(rank)
    precompile.compile_on_rank0(comm, {4})
    assert compiled == ([{4}] if rank == 0 else [])
    assert comm.calls == ["barrier"]


def test_a_failure_on_rank0_still_releases_the_others(monkeypatch):
    def fail(axes):
        raise RuntimeError("no compiler")

    monkeypatch.setattr(precompile, "compile_kernels", fail)
    comm = _Comm(0)
    with pytest.raises(RuntimeError):
        precompile.compile_on_rank0(comm, {4})
    assert comm.calls == ["barrier"]
    precompile.compile_on_rank0(None, {4})  # serial: nothing to coordinate (lazy first call)


@pytest.mark.slow
def test_a_fresh_cache_is_filled_in_the_background_and_loaded(tmp_path):
    """Empty cache: the fork compiles, the parent's first call loads (no compile), same index."""
    out = _python(
        """
import json
from ftsizing.controllability import kernel, precompile
from ftsizing.controllability.authority import _xacai_arrays, xacai
from ftsizing.model.load import load_vehicle
v = load_vehicle("hybrid_fw_vtol")
cached_before = precompile.kernels_cached({4})
started = precompile.start_background_compile({4})
value = xacai(v.Bl, v.Bnl, v.lower, v.upper, v.u0).value
stats = kernel.xacai_kernel.stats
print(json.dumps([cached_before, started, sum(stats.cache_hits.values()),
                  sum(stats.cache_misses.values()), precompile.kernels_cached({4}), value,
                  _xacai_arrays(v.Bl, v.Bnl, v.lower, v.upper, v.u0).value]))
""",
        NUMBA_CACHE_DIR=str(tmp_path),
    )
    cached_before, started, hits, misses, cached_after, value, ref = json.loads(out)
    assert not cached_before and started and cached_after
    assert hits == 1 and misses == 0
    assert value == pytest.approx(ref, rel=1e-10)


def test_importing_the_package_imports_no_framework():
    """``import ftsizing`` is cheap (PEP 562): the commands import what they use."""
    out = _python("""
import json, sys
import ftsizing
heavy = [m for m in ("numba", "scipy", "openmdao", "matplotlib", "highspy") if m in sys.modules]
names = [n for n in ftsizing.__all__ if getattr(ftsizing, n, None) is None]
print(json.dumps([heavy, names, sorted(set(ftsizing.__all__) - set(dir(ftsizing)))]))
""")
    heavy, unresolved, undiscoverable = json.loads(out)
    assert heavy == [] and unresolved == [] and undiscoverable == []


def test_an_unknown_name_is_an_attribute_error():
    import ftsizing

    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        ftsizing.nonexistent  # noqa: B018
    assert np.isfinite(
        ftsizing.xacai(np.eye(2), np.zeros((2, 2)), -np.ones(2), np.ones(2), np.zeros(2)).value
    )


def test_run_starts_no_compile_when_the_kernels_are_cached():
    from ftsizing.cli.run import start_kernel_compile
    from ftsizing.model.scenario import load_scenario

    precompile.compile_kernels({4})
    assert not start_kernel_compile(load_scenario("paper_case_study"), figures=True)
    assert not _numba_cache.background_compile_pending()


def _mpirun():
    import shutil
    from pathlib import Path

    own = Path(sys.executable).parent / "mpirun"
    return str(own) if own.exists() else shutil.which("mpirun")


@pytest.mark.slow
@pytest.mark.mpi
def test_two_ranks_compile_the_kernels_once(tmp_path):
    """Empty cache, ``mpirun -n 2 ftsizing doe``: every cache file is written once (rank 0)."""
    from pathlib import Path

    pytest.importorskip("mpi4py")
    if _mpirun() is None:
        pytest.skip("mpirun not found")
    small = Path(__file__).parent / "data" / "doe_small.yaml"
    env = {
        **os.environ,
        "OMPI_ALLOW_RUN_AS_ROOT": "1",
        "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
        "NUMBA_CACHE_DIR": str(tmp_path / "numba"),
        "NUMBA_DEBUG_CACHE": "1",
    }
    cmd = [
        _mpirun(),
        "--oversubscribe",
        "-n",
        "2",
        sys.executable,
        "-m",
        "ftsizing.cli",
        "doe",
        str(small),
        "--out",
        str(tmp_path / "out"),
        "--no-figures",
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    saved = [line for line in (proc.stdout + proc.stderr).splitlines() if "data saved to" in line]
    assert saved and len(saved) == len(set(saved))  # no kernel compiled (and written) twice
    assert any("xacai_kernel" in line for line in saved)
