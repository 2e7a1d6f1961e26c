"""Fault tolerance in time: effectors with dynamics and failures with onsets, in closed loop.

The static indices say whether an aircraft can hold its trim once a failure is there;
this layer asks what happens on the way: a surface that runs away at its rate limit, a
rotor that spins down, a fault detected some time later while the aircraft already
rolls. ``simulate(vehicle, "rho1:runaway@max t=0.5", latency=0.1)`` runs the vehicle's
linear model about trim with its effectors' saturation, rate limits, lags and delays,
an LQR on the virtual control and any registered allocator, and returns the time
histories, metrics and a dynamic verdict. It knows nothing of OpenMDAO.
"""

from ftsizing.dynamics.control_law import bryson_weights, lqr_gain
from ftsizing.dynamics.metrics import Bounds, DynamicVerdict, RunMetrics
from ftsizing.dynamics.plant import LinearPlant, linear_plant
from ftsizing.dynamics.signals import Doublet, Gust, Step
from ftsizing.dynamics.simulate import SimulationResult, simulate, simulate_many

__all__ = [
    "Bounds",
    "Doublet",
    "DynamicVerdict",
    "Gust",
    "LinearPlant",
    "RunMetrics",
    "SimulationResult",
    "Step",
    "bryson_weights",
    "linear_plant",
    "lqr_gain",
    "simulate",
    "simulate_many",
]
