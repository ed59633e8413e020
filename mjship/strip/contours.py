"""Section contour helpers for strip theory: waterline clipping, area properties, Gauss points.

Contours are closed (y, z) polygons in the section plane (y to port, z up from the calm
waterline, immersed part z <= 0). Used by :mod:`mjship.strip.strip3d`; see
docs/theory/strip_theory.md.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError


def check_contour(c, field):
    """A section contour as a float array, or InputError naming ``field``.

    Parameters
    ----------
    c : array_like, (n >= 3, 2) finite (y, z) points [m].
    field : str, name reported in the error.

    Returns
    -------
    (n, 2) float array
    """
    c = np.asarray(c, dtype=float)
    if c.ndim != 2 or c.shape[1] != 2 or c.shape[0] < 3 or not np.all(np.isfinite(c)):
        raise InputError("a section contour must be an (n >= 3, 2) array of finite (y, z)",
                         field=field, value=np.shape(c))
    return c


def clip_below_waterline(c):
    """Part of a closed (y, z) polygon with z <= 0 (Sutherland-Hodgman against the half plane).

    Parameters
    ----------
    c : (n, 2) array, polygon vertices (y, z) [m], z from the calm waterline.

    Returns
    -------
    (m, 2) array or None
        The immersed polygon, vertices in the same order; None if nothing is immersed.
    """
    z = c[:, 1]
    inside = z <= 0
    if inside.all():
        return c
    if not inside.any():
        return None
    nxt = np.roll(c, -1, axis=0)
    zn = nxt[:, 1]
    cross = inside != (zn <= 0)
    t = np.where(cross, z / np.where(cross, z - zn, 1.0), 0.0)
    hit = c + t[:, None] * (nxt - c)
    hit[:, 1] = np.where(cross, 0.0, hit[:, 1])
    pts = np.stack([c, hit], axis=1).reshape(-1, 2)
    keep = np.stack([inside, cross], axis=1).reshape(-1)
    out = pts[keep]
    return out if len(out) >= 3 else None


def area_properties(contours):
    """Area, first moments and waterline intervals of a station's closed (y, z) polygons.

    Parameters
    ----------
    contours : list of (n, 2) arrays, immersed polygons [m] (either orientation).

    Returns
    -------
    A : float, area [m^2].
    Sy, Sz : float, first moments int y dA, int z dA [m^3].
    wl : list of (y_min, y_max), waterline intervals [m].
    """
    A = Sy = Sz = 0.0
    wl = []
    for c in contours:
        y, z = c[:, 0], c[:, 1]
        y1, z1 = np.roll(y, -1), np.roll(z, -1)
        cr = y * z1 - y1 * z
        a = 0.5 * cr.sum()
        s = np.sign(a) if a != 0 else 1.0
        A += abs(a)
        Sy += s * ((y + y1) * cr).sum() / 6
        Sz += s * ((z + z1) * cr).sum() / 6
        at_wl = np.abs(z) < 1e-9 * max(1.0, np.ptp(y))
        if at_wl.sum() >= 2:
            wl.append((y[at_wl].min(), y[at_wl].max()))
    return A, Sy, Sz, wl


def contour_key(cs):
    """Hashable key of a station's contours, equal for contours equal to ~1e-10 of their size.

    Parameters
    ----------
    cs : list of (n, 2) arrays, the station's contours [m].

    Returns
    -------
    tuple
    """
    scale = max(float(np.abs(c).max()) for c in cs)
    rounded = ((np.round(np.asarray(c) / scale, 10) + 0.0).tobytes() for c in cs)  # no -0.0
    return tuple(rounded) + (round(scale, 9),)


def gauss_panel_geometry(contours):
    """Gauss points (4 a segment) on the wetted contour segments of each station.

    Waterline lids are dropped and normals point out of the body: FK integrands are smooth on
    straight segments, so integrals over these points are exact to ~1e-8 for any polygon.

    Parameters
    ----------
    contours : list (one per station) of lists of (n, 2) arrays [m].

    Returns
    -------
    dict
        "y", "z", "ny", "nz", "dl": (n_stations, q) arrays, padded with zero weights "dl".
    """
    gx, gw = np.polynomial.legendre.leggauss(4)
    t, wt = 0.5 * (gx + 1), 0.5 * gw
    rows = []
    for cs in contours:
        pts = []
        for c in cs:
            y, z = c[:, 0], c[:, 1]
            y1, z1 = np.roll(y, -1), np.roll(z, -1)
            area = 0.5 * np.sum(y * z1 - y1 * z)
            sgn = 1.0 if area > 0 else -1.0          # counter-clockwise: n = (dz, -dy)
            tol = 1e-9 * max(1.0, np.ptp(y))
            wet = ~((np.abs(z) < tol) & (np.abs(z1) < tol))
            dy, dz = (y1 - y)[wet], (z1 - z)[wet]
            ln = np.hypot(dy, dz)
            keep = ln > 0
            y0, z0, dy, dz, ln = y[wet][keep], z[wet][keep], dy[keep], dz[keep], ln[keep]
            gy = y0[:, None] + dy[:, None] * t
            gz = z0[:, None] + dz[:, None] * t
            ny = np.broadcast_to((sgn * dz / ln)[:, None], gy.shape)
            nz = np.broadcast_to((-sgn * dy / ln)[:, None], gy.shape)
            w = ln[:, None] * wt
            pts.append(np.stack([gy, gz, ny, nz, w], -1).reshape(-1, 5))
        rows.append(np.concatenate(pts) if pts else np.zeros((0, 5)))
    q = max(len(r) for r in rows)
    arr = np.zeros((len(rows), q, 5))
    for i, r in enumerate(rows):
        arr[i, :len(r)] = r
    return {"y": arr[..., 0], "z": arr[..., 1], "ny": arr[..., 2], "nz": arr[..., 3],
            "dl": arr[..., 4]}
