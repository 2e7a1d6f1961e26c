"""The air density box of the FAST-UAV adapters: a FAST-UAV altitude and ΔISA → ISA density."""

from __future__ import annotations

import openmdao.api as om

from ftsizing.model.physics.atmosphere import isa_air_density, isa_air_density_partials
from ftsizing.plugin.fastuav.names import DISA, FT_MULTIROTOR, TAKEOFF_ALTITUDE

__all__ = ["IsaAirDensity"]


class IsaAirDensity(om.ExplicitComponent):
    r"""A FAST-UAV mission altitude and ΔISA → air density of the ISA troposphere.

    .. math::

        \rho = \frac{p_0 (1 - L h / T_0)^{g_0/(R L)}}{R\,(T_0 - L h + \Delta T_{ISA})}

    (ICAO Doc 7488/3: :func:`ftsizing.model.physics.atmosphere.isa_air_density`), with
    analytic partials (:func:`~ftsizing.model.physics.atmosphere.isa_air_density_partials`).
    The options name the altitude read (default FAST-UAV's takeoff altitude) and the
    density written (default the multirotor block's).
    """

    def initialize(self):
        self.options.declare(
            "altitude", default=TAKEOFF_ALTITUDE, types=str, desc="FAST-UAV's altitude variable (m)"
        )
        self.options.declare(
            "altitude_desc",
            default="takeoff altitude of the sizing mission",
            types=str,
            desc="description of the altitude input",
        )
        self.options.declare(
            "defaults",
            default=(0.0, 0.0),
            types=tuple,
            desc="default values of the altitude (m) and ΔISA (K) inputs; NaN where the "
            "FAST-UAV configuration must give them",
        )
        self.options.declare(
            "air_density",
            default=f"{FT_MULTIROTOR}:air_density",
            types=str,
            desc="name of the air density output (kg/m**3)",
        )
        self.options.declare(
            "air_density_desc", default="air density in hover (ISA)", types=str, desc="its description"
        )

    def setup(self):
        opt = self.options
        altitude, d_isa = opt["defaults"]
        self.add_input(opt["altitude"], val=altitude, units="m", desc=opt["altitude_desc"])
        self.add_input(DISA, val=d_isa, units="K", desc="temperature offset from ISA")
        self.add_output(opt["air_density"], val=1.225, units="kg/m**3", desc=opt["air_density_desc"])
        self.declare_partials(opt["air_density"], [opt["altitude"], DISA])

    def compute(self, inputs, outputs):
        opt = self.options
        outputs[opt["air_density"]] = isa_air_density(inputs[opt["altitude"]], inputs[DISA])

    def compute_partials(self, inputs, partials):
        opt = self.options
        d_h, d_disa = isa_air_density_partials(inputs[opt["altitude"]], inputs[DISA])
        partials[opt["air_density"], opt["altitude"]] = d_h
        partials[opt["air_density"], DISA] = d_disa
