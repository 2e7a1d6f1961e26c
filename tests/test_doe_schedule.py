"""A parallel DOE's cases to the free rank: each case once, the slow rank taking fewer."""

import json
import os
import subprocess
import sys
from types import SimpleNamespace

import pytest
from openmdao.drivers.doe_generators import DOEGenerator

from ftsizing.mdao.drivers import doe_schedule
from ftsizing.mdao.drivers.doe_schedule import BalancedDOEDriver
from test_doe import _mpi_missing, _mpirun


class _Generator(DOEGenerator):
    def __init__(self, count):
        super().__init__()
        self.count = count

    def __call__(self, design_vars, model=None):
        yield from ([("x", float(k))] for k in range(self.count))


def _driver(monkeypatch, count, counter, *, color=1, size=2):
    driver = BalancedDOEDriver(_Generator(count), run_parallel=True, procs_per_model=1)
    driver._problem_comm, driver._color = SimpleNamespace(size=size), color
    monkeypatch.setattr(doe_schedule.SharedCounter, "on_one_node", classmethod(lambda cls, comm: counter))
    return driver


class _Counter:
    """The indices another rank's takes leave to this one, then the end."""

    def __init__(self, indices):
        self.indices, self.freed = iter(indices), False

    def take(self):
        return next(self.indices)

    def free(self):
        self.freed = True


def test_a_rank_runs_the_cases_whose_indices_it_takes(monkeypatch):
    counter = _Counter([0, 2, 3, 7, 8])  # 1, 4, 5, 6 went to the other rank; 7 is past the last case
    driver = _driver(monkeypatch, 7, counter)
    cases = list(driver._parallel_generator({}))
    assert [case[0][1] for case in cases] == [0.0, 2.0, 3.0]
    assert driver.case_indices == [0, 2, 3]
    assert counter.freed  # the window goes once this rank has taken its last index


def test_dealt_in_turn_where_no_counter_can_be_shared(monkeypatch):
    driver = _driver(monkeypatch, 7, None, color=1, size=3)  # ranks on several nodes
    cases = list(driver._parallel_generator({}))
    assert [case[0][1] for case in cases] == [1.0, 4.0]
    assert driver.case_indices == [1, 4]


COUNT = 40
SCRIPT = f"""
import json, time
from mpi4py import MPI
from ftsizing.mdao.drivers.doe_schedule import SharedCounter
comm = MPI.COMM_WORLD
counter = SharedCounter.on_one_node(comm)
taken = []
while (i := counter.take()) < {COUNT}:
    taken.append(i)
    time.sleep(0.01 * (1 + 3 * comm.rank))  # rank 1 four times slower, no MPI call meanwhile
counter.free()
everyone = comm.gather(taken)
if comm.rank == 0:
    print(json.dumps(everyone))
"""


@pytest.mark.mpi
@pytest.mark.skipif(_mpi_missing() is not None, reason=str(_mpi_missing()))
def test_two_ranks_share_the_count_and_the_slow_one_takes_fewer(tmp_path):
    env = {**os.environ, "OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}
    env.update({"OMPI_MCA_btl": "^ofi", "OMPI_MCA_osc": "^ucx"})  # as ftsizing's commands set them
    cmd = [_mpirun(), "--oversubscribe", "-n", "2", sys.executable, "-c", SCRIPT]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    fast, slow = json.loads(proc.stdout.strip().splitlines()[-1])
    assert sorted(fast + slow) == list(range(COUNT))  # each index once
    assert fast == sorted(fast) and slow == sorted(slow)
    assert len(fast) > 2 * len(slow)  # not dealt in turn (20 each)
