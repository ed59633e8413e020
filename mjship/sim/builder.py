"""MuJoCo model built from a :class:`mjship.ship.Ship` (through :class:`mujoco.MjSpec`).

The hull is body ``"hull"``: a free joint (first in qpos/qvel), its frame at G with hull-frame
axes (mjship.conventions), mass and full inertia about G, and the hull mesh as a visual geom
(no contacts, no mass). Plugins add bodies (fins, floodwater) in ``edit_spec`` before compile.
The integrator is MuJoCo's semi-implicit Euler: the step loop needs mj_step1/mj_step2 to include
the infinite-frequency added mass exactly (see :mod:`mjship.sim.simulation`).
"""
from __future__ import annotations

import mujoco
import numpy as np

from mjship.conventions import quat_from_euler

HULL = "hull"


def principal_frame(inertia):
    """Principal moments [kg m^2] and the MuJoCo quaternion of the principal axes of a 3x3
    inertia tensor (body frame)."""
    w, V = np.linalg.eigh(inertia)
    if np.linalg.det(V) < 0:
        V[:, 0] = -V[:, 0]
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(V).ravel())
    return w, q


def empty_spec(ship, dt=0.01):
    """An MjSpec with mjship's options and no body: semi-implicit Euler at ``dt`` [s], gravity
    -g along z, no contacts, offscreen buffers for the renders."""
    spec = mujoco.MjSpec()
    spec.modelname = ship.name or "ship"
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.option.timestep = float(dt)
    spec.option.gravity = [0.0, 0.0, -ship.g]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    spec.visual.global_.offwidth = 1920
    spec.visual.global_.offheight = 1080
    return spec


def add_hull(spec, ship, initial=None, name=HULL, mesh=True):
    """Add a hull body to ``spec``: a free joint, its frame at G with hull axes, mass and full
    inertia about G, the hull mesh as a visual geom (no contacts, no mass).

    Parameters
    ----------
    spec : mujoco.MjSpec
    ship : mjship.ship.Ship
    initial : dict, optional
        Pose offsets from the equilibrium (see :func:`initial_pose`).
    name : str
        Name of the body, its joint, geom and mesh.
    mesh : bool
        Add the hull mesh (False: a bare body, e.g. for the members of a batch).

    Returns
    -------
    mujoco.MjsBody
    """
    moments, iquat = principal_frame(ship.inertia)
    pos, quat = initial_pose(ship, initial)
    body = spec.worldbody.add_body(name=name, pos=pos.tolist(), quat=quat.tolist(),
                                   mass=float(ship.mass), ipos=[0.0, 0.0, 0.0],
                                   inertia=moments.tolist(), iquat=iquat.tolist())
    body.add_freejoint(name=name)
    if mesh:
        verts = np.asarray(ship.mesh.vertices, dtype=float) - ship.cog
        spec.add_mesh(name=name, uservert=verts.ravel().tolist(),
                      userface=np.asarray(ship.mesh.faces, dtype=int).ravel().tolist())
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, contype=0,
                      conaffinity=0, mass=0, group=0, rgba=[0.85, 0.25, 0.15, 1.0])
    return body


def build_spec(ship, dt=0.01, initial=None):
    """An MjSpec of the ship floating at its equilibrium (or at ``initial`` pose offsets).

    Parameters
    ----------
    ship : mjship.ship.Ship
    dt : float
        Time step [s].
    initial : dict, optional
        Offsets surge, sway, heave [m], roll, pitch, yaw [rad] from the equilibrium.
    """
    spec = empty_spec(ship, dt)
    add_hull(spec, ship, initial)
    spec.worldbody.add_light(name="sun", pos=[0, 0, 10 * max(ship.length, 1.0)],
                             dir=[0.3, 0.2, -1.0], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    return spec


def initial_pose(ship, initial=None):
    """Position of G [m] (earth frame) and orientation quaternion for the initial offsets
    ``initial`` (surge, sway, heave [m], roll, pitch, yaw [rad]) from the equilibrium."""
    ini = initial or {}
    pos = np.array([ini.get("surge", 0.0), ini.get("sway", 0.0),
                    ship.z_equilibrium + ini.get("heave", 0.0)])
    quat = quat_from_euler(ini.get("roll", 0.0), ship.trim + ini.get("pitch", 0.0),
                           ini.get("yaw", 0.0))
    return pos, quat


def build_model(ship, dt=0.01, initial=None, plugins=(), labels=None, file=None):
    """Compile the model, letting each plugin edit the spec first.

    Parameters
    ----------
    ship : mjship.ship.Ship
    dt : float
        Time step [s].
    initial : dict, optional
        Pose offsets from the equilibrium (see :func:`initial_pose`).
    plugins : sequence of Plugin
    labels : sequence of str, optional
        Instance labels; the names each plugin adds get the prefix ``label/``.
    file : str, optional
        The scenario file, for error messages.

    Returns
    -------
    (mujoco.MjModel, mujoco.MjSpec)
    """
    from mjship.sim.plugin import SpecContext, edit_spec_namespaced

    spec = build_spec(ship, dt, initial)
    hull = spec.body(HULL)
    labels = labels or [getattr(p, "name", "plugin") for p in plugins]
    for p, label in zip(plugins, labels):
        edit_spec_namespaced(p, spec, SpecContext(ship, hull, label, label + "/"), file)
    return spec.compile(), spec
