"""ftsizing: fault tolerance of over-actuated aircraft.

Controllability under effector failures (ACAI, XACAI, rank test), fault-tolerant
sizing (sizing allocation, K_max, an OpenMDAO/FAST-OAD loop) and the evaluation
of control allocators on attainable force and moment sets.
"""

from ftsizing.assessment import Assessment, assess, run_assessment
from ftsizing.attainable import Zonotope
from ftsizing.authority import acai, max_xacai, pbh_rank, xacai
from ftsizing.errors import InfeasibleError, InputError
from ftsizing.evaluation import coverage, evaluate_allocators
from ftsizing.failures import EffectorFailure, FailureCase, enumerate_cases
from ftsizing.scenario import Study, load_scenario
from ftsizing.sizing import SizingResult, size, size_case
from ftsizing.trim import trim, trim_case
from ftsizing.vehicle import Effector, FlightCondition, Vehicle, load_vehicle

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
    "load_scenario",
    "load_vehicle",
    "max_xacai",
    "pbh_rank",
    "run_assessment",
    "size",
    "size_case",
    "trim",
    "trim_case",
    "xacai",
]
