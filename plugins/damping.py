"""Linear and quadratic damping of the hull motions (for tests and simple calibrated models).

    F_i = -B1_ij nu_j - B2_i |nu_i| nu_i

nu = [earth-frame velocity of G, body-frame angular velocity]; the damping moment acts about the
body axes and is returned rotated to the earth frame. B1 is given as a 6x6 matrix or its
diagonal [N s/m, N m s/rad], B2 as 6 diagonal values [N s^2/m^2, N m s^2/rad^2]. For roll this
is the classical B44 phi_dot + B44q |phi_dot| phi_dot form (e.g. Himeno 1981, eq. 1).
Parameters: ``linear`` and ``quadratic``; ``critical_fraction`` (6 values) sets B1 from a
fraction zeta of critical damping 2 zeta sqrt((M + A) C) per DOF, using the ship's mass
matrix, the plugin ``added_mass`` values given here (6 values, default 0) and ``stiffness``.
"""
from __future__ import annotations

import numpy as np

from mjship.sim.plugin import LinearTerms, Plugin
from mjship.sim.params import Params


class Damping(Plugin):
    name = "damping"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario,
                   {"linear", "quadratic", "critical_fraction", "added_mass", "stiffness"})
        B1 = p.matrix6("linear", np.zeros((6, 6)))
        zeta = p.vector("critical_fraction", 6)
        if zeta is not None:
            C = p.vector("stiffness", 6)
            if C is None:
                from mjship.hydrostatics import stiffness_matrix
                C = np.diag(stiffness_matrix(ship))
            M = np.concatenate([[ship.mass] * 3, np.diag(ship.inertia)])
            M = M + p.vector("added_mass", 6, np.zeros(6))
            B1 = B1 + np.diag(2 * zeta * np.sqrt(M * np.clip(C, 0, None)))
        self.B1 = B1
        self.B2 = p.vector("quadratic", 6, np.zeros(6))
        self._quadratic = bool(np.any(self.B2))

    def linear_terms(self):
        if self._quadratic:
            return None
        return LinearTerms(np.zeros(6), np.zeros((6, 6)), self.B1)

    def force(self, t, state, x):
        nu = state.nu
        f = self.B1 @ nu
        if self._quadratic:
            f += self.B2 * np.abs(nu) * nu
        f[3:] = state.R @ f[3:]
        return -f


PLUGIN = Damping
