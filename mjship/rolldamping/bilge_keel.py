"""Bilge-keel geometry on the hull, the instantaneous submerged keel length L_bk(t) and Lin &
Kuang's blocking-width factor W_block (Lin & Kuang 2008, eqs. 18-24; method notes in
docs/theory/bilge_keel_blocking.md).

Ship-file entry (``[[appendages.bilge_keels]]``, hull frame: x forward, y port, z up from the
baseline; lengths in m)::

    x_start = -30.0      # aft end of the keel
    x_end = 30.0         # forward end
    span = 1.25          # H_bk, keel height normal to the hull (> 0)
    side = "both"        # both | port | starboard
    angle_deg = 35.0     # optional: root where the ray from the waterline centre (y = 0,
                         # z = draft) descending at this angle meets the hull; default: the
                         # bilge diagonal towards (B/2, keel) of the section at the
                         # keel's mid-length
    root = [[x, y, z], ...]  # optional instead of angle_deg: explicit port-side root points,
                         # which must lie on the hull surface (InputError otherwise)
    segments = 16        # keel segments along x

Each keel is a set of straight segments; the span direction is the outward hull normal at the
root (the usual fitting, normal to the hull), the plate normal is perpendicular to span and keel
line. The keel's reference line (for L_bk and the blocking pressure) is the mid-span line.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from mjship.errors import InputError

_KEYS = {"x_start", "x_end", "span", "side", "angle_deg", "root", "segments", "name"}


def station_segments(mesh, x):
    """Cut of the hull mesh by the plane at station x.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Hull mesh (hull frame) [m].
    x : float
        Station [m].

    Returns
    -------
    numpy.ndarray
        (m, 2, 2) line segments in (y, z) [m].
    """
    seg = trimesh.intersections.mesh_plane(mesh, [1.0, 0.0, 0.0], [float(x), 0.0, 0.0])
    return np.asarray(seg)[:, :, 1:] if len(seg) else np.zeros((0, 2, 2))


def _ray_hit(seg, origin, direction):
    """Farthest-first intersection of a 2-D ray with segments: the first hit (smallest t > 0)."""
    p, q = seg[:, 0], seg[:, 1]
    e = q - p
    den = direction[0] * e[:, 1] - direction[1] * e[:, 0]
    w = p - origin
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / den
        s = (w[:, 0] * direction[1] - w[:, 1] * direction[0]) / den
    ok = np.isfinite(t) & (t > 1e-9) & (s >= -1e-9) & (s <= 1 + 1e-9)
    if not ok.any():
        return None, None
    i = np.flatnonzero(ok)[np.argmin(t[ok])]
    return origin + t[i] * direction, i


def _closest(seg, point):
    """Distance from a 2-D point to the segments and the index of the nearest one."""
    p, q = seg[:, 0], seg[:, 1]
    e = q - p
    ll = np.maximum(np.sum(e * e, axis=1), 1e-30)
    s = np.clip(np.sum((point - p) * e, axis=1) / ll, 0, 1)
    d = np.linalg.norm(p + s[:, None] * e - point, axis=1)
    i = int(np.argmin(d))
    return float(d[i]), i


def _outward_normal(seg, i, point, centre):
    e = seg[i, 1] - seg[i, 0]
    n = np.array([e[1], -e[0]]) / max(np.linalg.norm(e), 1e-30)
    return n if np.dot(n, point - centre) >= 0 else -n


@dataclass
class KeelGeometry:
    """Segments of all keels (hull frame). root/tip/mid: (n, 3) at segment centres; a, b: (n, 3)
    the mid-span line's segment ends; span_dir, plate_normal: (n, 3) unit vectors; length (n,):
    segment lengths; keel (n,) index of the keel; span (n,) H_bk."""

    root: np.ndarray
    tip: np.ndarray
    a: np.ndarray
    b: np.ndarray
    span_dir: np.ndarray
    plate_normal: np.ndarray
    length: np.ndarray
    span: np.ndarray
    keel: np.ndarray

    @property
    def mid(self):
        """(n, 3) centres of the mid-span segments, hull frame [m]."""
        return 0.5 * (self.a + self.b)

    @property
    def total_length(self):
        """Total keel length [m] (all keels)."""
        return float(np.sum(self.length))


def keel_geometry(ship, keels=None, file=None):
    """Build the bilge-keel segments from the ship file.

    Parameters
    ----------
    ship : mjship.ship.Ship
        The ship (hull mesh in the hull frame, draft).
    keels : list of dict, optional
        Keel entries; default ``ship.appendages["bilge_keels"]``.
    file : str, optional
        File named in input errors (default ``ship.file``).

    Returns
    -------
    KeelGeometry
        All segments of all keels (hull frame), empty when there are none.

    Raises
    ------
    InputError
        Unknown keys, bad values, keels outside the hull, roots off the hull or above the
        waterline.
    """
    raw = ship.appendages.get("bilge_keels", []) if keels is None else keels
    file = file if file is not None else getattr(ship, "file", None)
    parts = []
    for k, entry in enumerate(raw):
        pre = f"appendages.bilge_keels[{k}]"
        span, side, xs, pts = _check_entry(entry, ship.mesh, file, pre)
        # port-side roots and outward normals at the node stations
        nodes = pts[:, 1:] if pts is not None else _ray_roots(ship, entry, xs, file, pre)
        normals = _root_normals(ship, xs, nodes, span, file, pre)
        for sgn, on in ((1.0, side in ("both", "port")), (-1.0, side in ("both", "starboard"))):
            if on:
                parts.append(_keel_side(xs, nodes, normals, sgn, span, len(parts)))
    if not parts:
        z = np.zeros((0, 3))
        return KeelGeometry(z, z, z, z, z, z, np.zeros(0), np.zeros(0), np.zeros(0, int))
    cat = [np.concatenate([p[i] for p in parts]) for i in range(9)]
    cat[8] = cat[8].astype(int)
    return KeelGeometry(*cat)


def _check_entry(entry, mesh, file, pre):
    """Validate one keel entry: (span, side, node stations xs, explicit root points or None)."""
    xmin, xmax = mesh.bounds[:, 0]
    if not isinstance(entry, dict):
        raise InputError("must be a table", file=file, field=pre, value=entry)
    extra = set(entry) - _KEYS
    if extra:
        raise InputError(f"unknown keys {sorted(extra)}", file=file, field=pre, value=sorted(extra))
    span = entry.get("span")
    if not isinstance(span, (int, float)) or isinstance(span, bool) or not np.isfinite(span) or span <= 0:
        raise InputError("keel span must be a positive number", file=file, field=f"{pre}.span", value=span)
    side = entry.get("side", "both")
    if side not in ("both", "port", "starboard"):
        raise InputError("must be both, port or starboard", file=file, field=f"{pre}.side", value=side)
    nseg = entry.get("segments", 16)
    if not isinstance(nseg, int) or nseg < 1:
        raise InputError("must be a positive integer", file=file, field=f"{pre}.segments", value=nseg)
    pts = None
    if "root" in entry:
        pts = np.asarray(entry["root"], float)
        if pts.ndim != 2 or pts.shape[1] != 3 or pts.shape[0] < 2:
            raise InputError("needs >= 2 points [x, y, z]", file=file, field=f"{pre}.root", value=entry["root"])
        xs = pts[:, 0]
        if np.any(np.diff(xs) <= 0):
            raise InputError("root points must run aft to forward", file=file, field=f"{pre}.root", value=xs.tolist())
    else:
        x0, x1 = entry.get("x_start"), entry.get("x_end")
        for key, v in (("x_start", x0), ("x_end", x1)):
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not np.isfinite(v):
                raise InputError("must be a number", file=file, field=f"{pre}.{key}", value=v)
        if x1 <= x0:
            raise InputError("x_end must exceed x_start", file=file, field=f"{pre}.x_end", value=x1)
        xs = np.linspace(x0, x1, nseg + 1)
    if xs[0] <= xmin or xs[-1] >= xmax:
        raise InputError(f"keel outside the hull's length ({xmin:.3f} .. {xmax:.3f} m)",
                         file=file, field=pre, value=[float(xs[0]), float(xs[-1])])
    return span, side, xs, pts


def _ray_roots(ship, entry, xs, file, pre):
    """Port-side roots (len(xs), 2) in (y, z): where the ray from the waterline centre along
    ``angle_deg`` (default the bilge diagonal of the mid-keel section) first meets the hull."""
    mesh = ship.mesh
    z_wl = float(ship.draft)
    if "angle_deg" in entry:
        ang = np.radians(float(entry["angle_deg"]))
        direction = np.array([np.cos(ang), -np.sin(ang)])
    else:
        sm = station_segments(mesh, 0.5 * (xs[0] + xs[-1]))
        half_b = np.max(np.abs(sm[..., 0])) if sm.size else ship.beam / 2
        zb = np.min(sm[..., 1]) if sm.size else 0.0
        direction = np.array([half_b, zb - z_wl])
        direction /= np.linalg.norm(direction)
    nodes = []
    for x in xs:
        seg = station_segments(mesh, x)
        hit, _ = _ray_hit(seg, np.array([0.0, z_wl]), direction) if len(seg) else (None, None)
        if hit is None:
            raise InputError("keel ray does not meet the hull at this station", file=file,
                             field=pre, value=float(x))
        nodes.append(hit)
    return np.asarray(nodes)


def _root_normals(ship, xs, nodes, span, file, pre):
    """Outward hull normals (len(xs), 2) at the roots, checking each root lies on the hull
    (within 1 % of the span) and below the waterline."""
    z_wl = float(ship.draft)
    normals = []
    tol = 0.01 * float(span) + 1e-4 * ship.beam
    for x, yz in zip(xs, nodes):
        seg = station_segments(ship.mesh, x)
        if not len(seg):
            raise InputError("no hull section at this keel station", file=file, field=pre, value=float(x))
        d, i = _closest(seg, yz)
        if d > tol:
            raise InputError(f"keel root {d:.3f} m off the hull surface (keels must sit on the hull)",
                             file=file, field=f"{pre}.root", value=[float(x), float(yz[0]), float(yz[1])])
        if yz[1] > z_wl:
            raise InputError("keel root above the waterline", file=file, field=f"{pre}.root",
                             value=[float(x), float(yz[0]), float(yz[1])])
        centre = np.array([0.0, 0.5 * z_wl])
        normals.append(_outward_normal(seg, i, yz, centre))
    return np.asarray(normals)


def _keel_side(xs, nodes, normals, sgn, span, index):
    """The KeelGeometry fields of one keel (sgn +1 port, -1 starboard) as a tuple."""
    r3 = np.column_stack([xs, sgn * nodes[:, 0], nodes[:, 1]])
    n3 = np.column_stack([np.zeros_like(xs), sgn * normals[:, 0], normals[:, 1]])
    m3 = r3 + 0.5 * span * n3
    a, b = m3[:-1], m3[1:]
    root = 0.5 * (r3[:-1] + r3[1:])
    sd = 0.5 * (n3[:-1] + n3[1:])
    sd /= np.linalg.norm(sd, axis=1, keepdims=True)
    tang = b - a
    length = np.linalg.norm(tang, axis=1)
    pn = np.cross(tang / length[:, None], sd)
    return (root, root + span * sd, a, b, sd, pn, length, np.full(length.size, float(span)),
            np.full(length.size, index))


def submerged_fraction(a_earth, b_earth, eta_a, eta_b):
    """Submerged fraction R_j(t) of straight segments a->b (Lin & Kuang 2008 eq. 19).

    Exact for a surface linear along the segment (calm water; waves much longer than a segment).

    Parameters
    ----------
    a_earth, b_earth : numpy.ndarray
        (n, 3) segment ends in the earth frame [m].
    eta_a, eta_b : float or numpy.ndarray
        Surface elevation above each end [m].

    Returns
    -------
    numpy.ndarray
        (n,) fractions in [0, 1].
    """
    ha = a_earth[:, 2] - eta_a
    hb = b_earth[:, 2] - eta_b
    below_a, below_b = ha < 0, hb < 0
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = ha / (ha - hb)
    frac = np.where(below_a & below_b, 1.0, np.where(~below_a & ~below_b, 0.0,
                                                     np.where(below_a, cross, 1.0 - cross)))
    return np.clip(frac, 0.0, 1.0)


def submerged_length(geom: KeelGeometry, cog, pos, R, eta_fn=None, t=0.0):
    """Submerged length L_bk(t) of each keel segment.

    Parameters
    ----------
    geom : KeelGeometry
        The keels (hull frame).
    cog : numpy.ndarray
        (3,) G in the hull frame [m] (body-frame points are hull-frame points minus cog).
    pos : numpy.ndarray
        (3,) G in the earth frame [m].
    R : numpy.ndarray
        (3, 3) body-to-earth rotation.
    eta_fn : callable, optional
        eta_fn(x, y, t) incident-wave elevation [m]; None for calm water.
    t : float
        Time [s].

    Returns
    -------
    numpy.ndarray
        (n,) submerged segment lengths [m].
    """
    a = pos + (geom.a - cog) @ R.T
    b = pos + (geom.b - cog) @ R.T
    if eta_fn is None:
        ea = eb = 0.0
    else:
        ea, eb = eta_fn(a[:, 0], a[:, 1], t), eta_fn(b[:, 0], b[:, 1], t)
    return geom.length * submerged_fraction(a, b, ea, eb)


def block_coefficients(order=3):
    """Coefficients C_{2k+1}, k = 0..K, of the odd-power series of W_block.

    Lin & Kuang 2008 eqs. 21, 23, 24. Eq. 24 (the published values) is not legible in the copy
    used; the simplest choice satisfying the normalisation eq. 23 (sum C = 1) with all terms of
    equal weight is taken, C_{2k+1} = 1 / (K + 1) (docs/theory/bilge_keel_blocking.md).

    Parameters
    ----------
    order : int
        K, the highest k (>= 0).

    Returns
    -------
    numpy.ndarray
        (K + 1,) coefficients.
    """
    if not isinstance(order, int) or order < 0:
        raise InputError("must be an integer >= 0", field="order", value=order)
    return np.full(order + 1, 1.0 / (order + 1))


def weighted_frequency(amplitudes, omegas):
    """Incident-wave weighted frequency omega_bar = sum A_i omega_i / sum A_i (Lin & Kuang 2008
    eq. 22).

    Parameters
    ----------
    amplitudes : array_like
        Wave component amplitudes A_i [m].
    omegas : array_like
        Their frequencies [rad/s].

    Returns
    -------
    float
        omega_bar [rad/s].
    """
    a = np.abs(np.asarray(amplitudes, float))
    w = np.asarray(omegas, float)
    if a.size == 0 or np.sum(a) <= 0:
        raise InputError("needs at least one wave component with amplitude > 0", field="waves", value=a.size)
    return float(np.sum(a * w) / np.sum(a))


def w_block(theta_m, omega, order=3, coefficients=None):
    """Blocking-width factor W_block = sum_k C_{2k+1} (theta_m omega)^{2k+1} (Lin & Kuang 2008
    eqs. 20-21, 24).

    Parameters
    ----------
    theta_m : array_like
        Roll-angle magnitude [rad], >= 0.
    omega : array_like
        The (weighted, non-dimensional) frequency.
    order : int
        K of :func:`block_coefficients`.
    coefficients : array_like, optional
        C_{2k+1} overriding :func:`block_coefficients`.

    Returns
    -------
    numpy.ndarray
        W_block, broadcast shape of theta_m and omega.
    """
    theta_m = np.asarray(theta_m, float)
    if np.any(theta_m < 0):
        raise InputError("roll magnitude must be >= 0", field="theta_m", value=float(np.min(theta_m)))
    c = block_coefficients(order) if coefficients is None else np.asarray(coefficients, float)
    x = theta_m * np.asarray(omega, float)
    powers = 2 * np.arange(c.size) + 1
    return np.sum(c * x[..., None] ** powers, axis=-1)
