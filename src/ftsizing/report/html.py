"""Build ``report.html`` from the files of a run directory (no recomputation, no network).

Sections appear when their files do: ``run-info.json`` (command, versions, timings),
``assessment-*.json`` (verdict grids of Tables 3/4 kind, every uncontrollable cell
with its reason), ``sizing.json`` (K_max with its driving failures, the K heat map
with numbers), ``mdao.json``/``mdao-history.csv`` (convergence), ``doe.json`` (DOE
cases), ``results.json`` of ``evaluate`` (coverage against speed), ``simulation.json``
of ``simulate`` (:mod:`ftsizing.report.simulation`) and every figure
under ``figures/`` (inlined as base64 PNG, or SVG when there is no PNG). Every
table is sortable by a click on its header (a few lines of inline script), and
``n2.html`` is linked when present.
"""

from __future__ import annotations

import base64
import html
import json
import math
import time
from pathlib import Path

from ftsizing.controllability.reasons import MAX_XACAI_NOTE, uncontrollable_reason
from ftsizing.io.results import format_k
from ftsizing.report.required_set import required_set_section
from ftsizing.report.run_info import collect_versions
from ftsizing.report.simulation import simulation_section

__all__ = [
    "MAX_XACAI_NOTE",
    "REPORT_NAME",
    "build_report",
    "uncontrollable_reason",
    "verdict_grid",
    "write_report",
]

REPORT_NAME = "report.html"


# ----------------------------------------------------------------- small HTML helpers
def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _num(value, fmt: str = "{:.6g}") -> str:
    if value is None:
        return "–"
    if isinstance(value, dict):  # one value per flight condition
        return ", ".join(f"{_e(k)} {_num(v, fmt)}" for k, v in value.items())
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        if isinstance(value, float) and not math.isfinite(value):
            return "–"
        return fmt.format(value)
    return str(value)


def _cell(value, fmt: str = "{:.6g}", *, cls: str = "", title: str = "", html_text: str | None = None) -> str:
    """A ``<td>`` with ``data-v`` (the sort key) for numbers."""
    attrs = ""
    if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
        attrs += f' data-v="{float(value)!r}"'
    if cls:
        attrs += f' class="{cls}"'
    if title:
        attrs += f' title="{_e(title)}"'
    text = html_text if html_text is not None else _e(_num(value, fmt))
    return f"<td{attrs}>{text}</td>"


def _table(head: list[str], rows: list[list[str]], *, cls: str = "", caption: str = "") -> str:
    """A sortable table: ``rows`` are lists of ready ``<td>`` strings."""
    cap = f"<caption>{_e(caption)}</caption>" if caption else ""
    th = "".join(f'<th title="click to sort">{_e(h)}</th>' for h in head)
    body = "".join("<tr>" + "".join(r) + "</tr>" for r in rows)
    return f'<table class="sortable {cls}">{cap}<thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>'


def _read_json(path: Path):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


# ----------------------------------------------------------------- assessment
def _column(row: dict) -> str:
    """A verdict column: the vehicle, or ``vehicle @ condition`` in a study over conditions."""
    return f"{row['vehicle']} @ {row['condition']}" if row.get("condition") else row["vehicle"]


def verdict_grid(doc: dict) -> tuple[list[str], list[dict]]:
    """(columns, rows): one row per failure label, a cell per vehicle (and condition) with verdict and reason.

    A cell is controllable when every concrete row of its group is; the reason is the
    first failing row's, with its failure string. In a study over flight conditions each
    condition has its own column (a loss fatal in hover may be harmless in cruise).
    """
    columns = [] if any(r.get("condition") for r in doc.get("rows", [])) else list(doc.get("vehicles") or [])
    groups: dict = {}
    for row in doc.get("rows", []):
        key = row.get("label") or row.get("group") or row.get("failure")
        col = _column(row)
        groups.setdefault(key, {}).setdefault(col, []).append(row)
        if col not in columns:
            columns.append(col)
    out = []
    for key, per in groups.items():
        cells = {}
        for col, rows in per.items():
            bad = [r for r in rows if not r.get("controllable")]
            cells[col] = {
                "controllable": not bad,
                "vehicle": rows[0]["vehicle"],
                "condition": rows[0].get("condition"),
                "reason": (f"{bad[0]['failure']}: {uncontrollable_reason(bad[0])}" if bad else ""),
                "failures": [r["failure"] for r in rows],
                "max_xacai": min(
                    (r["max_xacai"] for r in rows if r.get("max_xacai") is not None), default=None
                ),
            }
        out.append({"failures": key, "cells": cells})
    return columns, out


def _zero_reference_note(doc: dict) -> str:
    """A paragraph when ρ_ref is 0: every requirement is then 0 and only XACAI > 0 passes."""
    rho = doc.get("rho_ref")
    if not isinstance(rho, (int, float)) or rho > 0:
        return ""
    return (
        '<p class="bad">ρ_ref = 0: the reference vehicle has no authority on some axis of its '
        "authority axes (no effector acts on it, or none reaches a combination of them); "
        "<code>ftsizing assess</code> names the axis. Every requirement α_min ρ_ref is then 0.</p>"
    )


def _verdict_cell(cell: dict, failures: str) -> str:
    data = f'data-vehicle="{_e(cell["vehicle"])}" data-failures="{_e(failures)}"'
    if cell["condition"]:
        data += f' data-condition="{_e(cell["condition"])}"'
    if cell["controllable"]:
        return (
            f'<td class="ok" data-verdict="controllable" {data}>controllable'
            f"<br><small>max XACAI {_num(cell['max_xacai'], '{:+.3f}')}</small></td>"
        )
    return (
        f'<td class="bad" data-verdict="uncontrollable" {data}>uncontrollable'
        f'<br><small class="reason">{_e(cell["reason"])}</small></td>'
    )


def _assessment_section(name: str, doc: dict) -> str:
    columns, grid = verdict_grid(doc)
    rows = []
    for g in grid:
        tds = [f'<th scope="row">{_e(g["failures"])}</th>']
        for col in columns:
            c = g["cells"].get(col)
            tds.append(
                '<td class="na" data-verdict="na">not assessed</td>'
                if c is None
                else _verdict_cell(c, g["failures"])
            )
        rows.append(tds)
    req = doc.get("required")
    head = (
        f"<p>ρ_ref = {_num(doc.get('rho_ref'), '{:.4f}')}, K ≤ {_num(doc.get('k_cap'))}, "
        f"α_min = {_num(doc.get('alpha_min'))}; a case is controllable when the PBH rank is full "
        f"and the largest XACAI within the K cap is ≥ α_min ρ_ref = {_num(req, '{:.4f}')}.</p>"
        f'<p class="note">{_e(MAX_XACAI_NOTE)}</p>' + _zero_reference_note(doc)
    )
    detail = []
    for r in doc.get("rows", []):
        detail.append(
            [
                _cell(_column(r)),
                _cell(r.get("failure")),
                _cell(r.get("xacai"), "{:+.4f}"),
                _cell(r.get("max_xacai"), "{:+.4f}"),
                _cell(r.get("rank")),
                _cell(r.get("rank_margin"), "{:.2e}"),
                _cell(" ".join(r.get("binding") or [])),
                _cell("yes" if r.get("controllable") else "no", cls="ok" if r.get("controllable") else "bad"),
                _cell(uncontrollable_reason(r)),
            ]
        )
    return (
        f'<section id="assessment-{_e(name)}"><h2>Assessment: {_e(name)}</h2>{head}'
        + _table(
            ["failures", *columns],
            [[*r] for r in rows],
            cls="verdict",
            caption=f"verdicts ({name}), Tables 3/4 kind; max XACAI: K ≤ cap, may exceed ρ_ref",
        )
        + "<details><summary>every concrete failure case</summary>"
        + _table(
            [
                "vehicle (@ condition)",
                "failure",
                "XACAI",
                "max XACAI (K ≤ cap)",
                "PBH rank",
                "rank margin",
                "binding subset",
                "controllable",
                "reason",
            ],
            detail,
        )
        + "</details></section>"
    )


# ----------------------------------------------------------------- sizing
def _labels(doc: dict, names: list[str]) -> dict:
    labels = doc.get("labels") or []
    effectors = doc.get("effectors") or names
    return dict(zip(effectors, labels)) if len(labels) == len(effectors) else {n: n for n in names}


def _failed(failure: str) -> set[str]:
    """Effector names a canonical failure string names (``rho1:lock@+25deg, tau2:loss``)."""
    return {part.split(":", 1)[0].strip() for part in str(failure).split(",") if ":" in part}


def _k_colour(k, top: float) -> str:
    """Orange on log10(K − 1) from 1e-4 to the largest K − 1 (as the heat-map figure); white: K = 1."""
    if k is None or k - 1.0 <= 1e-6:
        return ""
    lo, hi = -4.0, max(math.log10(max(top - 1.0, 1e-6)), -3.0)
    t = min(max((math.log10(k - 1.0) - lo) / (hi - lo), 0.0), 1.0)
    return f"background:hsl(28,85%,{90 - 45 * t:.0f}%)"


#: K_max of an effector that no scenario of the case could size (never "K = 1").
_NOT_SIZED = "not sized: no scenario met"


def _uncontrollable_note(screened) -> str:
    """``, k uncontrollable (not sized): a, b...`` in bold red, or nothing when every case is."""
    bad = [str(s.get("failure")) for s in screened if not s.get("controllable")]
    if not bad:
        return ""
    shown = ", ".join(_e(b) for b in bad[:8]) + (", ..." if len(bad) > 8 else "")
    return f', <strong class="unmet">{len(bad)} uncontrollable (not sized): {shown}</strong>'


def _sizing_case(case: dict, labels: dict, names: list[str]) -> str:
    kmax, drivers = case.get("kmax") or {}, dict(case.get("kmax_driver") or {})
    for n, cond in (case.get("kmax_condition") or {}).items():  # a study over conditions
        if cond and drivers.get(n):
            drivers[n] = f"{drivers[n]} at {cond}"
    rows = []
    for n in names:
        k = kmax.get(n)
        rows.append(
            [
                _cell(n),
                _cell(labels.get(n, n)),
                _cell(k, html_text=_e(format_k(k))),
                _cell(None if k is None else k - 1.0, "{:+.2e}"),
                _cell(drivers.get(n) or ("not resized (K = 1)" if k is not None else _NOT_SIZED)),
            ]
        )
    not_met = case.get("not_met") or []
    note = (
        f'<p class="warn">requirement not met in {len(not_met)} scenario(s): {_e("; ".join(not_met))}</p>'
        if not_met
        else ""
    )
    scen = case.get("scenarios") or []
    top = max((v for s in scen for v in (s.get("K") or {}).values() if v is not None), default=1.0)
    heat = []
    for s in scen:
        failed = _failed(s.get("failure", ""))
        tds = [
            f'<th scope="row">{_e(s.get("failure"))}</th>',
            _cell(
                s.get("status"),
                cls="" if s.get("status") == "optimal" else "bad",
                title=s.get("reason") or "",
            ),
        ]
        for n in names:
            k = (s.get("K") or {}).get(n)
            if n in failed:
                tds.append(f'<td class="failed" data-v="{-1.0}" title="failed effector">✕ failed</td>')
            else:
                tds.append(
                    f'<td data-v="{k if k is not None else -2}" style="{_k_colour(k, top)}">'
                    f"{_e(format_k(k))}</td>"
                )
        heat.append(tds)
    label = f" ({_e(case['label'])})" if case.get("label") else ""
    return (
        f"<h3>Case {case.get('case')}: α = {_num(case.get('alpha'))}{label}, "
        f"{_e(str(case.get('index', '')).upper())} ≥ "
        f"{_num(case.get('required'), '{:.4f}') if 'required' in case else 'α ρ_ref at each condition'}"
        f"</h3>{note}"
        + _table(
            ["effector", "label", "K_max", "K_max − 1", "driving failure"],
            rows,
            caption="K_max (eq 53: the largest sizing factor over the scenarios met)",
        )
        + "<details open><summary>heat map: K of every effector in every scenario</summary>"
        + (
            _table(
                ["scenario", "status", *[labels.get(n, n) for n in names]],
                heat,
                cls="heat",
                caption="white: K = 1 (not resized); orange: K > 1, darker on a log scale of "
                f"K − 1 up to {top:.4f}; ✕: the scenario's failed effector",
            )
            if heat
            else '<p class="warn">no failure scenario to size: every scenario of the screening is '
            "uncontrollable (not sized); their verdicts are in the screening below.</p>"
        )
        + "</details>"
    )


def _sizing_section(doc: dict) -> str:
    cases = doc.get("cases") or []
    names = list(doc.get("effectors") or (cases[0].get("kmax") or {} if cases else {}))
    labels = _labels(doc, names)
    screened = doc.get("screened") or []
    scr_rows = [
        [
            _cell(s.get("failure")),
            _cell("yes" if s.get("controllable") else "no", cls="ok" if s.get("controllable") else "bad"),
            _cell(s.get("xacai"), "{:+.4f}"),
            _cell(s.get("max_xacai"), "{:+.4f}"),
            _cell("yes" if s.get("rank_full") else "no"),
        ]
        for s in screened
    ]
    parts = [
        f'<section id="sizing"><h2>Sizing: {_e(doc.get("scenario"))} ({_e(doc.get("vehicle"))})</h2>',
        f"<p>{doc.get('enumerated')} failure scenarios enumerated, {doc.get('controllable')} "
        f"controllable and sized{_uncontrollable_note(screened)}; ρ_ref = "
        f"{_num(doc.get('rho_ref') or doc.get('rho_ref_by_condition'), '{:.4f}')} "
        f"({_e(str(doc.get('index', '')).upper())}).</p>",
    ]
    parts += [_sizing_case(c, labels, names) for c in cases]
    for ix, comp in (doc.get("comparison") or {}).items():
        parts.append(f"<details><summary>comparison index {_e(ix.upper())}</summary>")
        parts += [_sizing_case(c, labels, names) for c in comp.get("cases") or []]
        parts.append("</details>")
    parts.append(
        "<details><summary>screening (the assessment behind the sizing)</summary>"
        + _table(["failure", "controllable", "XACAI", "max XACAI", "rank full"], scr_rows)
        + "</details></section>"
    )
    return "".join(parts)


# ----------------------------------------------------------------- MDAO, DOE, evaluation
def _mdao_section(doc: dict) -> str:
    kmax = doc.get("kmax") or {}
    first = (doc.get("first_pass") or {}).get("kmax") or {}
    rows = [
        [
            _cell(n),
            _cell(first.get(n), "{:.6f}"),
            _cell(kmax[n], "{:.6f}"),
            _cell((doc.get("kmax_driver") or {}).get(n) or "not resized"),
        ]
        for n in kmax
    ]
    hist = []
    for i, (res, h) in enumerate(zip(doc.get("residuals") or [], doc.get("history") or []), start=1):
        hist.append(
            [
                _cell(i),
                _cell(res, "{:.3e}"),
                _cell(h.get("MTOW_kg"), "{:.6f}"),
                _cell(
                    max((v for v in (h.get("kmax") or {}).values() if v is not None), default=None), "{:.6f}"
                ),
            ]
        )
    verdict = "converged" if doc.get("converged") else "NOT converged"
    return (
        f'<section id="mdao"><h2>MDAO loop (α = {_num(doc.get("alpha"))})</h2>'
        f"<p>{verdict} in {doc.get('iterations')} NonlinearBlockGS iterations; MTOW "
        f"{_num((doc.get('first_pass') or {}).get('MTOW_kg'), '{:.4f}')} kg (single pass) → "
        f"{_num(doc.get('MTOW_kg'), '{:.4f}')} kg (converged); "
        f"solve {_num(doc.get('solve_time_s'), '{:.2f}')} s.</p>"
        + _outcome(doc)
        + _table(["iteration", "residual norm", "MTOW (kg)", "largest K_max"], hist, caption="convergence")
        + _table(
            ["effector", "K_max single pass", "K_max converged", "driving failure"],
            rows,
            caption="K_max per effector",
        )
        + "</section>"
    )


def _outcome(doc: dict) -> str:
    """The loop's conditions and fault-tolerance outcome (met / partial / unmet)."""
    outcome = doc.get("fault_tolerance")
    if outcome is None:
        return ""
    conds = ", ".join(
        f"{_e(c.get('name'))} ({_num(c.get('speed_m_s'))} m/s)" for c in doc.get("conditions") or []
    )
    unmet = doc.get("unmet_pairs") or []
    text = {
        "met": "every (condition, failure) pair sized to the requirement",
        "partial": f"{len(unmet)} (condition, failure) pair(s) cannot be sized and do not drive K_max",
        "unmet": "UNMET: no (condition, failure) pair can be sized; the design is NOT fault "
        "tolerant (K_max = 1 is the initial sizing)",
    }.get(outcome, outcome)
    cls = "bad" if outcome == "unmet" else ""
    lst = "".join(
        f"<li>{_e(u.get('failure'))} @ {_e(u.get('condition'))}: {_e(u.get('status'))}</li>" for u in unmet
    )
    return f'<p class="{cls}">conditions: {conds}; {_e(text)}.</p>' + (
        f"<details><summary>pairs not sized</summary><ul>{lst}</ul></details>" if lst else ""
    )


def _doe_section(doc: dict) -> str:
    rows = doc.get("rows") or []
    keys = [k for k in (rows[0] if rows else {}) if k != "largest"]
    units = doc.get("units") or {}
    body = []
    for r in rows:
        tds = []
        for k in keys:
            v = r.get(k)
            if isinstance(v, dict):
                top = (r.get("largest") or {}).get(k) or {}
                fmt = format_k if k.endswith("K_max") else (lambda x: _num(x, "{:.4f}"))
                tds.append(
                    _cell(
                        top.get("value"),
                        html_text=_e(
                            f"largest {top.get('effector')}={fmt(top.get('value'))}; "
                            + ", ".join(f"{n}={fmt(x)}" for n, x in v.items())
                        ),
                    )
                )
            else:
                tds.append(_cell(v))
        body.append(tds)
    keys = [f"{k} ({units[k]})" if units.get(k) else k for k in keys]
    return (
        f'<section id="doe"><h2>DOE: {_e(doc.get("scenario"))}</h2>'
        f"<p>{doc.get('cases')} cases ({_e(doc.get('generator'))}) on {doc.get('ranks')} process(es), "
        f"{_num(doc.get('wall_time_s'), '{:.1f}')} s.</p>"
        + _table(keys, body, caption="DOE cases")
        + "</section>"
    )


def _evaluation_section(doc: dict) -> str:
    rows = doc.get("rows") or []
    allocators = list(doc.get("allocators") or dict.fromkeys(r["allocator"] for r in rows))
    parts = [
        f'<section id="evaluation"><h2>Allocation coverage: {_e(doc.get("scenario"))}</h2>',
        "<p>vol(Π)/vol(Φ) in % (exact method where computed, else the paper's) per airspeed; "
        "grey rows: Φ flat (an area ratio).</p>",
    ]
    stop = doc.get("rotor_stop")
    if stop:
        from ftsizing.allocation.study import rotor_stop_note

        note = _e(rotor_stop_note(stop)).replace("\n", "<br>")
        parts.append(f'<p class="note" id="rotor-stop">{note}</p>')
    combos = list(dict.fromkeys((r["case"], r["axes"]) for r in rows))
    for case, axes in combos:
        sel = [r for r in rows if r["case"] == case and r["axes"] == axes]
        speeds = sorted({r["speed_m_s"] for r in sel})
        body = []
        for s in speeds:
            at = {r["allocator"]: r for r in sel if r["speed_m_s"] == s}
            flat = any(r.get("degenerate") for r in at.values())
            tds = [_cell(s, "{:.2f}", cls="flat" if flat else "")]
            for a in allocators:
                r = at.get(a) or {}
                c = r.get("coverage_exact")
                c = r.get("coverage_paper") if c is None else c
                grade = "" if c is None else ("ok" if c > 0.999 else ("bad" if c < 0.9 else ""))
                tds.append(_cell(None if c is None else 100 * c, "{:.1f}", cls=grade))
            body.append(tds)
        parts.append(_table(["airspeed (m/s)", *allocators], body, caption=f"{case}, {axes}"))
    parts.append("</section>")
    return "".join(parts)


def _figures_section(folder: Path) -> str:
    figs = folder / "figures"
    if not figs.is_dir():
        return ""
    items = []
    pngs = sorted(figs.rglob("*.png"))
    svgs = [p for p in sorted(figs.rglob("*.svg")) if p.with_suffix(".png") not in pngs]
    for p in sorted(pngs + svgs):
        mime = "image/png" if p.suffix == ".png" else "image/svg+xml"
        data = base64.b64encode(p.read_bytes()).decode("ascii")
        rel = p.relative_to(folder).as_posix()
        items.append(
            f'<figure><img alt="{_e(rel)}" src="data:{mime};base64,{data}">'
            f"<figcaption>{_e(rel)}</figcaption></figure>"
        )
    if not items:
        return ""
    return '<section id="figures"><h2>Figures</h2>' + "".join(items) + "</section>"


def _info_section(folder: Path, info: dict | None) -> str:
    parts = ['<section id="run"><h2>Run</h2>']
    if info:
        argv = " ".join(info.get("argv") or [info.get("command", "")])
        parts.append(f"<p>command <code>{_e(argv)}</code>, started {_e(info.get('started_utc', '–'))}.</p>")
    parts.append('<div class="row">')
    if info:
        times = info.get("times_s") or {}
        if times:
            parts.append(
                _table(
                    ["step", "time (s)"],
                    [[_cell(k), _cell(v, "{:.2f}")] for k, v in times.items()],
                    caption="timings",
                )
            )
        versions = info.get("versions") or {}
        label = "versions of the run"
    else:
        versions, label = collect_versions(), "versions (at report time: the directory has no run-info.json)"
    parts.append(
        _table(
            ["package", "version"],
            [[_cell(k), _cell(v or "not installed")] for k, v in versions.items()],
            caption=label,
        )
    )
    parts.append("</div>")
    scen = (info or {}).get("scenario_text")
    if scen:
        parts.append(
            f"<details><summary>scenario {_e(info.get('scenario_name'))} "
            f"({_e(info.get('scenario_source'))})</summary><pre>{_e(scen)}</pre></details>"
        )
    parts.append("</section>")
    return "".join(parts)


_CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1200px;color:#222;padding:0 1em}
h1{font-size:1.5em}h2{border-bottom:2px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0 1em;font-size:.85em}
th,td{border:1px solid #ccc;padding:.25em .5em;text-align:left;vertical-align:top}
thead th{background:#eee;cursor:pointer;user-select:none;position:sticky;top:0}
thead th[data-dir=asc]::after{content:" ▲"}thead th[data-dir=desc]::after{content:" ▼"}
caption{caption-side:top;text-align:left;font-weight:600;padding:.2em 0}
strong.unmet{color:#b00000}td.ok{background:#d8f0d8}td.bad{background:#f6d2d2}td.na{background:#f2f2f2;color:#888}
td.failed{background:#555;color:#fff}td.flat{background:#e6e6e6}
.reason{color:#7a1010}.warn{color:#9a2a00;font-weight:600}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.8em;color:#555}
nav a{margin-right:1em}.row{display:flex;gap:2em;flex-wrap:wrap;align-items:flex-start}
code,pre{background:#f6f6f6}
"""

_JS = """
(function(){
function key(td){if(!td)return "";var v=td.getAttribute("data-v");
 if(v!==null){var n=parseFloat(v);if(!isNaN(n))return n;}return td.textContent.trim().toLowerCase();}
function cmp(a,b){if(typeof a==="number"&&typeof b==="number")return a-b;
 if(typeof a==="number")return -1;if(typeof b==="number")return 1;return a<b?-1:(a>b?1:0);}
var ths=document.querySelectorAll("table.sortable thead th");
for(var i=0;i<ths.length;i++){ths[i].addEventListener("click",function(){
 var th=this,table=th.closest("table"),body=table.tBodies[0];
 var col=Array.prototype.indexOf.call(th.parentNode.children,th);
 var asc=th.getAttribute("data-dir")!=="asc";
 var all=table.querySelectorAll("thead th");for(var j=0;j<all.length;j++)all[j].removeAttribute("data-dir");
 th.setAttribute("data-dir",asc?"asc":"desc");
 var rows=Array.prototype.slice.call(body.rows);
 rows.sort(function(r,s){var c=cmp(key(r.cells[col]),key(s.cells[col]));return asc?c:-c;});
 for(var k=0;k<rows.length;k++)body.appendChild(rows[k]);});}
document.body.setAttribute("data-ready","1");
window.addEventListener("load",function(){
 var imgs=document.images,ok=0,bad=0;
 for(var i=0;i<imgs.length;i++){
  if(imgs[i].complete&&imgs[i].naturalWidth>0){ok++;}
  else{bad++;imgs[i].className+=" broken";console.error("figure does not decode: "+imgs[i].alt);}}
 document.body.setAttribute("data-images-decoded",String(ok));
 document.body.setAttribute("data-images-broken",String(bad));});
})();
"""


def build_report(folder: str | Path) -> str:
    """The HTML text of the report of run directory ``folder``."""
    folder = Path(folder)
    info = _read_json(folder / "run-info.json")
    sections, nav = [], []

    def add(anchor: str, title: str, text: str) -> None:
        if text:
            sections.append(text)
            nav.append(f'<a href="#{_e(anchor)}">{_e(title)}</a>')

    add("run", "run", _info_section(folder, info))
    for path in sorted(folder.glob("assessment-*.json")):
        doc = _read_json(path)
        if doc and doc.get("rows") is not None:
            name = path.stem.removeprefix("assessment-")
            add(f"assessment-{name}", f"assessment {name}", _assessment_section(name, doc))
    sizing = _read_json(folder / "sizing.json")
    if sizing:
        add("sizing", "sizing", _sizing_section(sizing))
    add("required-set", "required set", required_set_section(_read_json(folder / "required_set.json")))
    mdao = _read_json(folder / "mdao.json")
    if mdao:
        add("mdao", "MDAO", _mdao_section(mdao))
    doe = _read_json(folder / "doe.json")
    if doe:
        add("doe", "DOE", _doe_section(doe))
    results = _read_json(folder / "results.json")
    if results and results.get("rows") and "allocator" in results["rows"][0]:
        add("evaluation", "coverage", _evaluation_section(results))
    simulation = _read_json(folder / "simulation.json")
    if simulation:
        add("simulation", "failures in time", simulation_section(simulation))
    add("figures", "figures", _figures_section(folder))
    if (folder / "n2.html").is_file():
        nav.append('<a href="n2.html">N2 diagram (OpenMDAO)</a>')
    scenario = (info or {}).get("scenario_name") or next(
        (d.get("scenario") for d in (sizing, mdao, doe, results, simulation) if d and d.get("scenario")),
        folder.name,
    )
    title = f"ftsizing report: {scenario}"
    stamp = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f'<meta name="viewport" content="width=device-width"><title>{_e(title)}</title>'
        '<link rel="icon" href="data:,">'
        f"<style>{_CSS}</style></head><body>"
        f"<h1>{_e(title)}</h1><p>run directory <code>{_e(folder.resolve())}</code>; "
        f"report built {stamp} from its files.</p><nav>{''.join(nav)}</nav>"
        + "".join(sections)
        + f"<script>{_JS}</script></body></html>\n"
    )


def write_report(folder: str | Path) -> Path:
    """Write (or rebuild) ``folder/report.html``; returns its path."""
    folder = Path(folder)
    path = folder / REPORT_NAME
    path.write_text(build_report(folder), encoding="utf-8")
    return path
