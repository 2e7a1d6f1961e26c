"""A parallel DOE's cases handed to the ranks as they come free, not dealt in turn.

OpenMDAO's ``DOEDriver(run_parallel=True)`` deals the generator's cases out in
turn: with N ranks, rank r runs cases r, r + N, r + 2N, ... The loop's cases do
not cost the same (a design converges in more or fewer Gauss-Seidel passes), so
one rank may still be running its share while the others wait: on
``paper_case_study``'s 16-point Latin hypercube on 2 ranks, one rank finished its
eight cases 1.4 s after the other, a quarter of the run
(docs/performance.md, "The fixed cost of a run").

:class:`BalancedDOEDriver` runs the same cases, each exactly once, on the rank
that asks for one first: a counter in a window of memory shared by the ranks
(``MPI.Win.Allocate_shared``; an atomic fetch-and-add, which needs no work from
the rank that holds it) gives each free rank the index of the next case not yet
taken. The case itself is the generator's, so every case's values are the ones
the serial DOE computes; only which rank runs it changes. Each rank keeps the
indices it ran (:attr:`BalancedDOEDriver.case_indices`), in the order it
recorded them, which :func:`~ftsizing.mdao.drivers.doe.read_cases` needs to put
the recorded cases back in generator order.

A shared window needs every rank on one node; otherwise (or with more than one
process per model) the cases are dealt in turn, as OpenMDAO does, and
``case_indices`` says so all the same.
"""

from __future__ import annotations

import numpy as np

from ftsizing.mdao import openmdao_core as om

__all__ = ["BalancedDOEDriver", "SharedCounter"]


class SharedCounter:
    """A count shared by the ranks of one node: :meth:`take` returns 0, 1, 2, ... across them.

    Parameters
    ----------
    comm : mpi4py.MPI.Comm
        The ranks that share it; every rank on one node (see :meth:`on_one_node`).
    """

    def __init__(self, comm):
        from mpi4py import MPI

        self._mpi = MPI
        item = MPI.INT64_T.Get_size()
        self._win = MPI.Win.Allocate_shared(item if comm.rank == 0 else 0, item, comm=comm)
        if comm.rank == 0:
            memory, _ = self._win.Shared_query(0)
            np.frombuffer(memory, dtype=np.int64)[0] = 0
        comm.Barrier()  # the count is 0 before any rank takes one
        self._one, self._got = np.ones(1, np.int64), np.empty(1, np.int64)

    @classmethod
    def on_one_node(cls, comm) -> SharedCounter | None:
        """A counter for ``comm`` when all its ranks share one node's memory, else None (collective)."""
        from mpi4py import MPI

        node = comm.Split_type(MPI.COMM_TYPE_SHARED)
        together = node.size == comm.size
        node.Free()
        return cls(comm) if together else None

    def take(self) -> int:
        """The next index, atomically: no two calls on any ranks return the same one."""
        self._win.Lock(0, self._mpi.LOCK_SHARED)
        self._win.Fetch_and_op(self._one, self._got, 0, 0, self._mpi.SUM)
        self._win.Unlock(0)
        return int(self._got[0])

    def free(self) -> None:
        """Release the window (collective: every rank calls it once it has taken its last index)."""
        self._win.Free()


class BalancedDOEDriver(om.DOEDriver):
    """``om.DOEDriver`` whose parallel cases go to whichever rank is free (see the module notes).

    Attributes
    ----------
    case_indices : list of int
        After a run: the generator indices of the cases this rank ran, in the order
        it ran and recorded them (every index once across the ranks).
    """

    case_indices: list

    def _parallel_generator(self, design_vars, model=None):
        """The cases of this rank: taken from the shared counter, or dealt in turn across nodes."""
        self.case_indices = []
        ncolors = self._problem_comm.size // self.options["procs_per_model"]
        counter = None
        if self.options["procs_per_model"] == 1:
            counter = SharedCounter.on_one_node(self._problem_comm)
        cases = enumerate(self.options["generator"](design_vars, model))
        if counter is None:  # dealt in turn, as OpenMDAO does
            for i, case in cases:
                if i % ncolors == self._color:
                    self.case_indices.append(i)
                    yield case
            return
        try:
            yield from self._taken(cases, counter)
        finally:
            counter.free()

    def _taken(self, cases, counter):
        """The cases whose indices this rank takes, each taken index larger than its last one."""
        while True:
            want = counter.take()
            for i, case in cases:
                if i == want:
                    self.case_indices.append(i)
                    yield case
                    break
            else:  # the generator has no case ``want``: every case is taken
                return
