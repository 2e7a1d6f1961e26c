"""``ftsizing schema KIND``: the JSON Schema of a file kind (or the Markdown reference)."""

from __future__ import annotations

import json

from ftsizing.model.formats import KINDS, json_schema, markdown_reference


def add_parser(sub) -> None:
    p = sub.add_parser("schema", help="print the JSON Schema of a file kind (model, scenario)",
                       description="Print the JSON Schema of a model or scenario file, for editor "
                                   "completion, or with --markdown the whole format reference.")
    p.add_argument("kind", nargs="?", choices=list(KINDS), default="scenario")
    p.add_argument("--markdown", action="store_true",
                   help="print the Markdown reference of every kind (docs/formats.md)")
    p.set_defaults(func=_schema)


def _schema(args) -> int:
    print(markdown_reference() if args.markdown else json.dumps(json_schema(args.kind), indent=2,
                                                                ensure_ascii=False), end="\n")
    return 0
