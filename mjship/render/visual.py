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
DECK_RGBA = (0.42, 0.44, 0.45, 1.0)     # the upward-facing top of the hull: deck grey
HOUSE_RGBA = (0.93, 0.93, 0.91, 1.0)    # deckhouse, bridge, mast: white
WINDOW_RGBA = (0.06, 0.08, 0.12, 1.0)   # window bands: near black
FUNNEL_RGBA = (0.78, 0.62, 0.18, 1.0)   # ochre funnel with a black top
FUNNEL_TOP_RGBA = (0.08, 0.08, 0.08, 1.0)
# the superstructure's geoms (visual model only; none on a box pontoon or barge)
SUPERSTRUCTURE = ("deckhouse", "deckhouse_windows", "bridge", "bridge_windows", "funnel",
                  "funnel_top", "mast")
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

    L = view_size(ship)
    spec = build_spec(ship)
    _set_sky(spec)
    _add_paint(spec)
    _split_at_waterline(spec, ship, HULL)
    _add_superstructure(spec, ship, HULL)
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
    vis.headlight.diffuse = [0.2, 0.2, 0.2]    # most light from the low sun: shaded wave flanks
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
    sea_mat.specular = 0.9     # sun glint on the flanks that face it
    sea_mat.shininess = 0.85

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
    light.diffuse = [0.95, 0.93, 0.88]
    light.specular = [0.9, 0.9, 0.85]
    light.castshadow = False       # shadows double the rasterising and barely show on the sea


SUN_ELEVATION_DEG = 18.0    # a low sun: the wave flanks facing it lit, those away in shade
SUN_BEARING_DEG = -130.0    # calm water: from behind the camera, to its right


def _sun_direction(view_azimuth_deg, wave_direction=None):
    """Direction the sun's light travels (earth frame, unit vector), fixed for a video.

    The sun stands ``SUN_ELEVATION_DEG`` above the horizon. In waves it shines along the mean
    wave direction ``wave_direction`` [rad] (either way, from the camera's side), so the crests'
    flanks facing the camera are lit and the far flanks shaded; in calm water it comes from
    ``SUN_BEARING_DEG`` off the view direction (0 looks along +x at ``view_azimuth_deg``).
    """
    az = np.radians(view_azimuth_deg)
    if wave_direction is None:
        f = az + np.radians(SUN_BEARING_DEG)            # where the sun is, seen from the ship
    else:
        f = float(wave_direction)
        if np.cos(f - az) > 0:                           # ahead of the camera: take the other way
            f += np.pi
    e = np.radians(SUN_ELEVATION_DEG)
    return np.array([-np.cos(f) * np.cos(e), -np.sin(f) * np.cos(e), -np.sin(e)])


def _mean_wave_direction(sea):
    """Energy-weighted mean direction [rad] of a sea's components, None for calm water."""
    if sea is None or not np.size(sea.amplitude):
        return None
    w = np.asarray(sea.amplitude, float) ** 2
    b = np.asarray(sea.direction, float)
    return float(np.arctan2(np.sum(w * np.sin(b)), np.sum(w * np.cos(b))))


def _add_paint(spec):
    """The material ``"mjship_paint"`` of the hull and superstructure (their geoms keep their own
    colours): a little emission, so the side away from the low sun is not black, and a dull
    sheen."""
    m = spec.add_material()
    m.name = "mjship_paint"
    m.emission = 0.35
    m.specular = 0.25
    m.shininess = 0.3


def _split_at_waterline(spec, ship, hull):
    """Draw the hull as topside (HULL_RGBA) and bottom (BOTTOM_RGBA) split exactly at the
    equilibrium waterline (hull frame z = draft + x tan(trim), trim bow down positive), so
    immersion changes show; the single hull geom of the builder is hidden (group 5)."""
    from mjship.geometry.clip import clip_mesh

    v = np.asarray(ship.mesh.vertices, float)
    f = np.asarray(ship.mesh.faces)
    above = v[:, 2] - (float(ship.draft) + v[:, 0] * np.tan(float(ship.trim)))
    body = spec.body(hull)
    parts = []
    for name, d, rgba in (("hull_topside", -above, HULL_RGBA), ("hull_bottom", above, BOTTOM_RGBA)):
        part = clip_mesh(v, f, d)
        pv, pf = np.asarray(part.vertices, float), np.asarray(part.faces)
        if name == "hull_topside" and len(pf):
            # the upward-facing faces of the topside (normal within ~37 deg of up) are the deck
            n = np.cross(pv[pf[:, 1]] - pv[pf[:, 0]], pv[pf[:, 2]] - pv[pf[:, 0]])
            up = n[:, 2] > 0.8 * np.linalg.norm(n, axis=1)
            parts.append(("hull_deck", pv, pf[up], DECK_RGBA))
            pf = pf[~up]
        parts.append((name, pv, pf, rgba))
    for name, pv, pf, rgba in parts:
        if len(pf) == 0:
            continue
        mesh = spec.add_mesh(name=name, uservert=(pv - ship.cog).ravel().tolist(),
                             userface=pf.ravel().tolist())
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL   # an open surface
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=list(rgba),
                      contype=0, conaffinity=0, mass=0, material="mjship_paint")
    spec.geom(hull).group = 5


def view_size(ship):
    """The length [m] the camera distances, fog and far plane scale with: the ship length, or
    for a short, beamy or deep hull (a pontoon) 2.2 times the diagonal of its cross-section, so
    the whole hull stays in the frame."""
    return max(float(ship.length), 2.2 * float(np.hypot(ship.beam, ship.depth)), 1e-3)


def has_superstructure(ship):
    """Whether the visual model gets a deckhouse, bridge and funnel: not on a box hull (a
    pontoon or barge) nor on a hull shorter than 3 beams."""
    return ship.hull_type != "box" and float(ship.length) >= 3.0 * float(ship.beam)


def _deck_at(v, x, L, D):
    """(deck height, half-breadth) of the hull's top near station x (hull frame)."""
    for w in (0.03, 0.06, 0.12, 0.5):
        near = np.abs(v[:, 0] - x) < w * L
        if near.sum() >= 3:
            break
    vn = v[near]
    z = float(vn[:, 2].max())
    hb = float(np.abs(vn[vn[:, 2] > z - 0.1 * D, 1]).max())
    return z, hb


def _add_superstructure(spec, ship, hull):
    """A deckhouse with a window band aft of midships, a bridge with windows on it, a funnel
    and a mast, sized from L, B and D (geoms :data:`SUPERSTRUCTURE`; none where
    :func:`has_superstructure` is false). Visual only: no mass, no contacts."""
    if not has_superstructure(ship):
        return
    v = np.asarray(ship.mesh.vertices, float)
    L, D = float(ship.length), float(ship.depth)
    c = np.asarray(ship.cog, float)
    xh, lh = -0.2 * L, 0.2 * L                  # deckhouse centre and length
    z0, hb = _deck_at(v, xh, L, D)
    bh = max(0.75 * hb, 1e-3)                   # deckhouse half-width
    hh = min(0.05 * L, 0.8 * D)                 # deckhouse height
    xb, lb = xh + 0.5 * lh - 0.05 * L, 0.07 * L  # bridge: the fore end of the house top
    hbr = min(0.03 * L, 0.5 * D)
    bbr = min(1.1 * bh, hb)                     # bridge wings a little wider than the house
    t = 0.004 * L                               # window bands stand out of the faces by t
    xf, rf, hf = xh - 0.25 * lh, min(0.025 * L, 0.45 * bh), 0.07 * L
    body = spec.body(hull)

    def geom(name, gtype, size, pos, rgba):
        g = body.add_geom(name=name, type=gtype, size=list(size), pos=list(np.asarray(pos) - c),
                          rgba=list(rgba), contype=0, conaffinity=0, mass=0,
                          material="mjship_paint")
        return g

    box, cyl = mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_CYLINDER
    geom("deckhouse", box, (lh / 2, bh, hh / 2), (xh, 0, z0 + hh / 2), HOUSE_RGBA)
    geom("deckhouse_windows", box, (0.4 * lh, bh + t / 4, 0.12 * hh), (xh, 0, z0 + 0.62 * hh),
         WINDOW_RGBA)
    zb = z0 + hh
    geom("bridge", box, (lb / 2, bbr, hbr / 2), (xb, 0, zb + hbr / 2), HOUSE_RGBA)
    geom("bridge_windows", box, (lb / 2 + t / 4, 0.92 * bbr, 0.18 * hbr),
         (xb, 0, zb + 0.62 * hbr), WINDOW_RGBA)
    geom("funnel", cyl, (rf, hf / 2), (xf, 0, zb + hf / 2), FUNNEL_RGBA)
    geom("funnel_top", cyl, (rf * 1.02, 0.12 * hf), (xf, 0, zb + 0.9 * hf), FUNNEL_TOP_RGBA)
    hm = 0.09 * L
    geom("mast", cyl, (0.004 * L, hm / 2), (xb - 0.1 * lb, 0, zb + hbr + hm / 2), HOUSE_RGBA)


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
