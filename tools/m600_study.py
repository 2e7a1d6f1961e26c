"""The M600 multirotor study (issue 10 item 3): what fault tolerance costs each rotor layout.

For each layout (scenarios/m600_*.yaml, written by tools/make_m600.py) the loop of
Fig. 2 runs to convergence in hover with every single-rotor loss; the table compares
the MTOW without fault tolerance (the initial sizing, K = 1: the vehicle's mass)
with the converged MTOW (K_max over the sizable losses), and says which losses
cannot be sized at all. Run: python tools/m600_study.py (prints the Markdown table
of docs/m600_study.md); tests/test_mdao_conditions.py checks it.
"""

from __future__ import annotations

LAYOUTS = ("m600_pnpnpn", "m600_ppnnpn", "m600_octo")


def study_rows(layouts=LAYOUTS) -> list[dict]:
    """One row per layout: MTOW without/with fault tolerance, K_max, driver, unmet losses."""
    from ftsizing.mdao import run_mdao

    rows = []
    for name in layouts:
        r = run_mdao(name)
        kmax = max(r.K_max.values())
        driver = next(
            (
                f"{p['failure']} @ {p['condition']}"
                for n, p in r.driver_pairs.items()
                if p is not None and r.K_max[n] == kmax
            ),
            None,
        )
        rows.append(
            {
                "layout": name,
                "rotors": r.setup.vehicle.m,
                "converged": r.converged,
                "iterations": r.iterations,
                "mtow_without_kg": r.setup.design["data:weight:mtow"],
                "mtow_with_kg": r.MTOW,
                "k_max": kmax,
                "driver": driver,
                "fault_tolerance": r.fault_tolerance,
                "met": r.met,
                "unmet": r.unmet,
                "unmet_failures": [u["failure"] for u in r.unmet_pairs()],
                "rho_ref": r.cases.meta["rho_ref"]["hover"],
            }
        )
    return rows


def markdown(rows) -> str:
    """The table of docs/m600_study.md."""
    lines = [
        "| layout | rotors | MTOW without FT (kg) | MTOW with FT (kg) | ΔMTOW | K_max | driver "
        "| outcome | losses not sizable |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        unmet = r["fault_tolerance"] == "unmet"
        with_ft = "— (none sizable)" if unmet else f"{r['mtow_with_kg']:.3f}"
        delta = "—" if unmet else f"{100 * (r['mtow_with_kg'] / r['mtow_without_kg'] - 1):+.2f} %"
        k = "—" if unmet else f"{r['k_max']:.3f}"
        lines.append(
            f"| {r['layout']} | {r['rotors']} | {r['mtow_without_kg']:.3f} | {with_ft} | "
            f"{delta} | {k} | {r['driver'] or '—'} | **{r['fault_tolerance']}** "
            f"({r['met']} of {r['met'] + r['unmet']} met) | "
            f"{', '.join(r['unmet_failures']) or 'none'} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(markdown(study_rows()), end="")
