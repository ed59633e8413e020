"""Linear hydrostatic restoring about the calm-water equilibrium.

    F = m g e_z - C eta

eta = [x, y, z of G minus equilibrium, roll, pitch - trim, yaw] (mjship.sim.plugin.ShipState),
the restoring moment acting about the body axes (a generalised force of the linear model: for
the small motions where the model holds, body and earth axes coincide),
C the 6x6 hydrostatic stiffness about G (Capytaine's definition; for a ship in free floating
equilibrium C33 = rho g A_wp, C44 = rho g V GM_T, C55 = rho g V GM_L, with the heave-pitch and
heave-roll couplings from the waterplane's first moments). The constant m g balances gravity, so
the equilibrium is exact. Frame: earth-frame force, moment about G; valid for small motions.
Parameters: ``stiffness`` (6 diagonal values or 6x6) to override the computed matrix.
"""
from __future__ import annotations

import numpy as np

from mjship.sim.plugin import LinearTerms, Plugin
from mjship.sim.params import Params


class LinearHydrostatics(Plugin):
    name = "linear_hydrostatics"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, {"stiffness"})
        C = p.matrix6("stiffness")
        if C is None:
            from mjship.hydrostatics import stiffness_matrix
            C = stiffness_matrix(ship)
        self.C = np.asarray(C, dtype=float)
        self.weight = ship.mass * ship.g

    def linear_terms(self):
        f0 = np.zeros(6)
        f0[2] = self.weight
        return LinearTerms(f0, self.C, np.zeros((6, 6)))


PLUGIN = LinearHydrostatics
