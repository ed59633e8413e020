"""The visual-only MuJoCo model of a video (hull split at the waterline, sea, sky, sun) and the
named cameras.

Frames: the hull body's frame is the hull axes at G (x forward, y to port, z up), as in the
simulation; the sea body is a mocap body in the earth frame, z = 0 the calm surface.
"""
from __future__ import annotations

import mujoco
import numpy as np

from mjship.errors import InputError

CAMERAS = ("chase", "side", "bow", "stern", "top", "fixed")

HULL_RGBA = (0.85, 0.22, 0.08, 1.0)     # red-orange: stands out against blue water and sky
BOTTOM_RGBA = (0.42, 0.07, 0.07, 1.0)   # below the equilibrium waterline: dark red
SEA_RGBA = (0.16, 0.45, 0.66, 1.0)
OCEAN_RGBA = (0.16, 0.45, 0.66, 1.0)


def build_visual_model(ship, sea_half, sea_n, sea_range):
    """A MuJoCo model for looking only.

    The simulation's hull model (``mjship.sim.builder``: body ``"hull"`` on a free joint, frame
    at G) drawn as topside and bottom, plus a mocap body ``"sea"`` carrying the height field
    ``"sea"`` and a box ``"ocean"`` for the far sea, a sky, fog and a sun.

    Parameters
    ----------
    ship : mjship.ship.Ship
        The ship (hull mesh, G, draft, trim).
    sea_half : float
        Half-size of the square sea patch [m].
    sea_n : int
        Height-field nodes a side.
    sea_range : float
        Wave height range the field can show [m] (0 for calm water).

    Returns
    -------
    mujoco.MjModel
    """
    from mjship.sim.builder import HULL, build_spec

    L = max(float(ship.length), 1e-3)
    spec = build_spec(ship)
    _set_sky(spec)
    _split_at_waterline(spec, ship, HULL)
    rng = max(sea_range, 1e-3 * L)   # calm: a thin field whose middle is z = 0
    _add_sea_field(spec, sea_half, sea_n, rng, L)
    _set_sun(spec, L)
    _add_sea_body(spec, rng, L)
    model = spec.compile()
    # distances in the visual settings are in units of the model extent
    model.vis.map.fogstart = 2.0 * L / model.stat.extent
    model.vis.map.fogend = 9.0 * L / model.stat.extent
    model.vis.map.zfar = 60.0 * L / model.stat.extent
    model.vis.map.znear = 0.002 * L / model.stat.extent
    return model


def _set_sky(spec):
    """Head light, haze, fog colour and a gradient sky box."""
    vis = spec.visual
    vis.headlight.ambient = [0.25, 0.25, 0.27]
    vis.headlight.diffuse = [0.3, 0.3, 0.3]
    vis.headlight.specular = [0.1, 0.1, 0.1]
    vis.map.haze = 0.4
    vis.rgba.fog = [0.72, 0.80, 0.88, 1.0]
    vis.rgba.haze = [0.80, 0.86, 0.92, 1.0]

    sky = spec.add_texture()
    sky.name = "sky"
    sky.type = mujoco.mjtTexture.mjTEXTURE_SKYBOX
    sky.builtin = mujoco.mjtBuiltin.mjBUILTIN_GRADIENT
    sky.rgb1 = [0.45, 0.62, 0.85]
    sky.rgb2 = [0.85, 0.90, 0.95]
    sky.width, sky.height = 256, 1536


def _add_sea_field(spec, sea_half, sea_n, rng, L):
    """The sea material and the height field ``"sea"`` (heights 0..2 rng, all at mid-level)."""
    sea_mat = spec.add_material()
    sea_mat.name = "mjship_sea"
    sea_mat.rgba = list(SEA_RGBA)
    sea_mat.specular = 0.6
    sea_mat.shininess = 0.7

    hf = spec.add_hfield()
    hf.name = "sea"
    hf.nrow = hf.ncol = sea_n
    hf.size = [sea_half, sea_half, 2 * rng, 0.02 * L]
    hf.userdata = [0.5] * (sea_n * sea_n)


def _add_sea_body(spec, rng, L):
    """The mocap body ``"sea"``: the height field (mid-level at z = 0) and the far-ocean box just
    below its lowest level."""
    sea_body = spec.worldbody.add_body()
    sea_body.name = "sea"
    sea_body.mocap = True
    g = sea_body.add_geom()
    g.name = "sea"
    g.type = mujoco.mjtGeom.mjGEOM_HFIELD
    g.hfieldname = "sea"
    g.material = "mjship_sea"
    g.pos = [0, 0, -rng]
    g.contype = g.conaffinity = 0
    g = sea_body.add_geom()
    g.name = "ocean"
    g.type = mujoco.mjtGeom.mjGEOM_BOX     # a box draws as 12 triangles, a plane as a fine grid
    g.size = [40 * L, 40 * L, 0.01 * L]
    g.pos = [0, 0, -1.05 * rng - 0.011 * L]
    g.rgba = list(OCEAN_RGBA)
    g.contype = g.conaffinity = 0


def _set_sun(spec, L):
    """Replace the builder's light by a directional sun without shadows."""
    for light in spec.lights:        # the builder's sun: ours below replaces it
        light.active = False
    light = spec.worldbody.add_light()
    light.name = "mjship_sun"
    light.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    light.pos = [0, 0, 10 * L]
    light.dir = [0.5, 0.35, -0.6]
    light.diffuse = [0.75, 0.75, 0.72]
    light.specular = [0.5, 0.5, 0.5]
    light.castshadow = False       # shadows double the rasterising and barely show on the sea


def _split_at_waterline(spec, ship, hull):
    """Draw the hull as topside (HULL_RGBA) and bottom (BOTTOM_RGBA) split exactly at the
    equilibrium waterline (hull frame z = draft + x tan(trim), trim bow down positive), so
    immersion changes show; the single hull geom of the builder is hidden (group 5)."""
    from mjship.geometry.clip import clip_mesh

    v = np.asarray(ship.mesh.vertices, float)
    f = np.asarray(ship.mesh.faces)
    above = v[:, 2] - (float(ship.draft) + v[:, 0] * np.tan(float(ship.trim)))
    body = spec.body(hull)
    for name, d, rgba in (("hull_topside", -above, HULL_RGBA), ("hull_bottom", above, BOTTOM_RGBA)):
        part = clip_mesh(v, f, d)
        if len(part.faces) == 0:
            continue
        mesh = spec.add_mesh(name=name, uservert=(np.asarray(part.vertices) - ship.cog).ravel()
                             .tolist(), userface=np.asarray(part.faces).ravel().tolist())
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL   # an open surface
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=list(rgba),
                      contype=0, conaffinity=0, mass=0)
    spec.geom(hull).group = 5


def _camera(kind, L, lookat, heading_deg, initial):
    """(lookat, distance, azimuth, elevation) of the named view; azimuth 0 looks along +x."""
    if kind == "chase":
        return lookat, 1.25 * L, heading_deg + 35.0, -18.0
    if kind == "stern":
        return lookat, 1.25 * L, heading_deg, -15.0
    if kind == "side":
        return lookat, 1.1 * L, heading_deg + 90.0, -8.0
    if kind == "bow":
        return lookat, 1.25 * L, heading_deg + 180.0, -12.0
    if kind == "top":
        return lookat, 1.8 * L, heading_deg + 90.0, -89.0
    if kind == "fixed":
        return initial, 2.0 * L, 55.0, -20.0
    raise InputError(f"unknown camera (choose from {', '.join(CAMERAS)})", field="camera",
                     value=kind)
