"""Bilge-keel blocking roll damping (Lin & Kuang 2008, eqs. 16-24): the pressure missing from the
area each bilge keel blocks on its downstream side, as a force on the hull and its moment about G.

    dF_j = p_j A_j n_t,   dM_j = r_j x dF_j,   A_j(t) = W_block H_bk R_j(t) dl_j   (eqs. 17-19)
    W_block = sum_{k=0..K} C_{2k+1} (theta_m omega_bar)^{2k+1},  C_{2k+1} = 1/(K+1)  (eqs. 20-24)

per keel segment j (mjship/rolldamping/bilge_keel.py): R_j is the submerged fraction of the
segment's mid-span line against the incident-wave surface, omega_bar the amplitude-weighted
mean encounter frequency of the sea (eq. 22; a given ``omega`` in calm water), made
non-dimensional as omega_bar sqrt(L/g) by default, and theta_m the roll magnitude (given, or
the largest |roll| over the last roll period). n_t = -sign(u_n) n_plate is the outward normal of
the downstream face, u_n the keel's normal velocity relative to the water (incident orbital
velocity subtracted), so removing p_j there leaves a force opposing the keel's motion. The
pressure p_j is the total (hydrostatic + incident-wave) pressure at the segment's mid-span point
(``pressure = "total"``, eq. 17 read literally) or the stagnation pressure 1/2 rho u_n^2
(``"stagnation"``). Force in the earth frame, moment about G along the earth axes. The model:
docs/theory/bilge_keel_blocking.md; the pressure choice, theta_m and omega_bar:
docs/theory/plugin_bilge_keel_blocking.md.
"""
from __future__ import annotations

from collections import deque

import numpy as np

from mjship.errors import InputError
from mjship.rolldamping.bilge_keel import keel_geometry, submerged_fraction, w_block, weighted_frequency
from mjship.sim.plugin import Parameter, Plugin
from mjship.sim.params import Params


def _cross(a, b):
    """Row-wise cross product (n, 3) written out: np.cross costs ~10x more at n ~ 30."""
    a = np.broadcast_to(a, np.broadcast_shapes(np.shape(a), np.shape(b)))
    b = np.broadcast_to(b, a.shape)
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                     a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


class BilgeKeelBlocking(Plugin):
    """The blocked-area pressure force of Lin & Kuang 2008 on the ship's bilge keels."""

    name = "bilge_keel_blocking"
    output_units = {"w_block": "1", "theta_m": "rad", "submerged_length": "m",
                    "roll_moment": "N m"}
    parameters = (
        Parameter("pressure", "", '"total"', 'pressure removed: "total" or "stagnation"'),
        Parameter("theta_m_deg", "deg", '"online"',
                  'roll magnitude theta_m, or "online": largest |roll| over the last period'),
        Parameter("omega", "rad/s", "the sea's mean encounter frequency; required in calm water",
                  "frequency omega_bar (replaces the sea's)"),
        Parameter("order", "1", "3", "K: W_block has the odd powers up to 2K + 1"),
        Parameter("frequency_scale", "", '"froude"',
                  'omega_bar sqrt(L/g) ("froude") or omega_bar in rad/s ("dimensional")'),
    )

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario, self.parameter_names())
        self._p = p
        self.pressure = self.params.get("pressure", "total")
        if self.pressure not in ("stagnation", "total"):
            raise InputError("must be 'stagnation' or 'total'", file=p.file, field=p.field("pressure"),
                             value=self.pressure)
        th = self.params.get("theta_m_deg", "online")
        if th == "online":
            self.theta_m = None
        else:
            self.theta_m = np.radians(p.number("theta_m_deg", nonnegative=True))
        self.order = int(p.number("order", 3, nonnegative=True))
        self.scale_kind = self.params.get("frequency_scale", "froude")
        if self.scale_kind not in ("froude", "dimensional"):
            raise InputError("must be 'froude' or 'dimensional'", file=p.file,
                             field=p.field("frequency_scale"), value=self.scale_kind)
        self.omega_param = self.params.get("omega")
        if self.omega_param is not None:
            self.omega_param = p.number("omega")
            if self.omega_param <= 0:
                raise InputError("must be positive", file=p.file, field=p.field("omega"), value=self.omega_param)
        self.geom = keel_geometry(ship)
        if self.geom.length.size == 0:
            raise InputError("the ship has no bilge keels", file=getattr(ship, "file", None),
                             field="appendages.bilge_keels", value=[])
        cog = np.asarray(ship.cog, float)
        self.a_b = self.geom.a - cog
        self.b_b = self.geom.b - cog
        self.m_b = 0.5 * (self.a_b + self.b_b)
        self.rho, self.g = ship.rho, ship.g
        self.sea = None
        self._hist = deque()
        self._out = {}

    def setup(self, ctx):
        """Fix omega_bar (the sea's weighted encounter frequency or ``omega``) and the period."""
        self.sea = ctx.sea
        if self.sea is not None:
            omega = weighted_frequency(self.sea.amplitude, self.sea.encounter_omega)
        elif self.omega_param is not None:
            omega = self.omega_param
        else:
            raise InputError("calm water: give the roll frequency 'omega' [rad/s]", file=self._p.file,
                             field=self._p.field("omega"))
        if self.omega_param is not None:
            omega = self.omega_param
        self.omega = float(omega)
        self.omega_hat = self.omega * (np.sqrt(self.ship.length / self.g) if self.scale_kind == "froude" else 1.0)
        self.period = 2 * np.pi / self.omega

    def _theta(self, t, roll):
        if self.theta_m is not None:
            return self.theta_m
        # sliding-window maximum over the last period: a deque of decreasing values
        h, v = self._hist, abs(roll)
        while h and h[-1][1] <= v:
            h.pop()
        h.append((t, v))
        while h[0][0] < t - self.period:
            h.popleft()
        return h[0][1]

    def force(self, t, state, x):
        """Sum of p_j A_j n_t over the keel segments and its moment about G."""
        R, pos = state.R, state.pos
        a = pos + self.a_b @ R.T
        b = pos + self.b_b @ R.T
        mid = pos + self.m_b @ R.T
        sea = self.sea
        if sea is None:
            frac = submerged_fraction(a, b, 0.0, 0.0)
            v_w = 0.0
            p_dyn = 0.0
        else:
            frac = submerged_fraction(a, b, sea.elevation(a[:, 0], a[:, 1], t), sea.elevation(b[:, 0], b[:, 1], t))
            v_w = sea.velocity(mid[:, 0], mid[:, 1], mid[:, 2], t)
            p_dyn = sea.pressure(mid[:, 0], mid[:, 1], mid[:, 2], t) if self.pressure == "total" else 0.0
        theta = self._theta(t, state.euler[0])
        wb = float(w_block(theta, self.omega_hat, self.order))
        n_plate = self.geom.plate_normal @ R.T
        r = mid - pos
        w = state.omega_earth
        u = state.vel + _cross(w, r) - v_w
        un = np.sum(u * n_plate, axis=1)
        if self.pressure == "stagnation":
            pr = 0.5 * self.rho * un ** 2
        else:
            pr = np.maximum(-self.rho * self.g * mid[:, 2] + p_dyn, 0.0)
        area = wb * self.geom.span * self.geom.length * frac
        n_t = -np.sign(un)[:, None] * n_plate
        df = (pr * area)[:, None] * n_t
        f = np.zeros(6)
        f[:3] = df.sum(axis=0)
        f[3:] = _cross(r, df).sum(axis=0)
        self._out = {"w_block": wb, "theta_m": theta, "submerged_length": float(np.sum(self.geom.length * frac)),
                     "roll_moment": float(f[3:] @ R[:, 0])}
        return f

    def outputs(self):
        """W_block, theta_m, the submerged keel length and the roll moment of the last step."""
        return dict(self._out)


PLUGIN = BilgeKeelBlocking
