"""Linear and quadratic damping of the hull motions (for tests and simple calibrated models).

    F_i = -B1_ij nu_j - B2_i |nu_i| nu_i

nu = [earth-frame velocity of G, body-frame angular velocity]; the damping moment acts about the
body axes and is returned rotated to the earth frame (without the quadratic part the load is
declared as LinearTerms, a generalised force in the same coordinates). For roll this is the
classical B44 phi_dot + B44q |phi_dot| phi_dot form (Himeno 1981, eq. 1). ``critical_fraction``
adds to B1 the diagonal 2 zeta_i sqrt((M_ii + A_ii) C_ii), a fraction zeta_i of the critical
damping of each DOF taken alone, with the ship's rigid-body mass M, the ``added_mass`` given
here and the hydrostatic stiffness C (``stiffness``, or computed from the hull).
"""
from __future__ import annotations

import numpy as np

from mjship.sim.plugin import LinearTerms, Parameter, Plugin, VelocityDamping
from mjship.sim.params import Params


class Damping(Plugin):
    """Linear (6x6) plus diagonal quadratic damping on the free joint's velocities."""

    name = "damping"
    parameters = (
        Parameter("linear", "N s/m, N m s/rad", "[0, 0, 0, 0, 0, 0]",
                  "B1: 6 diagonal values or a 6x6 matrix"),
        Parameter("quadratic", "N s^2/m^2, N m s^2/rad^2", "[0, 0, 0, 0, 0, 0]",
                  "B2: 6 diagonal values"),
        Parameter("critical_fraction", "1", "none",
                  "6 fractions of critical damping, added to B1"),
        Parameter("added_mass", "kg, kg m^2", "[0, 0, 0, 0, 0, 0]",
                  "diagonal added mass used with critical_fraction"),
        Parameter("stiffness", "N/m, N m/rad", "the hull's hydrostatic stiffness",
                  "diagonal stiffness used with critical_fraction"),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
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
        """D = B1 when there is no quadratic part, else None (the force is then evaluated)."""
        if self._quadratic:
            return None
        return LinearTerms(np.zeros(6), np.zeros((6, 6)), self.B1)

    def compiled_terms(self):
        """Linear terms, or with a quadratic part VelocityDamping."""
        if not self._quadratic:
            return super().compiled_terms()
        return (VelocityDamping(self.B1, self.B2, np.zeros(6)),)

    def force(self, t, state, x):
        """-(B1 nu + B2 |nu| nu), the moment rotated from the body to the earth axes."""
        nu = state.nu
        f = self.B1 @ nu
        if self._quadratic:
            f += self.B2 * np.abs(nu) * nu
        f[3:] = state.R @ f[3:]
        return -f


PLUGIN = Damping
