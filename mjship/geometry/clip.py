"""Exact clipping of a closed triangle mesh by a plane or a surface z = eta(x, y), and the
integrals over the wetted part: volume, centre of buoyancy, waterplane, pressure wrench.

Offers :func:`wet_triangles`, :func:`pressure_wrench`, :func:`clip_mesh` and :class:`WettedSurface`
(vectorised). Wet means signed distance d < 0; normals point out of the hull; pressures are taken
linear over each face, so a hydrostatic pressure is integrated exactly. Volumes by the divergence
theorem on the wet surface (no waterplane cap). See docs/theory/hydrostatics.md.
"""
from __future__ import annotations

import os
import warnings

import numpy as np

from mjship.errors import InputError

# candidate points of a face: 0..2 its vertices, 3..5 the cut points on edges 01, 12, 20.
# _QUAD[code] with code = wet0 + 2 wet1 + 4 wet2 lists the wet polygon as a quad (P0..P3),
# repeating a point where the polygon is a triangle; code 0 (dry) collapses to one point.
_QUAD = np.array([
    [0, 0, 0, 0],   # none wet
    [0, 3, 5, 5],   # v0
    [1, 4, 3, 3],   # v1
    [0, 1, 4, 5],   # v0 v1
    [2, 5, 4, 4],   # v2
    [2, 0, 3, 4],   # v0 v2
    [1, 2, 5, 3],   # v1 v2
    [0, 1, 2, 2],   # all wet
], dtype=np.intp)
_NEXT = np.array([1, 2, 0], dtype=np.intp)
_CODE_WEIGHTS = np.array([1, 2, 4], dtype=np.intp)


def plane_distance(vertices, point, normal):
    """Signed distance of vertices from a plane.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Points [m].
    point : array_like, shape (3,)
        A point of the plane [m].
    normal : array_like, shape (3,)
        Plane normal (normalised here), pointing to the dry side.

    Returns
    -------
    ndarray, shape (n,)
        Distance [m], positive on the side the normal points to (dry), negative = wet.
    """
    normal = np.asarray(normal, float)
    normal = normal / np.linalg.norm(normal)
    return (np.asarray(vertices, float) - np.asarray(point, float)) @ normal


def surface_distance(vertices, eta_fn):
    """Vertical distance d = z - eta(x, y) of vertices from a free surface (earth frame, z up).

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Earth-frame points [m].
    eta_fn : callable or None
        eta(x, y) [m] taking x, y arrays; None for calm water (d = z).

    Returns
    -------
    ndarray, shape (n,)
        d [m], negative = wet.
    """
    v = np.asarray(vertices, float)
    if eta_fn is None:
        return v[:, 2].copy()
    return v[:, 2] - eta_fn(v[:, 0], v[:, 1])


def wet_quads(vertices, faces, d, *fields):
    """Wet part (d < 0) of each face as a quad, with per-vertex fields interpolated to its corners.

    Corners repeat where the wet part is a triangle or empty.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Vertices [m].
    faces : array_like, shape (m, 3)
        Triangles (vertex indices).
    d : ndarray, shape (n,)
        Signed distance at the vertices [m], negative = wet.
    *fields : array_like, shape (n,)
        Per-vertex fields (e.g. pressure) to interpolate linearly along the cut edges.

    Returns
    -------
    ndarray or list of ndarray
        Quads (m, 4, 3) [m]; with ``fields``, a list [quads, field_0 (m, 4), ...].
    """
    v = np.asarray(vertices, float)
    faces = np.asarray(faces)
    tri = v[faces]                                   # (m, 3, 3)
    dt = d[faces]                                    # (m, 3)
    dn = dt[:, _NEXT]
    den = dt - dn
    t = np.divide(dt, den, out=np.zeros_like(dt), where=den != 0)
    t = np.clip(t, 0.0, 1.0)
    cand = np.empty((len(faces), 6, 3))
    cand[:, :3] = tri
    cand[:, 3:] = tri + t[:, :, None] * (tri[:, _NEXT] - tri)
    code = (dt < 0) @ _CODE_WEIGHTS
    idx = _QUAD[code]
    quads = np.take_along_axis(cand, idx[:, :, None], axis=1)
    out = [quads]
    for f in fields:
        ft = np.asarray(f, float)[faces]
        fc = np.concatenate([ft, ft + t * (ft[:, _NEXT] - ft)], axis=1)
        out.append(np.take_along_axis(fc, idx, axis=1))
    return out if fields else quads


def wet_triangles(vertices, faces, d, *fields):
    """Wet part (d < 0) of a closed mesh as a triangle soup, zero-area pieces removed.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Vertices [m].
    faces : array_like, shape (m, 3)
        Triangles (vertex indices).
    d : ndarray, shape (n,)
        Signed distance at the vertices [m], negative = wet.
    *fields : array_like, shape (n,)
        Per-vertex fields to interpolate to the triangle corners.

    Returns
    -------
    ndarray or list of ndarray
        Triangles (k, 3, 3) [m]; with ``fields``, a list [triangles, field_0 (k, 3), ...].
    """
    res = wet_quads(vertices, faces, d, *fields)
    quads, fq = (res[0], res[1:]) if fields else (res, [])
    tri = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    area2 = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    keep = area2 > 0
    tri = tri[keep]
    if not fields:
        return tri
    return [tri] + [np.concatenate([f[:, [0, 1, 2]], f[:, [0, 2, 3]]])[keep] for f in fq]


def pressure_wrench(vertices_earth, faces, eta_fn, pressure_fn, ref_point):
    """Force and moment of a pressure field on the wetted part of a closed hull.

    F = -int_Sw p n dS,  M = -int_Sw p (r - r_ref) x n dS (n outward; earth frame; SI). The
    wetted surface is z < eta, clipped exactly triangle by triangle (see the module docstring);
    the pressure is taken linear over each face (exact for p linear in position, e.g.
    hydrostatic; otherwise the integral of its linear interpolant, second-order accurate in the
    panel size). Each call rebuilds the per-face data; a rigid hull stepping in time should use
    :class:`WettedSurface`, which precomputes it in the body frame (several times faster).

    Parameters
    ----------
    vertices_earth : array_like, shape (n, 3)
        Hull vertices in the earth frame (z up, z = 0 calm water) [m].
    faces : array_like, shape (m, 3)
        Triangles (vertex indices), outward normals.
    eta_fn : callable or None
        Free-surface elevation eta(x, y) [m]; None for calm water (eta = 0).
    pressure_fn : callable
        pressure_fn(points (k, 3)) -> pressure [Pa] (k,), evaluated at the vertices.
    ref_point : array_like, shape (3,)
        Earth-frame point the moment is taken about [m].

    Returns
    -------
    force, moment : ndarray, shape (3,)
        [N] and [N m] about ``ref_point``, earth frame.
    """
    v = np.asarray(vertices_earth, float)
    faces = np.asarray(faces)
    d = surface_distance(v, eta_fn)
    p = np.asarray(pressure_fn(v), float)
    acc = _integrate_transient(v - np.asarray(ref_point, float), faces, d, p)
    return -acc[:3], -acc[3:]


def hydrostatic_wrench(vertices_earth, faces, rho, g, ref_point):
    """Calm-water hydrostatic force and moment about ref_point, p = -rho g z below z = 0.

    Exact for the mesh (p is linear): F = rho g int_Sw z n dS, which equals (0, 0, rho g V) and
    M = rho g V (r_B - r_ref) x e_z for the submerged volume V with centre r_B (Archimedes).
    See :func:`pressure_wrench` about speed.

    Parameters
    ----------
    vertices_earth : array_like, shape (n, 3)
        Hull vertices in the earth frame (z up, z = 0 calm water) [m].
    faces : array_like, shape (m, 3)
        Triangles (vertex indices), outward normals.
    rho : float
        Water density [kg/m^3].
    g : float
        Gravitational acceleration [m/s^2].
    ref_point : array_like, shape (3,)
        Earth-frame point the moment is taken about [m].

    Returns
    -------
    force, moment : ndarray, shape (3,)
        [N] and [N m], earth frame.
    """
    v = np.asarray(vertices_earth, float)
    z = v[:, 2]
    acc = _integrate_transient(v - np.asarray(ref_point, float), np.asarray(faces), z, z)
    return (rho * g) * acc[:3], (rho * g) * acc[3:]


def _integrate_transient(r, faces, d, p):
    """[int p n dA, int p r x n dA] over d < 0 for vertices r given once (no precomputation):
    only faces with a wet vertex are set up."""
    sub = faces[(d < 0)[faces].any(axis=1)]
    if len(sub) == 0:
        return np.zeros(6)
    return WettedSurface(r, sub)._integrate(d, p)


def _cross(a, b):
    """Row-wise cross product of (k, 3) arrays (cheaper than np.cross for small k)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


# barycentric clipping tables: the "odd" vertex of a cut face (the one alone on its side),
# the vertex order rolled to start there, and whether two vertices are wet
_ODD = np.array([0, 0, 1, 2, 2, 1, 0, 0], dtype=np.intp)
_ROLL = np.array([[0, 1, 2], [1, 2, 0], [2, 0, 1]], dtype=np.intp)
_TWO_WET = np.array([0, 0, 0, 1, 0, 1, 1, 0], dtype=bool)
_M_FULL = (np.ones((3, 3)) + np.eye(3)) / 12.0     # int L_i L_j dA / A over a whole triangle
_ALL_WET = np.frombuffer(bytes([1, 1, 1, 0]), np.uint32)[0]   # 3 wet bytes, any endianness


class WettedSurface:
    """Precomputed clipper for a rigid hull moving in the earth frame: the per-step hot path of
    the body-nonlinear hydrostatic and Froude-Krylov plugins.

    ``vertices_body`` (n, 3) about the body origin (G for the hull body), ``faces`` (m, 3).
    The hull is placed at r_earth = pos + R r_body. With p linear over each face (its vertex
    values p_i; exact for hydrostatic pressure), the integrals over the wet part Q of a face are
        int_Q p n dA     = S sum_i p_i m_i,          m_i  = int_Q L_i dA / A,
        int_Q p r x n dA = sum_j (sum_i p_i M_ij) r_j x S,   M_ij = int_Q L_i L_j dA / A,
    with S = A n and r_j the body-frame face data (precomputed) and L_i the barycentric
    coordinates. A fully wet face has m_i = 1/3, M_ij = (1 + delta_ij)/12, so all of them cost one
    matrix-vector product. A cut face's wet part is the corner triangle at its odd vertex a,
    (a, a + s (b - a), a + u (c - a)) with s, u from the linear interpolation of the signed
    distance, or the face minus that corner; m and M of the corner triangle follow from the
    triangle moment formula in barycentric coordinates (area fraction s u). Same results as
    :func:`pressure_wrench` (to round-off), rotated to the earth frame.

    With numba installed the per-call work runs in one compiled pass over the faces
    (mjship.geometry._kernels, same formulas, several times faster, compiled once and cached on
    disk); the environment variable MJSHIP_NO_NUMBA=1 selects this module's numpy path.
    """

    def __init__(self, vertices_body, faces):
        r = np.ascontiguousarray(vertices_body, float)
        f = np.ascontiguousarray(faces, np.intp)
        self.vertices, self.faces = r, f
        tri = r[f]
        self._s = np.ascontiguousarray(0.5 * _cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]))
        self._n = len(r)
        self._kern = _kernels()        # compiled path (None: numpy); tests may set it to None
        if self._kern is None:
            self._tables()

    def _tables(self):
        """Per-face tables of the numpy path."""
        r, f, s = self.vertices, self.faces, self._s
        tri = r[f]
        xs = _cross(tri.reshape(-1, 3), np.repeat(s, 3, axis=0)).reshape(-1, 3, 3)  # r_j x S
        w = np.empty((len(f), 3, 6))
        w[:, :, :3] = s[:, None, :] / 3.0
        w[:, :, 3:] = (xs + xs.sum(axis=1, keepdims=True)) / 12.0   # sum_i M_ij r_i x S
        self._wt = np.ascontiguousarray(w.reshape(-1, 6).T)    # (6, 3m), columns (face, vertex)
        self._x = xs.reshape(-1, 3)
        self._flat = f.ravel()
        # each face's three wet flags as the bytes of one uint32 (4th byte: a dummy vertex that is
        # never wet), so one gather classifies all faces: 0 dry, 0x010101 wholly wet, else cut
        self._flat4 = np.concatenate([f, np.full((len(f), 1), len(r))], axis=1).ravel()

    def earth_vertices(self, R, pos):
        """Hull vertices placed in the earth frame, pos + R r_body.

        Parameters
        ----------
        R : array_like, shape (3, 3)
            Rotation body -> earth.
        pos : array_like, shape (3,)
            Earth-frame position of the body origin [m].

        Returns
        -------
        ndarray, shape (n, 3)
            Earth-frame vertices [m].
        """
        return self.vertices @ np.asarray(R, float).T + pos

    def _integrate(self, d, p):
        """Body-frame [int p n dA, int p r x n dA] (6,) over the part with d < 0."""
        if self._kern is not None:
            d, p = _vertex_field(d, self._n, "d"), _vertex_field(p, self._n, "pressure")
            return self._kern.integrate(self.vertices, self.faces, self._s, d, p)
        if not hasattr(self, "_wt"):
            self._tables()
        wet = np.zeros(self._n + 1, np.uint8)
        np.less(d, 0, out=wet[:-1].view(bool))
        code4 = np.take(wet, self._flat4).view(np.uint32)
        full = code4 == _ALL_WET
        pf = np.take(p, self._flat)
        pf[np.repeat(~full, 3)] = 0.0
        acc = self._wt @ pf
        cut = np.flatnonzero(~full & (code4 != 0))
        if cut.size == 0:
            return acc
        wc = wet[np.take(self.faces, cut, axis=0)].astype(np.intp)
        cc = wc[:, 0] | (wc[:, 1] << 1) | (wc[:, 2] << 2)
        slots = 3 * cut[:, None] + np.take(_ROLL, np.take(_ODD, cc), axis=0)  # rolled rows
        vid = np.take(self._flat, slots)
        dr, pr = d[vid], p[vid]
        da = dr[:, 0]
        s = da / (da - dr[:, 1])
        u = da / (da - dr[:, 2])
        pa, pb, pc = pr[:, 0], pr[:, 1], pr[:, 2]
        # corner triangle (a, P, Q): P = a + s (b - a), Q = a + u (c - a), area fraction s u;
        # c_j = int p L_j dA / A from the linear-triangle moment formula in barycentrics
        p_p = pa + s * (pb - pa)
        p_q = pa + u * (pc - pa)
        ptot = pa + p_p + p_q
        w = (s * u) / 12.0
        two = _TWO_WET[cc]
        sign = np.where(two, -w, w)
        psum = pa + pb + pc
        full = two / 12.0
        cj = np.empty((cut.size, 3))
        cj[:, 0] = sign * (pa + p_p * (1 - s) + p_q * (1 - u) + ptot * (3 - s - u)) \
            + full * (pa + psum)
        cj[:, 1] = sign * s * (p_p + ptot) + full * (pb + psum)
        cj[:, 2] = sign * u * (p_q + ptot) + full * (pc + psum)
        fs = 4.0 * (sign * ptot + full * psum)                 # sum_i p_i m_i
        acc[:3] += fs @ np.take(self._s, cut, axis=0)
        acc[3:] += cj.ravel() @ np.take(self._x, slots.ravel(), axis=0)
        return acc

    def wrench(self, R, pos, pressure_fn, eta_fn=None, ref_point=None):
        """Pressure force and moment on the part of the hull below the free surface.

        F = -int p n dS, M = -int p (r - r_ref) x n dS; p evaluated at the vertices and taken linear
        over each face; wet is z < eta_fn(x, y) (calm water z < 0 when None).

        Parameters
        ----------
        R : array_like, shape (3, 3)
            Rotation body -> earth.
        pos : array_like, shape (3,)
            Earth-frame position of the body origin [m].
        pressure_fn : callable
            pressure_fn(points_earth (n, 3)) -> pressure [Pa] (n,).
        eta_fn : callable, optional
            Free-surface elevation eta(x, y) [m], earth frame.
        ref_point : array_like, shape (3,), optional
            Earth-frame point the moment is taken about [m]; default ``pos``.

        Returns
        -------
        force, moment : ndarray, shape (3,)
            [N] and [N m], earth frame.
        """
        R, pos = _pose(R, pos)
        k = self._kern
        v = self.vertices @ R.T + pos if k is None else k.transform(self.vertices, R, pos)
        d = v[:, 2] if eta_fn is None else v[:, 2] - eta_fn(v[:, 0], v[:, 1])
        p = np.asarray(pressure_fn(v), float)
        if k is not None:
            ref = pos if ref_point is None else _vec3(ref_point, "ref_point")
            d, p = _vertex_field(d, self._n, "d"), _vertex_field(p, self._n, "pressure")
            fm = k.pressure_wrench(self.vertices, self.faces, self._s, d, p, R, pos, ref)
            return fm[:3], fm[3:]
        fm = self._integrate(d, p).reshape(2, 3) @ (-R.T)     # rows: force, moment (earth)
        force, moment = fm[0], fm[1]
        if ref_point is not None:
            moment = moment + np.cross(pos - np.asarray(ref_point, float), force)
        return force, moment

    def hydrostatic_wrench(self, R, pos, rho, g, ref_point=None):
        """Calm-water hydrostatic force and moment, p = -rho g z below z = 0 (exact for the mesh).

        Parameters
        ----------
        R : array_like, shape (3, 3)
            Rotation body -> earth.
        pos : array_like, shape (3,)
            Earth-frame position of the body origin [m].
        rho : float
            Water density [kg/m^3].
        g : float
            Gravitational acceleration [m/s^2].
        ref_point : array_like, shape (3,), optional
            Earth-frame point the moment is taken about [m]; default ``pos``.

        Returns
        -------
        force, moment : ndarray, shape (3,)
            [N] and [N m], earth frame.
        """
        R, pos = _pose(R, pos)
        k = self._kern
        if k is not None:
            ref = pos if ref_point is None else _vec3(ref_point, "ref_point")
            fm = k.hydrostatic_wrench(self.vertices, self.faces, self._s, R, pos, ref,
                                      float(rho * g))
            return fm[:3], fm[3:]
        z = self.vertices @ R[2] + pos[2]
        acc = self._integrate(z, z)
        fm = (rho * g) * (acc.reshape(2, 3) @ R.T)          # rows: force, moment (earth)
        force, moment = fm[0], fm[1]
        if ref_point is not None:
            moment = moment + np.cross(pos - np.asarray(ref_point, float), force)
        return force, moment


_KERNELS = []     # [module or None] once looked up


def _kernels():
    """The compiled kernels (mjship.geometry._kernels), or None without numba or with the
    environment variable MJSHIP_NO_NUMBA=1 (then the numpy path runs; same results). Looked up
    once per process, at the first WettedSurface (importing numba and loading the cached
    kernels takes about a second; the first compile a few seconds more)."""
    if not _KERNELS:
        mod = None
        if os.environ.get("MJSHIP_NO_NUMBA", "") != "1":
            try:
                from mjship.geometry import _kernels as mod
            except ImportError:
                mod = None
            except Exception as exc:    # numba present but unusable here: numpy still works
                warnings.warn(f"compiled wetted-surface kernels unavailable ({exc!r}); "
                              "using the numpy path")
                mod = None
        _KERNELS.append(mod)
    return _KERNELS[0]


def _pose(R, pos):
    """R (3, 3) and pos (3,) as float arrays; the compiled path reads them unchecked."""
    R = np.asarray(R, float)
    pos = np.asarray(pos, float)
    if R.shape != (3, 3):
        raise InputError(f"rotation matrix must be 3 x 3, got shape {R.shape}", field="R",
                         value=R.shape)
    if pos.shape != (3,):
        raise InputError(f"position must have 3 components, got shape {pos.shape}", field="pos",
                         value=pos.shape)
    return R, pos


def _vec3(a, name):
    a = np.asarray(a, float)
    if a.shape != (3,):
        raise InputError(f"{name} must have 3 components, got shape {a.shape}", field=name,
                         value=a.shape)
    return a


def _vertex_field(a, n, name):
    """A per-vertex field as contiguous float64 (n,) (the compiled kernels index it unchecked)."""
    if not (type(a) is np.ndarray and a.dtype == np.float64 and a.flags.c_contiguous):
        a = np.ascontiguousarray(a, np.float64)
    if a.shape != (n,):
        raise InputError(f"{name} must have one value per hull vertex ({n}), got shape "
                         f"{a.shape}", field=name, value=a.shape)
    return a


class Immersed:
    """Integrals of the part of a closed mesh below a plane, in the plane's frame.

    The frame has origin ``point``, axes e1, e2 in the plane and e3 = its normal, pointing to
    the dry side. Attributes: ``volume`` [m^3]; ``centroid`` (3,) of the submerged volume
    (global coordinates) [m]; ``waterplane_area`` [m^2]; ``waterplane_centroid`` (3,) (global)
    [m]; waterplane moments about that centroid in (e1, e2) [m^4]: ``i11`` = int s2^2 dA (about
    the e1 axis), ``i22`` = int s1^2 dA, ``i12`` = int s1 s2 dA; the raw in-plane first and
    second moments ``wp_m1`` (2,) and ``wp_m2`` (2, 2) about ``point``; ``wetted_area`` [m^2];
    ``axes`` (3, 3), rows e1, e2, e3.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Mesh vertices [m].
    faces : array_like, shape (m, 3)
        Triangles (vertex indices), outward normals.
    point : array_like, shape (3,), optional
        A point of the plane [m].
    normal : array_like, shape (3,), optional
        Plane normal, towards the dry side (default +z).
    """

    def __init__(self, vertices, faces, point=(0.0, 0.0, 0.0), normal=(0.0, 0.0, 1.0)):
        point = np.asarray(point, float)
        e3 = np.asarray(normal, float)
        e3 = e3 / np.linalg.norm(e3)
        e1 = np.array([1.0, 0.0, 0.0]) - e3[0] * e3
        if np.linalg.norm(e1) < 1e-6:
            e1 = np.array([0.0, 1.0, 0.0]) - e3[1] * e3
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(e3, e1)
        self.axes = np.array([e1, e2, e3])
        r = (np.asarray(vertices, float) - point) @ self.axes.T   # local coordinates
        faces = np.asarray(faces)
        faces = faces[(r[:, 2] < 0)[faces].any(axis=1)]            # drop dry faces early
        q = wet_quads(r, faces, r[:, 2])
        tri = np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]])
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
        sz = 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
        m1 = a + b + c

        def q2(k, l):
            """sum_t S_z,t int x_k x_l dA / A_t (A/12 (sum_i x_ki x_li + m_k m_l) per triangle)."""
            return float(sz @ (a[:, k] * a[:, l] + b[:, k] * b[:, l] + c[:, k] * c[:, l]
                               + m1[:, k] * m1[:, l])) / 12.0

        vol = float(sz @ m1[:, 2]) / 3.0
        first = np.array([q2(0, 2), q2(1, 2), 0.5 * q2(2, 2)])
        self.volume = vol
        self.centroid = point + (first / vol if vol > 0 else np.full(3, np.nan)) @ self.axes
        self.waterplane_area = float(-sz.sum())
        self.wp_m1 = -(sz @ m1[:, :2]) / 3.0
        mxy = -q2(0, 1)
        self.wp_m2 = np.array([[-q2(0, 0), mxy], [mxy, -q2(1, 1)]])
        aw = self.waterplane_area
        cf = self.wp_m1 / aw if aw > 0 else np.full(2, np.nan)
        self.waterplane_centroid = point + np.array([cf[0], cf[1], 0.0]) @ self.axes
        c2 = self.wp_m2 - aw * np.outer(cf, cf) if aw > 0 else np.full((2, 2), np.nan)
        self.i11, self.i22, self.i12 = float(c2[1, 1]), float(c2[0, 0]), float(c2[0, 1])
        self.wetted_area = float(np.sqrt((_cross(b - a, c - a) ** 2).sum(axis=1)).sum()) / 2.0


def clip_mesh(vertices, faces, d):
    """Wet part (d < 0) of a closed mesh as an open trimesh surface.

    The waterline edges are its boundary; duplicate cut points shared by neighbouring faces are
    merged.

    Parameters
    ----------
    vertices : array_like, shape (n, 3)
        Vertices [m].
    faces : array_like, shape (m, 3)
        Triangles (vertex indices).
    d : ndarray, shape (n,)
        Signed distance at the vertices [m], negative = wet.

    Returns
    -------
    trimesh.Trimesh
    """
    import trimesh
    tri = wet_triangles(vertices, faces, d)
    m = trimesh.Trimesh(tri.reshape(-1, 3), np.arange(len(tri) * 3).reshape(-1, 3),
                        process=False)
    m.merge_vertices(digits_vertex=10)
    return m
