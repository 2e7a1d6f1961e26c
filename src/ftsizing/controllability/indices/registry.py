"""The registry of authority indices: one record per index, looked up by name.

Every part of ftsizing that takes an index by name (a scenario's
``requirement.index`` and ``sizing.index``, ``assess(index=...)``,
``size_case(index=...)``, the MDAO boxes, the FAST-UAV plug-in, the CLI's
``--index``) reads it from :data:`INDICES`, and asks the record what it needs:
its value, its maximum over the sizing factors, its gradient, its certified
bounds, and the flags that say how verdicts and sizing treat it. No caller
compares index names.

Adding an index is one module (its functions and one :class:`IndexDefinition`)
and one line here (or :func:`register_index` from outside the package).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ftsizing.io.errors import InputError

__all__ = [
    "DEFAULT_INDEX",
    "INDICES",
    "IndexDefinition",
    "IndexMaximum",
    "get_index",
    "index_names",
    "register_index",
]

#: The sizing paper's index (XACAI, eq 43), the default of every ``index`` option.
DEFAULT_INDEX = "xacai"

#: Effort units of every ball index: the authority axes' own (N on forces, N·m on moments).
EFFORT_UNITS = "N on force axes, N·m on moment axes"


@dataclass(frozen=True)
class IndexMaximum:
    """The largest value of an index over 1 ≤ K ≤ K_cap (an :attr:`IndexDefinition.maximum`).

    Attributes
    ----------
    value : float
        The maximum (NaN or ±inf when the solver that finds it failed: see ``status``).
    K : ndarray (m,)
        A maximiser.
    status : str
        ``'optimal'``, ``'rank deficient'`` or the solver's failure.
    certified : float
        The value a verdict compares with a requirement: ``value`` itself, or its
        certified lower bound for an index whose value is only bracketed.
    """

    value: float
    K: np.ndarray
    status: str
    certified: float


@dataclass(frozen=True)
class IndexDefinition:
    """One authority index: what it is and how every caller evaluates it.

    The model functions take the effort model of eq 33 on the authority axes,
    ``(Bl, Bnl, lower, upper, u0)`` with ``Bl`` and ``Bnl`` of shape (n, m).

    Attributes
    ----------
    name : str
        The name scenarios, options and results use.
    label : str
        How messages print it (``'XACAI'``, ``'exact index'``).
    short_label : str or None
        Its header in comparison tables (None: ``label``).
    description : str
        One line: the index and its source.
    evaluate : callable
        ``evaluate(Bl, Bnl, lower, upper, u0, *, degenerate) -> result``, a result
        with a ``value`` attribute (the index, a float); an index with ``bounds``
        also takes ``rtol`` (the bracket's relative width, 0: to rounding) and
        its result has ``lower_bound`` and ``upper_bound``.
    maximum : callable or None
        ``maximum(Bl, Bnl, lower, upper, u0, *, k_cap, frozen, degenerate) -> IndexMaximum``:
        the largest index over 1 ≤ K ≤ k_cap with the ``frozen`` columns at K = 1.
        A verdict (:func:`ftsizing.assess`) needs one; None: the index has none.
    gradient : callable or None
        ``gradient(Bl, Bnl, lower, upper, u0) -> ExactIndexGradient``: the value and
        its derivatives on the five arrays (NaN entries where it is not
        differentiable; the callers lifting it to a full model take them as 0).
        None: no gradient (analytic partials refuse the index).
    bounds : callable or None
        ``bounds(Bl, Bnl, lower, upper, u0) -> (lower, upper)``: a certified bracket
        of the value, or None when the value is exact to rounding.
    units : str
        Units of the value.
    continuous : bool
        Whether the index is continuous in the model (an optimiser's constraint
        needs it; XACAI jumps where columns become parallel).
    drops_even_terms : bool
        Whether the index neglects the even (drag) terms, and so sizing on it drops
        them from the trim and from the locked surfaces' effort too (the sizing
        paper's Fig. 5 "exclusion of control-surface drag").
    verifies_lower_bound : bool
        Whether verdicts and the sizing's verification compare the certified lower
        bound of ``bounds`` (not the value) with the requirement.
    result_field : str or None
        The name of the index's own fields in results (``xacai``: ``xacai`` and
        ``max_xacai``); None: results carry it in the generic ``index_value`` and
        ``max_index``.
    maximum_at : str
        Where the maximum over K lies, for table headers (``K<=cap``; ``K=cap``
        when it is always at the caps).
    sizing_models : callable or None
        How eq 51's requirement becomes linear rows in K. None: the facet rows of
        the sized model itself (eq 43's distances d_k(K); for an index that is the
        XACAI of that model, even terms dropped or not). Else
        ``sizing_models(Bl, Bnl, lower, upper)`` -> iterable of
        ``(pattern, B, lower, upper)``: linear zonotope models whose columns scale
        with K like the sized model's; the requirement is met when the ball lies in
        one of them (eq 52 is solved per model and the best kept: a disjunctive
        inner approximation when there are several, :func:`ftsizing.size_case`).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 43 (XACAI) and eq 23 (the index as a distance); Du et al.
    2015, eq 23-31 (ACAI).

    Examples
    --------
    >>> import ftsizing as fts
    >>> record = fts.INDICES["xacai"]
    >>> isinstance(record, fts.IndexDefinition), record.label, record.maximum is not None
    (True, 'XACAI', True)
    """

    name: str
    label: str
    description: str
    evaluate: Callable
    short_label: str | None = None
    maximum: Callable | None = None
    gradient: Callable | None = None
    bounds: Callable | None = None
    units: str = EFFORT_UNITS
    continuous: bool = False
    drops_even_terms: bool = False
    verifies_lower_bound: bool = False
    result_field: str | None = None
    maximum_at: str = "K<=cap"
    sizing_models: Callable | None = None

    @property
    def header(self) -> str:
        """The index's header in comparison tables (``short_label``, else ``label``)."""
        return self.short_label or self.label

    def value(
        self,
        Bl: ArrayLike,
        Bnl: ArrayLike,
        lower: ArrayLike,
        upper: ArrayLike,
        u0: ArrayLike,
        *,
        degenerate: str = "min",
        rtol: float | None = None,
    ) -> float:
        """The index of the model (``evaluate(...).value``).

        Parameters
        ----------
        Bl, Bnl : array_like, shape (n, m)
            Linear and even-term parts of eq 33's efforts.
        lower, upper : array_like, shape (m,)
            Input limits, SI.
        u0 : array_like, shape (n,)
            The trim effort the index is measured around.
        degenerate : {'min', 'skip'}
            Treatment of rank-deficient (n-1)-subsets (kept, with their exact minimum, by default).
        rtol : float, optional
            Relative accuracy for an index with certified bounds (None: its default; 0: to
            rounding); the others are exact to rounding and ignore it.

        Returns
        -------
        float
            The index value.
        """
        options = {} if rtol is None or self.bounds is None else {"rtol": rtol}
        return float(self.evaluate(Bl, Bnl, lower, upper, u0, degenerate=degenerate, **options).value)

    def certified(self, result: Any) -> float:
        """The value of an ``evaluate`` result a requirement is compared with.

        Parameters
        ----------
        result : object
            What :attr:`evaluate` returned (with ``value``, and ``lower_bound`` for an
            index with certified bounds).

        Returns
        -------
        float
            Its certified lower bound when :attr:`verifies_lower_bound`, else its value.
        """
        return float(result.lower_bound if self.verifies_lower_bound else result.value)

    def has(self, capability: str) -> bool:
        """Whether the record offers a capability.

        Parameters
        ----------
        capability : {'maximum', 'gradient', 'bounds'}
            The field to look at.

        Returns
        -------
        bool
            True when that field is set.
        """
        return getattr(self, capability) is not None


#: The registered indices by name, in the order listed to users.
INDICES: dict[str, IndexDefinition] = {}


def register_index(record: IndexDefinition, *, replace: bool = False) -> IndexDefinition:
    """Add ``record`` to :data:`INDICES` under its name; returns it.

    Parameters
    ----------
    record : IndexDefinition
        The index (its module's record).
    replace : bool
        Whether a record already registered under the name may be replaced.

    Returns
    -------
    IndexDefinition
        ``record``.

    Raises
    ------
    InputError
        ``record`` is not an :class:`IndexDefinition`, or its name is taken and
        ``replace`` is false.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 51 (the requirement any registered index is held to).

    Examples
    --------
    >>> import numpy as np
    >>> import ftsizing as fts
    >>> def evaluate(Bl, Bnl, lower, upper, u0, *, degenerate="min"):
    ...     return fts.acai(np.add(Bl, Bnl), lower, upper, u0, degenerate=degenerate)
    >>> record = fts.IndexDefinition(
    ...     name="linearised_acai", label="ACAI of Bl + Bnl", description="example", evaluate=evaluate
    ... )
    >>> fts.register_index(record).name in fts.INDICES
    True
    >>> del fts.INDICES["linearised_acai"]
    """
    if not isinstance(record, IndexDefinition):
        raise InputError(f"expected an IndexDefinition, got {type(record).__name__}", field="index")
    if record.name in INDICES and not replace:
        raise InputError(f"an index named {record.name!r} is already registered", field="index")
    INDICES[record.name] = record
    return record


def index_names(*capabilities: str) -> list[str]:
    """Names of the registered indices that offer every one of ``capabilities``.

    Parameters
    ----------
    *capabilities : str
        ``'maximum'``, ``'gradient'``, ``'bounds'``.

    Returns
    -------
    list of str
        In registration order.
    """
    return [name for name, rec in INDICES.items() if all(rec.has(c) for c in capabilities)]


def get_index(
    name: str | IndexDefinition,
    *,
    needs: Iterable[str] = (),
    field: str = "index",
    source: str | None = None,
    purpose: str | None = None,
) -> IndexDefinition:
    """The registered index called ``name``.

    Parameters
    ----------
    name : str or IndexDefinition
        A registered name (a record is returned as is, after the ``needs`` check).
    needs : iterable of str
        Capabilities the caller uses (``'maximum'``, ``'gradient'``, ``'bounds'``).
    field, source : str, optional
        Where the name came from, for the error (a scenario's file and field).
    purpose : str, optional
        What the caller does with it, for the error (``'a verdict'``).

    Returns
    -------
    IndexDefinition
        The record.

    Raises
    ------
    InputError
        Unknown name (the message lists the known ones), or a record without a
        needed capability (the message lists the indices that have it).

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 43 (``xacai``); Du et al. 2015, eq 23-31 (``acai``); eq 33
    (``exact``).

    Examples
    --------
    >>> import ftsizing as fts
    >>> fts.get_index("xacai").label, sorted(fts.INDICES)
    ('XACAI', ['acai', 'exact', 'required_set', 'xacai'])
    """
    needs = tuple(needs)
    rec = name if isinstance(name, IndexDefinition) else INDICES.get(name) if isinstance(name, str) else None
    if rec is None:
        raise InputError(f"unknown index {name!r}; known: {', '.join(INDICES)}", source=source, field=field)
    missing = [c for c in needs if not rec.has(c)]
    if missing:
        usable = index_names(*needs)
        raise InputError(
            f"index {rec.name!r} has no {' or '.join(missing)}"
            + (f", which {purpose} needs" if purpose else "")
            + f"; use one of {', '.join(usable)}",
            source=source,
            field=field,
        )
    return rec
