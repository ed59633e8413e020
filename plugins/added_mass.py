"""A constant added-mass matrix (body frame about G), included exactly by the core.

For free-decay checks and simple models: the equations become (M + A) nu_dot = ..., so a heave
oscillator has period 2 pi sqrt((m + A33) / C33). Parameter ``matrix``: 6 diagonal values or a
6x6 matrix [kg, kg m, kg m^2]; it must be symmetric positive semi-definite (an added-mass matrix
is: it is the kinetic energy of the fluid, Newman 1977 sec. 4.13).
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.sim.plugin import Plugin
from mjship.sim.params import Params


class AddedMass(Plugin):
    name = "added_mass"
    force_free = True

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, {"matrix"})
        A = p.matrix6("matrix")
        if A is None:
            raise InputError("is required", file=p.file, field=p.field("matrix"))
        if not np.allclose(A, A.T, rtol=1e-9, atol=1e-9 * np.abs(A).max()) or \
                np.linalg.eigvalsh(0.5 * (A + A.T)).min() < -1e-9 * np.abs(A).max():
            raise InputError("must be symmetric positive semi-definite", file=p.file,
                             field=p.field("matrix"), value=A.tolist())
        self.A = A

    def added_mass(self):
        return self.A

    def force(self, t, state, x):
        return np.zeros(6)


PLUGIN = AddedMass
