"""Submerged section contours of a closed hull mesh at stations x, for strip theory.

``sections(mesh, x_stations, z_waterline)`` returns, for each station, a list of closed contours,
each an (k, 2) array of (y, z) points with z measured from the waterline (z = 0 the waterline,
negative down), the closing segment from the last point back to the first implied (not
repeated). Contours are counter-clockwise in the (y, z) plane with y to the right and z up, i.e.
as seen from ahead looking aft (positive shoelace area). A surface-piercing contour starts at
its starboard waterline point and ends at its port waterline point, so the implied closing
segment is its waterline (the lid); a fully submerged contour (a SWATH lower hull) is a closed
loop. A twin hull gives one contour per demi-hull; contours are ordered by their smallest y
(starboard first).

Method: the plane x = x_s cuts each triangle whose vertices lie on both sides along the segment
between its two cut edges (linear interpolation on the edge: exact for the mesh); segments are
chained into loops through the shared edges and oriented by the faces' winding (outward
normals n: tangent e_x x n, which runs counter-clockwise round solid material). Each loop is then clipped at
z = z_waterline in 2-D: its submerged chains are joined along the waterline, each chain's exit
crossing to the nearest crossing on its starboard side, which keeps the submerged material on
the left; this also splits a single section loop of a catamaran (joined by a dry cross-deck)
into its two immersed parts.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError, MeshError


def _section_loops(v, f, edges_of_face, edge_vertices, x0):
    """Closed loops (list of (k, 2) arrays of (y, z), hull-frame z) of the mesh cut by x = x0."""
    d = v[:, 0] - x0
    side = d >= 0
    ev = edge_vertices
    cut_edge = side[ev[:, 0]] != side[ev[:, 1]]
    cut_face = cut_edge[edges_of_face].sum(axis=1) == 2
    if not cut_face.any():
        return []
    fi = np.flatnonzero(cut_face)
    fe = edges_of_face[fi]                                  # edges 01, 12, 20 of each face
    sf = side[f[fi]]
    sn = sf[:, [1, 2, 0]]
    # walking the face in its winding order, the section segment runs from the edge where the
    # boundary crosses from the x >= x0 side to the x < x0 side to the edge where it crosses
    # back: then its direction is e_x x n (counter-clockwise round material seen from ahead),
    # which holds even for zero-length segments through a vertex on the plane
    rows = np.arange(len(fi))
    start = fe[rows, np.argmax(sf & ~sn, axis=1)]
    end = fe[rows, np.argmax(~sf & sn, axis=1)]
    da, db = d[ev[:, 0]], d[ev[:, 1]]
    t = np.divide(da, da - db, out=np.zeros_like(da), where=cut_edge)
    pts = v[ev[:, 0]] + t[:, None] * (v[ev[:, 1]] - v[ev[:, 0]])
    nxt = dict(zip(start.tolist(), end.tolist()))
    loops = []
    seen = set()
    for s0 in start.tolist():
        if s0 in seen:
            continue
        loop = [s0]
        seen.add(s0)
        e = nxt.get(s0)
        while e is not None and e != s0:
            if e in seen:
                raise MeshError(f"section at x = {x0}: the cut does not form closed loops "
                                "(mesh not watertight or non-manifold)")
            loop.append(e)
            seen.add(e)
            e = nxt.get(e)
        if e is None:
            raise MeshError(f"section at x = {x0}: open section loop (mesh not watertight)")
        p = pts[loop][:, 1:]
        # drop repeated points (a vertex lying on the plane is reached from two edges)
        keep = np.r_[True, np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-12]
        p = p[keep]
        if len(p) > 1 and np.linalg.norm(p[0] - p[-1]) <= 1e-12:
            p = p[:-1]
        if len(p) >= 3:
            loops.append(p)
    return loops


def _area(p):
    y, z = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(y * np.roll(z, -1) - np.roll(y, -1) * z))


def _clip_below(loops, zw):
    """Parts of the loops (hull-frame z) below z = zw, as contours with z relative to zw."""
    out, chains = [], []
    for p in loops:
        s = p[:, 1] - zw
        wet = s < 0
        if wet.all():
            out.append(np.column_stack([p[:, 0], s]))
            continue
        if not wet.any():
            continue
        n = len(p)
        k0 = int(np.flatnonzero(~wet)[0])            # start the walk at a dry vertex
        idx = (k0 + np.arange(n + 1)) % n
        cur = None
        for a, b in zip(idx[:-1], idx[1:]):
            if wet[a]:
                cur.append(p[a])
            if wet[a] != wet[b]:
                q = p[a] + s[a] / (s[a] - s[b]) * (p[b] - p[a])
                q = np.array([q[0], zw])
                if wet[b]:
                    cur = [q]                        # entry: going down into the water
                else:
                    cur.append(q)                    # exit: coming up
                    chains.append(np.array(cur))
                    cur = None
    if chains:
        entry_y = np.array([c[0, 0] for c in chains])
        order = np.argsort(entry_y)
        used = np.zeros(len(chains), bool)
        for i0 in order:
            if used[i0]:
                continue
            parts, i = [], i0
            while not used[i]:
                used[i] = True
                parts.append(chains[i])
                # from this chain's exit go along the waterline towards -y to the nearest entry
                ye = chains[i][-1, 0]
                avail = ~used
                avail[i0] = True                     # closing back on the first chain is allowed
                cand = np.flatnonzero(avail & (entry_y <= ye + 1e-12))
                if cand.size == 0:
                    raise MeshError("section clipping: a waterline crossing has no partner "
                                    "(self-intersecting mesh?)")
                i = int(cand[np.argmax(entry_y[cand])])
            c = np.concatenate(parts)
            out.append(np.column_stack([c[:, 0], c[:, 1] - zw]))
    cleaned = []
    for c in out:
        keep = np.r_[True, np.linalg.norm(np.diff(c, axis=0), axis=1) > 1e-12]
        c = c[keep]
        if len(c) >= 3 and abs(_area(c)) > 0:
            cleaned.append(c)
    cleaned.sort(key=lambda c: float(c[:, 0].min()))
    return cleaned


def sections(mesh, x_stations, z_waterline):
    """Submerged section contours at each station (conventions in the module docstring).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed hull mesh in the hull frame (x forward, y port, z up).
    x_stations : array_like, shape (n,)
        Station positions along x [m].
    z_waterline : float
        Hull-frame height of the level waterline [m] (the draft for an even keel).

    Returns
    -------
    list of list of ndarray
        One list per station of (k, 2) contours (y, z - z_waterline) [m], counter-clockwise,
        ordered starboard first; a station outside the hull or above the water gives an empty
        list.
    """
    x = np.atleast_1d(np.asarray(x_stations, float))
    zw = float(z_waterline)
    if not np.all(np.isfinite(x)):
        raise InputError("stations must be finite", field="x_stations", value=x.tolist())
    if not np.isfinite(zw):
        raise InputError("waterline height must be finite", field="z_waterline", value=z_waterline)
    v = np.asarray(mesh.vertices, float)
    f = np.asarray(mesh.faces)
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    ev, inv = np.unique(edges, axis=0, return_inverse=True)
    edges_of_face = inv.ravel().reshape(3, -1).T            # (m, 3): edges 01, 12, 20
    return [_clip_below(_section_loops(v, f, edges_of_face, ev, x0), zw) for x0 in x]


def section_properties(contour):
    """Area, waterline beam and draft of one contour (a check for callers).

    Parameters
    ----------
    contour : array_like, shape (k, 2)
        (y, z) points [m], z from the waterline (negative down), as from :func:`sections`.

    Returns
    -------
    dict
        ``area`` [m^2] by the shoelace formula (positive for the documented orientation),
        ``beam`` (extent in y) [m] and ``draft`` (-min z) [m].
    """
    c = np.asarray(contour, float)
    return {"area": _area(c), "beam": float(np.ptp(c[:, 0])), "draft": float(-c[:, 1].min())}
