"""Write docs/formats.md from the schemas (``ftsizing.model.formats.markdown_reference``).

Run: python tools/make_format_docs.py
"""

from pathlib import Path

from ftsizing.model.formats import markdown_reference

OUT = Path(__file__).resolve().parents[1] / "docs" / "formats.md"

if __name__ == "__main__":
    OUT.write_text(markdown_reference(), encoding="utf-8")
    print(f"wrote {OUT}")
