"""The ``fastoad`` command of this environment, for the FAST-UAV integration tests."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

#: The venv's ``fastoad`` (or the one on PATH), None when fast-oad-core has no command here.
FASTOAD = shutil.which("fastoad", path=str(Path(sys.executable).parent)) or shutil.which("fastoad")


def fastoad(*args, cwd, timeout=900) -> str:
    """stdout of ``fastoad ARGS`` run in ``cwd``; fails the test with its output otherwise."""
    proc = subprocess.run([FASTOAD, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"fastoad {' '.join(args)}:\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout
