"""OpenMDAO's reports (N2, summary, inputs, ...): off unless a run asks for them.

OpenMDAO loads every ``openmdao_report`` entry point when a process makes its first
``om.Problem``, even one made with ``reports=False``. One of them, the optimizer
report, imports ``matplotlib.pyplot``: about half a second of every run that writes
no report at all (measured in docs/performance.md, "The fixed cost of a run").

:func:`new_problem` makes the drivers' ``om.Problem``. Without reports (the default)
the plug-ins are not loaded for it: they are marked as loaded while the ``Problem``
is made, and the mark is put back as it was, so that any later ``Problem`` of the
process (FAST-OAD's, a user's) loads them as usual. With reports (``ftsizing doe
--reports``) OpenMDAO loads them and writes its default reports, or the ones
``OPENMDAO_REPORTS`` names. Which reports a run writes changes no number it computes.

The plug-ins' "loaded" mark is a module global of ``openmdao.utils.reports_system``
(``_plugins_loaded``, read by ``Problem.__init__``): OpenMDAO has no public switch
for it. Where a later OpenMDAO moves it, the plug-ins are loaded as OpenMDAO does,
and the reports stay off all the same.
"""

from __future__ import annotations

import contextlib

__all__ = ["new_problem", "report_plugins_loaded"]

#: The module global of ``openmdao.utils.reports_system`` that says the plug-ins are loaded.
MARK = "_plugins_loaded"


def _reports_system():
    from openmdao.utils import reports_system

    return reports_system


def report_plugins_loaded() -> bool:
    """Whether OpenMDAO counts its report plug-ins as loaded in this process."""
    return bool(getattr(_reports_system(), MARK, False))


@contextlib.contextmanager
def _plugins_not_loaded():
    """While inside, a new ``om.Problem`` loads no report plug-in; then the mark is as before."""
    system = _reports_system()
    if not hasattr(system, MARK):
        yield
        return
    before = getattr(system, MARK)
    setattr(system, MARK, True)
    try:
        yield
    finally:
        setattr(system, MARK, before)


def new_problem(*, reports: bool = False, **kwargs):
    """``om.Problem(reports=reports, **kwargs)``, without OpenMDAO's report plug-ins unless ``reports``.

    Parameters
    ----------
    reports : bool
        Write OpenMDAO's reports, into ``<problem name>_out/reports`` under
        ``OPENMDAO_WORKDIR`` (else the current directory).
    **kwargs
        Passed to ``om.Problem`` (``comm``, ``name``, ...).

    Returns
    -------
    openmdao.api.Problem
    """
    from ftsizing.mdao import openmdao_core as om

    if reports:
        return om.Problem(reports=True, **kwargs)
    with _plugins_not_loaded():
        return om.Problem(reports=False, **kwargs)
