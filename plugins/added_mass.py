"""A constant added-mass matrix A (about G, on the free joint's velocities), included exactly by
the core in the mass matrix; it adds no force of its own.

For free-decay checks and simple models: the equations become (M + A) nu_dot = ..., so a heave
oscillator has period 2 pi sqrt((m + A33) / C33). A is the matrix on ``nu`` (translations in the
earth frame, rotations about the body axes, which coincide for small motions). It must be
symmetric positive semi-definite: the fluid's kinetic energy 1/2 nu^T A nu is never negative
(Newman 1977, "Marine Hydrodynamics", sec. 4.13).
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.sim.plugin import Parameter, Plugin
from mjship.sim.params import Params


class AddedMass(Plugin):
    """A constant, symmetric positive semi-definite added mass about G."""

    name = "added_mass"
    force_free = True
    parameters = (
        Parameter("matrix", "kg, kg m, kg m^2", "required",
                  "added mass about G: 6 diagonal values or a 6x6 matrix"),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
        A = p.matrix6("matrix")
        if A is None:
            raise InputError("is required", file=p.file, field=p.field("matrix"))
        if not np.allclose(A, A.T, rtol=1e-9, atol=1e-9 * np.abs(A).max()) or \
                np.linalg.eigvalsh(0.5 * (A + A.T)).min() < -1e-9 * np.abs(A).max():
            raise InputError("must be symmetric positive semi-definite", file=p.file,
                             field=p.field("matrix"), value=A.tolist())
        self.A = A

    def added_mass(self):
        """The matrix as given [kg, kg m, kg m^2]."""
        return self.A

    def force(self, t, state, x):
        """No force: the added mass acts through the mass matrix only."""
        return np.zeros(6)


PLUGIN = AddedMass
