"""XDSM box "control effectiveness" with the vortex-lattice source: AVL in the loop, through OptVL.

A configuration model with ``aero: vlm`` gets this box in place of
:class:`~ftsizing.mdao.boxes.estimated_effectiveness.EstimatedEffectivenessComp`
(same inputs, plus the loop's MTOW; same outputs): the surfaces' linear columns are
AVL's at every pass (:func:`ftsizing.model.aero.sources.surface_derivatives`),
trimmed in lift, C_L = m g / (q S), on the geometry the current inputs give (the
model's ``geometry:`` block or the classical layout built from its inputs); the
even part (Raymer's profile drag of a deflected surface, eq 33) and the rotors'
columns stay the textbook estimate. An unchanged geometry at an unchanged
condition is not solved again (:func:`ftsizing.model.aero.vlm.solve` caches by
geometry and C_L).

Partials, every one exact:

* the linear columns: OptVL's adjoints with respect to the sections' leading
  edges and chords and the reference values, carried to the design inputs and
  through the trim (:func:`ftsizing.model.aero.sensitivities.vlm_jacobian`), then
  B = q S s ⊙ C (:func:`ftsizing.model.aero.axes.dimensional`) at constant
  reference values (which scale C and not B) and through q;
* the textbook parts (even terms, rotors): complex step, as the textbook box.

Refused: the linear columns' derivative with respect to an input that moves a
hinge line (a chord ratio). OptVL does not differentiate AVL's hinge position,
so the pair is not declared, and a gradient-based driver that takes such an
input as a design variable is stopped by a named error rather than given a zero
or a finite difference.

Local names: those of the textbook box and ``mtow``.
"""

from __future__ import annotations

import numpy as np

from ftsizing.io.errors import InputError
from ftsizing.mdao.boxes.estimated_effectiveness import EstimatedEffectivenessComp
from ftsizing.mdao.variables import MTOW
from ftsizing.model.aero import design_geometry, dimensional, vlm
from ftsizing.model.aero.sensitivities import geometry_jacobian, vlm_jacobian

__all__ = ["VlmEffectivenessComp"]

_STEP = 1e-30


def _scale(span, chord) -> np.ndarray:
    """s of B = q S s ⊙ C: (X Y Z L M N) per coefficient (C_D C_Y C_L C_l C_m C_n)."""
    return np.array([-1.0, 1.0, -1.0, span, chord, span])


class VlmEffectivenessComp(EstimatedEffectivenessComp):
    """B_l and B_nl with the surfaces' linear columns from AVL (OptVL), and the input limits.

    Inputs and outputs of :class:`~ftsizing.mdao.boxes.estimated_effectiveness.EstimatedEffectivenessComp`,
    plus ``mtow`` (kg, the trimmed C_L). :attr:`refused` names the inputs whose
    derivative of B_l is not available (they move a hinge line).
    """

    def fastoad_names(self, key=None):
        return {**super().fastoad_names(key), "mtow": MTOW}

    def setup(self):
        super().setup()
        veh = self.options["vehicle"]
        self._input("mtow", self.default("mtow", veh.mass), units="kg", desc="mass the lift holds (trim)")
        vlm.require_optvl(veh.design.source)
        self._local = {cfg: loop.removeprefix("data:") for cfg, (loop, _, _) in self._geometry.items()}
        self._n = len(veh.design.spec.surfaces)
        design = veh.design
        _, hinge = geometry_jacobian(lambda v: design_geometry(design, v), design.inputs, list(self._local))
        self.refused = tuple(self._local[c] for c in hinge)
        self._vlm_jacobian = (None, None)

    def setup_partials(self):
        for of in ("Bl", "Bnl"):
            for wrt in self._initial:
                if of == "Bl" and wrt in self.refused:
                    continue
                self.declare_partials(of, wrt)

    # ------------------------------------------------------------------ values
    def _condition(self, inputs):
        veh = self.options["vehicle"]
        speed, rho = inputs["speed"][0], inputs["density"][0]
        q = 0.5 * rho * speed**2
        v = self._values(inputs)
        geometry = design_geometry(veh.design, v)
        cl = inputs["mtow"][0] * veh.flight.g / (q * geometry.area) if q > 0 else 0.0
        return v, geometry, q, cl

    def compute(self, inputs, outputs):
        super().compute(inputs, outputs)  # the textbook estimate: even terms and rotors
        _, geometry, q, cl = self._condition(inputs)
        if q == 0.0:  # hover: the surfaces carry nothing
            return
        sol = vlm.solve(geometry, cl)
        C = np.column_stack([sol.control(e) for e in self.options["vehicle"].names[: self._n]])
        linear = dimensional(C, q, geometry.area, geometry.span, geometry.chord)
        outputs["Bl"][:, : self._n] = np.where(self._even[:, : self._n], 0.0, linear)

    # ------------------------------------------------------------------ partials
    def _refuse_hinge_design_variables(self):
        """A named error if a driver's design variable moves a hinge line (no derivative)."""
        if not self.refused:
            return
        model = self._problem_meta["model_ref"]()
        sources = {meta["source"] for meta in model.get_design_vars(get_sizes=False).values()}
        for name in self.refused:
            if self.get_source(name) in sources:
                raise InputError(
                    f"the vlm source has no derivative with respect to {name!r}: it moves a hinge "
                    "line, which OptVL does not differentiate; keep it out of the design variables "
                    "or use aero: textbook",
                    source=self.options["vehicle"].design.source,
                    field="aero",
                )

    def _textbook_partials(self, inputs) -> dict:
        """d(B_l, B_nl of the textbook estimate)/d(input), by complex step."""
        base = {n: np.array(inputs[n], dtype=complex, ndmin=1) for n in self._initial}
        out = {"Bl": np.zeros((6, self.options["layout"].m), dtype=complex), "Bnl": None}
        out["Bnl"] = out["Bl"].copy()
        J = {}
        for wrt, val in base.items():
            cols = []
            for k in range(val.size):
                probe = dict(base)
                probe[wrt] = val.copy()
                probe[wrt].flat[k] += 1j * _STEP
                EstimatedEffectivenessComp.compute(self, probe, out)
                cols.append({o: out[o].imag.ravel() / _STEP for o in ("Bl", "Bnl")})
            J[wrt] = {o: np.column_stack([c[o] for c in cols]) for o in ("Bl", "Bnl")}
        return J

    def _vlm_partials(self, inputs) -> dict:
        """d(linear surface columns)/d(input), (6, n) per scalar input (OptVL's adjoints)."""
        v, geometry, q, cl = self._condition(inputs)
        key = (tuple(sorted(v.items())), cl, q)
        if self._vlm_jacobian[0] == key:
            return self._vlm_jacobian[1]
        design = self.options["vehicle"].design
        rows = ~self._even[:, : self._n]
        wrt = [c for c, local in self._local.items() if local not in self.refused]
        J = vlm_jacobian(geometry, lambda x: design_geometry(design, x), v, wrt, cl=cl, rows=rows)
        S, b, c = geometry.area, geometry.span, geometry.chord
        s = _scale(b, c)[:, None]
        out = {self._local[cfg]: q * S * s * J.d_inputs[cfg] for cfg in wrt}  # constant S, b, c
        speed, rho, mtow = inputs["speed"][0], inputs["density"][0], inputs["mtow"][0]
        for name, dq in (("speed", rho * speed), ("density", 0.5 * speed**2)):
            out[name] = dq * S * s * J.coefficients + q * S * s * J.d_cl * (-cl / q * dq)
        out["mtow"] = q * S * s * J.d_cl * (cl / mtow)
        self._vlm_jacobian = (key, out)
        return out

    def compute_partials(self, inputs, partials):
        self._refuse_hinge_design_variables()
        J = self._textbook_partials(inputs)
        vlm_part = self._vlm_partials(inputs) if inputs["speed"][0] * inputs["density"][0] > 0 else {}
        even, n, m = self._even, self._n, self.options["layout"].m
        for wrt, d in J.items():
            dBl = d["Bl"].reshape(6, m, -1)
            if wrt in vlm_part:
                dBl[:, :n, 0] = np.where(even[:, :n], 0.0, vlm_part[wrt])
            elif vlm_part:  # an input the vortex lattice does not see (rotors)
                dBl[:, :n, :] = 0.0
            if wrt not in self.refused:
                partials["Bl", wrt] = dBl.reshape(6 * m, -1)
            partials["Bnl", wrt] = d["Bnl"]
