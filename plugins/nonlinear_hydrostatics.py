"""Body-nonlinear hydrostatics: the calm-water pressure integrated over the instantaneous wetted
hull, i.e. the buoyancy force and its moment about G at any heel, trim and heave.

    F = -∫_{S_w(t)} p n dS,   M_G = -∫_{S_w(t)} p (r - r_G) x n dS,   p = -rho g z  (z <= 0)

S_w(t) is the part of the hull mesh below z = 0 at the current pose, clipped exactly triangle by
triangle (mjship.geometry.clip; docs/theory/hydrostatics.md); n is the outward normal, so F is
the buoyancy (Archimedes: F = rho g V e_z, acting through the centre of buoyancy). Large heel,
trim and heave are exact up to the mesh resolution, which is how GZ/KN curves are defined
(Vredeveldt & Journee 1993, sec. 3.5, nonlinear restoring from KN curves; here integrated
directly instead of tabulated). Earth-frame force, moment about G along the earth axes.
Gravity is MuJoCo's. In waves use plugins/froude_krylov.py instead.
"""
from __future__ import annotations

import numpy as np

from mjship.sim.plugin import Plugin
from mjship.sim.params import Params


class NonlinearHydrostatics(Plugin):
    """Calm-water pressure on the exactly clipped wetted hull mesh."""

    name = "nonlinear_hydrostatics"
    parameters = ()

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        Params(self.name, params, scenario, self.parameter_names())
        from mjship.geometry.clip import WettedSurface

        self.surface = WettedSurface(np.asarray(ship.mesh.vertices, float) - ship.cog,
                                     np.asarray(ship.mesh.faces))

    def force(self, t, state, x):
        """The pressure integral over the hull below z = 0 at the current pose."""
        F, M = self.surface.hydrostatic_wrench(state.R, state.pos, self.ship.rho, self.ship.g)
        return np.concatenate((F, M))


PLUGIN = NonlinearHydrostatics
