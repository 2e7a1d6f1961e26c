"""The optimisation a scenario states (``mdao.optimisation:``), as an ``om.Problem``.

The problem lives in the scenario, not here::

    mdao:
      optimisation:
        reference: input               # rho_ref held at the initial design's value
        design_variables:
          - {name: "data:geometry:vtol:rotor:x_arm", lower: 0.3, upper: 0.9, units: m}
        objective: {name: "data:weight:mtow", units: kg}
        constraints:
          - {name: "data:fault_tolerance:margin:ks", lower: 0.0}
        driver: {optimizer: SLSQP, options: {tol: 1.0e-6, maxiter: 100, disp: false}}

(:class:`~ftsizing.model.sections.OptimisationSection`). :func:`design_problem`
puts :class:`~ftsizing.mdao.groups.fault_tolerant_design.FaultTolerantDesign`
under ``om.ScipyOptimizeDriver`` with those design variables, objective and
constraints (``add_design_var``, ``add_objective``, ``add_constraint``, with
their units and ``ref``); docs/optimisation.md says how to write the section.
"""

from __future__ import annotations

import openmdao.api as om

from ftsizing.io.errors import InputError
from ftsizing.mdao.drivers.reports import new_problem
from ftsizing.mdao.groups.fault_tolerant_design import FaultTolerantDesign
from ftsizing.model.sections import OptimisationSection

__all__ = ["design_problem", "optimisation_section"]


def optimisation_section(setup) -> OptimisationSection:
    """The ``mdao.optimisation:`` section of the set-up's scenario; InputError when it has none."""
    spec = setup.study.mdao.optimisation
    if spec is None:
        raise InputError(
            f"{setup.study.source or setup.study.name}: no mdao.optimisation: section "
            "(design_variables, objective, constraints, driver; docs/optimisation.md)"
        )
    return spec


def _driver(spec: OptimisationSection, overrides: dict) -> om.ScipyOptimizeDriver:
    options = {**spec.driver.options, **{k: v for k, v in overrides.items() if v is not None}}
    optimizer = options.pop("optimizer", None) or spec.driver.optimizer
    return om.ScipyOptimizeDriver(optimizer=optimizer, **options)


def design_problem(
    setup, optimizer: str | None = None, *, maxiter: int | None = None, tol: float | None = None
):
    """The scenario's optimisation as a set-up :class:`om.Problem` (driver not yet run).

    Parameters
    ----------
    setup : MdaoSetup
        Its scenario's ``mdao.optimisation:`` section states the problem.
    optimizer, maxiter, tol : optional
        Override the section's driver (None: the scenario's).

    Raises
    ------
    InputError
        The scenario has no ``mdao.optimisation:`` section.
    """
    spec = optimisation_section(setup)
    prob = new_problem()
    prob.model.add_subsystem(
        "design", FaultTolerantDesign(setup=setup, reference=spec.reference), promotes=["*"]
    )
    prob.driver = _driver(spec, {"optimizer": optimizer, "maxiter": maxiter, "tol": tol})
    for dv in spec.design_variables:
        prob.model.add_design_var(dv.name, lower=dv.lower, upper=dv.upper, units=dv.units, ref=dv.ref)
    o = spec.objective
    prob.model.add_objective(o.name, units=o.units, ref=o.ref)
    for c in spec.constraints:
        prob.model.add_constraint(c.name, lower=c.lower, upper=c.upper, units=c.units, ref=c.ref)
    prob.setup()
    return prob
