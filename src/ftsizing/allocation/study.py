"""Speed sweeps of the allocation evaluation: ``evaluate_allocators(study)``.

A scenario's ``evaluation:`` section (``scenarios/paper_lpc_envelope.yaml``)::

    vehicle: nasa_lpc
    failures:                       # loss-of-effectiveness sets; nominal is always run
      - {case: "n1:loss, aileron_left:loss", label: n1+aL}
    evaluation:
      speeds_m_s: table             # or a list (interpolated)
      axes: [longitudinal, lateral] # or full (6-D)
      allocators: [pseudoinverse, direct_allocation, ...]
      allocator_options: {weighted_pseudoinverse: {weights: vehicle}}
      limits: guam                  # optional: another limit set of the model
      coverage: {methods: [paper, exact], candidates: 2000, directions: 500, rtol_v: 1.0e-5}
      effort: {samples: 500}
      timing: {solves: 50}
      workers: 1

``weights: vehicle`` takes the model's ``allocation_weights`` for the axis set.
With faults the allocator is given the faulted effectiveness ``B_f = B Λ`` (the
paper's eq 4, "accurate fault information") and its coverage is measured on
the faulted Φ.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ftsizing.allocation import available_allocators, get_allocator
from ftsizing.allocation.attainable import Zonotope, axis_rows
from ftsizing.allocation.evaluation import control_effort, coverage_details, sample_uniform, solve_times
from ftsizing.io.errors import InputError
from ftsizing.io.output_schemas import RESULTS_CSV
from ftsizing.io.results import ResultTable
from ftsizing.model.scenario import Scenario, load_scenario
from ftsizing.model.sections import EvaluationSpec

__all__ = [
    "EvaluationConfig",
    "distinct_directions",
    "evaluate_allocators",
    "load_evaluation",
    "rotor_stop",
    "rotor_stop_note",
    "summarize",
]


@dataclass(frozen=True)
class EvaluationConfig:
    """A validated evaluation: vehicle, speeds, cases (label, H), allocators, settings."""

    name: str
    vehicle: Any
    speeds: tuple[float, ...]
    cases: tuple[tuple[str, np.ndarray], ...]
    axes: tuple[str, ...]
    allocators: tuple[str, ...]
    options: dict
    settings: EvaluationSpec
    source: str | None = None


def _case_label(entry) -> str:
    return entry.label or str(entry.case)


def load_evaluation(study) -> EvaluationConfig:
    """An :class:`EvaluationConfig` from a loaded scenario (or its name or path)."""
    if isinstance(study, EvaluationConfig):
        return study
    if isinstance(study, (str, Path)):
        study = load_scenario(study)
    study.require("evaluate")
    src, cfg = study.source, study.evaluation
    veh = study.vehicle
    if cfg.limits is not None:
        if not hasattr(veh, "with_limits"):
            raise InputError("limits needs a speed-scheduled vehicle", source=src, field="evaluation.limits")
        try:
            veh = veh.with_limits(cfg.limits)
        except InputError as exc:
            raise InputError(exc.reason, source=src, field="evaluation.limits") from None
    speeds = _speeds(veh, cfg.speeds_m_s, src)
    names = cfg.allocators or available_allocators()
    for i, n in enumerate(names):
        try:
            get_allocator(n)
        except InputError as exc:
            raise InputError(exc.reason, source=src, field=f"evaluation.allocators[{i}]") from None
    for n, opts in cfg.allocator_options.items():
        if n not in names:
            raise InputError(
                f"options for {n!r}, which is not among the allocators {names}",
                source=src,
                field="evaluation.allocator_options",
            )
        try:
            get_allocator(n).check_options(opts)
        except InputError as exc:
            raise InputError(exc.reason, source=src, field=f"evaluation.allocator_options.{n}") from None
    cases = [("nominal", np.ones(veh.m))]
    for e in study.entries:
        bad = [f for f in e.case.failures if f.mode != "loss"]
        if bad:
            raise InputError(
                f"{e.case}: the evaluation models loss of effectiveness only (B_f = B Λ), not lock-in-place",
                source=src,
                field="failures",
            )
        cases.append((_case_label(e), e.case.H(veh)))
    _check_figures(cfg.figures, veh, [label for label, _ in cases], src)
    return EvaluationConfig(
        study.name,
        veh,
        tuple(speeds),
        tuple(cases),
        tuple(cfg.axes),
        tuple(names),
        dict(cfg.allocator_options),
        cfg,
        src,
    )


def _check_figures(figs, veh, labels: list[str], src) -> None:
    """Figure settings are checked on load, not after the sweep."""
    for key in ("hull_case", "effort_case"):
        label = getattr(figs, key)
        if label is not None and label not in labels:
            raise InputError(
                f"{label!r} is not a case of the scenario {labels}",
                source=src,
                field=f"evaluation.figures.{key}",
            )
    if figs.speeds_m_s:
        _speeds(veh, figs.speeds_m_s, src, field="evaluation.figures.speeds_m_s")


def _speeds(veh, spec, src, field: str = "evaluation.speeds_m_s") -> list[float]:
    table = getattr(veh, "speeds", None)
    if spec == "table":
        if table is None:
            return [float(veh.flight.u_b0)]
        return [float(s) for s in table]
    if table is not None:
        lo, hi = float(table[0]), float(table[-1])
        bad = [s for s in spec if not lo - 1e-3 <= s <= hi + 1e-3]
        if bad:
            raise InputError(f"speeds {bad} outside the table [{lo:g}, {hi:g}] m/s", source=src, field=field)
    return [float(s) for s in spec]


def _model(veh, speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """6-row effectiveness and increment limits at ``speed``."""
    if hasattr(veh, "effectiveness"):
        lo, hi = veh.increment_limits(speed)
        return veh.effectiveness(speed), lo, hi
    return veh.Bl_full, veh.lower, veh.upper


def _options(cfg: EvaluationConfig, name: str, axes: str) -> dict:
    opts = dict(cfg.options.get(name, {}))
    if isinstance(opts.get("weights"), str) and opts["weights"] == "vehicle":
        w = cfg.vehicle.allocation_weights(axes) if hasattr(cfg.vehicle, "allocation_weights") else None
        if w is None:
            raise InputError(
                f"{name}: weights: vehicle, but the model has no allocation_weights for {axes}",
                source=cfg.source,
                field="evaluation.allocator_options",
            )
        opts["weights"] = w
    return opts


def _task(cfg: EvaluationConfig, speed: float, case: int) -> list[dict]:
    """Every row of one (speed, case): both axis sets, every allocator."""

    label, H = cfg.cases[case]
    B6, lo, hi = _model(cfg.vehicle, speed)
    B6 = B6 * H
    st = cfg.settings
    rows = []
    for ai, axes in enumerate(cfg.axes):
        B = B6[axis_rows(axes)]
        Z = Zonotope(B, lo, hi)
        rng = np.random.default_rng([st.coverage.seed, case, round(speed * 1000), ai])
        # one seed per coverage method, the same for every allocator: all of them are
        # measured on the same samples, whatever their order in the scenario
        seeds = {
            mt: int(s)
            for mt, s in zip(st.coverage.methods, rng.integers(2**31, size=len(st.coverage.methods)))
        }
        C = sample_uniform(Z, st.effort.samples, rng) if Z.dim else np.zeros((0, B.shape[0]))
        live = (hi - lo > 0) & np.any(B != 0, axis=0)
        base = {
            "speed_m_s": speed,
            "axes": axes,
            "case": label,
            "dim": Z.dim,
            "degenerate": not Z.is_full_dimensional,
            "phi_measure": Z.measure,
            "vertices": len(Z.vertices) if Z.dim else 0,
            "trim_inside": bool(np.all(lo <= 0) and np.all(hi >= 0)),
            "live_effectors": int(live.sum()),
        }
        for name in cfg.allocators:
            opts = _options(cfg, name, axes)
            row = {**base, "allocator": name}
            for method in st.coverage.methods:
                r = coverage_details(
                    B,
                    lo,
                    hi,
                    name,
                    method,
                    options=opts,
                    rtol_v=st.coverage.rtol_v,
                    candidates=st.coverage.candidates,
                    directions=st.coverage.directions,
                    bisection_steps=st.coverage.bisection_steps,
                    seed=seeds[method],
                )
                row[f"coverage_{method}"] = r.fraction
                if method == "paper":
                    row["vertices_reproduced"] = r.vertices_reproduced
                    row["paper_commands"] = r.commands
                else:
                    row["coverage_exact_se"] = r.stderr
                    row["coverage_exact_method"] = r.method
            if len(C):
                row.update(
                    control_effort(B, lo, hi, name, C, options=opts, live=live, rtol_v=st.coverage.rtol_v)
                )
                row.pop("effort_by_effector", None)
                if st.timing.solves:
                    row.update(
                        solve_times(
                            B,
                            lo,
                            hi,
                            name,
                            C[: max(st.timing.solves, 1)],
                            options=opts,
                            solves=st.timing.solves,
                        )
                    )
            # every documented field, null where not computed (a method not asked for, no commands)
            rows.append({**dict.fromkeys(c.key for c in RESULTS_CSV), **row})
    return rows


def _run_task(args) -> list[dict]:
    return _task(*args)


COLUMNS = [
    ("speed_m_s", "V m/s", "{:.2f}"),
    ("axes", "axes", "{}"),
    ("case", "case", "{}"),
    ("allocator", "allocator", "{}"),
    ("dim", "dim", "{}"),
    ("coverage_paper", "cov paper", "{:.4f}"),
    ("coverage_exact", "cov exact", "{:.4f}"),
    ("coverage_exact_se", "se", "{:.4f}"),
    ("effort", "effort", "{:.3f}"),
    ("time_median_s", "t median s", "{:.2e}"),
]


def evaluate_allocators(
    study: Scenario | EvaluationConfig | str | Path, *, progress: bool = False, workers: int | None = None
) -> ResultTable:
    """Run a scenario's allocation evaluation over its speeds, cases, axes and allocators.

    Parameters
    ----------
    study : Scenario, EvaluationConfig, str or Path
        A loaded scenario (:func:`ftsizing.model.scenario.load_scenario`), or its name or path.
    progress : bool
        Show a tqdm progress bar over (speed, case) tasks.
    workers : int, optional
        Processes (default: the scenario's ``workers``); timings are per process.

    Returns
    -------
    ResultTable
        One row per (speed, case, axes, allocator): coverage (paper, exact,
        standard error), dimension of Φ, effort, timing; ``to_json()``/``to_csv()``.

    References
    ----------
    Asper & Woolsey 2025, the allocation paper, sections 4-5: coverage, effort and time of seven
    allocators over the NASA Lift+Cruise's transition envelope, nominal and with faults.

    Examples
    --------
    >>> import tempfile
    >>> from importlib.resources import files
    >>> from pathlib import Path
    >>> import yaml
    >>> import ftsizing as fts
    >>> spec = yaml.safe_load((files("ftsizing._scenarios") / "paper_lpc_envelope.yaml").read_text())
    >>> spec["failures"] = []  # nominal only, one speed, one allocator, few samples
    >>> del spec["evaluation"]["figures"]
    >>> spec["evaluation"].update(speeds_m_s=[30.8667], allocators=["pseudoinverse"], workers=1)
    >>> spec["evaluation"]["allocator_options"] = {}
    >>> spec["evaluation"].update(effort={"samples": 20}, timing={"solves": 2})
    >>> spec["evaluation"]["coverage"].update(candidates=50, directions=20)
    >>> path = Path(tempfile.mkdtemp()) / "lpc_one_speed.yaml"
    >>> _ = path.write_text(yaml.safe_dump(spec))
    >>> table = fts.evaluate_allocators(path)
    >>> sorted({(row["allocator"], row["axes"]) for row in table.rows})
    [('pseudoinverse', 'lateral'), ('pseudoinverse', 'longitudinal')]
    """
    cfg = load_evaluation(study)
    workers = workers or cfg.settings.workers
    tasks = [(cfg, s, c) for c in range(len(cfg.cases)) for s in cfg.speeds]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(tasks), desc=f"evaluate {cfg.name}", unit="condition", disable=None)
    results: list[list[dict]] = []
    if workers > 1:
        workers = min(workers, os.cpu_count() or 1, len(tasks))
        with ProcessPoolExecutor(max_workers=workers) as pool:
            for rows in pool.map(_run_task, tasks, chunksize=1):
                results.append(rows)
                if bar is not None:
                    bar.update()
    else:
        for t in tasks:
            results.append(_task(*t))
            if bar is not None:
                bar.update()
    if bar is not None:
        bar.close()
    rows = [r for rs in results for r in rs]
    meta = {
        "scenario": cfg.name,
        "vehicle": getattr(cfg.vehicle, "name", ""),
        "limits": getattr(cfg.vehicle, "limits", None),
        "source": cfg.source,
        "rtol_v": cfg.settings.coverage.rtol_v,
        "speeds_m_s": list(cfg.speeds),
        "cases": [c for c, _ in cfg.cases],
        "allocators": list(cfg.allocators),
        "axes": list(cfg.axes),
        "rotor_stop": rotor_stop(cfg.vehicle, cfg.axes),
    }
    return ResultTable(rows, meta=meta, columns=COLUMNS, csv_columns=RESULTS_CSV)


def distinct_directions(B, *, rtol: float = 1e-9) -> int:
    """Distinct directions among the non-zero columns of ``B``, a column and its negative
    counted once (twin surfaces act alike; antisymmetric ailerons along one line)."""
    B = np.asarray(B, dtype=float)
    norms = np.linalg.norm(B, axis=0)
    dirs = []
    for j in np.flatnonzero(norms > 0):
        d = B[:, j] / norms[j]
        d = d * np.sign(d[np.flatnonzero(np.abs(d) > rtol)[0]])
        if not any(np.allclose(d, e, atol=1e-6) for e in dirs):
            dirs.append(d)
    return len(dirs)


def rotor_stop(vehicle, axes=("longitudinal", "lateral")) -> dict | None:
    """Where a speed-scheduled model stops rotors (NASA LPC's lift rotors from 48.87 m/s).

    Returns None for a model with no stopped rotor, else the first table speed at which
    rotors are parked (trim 0, no effect: increment limits [0, 0]), their names, and per
    axis set the dimension of Φ and the distinct directions of the live columns there:
    no more directions than dimensions leaves an allocator no choice but how twin columns
    share a command, so every allocator that solves B u = v reproduces (nearly) all of Φ:
    the coverage jump to ≈ 100 % of the allocation paper's Fig. 5 (the pseudo-inverse's
    even split loses a little where twins' ranges differ: 98.7 % longitudinal at 60 m/s).
    """
    speeds = getattr(vehicle, "speeds", None)
    if speeds is None or not hasattr(vehicle, "parked"):
        return None
    for s in speeds:
        park = vehicle.parked(float(s))
        if park.any():
            B6, lo, hi = _model(vehicle, float(s))
            live = (hi - lo > 0) & np.any(B6 != 0, axis=0)
            sets = {}
            for a in axes:
                B = B6[axis_rows(a)][:, live]
                sets[a] = {
                    "dim": int(np.linalg.matrix_rank(B)) if B.size else 0,
                    "directions": distinct_directions(B),
                }
            return {
                "speed_m_s": float(s),
                "rotors": [n for n, p in zip(vehicle.names, park) if p],
                "live": [n for n, ok in zip(vehicle.names, live) if ok],
                "axes": sets,
            }
    return None


def summarize(table: ResultTable, *, full: float = 0.999) -> ResultTable:
    """Per (axes, case, allocator): least and mean coverage over speed, speeds below ``full``."""
    groups: dict[tuple, list[dict]] = {}
    for r in table.rows:
        groups.setdefault((r["axes"], r["case"], r["allocator"]), []).append(r)
    out = []
    for (axes, case, name), rs in groups.items():
        row = {"axes": axes, "case": case, "allocator": name}
        for m in ("paper", "exact"):
            vals = np.array(
                [np.nan if r.get(f"coverage_{m}") is None else r[f"coverage_{m}"] for r in rs], dtype=float
            )
            if np.all(np.isnan(vals)):
                continue
            row[f"min_{m}"] = float(np.nanmin(vals))
            row[f"mean_{m}"] = float(np.nanmean(vals))
            below = [r["speed_m_s"] for r, x in zip(rs, vals) if x < full]
            row[f"below_{m}"] = _ranges(below, [r["speed_m_s"] for r in rs])
        row["effort"] = _nan_stat(np.nanmean, [r.get("effort") for r in rs])
        row["time_median_s"] = _nan_stat(np.nanmedian, [r.get("time_median_s") for r in rs])
        out.append(row)
    cols = [
        ("axes", "axes", "{}"),
        ("case", "case", "{}"),
        ("allocator", "allocator", "{}"),
        ("min_paper", "min paper", "{:.3f}"),
        ("mean_paper", "mean paper", "{:.3f}"),
        ("min_exact", "min exact", "{:.3f}"),
        ("mean_exact", "mean exact", "{:.3f}"),
        ("below_exact", "exact < 99.9 % at (m/s)", "{}"),
        ("effort", "effort", "{:.3f}"),
        ("time_median_s", "t median s", "{:.1e}"),
    ]
    return ResultTable(out, meta=table.meta, columns=cols)


def _nan_stat(stat, values) -> float:
    """``stat`` over the values computed (None: not computed); NaN when there is none."""
    x = np.array([np.nan if v is None else v for v in values], dtype=float)
    return float(stat(x)) if np.isfinite(x).any() else float("nan")


def _ranges(values: Sequence[float], grid: Sequence[float]) -> str:
    """Compact text of the grid points in ``values``: '0-23.1, 51.4'."""
    if not values:
        return "none"
    sel = set(values)
    parts, run = [], []
    for g in grid:
        if g in sel:
            run.append(g)
        elif run:
            parts.append(run)
            run = []
    if run:
        parts.append(run)
    return ", ".join(f"{p[0]:.1f}" if len(p) == 1 else f"{p[0]:.1f}-{p[-1]:.1f}" for p in parts)


def rotor_stop_note(stop: dict) -> str:
    """Why coverage jumps where the model stops rotors (``meta['rotor_stop']`` of the table)."""
    rotors = stop["rotors"]
    who = f"{rotors[0]}–{rotors[-1]}" if len(rotors) > 2 else " and ".join(rotors)
    sets = stop.get("axes") or {}
    plain = [a for a, d in sets.items() if d["directions"] <= d["dim"]]
    text = (
        f"From {stop['speed_m_s']:.2f} m/s the model stops rotors {who} (no effect, limits [0, 0]); "
        f"{', '.join(stop.get('live') or [])} are left."
    )
    if plain:
        text += (
            f"\n{' and '.join(plain)}: they act along no more distinct directions than Φ has "
            "dimensions (twin surfaces alike), so the only choice left to an allocator is how "
            "twins share a command, and every allocator covers ≈ 100 %."
        )
    flat = [a for a, d in sets.items() if d["dim"] < (3 if a in ("longitudinal", "lateral") else 6)]
    if flat:
        text += f" Φ is flat there ({', '.join(flat)}): an area ratio."
    return text
