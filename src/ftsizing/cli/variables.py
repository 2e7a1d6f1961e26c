"""``ftsizing variables SCENARIO``: the inputs and outputs of a scenario's sizing loop.

A ``doe:`` (or ``optimisation:``) section names its design variables and responses by
their FAST-OAD names. This command sets the scenario's loop up (the OpenMDAO problem
``ftsizing run`` and ``ftsizing doe`` build, nothing is run) and lists, from
``get_io_metadata``:

* the **inputs** a design variable may be: the loop's promoted inputs that no box
  computes, with their units, the scenario's value (the default of a DOE case), their
  physical domain (:func:`ftsizing.model.domains.domain_of`: DOE bounds must lie in
  it) and description;
* the **outputs** a response may be.

``tools/make_variable_docs.py`` writes the same tables, for the scenarios of
:data:`DOC_SCENARIOS`, into ``docs/variables.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "DOC_SCENARIOS",
    "LoopVariable",
    "add_parser",
    "loop_variables",
    "variables_markdown",
    "variables_text",
]

#: The bundled scenarios docs/variables.md lists: one per way of giving a design (derivatives
#: of the sizing paper's hybrid; a multirotor, a fixed-wing and a quadplane configuration).
DOC_SCENARIOS = ("paper_case_study", "m600_hexacopter_hover", "fixed_wing_design", "fastuav_hybrid_cruise")
#: Arrays up to this size are shown whole; larger ones by their shape.
_SHOWN = 6


@dataclass(frozen=True)
class LoopVariable:
    """One promoted variable of the loop.

    Attributes
    ----------
    name : str
        FAST-OAD name (``data:geometry:arms:length``).
    io : {'input', 'output'}
        ``input``: a design variable may name it; ``output``: a response may.
    units : str or None
        OpenMDAO units; None when dimensionless.
    shape : tuple of int
    value : ndarray
        Inputs: the scenario's value. Outputs: OpenMDAO's initial value (not a result).
    domain : str
        Its physical domain and why (``> 0 (a length)``), or ``any``.
    description : str
        The ``desc`` of the box that declares it (empty when it has none).
    """

    name: str
    io: str
    units: str | None
    shape: tuple
    value: np.ndarray
    domain: str
    description: str


def _domain_text(name: str) -> str:
    from ftsizing.model.domains import domain_of

    d = domain_of(name)
    return f"{d} ({d.why})" if d.bounded else "any"


def _problem(scenario):
    """The scenario's loop in an ``om.Problem``, set up (as ``ftsizing run`` builds it)."""
    from ftsizing.mdao import FaultTolerantSizing, load_setup
    from ftsizing.mdao.drivers.reports import new_problem

    setup = load_setup(scenario)
    prob = new_problem()
    prob.model.add_subsystem("fts", FaultTolerantSizing(setup=setup), promotes=["*"])
    prob.setup()
    return prob


def _promoted(prob, io: str) -> dict[str, dict]:
    """Metadata by promoted name; of several boxes reading one input, the first with a desc."""
    out: dict[str, dict] = {}
    meta = prob.model.get_io_metadata(iotypes=io, metadata_keys=["units", "val", "desc", "shape"])
    for m in meta.values():
        seen = out.get(m["prom_name"])
        if seen is None or (not seen.get("desc") and m.get("desc")):
            out[m["prom_name"]] = m
    return out


def loop_variables(scenario) -> list[LoopVariable]:
    """The loop's free inputs, then its outputs, each sorted by name.

    Parameters
    ----------
    scenario : str or Path
        A bundled scenario name or a path; it needs an ``mdao:`` section.

    Returns
    -------
    list of LoopVariable

    Raises
    ------
    InputError
        The scenario does not load or has no loop.
    """
    prob = _problem(scenario)
    inputs, outputs = _promoted(prob, "input"), _promoted(prob, "output")
    rows = []
    for io, table in (("input", {k: v for k, v in inputs.items() if k not in outputs}), ("output", outputs)):
        for name in sorted(table):
            m = table[name]
            value = np.atleast_1d(np.asarray(m["val"], dtype=float))
            rows.append(
                LoopVariable(
                    name=name,
                    io=io,
                    units=m.get("units"),
                    shape=tuple(m.get("shape") or value.shape),
                    value=value,
                    domain=_domain_text(name),
                    description=(m.get("desc") or "").strip(),
                )
            )
    prob.cleanup()
    return rows


def _value_text(v: LoopVariable) -> str:
    """Inputs: the scenario's value (an array by its shape when large). Outputs: the shape."""
    if v.io == "output":
        return "x".join(map(str, v.shape)) or "1"
    flat = v.value.ravel()
    if flat.size == 1:
        return f"{flat[0]:.6g}"
    if flat.size <= _SHOWN:
        return "[" + ", ".join(f"{x:.6g}" for x in flat) + "]"
    return f"shape {v.shape}"


def _cells(v: LoopVariable) -> list[str]:
    return [v.name, v.units or "-", _value_text(v), v.domain, v.description]


_HEAD = {
    "input": ("name", "units", "value", "domain", "description"),
    "output": ("name", "units", "shape", "domain", "description"),
}
_TITLE = {
    "input": "Inputs (doe.design_variables, optimisation design variables)",
    "output": "Outputs (doe.responses, optimisation objective and constraints)",
}


def variables_text(rows: list[LoopVariable]) -> str:
    """The rows as two aligned plain-text tables (inputs, outputs)."""
    out = []
    for io in ("input", "output"):
        table = [list(_HEAD[io])] + [_cells(v) for v in rows if v.io == io]
        widths = [max(len(r[k]) for r in table) for k in range(4)]
        out.append(_TITLE[io] + ":")
        for r in table:
            out.append(("  " + "  ".join(c.ljust(w) for c, w in zip(r[:4], widths)) + "  " + r[4]).rstrip())
        out.append("")
    return "\n".join(out).rstrip() + "\n"


def _md_cell(text: str) -> str:
    return text.replace("|", "\\|") or " "


def variables_markdown(scenarios=DOC_SCENARIOS) -> str:
    """docs/variables.md: what the ``variables`` command lists, for each of ``scenarios``."""
    parts = [
        "# Variables of the sizing loop",
        "",
        "<!-- generated by tools/make_variable_docs.py from the loop's OpenMDAO metadata; do not edit -->",
        "",
        "A scenario's `doe:` section names its design variables and responses by the FAST-OAD "
        "names below. Which names exist depends on the scenario (its effector groups, its "
        "conditions): `ftsizing variables SCENARIO` prints this list for any scenario with an "
        "`mdao:` section, from the loop `ftsizing run` builds.",
        "",
        "* **Inputs** may be design variables. *value* is the scenario's (the loop's initial "
        "design). A design variable's `lower` and `upper` must lie inside its physical "
        "*domain*, or the scenario is refused when it loads.",
        "* **Outputs** may be responses; *shape* is their size (an array per effector, per "
        "failure case or both).",
        "* *units* are OpenMDAO's; `-` is dimensionless. A design variable may give other "
        "units of the same quantity (`units: mm`).",
        "",
    ]
    for name in scenarios:
        rows = loop_variables(name)
        parts += [f"## `{name}`", ""]
        for io in ("input", "output"):
            parts += [f"### {_TITLE[io]}", ""]
            head = _HEAD[io]
            parts.append("| " + " | ".join(head) + " |")
            parts.append("|" + "---|" * len(head))
            for v in rows:
                if v.io == io:
                    cells = [f"`{v.name}`", *(_md_cell(c) for c in _cells(v)[1:])]
                    parts.append("| " + " | ".join(cells) + " |")
            parts.append("")
    return "\n".join(parts).rstrip() + "\n"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "variables",
        help="list the sizing loop's inputs and outputs (for doe: and optimisation:)",
        description="Set up the scenario's sizing loop (nothing is run) and list its inputs, "
        "which doe: and optimisation: sections may vary, and its outputs, which they may "
        "record: FAST-OAD name, units, the scenario's value, physical domain, description.",
    )
    p.add_argument("scenario", metavar="SCENARIO", help="bundled scenario name or a YAML path (with mdao:)")
    p.add_argument("--markdown", action="store_true", help="print Markdown tables (as docs/variables.md)")
    p.set_defaults(func=_variables)


def _variables(args) -> int:
    if args.markdown:
        print(variables_markdown([args.scenario]), end="")
    else:
        print(variables_text(loop_variables(args.scenario)), end="")
    return 0
