"""A prescribed external load: a steady, ramped or harmonic force and moment about G (wind
heeling, towing, forced-oscillation tests).

    F(t) = r(t) F0 cos(omega t + phase),   r(t) = min(1, t / ramp)  (r = 1 without a ramp;
                                                                    omega = 0: a steady load)

F0 = [Fx, Fy, Fz, Mx, My, Mz]. With ``frame = "earth"`` the force and the moment about G are
along the earth axes; with ``frame = "body"`` both are along the body axes and turn with the
hull (e.g. a heeling moment that stays about the ship's x axis) and are returned rotated to the
earth frame.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.sim.plugin import Parameter, Plugin
from mjship.sim.params import Params


class ExternalForce(Plugin):
    """A steady, ramped or harmonic wrench given in the earth or the body axes."""

    name = "external_force"
    parameters = (
        Parameter("force", "N, N m", "[0, 0, 0, 0, 0, 0]",
                  "amplitude F0: force and moment about G"),
        Parameter("ramp", "s", "0", "linear ramp-up time (0: none)"),
        Parameter("frame", "", '"earth"', 'axes of F0: "earth" or "body"'),
        Parameter("omega", "rad/s", "0", "frequency of a harmonic load (0: steady)"),
        Parameter("phase_deg", "deg", "0", "phase of the harmonic load"),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
        self.F0 = p.vector("force", 6, np.zeros(6))
        self.ramp = p.number("ramp", 0.0, nonnegative=True)
        self.omega = p.number("omega", 0.0, nonnegative=True)
        self.phase = np.radians(p.number("phase_deg", 0.0))
        self.frame = p.params.get("frame", "earth")
        if self.frame not in ("earth", "body"):
            raise InputError("must be 'earth' or 'body'", file=p.file, field=p.field("frame"),
                             value=self.frame)

    def force(self, t, state, x):
        """r(t) F0 cos(omega t + phase), rotated to the earth frame for ``frame = "body"``."""
        r = 1.0 if self.ramp <= 0 else min(1.0, t / self.ramp)
        if self.omega > 0:
            r *= np.cos(self.omega * t + self.phase)
        f = r * self.F0
        if self.frame == "body":
            R = state.R
            return np.concatenate((R @ f[:3], R @ f[3:]))
        return f


PLUGIN = ExternalForce
