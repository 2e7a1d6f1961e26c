"""Effector dynamics and failures in time: read, converted, refused with a named one-line error."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import ftsizing as fts
from ftsizing.dynamics import simulate
from ftsizing.model.failures_in_time import FAILURE_TYPES, TimedFailure, TimedFailureCase

MODELS = Path(__file__).resolve().parents[1] / "models"
ULTRASTICK = MODELS / "fixed_wing_ultrastick25e.yaml"
SERVO = "dynamics: {time_constant_s: 0.030, delay_s: 0.020}"


def planted(tmp_path, old: str, new: str, count: int = 1) -> Path:
    """The Ultra Stick model with ``old`` replaced by ``new`` (``count`` times)."""
    text = ULTRASTICK.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "planted.yaml"
    path.write_text(text.replace(old, new, count), encoding="utf-8")
    return path


def one_line_error(call, *names: str) -> str:
    with pytest.raises(fts.InputError) as info:
        call()
    message = str(info.value)
    assert "\n" not in message
    for name in names:
        assert name in message, message
    return message


# ------------------------------------------------------------- effector dynamics
def test_the_ultrastick_servos_are_in_its_model():
    vehicle = fts.load_vehicle("fixed_wing_ultrastick25e")
    lag_per_s, delay_s = 33.0, 0.020  # NASA's UltraStick25e Effectors.xml
    for e in vehicle.effectors:
        if e.kind == "surface":
            assert e.dynamics.order == 1
            assert e.dynamics.time_constant == pytest.approx(1.0 / lag_per_s, abs=5e-4)
            assert e.dynamics.delay == delay_s
    assert not vehicle.effector("tau_p").dynamics.ideal


def test_a_rate_limit_is_given_in_the_limits_unit_per_second(tmp_path):
    path = planted(tmp_path, SERVO, "dynamics: {rate_limit_per_s: 300, time_constant_s: 0.030}")
    rho1 = fts.load_vehicle(str(path)).effector("rho1")
    assert rho1.dynamics.rate_limit == pytest.approx(math.radians(300.0), rel=1e-15)


def test_an_effector_without_dynamics_is_ideal():
    e = fts.load_vehicle("hexacopter_ppnnpn").effectors[0]
    assert e.dynamics.ideal and e.dynamics.order == 0


def test_a_negative_rate_limit_is_refused_naming_file_and_field(tmp_path):
    path = planted(tmp_path, SERVO, "dynamics: {rate_limit_per_s: -300, time_constant_s: 0.030}")
    one_line_error(lambda: fts.load_vehicle(str(path)), str(path), "effectors[0].dynamics.rate_limit_per_s")


@pytest.mark.parametrize(
    "dynamics, field",
    [
        ("dynamics: {bandwidth_rad_s: 60}", "damping"),
        ("dynamics: {time_constant_s: 0.03, bandwidth_rad_s: 60, damping: 0.7}", "bandwidth_rad_s"),
        ("dynamics: {spin_up_s: 0.1, spin_down_s: 0.2}", "spin_up_s"),
        ("dynamics: {delay_s: -0.01}", "delay_s"),
        ("dynamics: {lag_s: 0.03}", "lag_s"),
    ],
    ids=["half a second order", "two responses", "spin-up on a surface", "negative delay", "unknown field"],
)
def test_malformed_dynamics_are_refused(tmp_path, dynamics, field):
    path = planted(tmp_path, SERVO, dynamics)
    one_line_error(lambda: fts.load_vehicle(str(path)), str(path), f"effectors[0].dynamics.{field}")


# ------------------------------------------------------------ failures in time
@pytest.mark.parametrize(
    "text",
    [
        "rho1:hold t=0.5s",
        "rho1:runaway@max t=0.5s",
        "rho1:runaway@-10deg t=1s end=2s",
        "eta1:lock@+10deg t=0.2s",
        "tau_p:loss t=1s",
        "tau_p:loss=0.4 t=1s end=3s",
        "tau_p:preloss=0.5 t=0s",
        "eta2:limits@-5..+5deg t=0.5s",
        "zeta:rate@+20deg t=0.5s",
        "rho2:reversal t=0.5s",
    ],
)
def test_every_form_reads_back(text):
    case = TimedFailureCase.parse(text)
    assert str(case) == text
    assert TimedFailureCase.parse(str(case)) == case


def test_every_type_has_a_form():
    forms = {"rho1:hold", "rho1:runaway@max", "rho1:lock@0.1", "rho1:loss", "rho1:preloss=0.5"}
    forms |= {"rho1:limits@-0.1..0.1", "rho1:rate@1", "rho1:reversal"}
    assert {TimedFailure.parse(f).type for f in forms} == set(FAILURE_TYPES)


def test_the_static_strings_keep_their_meaning():
    """Without a time a failure is there from the start, permanently, as in statics."""
    timed = TimedFailureCase.parse("rho1:lock@+25deg, tau_p:loss=0.4")
    static = fts.FailureCase.parse("rho1:lock@+25deg, tau_p:loss=0.4")
    assert [f.onset for f in timed.failures] == [0.0, 0.0]
    assert all(f.permanent for f in timed.failures)
    assert timed.failures[0].position == static.failures[0].position
    assert timed.failures[1].fraction == static.failures[1].fraction


def test_a_time_after_a_comma_belongs_to_the_item_before():
    assert TimedFailureCase.parse("rho1:runaway@+25deg,t=1.0s") == TimedFailureCase.parse(
        "rho1:runaway@+25deg t=1"
    )


def test_the_mapping_form_reads_as_the_text():
    mapping = {"effector": "rho1", "type": "lock", "to_deg": 10, "onset_s": 0.5, "end_s": 2.0}
    assert TimedFailure.from_mapping(mapping) == TimedFailure.parse("rho1:lock@+10deg t=0.5 end=2")


@pytest.mark.parametrize(
    "text, words",
    [
        ("rho1:explode t=1", ["unknown failure type", "explode"]),
        ("rho1:hold t=2 end=1", ["not before the end"]),
        ("rho1:loss=1.5", ["(0, 1]"]),
        ("rho1:runaway", ["runaway@max|min|POSITION"]),
        ("rho1:limits@5..-5deg", ["lower < upper"]),
        ("rho1:rate@-3deg", ["rate limit > 0"]),
        ("rho1 hold", ["cannot read"]),
    ],
)
def test_malformed_failures_are_refused_naming_the_field(text, words):
    one_line_error(lambda: TimedFailureCase.parse(text, source="study.yaml"), "study.yaml", "failure", *words)


def test_an_unknown_mapping_field_is_named():
    one_line_error(
        lambda: TimedFailure.from_mapping({"effector": "rho1", "type": "hold", "onset": 1}, source="s.yaml"),
        "s.yaml",
        "failure.onset",
    )


# ------------------------------------------------------------------ the run itself
@pytest.fixture(scope="module")
def ultrastick():
    return fts.load_vehicle("fixed_wing_ultrastick25e")


def test_an_onset_after_the_end_of_the_run_is_refused(ultrastick):
    call = lambda: simulate(ultrastick, "rho1:hold t=3", duration=2.0, source="study.yaml")  # noqa: E731
    one_line_error(call, "study.yaml", "failures[0]", "not before the end of the run")


def test_a_latency_longer_than_the_run_is_refused(ultrastick):
    call = lambda: simulate(ultrastick, "rho1:hold t=0.5", latency=3.0, duration=2.0, source="study.yaml")  # noqa: E731
    one_line_error(call, "study.yaml", "latency", "longer than the run")


def test_an_unknown_effector_is_refused(ultrastick):
    one_line_error(lambda: simulate(ultrastick, "rho9:hold t=0.5", duration=1.0), "rho9", "failure")


def test_an_angle_on_a_rotor_is_refused(ultrastick):
    one_line_error(lambda: simulate(ultrastick, "tau_p:lock@10deg", duration=1.0), "tau_p", "not a surface")


def test_an_unknown_allocator_is_refused(ultrastick):
    one_line_error(lambda: simulate(ultrastick, "", allocator="magic", duration=1.0), "allocator", "magic")


# ------------------------------------------------------------ commands and gusts
def test_the_signals_have_their_shapes():
    from ftsizing.dynamics import Doublet, Gust, Step
    from ftsizing.dynamics.signals import reference, wind

    t = np.linspace(0.0, 4.0, 4001)
    gust = wind([Gust("w", 2.0, 1.0, 2.0)], t)[:, 2]
    assert gust.max() == pytest.approx(2.0) and t[np.argmax(gust)] == pytest.approx(2.0)
    assert np.all(gust[(t < 1.0) | (t > 3.0)] == 0.0)
    ref = reference([Step("theta", 0.1, 1.0), Doublet("phi", 0.2, 1.0, 2.0)], t)
    assert np.all(ref[t >= 1.0, 7] == 0.1) and np.all(ref[t < 1.0, 7] == 0.0)
    phi = ref[:, 6]
    assert np.sum(phi) * (t[1] - t[0]) == pytest.approx(0.0, abs=1e-3)  # up, then down as long
    assert phi.max() == 0.2 and phi.min() == -0.2


def test_a_gust_is_rejected(ultrastick):
    from ftsizing.dynamics import Gust

    run = simulate(ultrastick, "", disturbances=[Gust("w", 2.0, 0.5, 1.0)], duration=10.0)
    assert np.max(np.abs(run.states[:, 2])) > 0.3  # it moves the aircraft
    assert run.verdict.passed


def test_an_unknown_state_is_refused(ultrastick):
    from ftsizing.dynamics import Gust, Step

    one_line_error(
        lambda: simulate(ultrastick, "", commands=[Step("roll", 0.1)], duration=1.0), "roll", "commands[0]"
    )
    one_line_error(
        lambda: simulate(ultrastick, "", disturbances=[Gust("p", 1.0)], duration=1.0), "disturbances[0]"
    )
