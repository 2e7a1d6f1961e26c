"""ftsizing: fault tolerance of over-actuated aircraft.

Controllability under effector failures (ACAI, XACAI, rank test), fault-tolerant
sizing (sizing allocation, K_max, an OpenMDAO/FAST-OAD loop) and the evaluation
of control allocators on attainable force and moment sets.
"""

from ftsizing.allocation.attainable import Zonotope
from ftsizing.allocation.evaluation import coverage
from ftsizing.allocation.study import evaluate_allocators
from ftsizing.controllability.assessment import Assessment, assess, run_assessment
from ftsizing.controllability.authority import acai, max_xacai, pbh_rank, xacai
from ftsizing.controllability.exact_index import exact_index, max_exact_index
from ftsizing.controllability.trim import trim, trim_case
from ftsizing.io.errors import InfeasibleError, InputError
from ftsizing.model.failures import EffectorFailure, FailureCase, enumerate_cases
from ftsizing.model.load import load_vehicle
from ftsizing.model.scenario import Study, load_scenario
from ftsizing.model.vehicle import Effector, FlightCondition, Vehicle
from ftsizing.sizing import SizingResult, size, size_case

__version__ = "0.1.0"

__all__ = [
    "Assessment",
    "Effector",
    "EffectorFailure",
    "FailureCase",
    "FlightCondition",
    "InfeasibleError",
    "InputError",
    "SizingResult",
    "Study",
    "Vehicle",
    "Zonotope",
    "acai",
    "assess",
    "coverage",
    "enumerate_cases",
    "evaluate_allocators",
    "exact_index",
    "load_scenario",
    "load_vehicle",
    "max_exact_index",
    "max_xacai",
    "pbh_rank",
    "run_assessment",
    "size",
    "size_case",
    "trim",
    "trim_case",
    "xacai",
]
