"""OpenMDAO components of the sizing paper's XDSM (Fig. 2), the groups that loop them, their drivers.

=======================  ===================================================
``boxes``                one module per XDSM box, each a thin OpenMDAO wrapper
                         over the numeric core (below)
``disciplines``          the loop's physics free of OpenMDAO: effector sizing
                         and masses, drag polar, calibration, margins
``groups``               :class:`FaultTolerantSizing` (the loop, NonlinearBlockGS),
                         :class:`~ftsizing.mdao.groups.fault_tolerant_design.FaultTolerantDesign`
                         (the constraint form)
``drivers``              :func:`run_mdao` (one run, :class:`MdaoResult`), the
                         design of experiments, the optimisation, MPI start-up
``design``               :class:`MdaoSetup`: a scenario's ``mdao:`` section read,
                         the initial design calibrated
``points``, ``variables``  the FAST-OAD names of the variables (per flight condition)
=======================  ===================================================

Each box is a component with local variable names (``mtow``, ``Bl``, ``k_max``)
and declared options (the vehicle, the cases, k_cap, the index, ...); the groups
promote its local names under their FAST-OAD names with OpenMDAO's aliases,
``promotes=box.promotes(key)``, one subgroup per flight condition
(:mod:`ftsizing.mdao._base`). The classes below are the boxes under their
FAST-OAD names (thin groups that read the scenario: what FAST-OAD registers);
each module's ``...Comp`` class is the component itself. The boxes
(``boxes.<module>``):

=======================  ===================================================
``initial_sizing``       :class:`InitialEffectorSizing` — MTOW, T/W, geometry, K_max → specs
``effectiveness``        :class:`ControlEffectiveness` — specs → B_l, B_nl, limits (eq 34-37)
``nominal_trim``         :class:`NominalTrim` — mass → drag → u0 (eq 11), δ0 (eq 48)
``xacai``                :class:`XACAIPerFailure` — ρ_ref, XACAI per case, screening
``sizing_allocation``    :class:`SizingAllocation` — K, δ0' per case (eq 52)
``kmax``                 :class:`KmaxAggregation` — K_max (eq 53)
``mass``                 :class:`EffectorMass`, :class:`MaximumTakeoffWeight`
``failure_rank``         :class:`FailureTrimAndRank` — PBH rank on A' after convergence
=======================  ===================================================

The set-up (``design``, ``configuration_setup``, ``points``, ``variables`` and
``_base``, the local names and the scenario option) stays at this top level: every
subpackage imports it, and it imports none of them but ``disciplines``.
"""

from ftsizing.mdao.drivers.mpi_env import single_node_transport

single_node_transport()  # before OpenMDAO imports mpi4py (MPI_Init) under mpirun

from ftsizing.mdao._base import vehicle_from_arrays  # noqa: E402
from ftsizing.mdao.boxes.effectiveness import ControlEffectiveness  # noqa: E402
from ftsizing.mdao.boxes.failure_rank import FailureTrimAndRank  # noqa: E402
from ftsizing.mdao.boxes.initial_sizing import InitialEffectorSizing  # noqa: E402
from ftsizing.mdao.boxes.kmax import KmaxAggregation  # noqa: E402
from ftsizing.mdao.boxes.mass import EffectorMass, MaximumTakeoffWeight  # noqa: E402
from ftsizing.mdao.boxes.nominal_trim import NominalTrim  # noqa: E402
from ftsizing.mdao.boxes.sizing_allocation import SizingAllocation  # noqa: E402
from ftsizing.mdao.boxes.xacai import XACAIPerFailure  # noqa: E402
from ftsizing.mdao.design import MdaoSetup, load_setup, setup_from_study  # noqa: E402
from ftsizing.mdao.drivers.run import MdaoResult, converged_study, run_mdao  # noqa: E402
from ftsizing.mdao.groups.sizing_loop import FaultTolerantSizing, SizingLoop  # noqa: E402

__all__ = [
    "ControlEffectiveness",
    "EffectorMass",
    "FailureTrimAndRank",
    "FaultTolerantSizing",
    "InitialEffectorSizing",
    "KmaxAggregation",
    "MaximumTakeoffWeight",
    "MdaoResult",
    "MdaoSetup",
    "NominalTrim",
    "SizingAllocation",
    "SizingLoop",
    "XACAIPerFailure",
    "converged_study",
    "load_setup",
    "run_mdao",
    "setup_from_study",
    "vehicle_from_arrays",
]
