"""A scenario's index names, checked against the registry when the scenario is loaded.

The scenario schema (:mod:`ftsizing.model`) sits below the indices and cannot
know them: its index fields are plain strings. :func:`load_scenario` — the one
``ftsizing.load_scenario`` is — loads the file with the model layer's loader and
checks every name against :data:`~ftsizing.controllability.indices.INDICES` and
against what the section does with it, with errors that name the file and the
field. The callers that take a study (:func:`ftsizing.assess` and
:func:`ftsizing.run_assessment`, :func:`ftsizing.size`, the MDAO set-up) check
again where they read the name, so a study loaded by the model layer's own
loader is never run on an unknown index either.
"""

from __future__ import annotations

from pathlib import Path

from ftsizing.controllability.indices.registry import get_index
from ftsizing.model.scenario import Scenario
from ftsizing.model.scenario import load_scenario as load_unchecked

__all__ = ["check_scenario_indices", "load_scenario"]

#: What each use of an index needs of its record.
VERDICT = ("maximum",)
MDAO = ("maximum", "gradient")


def check_scenario_indices(study: Scenario) -> Scenario:
    """Check every index a scenario names; returns ``study``.

    * ``requirement.index``: a verdict's, so an index with a maximum over K (and a
      gradient when an ``mdao:`` section without ``sizing:`` loops on it);
    * ``sizing.index``, ``sizing.compare``: registered (the MDAO loop, when the
      scenario has ``mdao:``, also needs the maximum and a gradient);
    * ``audit.indices``: verdicts' indices.

    Raises
    ------
    InputError
        Naming the file and the field, and the indices that would do.
    """
    src = study.source
    sizing = study.sizing
    loop = study.mdao is not None and sizing is None  # the loop then sizes on requirement.index
    needs, purpose = (MDAO, "the MDAO loop") if loop else (VERDICT, "a verdict")
    get_index(study.index, needs=needs, purpose=purpose, source=src, field="requirement.index")
    if sizing is not None:
        needs = MDAO if study.mdao is not None else ()
        get_index(sizing.index, needs=needs, purpose="the MDAO loop", source=src, field="sizing.index")
        for i, name in enumerate(sizing.compare):
            get_index(name, source=src, field=f"sizing.compare[{i}]")
    audit = study.audit
    if audit is not None:
        for i, name in enumerate(audit.indices):
            get_index(name, needs=VERDICT, purpose="a verdict", source=src, field=f"audit.indices[{i}]")
    return study


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Load and validate a scenario, its index names checked against the registry.

    Parameters
    ----------
    name_or_path : str or path-like
        A bundled scenario's name or a YAML file (:func:`ftsizing.model.scenario.load_scenario`).

    Returns
    -------
    Scenario
        The scenario, every index name it holds registered (:func:`check_scenario_indices`).

    Raises
    ------
    InputError
        A malformed file, or an index name that is not registered (file and field named).

    References
    ----------
    Pollet et al. 2023, the sizing paper, the studies of Tables 3-5 and the case study (``paper_*``
    scenarios); Asper & Woolsey 2025, the allocation paper, its envelope study (``paper_lpc_envelope``).

    Examples
    --------
    >>> import ftsizing as fts
    >>> scenario = fts.load_scenario("paper_lock_in_place")
    >>> scenario.name, scenario.k_cap, scenario.alpha_min
    ('paper_lock_in_place', 3.0, 0.25)
    """
    return check_scenario_indices(load_unchecked(name_or_path))
