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

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from openmdao.recorders.case_recorder import CaseRecorder

from ftsizing.io.errors import InputError
from ftsizing.io.output_schemas import MDAO_CASES_CSV
from ftsizing.io.results import ResultTable, json_text, text_out, to_jsonable
from ftsizing.io.writers import effector_si_units
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao import variables as V
from ftsizing.mdao._base import point_vehicle, vehicle_from_arrays
from ftsizing.mdao.design import MdaoSetup, load_setup, setup_from_study
from ftsizing.mdao.drivers.reports import new_problem
from ftsizing.mdao.groups.sizing_loop import FaultTolerantSizing
from ftsizing.model.scenario import Scenario

__all__ = ["MdaoResult", "as_mdao_setup", "build_problem", "converged_study", "read_iterations", "run_mdao"]

CASE_COLUMNS = [
    ("failure", "failure case", "{}"),
    ("xacai", "XACAI", "{:+.3f}"),
    ("max_xacai", "max XACAI", "{:+.3f}"),
    ("status", "sizing", "{}"),
    ("K_max_of_case", "max k", "{:.3f}"),
    ("rank_margin", "rank margin", "{:.1e}"),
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
    driver_pairs : dict
        Per effector, the (``condition``, ``failure``) pair that sets its K_max (None: K_max = 1).
    met, unmet : int
        (condition, case) pairs sized to the requirement, and those not (not sizable within
        ``k_cap`` or not solved); they do not drive K_max.
    units, keys : dict
        By output name: its units, and the tags that say what its entries are
        (:func:`output_keys`).
    point_vehicles : dict
        By condition name, the converged vehicle flown there (``vehicle`` is the first).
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
    driver_pairs: dict = field(default_factory=dict)
    met: int = 0
    unmet: int = 0
    units: dict = field(default_factory=dict)
    keys: dict = field(default_factory=dict)
    point_vehicles: dict = field(default_factory=dict)

    @property
    def fault_tolerance(self) -> str:
        """``'met'`` (every pair sized), ``'partial'`` (some pairs not) or ``'unmet'`` (none).

        ``'unmet'``: no failure case at any condition can be made controllable within
        ``k_cap``; the converged design is the initial one (K_max = 1) and is **not**
        fault tolerant, whatever its MTOW.
        """
        if self.met == 0:
            return "unmet"
        return "met" if self.unmet == 0 else "partial"

    def unmet_pairs(self) -> list[dict]:
        """The (condition, failure, status) of every pair whose requirement was not met."""
        return [
            {
                "condition": r.get("condition", self.setup.conditions[0].name),
                "failure": r["failure"],
                "status": r["status"],
            }
            for r in self.cases
            if r["status"] not in ("optimal", "unbalanced")
        ]

    def _rho_ref(self):
        """ρ_ref: a number (one-point loop), else one per condition."""
        su = self.setup

        def value(name):
            return float(np.asarray(self.values.get(name, np.nan), dtype=float).reshape(-1)[0])

        if not su.multipoint:
            return value(V.RHO_REF)
        return {c.name: value(su.var(V.RHO_REF, i)) for i, c in enumerate(su.conditions)}

    def summary(self) -> dict:
        """The headline numbers, JSON-ready, in the key names of every file (``kmax``,
        ``kmax_driver``, ``MTOW_kg``; ``summary.json``'s ``mdao``)."""
        return to_jsonable(
            {
                "scenario": self.setup.study.name,
                "vehicle": self.setup.vehicle.name,
                "alpha": self.setup.alpha,
                "converged": self.converged,
                "iterations": self.iterations,
                "residuals": self.residuals,
                "solver": self.solver,
                "MTOW_kg": self.MTOW,
                "kmax": self.K_max,
                "kmax_driver": self.drivers,
                "first_pass": _pass(self.first_pass),
                "history": [_pass(h) for h in self.history],
                "rho_ref": self._rho_ref(),
                "fixed_mass_kg": self.setup.calibration.fixed_mass,
                "solve_time_s": self.solve_time,
                "conditions": [
                    {
                        "name": c.name,
                        "speed_m_s": c.speed,
                        "air_density_kg_m3": c.air_density,
                        "axes": list(c.axes),
                    }
                    for c in self.setup.conditions
                ],
                "driver_pairs": self.driver_pairs,
                "fault_tolerance": self.fault_tolerance,
                "met_cases": self.met,
                "unmet_cases": self.unmet,
                "unmet_pairs": self.unmet_pairs(),
            }
        )

    def to_json(self, path=None, *, force=False) -> str:
        """``mdao.json``: summary, every output by FAST-OAD name with its units and the names
        of its entries (:func:`named_values`), and the per-case rows."""
        rows = [
            {("kmax_of_case" if k == "K_max_of_case" else k): v for k, v in r.items()}
            for r in self.cases.to_dict()["rows"]
        ]
        doc = {
            **self.summary(),
            "effector_units": effector_si_units(self.setup.vehicle),
            "values": named_values(self.values, self.units, self.setup, self.keys),
            "cases": rows,
        }
        return text_out(json_text(doc), path, force=force)


def build_problem(setup: MdaoSetup, *, iprint: int = 0, reports: bool = False, **solver) -> om.Problem:
    """An ``om.Problem`` whose model is one promoted :class:`FaultTolerantSizing`.

    ``reports``: write OpenMDAO's reports (:func:`~ftsizing.mdao.drivers.reports.new_problem`;
    off by default, and then their plug-ins are not even loaded).
    """
    prob = new_problem(reports=reports, comm=_serial_comm())
    prob.model.add_subsystem("fts", FaultTolerantSizing(setup=setup, iprint=iprint, **solver), promotes=["*"])
    return prob


def _serial_comm():
    """OpenMDAO's ``FakeComm`` outside MPI; None (its default, ``MPI.COMM_WORLD``) under MPI.

    Outside MPI (``openmdao.utils.mpi.MPI`` is None: no MPI environment variable)
    ``om.Problem()`` without a communicator still imports ``mpi4py.MPI`` when mpi4py
    is installed (the ``[mpi]`` extra), and so initialises MPI: a noticeable share of
    every ``ftsizing run`` (docs/performance.md), for the communicator of one process
    that ``FakeComm`` is.
    """
    from openmdao.utils.mpi import MPI, FakeComm

    return FakeComm() if MPI is None else None


def as_mdao_setup(scenario) -> MdaoSetup:
    """The MDAO set-up of a scenario, however it is given.

    Parameters
    ----------
    scenario : MdaoSetup, Scenario, str or path
        A set-up (returned as is), a scenario (:func:`setup_from_study`), or a
        packaged scenario's name or a scenario file (:func:`load_setup`).

    Returns
    -------
    MdaoSetup
    """
    if isinstance(scenario, MdaoSetup):
        return scenario
    if isinstance(scenario, Scenario):
        return setup_from_study(scenario)
    return load_setup(scenario)


def run_mdao(
    scenario="paper_case_study",
    *,
    iprint: int = 0,
    n2: str | Path | None = None,
    record: str | Path | None = None,
    **solver,
) -> MdaoResult:
    """Run the fault-tolerant sizing loop of a scenario to convergence.

    Parameters
    ----------
    scenario : str, Path, Scenario or MdaoSetup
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
    su = as_mdao_setup(scenario)
    prob = build_problem(su, iprint=iprint, **solver)
    prob.setup()
    loop = prob.model.fts.loop
    nl = loop.nonlinear_solver
    trace = _Trace(prob.model.get_io_metadata(iotypes="output", metadata_keys=[]))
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
        from openmdao.visualization.n2_viewer.n2_viewer import n2 as write_n2

        write_n2(prob, outfile=str(n2), show_browser=False, embeddable=False)
    return _collect(prob, su, converged, count, residuals, history, elapsed, prob.model.fts.solver_options())


class _Trace(CaseRecorder):
    """In-memory recorder: the loop's residual norm and (MTOW, K_max) per Gauss-Seidel pass.

    What :func:`run_mdao` reads back from a recording, kept in lists instead of an
    SQLite file committed at every iteration; the same values the SQLite recorder
    stores (it is still attached when ``record`` is given).
    """

    def __init__(self, outputs: dict):
        super().__init__(record_viewer_data=False)
        self.kmax, self.mtow, self.residuals = [], [], []
        self._prom = {name: m["prom_name"] for name, m in outputs.items()}  # boxes record local names

    def record_metadata_system(self, system, run_number=None):
        pass

    def record_metadata_solver(self, solver, run_number=None):
        pass

    def record_viewer_data(self, model_viewer_data):
        pass

    def record_iteration_system(self, recording_requester, data, metadata):
        outputs = data["output"] or {}
        for name, val in outputs.items():
            name = self._prom.get(name, name)
            if name.endswith(V.K_MAX):
                self.kmax.append(np.array(val, dtype=float).tolist())
            elif name.endswith(V.MTOW):
                self.mtow.append(float(np.asarray(val, dtype=float).reshape(-1)[0]))

    def record_iteration_solver(self, recording_requester, data, metadata):
        self.residuals.append(float(data["abs"]))

    def iterations(self, su: MdaoSetup, norm0):
        residuals = ([] if norm0 is None else [float(norm0)]) + self.residuals
        history = [{"MTOW": m, "K_max": dict(zip(su.vehicle.names, k))} for m, k in zip(self.mtow, self.kmax)]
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


def _case_rows(prob, su, c: int) -> list[dict]:
    """Per failure case at condition ``c``: XACAI, sizing status, K, rank, verdict."""
    from ftsizing.mdao.boxes.failure_rank import CONTROLLABLE, FULL, MARGIN
    from ftsizing.mdao.boxes.xacai import AS_SIZED, MAX_RESIZED

    def get(name):
        return prob.get_val(su.var(name, c))

    names = su.vehicle.names
    status = [V.status_name(code) for code in get(V.STATUS)]
    K = np.asarray(get(V.K_CASES))
    rows = []
    for j, case in enumerate(su.cases):
        row = {"condition": su.conditions[c].name} if su.multipoint else {}
        row.update(
            {
                "failure": str(case),
                "xacai": float(get(AS_SIZED)[j]),
                "max_xacai": float(get(MAX_RESIZED)[j]),
                "potentially_controllable": bool(get(V.SIZABLE)[j] > 0.5),
                "status": status[j],
                "K": dict(zip(names, K[j].tolist())),
                "K_max_of_case": float(K[j].max()),
                "rank_margin": float(get(MARGIN)[j]),
                "rank_full": bool(get(FULL)[j] > 0.5),
                "controllable": bool(get(CONTROLLABLE)[j] > 0.5),
            }
        )
        rows.append(row)
    return rows


def _driver_pairs(prob, su) -> dict:
    """Per effector: the (condition, failure case) that sets its K_max, or None (K_max = 1)."""
    conds = np.asarray(prob.get_val(V.DRIVING_CONDITION)).astype(int)
    cases = np.asarray(prob.get_val(V.DRIVING_CASE)).astype(int)
    return {
        n: None if j < 0 else {"condition": su.conditions[c].name, "failure": str(su.cases[j])}
        for n, c, j in zip(su.vehicle.names, conds, cases)
    }


def _collect(prob, su, converged, count, residuals, history, elapsed, solver) -> MdaoResult:
    from ftsizing.mdao.boxes.kmax import DRIVER

    names = su.vehicle.names
    values, units = {}, {}
    outputs = prob.model.list_outputs(out_stream=None, prom_name=True, units=True, return_format="dict")
    for meta in outputs.values():
        values[meta["prom_name"]] = np.asarray(meta["val"]).tolist()
        units[meta["prom_name"]] = meta.get("units")
    kmax = np.asarray(prob.get_val(V.K_MAX))
    pairs = [su.pair_name(c, j) for c in range(len(su.conditions)) for j in range(su.p)]
    drivers = [None if d < 0 else pairs[round(d)] for d in prob.get_val(DRIVER)]
    rows = [r for c in range(len(su.conditions)) for r in _case_rows(prob, su, c)]
    meta = {
        "scenario": su.study.name,
        "vehicle": su.vehicle.name,
        "alpha": su.alpha,
        "rho_ref": float(prob.get_val(su.var(V.RHO_REF, 0))[0]),
    }
    columns = CASE_COLUMNS
    if su.multipoint:
        meta["rho_ref"] = {
            cd.name: float(prob.get_val(su.var(V.RHO_REF, c))[0]) for c, cd in enumerate(su.conditions)
        }
        columns = [("condition", "condition", "{}"), *CASE_COLUMNS]
    first = history[0] if history else {}
    return MdaoResult(
        setup=su,
        converged=converged,
        iterations=count,
        residuals=residuals,
        history=history,
        K_max=dict(zip(names, kmax.tolist())),
        drivers=dict(zip(names, drivers)),
        MTOW=float(prob.get_val(V.MTOW)[0]),
        first_pass=first,
        values=values,
        cases=ResultTable(rows, meta, columns, csv_columns=MDAO_CASES_CSV, effectors=names),
        vehicle=converged_vehicle(prob, su),
        solve_time=elapsed,
        solver=solver,
        units=units,
        keys=output_keys(prob),
        driver_pairs=_driver_pairs(prob, su),
        met=int(prob.get_val(V.MET)[0]),
        unmet=int(prob.get_val(V.UNMET)[0]),
        point_vehicles={cd.name: converged_vehicle(prob, su, c) for c, cd in enumerate(su.conditions)},
    )


def _pass(h: dict) -> dict:
    """One Gauss-Seidel pass in the files' key names."""
    return {"MTOW_kg": h.get("MTOW"), "kmax": h.get("K_max")}


#: Row names of the 6-row effectiveness matrices and of the nominal effort.
AXES = ("X", "Y", "Z", "L", "M", "N")


def output_keys(prob) -> dict:
    """Promoted output name -> the key tags it was declared with (``add_output(tags=...)``).

    Only the tags of :mod:`ftsizing.mdao.variables` that say what an array's entries
    are (``BY_CASE``, ``BY_AXIS``, ``BY_EFFECTOR``, ``by_group(name)``).
    """
    meta = prob.model.get_io_metadata(iotypes="output", metadata_keys=["tags"], get_remote=True)
    out = {}
    for m in meta.values():
        tags = sorted(t for t in m["tags"] if t in V.KEY_TAGS or V.group_of_tags([t]))
        out[m["prom_name"]] = tags
    return out


def _keyed(a: np.ndarray, tags, su: MdaoSetup):
    """(what the entries are keyed by, the value keyed by names) of one output array.

    ``tags``: the output's key tags (:func:`output_keys`); an array without any is
    keyed by entry number.
    """
    effectors, cases = list(su.vehicle.names), su.case_names
    if a.size == 1:
        return None, a.reshape(-1)[0]
    rows = {V.BY_CASE: ("case", cases), V.BY_AXIS: ("axis", AXES)}
    row = next((rows[t] for t in rows if t in tags), None)
    if row is not None and a.ndim == 2 and V.BY_EFFECTOR in tags:
        what, names = row
        return f"{what}×effector", {r: dict(zip(effectors, v)) for r, v in zip(names, a.tolist())}
    flat = a.reshape(-1).tolist()
    if row is not None:
        return row[0], dict(zip(row[1], flat))
    if V.BY_EFFECTOR in tags:
        return "effector", dict(zip(effectors, flat))
    group = V.group_of_tags(tags)
    if group is not None:
        f = next(f for f in su.layout.groups if f.name == group)
        return f"effector_group:{group}", {effectors[c]: v for c, v in zip(f.columns, flat)}
    return "entry", {str(i + 1): v for i, v in enumerate(flat)}


def named_values(values: dict, units: dict, su: MdaoSetup, keys: dict | None = None) -> dict:
    """Every output by FAST-OAD name: ``{units, keys, value}``, arrays keyed by the names
    of their entries (effector, case, axis, member of an effector group) as their tags say
    (``keys``: :func:`output_keys`)."""
    keys = keys or {}
    out = {}
    for name, v in values.items():
        what, value = _keyed(np.asarray(v, dtype=object), keys.get(name, ()), su)
        unit = units.get(name)
        out[name] = {
            "units": None if unit in (None, "n/a") else unit,
            "keys": what,
            "value": to_jsonable(value),
        }
    return out


def converged_vehicle(prob, su, c: int = 0):
    """The vehicle of the final design's initial sizing (effectiveness, limits, u0, MTOW),
    at condition ``c`` (its axes and speed; :func:`~ftsizing.mdao._base.point_vehicle`)."""
    return vehicle_from_arrays(
        point_vehicle(su.vehicle, su.conditions[c]),
        prob.get_val(su.var(V.BL, c)),
        prob.get_val(su.var(V.BNL, c)),
        prob.get_val(su.var(V.LOWER, c)),
        prob.get_val(su.var(V.UPPER, c)),
        prob.get_val(su.var(V.U0, c)),
        mass=prob.get_val(V.MTOW),
    )


def converged_study(result: MdaoResult, condition: str | None = None):
    """The scenario's study with its MDAO vehicle replaced by the converged one.

    Running :func:`ftsizing.size` on it sizes the converged design
    standalone (the consistency check of the loop). ``condition``: the converged
    vehicle flown at that condition (default the first), and the study without
    ``conditions:`` so that :func:`ftsizing.size` sizes that one point.
    """
    from dataclasses import replace

    study = result.setup.study
    vehicles = dict(study.vehicles)
    key = next(k for k, v in vehicles.items() if v is result.setup.vehicle)
    if condition is None:
        vehicles[key] = result.vehicle
        return replace(study, vehicles=vehicles)
    if condition not in result.point_vehicles:
        raise InputError(
            f"unknown condition {condition!r}; the loop has {list(result.point_vehicles)}", field="condition"
        )
    vehicles[key] = result.point_vehicles[condition]
    return replace(study, vehicles=vehicles, conditions=())
