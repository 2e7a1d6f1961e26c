"""Compiling the XACAI kernels before their first use: in a forked process, or rank 0 first.

In a fresh environment the first call of :func:`~ftsizing.controllability.authority.xacai`
compiles the numba kernels of :mod:`ftsizing.controllability.kernel` (seconds; then
they load from numba's on-disk cache, see :mod:`~ftsizing.controllability._numba_cache`).
A command that knows it will need them can have them compiled while it does
other things:

* :func:`start_background_compile` forks a process that compiles the ``xacai_kernel``
  variants a set of vehicles needs (n = 4 axes, or the general pass for n ≤ 5) and
  writes them to the cache, while the caller goes on importing, loading and setting
  up on the other core (and compiles the small ``balance`` kernel itself). The
  compile of ``xacai_kernel`` is split between the two: the caller first compiles
  the two helpers it calls last (:func:`compile_last_helpers`), which the forked
  process then loads from the cache when its typing reaches them. Before
  the first ``xacai_kernel`` call, ``authority`` waits for that process
  (:func:`~ftsizing.controllability._numba_cache.wait_for_background_compile`) and
  then loads it from the cache. Nothing starts when the cache already
  holds them, where forking is not safe (no ``fork`` start method, a process under
  MPI or with threads running) or on a single usable core: the first call then
  compiles in the process, as before.
* :func:`compile_on_rank0` does the same for MPI ranks without forking: rank 0
  compiles (or loads) the kernels while the others wait at a barrier, then load
  them from the cache, so that ranks neither compile the same kernels side by side
  nor write the same cache files at once. :func:`compile_on_rank0_unless_cached`
  skips it, barrier included, when the cache already holds them: the ranks then load
  them side by side instead of one after the other.

Compiling here changes nothing in any result: the compiled code is the one the first
call would compile (the same call path, :func:`compile_kernels`); a failure in the
forked process only means the first call compiles in the process.

Concurrency: numba writes each cache file to a temporary name and renames it into
place, so a reader sees a whole file or none; the parent only reads the cache after
the child has ended (or after :data:`WAIT_S`, then it compiles itself, which is
safe too).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
import threading

import numpy as np

from ftsizing.controllability import _numba_cache

__all__ = [
    "compile_kernels",
    "compile_last_helpers",
    "compile_on_rank0",
    "compile_on_rank0_unless_cached",
    "kernel_axes",
    "kernels_cached",
    "start_background_compile",
]

#: Axis counts the compiled pass answers (``authority.xacai``: n ≤ 5; more uses the array code).
MAX_AXES = 5


def kernel_axes(vehicles) -> set[int]:
    """The axis counts n ≤ :data:`MAX_AXES` of ``vehicles`` (those with an ``n``): what to compile."""
    axes = {getattr(v, "n", None) for v in vehicles}
    return {int(n) for n in axes if isinstance(n, int) and 1 < n <= MAX_AXES}


def _variants(axes) -> set[str]:
    """Kernel variants: ``"n4"`` (the written-out n = 4 pass) and ``"general"`` (other n)."""
    return {"n4" if n == 4 else "general" for n in axes if 1 < n <= MAX_AXES}


def compile_kernels(axes, *, balance: bool = True) -> None:
    """Compile (or load from the cache) the kernels for these axis counts, in this process.

    One :func:`~ftsizing.controllability.authority.xacai` per axis count on a small
    problem (n axes, n + 1 effectors): the same call path, hence the same
    signatures, as every later call, then the circle kernel of ``max_xacai``
    (:mod:`~ftsizing.controllability.circle_kernel`). ``balance=False``:
    ``xacai_kernel`` alone (authority's ``xacai_compiled``, the path ``xacai``
    takes after balancing; the caller compiles the circle kernel meanwhile).
    """
    from ftsizing.controllability.authority import xacai, xacai_compiled
    from ftsizing.controllability.circle_kernel import compile_kernel as compile_circle_kernel

    for n in sorted({n for n in axes if 1 < n <= MAX_AXES}):
        problem = (
            np.hstack([np.eye(n), np.ones((n, 1))]),
            np.zeros((n, n + 1)),
            -np.ones(n + 1),
            np.ones(n + 1),
            np.zeros(n),
        )
        if balance:
            xacai(*problem)
        else:
            xacai_compiled(*problem, skip=False)
    if balance:
        compile_circle_kernel()


def compile_last_helpers() -> None:
    """Compile (or load) the helpers ``xacai_kernel`` calls last, with the types it passes them.

    About a quarter of the whole compile
    (:func:`ftsizing.controllability.kernel.compile_last_helpers` lists them). A
    helper already in numba's cache is loaded instead, so the process that starts
    the background compile runs this first: the two processes then compile
    different parts side by side. numba is imported here, on first use.
    """
    from ftsizing.controllability.kernel import compile_last_helpers as compile_kernel_helpers

    compile_kernel_helpers()


def kernels_cached(axes) -> bool:
    """Whether numba's cache already holds ``xacai_kernel`` for ``axes`` (for this source).

    Reads numba's cache index (its file format: an internal of numba, hence the
    caution): entries with the variant's signature (``R`` None for n = 4, an array
    otherwise) and the current bytecode. Any doubt answers False (a background
    compile then loads instead of compiling). ``balance`` is not looked at: small, it
    is compiled by the process that calls it (see :func:`start_background_compile`).
    """
    from ftsizing.controllability import kernel

    try:
        signatures = _cached_signatures(kernel.xacai_kernel)
    except Exception:  # numba's internals moved: assume not cached
        return False
    have = {"n4" if _is_none(args[6]) else "general" for args in signatures if len(args) > 6}
    return _variants(axes) <= have


def _cached_signatures(dispatcher) -> list[tuple]:
    """Argument types of the cache index's entries for ``dispatcher``'s current bytecode."""
    import hashlib

    code = hashlib.sha256(dispatcher.py_func.__code__.co_code).hexdigest()
    index = dispatcher._cache._cache_file._load_index()  # {(sig, magic, (code, cells)): file}
    return [tuple(getattr(key[0], "args", key[0])) for key in index if key[2][0] == code]


def _is_none(numba_type) -> bool:
    from numba.core import types

    return isinstance(numba_type, (types.NoneType, types.Omitted))


def _can_fork() -> bool:
    """Forking is safe and useful: ``fork`` exists, no MPI, no other thread, two cores or more."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        cores = os.cpu_count() or 1
    return (
        "fork" in multiprocessing.get_all_start_methods()
        and "mpi4py.MPI" not in sys.modules
        and threading.active_count() == 1
        and cores > 1
    )


def _compile_and_exit(axes) -> None:
    """The forked process: compile ``xacai_kernel``, write the cache, exit (1 on any failure)."""
    try:
        compile_kernels(axes, balance=False)
    except BaseException:  # the parent then compiles in-process
        os._exit(1)
    os._exit(0)


def start_background_compile(axes) -> bool:
    """Compile ``xacai_kernel`` for ``axes`` in a forked process; whether one was started.

    Returns once this process has compiled the helpers the forked one would compile
    last (:func:`compile_last_helpers`; a failure there only leaves them to the
    forked process). The caller's first ``xacai`` compiles the small ``balance``
    kernel itself (both cores work) and then waits for this process before it
    calls ``xacai_kernel``, the longest compile (times in docs/performance.md). Not started (False)
    when nothing is to compile (no n ≤ 5, or already cached), when a compile is
    already pending, or where :func:`_can_fork` is false; the first kernel call then
    compiles or loads as usual.
    """
    axes = {n for n in axes if 1 < n <= MAX_AXES}
    if not axes or _numba_cache.background_compile_pending() or not _can_fork():
        return False
    if kernels_cached(axes):
        return False
    process = multiprocessing.get_context("fork").Process(
        target=_compile_and_exit, args=(sorted(axes),), name="ftsizing-compile", daemon=True
    )
    process.start()
    _numba_cache.set_background_compile(process)
    with contextlib.suppress(Exception):  # else the forked process compiles them, as before
        compile_last_helpers()
    return True


def compile_on_rank0(comm, axes) -> None:
    """Under MPI: rank 0 compiles (or loads) the kernels, then every rank goes on.

    The other ranks wait at a barrier and load the kernels from the cache at their
    first call. Without a communicator (None) or with one rank nothing is done: the
    first call compiles or loads.
    """
    if comm is None or comm.size == 1:
        return
    try:
        if comm.rank == 0:
            compile_kernels(axes)
    finally:  # a failure on rank 0 is raised there, after releasing the others
        comm.Barrier()


def compile_on_rank0_unless_cached(comm, axes) -> bool:
    """Under MPI: :func:`compile_on_rank0` unless the cache holds the kernels; whether it ran.

    Rank 0 reads numba's cache index (:func:`kernels_cached`; any doubt answers
    False) and tells the other ranks, so that all take the same branch. With the
    kernels cached every rank loads them at its first call, side by side: no rank
    waits for rank 0 to load them first (a quarter of a second, docs/performance.md,
    "The fixed cost of a run"). Otherwise rank 0 compiles while the others wait.
    Without a communicator (None) or with one rank nothing is done.
    """
    if comm is None or comm.size == 1:
        return False
    cached = False
    if comm.rank == 0:
        with contextlib.suppress(Exception):  # numba missing or moved: compile as before
            cached = kernels_cached(axes)
    if comm.bcast(cached, root=0):
        return False
    compile_on_rank0(comm, axes)
    return True
