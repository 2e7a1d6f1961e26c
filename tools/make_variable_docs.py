"""Write the variable documents: docs/variables.md and FAST-OAD's variable_descriptions.txt.

* ``docs/variables.md``: the sizing loop's inputs and outputs for the documented
  scenarios, what ``ftsizing variables SCENARIO`` prints for each scenario of
  ``ftsizing.cli.variables.DOC_SCENARIOS`` (``variables_markdown``).
* ``src/ftsizing/plugin/models/variable_descriptions.txt``: every FAST-OAD name of
  :mod:`ftsizing.io.variables` with its description (``name || description``), which
  FAST-OAD reads beside the plug-in's models.

Run: python tools/make_variable_docs.py
"""

from pathlib import Path

from ftsizing.cli.variables import variables_markdown
from ftsizing.io.variables import variable_descriptions_text

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "variables.md"
DESCRIPTIONS = ROOT / "src" / "ftsizing" / "plugin" / "models" / "variable_descriptions.txt"

if __name__ == "__main__":
    OUT.write_text(variables_markdown(), encoding="utf-8")
    print(f"wrote {OUT}")
    DESCRIPTIONS.write_text(variable_descriptions_text(), encoding="utf-8")
    print(f"wrote {DESCRIPTIONS}")
