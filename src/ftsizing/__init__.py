"""ftsizing: fault tolerance of over-actuated aircraft.

Controllability under effector failures (ACAI, XACAI, rank test), fault-tolerant
sizing (sizing allocation, K_max, an OpenMDAO/FAST-OAD loop) and the evaluation
of control allocators on attainable force and moment sets.
"""

import importlib
import warnings

#: The one source of the version: pyproject.toml reads it (``[tool.setuptools.dynamic]``).
__version__ = "0.1.0"

#: Public name -> the module defining it, imported on first access (PEP 562): ``import
#: ftsizing`` stays cheap, so that a command imports only what it uses.
_EXPORTS = {
    "Assessment": "ftsizing.controllability.assessment",
    "Effector": "ftsizing.model.vehicle",
    "EffectorDynamics": "ftsizing.model.effector_dynamics",
    "EffectorFailure": "ftsizing.model.failures",
    "FailureCase": "ftsizing.model.failures",
    "FlightCondition": "ftsizing.model.vehicle",
    "INDICES": "ftsizing.controllability.indices",
    "IndexDefinition": "ftsizing.controllability.indices",
    "InfeasibleError": "ftsizing.io.errors",
    "InputError": "ftsizing.io.errors",
    "Scenario": "ftsizing.model.scenario",
    "SimulationResult": "ftsizing.dynamics.simulate",
    "SizingResult": "ftsizing.sizing",
    "TimedFailure": "ftsizing.model.failures_in_time",
    "TimedFailureCase": "ftsizing.model.failures_in_time",
    "Vehicle": "ftsizing.model.vehicle",
    "Zonotope": "ftsizing.allocation.attainable",
    "acai": "ftsizing.controllability.authority",
    "assess": "ftsizing.controllability.assessment",
    "coverage": "ftsizing.allocation.evaluation",
    "enumerate_cases": "ftsizing.model.failures",
    "evaluate_allocators": "ftsizing.allocation.study",
    "exact_index": "ftsizing.controllability.exact_index",
    "get_index": "ftsizing.controllability.indices",
    "load_scenario": "ftsizing.controllability.indices.scenario",
    "load_vehicle": "ftsizing.model.load",
    "max_exact_index": "ftsizing.controllability.exact_index",
    "max_xacai": "ftsizing.controllability.max_xacai",
    "pbh_rank": "ftsizing.controllability.rank",
    "reference_index": "ftsizing.controllability.indices",
    "register_index": "ftsizing.controllability.indices",
    "requiring": "ftsizing.controllability.indices",
    "run_assessment": "ftsizing.controllability.assessment",
    "simulate": "ftsizing.dynamics.simulate",
    "simulate_many": "ftsizing.dynamics.simulate",
    "size": "ftsizing.sizing",
    "size_case": "ftsizing.sizing",
    "trim": "ftsizing.controllability.trim",
    "trim_case": "ftsizing.controllability.trim",
    "xacai": "ftsizing.controllability.authority",
}

__all__ = [
    "INDICES",
    "Assessment",
    "Effector",
    "EffectorDynamics",
    "EffectorFailure",
    "FailureCase",
    "FlightCondition",
    "IndexDefinition",
    "InfeasibleError",
    "InputError",
    "Scenario",
    "SimulationResult",
    "SizingResult",
    "TimedFailure",
    "TimedFailureCase",
    "Vehicle",
    "Zonotope",
    "acai",
    "assess",
    "coverage",
    "enumerate_cases",
    "evaluate_allocators",
    "exact_index",
    "get_index",
    "load_scenario",
    "load_vehicle",
    "max_exact_index",
    "max_xacai",
    "pbh_rank",
    "reference_index",
    "register_index",
    "requiring",
    "run_assessment",
    "simulate",
    "simulate_many",
    "size",
    "size_case",
    "trim",
    "trim_case",
    "xacai",
]


#: Deprecated public name -> the public name replacing it; using the old name warns.
_DEPRECATED = {"Study": "Scenario"}


def __getattr__(name: str) -> object:
    if name in _DEPRECATED:
        new = _DEPRECATED[name]
        warnings.warn(
            f"ftsizing.{name} is deprecated: use ftsizing.{new} (what load_scenario returns)",
            DeprecationWarning,
            stacklevel=2,
        )
        return __getattr__(new)
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'ftsizing' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
