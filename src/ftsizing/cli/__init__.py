"""The ``ftsizing`` command line: one module per command."""

from ftsizing.cli.main import main

__all__ = ["main"]
