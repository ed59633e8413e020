"""Floodwater drawn in a video: the water region of each compartment as scene triangles.

Water surfaces are built in the hull frame (x forward, y to port, z up, origin on the keel) from
the flooding plugin's recorded volumes and moved to the earth frame with the hull's pose; method
notes in docs/theory/rendering.md.
"""
from __future__ import annotations

import mujoco
import numpy as np

WATER_RGBA = (0.1, 1.0, 0.4, 1.0)       # floodwater: bright green, opaque (depth-sorted)


def water_triangles(cset, n, d):
    """Surface of the water in each compartment as a triangle soup.

    The water of compartment i fills {p : n . p <= d_i} inside it. Walls are the compartment
    faces clipped exactly by the plane (:func:`mjship.geometry.clip.wet_triangles`); the free
    surface is the convex hull of the waterline in the plane, fanned from its centroid (exact
    for convex compartments and for each box of a box-built one).

    Parameters
    ----------
    cset : mjship.flooding.compartments.CompartmentSet
        The compartments (hull frame).
    n : array_like
        (3,) earth's up vector in hull-frame components.
    d : array_like
        (n_compartments,) level of each free surface along ``n`` [m].

    Returns
    -------
    numpy.ndarray
        (k, 3, 3) triangles in the hull frame [m].
    """
    from mjship.geometry.clip import wet_triangles

    n = np.asarray(n, float)
    d = np.asarray(d, float)
    out = []
    for i, comp in enumerate(cset.items):
        pieces = [b_ for b_ in comp.boxes] if comp.boxes else [None]
        for box in pieces:
            if box is None:
                tri = cset.tri[cset.owner == i]
            else:
                from mjship.flooding.compartments import box_triangles
                tri = box_triangles(*box)
            v = tri.reshape(-1, 3)
            w = v @ n - d[i]
            if np.all(w >= 0):
                continue
            out.append(wet_triangles(v, np.arange(v.shape[0]).reshape(-1, 3), w))
            out.append(_cap(tri, tri @ n - d[i], n))
    return np.concatenate(out) if out else np.zeros((0, 3, 3))


def _cap(tri, w, n):
    """Fan triangles of the convex hull of the points where the edges of ``tri`` (m, 3, 3) with
    signed heights ``w`` (m, 3) cross zero, in the plane with normal n."""
    a, b = tri, np.roll(tri, -1, axis=1)
    wa, wb = w, np.roll(w, -1, axis=1)
    cross = (wa < 0) != (wb < 0)
    if not cross.any():
        return np.zeros((0, 3, 3))
    s = (wa / np.where(cross, wa - wb, 1.0))[cross]
    pts = a[cross] + s[:, None] * (b[cross] - a[cross])
    c = pts.mean(axis=0)
    e1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    ang = np.arctan2((pts - c) @ e2, (pts - c) @ e1)
    ring = pts[np.argsort(ang)]
    nxt = np.roll(ring, -1, axis=0)
    keep = np.linalg.norm(nxt - ring, axis=1) > 1e-9
    ring, nxt = ring[keep], nxt[keep]
    return np.stack([np.broadcast_to(c, ring.shape), ring, nxt], axis=1)


def triangle_geoms(tri, rgba):
    """Scene geoms drawing arbitrary triangles.

    MuJoCo's triangle primitive is the right triangle (0,0,0), (s0,0,0), (0,s1,0) of its frame,
    so each triangle is split at the foot of the altitude onto its longest edge into two right
    triangles; the input winding (lit side) is kept.

    Parameters
    ----------
    tri : numpy.ndarray
        (k, 3, 3) triangles in the earth frame [m].
    rgba : sequence of float
        Colour.

    Returns
    -------
    list of tuple
        (type, size, pos, mat, rgba) per right triangle, for :meth:`_Offscreen.render`.
    """
    if len(tri) == 0:
        return []
    e = np.stack([tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 1], tri[:, 0] - tri[:, 2]], axis=1)
    k = np.argmax(np.linalg.norm(e, axis=2), axis=1)      # longest edge: from vertex k to k+1
    idx = (k[:, None] + np.arange(3)[None, :]) % 3
    p = np.take_along_axis(tri, idx[:, :, None], axis=1)  # p0 -> p1 longest, p2 opposite
    p0, p1, p2 = p[:, 0], p[:, 1], p[:, 2]
    base = p1 - p0
    L2 = np.einsum("ij,ij->i", base, base)
    ok = L2 > 1e-18
    s = np.einsum("ij,ij->i", p2 - p0, base) / np.where(ok, L2, 1.0)
    foot = p0 + s[:, None] * base
    h = p2 - foot
    hn = np.linalg.norm(h, axis=1)
    ok &= hn > 1e-9
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    geoms = []
    for end in (p1, p0):                                  # the two right triangles at the foot
        x = end - foot
        xn = np.linalg.norm(x, axis=1)
        good = ok & (xn > 1e-9)
        ex = x / np.where(good, xn, 1.0)[:, None]
        ey = h / np.where(good, hn, 1.0)[:, None]
        sx, sy = xn.copy(), hn.copy()
        # keep the input winding: the primitive's normal (x cross y) is the lit side
        flip = np.einsum("ij,ij->i", np.cross(ex, ey), normal) < 0
        ex[flip], ey[flip] = ey[flip].copy(), ex[flip].copy()
        sx[flip], sy[flip] = hn[flip], xn[flip]
        mats = np.stack([ex, ey, np.cross(ex, ey)], axis=2)   # columns: frame axes, earth
        for j in np.nonzero(good)[0]:
            geoms.append((mujoco.mjtGeom.mjGEOM_TRIANGLE, (sx[j], sy[j], 0.0), foot[j],
                          mats[j], rgba))
    return geoms


class _Floodwater:
    """The floodwater of a record with the flooding plugin's outputs
    ``out_<plugin>_<compartment>_volume`` [m^3 of water], drawn as the water region of each
    compartment below its free surface (horizontal in the earth frame: the quasi-static level of
    :meth:`CompartmentSet.level`; a sloshing model's tilt of the surface is not drawn)."""

    def __init__(self, cset, t_rec, volumes, times, cog):
        self.cset = cset
        self.cog = np.asarray(cog, float)
        self.vw = np.column_stack([np.interp(times, t_rec, volumes[:, j])
                                   for j in range(volumes.shape[1])])
        self._R = np.zeros(9)

    @classmethod
    def from_record(cls, ds, ship, times):
        """None when the record carries no floodwater."""
        if not getattr(ship, "compartments_raw", None):
            return None
        plugins = [str(p) for p in ds["plugin"].values] if "plugin" in ds.coords else []
        cset = ship.compartments().compartment_set
        if not cset.n:
            return None
        cols = []
        for name in cset.names:
            var = next((f"out_{p}_{name}_volume" for p in plugins
                        if f"out_{p}_{name}_volume" in ds), None)
            if var is None:
                return None
            cols.append(np.nan_to_num(np.asarray(ds[var].values, float)))
        return cls(cset, np.asarray(ds["time"].values, float), np.column_stack(cols), times,
                   ship.cog)

    def see_through(self, model, ship):
        """Translucent hull and sea: floodwater lies mostly below the waterline. The far ocean
        goes below the keel, out of the line of sight to the water."""
        for name in ("hull_topside", "hull_bottom", "hull_deck"):
            gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
            if gid >= 0:
                model.geom_rgba[gid, 3] = 0.2
        model.mat_rgba[model.material("mjship_sea").id, 3] = 0.3
        oid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "ocean")
        model.geom_pos[oid, 2] -= float(ship.depth) + float(ship.draft)

    def geoms(self, i, pos, quat):
        """Scene geoms of the water at frame i for the hull pose (G position, quaternion)."""
        mujoco.mju_quat2Mat(self._R, quat)
        R = self._R.reshape(3, 3)
        up = R[2]                                   # earth's up in the hull frame
        d = self.cset.level(up, self.vw[i])[0]
        tri = (water_triangles(self.cset, up, d) - self.cog) @ R.T + pos
        # self-lit, so it stays bright under the see-through hull and sea
        return [(*g, 0.6) for g in triangle_geoms(tri, WATER_RGBA)]
