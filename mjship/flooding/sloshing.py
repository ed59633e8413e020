"""Floodwater as MuJoCo bodies: a rigid part plus an equivalent pendulum for the lowest transverse
sloshing mode of each compartment, or the quasi-static level alone.

Lowest natural frequency of a rectangular tank of breadth b filled to depth h:
omega_1^2 = (pi g / b) tanh(pi h / b) (Trincas, after Abramson 1966, NASA SP-106, ch. 2); the
pendulum (Abramson 1966, ch. 6) has length g / omega_1^2 and the mass that reproduces the
free-surface moment; the rest of the water is rigid with the hull, placed so the whole water has
the exact quasi-static centre. The pendulum hinges about the hull x axis. Derivation:
docs/theory/sloshing.md.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np


def natural_frequency(b, h, g=9.81):
    """omega_1 [rad/s] of the lowest sloshing mode (Trincas / Abramson)."""
    b, h = np.asarray(b, float), np.asarray(h, float)
    return np.sqrt(np.pi * g / b * np.tanh(np.pi * h / b))


def pendulum(mass, mu, rho, area, breadth, depth, g=9.81):
    """(m_1, l, omega_1) of the equivalent pendulum (see module docstring)."""
    b = np.maximum(breadth, 1e-9)
    h = np.maximum(depth, 1e-9)
    w = natural_frequency(b, h, g)
    i = area * b * b / 12.0
    m1 = np.minimum(rho * mu * i * w * w / g, 0.9 * mass)
    return m1, g / (w * w), w


class FloodwaterBodies:
    """The bodies of all compartments' water in an MjSpec / MjModel (children of the hull)."""

    def __init__(self, names, sloshing=True, damping_ratio=0.05, ref_mass=1.0, ref_length=1.0):
        self.names = list(names)
        self.sloshing = bool(sloshing)
        self.zeta = float(damping_ratio)
        self._eps_m = 1e-9 * ref_mass
        self._eps_i = 1e-9 * ref_mass * ref_length ** 2

    def edit_spec(self, spec, parent="hull"):
        """Add the floodwater bodies (rigid part, pendulum on a hinge about x) under ``parent``
        to the MuJoCo spec, with negligible mass until :meth:`update` sets it."""
        hull = spec.body(parent)
        tiny = [self._eps_i] * 3
        for nm in self.names:
            hull.add_body(name=f"flood_{nm}", pos=[0, 0, 0], mass=self._eps_m, ipos=[0, 0, 0],
                          inertia=tiny)
            if self.sloshing:
                b = hull.add_body(name=f"slosh_{nm}", pos=[0, 0, 0], mass=self._eps_m,
                                  ipos=[0, 0, -0.1], inertia=tiny)
                b.add_joint(name=f"slosh_{nm}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[1, 0, 0],
                            armature=self._eps_i)

    def bind(self, model, prefix=""):
        """Find the floodwater bodies in the compiled model (names as added by ``edit_spec``,
        after the ``prefix`` the simulation core gives each plugin instance)."""
        bid = lambda n: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, prefix + n)
        self.model = model
        self.rigid = np.array([bid(f"flood_{n}") for n in self.names], int)
        # MuJoCo skips body_ipos for bodies whose inertial frame was the body frame at compile
        # time (body_sameframe); the water's centre moves, so always use the general path
        model.body_sameframe[self.rigid] = 0
        if self.sloshing:
            self.pend = np.array([bid(f"slosh_{n}") for n in self.names], int)
            model.body_sameframe[self.pend] = 0
            jid = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{prefix}slosh_{n}")
                            for n in self.names], int)
            self.qadr = model.jnt_qposadr[jid]
            self.dadr = model.jnt_dofadr[jid]
        return self

    def update(self, data, mass, centre, centre_upright, n, mu, rho, area, breadth, depth, g):
        """Set masses and positions (body frame = hull frame minus cog) for the next step.

        mass (n_c,) water masses; centre: exact quasi-static centres at the pose; centre_upright:
        centres at zero heel and trim (fixes the pivots); n: hull-frame earth-up vector."""
        m = self.model
        mass = np.maximum(mass, 0.0)
        has = mass > 0
        if not self.sloshing:
            m.body_mass[self.rigid] = np.where(has, mass, self._eps_m)
            m.body_ipos[self.rigid] = np.where(has[:, None], centre, 0.0)
            return np.zeros_like(mass), np.zeros_like(mass)
        m1, l, w = pendulum(mass, mu, rho, area, breadth, depth, g)
        m1 = np.where(has, m1, 0.0)
        pivot = centre_upright + l[:, None] * np.array([0.0, 0.0, 1.0])
        th = math.atan2(-n[1], n[2])          # where the hinge pendulum hangs still
        p_static = pivot + l[:, None] * np.array([0.0, math.sin(th), -math.cos(th)])
        m0 = mass - m1
        c0 = (mass[:, None] * centre - m1[:, None] * p_static) / np.where(m0 > 0, m0, 1.0)[:, None]
        m.body_mass[self.rigid] = np.where(m0 > 0, m0, self._eps_m)
        m.body_ipos[self.rigid] = np.where((m0 > 0)[:, None], c0, 0.0)
        m.body_mass[self.pend] = np.where(has, np.maximum(m1, self._eps_m), self._eps_m)
        m.body_pos[self.pend] = np.where(has[:, None], pivot, 0.0)
        m.body_ipos[self.pend, 2] = -np.where(has, l, 0.1)
        m.dof_damping[self.dadr] = 2.0 * self.zeta * w * m1 * l * l
        return m1, l

    def angles(self, data):
        """Pendulum angles [rad] from MuJoCo data (zeros without sloshing)."""
        return data.qpos[self.qadr] if self.sloshing else np.zeros(len(self.names))

    def centres(self, data):
        """Present hull-frame-relative (body frame) centre of each compartment's water,
        pendulum included (for outputs and residual-GZ freezing)."""
        m = self.model
        c = m.body_mass[self.rigid][:, None] * m.body_ipos[self.rigid]
        tot = m.body_mass[self.rigid].copy()
        if self.sloshing:
            th = self.angles(data)
            l = -m.body_ipos[self.pend, 2]
            pp = m.body_pos[self.pend] + np.stack((0 * th, l * np.sin(th), -l * np.cos(th)), 1)
            c += m.body_mass[self.pend][:, None] * pp
            tot += m.body_mass[self.pend]
        return c / tot[:, None]


def measured_frequency(t, y):
    """Angular frequency from the mean spacing of upward zero crossings of y(t) - mean."""
    y = np.asarray(y) - np.mean(y)
    i = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    tc = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
    if len(tc) < 2:
        return math.nan
    return 2 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])
