"""Wording and console behaviour of the command line: broken pipes, option names, messages."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run_into_closed_pipe(*argv):
    """Run ``ftsizing ARGV`` with stdout a pipe whose reader has already gone (``| head``)."""
    read, write = os.pipe()
    os.close(read)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "ftsizing.cli", *argv],
            stdout=write,
            stderr=subprocess.PIPE,
            env=env,
            timeout=120,
            check=False,
        )
    finally:
        os.close(write)
    return proc


@pytest.mark.parametrize("argv", [["schema"], ["schema", "--markdown"]])
def test_broken_pipe_exits_quietly_with_the_sigpipe_status(argv):
    from ftsizing.cli.main import EXIT_PIPE_CLOSED

    proc = _run_into_closed_pipe(*argv)
    assert proc.stderr.decode() == ""
    assert proc.returncode == EXIT_PIPE_CLOSED == 141
