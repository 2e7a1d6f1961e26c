"""The simulation section of ``report.html``, from ``simulation.json`` of ``ftsizing simulate``.

One row per failure run (peak attitude and rate, recovery and trim times, effort
deficit, the dynamic verdict, green when passed, red when not, with why), the
campaign's passed fraction by failure type and by effector, and a loud line naming
the runs that did not pass. The figures (time histories, the campaign) are in the
report's figures section. The markup uses the report's classes (``sortable``,
``ok``, ``bad``, ``unmet``) and its sorting script.
"""

from __future__ import annotations

import html
import math

__all__ = ["simulation_section"]


def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _td(value, fmt: str = "{:.3g}", cls: str = "") -> str:
    number = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    text = fmt.format(value) if number else ("–" if value is None else str(value))
    key = f' data-v="{float(value)!r}"' if number else ""
    klass = f' class="{cls}"' if cls else ""
    return f"<td{key}{klass}>{_e(text)}</td>"


def _rows_table(head: list[str], rows: list[list[str]], caption: str) -> str:
    th = "".join(f'<th title="click to sort">{_e(h)}</th>' for h in head)
    body = "".join("<tr>" + "".join(r) + "</tr>" for r in rows)
    return (
        f'<table class="sortable"><caption>{_e(caption)}</caption><thead><tr>{th}</tr></thead>'
        f"<tbody>{body}</tbody></table>"
    )


def _why(row: dict) -> str:
    parts = []
    if not row["within_envelope"]:
        parts.append("left the envelope")
    if not row["recovered"]:
        parts.append("not recovered in time")
    if not row["trimmed"]:
        parts.append("no new trim at the reference" if row["trim_time_s"] is not None else "no new trim")
    return "not met: " + ", ".join(parts)


def _runs(doc: dict) -> str:
    head = [
        "run",
        "failures",
        "latency (s)",
        "peak attitude (deg)",
        "peak rate (deg/s)",
        "recovery (s)",
        "new trim (s)",
        "effort deficit",
        "verdict",
    ]
    rows = []
    for r in doc["runs"]:
        verdict = "passed" if r["passed"] else _why(r)
        rows.append(
            [
                _td(r["run"], "{:d}"),
                _td(r["failures"]),
                _td(r["latency_s"], "{:.3g}"),
                _td(r["peak_attitude_deg"], "{:.2f}"),
                _td(r["peak_rate_deg_s"], "{:.1f}"),
                _td(r["recovery_time_s"], "{:.2f}") if r["recovery_time_s"] is not None else _td("never"),
                _td(r["trim_time_s"], "{:.2f}") if r["trim_time_s"] is not None else _td("never"),
                _td(r["effort_deficit"], "{:.3f}"),
                _td(verdict, cls="ok" if r["passed"] else "bad"),
            ]
        )
    return _rows_table(head, rows, "failure runs (time histories: figures time_history-<n>)")


def _tally(groups: dict, what: str) -> str:
    rows = []
    for name, t in groups.items():
        grade = "ok" if t["fraction"] >= 0.999 else ("bad" if t["fraction"] < 0.5 else "")
        rows.append(
            [
                _td(name),
                _td(t["runs"], "{:d}"),
                _td(t["passed"], "{:d}"),
                _td(100 * t["fraction"], "{:.1f}", grade),
            ]
        )
    return _rows_table([what, "runs", "passed", "passed (%)"], rows, f"campaign by {what}")


def _campaign(doc: dict) -> str:
    c = doc.get("campaign")
    if not c:
        return ""
    lo, hi = c["onset_s"]
    return (
        f"<p>campaign: {c['count']} randomised single failures in time (seed {c['seed']}, onsets "
        f"{lo:g}–{hi:g} s, latency {c['latency_s']:g} s): <strong>{c['passed']} passed "
        f"({100 * c['fraction']:.1f} %)</strong>.</p>"
        + '<div class="row">'
        + _tally(c["by_type"], "failure type")
        + _tally(c["by_effector"], "effector")
        + "</div>"
    )


def simulation_section(doc: dict) -> str:
    """The HTML section of a ``simulation.json`` document (module docstring).

    Parameters
    ----------
    doc : dict
        ``simulation.json``.

    Returns
    -------
    str
    """
    b = doc["bounds"]
    parts = [
        f'<section id="simulation"><h2>Failures in time: {_e(doc["scenario"])}</h2>',
        f"<p>{_e(doc['vehicle'])} in closed loop (LQR, allocator <code>{_e(doc['allocator'])}</code>), "
        f"{doc['duration_s']:g} s at a {1000 * doc['step_s']:g} ms step. Dynamic verdict: "
        f"|φ|, |θ| within {b['max_attitude_deg']:g}° of the reference, back within "
        f"{b['attitude_band_deg']:g}° and {b['rate_band_deg_s']:g}°/s in {b['max_recovery_s']:g} s, "
        f"and a new trim at the reference (effort deficit within {100 * b['effort_tolerance']:g} %).</p>",
    ]
    not_met = doc["not_met"]
    if not_met["count"]:
        names = "; ".join(not_met["runs"][:8]) + ("; ..." if len(not_met["runs"]) > 8 else "")
        parts.append(f'<p><strong class="unmet">DYNAMIC VERDICT NOT MET: {_e(names)}</strong></p>')
    if doc["runs"]:
        parts.append(_runs(doc))
    parts.append(_campaign(doc))
    parts.append("</section>")
    return "".join(parts)
