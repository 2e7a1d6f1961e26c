"""The parts of OpenMDAO the sizing loop uses, imported from their own modules.

``import openmdao.api`` imports all of OpenMDAO: its surrogate models, optimisers,
visualisation and test utilities, about a quarter of a second of CPU per process
(per rank under ``mpirun``) that a DOE or a run of the loop never uses. The boxes,
groups and drivers import this module as ``om`` instead
(``from ftsizing.mdao import openmdao_core as om``): the names are OpenMDAO's own
classes, the same objects ``openmdao.api`` exports, so ``om.ExplicitComponent`` here
*is* ``openmdao.api.ExplicitComponent`` (and ``om.System``, which ``openmdao.api`` does
not export, is ``openmdao.core.system.System``, the base of both).

Measured with ``python -X importtime`` and in docs/performance.md, "The fixed cost
of a run". A name the loop comes to need is added here, from the module that
defines it (``openmdao/api.py`` says which).
"""

from openmdao.components.ks_comp import KSComp
from openmdao.core.analysis_error import AnalysisError
from openmdao.core.explicitcomponent import ExplicitComponent
from openmdao.core.group import Group
from openmdao.core.problem import Problem
from openmdao.core.system import System
from openmdao.drivers.doe_driver import DOEDriver
from openmdao.drivers.doe_generators import FullFactorialGenerator
from openmdao.recorders.case_reader import CaseReader
from openmdao.recorders.sqlite_recorder import SqliteRecorder
from openmdao.solvers.linear.direct import DirectSolver
from openmdao.solvers.nonlinear.nonlinear_block_gs import NonlinearBlockGS

__all__ = [
    "AnalysisError",
    "CaseReader",
    "DOEDriver",
    "DirectSolver",
    "ExplicitComponent",
    "FullFactorialGenerator",
    "Group",
    "KSComp",
    "NonlinearBlockGS",
    "Problem",
    "SqliteRecorder",
    "System",
]
