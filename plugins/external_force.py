"""A prescribed external load: a steady, ramped or harmonic force/moment (wind heeling, towing,
forced-oscillation tests).

    F(t) = r(t) F0 cos(omega t + phase),   r(t) = min(1, t / ramp)  (r = 1 without a ramp;
                                                                    omega = 0: a steady load)

``force`` = [Fx, Fy, Fz, Mx, My, Mz]; ``omega`` [rad/s] and ``phase_deg`` make it harmonic;
``frame`` = "earth" (default: force in the earth frame,
moment about G in the earth frame) or "body" (both along the body axes, rotating with the hull,
e.g. a heeling moment that stays about the ship's x axis).
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.sim.plugin import Plugin
from mjship.sim.params import Params


class ExternalForce(Plugin):
    name = "external_force"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, {"force", "ramp", "frame", "omega", "phase_deg"})
        self.F0 = p.vector("force", 6, np.zeros(6))
        self.ramp = p.number("ramp", 0.0, nonnegative=True)
        self.omega = p.number("omega", 0.0, nonnegative=True)
        self.phase = np.radians(p.number("phase_deg", 0.0))
        self.frame = p.params.get("frame", "earth")
        if self.frame not in ("earth", "body"):
            raise InputError("must be 'earth' or 'body'", file=p.file, field=p.field("frame"),
                             value=self.frame)

    def force(self, t, state, x):
        r = 1.0 if self.ramp <= 0 else min(1.0, t / self.ramp)
        if self.omega > 0:
            r *= np.cos(self.omega * t + self.phase)
        f = r * self.F0
        if self.frame == "body":
            R = state.R
            return np.concatenate((R @ f[:3], R @ f[3:]))
        return f


PLUGIN = ExternalForce
