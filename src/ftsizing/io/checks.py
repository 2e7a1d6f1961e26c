"""Checks of values handed to public functions: one InputError naming the field.

Files are validated by their pydantic schemas (:mod:`ftsizing.io.resources`);
these helpers do the same for arrays, numbers and vehicles passed in Python.
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.errors import InputError

__all__ = ["as_float", "as_matrix", "as_vector"]


def as_matrix(B, name: str, *, finite: bool = True) -> np.ndarray:
    """A finite (unless ``finite=False``) 2-D float array, else InputError on ``name``."""
    try:
        B = np.asarray(B, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"expected a numeric matrix, got {type(B).__name__}", field=name) from None
    if B.ndim != 2:
        raise InputError(f"expected a 2-D matrix (n_axes, m), got shape {B.shape}", field=name)
    if finite and not np.isfinite(B).all():
        raise InputError("contains NaN or inf", field=name)
    return B


def as_vector(v, size: int, name: str, *, finite: bool = True) -> np.ndarray:
    """A finite (unless ``finite=False``) float vector of length ``size`` (a scalar is
    broadcast), else InputError."""
    try:
        v = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"expected {size} numbers", field=name) from None
    if v.ndim == 0:
        v = np.full(size, float(v))
    if v.shape != (size,):
        raise InputError(f"expected shape ({size},), got {v.shape}", field=name)
    if finite and not np.isfinite(v).all():
        raise InputError("contains NaN or inf", field=name)
    return v


def as_float(value, name: str, *, low: float = -np.inf, strict: bool = False) -> float:
    """A finite number ≥ ``low`` (> with ``strict``), else InputError on ``name``."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"expected a number, got {value!r}", field=name) from None
    if not np.isfinite(x) or x < low or (strict and x <= low):
        bound = "" if low == -np.inf else f" {'>' if strict else '>='} {low:g}"
        raise InputError(f"expected a finite number{bound}, got {value!r}", field=name)
    return x
