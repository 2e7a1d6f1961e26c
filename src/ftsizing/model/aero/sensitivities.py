"""Derivatives of the vortex-lattice columns with respect to a design's inputs, by OptVL's adjoints.

The ``vlm`` source's linear column of surface j (:mod:`ftsizing.model.aero.sources`)
is, per rad of deflection,

.. math:: B_j = q S\\,s \\odot C_{\\delta_j}(p, \\alpha), \\qquad
          s = (-1, 1, -1, b, c, b), \\qquad C_L(p, \\alpha) = C_L^t = \\frac{m g}{q S}

with p the numbers AVL holds of the geometry (every section's leading edge and
chord: :func:`ftsizing.model.aero.avl.section_arrays`) and α trimmed so that the
lift holds the weight. OptVL (AVL differentiated by automatic differentiation, its
adjoint mode) gives ∂C/∂p and ∂C/∂α at the trimmed state; the design input x
moves p through the layout's builder, differentiated here by a complex step
(exact to round-off: the builder is arithmetic only). The trim adds, by the
implicit function theorem,

.. math:: \\frac{d\\alpha}{dx} = -\\frac{\\partial C_L/\\partial x}
                                     {\\partial C_L/\\partial \\alpha}

The reference values S, b and c move no force or moment: AVL's coefficients are
the forces over q S_ref (and b_ref, c_ref for the moments), and the trim holds the
lift m g whatever S_ref, so B is differentiated at constant reference values.

(Martins and Ning, *Engineering Design Optimization*, 2021, §6.7, total derivatives
of a coupled system).

Not differentiated: the hinge fraction. OptVL's automatic differentiation covers
the sections' geometry, not a control surface's hinge line (AVL's ``XHINGED``), so
an input that moves a hinge (a chord ratio) has no derivative of the linear
columns here; :attr:`VlmJacobian.refused` names it, and it is refused, not guessed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ftsizing.model.aero import vlm
from ftsizing.model.aero.avl import section_arrays

__all__ = ["GEOMETRY_VARIABLES", "VlmJacobian", "geometry_jacobian", "vlm_jacobian"]

#: OptVL's differentiated geometry variables of a surface that the builders set.
GEOMETRY_VARIABLES = ("xles", "yles", "zles", "chords")
_STEP = 1e-30


@dataclass(frozen=True)
class VlmJacobian:
    """The trimmed vortex-lattice coefficients of the control surfaces and their derivatives.

    Attributes
    ----------
    effectors : tuple of str
        The surfaces, columns in this order.
    coefficients : ndarray, shape (6, n)
        C_D, C_Y, C_L, C_l', C_m, C_n' per rad of deflection (AVL's stability axes).
    d_inputs : dict
        Input name → (6, n): the total derivative dC/dx, trimmed, at constant reference values.
    d_cl : ndarray, shape (6, n)
        dC/dC_L^t (through the trimmed α).
    cl : float
        The trimmed lift coefficient C_L^t.
    refused : tuple of str
        Inputs that move a hinge line: no derivative (module docstring).
    """

    effectors: tuple[str, ...]
    coefficients: np.ndarray
    d_inputs: dict
    d_cl: np.ndarray
    cl: float
    refused: tuple[str, ...] = field(default=())


def geometry_jacobian(build, values: dict, wrt) -> tuple[dict, tuple[str, ...]]:
    """d(section arrays)/d(input) of a geometry builder, by complex step.

    Parameters
    ----------
    build : callable
        ``values -> AeroGeometry``, arithmetic in the values (complex-step safe).
    values : dict
        Input name → float.
    wrt : sequence of str
        The inputs to differentiate.

    Returns
    -------
    d_sections : dict
        Input → {surface → {variable → ndarray}} (:data:`GEOMETRY_VARIABLES`); an input
        that moves nothing is absent.
    hinge_inputs : tuple of str
        The inputs that move a hinge fraction.
    """
    d_sections, hinge = {}, []
    for name in wrt:
        v = dict(values)
        v[name] = values[name] + 1j * _STEP
        geometry = build(v)
        arrays = section_arrays(geometry)
        moved = {
            surf: {k: np.imag(np.asarray(a[k], dtype=complex)) / _STEP for k in GEOMETRY_VARIABLES}
            for surf, a in arrays.items()
        }
        if any(np.any(d != 0.0) for by in moved.values() for d in by.values()):
            d_sections[name] = moved
        hinges = [np.imag(complex(h)) for a in arrays.values() for sec in a["xhinged"] for h in sec.values()]
        if any(h != 0.0 for h in hinges):
            hinge.append(name)
    return d_sections, tuple(hinge)


def _total(seeds: dict, d_sections: dict) -> float:
    """Σ ∂f/∂p · dp/dx over the sections' variables."""
    out = 0.0
    for surf, by in d_sections.items():
        for k, dp in by.items():
            out += float(np.dot(np.asarray(seeds[surf][k], dtype=float).ravel(), dp.ravel()))
    return out


def vlm_jacobian(geometry, build, values: dict, wrt, *, cl: float, rows=None) -> VlmJacobian:
    """The trimmed control-surface coefficients of ``geometry`` and their derivatives.

    Parameters
    ----------
    geometry : AeroGeometry
        ``build(values)``.
    build : callable
        ``values -> AeroGeometry`` (complex-step safe).
    values : dict
        Input name → float.
    wrt : sequence of str
        The inputs to differentiate.
    cl : float
        C_L^t = m g / (q S).
    rows : ndarray of bool, shape (6, n), optional
        The entries wanted (default all): an adjoint is solved for each.

    Returns
    -------
    VlmJacobian
    """
    names = geometry.effectors
    solver = vlm.trimmed_solver(geometry, cl)
    wanted = np.ones((6, len(names)), dtype=bool) if rows is None else np.asarray(rows, dtype=bool)
    keys = {
        (i, j): f"d{vlm.AVL_KEYS[c]}/d{e}"
        for i, c in enumerate(vlm.COEFFICIENTS)
        for j, e in enumerate(names)
        if wanted[i, j]
    }
    sens = solver.execute_run_sensitivities(["CL"], consurf_derivs=sorted(set(keys.values())))
    values_now = solver.get_control_stab_derivs()
    per_rad = 180.0 / math.pi
    d_sections, hinge = geometry_jacobian(build, values, wrt)
    cl_alpha = float(sens["CL"]["alpha"])
    C = np.zeros((6, len(names)))
    d_cl = np.zeros_like(C)
    d_inputs = {name: np.zeros_like(C) for name in wrt}
    for name in wrt:  # the trimmed alpha at constant S_ref: dα/dx = -(∂CL/∂x) / CL_α
        d_alpha = -_total(sens["CL"], d_sections.get(name, {})) / cl_alpha
        for (i, j), key in keys.items():
            partial = _total(sens[key], d_sections.get(name, {}))
            d_inputs[name][i, j] = per_rad * (partial + float(sens[key]["alpha"]) * d_alpha)
    for (i, j), key in keys.items():
        C[i, j] = per_rad * values_now[key]
        d_cl[i, j] = per_rad * float(sens[key]["alpha"]) / cl_alpha
    return VlmJacobian(names, C, d_inputs, d_cl, float(cl), hinge)
