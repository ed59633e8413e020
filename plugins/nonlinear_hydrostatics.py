"""Body-nonlinear hydrostatics: calm-water pressure integrated over the instantaneous wetted hull.

    F = -∫_{S_w(t)} p n dS,   M_G = -∫_{S_w(t)} p (r - r_G) x n dS,   p = -rho g z  (z <= 0)

S_w(t) is the part of the hull mesh below z = 0 at the current pose, clipped exactly triangle by
triangle (mjship.geometry.clip); n is the outward normal, so F is the buoyancy (Archimedes: F =
rho g V e_z, acting through the centre of buoyancy). Large heel, trim and heave are exact up to
the mesh resolution, which is how GZ/KN curves are defined (e.g. Vredeveldt & Journee 1993,
sec. 3.5 "nonlinear restoring from KN curves"; here integrated directly instead of tabulated).
Earth-frame force, moment about G in the earth frame. Waves: see plugins/froude_krylov.py.
"""
from __future__ import annotations

import numpy as np

from mjship.sim.plugin import Plugin
from mjship.sim.params import Params


class NonlinearHydrostatics(Plugin):
    name = "nonlinear_hydrostatics"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        Params(self.name, params, scenario, set())
        from mjship.geometry.clip import WettedSurface

        self.surface = WettedSurface(np.asarray(ship.mesh.vertices, float) - ship.cog,
                                     np.asarray(ship.mesh.faces))

    def force(self, t, state, x):
        F, M = self.surface.hydrostatic_wrench(state.R, state.pos, self.ship.rho, self.ship.g)
        return np.concatenate((F, M))


PLUGIN = NonlinearHydrostatics
