"""Fault-tolerant sizing: the sizing allocation of eq 52 (exact), the paper's baseline, studies."""

from ftsizing.sizing.baseline import size_case_multistart
from ftsizing.sizing.conditions import ConditionSizingStudy, size, size_conditions
from ftsizing.sizing.problem import EPSILON, INDICES, LAMBDA, SizingResult, size_case
from ftsizing.sizing.study import SizingStudy

__all__ = [
    "EPSILON",
    "INDICES",
    "LAMBDA",
    "ConditionSizingStudy",
    "SizingResult",
    "SizingStudy",
    "size",
    "size_case",
    "size_case_multistart",
    "size_conditions",
]
