"""Ikeda's inputs from a :class:`mjship.ship.Ship`: sectional beam, draft and area coefficient of
the hull mesh at the calm waterline (upright, level trim), and the bilge keels as strips."""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.rolldamping.bilge_keel import KeelGeometry, keel_geometry, station_segments
from mjship.rolldamping.ikeda import BilgeKeelStrips, HullStrips


def _section(seg, z_wl, n_levels=48):
    """Waterline beam, draft and area of a monohull section from its cut segments (m, 2, 2):
    width(z) = extent of the crossings of the contour with the level z, area by
    trapezoids over n_levels levels from the keel to the waterline (exact for wall-sided parts,
    second order elsewhere)."""
    z0 = float(np.min(seg[..., 1]))
    if z0 >= z_wl:
        return 0.0, 0.0, 0.0
    levels = np.linspace(z0, z_wl, n_levels)
    levels[0] += 1e-9 * max(z_wl - z0, 1.0)
    za, zb = seg[:, 0, 1], seg[:, 1, 1]
    ya, yb = seg[:, 0, 0], seg[:, 1, 0]
    lo, hi = np.minimum(za, zb), np.maximum(za, zb)
    zz = levels[:, None]
    hit = (zz >= lo) & (zz <= hi) & (hi > lo)
    with np.errstate(divide="ignore", invalid="ignore"):
        y = ya + (zz - za) * (yb - ya) / (zb - za)
    ymax = np.where(hit, y, -np.inf).max(axis=1)
    ymin = np.where(hit, y, np.inf).min(axis=1)
    width = np.where(np.isfinite(ymax) & np.isfinite(ymin), ymax - ymin, 0.0)
    area = float(np.sum(0.5 * (width[1:] + width[:-1]) * np.diff(levels)))
    return float(width[-1]), float(z_wl - z0), area


def strips_from_ship(ship, n_stations=41):
    """:class:`HullStrips` of the ship at its equilibrium draft (waterline at hull-frame
    z = ship.draft), stations evenly spaced over the submerged length."""
    if int(n_stations) < 5:
        raise InputError("need at least 5 stations", field="n_stations", value=n_stations)
    mesh = ship.mesh
    xmin, xmax = mesh.bounds[:, 0]
    z_wl = float(ship.draft)
    eps = 1e-6 * (xmax - xmin)
    xs = np.linspace(xmin + eps, xmax - eps, 4 * int(n_stations))
    props = np.array([_section(s, z_wl) if len(s := station_segments(mesh, x)) else (0, 0, 0) for x in xs])
    wet = props[:, 1] > 1e-6 * z_wl
    if not wet.any():
        raise InputError("hull not immersed at its draft", field="draft", value=ship.draft)
    xa, xf = xs[wet][0], xs[wet][-1]
    x = np.linspace(xa, xf, int(n_stations))
    props = np.array([_section(s, z_wl) if len(s := station_segments(mesh, xi)) else (0, 0, 0) for xi in x])
    b, d, a = props.T
    keep = (b > 0) & (d > 0) & (a > 0)
    dx = np.full(x.size, (xf - xa) / (x.size - 1))
    dx[[0, -1]] *= 0.5
    x, dx, b, d, a = x[keep], dx[keep], b[keep], d[keep], a[keep]
    sigma = a / (b * d)
    length = float(xf - xa)
    beam = float(b.max())
    draft = float(d.max())
    vol = float(np.sum(a * dx))
    cb = vol / (length * beam * draft)
    im = int(np.argmax(a))
    cm = float(a[im] / (b[im] * d[im]))
    og = float(ship.cog[2] - z_wl)
    rb = getattr(ship, "bilge_radius", None)
    if rb is not None:
        # the given radius is the midship section's: a section too small for it takes the
        # largest quarter circle that fits (its half beam or its draft)
        rb = np.minimum(float(rb), np.minimum(0.5 * b, d))
    return HullStrips(x, dx, b, d, sigma, length, beam, draft, cb, min(cm, 0.999), og, volume=vol,
                      bilge_radius_s=rb)


def keel_strips(ship, geom: KeelGeometry | None = None):
    """Ikeda's BK strips from the keel geometry: one strip per keel segment (count 1), span
    b_bk, r_bk the distance from G to the segment's root-line centre in the section plane."""
    geom = keel_geometry(ship) if geom is None else geom
    if geom.length.size == 0:
        return None
    rel = geom.root - np.asarray(ship.cog, float)
    r = np.hypot(rel[:, 1], rel[:, 2])
    return BilgeKeelStrips(geom.root[:, 0], geom.length, geom.span, r, np.ones(geom.length.size))
