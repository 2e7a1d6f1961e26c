"""Control and stability derivatives by the vortex-lattice method (AVL, through OptVL).

OptVL (the ``[vlm]`` extra, GPL, imported only when used) runs AVL (Drela and
Youngren, *AVL 3.36 User Primer*, 2017) on the geometry of
:mod:`ftsizing.model.aero.avl`, trimmed in lift at the flight condition
(α such that C_L = m g / (q S_ref), β = 0, no rotation).

Axes. ftsizing's body axes are those of level flight with the velocity along x
(w₀ = 0): AVL's *stability* axes (x forward along the projection of the velocity,
y right, z down). Derivatives are read there and mapped, per radian of deflection
(AVL gives them per degree):

.. math:: (X, Y, Z) = q S\\,(-C_D, C_Y, -C_L), \\qquad
          (L, M, N) = q S\\,(b\\,C_l', c\\,C_m, b\\,C_n')

with C_l', C_n' AVL's stability-axis roll and yaw moments about the reference
point (the CG). At α = 0 these are AVL's body axes (C_X = −C_D, C_Z = −C_L).

Drag. AVL's C_D is induced drag only. Its derivative in δ is linear (odd) and
stays on the linear axes it belongs to; the profile drag of a deflected surface,
even in δ (eq 33 of the sizing paper), is Raymer's, as in the textbook source
(:mod:`ftsizing.model.estimation`).

A solution is cached by the geometry file's text and the trimmed C_L: an
unchanged geometry at an unchanged condition is not solved again.
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.model.aero.avl import avl_geometry_text
from ftsizing.model.aero.geometry import AeroGeometry

__all__ = [
    "AVL_KEYS",
    "COEFFICIENTS",
    "INSTALL_HINT",
    "VlmSolution",
    "cache_info",
    "clear_cache",
    "require_optvl",
    "solve",
    "solve_avl_file",
    "trimmed_solver",
]

#: Coefficient rows of :attr:`VlmSolution.controls`, in this order.
COEFFICIENTS = ("CD", "CY", "CL", "Cl", "Cm", "Cn")
#: How to install the extra (the message of a missing OptVL).
INSTALL_HINT = "pip install 'ftsizing[vlm]'"
#: AVL's key of each coefficient: stability axes for C_D, C_L, C_l', C_n'.
AVL_KEYS = {"CD": "CD", "CY": "CY", "CL": "CL", "Cl": "Cl'", "Cm": "Cm", "Cn": "Cn'"}
#: AVL's name of each rate (non-dimensional p b/2V, q c/2V, r b/2V, stability axes).
_STATES = {"alpha": "alpha", "beta": "beta", "p": "p'", "q": "q'", "r": "r'"}
_CACHE_SIZE = 64
_cache: OrderedDict = OrderedDict()
_stats = {"hits": 0, "misses": 0}


@dataclass(frozen=True)
class VlmSolution:
    """AVL's derivatives at one condition, non-dimensional, per radian.

    Attributes
    ----------
    effectors : tuple of str
        The control names, in AVL's order.
    controls : ndarray, shape (6, m)
        d(C_D, C_Y, C_L, C_l', C_m, C_n')/dδ per rad, one column per effector.
    stability : dict
        ``{state: (6,) array}`` for states ``alpha``, ``beta`` (per rad) and ``p``,
        ``q``, ``r`` (per unit of p b/2V, q c/2V, r b/2V), rows as ``controls``.
    alpha_deg : float
        The trimmed angle of attack.
    cl : float
        The trimmed lift coefficient.
    cd_induced : float
        AVL's (induced) drag coefficient at trim.
    """

    effectors: tuple[str, ...]
    controls: np.ndarray
    stability: dict
    alpha_deg: float
    cl: float
    cd_induced: float

    def control(self, name: str) -> np.ndarray:
        """The (6,) coefficient column of one control, per rad."""
        return self.controls[:, self.effectors.index(name)]


def require_optvl(source=None):
    """The ``optvl`` module, or an InputError that says how to install it.

    Parameters
    ----------
    source : str, optional
        The model file that asked for the vlm source (named in the message).

    Returns
    -------
    module

    Raises
    ------
    InputError
        OptVL is not installed (``field`` is ``aero``).
    """
    try:
        import optvl
    except ImportError:  # the optional [vlm] extra
        raise InputError(
            f"the vlm aerodynamics source needs OptVL, which is not installed: {INSTALL_HINT}",
            source=source,
            field="aero",
        ) from None
    return optvl


def _load(text: str):
    optvl = require_optvl()
    fd, path = tempfile.mkstemp(suffix=".avl", prefix="ftsizing_")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        return optvl.OVLSolver(geo_file=path)
    finally:
        os.unlink(path)


def _read(solver, cl: float) -> VlmSolution:
    """Trim α to ``cl`` and read the derivatives (per degree of δ → per rad)."""
    solver.set_constraint("alpha", "CL", float(cl))
    solver.execute_run()
    names = tuple(solver.get_control_names())
    cd = solver.get_control_stab_derivs()
    per_rad = 180.0 / math.pi
    controls = np.array(
        [[cd[f"d{AVL_KEYS[c]}/d{n}"] * per_rad for n in names] for c in COEFFICIENTS], dtype=float
    ).reshape(6, len(names))
    sd = solver.get_stab_derivs()
    stability = {
        s: np.array([sd[f"d{AVL_KEYS[c]}/d{k}"] for c in COEFFICIENTS], dtype=float)
        for s, k in _STATES.items()
    }
    forces = solver.get_total_forces()
    return VlmSolution(
        names,
        controls,
        stability,
        float(solver.get_variable("alpha")),
        float(forces["CL"]),
        float(forces["CD"]),
    )


def trimmed_solver(geometry: AeroGeometry, cl: float):
    """A new OptVL solver of ``geometry`` trimmed at ``cl``, for its sensitivities (not cached).

    Parameters
    ----------
    geometry : AeroGeometry
    cl : float

    Returns
    -------
    optvl.OVLSolver
        Run at the trimmed α, held as the constraint ``alpha = α``: OptVL's adjoints
        are then partial derivatives at that α, with one for α itself (under the
        constraint ``C_L`` AVL's Newton iteration is not differentiated and the
        seed of α reads zero).
    """
    solver = _load(avl_geometry_text(geometry))
    solver.set_constraint("alpha", "CL", float(cl))
    solver.execute_run()
    solver.set_constraint("alpha", "alpha", float(solver.get_variable("alpha")))
    solver.execute_run()
    return solver


def solve(geometry: AeroGeometry, cl: float) -> VlmSolution:
    """AVL's derivatives of ``geometry`` trimmed at lift coefficient ``cl`` (cached).

    Parameters
    ----------
    geometry : AeroGeometry
    cl : float
        C_L = m g / (q S_ref) of level flight.

    Returns
    -------
    VlmSolution
    """
    text = avl_geometry_text(geometry)
    key = (hashlib.sha256(text.encode()).hexdigest(), round(float(cl), 12))
    if key in _cache:
        _stats["hits"] += 1
        _cache.move_to_end(key)
        return _cache[key]
    _stats["misses"] += 1
    solution = _read(_load(text), cl)
    _cache[key] = solution
    if len(_cache) > _CACHE_SIZE:
        _cache.popitem(last=False)
    return solution


def solve_avl_file(path, cl: float, reference_point=None) -> tuple[VlmSolution, dict]:
    """OptVL run directly on an AVL geometry file, trimmed at ``cl`` (not cached).

    Parameters
    ----------
    path : str or Path
        An AVL geometry file.
    cl : float
    reference_point : sequence of float, optional
        Moment reference (x, y, z) in the file's units, over the file's.

    Returns
    -------
    solution : VlmSolution
    reference : dict
        The file's ``Sref``, ``Bref``, ``Cref`` and ``XYZref`` (its units).
    """
    optvl = require_optvl()
    solver = optvl.OVLSolver(geo_file=str(path))
    if reference_point is not None:  # AVL's moment reference in a run is the CG parameter
        for axis, value in zip("XYZ", reference_point, strict=True):
            solver.set_parameter(f"{axis} cg", float(value))
    return _read(solver, cl), solver.get_reference_data()


def cache_info() -> dict:
    """``hits``, ``misses`` and ``size`` of the solution cache."""
    return {**_stats, "size": len(_cache)}


def clear_cache() -> None:
    """Forget every cached solution (and reset the counts)."""
    _cache.clear()
    _stats.update(hits=0, misses=0)
