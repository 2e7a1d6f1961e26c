"""The vortex-lattice aerodynamics source (AVL through OptVL) and its geometry.

OptVL is the optional ``[vlm]`` extra: the tests that run it are skipped when it is
absent, except on CI (``CI`` set), where its absence is a failure.
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.io.errors import InputError
from ftsizing.model.aero import coefficients, design_geometry, dimensional, surface_derivatives
from ftsizing.model.aero import vlm as vlm_module
from ftsizing.model.aero.avl import avl_geometry_text, split_sections
from ftsizing.model.aero.geometry import ControlSurface, LiftingSurface, Section, planform_area
from ftsizing.model.configuration import configuration_from_data
from ftsizing.model.vehicle import rigid_body_state_matrix

HAVE_OPTVL = importlib.util.find_spec("optvl") is not None
needs_optvl = pytest.mark.skipif(
    not HAVE_OPTVL and not os.environ.get("CI"), reason="OptVL is not installed (pip install 'ftsizing[vlm]')"
)
ROOT = Path(__file__).resolve().parents[1]
AVL_FILE = ROOT / "tests" / "data" / "ultrastick25e" / "UltraStick25e.avl"
#: the model's effector -> the AVL file's control (eta: both elevator halves together)
FILE_CONTROLS = {"rho1": "dailR", "rho2": "dailL", "eta": "delev", "zeta": "drud"}
SPEED, RHO = 19.0, 1.225


def _design(name="ultrastick25e_design"):
    return fts.load_vehicle(name).design


def _columns(vehicle, n=5):
    """The first ``n`` effectors' full columns (X Y Z L M N)."""
    return np.column_stack([e.derivatives for e in vehicle.effectors[:n]])


def _model_data(name="ultrastick25e_design"):
    from ruamel.yaml import YAML

    return YAML(typ="safe").load((ROOT / "models" / f"{name}.yaml").read_text())


# ------------------------------------------------------------------ without OptVL
def test_missing_optvl_says_how_to_install(monkeypatch, capsys):
    from ftsizing.cli.main import main

    monkeypatch.setitem(sys.modules, "optvl", None)  # import optvl -> ImportError
    with pytest.raises(InputError, match=r"pip install 'ftsizing\[vlm\]'") as err:
        surface_derivatives(_design("fixed_wing_design"), speed=SPEED, density=RHO, source="vlm")
    assert err.value.field == "aero" and err.value.source.endswith("fixed_wing_design.yaml")
    assert main(["derivatives", "fixed_wing_design", "--aero", "vlm"]) == 2
    line = capsys.readouterr().err.strip()
    assert len(line.splitlines()) == 1
    assert "fixed_wing_design.yaml: aero:" in line and "pip install 'ftsizing[vlm]'" in line


def test_textbook_source_is_todays_estimate():
    """The default source gives the vehicle exactly the estimate it had (no OptVL needed)."""
    d = _design("fixed_wing_design")
    veh = d.at(SPEED)
    got = surface_derivatives(d, speed=SPEED, density=RHO, source="textbook").columns
    assert np.array_equal(got, _columns(veh))
    assert np.array_equal(veh.A, rigid_body_state_matrix(SPEED, d.inputs["data:environment:gravity"]))


def test_unknown_source_is_refused():
    with pytest.raises(InputError, match="unknown aerodynamics source"):
        surface_derivatives(_design("fixed_wing_design"), speed=SPEED, density=RHO, source="panel")


def test_coefficients_and_forces_invert_each_other():
    c = np.array([0.02, 0.1, 0.4, -0.11, -0.5, -0.05])
    F = dimensional(c, 200.0, 0.3, 1.2, 0.25)
    assert F[0] == pytest.approx(-200 * 0.3 * 0.02) and F[2] == pytest.approx(-200 * 0.3 * 0.4)
    assert F[3] == pytest.approx(200 * 0.3 * 1.2 * -0.11) and F[4] == pytest.approx(200 * 0.3 * 0.25 * -0.5)
    assert np.allclose(coefficients(F, 200.0, 0.3, 1.2, 0.25), c, rtol=1e-14)


# ------------------------------------------------------------------ geometry
def test_sections_are_added_at_the_ends_of_a_control():
    s = LiftingSurface(
        "w",
        (Section(0, 0, 0, 1.0), Section(0.5, 2.0, 0, 0.5)),
        (ControlSurface("a", (0.7, 0.7), (0.25, 0.75)),),
    )
    chain = split_sections(s)
    assert [f for _, f in chain] == [0.0, 0.25, 0.75, 1.0]
    assert chain[1][0] == Section(0.125, 0.5, 0.0, 0.875)  # linear along the chain


def test_hinge_law_is_linear_between_the_edges():
    c = ControlSurface("zeta", (0.625, 0.42), (0.0, 1.0))
    assert c.hinge_at(0.0) == 0.625 and c.hinge_at(1.0) == 0.42 and c.hinge_at(0.5) == pytest.approx(0.5225)


def test_classical_layout_has_the_inputs_areas():
    d = _design("fixed_wing_design")
    g = design_geometry(d)
    by_name = {s.name: s for s in g.surfaces}
    v = d.inputs
    wing = planform_area(by_name["wing_right"].sections) + planform_area(by_name["wing_left"].sections)
    assert wing == pytest.approx(v["data:geometry:wing:surface"], rel=1e-12)
    tail = planform_area(by_name["htail_right"].sections) * 2
    assert tail == pytest.approx(v["data:geometry:tail:horizontal:surface"], rel=1e-12)
    assert planform_area(by_name["fin"].sections) == pytest.approx(v["data:geometry:tail:vertical:surface"])
    aileron = by_name["wing_right"].controls[0]
    assert aileron.effector == "rho1"
    assert aileron.hinge_fraction[0] == pytest.approx(1 - v["data:geometry:wing:aileron:chord_ratio"])
    assert (g.area, g.span, g.chord) == (
        v["data:geometry:wing:surface"],
        v["data:geometry:wing:span"],
        v["data:geometry:wing:MAC:length"],
    )


def test_the_geometry_file_is_deterministic_and_keyed_on_geometry():
    d = _design()
    a, b = avl_geometry_text(design_geometry(d)), avl_geometry_text(design_geometry(d))
    assert a == b
    data = _model_data()
    data["geometry"]["controls"][0]["hinge_fraction"] = 0.8
    other = configuration_from_data(data, source="changed.yaml")
    assert avl_geometry_text(design_geometry(other)) != a


@pytest.mark.parametrize(
    ("edit", "field", "message"),
    [
        (("controls", 0, "hinge_fraction", 1.2), "geometry.controls[0].hinge_fraction", r"in \(0, 1\)"),
        (("controls", 2, "hinge_fraction", 0.0), "geometry.controls[2].hinge_fraction", r"in \(0, 1\)"),
        (("controls", 0, "span_fractions", [0.5, 1.3]), "geometry.controls[0].span_fractions", "outer <= 1"),
        (("controls", 6, "surface", "ventral_fin"), "geometry.controls[6].surface", "not a lifting surface"),
        (("controls", 6, "side", "right"), "geometry.controls[6].side", "not mirrored"),
    ],
)
def test_bad_control_surfaces_name_the_file_and_the_field(edit, field, message):
    data = _model_data()
    block, i, key, value = edit
    data["geometry"][block][i][key] = value
    with pytest.raises(InputError, match=message) as err:
        configuration_from_data(data, source="bad.yaml")
    assert err.value.source == "bad.yaml" and err.value.field == field


def test_every_surface_needs_a_control_in_the_geometry():
    data = _model_data()
    data["geometry"]["controls"] = [c for c in data["geometry"]["controls"] if c["effector"] != "zeta"]
    d = configuration_from_data(data, source="bad.yaml")
    with pytest.raises(InputError, match=r"\['zeta'\] have no control surface") as err:
        design_geometry(d)
    assert err.value.field == "geometry.controls"


def test_vlm_needs_control_surfaces():
    with pytest.raises(InputError, match="no control surfaces") as err:
        design_geometry(_design("m600_hexacopter"))
    assert err.value.field == "aero"


# ------------------------------------------------------------------ with OptVL
@pytest.fixture(scope="module")
def ultrastick():
    d = _design()
    got = surface_derivatives(d, speed=SPEED, density=RHO, source="vlm")
    cg = d.spec.geometry.reference.point
    direct, ref = vlm_module.solve_avl_file(AVL_FILE, got.solution.cl, reference_point=cg)
    return got, direct, ref


def _deviations(sol, direct) -> dict:
    """Relative deviation of every non-zero derivative (above 1e-3 of its column) from the file's,
    and the largest value of those that are zero in the file, relative to the column."""
    mine = {"rho1": sol.control("rho1"), "rho2": sol.control("rho2"), "zeta": sol.control("zeta")}
    mine["eta"] = sol.control("eta1") + sol.control("eta2")
    out = {}
    for name, control in FILE_CONTROLS.items():
        theirs = direct.control(control)
        scale = np.max(np.abs(theirs))
        for k in range(6):
            key = (name, vlm_module.COEFFICIENTS[k])
            if abs(theirs[k]) > 1e-3 * scale:
                out[key] = abs(mine[name][k] / theirs[k] - 1.0)
            else:
                out[key + ("zero",)] = abs(mine[name][k]) / scale
    return out


@needs_optvl
def test_ultrastick_model_agrees_with_optvl_on_the_avl_file(ultrastick):
    """Every aileron, elevator and rudder derivative within 1 % of OptVL run on the lab's file.

    Same trimmed C_L, same reference point (the CG). The file moves both elevator halves
    together (delev): the model's halves are summed. Derivatives zero by symmetry in the
    file (below 1e-3 of the column) are below 2e-3 of it in the model.
    """
    got, direct, _ = ultrastick
    dev = _deviations(got.solution, direct)
    nonzero = {k: v for k, v in dev.items() if len(k) == 2}
    assert len(nonzero) >= 16
    assert max(nonzero.values()) <= 0.01, max(nonzero.items(), key=lambda kv: kv[1])
    assert max(v for k, v in dev.items() if len(k) == 3) <= 2e-3
    assert got.solution.alpha_deg == pytest.approx(direct.alpha_deg, rel=0.01)


@needs_optvl
def test_the_agreement_check_sees_a_changed_hinge_line(ultrastick):
    """Planted: the ailerons hinged at 0.75 instead of the file's 0.817 fail the 1 % check."""
    _, direct, _ = ultrastick
    data = _model_data()
    for c in data["geometry"]["controls"]:
        if c["effector"] in ("rho1", "rho2"):
            c["hinge_fraction"] = 0.75
    d = configuration_from_data(data, source="planted.yaml")
    planted = surface_derivatives(d, speed=SPEED, density=RHO, source="vlm").solution
    dev = _deviations(planted, direct)
    assert max(dev[("rho1", c)] for c in ("CL", "Cl")) > 0.01


@needs_optvl
def test_sign_conventions_are_ftsizings(ultrastick):
    """Trailing edge down / left positive; X forward, Y right, Z down (the eq 83 signs)."""
    got, _, _ = ultrastick
    col = dict(zip(got.effectors, got.columns.T, strict=True))
    Y, Z, L, M, N = range(1, 6)
    assert col["rho1"][L] < 0 < col["rho2"][L]  # right aileron down rolls left
    assert col["rho1"][Z] < 0 and col["rho2"][Z] < 0  # lift is -Z
    assert col["eta1"][M] < 0 and col["eta1"][Z] < 0  # elevator down: nose down
    assert col["zeta"][Y] > 0 > col["zeta"][N]  # rudder left: force right, nose left
    assert np.allclose(col["eta1"][[Z, M]], col["eta2"][[Z, M]], rtol=1e-3)
    assert col["eta1"][L] == pytest.approx(-col["eta2"][L], rel=1e-3)


@needs_optvl
def test_stability_axes_are_avls_body_axes_at_zero_alpha():
    """At α = 0 the mapping (−C_D, C_Y, −C_L, C_l', C_m, C_n') is AVL's body-axis column."""
    import optvl

    solver = optvl.OVLSolver(geo_file=str(AVL_FILE))
    solver.set_variable("alpha", 0.0)
    solver.execute_run()
    d = solver.get_control_stab_derivs()
    for c in ("dailR", "delev", "drud"):
        stab = [
            -d[f"dCD/d{c}"],
            d[f"dCY/d{c}"],
            -d[f"dCL/d{c}"],
            d[f"dCl'/d{c}"],
            d[f"dCm/d{c}"],
            d[f"dCn'/d{c}"],
        ]
        body = [d[f"d{k}/d{c}"] for k in ("CX", "CY", "CZ", "Cl", "Cm", "Cn")]
        assert np.allclose(stab, body, rtol=1e-9, atol=1e-12), c


@needs_optvl
def test_section_order_does_not_change_a_deflections_sign():
    """A fin listed root first or top first, a wing half root or tip first: the same column."""
    d = _design()
    g = design_geometry(d)
    flipped = type(g)(
        tuple(
            type(s)(s.name, s.sections, s.controls, s.chordwise_panels, 7, s.component) for s in g.surfaces
        ),
        g.area,
        g.span,
        g.chord,
        g.point,
    )
    reverse = type(g)(
        tuple(
            type(s)(
                s.name,
                s.sections[::-1],
                tuple(
                    ControlSurface(
                        c.effector, c.hinge_fraction[::-1], (1 - c.span_fractions[1], 1 - c.span_fractions[0])
                    )
                    for c in s.controls
                ),
                s.chordwise_panels,
                7,
                s.component,
            )
            for s in g.surfaces
        ),
        g.area,
        g.span,
        g.chord,
        g.point,
    )
    a, b = vlm_module.solve(flipped, 0.28), vlm_module.solve(reverse, 0.28)
    assert np.allclose(a.controls, b.controls, rtol=1e-6, atol=1e-9)


@needs_optvl
def test_an_unchanged_geometry_is_not_solved_again():
    vlm_module.clear_cache()
    d = _design("fixed_wing_design")
    first = surface_derivatives(d, speed=SPEED, density=RHO, source="vlm")
    again = surface_derivatives(d, speed=SPEED, density=RHO, source="vlm")
    assert vlm_module.cache_info() == {"hits": 1, "misses": 1, "size": 1}
    assert again.solution is first.solution
    bigger = {**d.inputs, "data:geometry:tail:horizontal:surface": 0.08}
    surface_derivatives(d, bigger, speed=SPEED, density=RHO, source="vlm")
    assert vlm_module.cache_info()["misses"] == 2


@needs_optvl
def test_even_terms_stay_raymers_and_linear_terms_are_avls(ultrastick):
    got, _, _ = ultrastick
    d = _design()
    textbook = surface_derivatives(d, speed=SPEED, density=RHO, source="textbook")
    assert np.array_equal(got.columns[got.even], textbook.columns[textbook.even])
    q, r = got.q, got.reference
    linear = dimensional(got.solution.controls, q, r["area_m2"], r["span_m"], r["chord_m"])
    assert np.array_equal(got.columns[~got.even], linear[~got.even])


@needs_optvl
def test_state_matrix_gains_the_stability_derivatives():
    """Damping and stiffness with the signs of a stable airplane; the rigid body's terms kept."""
    d = _design()
    veh = d.at(SPEED)
    A, rigid = veh.A, rigid_body_state_matrix(SPEED, d.inputs["data:environment:gravity"])
    u, v, w, p, q, r = range(6)
    assert A[w, w] < 0 and A[q, q] < 0 and A[p, p] < 0 and A[r, r] < 0 and A[v, v] < 0
    assert A[q, w] < 0  # M_w < 0: statically stable
    assert A[r, v] > 0  # N_v > 0: weathercock stable
    assert A[u, u] < 0 and A[w, u] == pytest.approx(-2 * 9.80 / SPEED)
    assert A[u, w] > 0  # the lift turns forward with α: X_w = q S (C_L - C_Dα) / (m V)
    kin = [(6, 3), (7, 4), (8, 5), (0, 7), (1, 6)]
    assert all(A[i, j] == rigid[i, j] for i, j in kin)
    res = fts.assess(veh, fts.FailureCase.parse("rho1:loss"))
    assert res.rank_full


@needs_optvl
def test_state_matrix_figures_of_the_docs():
    """docs/estimation.md quotes the Ultra Stick's Z_w, M_w, M_q, L_p, N_r to 0.1."""
    A = _design().at(SPEED).A
    quoted = {(2, 2): -7.6, (4, 2): -16.1, (4, 4): -14.6, (3, 3): -16.0, (5, 5): -1.4}
    for (i, j), value in quoted.items():
        assert round(A[i, j], 1) == value, (i, j, A[i, j])


@needs_optvl
def test_design_with_aero_vlm_builds_its_vehicle_from_vlm():
    d = _design()
    assert d.spec.aero == "vlm"
    veh = d.at(SPEED)
    got = surface_derivatives(d, speed=SPEED, density=RHO, source="vlm")
    assert np.array_equal(_columns(veh), got.columns)
    tb = d.at(SPEED, aero="textbook")
    assert not np.allclose(_columns(tb), _columns(veh))


# ------------------------------------------------------------------ the documented table
def _table_tool():
    import importlib.util as iu

    spec = iu.spec_from_file_location("make_derivative_table", ROOT / "tools" / "make_derivative_table.py")
    mod = iu.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@needs_optvl
def test_three_source_table_in_the_docs_is_current():
    tool = _table_tool()
    assert tool.documented_table() == tool.markdown_table(), (
        "run python tools/make_derivative_table.py --write"
    )


@needs_optvl
def test_tables_3_to_5_under_each_source_in_the_docs_are_current():
    """The recomputed tables as documented; the rudder lock is fatal under every source."""
    tool = _table_tool()
    now = tool.tables_markdown()
    documented = tool.documented_table(tool.TABLES_BEGIN, tool.TABLES_END)
    assert documented == now, "run python tools/make_derivative_table.py --write"
    table4 = now.split("Table 4")[1].split("Table 5")[0]
    zeta = next(line for line in table4.splitlines() if line.startswith("| ζ |"))
    assert zeta.count("| no ") == 6  # both vehicles, three sources


@needs_optvl
def test_the_table_check_sees_a_stale_table(tmp_path, monkeypatch):
    tool = _table_tool()
    stale = tmp_path / "estimation.md"
    text = tool.DOC.read_text(encoding="utf-8")
    table = tool.documented_table()
    changed = table.replace("| rho1 | L | linear | -", "| rho1 | L | linear | +", 1)
    assert changed != table
    stale.write_text(text.replace(table, changed), encoding="utf-8")
    monkeypatch.setattr(tool, "DOC", stale)
    assert tool.main(["--check"]) == 1
    monkeypatch.setattr(tool, "DOC", tool.ROOT / "docs" / "estimation.md")
    assert tool.main(["--check"]) == 0


def test_the_ultrastick_model_is_the_generators_output():
    import importlib.util as iu

    spec = iu.spec_from_file_location("make_ultrastick_design", ROOT / "tools" / "make_ultrastick_design.py")
    tool = iu.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert (ROOT / "models" / "ultrastick25e_design.yaml").read_text() == tool.model_text(), (
        "run python tools/make_ultrastick_design.py"
    )
