"""Design of experiments over the fault-tolerant sizing loop (``om.DOEDriver``).

A scenario's ``doe:`` section names the design variables (FAST-OAD inputs of
:class:`~ftsizing.mdao.FaultTolerantSizing`), their ranges and the generator::

    doe:
      generator: full_factorial        # or lhs (Latin hypercube)
      levels: 3                        # full factorial: levels per variable
      samples: 8                       # lhs: number of cases
      seed: 0                          # lhs: random seed
      design_variables:
        - {name: data:geometry:vtol:rotor:y_arm, lower: 0.25, upper: 0.45, units: m}
        - {name: data:propulsion:vtol:thrust_to_weight, lower: 1.1, upper: 1.5}
      responses: [data:weight:aircraft:MTOW, data:sizing:K_max]

Every case runs the loop to convergence; the driver records the design
variables and responses with ``om.SqliteRecorder``. Under MPI (``mpirun -n N``)
the cases are spread over the ranks with OpenMDAO's own parallel DOE
(``run_parallel=True``, one process per model): each rank records its share in
``cases.sql_<rank>`` and :func:`read_cases` puts them back in generator order,
so a parallel run gives the serial run's cases.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import openmdao.api as om
from openmdao.utils.mpi import MPI
from openmdao.vectors.default_vector import DefaultVector

from ftsizing.io.errors import InputError
from ftsizing.io.results import ResultTable
from ftsizing.mdao.run import _resolve, build_problem
from ftsizing.model.sections import DoeSpec

__all__ = ["DoeResult", "check_doe", "doe_spec", "read_cases", "run_doe"]


def doe_spec(study) -> DoeSpec:
    """The study's ``doe:`` section (typed when the scenario loaded)."""
    study.require("doe")
    return study.doe


def _generator(spec: DoeSpec):
    if spec.generator == "full_factorial":
        return om.FullFactorialGenerator(levels=spec.levels)
    return om.LatinHypercubeGenerator(samples=spec.samples, seed=spec.seed)


class _OneProcessPerModel(DefaultVector):
    """Marks the serial vector as acceptable to ``Problem.setup`` under MPI.

    With ``procs_per_model=1`` every model runs on a communicator of one process,
    so OpenMDAO never instantiates a distributed vector; it still asks for a
    distributed vector class when the problem communicator has several ranks.
    PETScVector is used when petsc4py is installed; otherwise this class stands in.
    """

    distributed = True


def _vector_class():
    try:
        from openmdao.vectors.petsc_vector import PETScVector
    except ImportError:  # petsc4py is not installed (it is not needed with one process per model)
        return _OneProcessPerModel
    return PETScVector


@dataclass
class DoeResult:
    """Result of :func:`run_doe` (complete on rank 0; other ranks get their share).

    Attributes
    ----------
    spec : DoeSpec
    cases : ResultTable
        One row per case in generator order: ``index``, the design variables,
        the responses (arrays spread into ``<name>[i]`` columns).
    files : list of Path
        The case recordings (one per rank under MPI).
    ranks : int
        Processes that ran cases.
    wall_time : float
        s, for the whole DOE on this rank.
    """

    spec: DoeSpec
    cases: ResultTable
    files: list
    ranks: int
    wall_time: float


def _check_names(prob, spec: DoeSpec, source):
    model = prob.model
    known_in = {m["prom_name"] for m in model.get_io_metadata(iotypes="input").values()}
    known_out = {m["prom_name"] for m in model.get_io_metadata(iotypes="output").values()}
    for i, v in enumerate(spec.design_variables):
        if v.name not in known_in or v.name in known_out:
            raise InputError(f"{v.name!r} is not an input of the loop (fastoad gen_inputs lists "
                             "them)", source=source, field=f"doe.design_variables[{i}].name")
    for i, r in enumerate(spec.responses):
        if r not in known_out:
            raise InputError(f"{r!r} is not an output of the loop", source=source,
                             field=f"doe.responses[{i}]")


def _check_units(spec: DoeSpec, source) -> None:
    """Units OpenMDAO knows (``parsec`` is not one), before any problem is built."""
    from openmdao.utils.units import valid_units

    for i, v in enumerate(spec.design_variables):
        if v.units is not None and not valid_units(v.units):
            raise InputError(f"unknown units {v.units!r}; expected units OpenMDAO knows "
                             "(m, kg, N, deg, ...)", source=source,
                             field=f"doe.design_variables[{i}].units")


def _check_compatible(prob, spec: DoeSpec, source) -> None:
    """Each design variable's units convert to the units of the loop's input."""
    from openmdao.utils.units import is_compatible

    meta = {m["prom_name"]: m.get("units") for m in
            prob.model.get_io_metadata(iotypes="input", metadata_keys=["units"]).values()}
    for i, v in enumerate(spec.design_variables):
        have = meta.get(v.name)
        if v.units is not None and (have is None or not is_compatible(v.units, have)):
            raise InputError(f"units {v.units!r} do not convert to the loop's {have or 'unitless'} "
                             f"for {v.name}", source=source, field=f"doe.design_variables[{i}].units")


def check_doe(scenario) -> None:
    """Refuse, before any folder or recording exists, a ``doe:`` section the loop cannot run:
    units OpenMDAO does not know or that do not convert, names that are not the loop's."""
    su = _resolve(scenario)
    spec = doe_spec(su.study)
    _check_units(spec, su.study.source)
    prob = build_problem(su)
    prob.setup(distributed_vector_class=_vector_class())  # as run_doe, also under mpirun
    _check_names(prob, spec, su.study.source)
    _check_compatible(prob, spec, su.study.source)
    prob.cleanup()


def run_doe(scenario, out_dir: str | Path, *, parallel: bool | None = None) -> DoeResult:
    """Run the ``doe:`` section of a scenario; record into ``out_dir/cases.sql``.

    Parameters
    ----------
    scenario : str, Path, Study or MdaoSetup
    out_dir : path
        Existing folder for the recording(s).
    parallel : bool, optional
        Spread the cases over the MPI ranks (default: when running under MPI
        with more than one rank).
    """
    su = _resolve(scenario)
    spec = doe_spec(su.study)
    comm_size = MPI.COMM_WORLD.size if MPI is not None else 1
    parallel = comm_size > 1 if parallel is None else parallel
    _check_units(spec, su.study.source)
    prob = build_problem(su)
    for v in spec.design_variables:
        prob.model.add_design_var(v.name, lower=v.lower, upper=v.upper, units=v.units)
    prob.driver = om.DOEDriver(_generator(spec), run_parallel=parallel, procs_per_model=1)
    prob.driver.recording_options["includes"] = list(spec.responses)
    path = Path(out_dir).resolve() / "cases.sql"
    prob.driver.add_recorder(om.SqliteRecorder(str(path)))
    prob.setup(distributed_vector_class=_vector_class())
    _check_names(prob, spec, su.study.source)
    t0 = time.perf_counter()
    prob.run_driver()
    elapsed = time.perf_counter() - t0
    prob.cleanup()
    ranks = comm_size if parallel else 1
    if parallel:
        MPI.COMM_WORLD.barrier()
    files = [Path(f"{path}_{r}") for r in range(ranks)] if parallel and comm_size > 1 else [path]
    rows = read_cases(files, spec, ranks=ranks, meta=Path(f"{path}_meta") if len(files) > 1 else None)
    table = ResultTable(rows, {"scenario": su.study.name, "generator": spec.generator,
                               "cases": len(rows), "ranks": ranks,
                               # the order of every per-effector array (K_max) in the rows
                               "effectors": list(su.vehicle.names),
                               "effector_labels": list(su.vehicle.labels)}, _columns(spec, rows))
    return DoeResult(spec, table, files, ranks, elapsed)


def read_cases(files, spec: DoeSpec, *, ranks: int = 1, meta=None) -> list[dict]:
    """Driver cases of the recording(s), in generator order.

    Under parallel DOE rank r runs the generator's cases r, r + N, r + 2N, ...,
    so the j-th case recorded by rank r is case j·N + r.
    """
    rows = []
    for r, f in enumerate(files):
        reader = om.CaseReader(str(f), metadata_filename=None if meta is None else str(meta))
        for j, case in enumerate(reader.get_cases("driver", recurse=False)):
            row = {"index": j * ranks + r if len(files) > 1 else j}
            for v in spec.design_variables:
                row[v.name] = float(np.asarray(case.get_val(v.name, units=v.units)).reshape(-1)[0])
            for name in spec.responses:
                val = np.asarray(case.outputs[name]).reshape(-1)
                row[name] = float(val[0]) if val.size == 1 else val.tolist()
                if val.size > 1:
                    row[f"max {name}"] = float(val.max())
            rows.append(row)
    return sorted(rows, key=lambda row: row["index"])


def _columns(spec: DoeSpec, rows):
    cols = [("index", "case", "{}")]
    cols += [(v.name, v.name.split(":")[-2] + ":" + v.name.split(":")[-1], "{:.4g}")
             for v in spec.design_variables]
    for name in spec.responses:
        array = bool(rows) and isinstance(rows[0][name], list)
        key = f"max {name}" if array else name
        cols.append((key, ("max " if array else "") + name.split(":")[-1], "{:.4f}"))
    return cols
