"""Write tests/data/mdao_reference.json: the converged paper_case_study loop at the branch point.

Runs ``run_mdao("paper_case_study")`` with the code of the commit the ``scale``
work started from (``benchmarks/branch_point.py``: ``git archive`` of that
commit, a fresh interpreter) and stores what tests/test_reference.py compares
today's loop against to rel 1e-9: iteration count, residuals, per-pass history,
K_max, drivers, MTOW, the per-case indices, statuses, sizing factors and
verdicts. Computed from the models, never transcribed.

Run: python tools/make_mdao_reference.py [--commit HASH] [--out tests/data/mdao_reference.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.branch_point import BRANCH_POINT, extract, run_python  # noqa: E402

SNIPPET = r"""
import json
from ftsizing.mdao import run_mdao
r = run_mdao("paper_case_study")
rows = [{k: row[k] for k in ("failure", "xacai", "max_xacai", "potentially_controllable", "status",
                             "K", "K_max_of_case", "rank_margin", "rank_full", "controllable")}
        for row in r.cases.rows]
print(json.dumps({"scenario": "paper_case_study", "converged": r.converged,
                  "iterations": r.iterations, "residuals": r.residuals, "history": r.history,
                  "K_max": r.K_max, "drivers": r.drivers, "MTOW": r.MTOW,
                  "first_pass": r.first_pass, "cases": rows}))
"""


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--commit", default=BRANCH_POINT)
    p.add_argument("--out", default=str(ROOT / "tests" / "data" / "mdao_reference.json"))
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        src = extract(tmp, args.commit)
        doc = json.loads(run_python(src, SNIPPET, env={"NUMBA_CACHE_DIR": str(Path(tmp) / "numba")}))
    doc["commit"] = args.commit
    Path(args.out).write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {args.out}: {doc['iterations']} iterations, MTOW {doc['MTOW']:.10g} kg")


if __name__ == "__main__":
    main()
