"""Soft horizontal restoring: a weak spring and damper on surge, sway and yaw.

    F_i = -k_i eta_i - c_i nu_i,   k_i = (M_ii + A_ii) (2 pi / T_i)^2,   c_i = 2 zeta (M_ii + A_ii) 2 pi / T_i

for i = surge, sway, yaw, as the soft moorings of seakeeping model tests (e.g. ITTC Recommended
Procedure 7.5-02-07-02.1, "Seakeeping experiments": horizontal restraint with natural periods
well above the wave periods) or an idealised autopilot for yaw. The hull has no hydrostatic
restoring in these modes, so without it a free run drifts and turns under second-order and
slowly varying loads. With natural periods T_i far above the wave periods the first-order
response is unaffected (the spring force is (T_wave / T_i)^2 of the inertia force).
Declared as LinearTerms: a generalised force (surge and sway in the earth frame, the yaw moment
about the body z axis). M_ii are the ship's mass and I_zz, A_ii the ``added_mass`` given here.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.sim.plugin import LinearTerms, Parameter, Plugin
from mjship.sim.params import Params

_DOFS = (0, 1, 5)


class SoftMooring(Plugin):
    """Springs and dampers on surge, sway and yaw, tuned to given natural periods."""

    name = "soft_mooring"
    parameters = (
        Parameter("periods", "s", "[60, 60, 60]", "natural periods T of surge, sway, yaw"),
        Parameter("damping_ratio", "1", "0.2", "fraction zeta of critical damping"),
        Parameter("added_mass", "kg, kg, kg m^2", "[0, 0, 0]",
                  "A11, A22, A66 added to the mass in k and c"),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
        T = p.vector("periods", 3, np.full(3, 60.0))
        if np.any(T <= 0):
            raise InputError("must be positive", file=p.file, field=p.field("periods"),
                             value=T.tolist())
        zeta = p.number("damping_ratio", 0.2, nonnegative=True)
        A = p.vector("added_mass", 3, np.zeros(3))
        M = np.array([ship.mass, ship.mass, ship.inertia[2, 2]]) + A
        w = 2 * np.pi / T
        self.K = np.zeros((6, 6))
        self.D = np.zeros((6, 6))
        self.K[_DOFS, _DOFS] = M * w ** 2
        self.D[_DOFS, _DOFS] = 2 * zeta * M * w

    def linear_terms(self):
        """K = diag k_i, D = diag c_i on surge, sway and yaw."""
        return LinearTerms(np.zeros(6), self.K, self.D)


PLUGIN = SoftMooring
