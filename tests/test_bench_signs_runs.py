"""benchmarks/bench_signs.py runs end to end on small sizes (it once stopped at s = 4: its
random vehicles could have a negative nominal XACAI, which ``size_case`` refuses as ρ_ref)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import bench_signs


def test_bench_signs_prints_every_size_with_enumeration_agreeing(capsys):
    bench_signs.main(["--sizes", "4,6", "--problems", "2", "--max-enum", "6"])
    rows = [
        line.split() for line in capsys.readouterr().out.splitlines() if line.startswith(("trim ", "sizing "))
    ]
    assert [(r[0], r[1]) for r in rows] == [("trim", "4"), ("sizing", "4"), ("trim", "6"), ("sizing", "6")]
    assert all(float(r[7]) <= 1e-9 for r in rows)  # max rel difference, branch and bound vs enumeration
