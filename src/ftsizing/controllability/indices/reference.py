"""ρ_ref, the reference authority of eq 51, computed once for every caller.

The requirement of eq 51 is ρ ≥ α ρ_ref, with ρ_ref the nominal index of a
reference set of effectors (the sizing paper's initial sizing in normal operation,
without the VTOL rotors, §VII.C) or a value the scenario gives. Each caller differs
only in its rules, which are the parameters of :func:`reference_index`: which
effectors, whether a given value stands for this index, and which values are refused.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ftsizing.controllability.indices.registry import DEFAULT_INDEX, get_index
from ftsizing.io.errors import InputError
from ftsizing.model.vehicle import Vehicle

__all__ = ["negative_reference", "reference_index"]

#: The values of ρ_ref that :func:`reference_index` refuses, by the rule's name.
REFUSE = ("none", "negative", "nonpositive")


def negative_reference(rho: float, index: str) -> str:
    """Why a negative ρ_ref is refused: the reference cannot hold its own u0."""
    return (
        f"the reference's nominal {index.upper()} is {rho:.4g} < 0: the reference vehicle cannot "
        "hold its nominal effort u0 (thrust below weight?); choose another reference or fix "
        "the model"
    )


def _selected(vehicle, effectors):
    """``vehicle`` restricted to ``effectors`` (None: all; a bool mask or names)."""
    if effectors is None:
        return vehicle
    mask = np.asarray(effectors)
    if mask.dtype == bool:
        names = [n for n, keep in zip(vehicle.names, mask) if keep]
    else:
        names = [str(n) for n in effectors]
    return vehicle.subset(names)


def reference_index(
    vehicle: Vehicle | None,
    effectors: Sequence[str] | None = None,
    index: str = DEFAULT_INDEX,
    *,
    degenerate: str = "min",
    value: float | None = None,
    value_index: str | None = None,
    refuse: str = "none",
    condition: str | None = None,
    source: str | None = None,
) -> float:
    r"""ρ_ref of eq 51: the nominal ``index`` of the reference effectors, or a given value.

    .. math::

        \rho_{ref} = \rho(u_0, \partial\Omega_{ref}),\qquad
        \Omega_{ref} = \{B_{l,R}\,\delta + B_{nl,R}\,|\delta| : \delta_{min} \le \delta \le \delta_{max}\}

    with R the reference effectors (sizing paper, eq 51 and §VII.C).

    Parameters
    ----------
    vehicle : Vehicle or None
        The reference vehicle (at the condition of interest); None when the
        scenario gives ``value`` instead.
    effectors : None, array_like of bool (m,) or sequence of str
        The reference effectors of ``vehicle`` (None: all of them).
    index : str
        A registered index name (:data:`~ftsizing.controllability.indices.INDICES`).
    degenerate : {'min', 'skip'}
        Degenerate subsets of a facet index (:func:`ftsizing.xacai`).
    value : float, optional
        A given ρ_ref: returned as is (whatever ``vehicle`` is) when ``value_index``
        allows it.
    value_index : str, optional
        The index a given ``value`` is of: asking for another index with a value
        raises InputError (no vehicle to compute it on). None: a value stands for
        any index.
    refuse : {'none', 'negative', 'nonpositive'}
        Computed values refused with InputError: none, ρ < 0 (the reference cannot
        hold its own u0), or ρ ≤ 0 (also no margin to scale by α).
    condition : str, optional
        The flight condition's name, for the error message (the condition rule
        refuses ρ ≤ 0: a fixed-wing reference in hover).
    source : str, optional
        The scenario file, for errors (field ``reference``).

    Returns
    -------
    float

    Raises
    ------
    InputError
        An unknown index, neither vehicle nor value, a value for another index, or
        a refused value.

    References
    ----------
    Pollet et al. 2023, the sizing paper, eq 51 (rho(u_0, dOmega), the nominal index that alpha scales)
    and Table 5 (rho_ref = 1.765 without the VTOL rotors).

    Examples
    --------
    >>> import ftsizing as fts
    >>> veh = fts.load_vehicle("hybrid_fw_vtol")
    >>> ref = veh.without(["tau1", "tau2", "tau3", "tau4"])
    >>> round(fts.reference_index(ref, None, "xacai"), 3)
    1.765
    """
    rec = get_index(index, source=source)
    if refuse not in REFUSE:
        raise InputError(f"expected one of {', '.join(REFUSE)}, got {refuse!r}", field="refuse")
    if getattr(rec, "reference", None) is not None:  # a set index: the set states the requirement
        return float(rec.reference)
    if value is not None:
        if value_index is not None and rec.name != value_index:
            raise InputError(
                f"the {rec.name.upper()} comparison needs reference.vehicle, not a value",
                source=source,
                field="reference",
            )
        return float(value)
    if vehicle is None:
        raise InputError("a reference needs a vehicle or a value", source=source, field="reference")
    v = _selected(vehicle, effectors)
    rho = rec.value(v.Bl, v.Bnl, v.lower, v.upper, v.u0, degenerate=degenerate)
    _check_refused(rho, rec.name, v, refuse, condition, source)
    return rho


def _check_refused(rho, name, vehicle, refuse, condition, source) -> None:
    """InputError for a ρ_ref the rule ``refuse`` does not accept (:func:`reference_index`)."""
    bad = (refuse == "negative" and rho < 0) or (refuse == "nonpositive" and not rho > 0)
    if not bad:
        return
    if condition is not None:
        reason = (
            f"the reference {vehicle.name} ({', '.join(vehicle.names)}) has no authority at "
            f"condition {condition} ({name} = {rho:.4g}): give a reference that "
            "can fly there (e.g. without exclude:) or a reference value"
        )
    elif rho < 0:
        reason = negative_reference(rho, name)
    else:
        reason = (
            f"the reference's nominal {name.upper()} is 0: no margin to scale by "
            "alpha; choose another reference"
        )
    raise InputError(reason, source=source, field="reference")
