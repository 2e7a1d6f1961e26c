"""Authority indices: one module per index and a registry by name.

Every index is one :class:`~ftsizing.controllability.indices.registry.IndexDefinition`
(value, maximum over 1 ≤ K ≤ K_cap, gradient, certified bounds, units,
continuity, and the flags verdicts and sizing read), registered in :data:`INDICES`:

====== ====================================================== ======= ========= ==========
name   index                                                  maximum gradient  continuous
====== ====================================================== ======= ========= ==========
xacai  extended ACAI, drag as even terms (sizing paper eq 43) LP      analytic  no
acai   Du's ACAI of the linear part, drag neglected           –       –         no
exact  largest ball in eq 33's nonlinear attainable set       K = cap analytic  yes
====== ====================================================== ======= ========= ==========

and ``required_set``, λ: the largest scale with u0 + λR in eq 33's nonlinear set, R a
required set in physical units (maximum at K = cap, analytic gradient, continuous).

Adding an index: write one module beside these (its functions and one record),
and add one line to the registration below, or call :func:`register_index` with
the record from anywhere (the tests register a toy index that way). ρ_ref of
every caller is :func:`reference_index`.
"""

from __future__ import annotations

from ftsizing.controllability.indices.acai import ACAI
from ftsizing.controllability.indices.exact import EXACT
from ftsizing.controllability.indices.reference import negative_reference, reference_index
from ftsizing.controllability.indices.registry import (
    DEFAULT_INDEX,
    INDICES,
    IndexDefinition,
    IndexMaximum,
    get_index,
    index_names,
    register_index,
)
from ftsizing.controllability.indices.required_set import REQUIRED_SET, requiring, study_required_set
from ftsizing.controllability.indices.xacai import XACAI

__all__ = [
    "DEFAULT_INDEX",
    "INDICES",
    "IndexDefinition",
    "IndexMaximum",
    "get_index",
    "index_names",
    "negative_reference",
    "reference_index",
    "register_index",
    "requiring",
    "study_required_set",
]

for _record in (XACAI, ACAI, EXACT, REQUIRED_SET):
    register_index(_record)
