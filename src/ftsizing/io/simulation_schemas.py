"""Schemas of ``ftsizing simulate``'s files: simulation.json, runs.csv, campaign.csv, history-<n>.csv.

Registered with the other commands' in :data:`ftsizing.io.output_schemas.OUTPUT_FILES`.
Angles are in degrees and rates in deg/s, as the fields' names say; effector positions
in the SI unit of each effector's input; a time that never comes (no recovery by the
end of the run) is ``null``.
"""

from __future__ import annotations

from ftsizing.io.schema_types import Column, boolean, by_effector, by_name, integer, names, num, obj, string

__all__ = ["CAMPAIGN_CSV", "HISTORY_CSV", "RUNS_CSV", "SIMULATION_JSON"]

SI = "SI"
_EFF = "effector"
_STATES = {
    "u": ("m/s", "forward velocity deviation from trim"),
    "v": ("m/s", "side velocity deviation"),
    "w": ("m/s", "vertical velocity deviation"),
    "p": ("deg/s", "roll rate"),
    "q": ("deg/s", "pitch rate"),
    "r": ("deg/s", "yaw rate"),
    "phi": ("deg", "roll angle φ deviation from trim"),
    "theta": ("deg", "pitch angle θ deviation"),
    "psi": ("deg", "heading ψ deviation"),
}

#: (key, JSON type, unit, description) of the metrics and verdict of one run.
_METRICS = [
    ("failures", "string", "1", "the run's failures in time (``none``: healthy)"),
    ("onset_s", "number", "s", "the first onset (null: no failure)"),
    ("latency_s", "number", "s", "fault detection latency"),
    ("peak_attitude_deg", "number", "deg", "largest |φ − φ_ref|, |θ − θ_ref| over the run"),
    ("peak_rate_deg_s", "number", "deg/s", "largest |p|, |q|, |r| deviation over the run"),
    ("recovery_time_s", "number", "s", "from the onset until back within the bands for good (null: never)"),
    ("trim_time_s", "number", "s", "from the onset to a new trim (null: none by the end)"),
    ("allocation_error_max_SI", "number", SI, "largest |ν_cmd − ν_achieved| over the run"),
    ("tracking_error_deg", "number", "deg", "RMS of |e_φ, e_θ, e_ψ| over the run"),
    ("effort_deficit", "number", "1", "final |F(δ) − F(δ0)| / ν_max, largest axis"),
    ("within_envelope", "boolean", "1", "the attitude stayed within max_attitude_deg"),
    ("recovered", "boolean", "1", "back within the bands within max_recovery_s"),
    ("trimmed", "boolean", "1", "a new trim at the reference condition (effort deficit within tolerance)"),
    ("passed", "boolean", "1", "the dynamic verdict: within the envelope, recovered and trimmed"),
]
_NULLABLE = ("onset_s", "recovery_time_s", "trim_time_s")


def _typed(kind: str, unit: str, description: str, null: bool) -> dict:
    if kind == "string":
        return string(description, null=null)
    if kind == "boolean":
        return boolean(description, null=null)
    if kind == "integer":
        return integer(description, null=null)
    return num(description, unit, null=null)


_ROW_PROPERTIES = {k: _typed(t, u, d, k in _NULLABLE) for k, t, u, d in _METRICS}
_ROW_PROPERTIES["allocation_error_SI"] = by_name(
    num("RMS of ν_cmd − ν_achieved on the axis", SI), "allocation error per authority axis", "axis"
)
_ROW_PROPERTIES["saturated_time_s"] = by_effector(
    num("time at a position limit or at the rate limit", "s"), "time saturated per effector"
)
_RUN = obj(
    "one failure run", {"run": integer("run number, from 1, in the section's order"), **_ROW_PROPERTIES}
)
_TALLY = obj(
    "runs and runs passed",
    {
        "runs": integer("scenarios"),
        "passed": integer("scenarios whose dynamic verdict passed"),
        "fraction": num("passed / runs"),
    },
)
_CAMPAIGN = obj(
    "the randomised campaign, summarised",
    {
        "count": integer("scenarios N"),
        "passed": integer("scenarios whose dynamic verdict passed"),
        "fraction": num("passed / count"),
        "seed": integer("seed of the generator"),
        "onset_s": {
            "type": "array",
            "items": {"type": "number"},
            "unit": "s",
            "description": "range of the onsets",
        },
        "types": names("failure types drawn from"),
        "latency_s": num("fault detection latency of every scenario", "s"),
        "by_type": by_name(_TALLY, "per failure type", "failure type"),
        "by_effector": by_effector(_TALLY, "per effector"),
        "by_type_effector": by_name(by_effector(_TALLY, "per effector"), "per failure type", "failure type"),
    },
    null=True,
)
SIMULATION_JSON = obj(
    "closed-loop runs of a scenario's simulation: section under failures in time",
    {
        "scenario": string("scenario name"),
        "vehicle": string("the vehicle simulated"),
        "allocator": string("the allocator in the loop"),
        "duration_s": num("length of every run", "s"),
        "step_s": num("step of the flight computer and the integration", "s"),
        "bounds": obj(
            "bounds of the dynamic verdict",
            {
                "max_attitude_deg": num("envelope on |φ − φ_ref|, |θ − θ_ref|", "deg"),
                "max_recovery_s": num("largest recovery time", "s"),
                "attitude_band_deg": num("recovered: attitude band", "deg"),
                "rate_band_deg_s": num("recovered: rate band", "deg/s"),
                "trim_rate_deg_s": num("a new trim: rates within", "deg/s"),
                "trim_acceleration_m_s2": num("a new trim: accelerations within", "m/s**2"),
                "effort_tolerance": num("largest final effort deficit (fraction of the range)"),
            },
        ),
        "effectors": names("effector names"),
        "authority_axes": names("axes of the virtual control"),
        "runs": {"type": "array", "description": "the failure runs", "items": _RUN},
        "campaign": _CAMPAIGN,
        "not_met": obj(
            "the runs whose dynamic verdict did not pass",
            {"count": integer("how many names follow"), "runs": names("run n: failures; campaign: k of N")},
        ),
    },
)


def _columns(extra: tuple = ()) -> tuple:
    cols = [*extra]
    for key, kind, unit, desc in _METRICS:
        cols.append(Column(key, key, kind, unit, desc))
    cols.append(
        Column("saturated_time_{effector}_s", "saturated_time_s", "number", "s", "time saturated", per=_EFF)
    )
    return tuple(cols)


RUNS_CSV = _columns((Column("run", "run", "integer", "1", "run number, from 1"),))
CAMPAIGN_CSV = _columns(
    (
        Column("run", "run", "integer", "1", "scenario number, from 1, in the generator's order"),
        Column("type", "type", "string", "1", "failure type"),
        Column("effector", "effector", "string", "1", "the failed effector"),
        Column("end_s", "end_s", "number", "s", "end of a temporary fault (empty: permanent)"),
        Column("permanent", "permanent", "boolean", "1", "the fault lasts to the end"),
    )
)
HISTORY_CSV = (
    Column("t_s", "t", "number", "s", "time"),
    *[Column(f"{k}_{u.replace('/', '_')}", k, "number", u, d) for k, (u, d) in _STATES.items()],
    *[
        Column(f"{k}_ref_{u.replace('/', '_')}", f"{k}_ref", "number", u, f"reference of {k}")
        for k, (u, _) in _STATES.items()
    ],
    Column("position_{effector}{unit}", "position", "number", "effector", "effector position (SI)", per=_EFF),
    Column(
        "command_{effector}{unit}",
        "command",
        "number",
        "effector",
        "position the allocator asked for",
        per=_EFF,
    ),
    Column("saturated_{effector}", "saturated", "boolean", "1", "at a position or rate limit", per=_EFF),
    Column("detected", "detected", "boolean", "1", "the allocator uses the failure-revised model"),
)
