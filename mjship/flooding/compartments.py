"""Compartment geometry: exact volume, free-surface area and centre of the water for any heel,
trim and water volume, with the free surface horizontal in the earth frame.

Frames (mjship.conventions): compartments are closed triangle meshes in the hull frame. A pose
enters only through ``n``, the hull-frame components of the earth's up vector (row 2 of the
body-to-earth rotation R), and the plane offset ``d``: the water occupies {p : n . p <= d}, so the
earth height of the free surface is ``z_G + d - n . cog``. Volumes and moments come from surface
integrals over the clipped faces (divergence theorem, exact for planar faces); permeability mu
scales the geometric volume (Vredeveldt & Journee 1993 sec. 4.1). Method:
docs/theory/flooding.md ("Compartment geometry").
"""
from __future__ import annotations

from dataclasses import dataclass, field

import math

import numpy as np

from mjship.errors import InputError


def box_triangles(lo, hi):
    """(12, 3, 3) outward-oriented triangles of the axis-aligned box [lo, hi] (hull frame)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]],
                  [lo[0], hi[1], lo[2]], [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]],
                  [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
    f = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [2, 3, 7], [2, 7, 6], [1, 2, 6], [1, 6, 5], [3, 0, 4], [3, 4, 7]])
    return c[f]


@dataclass
class Compartment:
    """One compartment: closed triangles (hull frame), permeability and air model."""
    name: str
    triangles: np.ndarray            # (m, 3, 3)
    permeability: float = 1.0
    air: str = "isothermal"          # isothermal | isentropic | atmospheric
    initial_volume: float = 0.0      # m^3 of water at t = 0
    boxes: list = field(default_factory=list)   # [(lo, hi)] when built from boxes

    @classmethod
    def from_boxes(cls, name, boxes, **kw):
        """A compartment that is the union of non-overlapping boxes [(lo, hi), ...]."""
        boxes = [(np.asarray(lo, float), np.asarray(hi, float)) for lo, hi in boxes]
        tri = np.concatenate([box_triangles(lo, hi) for lo, hi in boxes])
        return cls(name, tri, boxes=boxes, **kw)

    @property
    def volume(self):
        """Geometric (moulded) volume."""
        t = self.triangles
        return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6.0)

    @property
    def capacity(self):
        """Volume of water it holds when full: mu V."""
        return self.permeability * self.volume

    @property
    def bounds(self):
        """(lower, upper) corners [m] of the compartment's bounding box, hull frame."""
        v = self.triangles.reshape(-1, 3)
        return v.min(axis=0), v.max(axis=0)


def _tri_moments(a, b, c, wa, wb, wc, n):
    """Per-triangle contributions [V, int w dV, int p dV (3)] and (n . n_f) dA."""
    cr = 0.5 * np.cross(b - a, c - a)                     # n_f dA
    ndA = cr @ n
    A12 = ndA / 12.0
    sw = wa + wb + wc
    vol = ndA * sw / 3.0
    ww = 0.5 * A12 * (wa * wa + wb * wb + wc * wc + sw * sw)
    sp = a + b + c
    pw = A12[:, None] * (a * wa[:, None] + b * wb[:, None] + c * wc[:, None] + sp * sw[:, None])
    return vol, ww, pw, ndA


_CORNERS = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], float)  # (8, 3)
# per pattern of flat axes (code = flat_x + 2 flat_y + 4 flat_z): the active axes' corners
_PAT = [np.array([(c >> j) & 1 for j in range(3)], bool) for c in range(8)]
_PAT_CORNERS = [np.unique(_CORNERS * ~p, axis=0) for p in _PAT]
_PAT_SIGN = [(-1.0) ** c.sum(axis=1) for c in _PAT_CORNERS]


def box_below_plane(lo, hi, n, d, eps=1e-4):
    """Exact volume, free-surface area dV/dd and first moment of boxes [lo, hi] (k, 3) below
    the plane n . p = d (k,), for any orientation (the surface may cut floor and top).

    Inclusion-exclusion over the 8 corners (e.g. Lasserre 1983 for a half-space and a box): with
    u = p - lo reflected so that m = |n| >= 0 and t the plane offset in those coordinates, the box
    is sum_v (-1)^|v| of orthants at the corners v L; each orthant below the plane is a simplex of
    volume tau^3 / (6 m1 m2 m3), tau = t - m . (v L), with centroid v L + tau / (4 m). Axes with
    m_i L_i < eps max_j m_j L_j (no trim, no heel) are taken out exactly as a factor L_i (the
    plane's tilt over them, below eps, shifts the volume by O(eps^2) and the centroid along them by
    -m_i L_i^2 A / (12 V) + O(eps^2), which is added), the simplex dimension
    dropping to k with volume tau^k / (k! prod m) and centroid v L + tau / ((k + 1) m)."""
    lo, hi = np.atleast_2d(lo), np.atleast_2d(hi)
    L = hi - lo
    n = np.asarray(n, float)
    neg = np.broadcast_to(n < 0, L.shape)
    m = np.broadcast_to(np.abs(n), L.shape)
    t0 = np.asarray(d, float) - lo @ n - (L * np.where(neg, n, 0.0)).sum(axis=1)
    mL = m * L                                               # (k, 3)
    deg = mL < eps * mL.max(axis=1, keepdims=True)
    nk = len(lo)
    V = np.zeros(nk)
    A = np.zeros(nk)
    Mu = np.zeros((nk, 3))
    codes = deg @ np.array([1, 2, 4])
    for code in set(codes.tolist()):
        pat = _PAT[code]
        sel = codes == code
        act = ~pat
        k = int(act.sum())
        Ls, ms = L[sel], m[sel]
        t = t0[sel] - 0.5 * (ms * Ls)[:, pat].sum(axis=1)     # plane at mid-length of flat axes
        corners, sign = _PAT_CORNERS[code], _PAT_SIGN[code]   # 2^k corners of the active axes
        tau = t[:, None] - (corners[None] * ms[:, None, :] * Ls[:, None, :]).sum(axis=2)
        tau = np.clip(tau, 0.0, None)                        # (ks, 2^k)
        prod_m = np.prod(np.where(act, ms, 1.0), axis=1)
        flat = np.prod(np.where(pat, Ls, 1.0), axis=1)
        fk = math.factorial(k)
        vol_c = tau ** k / (fk * prod_m[:, None])            # simplex volumes (k-dim)
        V[sel] = flat * (sign * vol_c).sum(axis=1)
        dk = tau ** (k - 1) if k > 1 else (tau > 0).astype(float)
        A[sel] = flat * (sign * dk / (math.factorial(k - 1) * prod_m[:, None])).sum(axis=1)
        cen = corners[None] * Ls[:, None, :] + tau[:, :, None] / ((k + 1) * np.where(act, ms, 1.0)[:, None, :])
        cen = np.where(pat[None, None, :], 0.5 * Ls[:, None, :], cen)
        Mu[sel] = flat[:, None] * (sign[None, :, None] * vol_c[:, :, None] * cen).sum(axis=1)
        # first-order tilt over a flat axis moves the centroid along it: -m_i L_i^2 A / 12
        Mu[sel] -= np.where(pat, ms * Ls * Ls, 0.0) * A[sel][:, None] / 12.0
    # back from reflected local coordinates to the hull frame
    Mp = np.where(neg, L * V[:, None] - Mu, Mu) + lo * V[:, None]
    return V, A, Mp


class CompartmentSet:
    """All compartments of a ship, evaluated together (vectorised over all their triangles)."""

    def __init__(self, compartments):
        self.items = list(compartments)
        self.names = [c.name for c in self.items]
        self.n = len(self.items)
        if self.n:
            self.tri = np.concatenate([c.triangles for c in self.items]).astype(float)
        else:
            self.tri = np.zeros((0, 3, 3))
        self.owner = np.concatenate([np.full(len(c.triangles), i) for i, c in
                                     enumerate(self.items)]).astype(np.int64) if self.n else \
            np.zeros(0, np.int64)
        self.mu = np.array([c.permeability for c in self.items], float)
        self.vgeom = np.array([c.volume for c in self.items], float)
        self.capacity = self.mu * self.vgeom
        lo = np.array([c.bounds[0] for c in self.items]).reshape(-1, 3)
        hi = np.array([c.bounds[1] for c in self.items]).reshape(-1, 3)
        self.lo, self.hi = lo, hi
        self._verts = self.tri.reshape(-1, 3)
        self._vowner = np.repeat(self.owner, 3)
        self._faces = np.arange(len(self._verts)).reshape(-1, 3)
        self._vstart = np.searchsorted(self._vowner, np.arange(self.n))   # owners are sorted
        # single boxes get the closed-form wall-sided path (see level_boxes)
        full_int = self.integrals(np.array([0.0, 0.0, 1.0]), self.hi[:, 2] + 1.0) if self.n else None
        self.centroid = full_int[2] / self.vgeom[:, None] if self.n else np.zeros((0, 3))
        self.is_box = np.array([len(c.boxes) == 1 for c in self.items], bool)
        self.all_boxes = bool(self.n) and bool(self.is_box.all())

    def index(self, name):
        """Index of the compartment called ``name``."""
        return self.names.index(name)

    # -- exact integrals below a plane --------------------------------------------------
    def integrals(self, n, d):
        """Geometric volume, free-surface area and first moment of each compartment below the
        plane n . p = d_i (n: (3,) unit, d: (n_c,)). Returns (V, A_fs, S) with S = int p dV.
        The faces are clipped by mjship.geometry.clip.wet_quads (exact waterline points)."""
        from mjship.geometry.clip import wet_quads

        n = np.asarray(n, float)
        w = self._verts @ n - np.asarray(d, float)[self._vowner]
        quads, wq = wet_quads(self._verts, self._faces, w, w)
        # each quad is the triangles (P0 P1 P2) and (P0 P2 P3); a dry face collapses to a point
        a = np.concatenate((quads[:, 0], quads[:, 0]))
        b = np.concatenate((quads[:, 1], quads[:, 2]))
        c = np.concatenate((quads[:, 2], quads[:, 3]))
        wa = np.concatenate((wq[:, 0], wq[:, 0]))
        wb = np.concatenate((wq[:, 1], wq[:, 2]))
        wc = np.concatenate((wq[:, 2], wq[:, 3]))
        own = np.concatenate((self.owner, self.owner))
        nc = self.n
        vol, ww, pw, ndA = _tri_moments(a, b, c, wa, wb, wc, n)
        V = np.bincount(own, vol, nc)
        Iw = np.bincount(own, ww, nc)
        S = np.stack([np.bincount(own, pw[:, j], nc) for j in range(3)], axis=1) - np.outer(Iw, n)
        A_fs = -np.bincount(own, ndA, nc)
        return V, A_fs, S

    def plane_range(self, n):
        """(d_min, d_max) per compartment: the plane offsets at which it is empty / full."""
        h = self._verts @ np.asarray(n, float)
        return np.minimum.reduceat(h, self._vstart), np.maximum.reduceat(h, self._vstart)

    def level_boxes(self, n, target):
        """Closed form for single boxes whose free surface cuts only the four walls parallel to
        the hull z axis (wall-sided): the water is {z <= z0 + H + a (x - xc) + b (y - yc)} over the
        box's plan rectangle Lx x Ly with a = -n_x/n_z, b = -n_y/n_z, so V = Lx Ly H,
        int x dV = xc V + a Lx^3 Ly / 12, int y dV = yc V + b Lx Ly^3 / 12,
        int z dV = z0 V + Lx Ly (H^2 + a^2 Lx^2/12 + b^2 Ly^2/12) / 2, A_fs = Lx Ly / n_z.
        Returns (ok mask, d, A_fs, centre); ok is False where the surface meets top or bottom."""
        lo, hi = self.lo, self.hi
        L = hi - lo
        c = 0.5 * (lo + hi)
        nz = n[2]
        if nz <= 1e-9:
            return np.zeros(self.n, bool), None, None, None
        a, b = -n[0] / nz, -n[1] / nz
        Ap = L[:, 0] * L[:, 1]
        H = target / Ap
        dz = 0.5 * (abs(a) * L[:, 0] + abs(b) * L[:, 1])     # surface rise from centre to corner
        ok = self.is_box & (H - dz >= 0.0) & (H + dz <= L[:, 2]) & (target > 0)
        d = nz * (lo[:, 2] + H) + n[0] * c[:, 0] + n[1] * c[:, 1]
        V = target
        with np.errstate(invalid="ignore", divide="ignore"):
            cx = c[:, 0] + a * L[:, 0] ** 3 * L[:, 1] / 12.0 / np.where(V > 0, V, 1)
            cy = c[:, 1] + b * L[:, 0] * L[:, 1] ** 3 / 12.0 / np.where(V > 0, V, 1)
            cz = lo[:, 2] + Ap * (H * H + (a * L[:, 0]) ** 2 / 12 + (b * L[:, 1]) ** 2 / 12) / 2 \
                / np.where(V > 0, V, 1)
        return ok, d, Ap / nz, np.stack((cx, cy, cz), axis=1)

    def level(self, n, vwater, d0=None, tol=1e-12, maxiter=60):
        """Plane offset d, free-surface area and centroid of the water for water volumes
        ``vwater`` (n_c,) at the orientation n. Newton on V(d) with the exact derivative A_fs,
        safeguarded by bisection; single boxes use the wall-sided closed form when it applies.
        Returns (d, A_fs, centre (n_c, 3), V_geom_below)."""
        n = np.asarray(n, float)
        target = np.clip(np.asarray(vwater, float) / self.mu, 0.0, self.vgeom)
        lo, hi = self.plane_range(n)
        empty = target <= 0.0
        full = target >= self.vgeom
        ok = empty | full
        d = np.where(empty, lo, hi)
        A = np.zeros(self.n)
        centre = np.zeros((self.n, 3))
        if self.is_box.any():
            okb, db, Ab, cb = self.level_boxes(n, target)
            if db is not None:
                okb &= ~ok
                d, A = np.where(okb, db, d), np.where(okb, Ab, A)
                centre = np.where(okb[:, None], cb, centre)
                ok = ok | okb
        rest = ~ok & self.is_box
        if rest.any():
            # boxes cut through floor or top: Newton on the closed form of box_below_plane
            db, Ab, cb = self._newton_boxes(n, target[rest], lo[rest], hi[rest],
                                            None if d0 is None else np.asarray(d0)[rest],
                                            rest, tol, maxiter)
            d[rest], A[rest], centre[rest] = db, Ab, cb
            ok = ok | rest
        if not ok.all():
            d, A, centre = self._newton(n, target, d0, lo, hi, tol, maxiter, ok, d, A, centre)
        if empty.any():
            # an empty compartment's "centre" is its lowest point: the water collects there
            centre[empty] = self._lowest_points(n)[empty]
        if full.any():
            centre[full] = self.centroid[full]
        return d, A, centre, target

    def upright_centre(self, vwater):
        """Centres of the water at zero heel and trim (closed form for single boxes)."""
        if self.all_boxes:
            target = np.clip(np.asarray(vwater, float) / self.mu, 0.0, self.vgeom)
            c = 0.5 * (self.lo + self.hi)
            L = self.hi - self.lo
            c[:, 2] = self.lo[:, 2] + 0.5 * target / (L[:, 0] * L[:, 1])
            return c
        return self.level(np.array([0.0, 0.0, 1.0]), vwater)[2]

    def _newton_boxes(self, n, target, dlo, dhi, d0, sel, tol, maxiter):
        blo, bhi = self.lo[sel], self.hi[sel]
        d = 0.5 * (dlo + dhi) if d0 is None else np.clip(d0, dlo, dhi)
        a, b = dlo.copy(), dhi.copy()
        scale = self.vgeom[sel]
        for _ in range(maxiter):
            V, A, S = box_below_plane(blo, bhi, n, d)
            err = V - target
            done = np.abs(err) <= tol * scale
            if done.all():
                break
            a = np.where(err < 0, np.maximum(a, d), a)
            b = np.where(err > 0, np.minimum(b, d), b)
            with np.errstate(divide="ignore", invalid="ignore"):
                dn = d - err / A
            bad = ~np.isfinite(dn) | (dn <= a) | (dn >= b)
            d = np.where(done, d, np.where(bad, 0.5 * (a + b), dn))
        return d, A, S / np.where(V > 0, V, 1.0)[:, None]

    def _newton(self, n, target, d0, lo, hi, tol, maxiter, ok, d_ok, A_ok, c_ok):
        d = 0.5 * (lo + hi) if d0 is None else np.clip(np.asarray(d0, float), lo, hi)
        d = np.where(ok, d_ok, d)
        a, b = lo.copy(), hi.copy()
        scale = np.maximum(self.vgeom, 1e-300)
        for _ in range(maxiter):
            V, A, S = self.integrals(n, d)
            err = V - target
            done = (np.abs(err) <= tol * scale) | ok
            if done.all():
                break
            a = np.where(err < 0, np.maximum(a, d), a)
            b = np.where(err > 0, np.minimum(b, d), b)
            with np.errstate(divide="ignore", invalid="ignore"):
                dn = d - err / A
            bad = ~np.isfinite(dn) | (dn <= a) | (dn >= b)
            d = np.where(done, d, np.where(bad, 0.5 * (a + b), dn))
        centre = S / np.where(V > 0, V, 1.0)[:, None]
        return (np.where(ok, d_ok, d), np.where(ok, A_ok, A),
                np.where(ok[:, None], c_ok, centre))

    def _lowest_points(self, n):
        h = self._verts @ n
        out = np.zeros((self.n, 3))
        for_owner = np.lexsort((h, self._vowner))
        first = np.searchsorted(self._vowner[for_owner], np.arange(self.n))
        out[:] = self._verts[for_owner[first]]
        return out

    def free_surface_breadth(self, n, d):
        """Extent along the hull-frame y axis of the wetted vertices of each compartment (the
        breadth of the equivalent rectangular tank of the sloshing model; exact for boxes)."""
        wet = self._verts @ n - d[self._vowner] <= 1e-12
        y = self._verts[:, 1]
        ymin = np.minimum.reduceat(np.where(wet, y, np.inf), self._vstart)
        ymax = np.maximum.reduceat(np.where(wet, y, -np.inf), self._vstart)
        b = ymax - ymin
        return np.where(np.isfinite(b) & (b > 0), b, self.hi[:, 1] - self.lo[:, 1])


# -- checks ------------------------------------------------------------------------------
def winding_number(points, triangles):
    """Generalised winding number of closed triangles about each point (1 inside, 0 outside;
    Jacobson et al. 2013, solid angle by van Oosterom & Strackee 1983). points (k, 3)."""
    p = np.asarray(points, float)
    a = triangles[None, :, 0, :] - p[:, None, :]
    b = triangles[None, :, 1, :] - p[:, None, :]
    c = triangles[None, :, 2, :] - p[:, None, :]
    la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
    det = np.einsum("kij,kij->ki", a, np.cross(b, c))
    den = (la * lb * lc + np.einsum("kij,kij->ki", a, b) * lc + np.einsum("kij,kij->ki", b, c) * la
           + np.einsum("kij,kij->ki", c, a) * lb)
    return (2.0 * np.arctan2(det, den)).sum(axis=1) / (4.0 * np.pi)


def box_overlap_volume(lo1, hi1, lo2, hi2):
    """Volume [m^3] of the intersection of two axis-aligned boxes given by their corners [m]."""
    ext = np.clip(np.minimum(hi1, hi2) - np.maximum(lo1, lo2), 0.0, None)
    return float(np.prod(ext))


def check_compartments(comps, hull_triangles, file=None):
    """Check that compartments lie inside the hull and do not overlap each other.

    Parameters
    ----------
    comps : sequence of Compartment
        The compartments (hull frame).
    hull_triangles : numpy.ndarray
        (m, 3, 3) closed hull surface (hull frame) [m].
    file : str, optional
        File named in the error.

    Raises
    ------
    InputError
        Naming the compartment that reaches outside the hull or the pair that overlaps.
    """
    for i, c in enumerate(comps):
        v = c.triangles.reshape(-1, 3)
        lo, hi = c.bounds
        centre = 0.5 * (lo + hi)
        shrunk = centre + (v - centre) * (1.0 - 1e-6)
        wn = winding_number(np.unique(shrunk, axis=0), hull_triangles)
        if np.any(wn < 0.5):
            j = int(np.argmin(wn))
            raise InputError(f"compartment '{c.name}' reaches outside the hull (corner "
                             f"{np.unique(v, axis=0)[j].round(4).tolist()} is outside)", file=file,
                             field=f"compartments[{i}]", value=c.name)
    for i, ci in enumerate(comps):
        for j in range(i + 1, len(comps)):
            cj = comps[j]
            if _overlap(ci, cj):
                raise InputError(f"compartments '{ci.name}' and '{cj.name}' overlap", file=file,
                                 field=f"compartments[{j}]", value=cj.name)


def _overlap(ci, cj):
    (lo1, hi1), (lo2, hi2) = ci.bounds, cj.bounds
    tol = 1e-9 * min(ci.volume, cj.volume)
    if box_overlap_volume(lo1, hi1, lo2, hi2) <= tol:
        return False
    if ci.boxes and cj.boxes:
        return sum(box_overlap_volume(a, b, c, d) for a, b in ci.boxes for c, d in cj.boxes) > tol
    lo, hi = np.maximum(lo1, lo2), np.minimum(hi1, hi2)
    g = [np.linspace(lo[k], hi[k], 9)[1:-1] for k in range(3)]
    pts = np.stack(np.meshgrid(*g, indexing="ij"), -1).reshape(-1, 3)
    return bool(np.any((winding_number(pts, ci.triangles) > 0.5)
                       & (winding_number(pts, cj.triangles) > 0.5)))
