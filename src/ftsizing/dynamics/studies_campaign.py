"""A GUAM-style randomised campaign, summarised by failure type and by effector.

:func:`ftsizing.dynamics.campaign.random_failures` draws, from a seed, N single-effector
failures in time (an effector, a type, an onset between 0.5 and 5, in s, a remaining effectiveness or
range in 30-98 %, half of them permanent), as NASA GUAM's ``Generate_Failures.m`` does.
:func:`run_campaign` flies them all in one batch on a vehicle with the studies'
actuators (:class:`~ftsizing.dynamics.studies.ClosedLoopSettings`), each run 20, in s, long, and
:func:`summarise` groups the verdicts: per group the number of runs, the fraction that
passed the dynamic verdict, the median and largest peak attitude deviation and the
median recovery time. The same seed gives the same scenarios, hence the same summary.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ftsizing.dynamics.campaign import random_failures
from ftsizing.dynamics.simulate import SimulationResult, simulate_many
from ftsizing.dynamics.studies import ClosedLoopSettings, nominal_gain, with_actuators
from ftsizing.model.load import load_vehicle

__all__ = ["CAMPAIGN_SETTINGS", "CampaignGroup", "campaign_table", "run_campaign", "summarise"]

#: The campaign's runs: 20 s each (GUAM's challenge problems), the studies' other defaults.
CAMPAIGN_SETTINGS = ClosedLoopSettings(duration=20.0)


@dataclass(frozen=True)
class CampaignGroup:
    """The runs of one failure type or one effector.

    Attributes
    ----------
    by, key : str
        ``"type"`` or ``"effector"``, and the group's type or effector name.
    runs : int
        Number of runs.
    passed : float
        Fraction that passed the dynamic verdict.
    median_peak, max_peak : float
        Median and largest peak attitude deviation, rad.
    median_recovery : float
        Median recovery time, s (inf when most runs never recover).
    """

    by: str
    key: str
    runs: int
    passed: float
    median_peak: float
    max_peak: float
    median_recovery: float


def run_campaign(
    vehicle: str = "hybrid_fw_vtol",
    count: int = 3000,
    *,
    seed: int = 0,
    settings: ClosedLoopSettings = CAMPAIGN_SETTINGS,
) -> list[SimulationResult]:
    """Draw ``count`` failures in time from ``seed`` and fly them in one batch.

    Parameters
    ----------
    vehicle : str
        A bundled vehicle or a model file (default: the sizing paper's hybrid).
    count : int
        Number of scenarios (3000: the campaign of the studies).
    seed : int
        Seed of the draw.
    settings : ClosedLoopSettings
        The closed loop (:data:`CAMPAIGN_SETTINGS` by default).

    Returns
    -------
    list of SimulationResult
        Metrics and verdicts only (no time histories).
    """
    v = with_actuators(load_vehicle(vehicle), settings)
    cases = random_failures(v, count, seed=seed, duration=settings.duration)
    return simulate_many(v, cases, gain=nominal_gain(v), keep_histories=False, **settings.run_options())


def _group(by: str, key: str, runs: list[SimulationResult]) -> CampaignGroup:
    peaks = np.array([r.metrics.peak_attitude for r in runs])
    recovery = np.array([r.metrics.recovery_time for r in runs])
    return CampaignGroup(
        by=by,
        key=key,
        runs=len(runs),
        passed=float(np.mean([r.verdict.passed for r in runs])),
        median_peak=float(np.median(peaks)),
        max_peak=float(peaks.max()),
        median_recovery=float(np.median(recovery)),
    )


def summarise(runs: list[SimulationResult]) -> list[CampaignGroup]:
    """The campaign's runs grouped by failure type, then by effector (each sorted by name).

    Parameters
    ----------
    runs : list of SimulationResult
        Single-failure runs (:func:`run_campaign`).

    Returns
    -------
    list of CampaignGroup
    """
    out = []
    for by, key_of in (
        ("type", lambda r: r.failures.failures[0].type),
        ("effector", lambda r: r.failures.failures[0].effector),
    ):
        groups: dict[str, list] = {}
        for r in runs:
            groups.setdefault(key_of(r), []).append(r)
        out += [_group(by, k, groups[k]) for k in sorted(groups)]
    return out


def _rec(t: float) -> str:
    return "∞" if math.isinf(t) else f"{t:.2f}"


def campaign_table(groups: list[CampaignGroup]) -> str:
    """The Markdown table of :func:`summarise`'s groups.

    Parameters
    ----------
    groups : list of CampaignGroup
        The groups.

    Returns
    -------
    str
    """
    lines = [
        "| by | group | runs | passed | median peak attitude | largest | median recovery, s |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for g in groups:
        lines.append(
            f"| {g.by} | {g.key} | {g.runs} | {g.passed:.0%} | {math.degrees(g.median_peak):.1f}° | "
            f"{math.degrees(g.max_peak):.1f}° | {_rec(g.median_recovery)} |"
        )
    return "\n".join(lines)
