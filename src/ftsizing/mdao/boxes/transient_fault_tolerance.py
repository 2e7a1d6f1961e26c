"""Optional box "transient fault tolerance": the failures flown in closed loop at the loop's sizing.

For sizing factors ``K`` (eq 49, ``B̃f = Bf K``) and the surfaces' servo (its rate limit
and first-order lag, design inputs, so that a study can trade a faster servo against a
bigger surface), every failure case starts from trim at the settings' onset and is
flown by :func:`ftsizing.dynamics.simulate_many`; the box reports the worst transient:

    peak_attitude   = max_j max_t max(|φ_j − φ_ref|, |θ_j − θ_ref|)
    recovery_time   = max_j t_rec,j          (capped at the run's length)
    attitude_margin = 1 − peak_attitude / φ_max
    recovery_margin = 1 − recovery_time / t_rec,max

(:mod:`ftsizing.dynamics.metrics`; margins ≥ 0 where every transient is within its
bounds, the constraint form of :func:`ftsizing.dynamics.transient_sizing.transient_passed`).
The control law is the vehicle's as built (:func:`ftsizing.dynamics.studies.nominal_gain`).

Partials by finite difference (``method='fd'``), declared so: the peak is continuous
in K and the servo's parameters, but the recovery time moves in whole steps of the
loop and its finite difference is zero or a jump; use it as a constraint of a
gradient-free driver or through its margin with care.

Local names (self-contained, no FAST-OAD name): inputs ``K`` (m,), ``servo_rate_limit``
(deg/s), ``servo_time_constant`` (s); outputs ``peak_attitude`` (rad),
``recovery_time`` (s), ``attitude_margin``, ``recovery_margin``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ftsizing.dynamics.simulate import simulate_many
from ftsizing.dynamics.studies import ClosedLoopSettings, nominal_gain, timed_failure, with_actuators
from ftsizing.mdao import openmdao_core as om
from ftsizing.model.effector_dynamics import EffectorDynamicsSpec

__all__ = ["TransientFaultTolerance"]


class TransientFaultTolerance(om.ExplicitComponent):
    """The worst closed-loop transient over the failure cases (module docstring).

    Options
    -------
    vehicle : Vehicle
        The unresized vehicle.
    failures : list of str
        Static failure strings; each starts at the settings' onset.
    settings : ClosedLoopSettings
        The closed loop (its ``surface`` servo's delay is kept; rate limit and lag are inputs).
    """

    def initialize(self):
        self.options.declare("vehicle", recordable=False, desc="the unresized vehicle")
        self.options.declare("failures", types=(list, tuple), desc="static failure strings flown in time")
        self.options.declare(
            "settings",
            default=ClosedLoopSettings(),
            types=ClosedLoopSettings,
            recordable=False,
            desc="onset, latency, run length, allocator, actuators and bounds of the closed loop",
        )

    def setup(self):
        v, s = self.options["vehicle"], self.options["settings"]
        servo = s.surface or EffectorDynamicsSpec()
        self._gain = nominal_gain(with_actuators(v, s))
        self.add_input("K", val=np.ones(v.m), units=None, desc="sizing factor of every effector (eq 49)")
        self.add_input(
            "servo_rate_limit",
            val=servo.rate_limit_per_s or 500.0,
            units="deg/s",
            desc="rate limit of every surface's servo",
        )
        self.add_input(
            "servo_time_constant",
            val=servo.time_constant_s or 0.03,
            units="s",
            desc="first-order lag of every surface's servo",
        )
        self.add_output("peak_attitude", val=0.0, units="rad", desc="worst peak roll or pitch deviation")
        self.add_output("recovery_time", val=0.0, units="s", desc="worst recovery time (capped at the run)")
        self.add_output(
            "attitude_margin", val=1.0, units=None, desc="1 - peak_attitude / attitude bound (>= 0: within)"
        )
        self.add_output(
            "recovery_margin", val=1.0, units=None, desc="1 - recovery_time / recovery bound (>= 0: in time)"
        )
        self.declare_partials("*", "*", method="fd")

    def _settings(self, rate: float, tau: float) -> ClosedLoopSettings:
        s = self.options["settings"]
        delay = s.surface.delay_s if s.surface is not None else 0.0
        servo = EffectorDynamicsSpec(rate_limit_per_s=rate, time_constant_s=tau, delay_s=delay)
        return dataclasses.replace(s, surface=servo)

    def compute(self, inputs, outputs):
        s = self._settings(float(inputs["servo_rate_limit"][0]), float(inputs["servo_time_constant"][0]))
        vehicle = with_actuators(self.options["vehicle"].scaled(inputs["K"]), s)
        runs = simulate_many(
            vehicle,
            [timed_failure(f, s.onset) for f in self.options["failures"]],
            gain=self._gain,
            keep_histories=False,
            **s.run_options(),
        )
        peak = max(r.metrics.peak_attitude for r in runs)
        recovery = min(max(r.metrics.recovery_time for r in runs), s.duration)
        outputs["peak_attitude"] = peak
        outputs["recovery_time"] = recovery
        outputs["attitude_margin"] = 1.0 - peak / s.bounds.max_attitude
        outputs["recovery_margin"] = 1.0 - recovery / s.bounds.max_recovery_s
        if not math.isfinite(peak):
            raise om.AnalysisError("a transient diverged (non-finite peak attitude)")
