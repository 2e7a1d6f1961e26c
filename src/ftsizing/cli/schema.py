"""``ftsizing schema KIND``: the JSON Schema of a file kind (or the Markdown reference)."""

from __future__ import annotations

import json

from ftsizing.cli.options import add_alias
from ftsizing.model.formats import KINDS, json_schema, markdown_reference


def add_parser(sub) -> None:
    p = sub.add_parser(
        "schema",
        help="print the JSON Schema of a file kind (model, scenario, outputs)",
        description="Print the JSON Schema of a model or scenario file, for editor "
        "completion, or with --markdown the whole format reference.",
    )
    p.add_argument("kind", nargs="?", choices=list(KINDS), default="scenario")
    p.add_argument(
        "--markdown", action="store_true", help="print the Markdown reference of every kind (docs/formats.md)"
    )
    p.add_argument(
        "--for-output",
        metavar="NAME",
        dest="for_output",
        help="print instead the JSON Schema of the output file NAME that a command writes "
        "(sizing.json, mdao.json, summary.json, doe.json, results.json, run-info.json, ...; "
        "docs/outputs.md); nothing is written",
    )
    add_alias(p, "--output", "--for-output", dest="for_output")
    p.set_defaults(func=_schema)


def _schema(args) -> int:
    if args.for_output:
        from ftsizing.io.errors import InputError
        from ftsizing.io.output_schemas import OUTPUT_FILES
        from ftsizing.io.output_schemas import json_schema as output_schema

        try:
            doc = output_schema(args.for_output)
        except KeyError:
            known = ", ".join(f.pattern for f in OUTPUT_FILES if f.schema is not None)
            raise InputError(f"expected a JSON output file: {known}", field="--for-output") from None
        print(json.dumps(doc, indent=2, ensure_ascii=False))
        return 0
    print(
        markdown_reference()
        if args.markdown
        else json.dumps(json_schema(args.kind), indent=2, ensure_ascii=False),
        end="\n",
    )
    return 0
