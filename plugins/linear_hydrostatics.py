"""Linear hydrostatic restoring about the calm-water equilibrium: buoyancy m g minus C eta.

    Q = m g e_z - C eta

eta = [x, y, z of G minus equilibrium, roll, pitch - trim, yaw] (mjship.sim.plugin.ShipState);
Q is declared as LinearTerms, a generalised force: force in the earth frame, moment about G
about the body axes (for the small motions where the model holds, body and earth axes
coincide). C is the 6x6 hydrostatic stiffness about G (Capytaine's definition, from
mjship.hydrostatics.stiffness_matrix unless ``stiffness`` is given; in free floating
equilibrium C33 = rho g A_wp, C44 = rho g V GM_T, C55 = rho g V GM_L, with the heave-pitch and
heave-roll couplings from the waterplane's first moments; see docs/theory/hydrostatics.md). The
constant m g balances gravity, so the equilibrium is exact.
"""
from __future__ import annotations

import numpy as np

from mjship.sim.plugin import LinearTerms, Parameter, Plugin
from mjship.sim.params import Params


class LinearHydrostatics(Plugin):
    """Constant buoyancy plus the linear hydrostatic stiffness about G."""

    name = "linear_hydrostatics"
    parameters = (
        Parameter("stiffness", "N/m, N/rad, N m/rad", "computed from the hull",
                  "C about G: 6 diagonal values or a 6x6 matrix"),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
        C = p.matrix6("stiffness")
        if C is None:
            from mjship.hydrostatics import stiffness_matrix
            C = stiffness_matrix(ship)
        self.C = np.asarray(C, dtype=float)
        self.weight = ship.mass * ship.g

    def linear_terms(self):
        """f0 = m g e_z, K = C, no damping."""
        f0 = np.zeros(6)
        f0[2] = self.weight
        return LinearTerms(f0, self.C, np.zeros((6, 6)))


PLUGIN = LinearHydrostatics
