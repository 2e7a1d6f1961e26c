"""The tables of docs/dynamics_studies.md, computed from the bundled scenarios.

1. ``verdicts``: every failure case of the sizing paper's Tables 3 and 4 (scenarios
   ``paper_loss_of_effectiveness``, ``paper_lock_in_place``), static and dynamic
   verdicts side by side, and why they differ (:func:`ftsizing.dynamics.studies.tables_in_time`);
2. ``lpc``: the allocation paper's seven allocators in closed loop on NASA's LPC at its 28
   speeds, ranked beside their static coverage rank (scenario ``paper_lpc_envelope``,
   :func:`ftsizing.dynamics.studies_lpc.allocators_in_closed_loop`);
3. ``kdyn``: K_dyn beside K_max for Table 5's four cases (scenario ``paper_sizing``,
   :func:`ftsizing.dynamics.transient_sizing.transient_sizing`);
4. ``campaign``: the seeded 3000-scenario GUAM-style campaign on the hybrid, summarised by
   failure type and effector (:mod:`ftsizing.dynamics.studies_campaign`).

Run: python tools/make_dynamics_tables.py [--write | --check] [--only NAME ...]
(``--write`` replaces the tables in docs/dynamics_studies.md, ``--check`` exits 1 if one is
stale; about ten minutes in all on two cores, the LPC's 392 runs the longest.)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import ftsizing as fts
from ftsizing.dynamics.studies import tables_in_time, verdict_table
from ftsizing.dynamics.studies_campaign import campaign_table, run_campaign, summarise
from ftsizing.dynamics.studies_lpc import allocators_in_closed_loop, ranking_table
from ftsizing.dynamics.transient_sizing import kdyn_table, transient_sizing

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "dynamics_studies.md"


def verdicts() -> str:
    return verdict_table(tables_in_time())


def lpc() -> str:
    return ranking_table(allocators_in_closed_loop())


def kdyn() -> str:
    study = fts.size(fts.load_scenario("paper_sizing"))
    return kdyn_table(study, transient_sizing(study))


def campaign() -> str:
    return campaign_table(summarise(run_campaign()))


TABLES = {"verdicts": verdicts, "lpc": lpc, "kdyn": kdyn, "campaign": campaign}


def markers(name: str) -> tuple[str, str]:
    """The comments around table ``name`` in the document."""
    return f"<!-- dynamics-{name}:begin -->", f"<!-- dynamics-{name}:end -->"


def documented(name: str, text: str | None = None) -> str:
    """The table ``name`` as docs/dynamics_studies.md has it (without its markers)."""
    text = DOC.read_text(encoding="utf-8") if text is None else text
    begin, end = markers(name)
    return text.split(begin, 1)[1].split(end, 1)[0].strip("\n")


def _replace(text: str, name: str, table: str) -> str:
    begin, end = markers(name)
    head, rest = text.split(begin, 1)
    return f"{head}{begin}\n{table}\n{end}{rest.split(end, 1)[1]}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--write", action="store_true", help="replace the tables in docs/dynamics_studies.md")
    group.add_argument("--check", action="store_true", help="exit 1 if a table of the document is stale")
    parser.add_argument("--only", nargs="+", choices=sorted(TABLES), help="only these tables")
    args = parser.parse_args(argv)
    fresh = {name: TABLES[name]() for name in args.only or TABLES}
    if args.write:
        text = DOC.read_text(encoding="utf-8")
        for name, table in fresh.items():
            text = _replace(text, name, table)
        DOC.write_text(text, encoding="utf-8")
        print(f"wrote {', '.join(fresh)} into {DOC.relative_to(ROOT)}")
        return 0
    if args.check:
        stale = [name for name, table in fresh.items() if documented(name) != table]
        for name in stale:
            print(f"docs/dynamics_studies.md: the {name} table is out of date", file=sys.stderr)
        return 1 if stale else 0
    print(*fresh.values(), sep="\n\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
