"""Where the compiled kernels are cached: a writable directory, so no process compiles twice.

The kernels (:mod:`~ftsizing.controllability.kernel`,
:mod:`~ftsizing.controllability.exact_kernel`) use ``numba.njit(cache=True)``.
Numba writes its cache next to the sources (``__pycache__``) when that is
writable, else in the user's cache directory (``~/.cache`` or
``$XDG_CACHE_HOME``). When neither is writable (a read-only site directory and
a read-only or missing home, as on some cluster nodes and containers) numba
would compile again in every process and every MPI rank; then, and only if
``NUMBA_CACHE_DIR`` is not set, it is pointed at a per-user folder under the
temporary directory. Called before numba is imported.

It also holds the compile that :mod:`~ftsizing.controllability.precompile` may have
started in a forked process: :func:`wait_for_background_compile`, called before the
first kernel call, waits for it, so that the kernels are then loaded from the cache
it wrote instead of compiled a second time.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

#: Longest wait for a background compile (s); after it the process compiles itself.
WAIT_S = 600.0

_background = None  # the multiprocessing.Process compiling the kernels, if any


def _writable(path: Path) -> bool:
    while not path.exists():  # the first existing parent decides
        if path.parent == path:
            return False
        path = path.parent
    return os.access(path, os.W_OK)


def ensure_cache_dir() -> str | None:
    """Set ``NUMBA_CACHE_DIR`` when numba would have nowhere to cache; the folder set, or None."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    here = Path(__file__).resolve().parent
    user = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    if _writable(here / "__pycache__") or _writable(user / "numba"):
        return None
    uid = os.getuid() if hasattr(os, "getuid") else os.environ.get("USERNAME", "user")
    folder = Path(tempfile.gettempdir()) / f"ftsizing-numba-{uid}"
    folder.mkdir(parents=True, exist_ok=True)
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    return str(folder)


def set_background_compile(process) -> None:
    """Record the process compiling the kernels (precompile.start_background_compile)."""
    global _background
    _background = process


def background_compile_pending() -> bool:
    return _background is not None


def wait_for_background_compile(timeout: float = WAIT_S) -> bool:
    """Wait for the background compile, if one was started; whether it succeeded.

    After ``timeout`` seconds it is stopped (numba writes its cache files whole, by
    renaming, so none is left half written) and the caller compiles in its process.
    """
    global _background
    process, _background = _background, None
    if process is None:
        return False
    process.join(timeout)
    if process.is_alive():
        process.terminate()
        process.join()
        return False
    return process.exitcode == 0
