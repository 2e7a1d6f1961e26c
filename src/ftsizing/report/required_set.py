"""The report's required-set section: λ and per-axis margins of every sized case.

Read from ``required_set.json`` of a run directory
(:func:`ftsizing.sizing.required_set_report.required_set_report`): the set asked
at each condition, then one row per sized case with λ, its binding axes and, per
axis and side, the attainable increment against the required one in N or N·m
(red where it falls short), and the figure ``figures/required_set_margins.png``.
"""

from __future__ import annotations

import html

__all__ = ["required_set_section"]


def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _sets(doc: dict) -> str:
    rows = []
    for cond, s in doc["sets"].items():
        ext = ", ".join(
            f"{a} −{lo:.4g}/+{hi:.4g} {u}"
            for a, lo, hi, u in zip(s["axes"], s["minus"], s["plus"], s["units"])
        )
        where = "at the vehicle's condition" if cond == "-" else f"at {cond}"
        rows.append(f"<li><b>{_e(where)}</b> ({_e(s['shape'])}): {_e(ext)}. <i>{_e(s['source'])}</i></li>")
    return "<ul>" + "".join(rows) + "</ul>"


def _margin_cell(m: dict) -> str:
    short = m["available"] < m["required"] * (1 - 1e-9)
    style = ' class="bad"' if short else ""
    text = f"{m['available']:.4g} / {m['required']:.4g} {m['unit']}"
    return f'<td{style} data-v="{m["available"] / m["required"]!r}">{_e(text)}</td>'


def required_set_section(doc: dict | None) -> str:
    """The HTML section of a ``required_set.json`` document ('' without one)."""
    if not doc or not doc.get("cases"):
        return ""
    first = doc["cases"][0]["margins"]
    heads = ["condition", "case", "failure", "λ", "met", "binding"] + [
        f"{m['axis']}{m['side']}" for m in first
    ]
    th = "".join(f'<th title="click to sort">{_e(h)}</th>' for h in heads)
    body = []
    for r in doc["cases"]:
        cells = [
            f"<td>{_e(r['condition'] or '–')}</td>",
            f"<td>{r['case']}</td>",
            f"<td>{_e(r['failure'])}</td>",
            f'<td data-v="{r["lambda"]!r}">{r["lambda"]:.4f}</td>',
            f"<td>{'yes' if r['met'] else '<b>NO</b>'}</td>",
            f"<td>{_e(' '.join(r['binding_axes']) or '–')}</td>",
        ] + [_margin_cell(m) for m in r["margins"]]
        body.append("<tr>" + "".join(cells) + "</tr>")
    table = f'<table class="sortable"><thead><tr>{th}</tr></thead><tbody>{"".join(body)}</tbody></table>'
    figure = (
        '<figure><img src="figures/required_set_margins.png" alt="per-axis margins" style="max-width:100%">'
        "<figcaption>attainable increment / required, one bar per axis and side; dashed: the required "
        "level</figcaption></figure>"
    )
    return (
        '<section id="required-set"><h2>Required set: λ and per-axis margins</h2>'
        "<p>λ is the largest scale with u0 + λR attainable (λ ≥ α: met), R the required set in "
        "physical units; each axis column gives the attainable increment along that axis alone / "
        "the required one.</p>" + _sets(doc) + table + figure + "</section>"
    )
