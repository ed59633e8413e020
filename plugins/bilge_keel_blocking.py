"""Bilge-keel blocking roll damping after Lin & Kuang (2008), seed 000 eqs. 16-24.

The keels "block" the flow: over an effective area on the downstream side of each keel the
pressure that potential flow would have exerted is missing (eq. 17 deducts A_block from the
wetted surface of the pressure integral). Per keel segment j (mjship.rolldamping.bilge_keel):

    A_j(t)  = W_block H_bk L_j(t)                          (eq. 18)
    L_j(t)  = R_j(t) dl_j, R_j the submerged fraction of the segment's mid-span line against
              the incident-wave surface (eq. 19; zero when the keel is out of the water)
    W_block = sum_{k=0..K} C_{2k+1} (theta_m omega_bar)^{2k+1},  C_{2k+1} = 1/(K+1)  (eqs. 20-24)
    omega_bar = sum A_i omega_i / sum A_i of the incident waves (eq. 22), made non-dimensional
              as omega_bar sqrt(L/g) (the paper's frequency scale, its Fig. 2), or taken in rad/s
              with ``frequency_scale = "dimensional"``
    dF_j    = p_j A_j n_t,   dM_j = r_j x dF_j   (earth frame, about G)

n_t = -sign(u_n) n_plate is the outward normal of the trailing (downstream) face, u_n the normal
component of the keel's velocity relative to the water (incident-wave orbital velocity
subtracted): removing the pressure p_j from that face leaves a force opposite to the keel's
motion, i.e. damping.

Which pressure (``pressure``):
  "total" (default): p_j = -rho g z + p_dyn, hydrostatic + incident-wave dynamic pressure at the
     segment's mid-span point: the pressure that mjship's body-nonlinear plugins (hydrostatics,
     Froude-Krylov) integrate over the instantaneous wetted hull, so deducting A_block from the
     surface of that integral is eq. 17 read literally. The moment is then Coulomb-like
     (|M| ~ p A r, sign -sign(u_n)) and, through W_block ~ theta_m omega, its equivalent linear
     damping is nearly amplitude-independent. On a 154 m Lewis-form frigate (span 1.25 m, keels
     102 m, 5-15 deg, omega_n) it gives 2.2-3.3 times Ikeda's bilge-keel component.
  "stagnation": p_j = 1/2 rho u_n^2, the pressure potential flow recovers on the downstream face
     of a plate and the separated wake does not (the Landau-Lifshitz blocking picture): a
     quadratic damping with drag coefficient W_block. Physically cleaner for a thin keel (the
     hydrostatic pressure acts on both faces), but on the same frigate only 0.2-1 % of Ikeda's
     component, far from the paper's "about one third" effect; kept for comparison.

theta_m (``theta_m_deg``): a number (the paper's procedure: the roll magnitude of a run without
keels) or "online" (default): the largest |roll| over the last roll period 2 pi/omega_bar (in
a decay: the largest so far until one period has passed).
Other keys: ``omega`` [rad/s] (the frequency in calm water, where there are no incident waves;
required there), ``order`` K (default 3), ``frequency_scale`` ("froude" | "dimensional").
"""
from __future__ import annotations

from collections import deque

import numpy as np

from mjship.errors import InputError
from mjship.rolldamping.bilge_keel import keel_geometry, submerged_fraction, w_block, weighted_frequency
from mjship.sim.plugin import Plugin
from mjship.sim.params import Params


def _cross(a, b):
    """Row-wise cross product (n, 3) written out: np.cross costs ~10x more at n ~ 30."""
    a = np.broadcast_to(a, np.broadcast_shapes(np.shape(a), np.shape(b)))
    b = np.broadcast_to(b, a.shape)
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                     a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


class BilgeKeelBlocking(Plugin):
    name = "bilge_keel_blocking"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        p = Params(self.name, params, scenario,
                   {"pressure", "theta_m_deg", "omega", "order", "frequency_scale"})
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
        return dict(self._out)


PLUGIN = BilgeKeelBlocking
