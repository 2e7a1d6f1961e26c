"""Run :class:`FaultTolerantSizing` on a scenario and collect what it converged to.

``run_mdao("paper_case_study")`` builds the problem, records the
NonlinearBlockGS iterations (residual norms, and K_max and MTOW per pass, in
memory; also in SQLite when ``record`` is given), runs it once and returns an :class:`MdaoResult`: the
iteration count and residual history, the single-pass (first iteration) and the
converged K_max and MTOW, the per-case results and the converged vehicle (the
initial sizing at the converged MTOW, on which :func:`ftsizing.size`
gives the same K_max).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import openmdao.api as om
from openmdao.recorders.case_recorder import CaseRecorder

from ftsizing.io.errors import InputError
from ftsizing.io.results import ResultTable, to_jsonable, write_new
from ftsizing.mdao import variables as V
from ftsizing.mdao._base import vehicle_from_arrays
from ftsizing.mdao.design import MdaoSetup, load_setup, setup_from_study
from ftsizing.mdao.group import FaultTolerantSizing
from ftsizing.model.scenario import Scenario

__all__ = ["MdaoResult", "build_problem", "converged_study", "read_iterations", "run_mdao"]

CASE_COLUMNS = [
    ("failure", "failure case", "{}"), ("xacai", "XACAI", "{:+.3f}"),
    ("max_xacai", "max XACAI", "{:+.3f}"), ("status", "sizing", "{}"),
    ("K_max_of_case", "max k", "{:.3f}"), ("rank_margin", "rank margin", "{:.1e}"),
    ("controllable", "controllable", "{}"),
]


@dataclass
class MdaoResult:
    """What :func:`run_mdao` converged to.

    Attributes
    ----------
    setup : MdaoSetup
    converged : bool
        The solver met its tolerance within ``maxiter``.
    iterations : int
        NonlinearBlockGS iterations (Gauss-Seidel passes).
    residuals : list of float
        Absolute residual norm (change of the loop's outputs) per iteration.
    history : list of dict
        Per pass: ``MTOW`` (kg) and ``K_max`` (dict by effector).
    K_max, drivers : dict
        Converged K_max (eq 53) per effector and the case that sets it.
    MTOW : float
        Converged MTOW, kg.
    first_pass : dict
        ``MTOW`` and ``K_max`` of the first pass (initial MTOW, K_max = 1 fed in).
    values : dict
        Every continuous output and key input of the final model, by FAST-OAD name.
    cases : ResultTable
        Per failure case: XACAI, max XACAI, sizing status, K, rank, verdict.
    vehicle : Vehicle
        The initial sizing at the converged MTOW (effectiveness, u0, mass).
    solve_time : float
        Wall time of ``run_model``, s.
    """

    setup: MdaoSetup
    converged: bool
    iterations: int
    residuals: list
    history: list
    K_max: dict
    drivers: dict
    MTOW: float
    first_pass: dict
    values: dict
    cases: ResultTable
    vehicle: object
    solve_time: float
    solver: dict = field(default_factory=dict)

    def summary(self) -> dict:
        """The headline numbers, JSON-ready."""
        return to_jsonable({
            "scenario": self.setup.study.name, "vehicle": self.setup.vehicle.name,
            "alpha": self.setup.alpha, "converged": self.converged, "iterations": self.iterations,
            "residuals": self.residuals, "solver": self.solver, "MTOW_kg": self.MTOW,
            "K_max": self.K_max, "drivers": self.drivers, "first_pass": self.first_pass,
            "history": self.history, "rho_ref": self.values.get(V.RHO_REF),
            "fixed_mass_kg": self.setup.calibration.fixed_mass, "solve_time_s": self.solve_time,
        })

    def to_json(self, path=None, *, force=False) -> str:
        """Summary, values and per-case rows as one JSON document."""
        doc = {**self.summary(), "values": to_jsonable(self.values), "cases": self.cases.to_dict()["rows"]}
        text = json.dumps(doc, indent=2, ensure_ascii=False) + "\n"
        if path is not None:
            write_new(path, text, force=force)
        return text


def build_problem(setup: MdaoSetup, *, iprint: int = 0, **solver) -> om.Problem:
    """An ``om.Problem`` whose model is one promoted :class:`FaultTolerantSizing`."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("fts", FaultTolerantSizing(setup=setup, iprint=iprint, **solver),
                             promotes=["*"])
    return prob


def _resolve(scenario) -> MdaoSetup:
    if isinstance(scenario, MdaoSetup):
        return scenario
    if isinstance(scenario, Scenario):
        return setup_from_study(scenario)
    return load_setup(scenario)


def run_mdao(scenario="paper_case_study", *, iprint: int = 0, n2: str | Path | None = None,
             record: str | Path | None = None, **solver) -> MdaoResult:
    """Run the fault-tolerant sizing loop of a scenario to convergence.

    Parameters
    ----------
    scenario : str, Path, Study or MdaoSetup
    iprint : int
        NonlinearBlockGS verbosity (2: one line per iteration).
    n2 : path, optional
        Write the N2 diagram (``om.n2``) there.
    record : path, optional
        Also record the solver's iterations and the K_max and MTOW boxes there
        (``om.SqliteRecorder``; :func:`read_iterations` reads them back). By
        default they are kept in memory only.
    **solver
        ``maxiter``, ``atol``, ``rtol``, ``use_aitken`` over the scenario's.
    """
    unknown = set(solver) - {"maxiter", "atol", "rtol", "use_aitken"}
    if unknown:
        raise InputError(f"unknown solver options {sorted(unknown)}", field="solver")
    su = _resolve(scenario)
    prob = build_problem(su, iprint=iprint, **solver)
    prob.setup()
    loop = prob.model.fts.loop
    nl = loop.nonlinear_solver
    trace = _Trace()
    recorders = [trace]
    if record is not None:  # the SQLite recording only when asked for (it cost ~13 % of the loop)
        recorders.append(om.SqliteRecorder(str(Path(record))))
    for recorder in recorders:
        nl.add_recorder(recorder)
        for box in (loop.k_max, loop.mtow):  # one execution per Gauss-Seidel pass
            box.add_recorder(recorder)
    nl.recording_options["record_abs_error"] = True
    t0 = time.perf_counter()
    prob.run_model()
    elapsed = time.perf_counter() - t0
    norm0 = getattr(nl, "_norm0", None)  # first pass, not recorded by the solver
    count = int(getattr(nl, "_iter_count", 0))
    prob.cleanup()
    residuals, history = trace.iterations(su, norm0)
    converged = _met(residuals, nl.options)
    if n2 is not None:
        om.n2(prob, outfile=str(n2), show_browser=False, embeddable=False)
    return _collect(prob, su, converged, count, residuals, history, elapsed,
                    prob.model.fts.solver_options())


class _Trace(CaseRecorder):
    """In-memory recorder: the loop's residual norm and (MTOW, K_max) per Gauss-Seidel pass.

    What :func:`run_mdao` reads back from a recording, kept in lists instead of an
    SQLite file committed at every iteration; the same values the SQLite recorder
    stores (it is still attached when ``record`` is given).
    """

    def __init__(self):
        super().__init__(record_viewer_data=False)
        self.kmax, self.mtow, self.residuals = [], [], []

    def record_metadata_system(self, system, run_number=None):
        pass

    def record_metadata_solver(self, solver, run_number=None):
        pass

    def record_viewer_data(self, model_viewer_data):
        pass

    def record_iteration_system(self, recording_requester, data, metadata):
        outputs = data["output"] or {}
        for name, val in outputs.items():
            if name.endswith(V.K_MAX):
                self.kmax.append(np.array(val, dtype=float).tolist())
            elif name.endswith(V.MTOW):
                self.mtow.append(float(np.asarray(val, dtype=float).reshape(-1)[0]))

    def record_iteration_solver(self, recording_requester, data, metadata):
        self.residuals.append(float(data["abs"]))

    def iterations(self, su: MdaoSetup, norm0):
        residuals = ([] if norm0 is None else [float(norm0)]) + self.residuals
        history = [{"MTOW": m, "K_max": dict(zip(su.vehicle.names, k))}
                   for m, k in zip(self.mtow, self.kmax)]
        return residuals, history


def _met(residuals, options) -> bool:
    """NonlinearBlockGS's own test: last norm ≤ atol or ≤ rtol × the first one."""
    if not residuals:
        return False
    last, first = residuals[-1], residuals[0] or 1.0
    return bool(last <= options["atol"] or last / first <= options["rtol"])


def read_iterations(path: Path, su: MdaoSetup, norm0=None):
    """Residual norm and (MTOW, K_max) of every Gauss-Seidel pass, from a ``record`` file."""
    reader = om.CaseReader(str(path))
    residuals = [] if norm0 is None else [float(norm0)]
    mtow, kmax = [], []
    for source in reader.list_sources(out_stream=None):
        cases = reader.get_cases(source, recurse=False)
        if source.endswith(".k_max"):
            kmax = [np.asarray(c.outputs[V.K_MAX]).tolist() for c in cases]
        elif source.endswith(".mtow"):
            mtow = [float(np.asarray(c.outputs[V.MTOW]).reshape(-1)[0]) for c in cases]
        elif "nonlinear_solver" in source:
            residuals += [float(c.abs_err) for c in cases]
    history = [{"MTOW": m, "K_max": dict(zip(su.vehicle.names, k))} for m, k in zip(mtow, kmax)]
    return residuals, history


def _collect(prob, su, converged, count, residuals, history, elapsed, solver) -> MdaoResult:
    from ftsizing.mdao.failure_rank import CONTROLLABLE, FULL, MARGIN
    from ftsizing.mdao.kmax import DRIVER
    from ftsizing.mdao.xacai import AS_SIZED, MAX_RESIZED

    names = su.vehicle.names
    values = {}
    outputs = prob.model.list_outputs(out_stream=None, prom_name=True, return_format="dict")
    for meta in outputs.values():
        values[meta["prom_name"]] = np.asarray(meta["val"]).tolist()
    kmax = np.asarray(prob.get_val(V.K_MAX))
    case_names = su.case_names
    drivers = [None if d < 0 else case_names[round(d)] for d in prob.get_val(DRIVER)]
    status = [V.status_name(c) for c in prob.get_val(V.STATUS)]
    K = np.asarray(prob.get_val(V.K_CASES))
    rows = []
    for j, case in enumerate(su.cases):
        rows.append({
            "failure": str(case), "xacai": float(prob.get_val(AS_SIZED)[j]),
            "max_xacai": float(prob.get_val(MAX_RESIZED)[j]),
            "potentially_controllable": bool(prob.get_val(V.SIZABLE)[j] > 0.5), "status": status[j],
            "K": dict(zip(names, K[j].tolist())), "K_max_of_case": float(K[j].max()),
            "rank_margin": float(prob.get_val(MARGIN)[j]),
            "rank_full": bool(prob.get_val(FULL)[j] > 0.5),
            "controllable": bool(prob.get_val(CONTROLLABLE)[j] > 0.5)})
    meta = {"scenario": su.study.name, "vehicle": su.vehicle.name, "alpha": su.alpha,
            "rho_ref": float(prob.get_val(V.RHO_REF)[0])}
    first = history[0] if history else {}
    return MdaoResult(
        setup=su, converged=converged, iterations=count, residuals=residuals,
        history=history, K_max=dict(zip(names, kmax.tolist())), drivers=dict(zip(names, drivers)),
        MTOW=float(prob.get_val(V.MTOW)[0]), first_pass=first, values=values,
        cases=ResultTable(rows, meta, CASE_COLUMNS), vehicle=converged_vehicle(prob, su),
        solve_time=elapsed, solver=solver)


def converged_vehicle(prob, su):
    """The vehicle of the final design's initial sizing (effectiveness, limits, u0, MTOW)."""
    return vehicle_from_arrays(su.vehicle, prob.get_val(V.BL), prob.get_val(V.BNL),
                                 prob.get_val(V.LOWER), prob.get_val(V.UPPER), prob.get_val(V.U0),
                                 mass=prob.get_val(V.MTOW))


def converged_study(result: MdaoResult):
    """The scenario's study with its MDAO vehicle replaced by the converged one.

    Running :func:`ftsizing.size` on it sizes the converged design
    standalone (the consistency check of the loop).
    """
    from dataclasses import replace

    study = result.setup.study
    vehicles = dict(study.vehicles)
    key = next(k for k, v in vehicles.items() if v is result.setup.vehicle)
    vehicles[key] = result.vehicle
    return replace(study, vehicles=vehicles)
