"""``ftsizing size``: fault-tolerant sizing of a scenario (sizing paper §VII.C).

Writes into a fresh run directory (``--out DIR``, which must not exist or be
empty unless ``--force``; by default ``ftsizing-runs/size-<scenario>-<time>``):

``kmax.csv``        K_max per (index, case, effector) with its driving scenario
``scenarios.csv``   every scenario's K, δ0' (SI), XACAI, objective, status
``sizing.json``     the whole study (``{"scenario", "rho_ref", "cases": [...]}``)
``figures/``        K_max bars (Fig. 4), ACAI vs XACAI (Fig. 5), K heat maps; PNG + SVG

``--json`` / ``--csv`` also write the JSON document / the scenario table to the
given files, refusing to replace an existing file without ``--force``.
"""

from __future__ import annotations

import time
from pathlib import Path

from ftsizing.errors import InputError

__all__ = ["add_parser", "run_directory"]

DEFAULT_ROOT = "ftsizing-runs"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "size", help="fault-tolerant sizing factors K and K_max of a scenario",
        description="Size the effectors of SCENARIO for every failure the assessment finds "
                    "controllable and every requirement case of its sizing: section (eq 52), "
                    "aggregate K_max with its driving scenarios (eq 53), write tables and figures.")
    p.add_argument("scenario", help="bundled scenario name or path to a scenario YAML")
    p.add_argument("--case", type=int, metavar="N", action="append",
                   help="requirement case to run, 1-based as in Table 5 (repeatable; default all)")
    p.add_argument("--index", choices=["xacai", "acai"], help="override the section's index")
    p.add_argument("--out", metavar="DIR", help=f"run directory (default: a fresh one under "
                                                f"./{DEFAULT_ROOT}/)")
    p.add_argument("--json", metavar="FILE", help="also write the study as JSON to FILE")
    p.add_argument("--csv", metavar="FILE", help="also write the per-scenario table as CSV to FILE")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument("--force", action="store_true", help="allow writing over existing outputs")
    p.set_defaults(func=_size)


def _check_out(out: str | None, force: bool) -> None:
    if out is None:
        return
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise InputError("exists and is not a directory", source=str(path), field="--out")
    if path.is_dir() and any(path.iterdir()) and not force:
        raise InputError("exists and is not empty; choose another directory or pass --force",
                         source=str(path), field="--out")


def run_directory(out: str | None, scenario: str, *, force: bool = False) -> Path:
    """The run directory: ``out`` if new or empty (or ``force``), else a fresh default one."""
    _check_out(out, force)
    if out is not None:
        path = Path(out)
        path.mkdir(parents=True, exist_ok=True)
        return path
    stem = Path(DEFAULT_ROOT) / f"size-{scenario}-{time.strftime('%Y%m%d-%H%M%S')}"
    path, n = stem, 1
    while path.exists():
        n += 1
        path = stem.with_name(f"{stem.name}-{n}")
    path.mkdir(parents=True)
    return path


def _size(args) -> int:
    from ftsizing.scenario import load_scenario
    from ftsizing.sizing_study import size

    _check_out(args.out, args.force)  # fail before the run, not after it
    for target in (args.json, args.csv):
        if target and Path(target).exists() and not args.force:
            raise InputError("exists already; choose another name or pass --force", source=target)
    study = load_scenario(args.scenario)
    result = size(study, cases=args.case, progress=True, index=args.index)
    folder = run_directory(args.out, study.name, force=args.force)
    force = args.force
    result.kmax_table().to_csv(folder / "kmax.csv", force=force)
    result.to_csv(folder / "scenarios.csv", force=force)
    result.to_json(folder / "sizing.json", force=force)
    if args.json:
        result.to_json(args.json, force=force)
    if args.csv:
        result.to_csv(args.csv, force=force)
    if not args.no_figures:
        from ftsizing.plots.sizing import save_all

        save_all(result, folder / "figures")
    print(f"scenario {study.name}: {len(result.screened)} failure scenarios enumerated, "
          f"{len(result.controllable)} controllable and sized; rho_ref = {result.rho_ref:.4f} "
          f"({result.index.upper()})")
    print(result.format())
    print(f"results in {folder}")
    return 0
