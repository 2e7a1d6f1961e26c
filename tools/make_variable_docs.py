"""Write docs/variables.md: the sizing loop's inputs and outputs for the documented scenarios.

The tables are what ``ftsizing variables SCENARIO`` prints, for each scenario of
``ftsizing.cli.variables.DOC_SCENARIOS`` (``variables_markdown``).

Run: python tools/make_variable_docs.py
"""

from pathlib import Path

from ftsizing.cli.variables import variables_markdown

OUT = Path(__file__).resolve().parents[1] / "docs" / "variables.md"

if __name__ == "__main__":
    OUT.write_text(variables_markdown(), encoding="utf-8")
    print(f"wrote {OUT}")
