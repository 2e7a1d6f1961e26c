"""Write docs/outputs.md from the output schemas (``ftsizing.io.output_docs.markdown_outputs``).

Run: python tools/make_output_docs.py
"""

from pathlib import Path

from ftsizing.io.output_docs import markdown_outputs

OUT = Path(__file__).resolve().parents[1] / "docs" / "outputs.md"

if __name__ == "__main__":
    OUT.write_text(markdown_outputs(), encoding="utf-8")
    print(f"wrote {OUT}")
