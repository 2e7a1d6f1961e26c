"""Exit statuses of the ``ftsizing`` commands: one meaning each, the same in every command.

=======  ==============================================================================
status   meaning
=======  ==============================================================================
0        everything asked was answered and every requirement is met
2        refused before any work, nothing written (one line names the file and field)
3        answered, and some requirement is not met or some case is uncontrollable: every
         output is written and the summary counts and names them (``--allow-unmet``: 0)
4        an output could not be written during the run (disk full, permissions)
130      interrupted (Ctrl-C)
=======  ==============================================================================

A command's answer is summed up as an :class:`Outcome`: the failure cases it found
uncontrollable and the requirements it could not meet. The words (controllable,
screened, sized, met) are defined once in ``docs/exit_status.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "EXIT_DONE",
    "EXIT_INTERRUPTED",
    "EXIT_NOT_WRITTEN",
    "EXIT_PIPE_CLOSED",
    "EXIT_REFUSED",
    "EXIT_STATUS",
    "EXIT_UNMET",
    "Outcome",
    "add_allow_unmet",
    "assessment_outcome",
    "doe_outcome",
    "loop_outcome",
    "sizing_outcome",
    "unmet_outcome",
    "verdicts_outcome",
]

EXIT_DONE = 0
EXIT_REFUSED = 2
EXIT_UNMET = 3
EXIT_NOT_WRITTEN = 4
EXIT_INTERRUPTED = 130
#: Stdout is a pipe its reader closed (128 + SIGPIPE, the shell's convention).
EXIT_PIPE_CLOSED = 141

#: Exit status -> meaning (``ftsizing --help`` prints it; docs/exit_status.md is the table).
EXIT_STATUS = {
    EXIT_DONE: "everything asked was answered and every requirement is met",
    EXIT_REFUSED: "refused before any work, nothing written: bad input (a file, a field or an "
    "option; one line names it) or an output path that cannot be written",
    EXIT_UNMET: "answered, and some requirement is not met or some failure case is uncontrollable "
    "(every output is written; the summary counts and names them; --allow-unmet exits 0)",
    EXIT_NOT_WRITTEN: "an output could not be written during the run (disk full, permissions)",
    EXIT_INTERRUPTED: "interrupted (Ctrl-C)",
    EXIT_PIPE_CLOSED: "the output pipe closed early (`ftsizing schema | head`): stop quietly, as "
    "SIGPIPE does",
}

#: At most this many names per summary line (then "...").
NAMES_SHOWN = 5


def add_allow_unmet(parser) -> None:
    """``--allow-unmet``: exit 0, not 3, when a case is uncontrollable or a requirement not met."""
    parser.add_argument(
        "--allow-unmet",
        action="store_true",
        help=f"exit 0 even when a failure case is uncontrollable or a requirement is not met "
        f"(default: exit {EXIT_UNMET} after writing every output)",
    )


def _names(names) -> str:
    shown = "; ".join(names[:NAMES_SHOWN])
    return shown + ("; ..." if len(names) > NAMES_SHOWN else "")


@dataclass(frozen=True)
class Outcome:
    """What a command's answer falls short of: uncontrollable cases and requirements not met.

    Attributes
    ----------
    cases : int
        Failure cases the command answered (the denominator of the summary).
    uncontrollable : tuple of str
        The cases whose verdict is uncontrollable (full rank and max index over
        1 ≤ K ≤ k_cap ≥ α_min ρ_ref fails, or fewer than n − 1 effectors are left).
    unmet : tuple of str
        The requirements not met: a controllable case a sizing requirement α could not
        size, a point of a DOE or a loop that sized no case, a loop that did not converge.
    """

    cases: int = 0
    uncontrollable: tuple[str, ...] = ()
    unmet: tuple[str, ...] = ()

    @property
    def met(self) -> bool:
        """Every case controllable and every requirement met."""
        return not self.uncontrollable and not self.unmet

    def status(self, allow_unmet: bool = False) -> int:
        """:data:`EXIT_DONE`, or :data:`EXIT_UNMET` when not :attr:`met` and not ``allow_unmet``."""
        return EXIT_DONE if self.met or allow_unmet else EXIT_UNMET

    def lines(self, allow_unmet: bool = False, *, name_unmet: bool = True) -> list[str]:
        """The summary's last lines: the counts and names, then the exit status they give.

        ``name_unmet``: name the requirements not met (false where the command has
        printed them already, case by case); they are counted either way.
        """
        lines = []
        if self.uncontrollable:
            lines.append(
                f"UNCONTROLLABLE: {len(self.uncontrollable)} of {self.cases} failure case(s): "
                + _names(self.uncontrollable)
            )
        if self.unmet and name_unmet:
            lines.append(f"REQUIREMENT NOT MET: {len(self.unmet)}: " + _names(self.unmet))
        if not self.met:
            lines.append(
                f"exit status {self.status(allow_unmet)}: answered, {len(self.uncontrollable)} "
                f"uncontrollable case(s), {len(self.unmet)} requirement(s) not met"
                + (" (--allow-unmet)" if allow_unmet else "; --allow-unmet exits 0")
            )
        return lines

    def __add__(self, other: Outcome) -> Outcome:
        return Outcome(
            self.cases + other.cases, self.uncontrollable + other.uncontrollable, self.unmet + other.unmet
        )


# ------------------------------------------------ the outcome of each command's answer
def _case_name(row: dict, several_vehicles: bool) -> str:
    name = str(row.get("failure") or row.get("failures"))
    if row.get("condition"):
        name += f" @ {row['condition']}"
    return name + (f" ({row['vehicle']})" if several_vehicles and row.get("vehicle") else "")


def assessment_outcome(rows) -> Outcome:
    """``assess``: the rows (of ``--json``) whose verdict ``controllable`` is false."""
    rows = list(rows)
    several = len({r["vehicle"] for r in rows}) > 1
    return Outcome(len(rows), tuple(_case_name(r, several) for r in rows if not r["controllable"]))


def verdicts_outcome(assessed: list[dict]) -> Outcome:
    """``run``'s assessments (``summary.json``'s ``assessment``): a false verdict is uncontrollable.

    Named ``failures (vehicle)``, after ``scenario:`` when there are several assessments.
    """

    def name(a, row, vehicle):
        scenario = f"{a['scenario']}: " if len(assessed) > 1 else ""
        return scenario + row["failures"] + (f" ({vehicle})" if len(a["vehicles"]) > 1 else "")

    cells = [
        (name(a, row, v), ok)
        for a in assessed
        for row in a["verdicts"]
        for v, ok in row.items()
        if v != "failures" and ok is not None
    ]
    return Outcome(len(cells), tuple(n for n, ok in cells if not ok))


def sizing_outcome(doc: dict, *, screening: bool = True) -> Outcome:
    """``size`` (``sizing.json``): the screened cases found uncontrollable, the unmet requirements.

    ``screening``: count the screening's uncontrollable cases (``run`` leaves them out
    when its own assessment of the scenario already answered them).
    """
    screened = doc["screened"] if screening else []
    bad = tuple(_case_name(s, False) for s in screened if not s["controllable"])
    return Outcome(len(screened), bad) + unmet_outcome(doc["unmet"])


def loop_outcome(mdao: dict) -> Outcome:
    """``run``'s MDAO loop (``summary.json``'s ``mdao``): what keeps it from being a design.

    A screened-in case it could not size (``cases_not_met``), no case sized at all
    (K_max = 1 is then the initial sizing), or no convergence (the MTOW is not a design).
    """
    unmet = [f"loop: {f} (not sized)" for f in mdao.get("cases_not_met", [])]
    if mdao.get("cases_total") and not mdao.get("cases_sized"):
        unmet.append("loop: no failure case sized")
    if not mdao.get("converged", True):
        unmet.append(f"loop: not converged in {mdao.get('iterations', '?')} iterations")
    return Outcome(0, (), tuple(unmet))


def unmet_outcome(unmet: dict) -> Outcome:
    """The requirements not met of a sizing (``sizing.json``'s ``unmet``), one name per scenario."""
    names = tuple(
        f"{f} ({u['index'].upper()} case {u['case']}, alpha {u['alpha']:g})"
        for u in unmet["cases"]
        for f in u["failures"]
    )
    if unmet["count"] and not names:  # counted without names
        names = (f"{unmet['count']} sizing scenario(s)",)
    return Outcome(0, (), names)


def doe_outcome(rows: list[dict], met_name: str) -> Outcome:
    """``doe`` (``doe.json``'s rows): the points at which the loop sized no failure case."""
    return Outcome(
        0, (), tuple(f"DOE point {r['index']}: no failure case sized" for r in rows if r.get(met_name) == 0)
    )
