"""Options that several commands share, named alike in every command.

``--quiet`` (no progress bar) is the one name of that option; an older name a command
had is kept as a hidden alias (:func:`add_alias`) that still works and says, in one
warning line, which name to use instead.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["QUIET_HELP", "add_alias", "add_quiet_argument"]

#: The help of ``--quiet``, the same in every command that shows progress.
QUIET_HELP = "no progress bar (none either when stderr is not a terminal)"


class _Alias(argparse.Action):
    """An old option name: stores as the new one does and prints one warning line."""

    def __init__(self, option_strings, dest, *, new: str, store_true: bool = False, **kwargs):
        self.new = new
        self.store_true = store_true
        super().__init__(option_strings, dest, nargs=0 if store_true else None, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        print(
            f"ftsizing: warning: {option_string} is an old name of {self.new}; use {self.new}",
            file=sys.stderr,
        )
        setattr(namespace, self.dest, True if self.store_true else values)


def add_alias(parser, old: str, new: str, *, dest: str, store_true: bool = False) -> None:
    """Accept ``old`` as a hidden, deprecated spelling of the option ``new`` (same ``dest``)."""
    parser.add_argument(old, dest=dest, action=_Alias, new=new, store_true=store_true, help=argparse.SUPPRESS)


def add_quiet_argument(parser, *, old: tuple[str, ...] = ()) -> None:
    """``--quiet``: no progress bar; ``old`` names the command had are kept as hidden aliases."""
    parser.add_argument("--quiet", action="store_true", help=QUIET_HELP)
    for name in old:
        add_alias(parser, name, "--quiet", dest="quiet", store_true=True)
