"""Analytic sensitivity of the sizing allocation (eq 52) against central differences of size_case.

Reference: :func:`size_case` at ±h, each refined by :func:`polished` (one exact
KKT solve on the solver's own active set at that point: the exact solver's trims
are accurate to ~1e-10 on these ill-conditioned QPs, λ = 1e-6, which swamps a
difference quotient). Regular points: the sensitivity says the active set is
regular (strict complementarity, LICQ, no degenerate facet at the requirement, no
tie), and every perturbed point must keep the same active set (asserted), so no
step crosses a kink. Inputs whose partials are NaN (one-sided, e.g. a rotor's
δ_min = 0) are skipped here (the MDAO box differences them).
"""

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest
import yaml
from openmdao.utils.assert_utils import assert_check_partials

import ftsizing as fts
from ftsizing.io.resources import find_resource
from ftsizing.mdao import load_setup
from ftsizing.mdao._base import for_case, vehicle_from_arrays
from ftsizing.mdao.boxes.sizing_allocation import SizingAllocationComp
from ftsizing.mdao.variables import BL, BNL, K_CASES, LOWER, RHO_REF, U0, UPPER
from ftsizing.sizing.problem import size_case
from ftsizing.sizing.sensitivity import polished, sizing_sensitivity

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from baselines import random_vehicle

REL = 1e-5
STEP = 1e-4  # relative (1e-5: roundoff of the polished reference reaches 2e-5 on the paper vehicle)


def _perturbed(veh, key, idx, h):
    arrs = {
        k: np.array(getattr(veh, a), dtype=float)
        for k, a in (
            ("Bl", "Bl_full"),
            ("Bnl", "Bnl_full"),
            ("lower", "lower"),
            ("upper", "upper"),
            ("u0", "u0_full"),
        )
    }
    rows = veh.axis_rows
    if key in ("Bl", "Bnl"):
        arrs[key][rows[idx[0]], idx[1]] += h
    elif key == "u0":
        arrs[key][rows[idx[0]]] += h
    else:
        arrs[key][idx[0]] += h
    return vehicle_from_arrays(veh, arrs["Bl"], arrs["Bnl"], arrs["lower"], arrs["upper"], arrs["u0"])


def _entries(veh):
    n, m = veh.Bl.shape
    even = np.array([e.even_mask for e in veh.effectors]).T[veh.axis_rows]
    shapes = {"Bl": (n, m), "Bnl": (n, m), "lower": (m,), "upper": (m,), "u0": (n,), "rho_ref": ()}
    for key, shape in shapes.items():
        for idx in np.ndindex(*shape):
            if (key == "Bl" and even[idx]) or (key == "Bnl" and not even[idx]):
                continue  # outside the vehicle's linear/even pattern
            yield key, idx


def compare(veh, case, alpha, rho, **kw):
    """(worst relative error, entries compared, sensitivity) at the solution of ``case``."""
    veh = for_case(veh, case)

    def solve(v, rho_ref):
        r = size_case(v, case, alpha=alpha, rho_ref=rho_ref, **kw)
        s = sizing_sensitivity(v, case, r, alpha=alpha, rho_ref=rho_ref, **kw)
        p = polished(v, case, r, alpha=alpha, rho_ref=rho_ref, **kw)
        return s, None if p is None else np.concatenate([p[0], p[1], [p[2]]])

    s, _ = solve(veh, rho)
    if not s.regular:
        return None, 0, s
    worst, compared = 0.0, 0
    for key, idx in _entries(veh):
        sel = (slice(None),) + idx
        an = np.concatenate([s.K[key][sel], s.delta0[key][sel], [s.residual[key][idx]]])
        if not np.isfinite(an).all():
            continue
        if key == "rho_ref":
            hp = STEP * rho
            pair = [solve(veh, rho + t) for t in (hp, -hp)]
        else:
            hp = STEP * max(abs(getattr(veh, key)[idx]), 1e-2)
            pair = [solve(for_case(_perturbed(veh, key, idx, t), case), rho) for t in (hp, -hp)]
        assert all(p[0].active == s.active for p in pair), (
            key,
            idx,
            "active set changes",
            [p[0].reason for p in pair],
        )
        fd = (pair[0][1] - pair[1][1]) / (2 * hp)
        err = np.abs(fd - an) / np.maximum(np.maximum(np.abs(fd), np.abs(an)), 1e-4)
        worst = max(worst, float(err.max()))
        compared += 1
    return worst, compared, s


@pytest.fixture(scope="module")
def paper():
    veh = fts.load_vehicle("hybrid_fw_vtol")
    ref = veh.without(["tau1", "tau2", "tau3", "tau4"])
    return veh, fts.xacai(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0).value


@pytest.mark.parametrize("failure", ["tau1:loss", "rho1:lock@-25deg, tau2:loss"])
def test_sensitivity_matches_central_differences_on_the_paper_vehicle(paper, failure):
    veh, rho = paper
    worst, compared, s = compare(veh, fts.FailureCase.parse(failure), 0.5, rho)
    assert s.regular and compared > 50
    assert worst <= REL


@pytest.mark.parametrize("seed, cap", [(7, 4.0), (18, 4.0), (24, 4.0), (29, 4.0), (44, 2.0)])
def test_sensitivity_matches_central_differences_on_random_vehicles(seed, cap):
    """Small random vehicles whose optimum has authority facets at the requirement (seed 24:
    three of them), with a δ bound (7: lower, 44: upper, of a resized effector) or K = 1 besides.
    Picked among seeds 0-59 as those whose optimum is feasible and regular."""
    rng = np.random.default_rng(seed)
    veh = random_vehicle(rng, 3, 2, random_limits=True)
    rho = abs(rng.normal()) + 0.1
    worst, compared, s = compare(veh, fts.FailureCase.parse("e0:lock@+0.3"), 0.5, rho, k_caps=cap)
    assert s.regular and any(a.startswith("authority:") for a in s.active)
    assert compared > 30
    assert worst <= REL


def test_polishing_moves_the_solver_solution_by_its_accuracy_only(paper):
    veh, rho = paper
    case = fts.FailureCase.parse("rho1:lock@-25deg, tau2:loss")
    r = size_case(for_case(veh, case), case, alpha=0.5, rho_ref=rho)
    K, delta, residual = polished(for_case(veh, case), case, r, alpha=0.5, rho_ref=rho)
    assert np.abs(K - r.K).max() < 1e-8 and np.abs(delta - r.delta0).max() < 1e-8
    assert residual == pytest.approx(r.residual, rel=1e-6)


def test_symmetric_surfaces_at_the_requirement_are_not_regular(paper):
    veh, rho = paper
    case = fts.FailureCase.parse("rho1:lock@+25deg, rho2:lock@-25deg")
    r = size_case(for_case(veh, case), case, alpha=1.0, rho_ref=rho)
    s = sizing_sensitivity(for_case(veh, case), case, r, alpha=1.0, rho_ref=rho)
    assert not s.regular and "degenerate" in s.reason


# ------------------------------------------------------------------- the MDAO box
class _PolishedBox(SizingAllocationComp):
    """The box with each sized case refined on its active set: the FD reference of the box
    (its own outputs carry the exact solver's ~1e-10 accuracy, see :func:`polished`)."""

    def compute(self, inputs, outputs):
        super().compute(inputs, outputs)
        veh = self.vehicle_from_inputs(inputs)
        rho = float(inputs["rho_ref"][0])
        opts = {k: v for k, v in self._case_kwargs().items() if k in ("lam", "eps", "k_caps", "degenerate")}
        results = self.size(veh, rho, inputs["sizable"] > 0.5)
        for j, (case, r) in enumerate(zip(self.options["cases"], results)):
            p = (
                None
                if r is None
                else polished(
                    for_case(veh, case),
                    case,
                    r,
                    alpha=self.options["alpha"],
                    rho_ref=rho,
                    frozen=self.frozen(veh, case),
                    **opts,
                )
            )
            if p is not None:
                outputs["K"][j], outputs["delta0"][j] = p[0], p[1]
                outputs["residual"][j] = p[2]


def _box(tmp_path, failures, alpha, box=SizingAllocationComp):
    d = yaml.safe_load(Path(find_resource("paper_case_study", "scenarios")).read_text())
    d.update(failures=failures, name="few")
    d.pop("doe", None)
    d.pop("outputs", None)
    (tmp_path / "few.yaml").write_text(yaml.safe_dump(d, allow_unicode=True))
    su = load_setup(tmp_path / "few.yaml")
    su = replace(su, alpha=alpha, sizing_options=dict(su.sizing_options, sign_search="enumerate"))
    veh = su.vehicle
    ref = veh.without(["tau1", "tau2", "tau3", "tau4"])
    prob = om.Problem(reports=False)
    comp = box.from_setup(su)
    prob.model.add_subsystem("box", comp, promotes=comp.promotes())
    prob.setup()
    for name, val in (
        (BL, veh.Bl_full),
        (BNL, veh.Bnl_full),
        (LOWER, veh.lower),
        (UPPER, veh.upper),
        (U0, veh.u0_full),
        (RHO_REF, fts.xacai(ref.Bl, ref.Bnl, ref.lower, ref.upper, ref.u0).value),
    ):
        prob.set_val(name, val)
    prob.run_model()
    return prob


def test_check_partials_of_the_sizing_box_at_a_regular_point(tmp_path):
    """Analytic partials of SizingAllocation against central differences (absolute step 1e-6)
    of the polished box. δ_min is left out: the rotors sit at δ_min = 0 (one-sided, differenced
    by the box itself, as ``fallbacks`` says)."""
    prob = _box(tmp_path, ["rho1:lock@-25deg, tau2:loss"], 0.5, _PolishedBox)
    data = prob.check_partials(
        method="fd", form="central", step=1e-6, out_stream=None, excludes=[], includes=["box"]
    )
    box = prob.model.box
    assert box.fallbacks == {"rho1:lock@-25deg, tau2:loss": "one-sided in lower"}  # local names
    data = {c: {k: v for k, v in d.items() if k[1] != "lower"} for c, d in data.items()}
    assert_check_partials(data, atol=1e-8, rtol=1e-5)
    J = data["box"][("delta0", "Bl")]["J_fwd"]
    assert np.abs(J).max() > 1e-2  # a real dependence is compared


def test_a_degenerate_case_falls_back_to_finite_differences(tmp_path):
    prob = _box(tmp_path, ["rho1:lock@+25deg, rho2:lock@-25deg"], 1.0)
    box = prob.model.box
    J = prob.compute_totals(of=[K_CASES], wrt=[BL], return_format="array")
    assert "degenerate" in box.fallbacks["rho1:lock@+25deg, rho2:lock@-25deg"]
    assert np.all(np.isfinite(J)) and np.abs(J).max() > 0
