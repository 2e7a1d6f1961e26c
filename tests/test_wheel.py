"""The release: a wheel and an sdist that ``twine check`` passes, and the wheel installed alone.

Marked ``wheel`` (excluded from the default run, a few minutes: a build, a fresh virtual
environment and the package's dependencies from the pip cache or the registry); ``.ci/run``
runs it explicitly, ``python -m pytest -m wheel tests/test_wheel.py``.

The virtual environment is made outside the checkout and every command runs from a folder
outside it, without PYTHONPATH, so that nothing is imported from the source tree: the
bundled models, scenarios, templates and FAST-OAD configurations must come from the wheel.
"""

import json
import os
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

import ftsizing

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.wheel


def _run(args, cwd, env=None, timeout=1800, ok=(0,)):
    proc = subprocess.run(
        [str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout
    )
    assert proc.returncode in ok, (
        f"{' '.join(map(str, args))}: {proc.returncode}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    )
    return proc


@pytest.fixture(scope="module")
def dist(tmp_path_factory):
    """``python -m build`` into a temporary folder: (wheel, sdist)."""
    out = tmp_path_factory.mktemp("dist")
    _run([sys.executable, "-m", "build", "--outdir", out, ROOT], cwd=out)
    wheels, sdists = sorted(out.glob("*.whl")), sorted(out.glob("*.tar.gz"))
    assert len(wheels) == 1 and len(sdists) == 1, sorted(out.iterdir())
    return wheels[0], sdists[0]


def test_twine_check_passes(dist):
    proc = _run([sys.executable, "-m", "twine", "check", "--strict", *dist], cwd=dist[0].parent)
    assert proc.stdout.count("PASSED") == 2, proc.stdout


def test_the_wheel_holds_the_data_files(dist):
    """Every model, scenario, template and configuration of the checkout is in the wheel."""
    names = set(zipfile.ZipFile(dist[0]).namelist())
    expected = {
        f"ftsizing/_models/{p.relative_to(ROOT / 'models').as_posix()}" for p in ROOT.glob("models/**/*.yaml")
    }
    expected |= {f"ftsizing/_scenarios/{p.name}" for p in ROOT.glob("scenarios/*.yaml")}
    expected |= {"ftsizing/_models/templates/README.md", "ftsizing/py.typed"}
    configurations = ROOT / "src" / "ftsizing" / "plugin" / "configurations"
    expected |= {f"ftsizing/plugin/configurations/{p.name}" for p in configurations.glob("*.yaml")}
    assert expected - names == set()
    assert f"ftsizing-{ftsizing.__version__}.dist-info/entry_points.txt" in names


def test_the_sdist_holds_the_sources_of_the_data(dist):
    with tarfile.open(dist[1]) as tar:
        names = {n.split("/", 1)[1] for n in tar.getnames() if "/" in n}
    assert {"pyproject.toml", "README.md", "CHANGELOG.md", "models/hybrid_fw_vtol.yaml"} <= names
    assert "scenarios/paper_case_study.yaml" in names and "models/templates/multirotor_hover.yaml" in names


@pytest.fixture(scope="module")
def installed(dist, tmp_path_factory):
    """A fresh venv outside the checkout with the wheel installed; (bin folder, env, work folder)."""
    base = tmp_path_factory.mktemp("wheel_venv")
    assert ROOT not in base.parents
    venv = base / "venv"
    _run([sys.executable, "-m", "venv", venv], cwd=base)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME")}
    env["MPLBACKEND"] = "Agg"
    pip = [venv / "bin" / "python", "-m", "pip", "install", "-q", "--find-links", dist[0].parent]
    _run([*pip, dist[0]], cwd=base, env=env)
    work = base / "work"
    work.mkdir()
    return venv / "bin", env, work


def test_the_installed_package_is_the_wheel_not_the_checkout(installed):
    bin_dir, env, work = installed
    code = (
        "import json, ftsizing; from importlib.resources import files; "
        "print(json.dumps([ftsizing.__file__, str(files('ftsizing._models')), ftsizing.__version__]))"
    )
    path, models, version = json.loads(_run([bin_dir / "python", "-c", code], cwd=work, env=env).stdout)
    for p in (path, models):
        assert str(bin_dir.parent) in p and str(ROOT) not in p
    assert version == ftsizing.__version__
    assert (Path(models) / "templates" / "multirotor_hover.yaml").is_file()


def test_ftsizing_models_lists_the_bundled_models(installed):
    bin_dir, env, work = installed
    out = _run([bin_dir / "ftsizing", "models"], cwd=work, env=env).stdout
    bundled = {p.stem for p in (ROOT / "models").glob("*.yaml")}
    assert bundled and all(name in out for name in bundled), out


@pytest.fixture(scope="module")
def main_run(installed):
    """``ftsizing run`` on the bundled default case: (its output, the run directory)."""
    bin_dir, env, work = installed
    out = work / "run"
    proc = _run([bin_dir / "ftsizing", "run", "--out", out, "--quiet"], cwd=work, env=env, ok=(3,))
    return proc.stdout + proc.stderr, out


def test_ftsizing_run_from_the_wheel(main_run):
    """Exit status 3 (the paper's uncontrollable cases), every file written, the loop converged."""
    text, out = main_run
    assert "UNCONTROLLABLE" in text
    assert (out / "report.html").is_file() and (out / "n2.html").is_file()
    assert not (out / "INCOMPLETE").exists()
    assert json.loads((out / "summary.json").read_text())["mdao"]["converged"] is True


def test_fastoad_plugin_info_and_eval_from_the_wheel(installed, main_run):
    """FAST-OAD finds the plug-in, generates its configuration and evaluates it: ftsizing run's MTOW."""
    bin_dir, env, work = installed
    info = _run([bin_dir / "fastoad", "plugin_info"], cwd=work, env=env).stdout
    assert "ftsizing" in info and "fault_tolerant_sizing.yaml" in info
    folder = work / "fastoad"
    folder.mkdir()
    fastoad = bin_dir / "fastoad"
    _run(
        [fastoad, "gen_conf", "conf.yaml", "-p", "ftsizing", "-s", "fault_tolerant_sizing.yaml"],
        cwd=folder,
        env=env,
    )
    _run([fastoad, "gen_inputs", "conf.yaml", "-f"], cwd=folder, env=env)
    _run([fastoad, "eval", "conf.yaml", "-f"], cwd=folder, env=env)
    outputs = ElementTree.parse(next(folder.rglob("problem_outputs.xml")))
    mtow = float(outputs.find("./data/weight/mtow").text.strip("[] "))
    run = json.loads((main_run[1] / "summary.json").read_text())["mdao"]["MTOW_kg"]
    assert mtow == pytest.approx(run, rel=1e-6)
