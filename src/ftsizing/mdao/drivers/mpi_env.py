"""Open MPI's start-up on one node: no libfabric probe when every rank is on this machine.

``MPI_Init`` under Open MPI 5 opens every byte-transfer layer it was built with,
and its ``ofi`` component (libfabric) probes the network providers first, which
costs each rank about as much as the whole 2-rank DOE's set-up (measured in
docs/performance.md). Ranks on one node talk
through shared memory (``sm``) and never use it. :func:`single_node_transport`
therefore excludes it (``OMPI_MCA_btl=^ofi``: every other component, ``tcp``
included, stays available) when, before MPI starts:

* the process was launched by Open MPI's ``mpirun`` (``OMPI_COMM_WORLD_SIZE`` set),
* every rank is on this node (``OMPI_COMM_WORLD_LOCAL_SIZE`` equals it), and
* the user chose no byte-transfer layers (``OMPI_MCA_btl`` unset; ``mpirun --mca
  btl ...`` sets it, and is then kept).

A job across nodes, another MPI, or a serial run is left as it is. Called by
:mod:`ftsizing.mdao` before OpenMDAO (which starts MPI on import under ``mpirun``).
"""

from __future__ import annotations

import os

__all__ = ["single_node_transport"]


def single_node_transport(environ=None) -> bool:
    """Exclude Open MPI's ``ofi`` transport for a one-node job (see the module notes); whether it did.

    ``environ``: the mapping to read and change (default: ``os.environ``).
    """
    env = os.environ if environ is None else environ
    size = env.get("OMPI_COMM_WORLD_SIZE")
    if not size or env.get("OMPI_COMM_WORLD_LOCAL_SIZE") != size or "OMPI_MCA_btl" in env:
        return False
    env["OMPI_MCA_btl"] = "^ofi"
    return True
