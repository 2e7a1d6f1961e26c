"""What runs the groups: one loop run, a design of experiments, an optimisation, MPI start-up.

Kept free of imports here: :mod:`ftsizing.mdao` imports
:mod:`~ftsizing.mdao.drivers.mpi_env` before OpenMDAO (which starts MPI on import
under ``mpirun``).
"""
