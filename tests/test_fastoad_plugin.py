"""The FAST-OAD plug-in: discovery, configurations, inputs, eval (= ftsizing run), optim."""

import importlib.metadata as md
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fastoad.io import DataFile

from ftsizing.cli import main
from ftsizing.io.errors import InputError

FASTOAD = shutil.which("fastoad", path=str(Path(sys.executable).parent)) or shutil.which("fastoad")
pytestmark = pytest.mark.skipif(FASTOAD is None, reason="the fastoad command is not installed")

IDS = [
    "ftsizing.initial_effector_sizing",
    "ftsizing.control_effectiveness",
    "ftsizing.nominal_trim",
    "ftsizing.xacai_per_failure",
    "ftsizing.sizing_allocation",
    "ftsizing.k_max",
    "ftsizing.effector_mass",
    "ftsizing.mtow",
    "ftsizing.failure_trim_and_rank",
    "ftsizing.fault_tolerant_sizing",
    "ftsizing.fault_tolerance_constraints",
    "ftsizing.arm_structure",
    "ftsizing.airframe_trade",
    "ftsizing.fault_tolerant_design",
    "ftsizing.required_ratios",
]
CONF = "fault_tolerant_sizing.yaml"
OPTIM = "fault_tolerant_sizing_optim.yaml"
DESIGN_OPTIM = "fault_tolerant_design_optim.yaml"
SOURCE = "paper_case_study_inputs.xml"


def fastoad(*args, cwd, timeout=600):
    proc = subprocess.run([FASTOAD, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"fastoad {' '.join(args)}:\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    """gen_conf, gen_inputs (defaults, then from the source data), eval in a fresh folder."""
    d = tmp_path_factory.mktemp("fastoad")
    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", CONF, cwd=d)
    fastoad("gen_inputs", "conf.yaml", "-f", cwd=d)
    (d / "problem_inputs.xml").rename(d / "defaults.xml")
    fastoad("gen_source_data_file", "source.xml", "-p", "ftsizing", "-s", SOURCE, cwd=d)
    fastoad("gen_inputs", "conf.yaml", "source.xml", "-f", cwd=d)
    log = fastoad("eval", "conf.yaml", "-f", cwd=d)
    return d, log


def test_entry_point_is_declared():
    eps = [e for e in md.entry_points(group="fastoad.plugins") if e.name == "ftsizing"]
    assert len(eps) == 1 and eps[0].value == "ftsizing.plugin"


def test_plugin_info_lists_configurations_and_source_data(tmp_path):
    out = fastoad("plugin_info", cwd=tmp_path)
    line = next(row for row in out.splitlines() if row.startswith("| ftsizing"))
    assert "True" in line  # has models
    assert CONF in line and OPTIM in line and SOURCE in line and DESIGN_OPTIM in line


def test_list_modules_shows_every_system(tmp_path):
    out = fastoad("list_modules", cwd=tmp_path)
    for ident in IDS:
        assert f"| {ident} " in out, ident


def test_gen_conf_writes_the_shipped_configuration(work):
    import re

    from ftsizing.mdao import load_setup

    d, _ = work
    text = (d / "conf.yaml").read_text()
    assert "om.NonlinearBlockGS(" in text and "om.DirectSolver()" in text
    assert text.count("id: ftsizing.") == 9
    # the configuration's solver is the scenario's (what ftsizing run uses)
    call = re.search(r"om\.NonlinearBlockGS\(([^)]*)\)", text).group(1)
    opts = dict(kv.strip().split("=") for kv in call.split(","))
    solver = load_setup("paper_case_study").solver
    assert int(opts["maxiter"]) == solver["maxiter"]
    assert float(opts["atol"]) == solver["atol"] and float(opts["rtol"]) == solver["rtol"]
    assert opts.get("use_aitken", "False") == str(solver["use_aitken"])


def test_shipped_source_data_are_the_scenario_defaults(work):
    """gen_inputs without a source file takes the components' defaults (the scenario's)."""
    d, _ = work
    defaults = DataFile(str(d / "defaults.xml"))
    shipped = DataFile(str(d / "source.xml"))
    assert sorted(defaults.names()) == sorted(shipped.names())
    for var in defaults:
        np.testing.assert_allclose(shipped[var.name].value, var.value, rtol=1e-12, err_msg=var.name)


def test_eval_converges_to_the_same_kmax_and_mtow_as_ftsizing_run(work, tmp_path):
    d, log = work
    assert "NL: NLBGS Converged" in log
    iterations = [
        int(row.split()[2])
        for row in log.splitlines()
        if row.startswith("NL: NLBGS ") and row.split()[2].isdigit()
    ]
    assert 1 < max(iterations) <= 10
    outputs = DataFile(str(d / "problem_outputs.xml"))
    out = tmp_path / "run"
    assert main(["run", "--out", str(out), "--no-figures"]) == 3  # Tables 3 and 4 hold "no"s
    summary = json.loads((out / "summary.json").read_text())["mdao"]
    assert outputs["data:weight:mtow"].value[0] == pytest.approx(summary["MTOW_kg"], rel=1e-9)
    kmax = outputs["data:sizing:K_max"].value
    np.testing.assert_allclose(kmax, list(summary["kmax"].values()), rtol=1e-9)


def test_every_variable_is_described(work):
    d, _ = work
    outputs = DataFile(str(d / "problem_outputs.xml"))
    missing = [v.name for v in outputs if not v.description]
    assert not missing, missing


def test_bad_scenario_option_is_reported(work, tmp_path):
    import fastoad.api as oad

    d, _ = work
    conf = (d / "conf.yaml").read_text()
    (tmp_path / "conf.yaml").write_text(
        conf.replace("scenario: paper_case_study", "scenario: no_such_scenario", 1)
    )
    with pytest.raises(InputError, match="unknown scenario 'no_such_scenario'"):
        oad.generate_inputs(str(tmp_path / "conf.yaml"), overwrite=True)


@pytest.mark.slow
def test_optim_moves_the_vtol_rotors_to_lower_mtow(tmp_path):
    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", OPTIM, cwd=tmp_path)
    fastoad("gen_inputs", "conf.yaml", "-f", cwd=tmp_path)
    start = DataFile(str(tmp_path / "problem_inputs.xml"))
    log = fastoad("optim", "conf.yaml", "-f", cwd=tmp_path, timeout=1800)
    assert "Optimization Complete" in log
    out = DataFile(str(tmp_path / "problem_outputs.xml"))
    y = out["data:geometry:vtol:rotor:y_arm"].value[0]
    x = out["data:geometry:vtol:rotor:x_arm"].value[0]
    assert 0.2 - 1e-9 <= y <= 0.5 + 1e-9 and 0.3 - 1e-9 <= x <= 0.6 + 1e-9
    assert y > start["data:geometry:vtol:rotor:y_arm"].value[0]
    ref = tmp_path / "ref"
    assert main(["run", "--out", str(ref), "--no-figures"]) == 3  # Tables 3 and 4 hold "no"s
    mtow0 = json.loads((ref / "summary.json").read_text())["mdao"]["MTOW_kg"]
    assert out["data:weight:mtow"].value[0] < mtow0 - 0.05


@pytest.mark.slow
def test_wheel_ships_the_plugin_data(tmp_path):
    """A clean install gets the configurations, source data, descriptions and scenarios."""
    import zipfile

    root = tmp_path / "src"  # a copy: building in the checkout would leave build/ behind
    shutil.copytree(
        Path(__file__).parents[1],
        root,
        ignore=shutil.ignore_patterns(
            ".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", ".*_cache", "ftsizing-runs"
        ),
    )
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(tmp_path), str(root)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    wheel = next(tmp_path.glob("ftsizing-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    for path in (
        f"ftsizing/plugin/configurations/{CONF}",
        f"ftsizing/plugin/configurations/{OPTIM}",
        f"ftsizing/plugin/source_data_files/{SOURCE}",
        "ftsizing/plugin/models/variable_descriptions.txt",
        "ftsizing/plugin/models/systems.py",
        "ftsizing/_scenarios/paper_case_study.yaml",
        "ftsizing/_models/hybrid_fw_vtol.yaml",
        "ftsizing/mdao/groups/sizing_loop.py",
    ):
        assert path in names, path
    entry = next(n for n in names if n.endswith("entry_points.txt"))
    text = zipfile.ZipFile(wheel).read(entry).decode()
    assert "[fastoad.plugins]" in text and "ftsizing = ftsizing.plugin" in text


def test_whole_loop_system_runs_from_a_configuration(tmp_path):
    """``ftsizing.fault_tolerant_sizing`` as a single FAST-OAD system, its solver options from YAML."""
    import fastoad.api as oad

    from ftsizing.mdao import run_mdao

    (tmp_path / "conf.yaml").write_text(
        "title: whole loop\ninput_file: ./in.xml\noutput_file: ./out.xml\n"
        "model:\n  fts:\n    id: ftsizing.fault_tolerant_sizing\n    scenario: paper_case_study\n"
        "    maxiter: 10\n    use_aitken: false\n"
    )
    conf = oad.FASTOADProblemConfigurator(str(tmp_path / "conf.yaml"))
    conf.write_needed_inputs()
    prob = conf.get_problem(read_inputs=True)
    prob.setup()
    prob.run_model()
    direct = run_mdao("paper_case_study")
    assert prob.get_val("data:weight:mtow")[0] == pytest.approx(direct.MTOW, rel=1e-12)
    np.testing.assert_allclose(prob.get_val("data:sizing:K_max"), list(direct.K_max.values()), rtol=1e-12)


@pytest.mark.slow
def test_design_optim_finds_the_interior_trade(tmp_path):
    """fastoad optim on the constraint form (SLSQP, analytic derivatives) = the Python problem."""
    from ftsizing.mdao import load_setup

    spec = load_setup("paper_case_study").study.mdao.optimisation

    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", DESIGN_OPTIM, cwd=tmp_path)
    fastoad("gen_inputs", "conf.yaml", "-f", cwd=tmp_path)
    log = fastoad("optim", "conf.yaml", "-f", cwd=tmp_path, timeout=1800)
    assert "Optimization Complete" in log
    out = DataFile(str(tmp_path / "problem_outputs.xml"))
    assert np.ravel(out["data:fault_tolerance:margin:ks"].value)[0] >= -1e-6
    for name, lo, hi in ((d.name, d.lower, d.upper) for d in spec.design_variables):
        v = out[name].value[0]
        assert lo + 0.02 * (hi - lo) < v < hi - 0.02 * (hi - lo), name
    nan = [v.name for v in out if np.any(np.isnan(np.asarray(v.value, dtype=float)))]
    assert not nan, nan
