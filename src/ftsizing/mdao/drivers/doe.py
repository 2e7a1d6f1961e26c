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
      responses: [data:weight:mtow, data:sizing:K_max]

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
from openmdao.drivers.doe_generators import DOEGenerator
from openmdao.utils.mpi import MPI
from openmdao.vectors.default_vector import DefaultVector

from ftsizing.io.errors import InputError
from ftsizing.io.results import ResultTable
from ftsizing.mdao import openmdao_core as om
from ftsizing.mdao.design import MdaoSetup
from ftsizing.mdao.drivers.run import as_mdao_setup, build_problem
from ftsizing.mdao.variables import MET
from ftsizing.model.sections import DoeSpec

__all__ = [
    "DoeResult",
    "LatinHypercube",
    "PreparedDoe",
    "check_doe",
    "doe_csv_text",
    "doe_rows",
    "doe_spec",
    "prepare_doe",
    "read_cases",
    "run_doe",
    "run_prepared",
]


def doe_spec(study) -> DoeSpec:
    """The study's ``doe:`` section (typed when the scenario loaded).

    Every DOE also records ``data:sizing:met_cases``, the (condition, failure) pairs the
    loop sized at that point: where it is 0 the point is not fault tolerant, and its
    K_max = 1 is the initial sizing, not a result.
    """
    study.require("doe")
    spec = study.doe
    if MET in spec.responses:
        return spec
    return spec.model_copy(update={"responses": [*spec.responses, MET]})


def _generator(spec: DoeSpec):
    if spec.generator == "full_factorial":
        return om.FullFactorialGenerator(levels=spec.levels)
    return LatinHypercube(samples=spec.samples, seed=spec.seed)


class LatinHypercube(DOEGenerator):
    """The cases of ``om.LatinHypercubeGenerator(samples, seed)`` (no criterion), without pyDOE3.

    OpenMDAO's generator imports pyDOE3, and scipy.stats with it, for pyDOE3's
    classic Latin hypercube: a quarter of a second of every DOE's start-up
    (docs/performance.md, "The fixed cost of a run"). The design is the same one, drawn
    in the same order: with ``rs = numpy.random.RandomState(seed)`` (what pyDOE3 makes of
    OpenMDAO's integer seed), ``u = rs.rand(samples, n)``, and column j of the design is

        h_ij = a_i + u_ij (b_i - a_i),  a_i = i / samples,  b_i = (i + 1) / samples,

    its rows permuted by ``rs.permutation(samples)``, one permutation per column;
    a variable then takes ``lower + h (upper - lower)``. OpenMDAO also seeds numpy's
    global generator (``np.random.seed(seed)``), and so does this one. A test
    compares the cases with OpenMDAO's generator.
    """

    def __init__(self, samples: int | None = None, seed: int | None = None):
        super().__init__()
        self.samples, self.seed = samples, seed

    def design(self, n: int, samples: int) -> np.ndarray:
        """The (samples, n) design in [0, 1), one stratum of each column per row."""
        rs = np.random.RandomState(self.seed) if self.seed is not None else np.random.default_rng()
        u = rs.rand(samples, n) if isinstance(rs, np.random.RandomState) else rs.random((samples, n))
        cut = np.linspace(0, 1, samples + 1)
        a, b = cut[:samples], cut[1 : samples + 1]
        h = np.empty_like(u)
        for j in range(n):
            h[:, j] = (u[:, j] * (b - a) + a)[rs.permutation(samples)]
        return h

    def __call__(self, design_vars, model=None):
        if self.seed is not None:
            np.random.seed(self.seed)  # noqa: NPY002 (as OpenMDAO's generator does)
        size = sum(meta["size"] for meta in design_vars.values())
        for row in self.design(size, size if self.samples is None else self.samples):
            case, col = [], 0
            for name, meta in design_vars.items():
                n = meta["size"]
                lower, upper = meta["lower"], meta["upper"]
                lower = lower if isinstance(lower, np.ndarray) else lower * np.ones(n)
                upper = upper if isinstance(upper, np.ndarray) else upper * np.ones(n)
                case.append((name, lower + row[col : col + n] * (upper - lower)))
                col += n
            yield case


def case_count(spec: DoeSpec) -> int:
    """Cases the generator gives: levels ** variables (full factorial) or samples (lhs)."""
    if spec.generator == "full_factorial":
        return int(spec.levels) ** len(spec.design_variables)
    return int(spec.samples)


class _Progress(DOEGenerator):
    """The scenario's generator, with a tqdm bar that ticks as each case finishes.

    The driver asks for case i + 1 when case i has run, so the tick comes then; the
    bar is drawn on stderr only when it is a terminal (``disable=None``).
    """

    def __init__(self, inner, total: int, desc: str):
        super().__init__()
        self.inner, self.total, self.desc = inner, total, desc

    def __call__(self, design_vars, model=None):
        from tqdm import tqdm

        with tqdm(total=self.total, desc=self.desc, unit="case", leave=False, disable=None) as bar:
            for k, case in enumerate(self.inner(design_vars, model)):
                if k:
                    bar.update(1)
                yield case
            bar.update(1)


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
            raise InputError(
                f"{v.name!r} is not an input of the loop (fastoad gen_inputs lists them)",
                source=source,
                field=f"doe.design_variables[{i}].name",
            )
    for i, r in enumerate(spec.responses):
        if r not in known_out:
            raise InputError(
                f"{r!r} is not an output of the loop", source=source, field=f"doe.responses[{i}]"
            )


def _check_units(spec: DoeSpec, source) -> None:
    """Units OpenMDAO knows (``parsec`` is not one), before any problem is built."""
    from openmdao.utils.units import valid_units

    for i, v in enumerate(spec.design_variables):
        if v.units is not None and not valid_units(v.units):
            raise InputError(
                f"unknown units {v.units!r}; expected units OpenMDAO knows (m, kg, N, deg, ...)",
                source=source,
                field=f"doe.design_variables[{i}].units",
            )


def _check_compatible(prob, spec: DoeSpec, source) -> None:
    """Each design variable's units convert to the units of the loop's input."""
    from openmdao.utils.units import is_compatible

    meta = {
        m["prom_name"]: m.get("units")
        for m in prob.model.get_io_metadata(iotypes="input", metadata_keys=["units"]).values()
    }
    for i, v in enumerate(spec.design_variables):
        have = meta.get(v.name)
        if v.units is not None and (have is None or not is_compatible(v.units, have)):
            raise InputError(
                f"units {v.units!r} do not convert to the loop's {have or 'unitless'} for {v.name}",
                source=source,
                field=f"doe.design_variables[{i}].units",
            )


@dataclass
class PreparedDoe:
    """A DOE set up and checked, not yet run (:func:`prepare_doe`; :func:`run_prepared` runs it).

    Attributes
    ----------
    setup : MdaoSetup
    spec : DoeSpec
        The ``doe:`` section, with ``data:sizing:met_cases`` among the responses.
    problem : om.Problem
        The loop with the DOE driver, after ``setup()``: set up once, checked, then run.
    parallel : bool
        The cases are spread over the MPI ranks.
    comm_size : int
        Processes of the MPI job (1 outside MPI).
    reports : bool
        OpenMDAO's reports asked for: the recording then also holds the model's
        viewer data (what ``openmdao n2 cases.sql`` draws), a report as well.
    """

    setup: MdaoSetup
    spec: DoeSpec
    problem: om.Problem
    parallel: bool
    comm_size: int
    reports: bool = False


def prepare_doe(
    scenario, *, parallel: bool | None = None, progress: bool = False, reports: bool = False
) -> PreparedDoe:
    """Set up a scenario's DOE once and check it, before any folder or recording exists.

    Refuses (:class:`~ftsizing.io.errors.InputError`) units OpenMDAO does not know or
    that do not convert, and names that are not the loop's. The problem it returns is
    the one :func:`run_prepared` runs: a DOE is set up once per process (per rank under
    MPI), not once to check it and again to run it.

    Parameters
    ----------
    scenario : str, Path, Scenario or MdaoSetup
    parallel : bool, optional
        Spread the cases over the MPI ranks (default: when running under MPI
        with more than one rank).
    progress : bool
        A bar per case on stderr (serial runs only, and only on a terminal).
    reports : bool
        Write OpenMDAO's reports (:func:`~ftsizing.mdao.drivers.reports.new_problem`),
        and the model's viewer data into the recording (:func:`run_prepared`).
    """
    su = as_mdao_setup(scenario)
    spec = doe_spec(su.study)
    comm_size = MPI.COMM_WORLD.size if MPI is not None else 1
    parallel = comm_size > 1 if parallel is None else parallel
    _check_units(spec, su.study.source)
    prob = build_problem(su, reports=reports)
    for v in spec.design_variables:
        prob.model.add_design_var(v.name, lower=v.lower, upper=v.upper, units=v.units)
    generator = _generator(spec)
    if progress and not parallel:
        generator = _Progress(generator, case_count(spec), f"doe {su.study.name}")
    prob.driver = om.DOEDriver(generator, run_parallel=parallel, procs_per_model=1)
    prob.driver.recording_options["includes"] = list(spec.responses)
    prob.setup(distributed_vector_class=_vector_class())
    _check_names(prob, spec, su.study.source)
    _check_compatible(prob, spec, su.study.source)
    return PreparedDoe(su, spec, prob, parallel, comm_size, reports)


def check_doe(scenario) -> None:
    """Refuse, before any folder or recording exists, a ``doe:`` section the loop cannot run:
    units OpenMDAO does not know or that do not convert, names that are not the loop's."""
    prepare_doe(scenario).problem.cleanup()


def run_doe(
    scenario, out_dir: str | Path, *, parallel: bool | None = None, progress: bool = False
) -> DoeResult:
    """Run the ``doe:`` section of a scenario; record into ``out_dir/cases.sql``.

    Parameters
    ----------
    scenario : str, Path, Scenario or MdaoSetup
    out_dir : path
        Existing folder for the recording(s).
    parallel : bool, optional
        Spread the cases over the MPI ranks (default: when running under MPI
        with more than one rank).
    progress : bool
        A bar per case on stderr (serial runs only, and only on a terminal).
    """
    return run_prepared(prepare_doe(scenario, parallel=parallel, progress=progress), out_dir)


class CasesRecorder(om.SqliteRecorder):
    """OpenMDAO's ``SqliteRecorder`` without the systems' options and scaling factors.

    At the start of every run OpenMDAO records each system's options and scaling
    vectors; the check it makes first (``from openmdao.api import PETScVector``)
    imports all of OpenMDAO, its surrogate models and optimisers with SciPy's, in
    every process (every rank under ``mpirun``), and the options are pickled system
    by system. A DOE reads back its driver cases only (:func:`read_cases`); with
    ``--reports`` the full ``SqliteRecorder`` is used, viewer data and system options
    included (docs/performance.md, "The fixed cost of a run", has what it saves).
    """

    def record_metadata_system(self, system, run_number=None):
        """Record no system metadata (see the class)."""


def run_prepared(prepared: PreparedDoe, out_dir: str | Path) -> DoeResult:
    """Run a DOE that :func:`prepare_doe` set up; record into ``out_dir/cases.sql``.

    The recorder is added after ``setup()``: OpenMDAO sets recording up at the
    driver's first run (``final_setup``), so the folder may be made after the checks.
    It records the cases, and the model's viewer data (the N2 of the recording) only
    when the DOE was prepared with ``reports``: gathering them is a share of a short
    DOE's fixed cost, and the cases are the same either way.
    """
    su, spec, prob = prepared.setup, prepared.spec, prepared.problem
    parallel, comm_size = prepared.parallel, prepared.comm_size
    path = Path(out_dir).resolve() / "cases.sql"
    recorder = om.SqliteRecorder if prepared.reports else CasesRecorder
    prob.driver.add_recorder(recorder(str(path), record_viewer_data=prepared.reports))
    units = _units(prob, spec)
    t0 = time.perf_counter()
    prob.run_driver()
    elapsed = time.perf_counter() - t0
    prob.cleanup()
    ranks = comm_size if parallel else 1
    if parallel:
        MPI.COMM_WORLD.barrier()
    files = [Path(f"{path}_{r}") for r in range(ranks)] if parallel and comm_size > 1 else [path]
    rows = read_cases(files, spec, ranks=ranks, meta=Path(f"{path}_meta") if len(files) > 1 else None)
    _name_largest(rows, spec, list(su.vehicle.names))
    table = ResultTable(
        rows,
        {
            "scenario": su.study.name,
            "generator": spec.generator,
            "cases": len(rows),
            "ranks": ranks,
            # the order of every per-effector array (K_max) in the rows
            "effectors": list(su.vehicle.names),
            "effector_labels": list(su.vehicle.labels),
            "design_variables": [v.name for v in spec.design_variables],
            "responses": list(spec.responses),
            "units": units,
        },
        _columns(spec, rows, units),
    )
    return DoeResult(spec, table, files, ranks, elapsed)


def _units(prob, spec: DoeSpec) -> dict:
    """OpenMDAO units of the design variables (as the scenario gives them) and responses."""
    meta = {
        m["prom_name"]: m.get("units") for m in prob.model.get_io_metadata(metadata_keys=["units"]).values()
    }
    out = {v.name: v.units if v.units is not None else meta.get(v.name) for v in spec.design_variables}
    out.update({r: meta.get(r) for r in spec.responses})
    return out


def doe_rows(table: ResultTable) -> list[dict]:
    """The rows of ``doe.json``: a per-effector response keyed by effector, its largest entry
    under ``largest`` (named), every other value by FAST-OAD name."""
    effectors = list(table.meta.get("effectors") or [])
    out = []
    for row in table.rows:
        doc, largest = {}, {}
        for k, v in row.items():
            if k.startswith(("max ", "at max ")):
                continue
            if isinstance(v, list):
                named = (
                    dict(zip(effectors, v))
                    if len(v) == len(effectors)
                    else {str(i + 1): x for i, x in enumerate(v)}
                )
                doc[k] = named
                top = max(named, key=named.get) if named else None
                largest[k] = {"effector": top, "value": named.get(top)}
            else:
                doc[k] = v
        out.append({**doc, "largest": largest})
    return out


def doe_csv_text(table: ResultTable) -> str:
    """``doe.csv``: one value per column, units in the headers (``data:weight:mtow_kg``),
    a per-effector response as one column per effector plus ``_max`` and ``_max_effector``."""
    from ftsizing.io.results import csv_text
    from ftsizing.io.schema_types import Column, unit_suffix

    units = table.meta.get("units") or {}
    rows = doe_rows(table)
    cols = [Column("index", "index", "integer", "1", "case")]
    flat = []
    for r in rows:
        f = {"index": r["index"]}
        for k, v in r.items():
            if k in ("index", "largest"):
                continue
            if isinstance(v, dict):
                f.update({f"{k}_{n}": x for n, x in v.items()})
                f[f"{k}_max"] = r["largest"][k]["value"]
                f[f"{k}_max_effector"] = r["largest"][k]["effector"]
            else:
                f[f"{k}{unit_suffix(units.get(k))}"] = v
        flat.append(f)
    for key in flat[0] if flat else {}:
        if key != "index":
            cols.append(Column(key, key, "number", "1", ""))
    return csv_text(cols, flat)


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


def _name_largest(rows, spec: DoeSpec, effectors) -> None:
    """Add ``at max <name>``: the effector holding the largest entry of a per-effector response."""
    for row in rows:
        for name in spec.responses:
            v = row.get(name)
            if isinstance(v, list) and len(v) == len(effectors):
                row[f"at max {name}"] = effectors[int(np.argmax(v))]


def _columns(spec: DoeSpec, rows, units=None):
    """The console table's columns: short names with their units, ``at``: which effector."""
    units = units or {}

    def unit(name):
        return f" ({units[name]})" if units.get(name) else ""

    cols = [("index", "case", "{}")]
    cols += [
        (v.name, v.name.split(":")[-2] + ":" + v.name.split(":")[-1] + unit(v.name), "{:.4g}")
        for v in spec.design_variables
    ]
    for name in spec.responses:
        array = bool(rows) and isinstance(rows[0][name], list)
        key = f"max {name}" if array else name
        cols.append((key, ("max " if array else "") + name.split(":")[-1] + unit(name), "{:.4f}"))
        if array and f"at max {name}" in rows[0]:
            cols.append((f"at max {name}", "at", "{}"))
    return cols
