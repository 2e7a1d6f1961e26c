"""ACAI, the available control authority index of Du et al. (2015), eq 23-31.

The index is :func:`ftsizing.controllability.authority.acai` of the linear part
``Bl`` alone: the even (drag) terms are neglected, which is the sizing paper's
Fig. 5 "exclusion of control-surface drag". Sizing on it
(:func:`ftsizing.size_case` with ``index='acai'``) drops the even terms from the
trim and from the locked surfaces' effort too (``drops_even_terms``); the
reported XACAI is then that of the true model. It offers no maximum over K, so no
verdict is taken on it.
"""

from __future__ import annotations

from ftsizing.controllability.authority import acai
from ftsizing.controllability.indices.registry import IndexDefinition

__all__ = ["ACAI", "acai_of_model"]


def acai_of_model(Bl, Bnl, lower, upper, u0, *, degenerate="min"):
    """Du's ACAI of ``Bl`` (``Bnl`` ignored: drag neglected), eq 23-31.

    Returns
    -------
    AuthorityIndex
    """
    return acai(Bl, lower, upper, u0, degenerate=degenerate)


ACAI = IndexDefinition(
    name="acai",
    label="ACAI",
    description="available control authority index of the linear part, drag neglected (Du et al. 2015)",
    evaluate=acai_of_model,
    continuous=False,
    drops_even_terms=True,
)
