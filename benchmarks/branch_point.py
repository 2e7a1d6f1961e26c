"""The package as it was at the branch point of the ``scale`` work, runnable.

``extract()`` writes the branch point's ``src``, ``models`` and ``scenarios``
(``git archive``) into a folder laid out as the installed package is
(``ftsizing._models`` and ``ftsizing._scenarios`` inside ``ftsizing``), and
``run_python(code)`` runs a snippet in a fresh interpreter with that folder
first on ``PYTHONPATH``. The benchmark times the branch-point loop with it in
the same run as today's; tools/make_mdao_reference.py computes the stored
reference with it. Nothing is transcribed: the old code runs.
"""

from __future__ import annotations

import io
import os
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

#: The commit the ``scale`` branch started from (before any of its speed-ups).
BRANCH_POINT = "7bca55b92f36e7e6b6b6c3be8032cd4995b71665"
REPO = Path(__file__).resolve().parents[1]


def extract(dest: str | Path, commit: str = BRANCH_POINT) -> Path:
    """The branch point's package under ``dest/src`` (returned)."""
    dest = Path(dest)
    blob = subprocess.run(
        ["git", "-C", str(REPO), "archive", commit, "src", "models", "scenarios"],
        check=True,
        capture_output=True,
    ).stdout
    with tarfile.open(fileobj=io.BytesIO(blob)) as tar:
        tar.extractall(dest, filter="data")
    src = dest / "src"
    for kind in ("models", "scenarios"):
        shutil.move(str(dest / kind), str(src / "ftsizing" / f"_{kind}"))
    return src


def run_python(
    src: str | Path | None,
    code: str,
    *,
    env: dict | None = None,
    timeout: float = 3600,
    prefix: list | None = None,
) -> str:
    """stdout of ``python -c code`` with ``src`` first on the path (raises on failure).

    ``src=None`` runs the installed (today's) package; ``prefix`` goes before the
    interpreter (``mpirun -n 2``).
    """
    full = {**os.environ, **(env or {})}
    if src is not None:
        full["PYTHONPATH"] = os.pathsep.join([str(src), full.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    proc = subprocess.run(
        [*(prefix or []), sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env=full,
        timeout=timeout,
        cwd=str(src) if src is not None else None,
    )
    if proc.returncode != 0:
        raise RuntimeError(f"branch-point run failed:\n{proc.stderr[-3000:]}")
    return proc.stdout
