"""The ``fastoad`` command of this environment and an XML round trip, for the FAST-UAV tests."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

#: The venv's ``fastoad`` (or the one on PATH), None when fast-oad-core has no command here.
FASTOAD = shutil.which("fastoad", path=str(Path(sys.executable).parent)) or shutil.which("fastoad")


def fastoad(*args, cwd, timeout=900) -> str:
    """stdout of ``fastoad ARGS`` run in ``cwd``; fails the test with its output otherwise."""
    proc = subprocess.run([FASTOAD, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"fastoad {' '.join(args)}:\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout


def check_xml_round_trip(out, path, prefix: str) -> list[str]:
    """Write ``out`` (FAST-OAD variables) to ``path`` and read it back: every ``prefix`` variable
    finite, equal to rel 1e-15, with its units and a description. Returns their names."""
    from fastoad.io import VariableIO

    VariableIO(str(path)).write(out)
    back = VariableIO(str(path)).read()
    names = [n for n in out.names() if n.startswith(prefix)]
    for name in names:
        value = np.asarray(back[name].value, dtype=float)
        assert np.isfinite(value).all(), name
        np.testing.assert_allclose(value, np.asarray(out[name].value, dtype=float), rtol=1e-15, err_msg=name)
        assert back[name].units == out[name].units and back[name].description, name
    return names
