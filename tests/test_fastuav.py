"""ftsizing inside FAST-UAV (the [fastuav] extra): files, the shipped M600 configuration, eval, XML.

Skipped as a whole when FAST-UAV is not installed; ``.ci/run`` installs the extra, so CI
runs it.
"""

import importlib.metadata as md
import importlib.resources
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from ruamel.yaml import YAML

from fastoad_cli import FASTOAD, check_xml_round_trip, fastoad
from ftsizing.io.errors import InputError
from ftsizing.plugin.fastuav import files as fastuav_files

pytestmark = pytest.mark.skipif(
    not fastuav_files.available(), reason="FAST-UAV is not installed (pip install -e '.[fastuav]')"
)

CONF = "fastuav_m600_fault_tolerance.yaml"
SOURCE = "problem_inputs_DJI_M600.xml"
FT = "data:fault_tolerance:multirotor:hover"
BLOCK = {"fault_tolerance": {"id": "ftsizing.fastuav.multirotor_fault_tolerance", "spin_pattern": "PPNNPN"}}


def test_pinned_versions_co_install():
    assert md.version("fastuav") == "0.2.0b0"
    major, minor = (int(x) for x in md.version("openmdao").split(".")[:2])
    assert (major, minor) < (3, 43)  # fast-oad-core's pin, kept by pyproject.toml
    proc = subprocess.run([sys.executable, "-m", "pip", "check"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout


def test_files_are_found_in_the_installed_package():
    root = fastuav_files.fastuav_root()
    assert fastuav_files.configuration_file("multirotor_mdo.yaml").parent == root / "configurations"
    assert fastuav_files.mission_file("missions_hybrid.yaml").is_file()
    assert fastuav_files.source_file(SOURCE).is_file()
    with pytest.raises(InputError, match=r"missions_multirotor\.yaml"):
        fastuav_files.mission_file("missions_quadcopter.yaml")


def test_mission_paths_resolve_whatever_form():
    mission = fastuav_files.mission_file("missions_multirotor.yaml").as_posix()
    assert fastuav_files.resolve_mission("fastuav::missions_multirotor.yaml") == mission
    # FAST-OAD puts the configuration's folder in front of any *_path option
    assert fastuav_files.resolve_mission("/tmp/x/fastuav::missions_multirotor.yaml") == mission
    # FAST-UAV's own relative form, from a folder where it does not exist
    assert fastuav_files.resolve_mission("../missions/missions_multirotor.yaml", base=Path("/")) == mission


def test_resolved_configuration_has_absolute_existing_mission_paths():
    for name in ("multirotor_mdo.yaml", "hybrid_mdo.yaml", "hybrid_model.yaml"):
        conf = fastuav_files.resolved_configuration(name)
        path = Path(conf["model"]["performance"]["missions"]["file_path"])
        assert path.is_absolute() and path.is_file(), name
    with pytest.raises(InputError, match="already name"):
        fastuav_files.resolved_configuration("multirotor_mdo.yaml", add_model={"mtow": {}})


def _shipped() -> dict:
    text = (importlib.resources.files("ftsizing.plugin.configurations") / CONF).read_text(encoding="utf-8")
    return YAML(typ="safe").load(text)  # YAML 1.2, as FAST-OAD reads it


def test_shipped_configuration_is_fastuav_multirotor_mdo_plus_one_block():
    """The FAST-UAV part stays the installed multirotor_mdo.yaml's (no connections, no renaming)."""
    ours = _shipped()
    theirs = fastuav_files.resolved_configuration("multirotor_mdo.yaml")
    assert "connections" not in ours
    model = dict(ours["model"])
    block = model.pop("fault_tolerance")
    assert block["id"] == "ftsizing.fastuav.multirotor_fault_tolerance"
    mission = model["performance"]["missions"]
    assert mission == {"id": "ftsizing.fastuav.mission", "file_path": "fastuav::missions_multirotor.yaml"}
    model["performance"]["missions"] = theirs["model"]["performance"]["missions"]
    assert model == theirs["model"]
    assert ours["driver"] == theirs["driver"]
    opt, ref = ours["optimization"], theirs["optimization"]
    added_dv = [d for d in opt["design_variables"] if d not in ref["design_variables"]]
    added_c = [c for c in opt["constraints"] if c not in ref["constraints"]]
    assert [d["name"] for d in added_dv] == ["mission:sizing:thrust_weight_ratio:multirotor"]
    assert [c["name"] for c in added_c] == [f"{FT}:margin_ratio:sizable_min"]
    assert len(opt["design_variables"]) - 1 == len(ref["design_variables"])
    assert len(opt["constraints"]) - 1 == len(ref["constraints"])
    assert opt["objective"] == ref["objective"]


def _evaluate(folder: Path, add_model):
    import fastoad.api as oad
    from fastoad.io import DataFile

    folder.mkdir()
    conf = fastuav_files.write_configuration(folder / "conf.yaml", "multirotor_mdo.yaml", add_model=add_model)
    source = fastuav_files.source_file("problem_outputs_DJI_M600_mdo.xml")  # FAST-UAV's MDO design
    oad.generate_inputs(str(conf), str(source), overwrite=True)
    oad.evaluate_problem(str(conf), overwrite=True)
    return DataFile(str(folder / "problem_outputs.xml"))


@pytest.fixture(scope="module")
def with_and_without(tmp_path_factory):
    d = tmp_path_factory.mktemp("fastuav")
    return _evaluate(d / "fastuav", None), _evaluate(d / "combined", BLOCK)


def test_block_leaves_fastuav_outputs_unchanged(with_and_without):
    own, combined = with_and_without
    assert combined["data:weight:mtow"].value[0] == pytest.approx(15.42, abs=0.01)  # FAST-UAV's M600
    for var in own:
        np.testing.assert_allclose(combined[var.name].value, var.value, rtol=1e-12, atol=0, err_msg=var.name)
    added = sorted(set(combined.names()) - set(own.names()))
    assert added and all(name.startswith(FT) for name in added), added


def test_fault_tolerance_of_fastuav_m600(with_and_without):
    _, out = with_and_without
    assert out[f"{FT}:case_count"].value[0] == 6
    assert out[f"{FT}:tolerated_count"].value[0] == 4  # PPNNPN: rotors 5 and 6 never (Du et al.)
    np.testing.assert_array_equal(out[f"{FT}:rotor_loss:sizable"].value, [1, 1, 1, 1, 0, 0])
    tw = out[f"{FT}:thrust_weight_ratio"].value[0]
    assert tw == pytest.approx(1.97, rel=1e-6)  # FAST-UAV's input, reached by its MDO design
    assert out[f"{FT}:thrust_weight_ratio:required"].value[0] < tw


def test_xml_round_trip_holds_no_nan(with_and_without, tmp_path):
    _, out = with_and_without
    assert check_xml_round_trip(out, tmp_path / "round_trip.xml", FT)


@pytest.mark.skipif(FASTOAD is None, reason="the fastoad command is not installed")
def test_fastoad_eval_runs_the_shipped_configuration(tmp_path):
    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", CONF, cwd=tmp_path)
    fastoad("gen_inputs", "conf.yaml", str(fastuav_files.source_file(SOURCE)), "-f", cwd=tmp_path)
    fastoad("eval", "conf.yaml", "-f", cwd=tmp_path)
    from fastoad.io import DataFile

    out = DataFile(str(tmp_path / "problem_outputs.xml"))
    assert out[f"{FT}:case_count"].value[0] == 6
    assert out[f"{FT}:tolerated_count"].value[0] == 0  # PNPNPN, the M600's layout
    assert out[f"{FT}:sizable_count"].value[0] == 0
    assert np.isfinite(out["data:weight:mtow"].value[0])


@pytest.mark.slow
@pytest.mark.skipif(FASTOAD is None, reason="the fastoad command is not installed")
def test_fastoad_optim_of_the_shipped_configuration_is_fastuav_m600_optimum(tmp_path):
    """PNPNPN has no sizable loss: the constraint is inactive, T/W stays at its lower bound.

    ``fastoad optim`` takes about 65 s through the CLI on 2 loaded cores (slow test).
    """
    from fastoad.io import DataFile

    fastoad("gen_conf", "conf.yaml", "-p", "ftsizing", "-s", CONF, cwd=tmp_path)
    fastoad("gen_inputs", "conf.yaml", str(fastuav_files.source_file(SOURCE)), "-f", cwd=tmp_path)
    log = fastoad("optim", "conf.yaml", "-f", cwd=tmp_path, timeout=1800)
    assert "Optimization Complete" in log
    out = DataFile(str(tmp_path / "problem_outputs.xml"))
    ref = DataFile(str(fastuav_files.source_file("problem_outputs_DJI_M600_mdo.xml")))  # FAST-UAV's own
    assert out["data:weight:mtow"].value[0] == pytest.approx(ref["data:weight:mtow"].value[0], rel=1e-6)
    assert out["mission:sizing:thrust_weight_ratio:multirotor"].value[0] == pytest.approx(1.97, rel=1e-9)
    assert out[f"{FT}:sizable_count"].value[0] == 0 and out[f"{FT}:margin_ratio:sizable_min"].value[0] == 0
