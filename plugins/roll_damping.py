"""Nonlinear roll damping: a moment about the body x axis through G, linear, quadratic and cubic
in the roll rate, from given coefficients or from Ikeda's component method.

    M_x = -(B1 p + B2 p |p| + B3 p^3)        about the body x axis through G

p = body-frame roll rate (state.omega[0]); the moment vector (M_x, 0, 0) in body axes is
returned rotated to the earth frame (no force). The three terms are the velocity forms whose
equivalent linear value for roll phi_a cos(omega t) is B1 + 8/(3 pi) omega phi_a B2
+ 3/4 omega^2 phi_a^2 B3 (Himeno 1981 eq. 15; mjship/rolldamping/equivalent.py).

``mode = "coefficients"`` takes B1, B2, B3 as given. ``mode = "ikeda"`` builds them from Ikeda's
components for the ship's hull and bilge keels (Ikeda, Himeno & Tanaka 1978; Himeno 1981;
mjship/rolldamping/ikeda.py, docs/theory/roll_damping.md), each in its own velocity form:
friction, lift and wave are linear in p; the eddy part is quadratic; the bilge-keel normal force
is linear + quadratic (C_D = 22.5 b/(pi r phi_a f) + 2.4); the bilge-keel hull pressure (whose
S_0 depends on phi_a) is fitted by the B1 + B2 form over the amplitudes ``fit_amplitudes_deg``.
The frequency-dependent parts are evaluated at one roll frequency ``omega`` (the natural
frequency or the wave frequency). Add the "wave" component only if no radiation plugin supplies
B44 already.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.rolldamping.equivalent import fit_velocity_form
from mjship.sim.plugin import Parameter, Plugin, VelocityDamping
from mjship.sim.params import Params

_ALL = ("friction", "eddy", "lift", "wave", "bk_normal", "bk_hull")
_DEFAULT = ("friction", "eddy", "lift", "bk_normal", "bk_hull")


_STRIPS = {}


def ikeda_velocity_forms(ship, omega, speed=0.0, components=_DEFAULT, wave_damping=0.0,
                         fit_amplitudes=np.radians(np.linspace(2.0, 30.0, 15)), stations=41,
                         turbulent_friction=True):
    """{component: (B1, B2)} of Ikeda's components of ``ship`` at roll frequency omega."""
    from mjship.rolldamping.hull import keel_strips, strips_from_ship
    from mjship.rolldamping.ikeda import ikeda

    key = (id(ship), int(stations))
    if key not in _STRIPS or _STRIPS[key][0] is not ship:
        _STRIPS.clear()   # the members of a batch share one ship: its strips are cut once
        _STRIPS[key] = (ship, strips_from_ship(ship, stations), keel_strips(ship))
    _, hull, keels = _STRIPS[key]
    amps = np.asarray(fit_amplitudes, float)
    res = ikeda(hull, np.full(amps.shape, float(omega)), amps, speed, wave_damping, keels,
                rho=ship.rho, g=ship.g, turbulent_friction=turbulent_friction)
    return {c: fit_velocity_form(getattr(res, c), omega, amps) for c in components}


class RollDamping(Plugin):
    """-(B1 p + B2 p |p| + B3 p^3) about the body x axis, coefficients given or from Ikeda."""

    name = "roll_damping"
    output_units = {"roll_moment": "N m"}
    parameters = (
        Parameter("mode", "", '"coefficients"', '"coefficients" (B1, B2, B3 given) or "ikeda"'),
        Parameter("linear", "N m s/rad", "0", "B1 (coefficients mode)"),
        Parameter("quadratic", "N m s^2/rad^2", "0", "B2 (coefficients mode)"),
        Parameter("cubic", "N m s^3/rad^3", "0", "B3 (coefficients mode)"),
        Parameter("omega", "rad/s", "required (ikeda mode)",
                  "roll frequency of the frequency-dependent components"),
        Parameter("speed", "m/s", "0", "ship speed in Ikeda's components"),
        Parameter("components", "", '["friction", "eddy", "lift", "bk_normal", "bk_hull"]',
                  'Ikeda components summed (also "wave")'),
        Parameter("wave_damping", "N m s/rad", "0", 'B_W0, zero-speed wave damping for "wave"'),
        Parameter("fit_amplitudes_deg", "deg", "[2, 30]",
                  "roll amplitude range of the B1 + B2 fit"),
        Parameter("stations", "1", "41", "hull strips for Ikeda's components"),
        Parameter("turbulent_friction", "", "true",
                  "keep the turbulent term of Kato's friction coefficient"),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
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

    def compiled_terms(self):
        """The velocity forms as VelocityDamping on the roll DOF (body x axis)."""
        B1 = np.zeros((6, 6))
        B1[3, 3] = self.b1
        B2, B3 = np.zeros(6), np.zeros(6)
        B2[3], B3[3] = self.b2, self.b3
        return (VelocityDamping(B1, B2, B3),)

    def force(self, t, state, x):
        """The roll moment from the body-frame roll rate, along the hull's x axis in earth axes."""
        pr = float(state.omega[0])
        m = -(self.b1 * pr + self.b2 * pr * abs(pr) + self.b3 * pr ** 3)
        self._m = m
        f = np.zeros(6)
        f[3:] = state.R[:, 0] * m
        return f

    def outputs(self):
        """``roll_moment``: M_x of the last step [N m]."""
        return {"roll_moment": self._m}


PLUGIN = RollDamping
