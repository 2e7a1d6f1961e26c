"""The tutorials in notebooks/: stored without outputs, and every one of them runs.

Each notebook is executed by nbmake (the pytest plugin FAST-OAD-style tutorials are tested
with), in a fresh kernel from the notebook's own folder; ``pytest --nbmake notebooks``
runs them the same way. Together they take a few minutes on two cores; each run records its
own duration (``record_property``, in a JUnit report).
"""

import json
import os
import time
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


def stored_outputs(notebook: dict) -> list[str]:
    """What a stored notebook keeps that it should not: outputs and execution counts.

    Parameters
    ----------
    notebook : dict
        The notebook's JSON.

    Returns
    -------
    list of str
        One line per code cell that has outputs or an execution count.
    """
    found = []
    for i, cell in enumerate(notebook["cells"]):
        if cell["cell_type"] != "code":
            continue
        if cell.get("outputs"):
            found.append(f"cell {i}: {len(cell['outputs'])} output(s)")
        if cell.get("execution_count") is not None:
            found.append(f"cell {i}: execution count {cell['execution_count']}")
    return found


def test_the_tutorials_are_there():
    names = {p.stem for p in NOTEBOOKS}
    assert {
        "own_multirotor",
        "sizing_paper_case_study",
        "fastuav_m600_and_hybrid",
        "allocation_paper_lpc",
        "doe_and_optimisation",
    } <= names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_stored_without_outputs(path):
    assert stored_outputs(json.loads(path.read_text(encoding="utf-8"))) == []


def test_the_output_check_catches_a_planted_output():
    cell = {"cell_type": "code", "source": "1", "metadata": {}, "outputs": [], "execution_count": None}
    executed = {**cell, "outputs": [{"output_type": "stream", "text": "1"}], "execution_count": 3}
    markdown = {"cell_type": "markdown", "source": "x", "metadata": {}}
    assert stored_outputs({"cells": [cell, markdown]}) == []
    assert stored_outputs({"cells": [markdown, executed]}) == [
        "cell 1: 1 output(s)",
        "cell 1: execution count 3",
    ]


def _notebook_run():
    try:
        from nbmake.nb_run import NotebookRun
    except ImportError:
        if os.environ.get("CI"):
            raise  # CI installs the [test] extra: a missing nbmake is a failure there
        pytest.skip("nbmake is not installed (pip install -e '.[test]')")
    return NotebookRun


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_the_notebook_runs(path, record_property):
    NotebookRun = _notebook_run()
    start = time.perf_counter()
    result = NotebookRun(path, default_timeout=600).execute()
    record_property("seconds", round(time.perf_counter() - start, 1))
    assert result.error is None, f"{path.name}: {result.error and result.error.summary}"
