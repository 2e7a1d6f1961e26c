"""Control allocators: one module each, one signature, a registry by name.

Every allocator module offers

``allocate(B, lower, upper, v, **options) -> AllocationResult``
    one command ``v`` (n,) to input increments ``u`` (m,) within
    ``lower ≤ u ≤ upper`` (increments about trim);
``allocate_many(B, lower, upper, V, **options) -> AllocationBatch``
    the rows of ``V`` (N, n), vectorised or with a solver model reused.

Results carry ``u``, ``status`` and ``success`` judged by one rule for all
(:mod:`ftsizing.allocation._common`): success means within the limits and the
command reproduced; anything else is a status, never a silent answer. Linear
allocators (``u = P v``) also give ``matrix(B, lower, upper) -> P``.

========================== ===================================== =========
name                       formulation                           problem
========================== ===================================== =========
pseudoinverse              u = B⁺ v                              LS
weighted_pseudoinverse     min ||W u|| s.t. B u = v              LS
redistributed_pseudoinverse cascaded generalised inverse         LS
sign_preserving            sign-constrained QP (Simmons-Hodel)   QP
direct_allocation          max a: B u = a v (Durham; geometric)  LP
mixed_l1                   min ||Bu - v||₁ + ε||u||₁ (Bodson)    LP
wls_active_set             WLS by active set (Härkegård)         QP
========================== ===================================== =========
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from types import ModuleType

from ftsizing.allocation import (
    direct_allocation,
    mixed_l1,
    pseudoinverse,
    redistributed_pseudoinverse,
    sign_preserving,
    weighted_pseudoinverse,
    wls_active_set,
)
from ftsizing.allocation._common import AllocationBatch, AllocationResult
from ftsizing.io.errors import InputError

__all__ = [
    "ALLOCATORS",
    "AllocationBatch",
    "AllocationResult",
    "Allocator",
    "available_allocators",
    "get_allocator",
]


@dataclass(frozen=True)
class Allocator:
    """A registered allocator: its name, label, module and whether it is linear."""

    name: str
    label: str
    problem: str
    module: ModuleType

    @property
    def linear(self) -> bool:
        """``u = P v`` for a matrix P that depends only on B and the limits."""
        return bool(getattr(self.module, "LINEAR", False))

    @property
    def options(self) -> tuple[str, ...]:
        """Names of the keyword options the allocator takes."""
        params = inspect.signature(self.module.allocate_many).parameters.values()
        return tuple(p.name for p in params if p.kind is inspect.Parameter.KEYWORD_ONLY)

    def check_options(self, options: dict, field: str = "options") -> None:
        """Unknown option names raise InputError listing the ones the allocator takes."""
        unknown = sorted(set(options) - set(self.options))
        if unknown:
            raise InputError(
                f"{self.name} has no option {', '.join(map(repr, unknown))}; "
                f"it takes {', '.join(self.options)}",
                field=field,
            )

    def allocate(self, B, lower, upper, v, **options) -> AllocationResult:
        self.check_options(options)
        return self.module.allocate(B, lower, upper, v, **options)

    def allocate_many(self, B, lower, upper, V, **options) -> AllocationBatch:
        self.check_options(options)
        return self.module.allocate_many(B, lower, upper, V, **options)

    def matrix(self, B, lower, upper, **options):
        """The allocator matrix P (linear allocators only)."""
        if not self.linear:
            raise InputError(f"{self.name} is not a linear allocator", field="allocator")
        self.check_options(options)
        unused = ("clip", "u_pref", "rtol_u", "rtol_v")
        options = {k: v for k, v in options.items() if k not in unused}
        return self.module.matrix(B, lower, upper, **options)


ALLOCATORS: dict[str, Allocator] = {
    a.name: a
    for a in (
        Allocator("pseudoinverse", "Pseudoinverse", "LS", pseudoinverse),
        Allocator("weighted_pseudoinverse", "Weighted pseudoinverse", "LS", weighted_pseudoinverse),
        Allocator(
            "redistributed_pseudoinverse", "Redistributed pseudoinverse", "LS", redistributed_pseudoinverse
        ),
        Allocator("sign_preserving", "Sign-preserving", "QP", sign_preserving),
        Allocator("direct_allocation", "Direct allocation", "LP", direct_allocation),
        Allocator("mixed_l1", "Mixed L1", "LP", mixed_l1),
        Allocator("wls_active_set", "WLS active set", "QP", wls_active_set),
    )
}


def available_allocators() -> list[str]:
    """Names of the registered allocators, in the allocation paper's order (then WLS)."""
    return list(ALLOCATORS)


def get_allocator(name: str | Allocator) -> Allocator:
    """The registered allocator called ``name``; unknown names raise InputError."""
    if isinstance(name, Allocator):
        return name
    try:
        return ALLOCATORS[name]
    except (KeyError, TypeError):
        raise InputError(
            f"unknown allocator {name!r}; available: {', '.join(ALLOCATORS)}", field="allocator"
        ) from None
