"""Errors that ftsizing reports to its users.

Every problem with what a user wrote (a model or scenario file, a failure string,
a matrix handed to a public function) is raised as :class:`InputError`, whose
message names the file, the field and what was expected. The command-line tool
prints that one line and exits with status 2.
"""

from __future__ import annotations

__all__ = ["InfeasibleError", "InputError"]


class InputError(ValueError):
    """Bad user input: a malformed file, an unknown name, a wrong shape, NaN.

    Parameters
    ----------
    message : str
        What was expected and what was found.
    source : str, optional
        The file (or other origin) the input came from.
    field : str, optional
        The field inside that source, e.g. ``effectors[2].limits_deg``.

    References
    ----------
    Pollet et al. 2023, the sizing paper and Asper & Woolsey 2025, the allocation paper define the
    inputs (units and sign conventions: the File formats page).

    Examples
    --------
    >>> import ftsizing as fts
    >>> try:
    ...     fts.load_vehicle("no_such_model")
    ... except fts.InputError as error:
    ...     print(str(error).split(";")[0])
    no_such_model: unknown model 'no_such_model'
    """

    def __init__(self, message: str, *, source: str | None = None, field: str | None = None):
        self.source = None if source is None else _one_line(str(source))
        self.field = None if field is None else _one_line(field)
        self.reason = _one_line(message)
        super().__init__(self._compose())

    def _compose(self) -> str:
        where = ": ".join(part for part in (self.source, self.field) if part)
        return f"{where}: {self.reason}" if where else self.reason

    def located(self, source: str | None = None, prefix: str | None = None) -> InputError:
        """Return a copy placed in ``source`` and under the field ``prefix``.

        Parameters
        ----------
        source : str, optional
            The file the error is in (default: this error's).
        prefix : str, optional
            A field path put before this error's field (``"vehicles[0]"`` + ``"limits"``).

        Returns
        -------
        InputError
        """
        field = ".".join(p for p in (prefix, self.field) if p) or None
        return InputError(self.reason, source=source or self.source, field=field)


def _one_line(text: str) -> str:
    """``text`` with line breaks and other unprintable characters escaped (``\\n``, ``\\u2028``).

    A message is one line on the console; a field named after a key of the user's file
    may hold any character.
    """
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


class InfeasibleError(RuntimeError):
    """A well-formed request that has no solution (e.g. no sizing within the caps).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 50-52 (a requirement no K within the caps meets).

    Examples
    --------
    >>> import ftsizing as fts
    >>> issubclass(fts.InfeasibleError, Exception)
    True
    """
