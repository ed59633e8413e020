"""Nonlinear roll damping moment for the time domain.

    M_x = -(B1 p + B2 p |p| + B3 p^3)        about the body x axis through G

p = body-frame roll rate (state.omega[0]); the moment vector (M_x, 0, 0) in body axes is
returned rotated to the earth frame (plugin protocol). The three terms are the velocity forms
whose equivalent linear value is B1 + 8/(3 pi) omega phi_a B2 + 3/4 omega^2 phi_a^2 B3
(Himeno 1981 eq. 15; :mod:`mjship.rolldamping.equivalent`).

Scenario parameters (``[[plugins]] name = "roll_damping"``):

``mode = "coefficients"`` (default): ``linear`` B1 [N m s/rad], ``quadratic`` B2 [N m s^2/rad^2],
``cubic`` B3 [N m s^3/rad^3].

``mode = "ikeda"``: Ikeda's components (:mod:`mjship.rolldamping.ikeda`) for the ship's hull and
bilge keels, each in its own velocity form: friction, lift and wave are linear in p; the eddy
part is quadratic; the bilge-keel normal force is linear + quadratic (C_D = 22.5 b/(pi r phi_a f)
+ 2.4); the bilge-keel hull pressure (whose S_0 depends on phi_a) is fitted by B1 + B2 form over
``fit_amplitudes_deg`` (default [2, 30]). The frequency-dependent parts are evaluated at
``omega`` [rad/s] (the roll natural frequency or the wave frequency; required). Other keys:
``speed`` [m/s] (default 0), ``components`` (list, default all of friction, eddy, lift,
bk_normal, bk_hull; add "wave" only if no radiation plugin supplies B44), ``wave_damping`` B_W0
[N m s/rad] (used with "wave"), ``stations`` (default 41), ``turbulent_friction`` (default true).
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.rolldamping.equivalent import fit_velocity_form
from mjship.sim.plugin import Plugin
from mjship.sim.params import Params

_ALL = ("friction", "eddy", "lift", "wave", "bk_normal", "bk_hull")
_DEFAULT = ("friction", "eddy", "lift", "bk_normal", "bk_hull")


def ikeda_velocity_forms(ship, omega, speed=0.0, components=_DEFAULT, wave_damping=0.0,
                         fit_amplitudes=np.radians(np.linspace(2.0, 30.0, 15)), stations=41,
                         turbulent_friction=True):
    """{component: (B1, B2)} of Ikeda's components of ``ship`` at roll frequency omega."""
    from mjship.rolldamping.hull import keel_strips, strips_from_ship
    from mjship.rolldamping.ikeda import ikeda

    hull = strips_from_ship(ship, stations)
    keels = keel_strips(ship)
    amps = np.asarray(fit_amplitudes, float)
    res = ikeda(hull, np.full(amps.shape, float(omega)), amps, speed, wave_damping, keels,
                rho=ship.rho, g=ship.g, turbulent_friction=turbulent_friction)
    return {c: fit_velocity_form(getattr(res, c), omega, amps) for c in components}


class RollDamping(Plugin):
    name = "roll_damping"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario,
                   {"mode", "linear", "quadratic", "cubic", "omega", "speed", "components",
                    "wave_damping", "fit_amplitudes_deg", "stations", "turbulent_friction"})
        mode = self.params.get("mode", "coefficients")
        if mode not in ("coefficients", "ikeda"):
            raise InputError("must be 'coefficients' or 'ikeda'", file=p.file, field=p.field("mode"), value=mode)
        self.forms = {}
        if mode == "coefficients":
            self.b1 = p.number("linear", 0.0)
            self.b2 = p.number("quadratic", 0.0)
            self.b3 = p.number("cubic", 0.0)
        else:
            omega = p.number("omega")
            if omega <= 0:
                raise InputError("must be positive", file=p.file, field=p.field("omega"), value=omega)
            comps = self.params.get("components", list(_DEFAULT))
            if not isinstance(comps, list) or not comps or any(c not in _ALL for c in comps):
                raise InputError(f"must be a list drawn from {list(_ALL)}", file=p.file,
                                 field=p.field("components"), value=comps)
            amps = self.params.get("fit_amplitudes_deg", [2.0, 30.0])
            if (not isinstance(amps, list) or len(amps) != 2 or not all(isinstance(a, (int, float)) for a in amps)
                    or not 0 < amps[0] < amps[1] <= 90):
                raise InputError("must be [low, high] degrees with 0 < low < high <= 90", file=p.file,
                                 field=p.field("fit_amplitudes_deg"), value=amps)
            self.forms = ikeda_velocity_forms(
                ship, omega, p.number("speed", 0.0, nonnegative=True), tuple(comps),
                p.number("wave_damping", 0.0, nonnegative=True),
                np.radians(np.linspace(amps[0], amps[1], 15)), int(p.number("stations", 41)),
                bool(self.params.get("turbulent_friction", True)))
            self.b1 = sum(f[0] for f in self.forms.values())
            self.b2 = sum(f[1] for f in self.forms.values())
            self.b3 = 0.0
        self._m = 0.0

    def force(self, t, state, x):
        pr = float(state.omega[0])
        m = -(self.b1 * pr + self.b2 * pr * abs(pr) + self.b3 * pr ** 3)
        self._m = m
        f = np.zeros(6)
        f[3:] = state.R[:, 0] * m
        return f

    def outputs(self):
        return {"roll_moment": self._m}


PLUGIN = RollDamping
