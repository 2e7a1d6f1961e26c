"""OpenMDAO components of the sizing paper's XDSM (Fig. 2) and the group that loops them.

One module per box, each a thin wrapper over the numeric core:

=======================  ===================================================
``initial_sizing``       :class:`InitialEffectorSizing` — MTOW, T/W, geometry, K_max → specs
``effectiveness``        :class:`ControlEffectiveness` — specs → B_l, B_nl, limits (eq 34-37)
``nominal_trim``         :class:`NominalTrim` — mass → drag → u0 (eq 11), δ0 (eq 48)
``xacai``                :class:`XACAIPerFailure` — ρ_ref, XACAI per case, screening
``sizing_allocation``    :class:`SizingAllocation` — K, δ0' per case (eq 52)
``kmax``                 :class:`KmaxAggregation` — K_max (eq 53)
``mass``                 :class:`EffectorMass`, :class:`MaximumTakeoffWeight`
``failure_rank``         :class:`FailureTrimAndRank` — PBH rank on A' after convergence
``group``                :class:`FaultTolerantSizing` — the loop, NonlinearBlockGS
=======================  ===================================================

``design`` reads a scenario's ``mdao:`` section and calibrates the initial
design; ``points`` names the variables of each flight condition (a scenario's
``conditions:``: one subgroup of per-condition boxes each, K_max over conditions ×
cases); ``run`` runs the group and collects an :class:`MdaoResult`.
"""

from ftsizing.mdao.mpi_env import single_node_transport

single_node_transport()  # before OpenMDAO imports mpi4py (MPI_Init) under mpirun

from ftsizing.mdao.design import MdaoSetup, load_setup, setup_from_study  # noqa: E402
from ftsizing.mdao.effectiveness import ControlEffectiveness  # noqa: E402
from ftsizing.mdao.failure_rank import FailureTrimAndRank  # noqa: E402
from ftsizing.mdao.group import FaultTolerantSizing, SizingLoop  # noqa: E402
from ftsizing.mdao.initial_sizing import InitialEffectorSizing  # noqa: E402
from ftsizing.mdao.kmax import KmaxAggregation  # noqa: E402
from ftsizing.mdao.mass import EffectorMass, MaximumTakeoffWeight  # noqa: E402
from ftsizing.mdao.nominal_trim import NominalTrim  # noqa: E402
from ftsizing.mdao.run import MdaoResult, converged_study, run_mdao  # noqa: E402
from ftsizing.mdao.sizing_allocation import SizingAllocation  # noqa: E402
from ftsizing.mdao.xacai import XACAIPerFailure  # noqa: E402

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
]
