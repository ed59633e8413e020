"""Compiled (numba) kernels of :class:`mjship.geometry.clip.WettedSurface`: the per-step hot path
of the body-nonlinear hydrostatic and Froude-Krylov plugins.

Same mathematics as the numpy path (pressure linear over each face, the cut face's wet corner
triangle in barycentric form); only the summation order differs, so results agree to round-off.
Compiled once and cached on disk (cache=True). See docs/theory/hydrostatics.md.
"""
from __future__ import annotations

import numpy as np
from numba import float64, intp, njit, void

_F1 = float64[:]            # any layout
_F1C = float64[::1]
_F2C = float64[:, ::1]
_F2 = float64[:, :]
_I2C = intp[:, ::1]

_OPTS = dict(cache=True, nogil=True, error_model="numpy", boundscheck=False)


@njit(void(_F2C, _I2C, _F2C, _F1C, _F1C, _F1C), **_OPTS)
def accumulate(r, faces, S, d, p, acc):
    """Add the body-frame integrals [int p n dA, int p r x n dA] over the part d < 0 to ``acc``.

    Pressure linear over each face; a cut face contributes its wet corner triangle (or the face
    minus the dry one) in barycentric form, as :class:`mjship.geometry.clip.WettedSurface`.

    Parameters
    ----------
    r : ndarray, shape (n, 3)
        Body-frame vertices [m] (C-contiguous float64).
    faces : ndarray, shape (m, 3)
        Vertex indices of each triangle (intp), counter-clockwise seen from outside.
    S : ndarray, shape (m, 3)
        Face area vectors A n [m^2], n outward.
    d : ndarray, shape (n,)
        Signed distance at the vertices [m], negative = wet.
    p : ndarray, shape (n,)
        Pressure at the vertices [Pa] (or any linear field).
    acc : ndarray, shape (6,)
        Accumulator, updated in place: force-like [Pa m^2] then moment-like [Pa m^3] about the
        body origin.

    Returns
    -------
    None
    """
    fx = fy = fz = mx = my = mz = 0.0
    for f in range(faces.shape[0]):
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        code = (1 if d[i0] < 0.0 else 0) | (2 if d[i1] < 0.0 else 0) | (4 if d[i2] < 0.0 else 0)
        if code == 0:
            continue
        if code == 7:
            p0, p1, p2 = p[i0], p[i1], p[i2]
            psum = p0 + p1 + p2
            fs = psum / 3.0
            c0 = (p0 + psum) / 12.0
            c1 = (p1 + psum) / 12.0
            c2 = (p2 + psum) / 12.0
            ia, ib, ic = i0, i1, i2
        else:
            # odd vertex first, keeping the cyclic order: code 1, 6 -> v0; 2, 5 -> v1; 3, 4 -> v2
            if code == 1 or code == 6:
                ia, ib, ic = i0, i1, i2
            elif code == 2 or code == 5:
                ia, ib, ic = i1, i2, i0
            else:
                ia, ib, ic = i2, i0, i1
            two = code == 3 or code == 5 or code == 6       # odd vertex dry, the other two wet
            da = d[ia]
            s = da / (da - d[ib])
            u = da / (da - d[ic])
            pa, pb, pc = p[ia], p[ib], p[ic]
            p_p = pa + s * (pb - pa)                # pressure at the cut points
            p_q = pa + u * (pc - pa)
            ptot = pa + p_p + p_q
            w = (s * u) / 12.0
            if two:                                  # face minus the dry corner triangle
                sign = -w
                full = 1.0 / 12.0
            else:                                    # the wet corner triangle
                sign = w
                full = 0.0
            psum = pa + pb + pc
            c0 = sign * (pa + p_p * (1.0 - s) + p_q * (1.0 - u) + ptot * (3.0 - s - u)) \
                + full * (pa + psum)
            c1 = sign * s * (p_p + ptot) + full * (pb + psum)
            c2 = sign * u * (p_q + ptot) + full * (pc + psum)
            fs = 4.0 * (sign * ptot + full * psum)
        sx, sy, sz = S[f, 0], S[f, 1], S[f, 2]
        fx += fs * sx
        fy += fs * sy
        fz += fs * sz
        # (sum_j c_j r_j) x S
        qx = c0 * r[ia, 0] + c1 * r[ib, 0] + c2 * r[ic, 0]
        qy = c0 * r[ia, 1] + c1 * r[ib, 1] + c2 * r[ic, 1]
        qz = c0 * r[ia, 2] + c1 * r[ib, 2] + c2 * r[ic, 2]
        mx += qy * sz - qz * sy
        my += qz * sx - qx * sz
        mz += qx * sy - qy * sx
    acc[0] += fx
    acc[1] += fy
    acc[2] += fz
    acc[3] += mx
    acc[4] += my
    acc[5] += mz


@njit(_F1C(_F2C, _I2C, _F2C, _F1C, _F1C), **_OPTS)
def integrate(r, faces, S, d, p):
    """Body-frame [int p n dA, int p r x n dA] over the part d < 0 (as WettedSurface._integrate).

    Parameters
    ----------
    r : ndarray, shape (n, 3)
        Body-frame vertices [m] (C-contiguous float64).
    faces : ndarray, shape (m, 3)
        Vertex indices of each triangle (intp), counter-clockwise seen from outside.
    S : ndarray, shape (m, 3)
        Face area vectors A n [m^2], n outward.
    d : ndarray, shape (n,)
        Signed distance at the vertices [m], negative = wet.
    p : ndarray, shape (n,)
        Pressure at the vertices [Pa].

    Returns
    -------
    ndarray, shape (6,)
        Integrals [N, N m] about the body origin, body frame (no sign change).
    """
    acc = np.zeros(6)
    accumulate(r, faces, S, d, p, acc)
    return acc


@njit(_F2C(_F2C, _F2, _F1), **_OPTS)
def transform(r, R, pos):
    """Earth-frame vertices pos + R r_body.

    Parameters
    ----------
    r : ndarray, shape (n, 3)
        Body-frame vertices [m].
    R : ndarray, shape (3, 3)
        Rotation body -> earth.
    pos : ndarray, shape (3,)
        Earth-frame position of the body origin [m].

    Returns
    -------
    ndarray, shape (n, 3)
        Earth-frame vertices [m].
    """
    n = r.shape[0]
    v = np.empty((n, 3))
    for i in range(n):
        x, y, z = r[i, 0], r[i, 1], r[i, 2]
        for k in range(3):
            v[i, k] = R[k, 0] * x + R[k, 1] * y + R[k, 2] * z + pos[k]
    return v


@njit(inline="always")
def _to_earth(acc, R, pos, ref, scale):
    """scale * (R acc_f, R acc_m) plus the moment shift (pos - ref) x F: (6,) earth frame."""
    out = np.empty(6)
    for k in range(3):
        out[k] = scale * (R[k, 0] * acc[0] + R[k, 1] * acc[1] + R[k, 2] * acc[2])
        out[3 + k] = scale * (R[k, 0] * acc[3] + R[k, 1] * acc[4] + R[k, 2] * acc[5])
    ax, ay, az = pos[0] - ref[0], pos[1] - ref[1], pos[2] - ref[2]
    out[3] += ay * out[2] - az * out[1]
    out[4] += az * out[0] - ax * out[2]
    out[5] += ax * out[1] - ay * out[0]
    return out


@njit(_F1C(_F2C, _I2C, _F2C, _F2, _F1, _F1, float64), **_OPTS)
def hydrostatic_wrench(r, faces, S, R, pos, ref, rho_g):
    """Calm-water hydrostatic force and moment, p = -rho g z below z = 0, earth frame.

    The earth-frame depth z = R[2] . r + pos_z serves as both the signed distance and p/(-rho g).

    Parameters
    ----------
    r : ndarray, shape (n, 3)
        Body-frame vertices [m] (C-contiguous float64).
    faces : ndarray, shape (m, 3)
        Vertex indices of each triangle (intp), counter-clockwise seen from outside.
    S : ndarray, shape (m, 3)
        Face area vectors A n [m^2], n outward.
    R : ndarray, shape (3, 3)
        Rotation body -> earth.
    pos : ndarray, shape (3,)
        Earth-frame position of the body origin [m] (earth frame z up, z = 0 calm water).
    ref : ndarray, shape (3,)
        Earth-frame point the moment is taken about [m].
    rho_g : float
        rho g [N/m^3].

    Returns
    -------
    ndarray, shape (6,)
        Force [N] and moment about ``ref`` [N m], earth frame.
    """
    n = r.shape[0]
    z = np.empty(n)
    for i in range(n):
        z[i] = R[2, 0] * r[i, 0] + R[2, 1] * r[i, 1] + R[2, 2] * r[i, 2] + pos[2]
    acc = np.zeros(6)
    accumulate(r, faces, S, z, z, acc)
    return _to_earth(acc, R, pos, ref, rho_g)


@njit(_F1C(_F2C, _I2C, _F2C, _F1C, _F1C, _F2, _F1, _F1), **_OPTS)
def pressure_wrench(r, faces, S, d, p, R, pos, ref):
    """Pressure force F = -int p n dS and moment M = -int p (r - ref) x n dS over d < 0.

    Parameters
    ----------
    r : ndarray, shape (n, 3)
        Body-frame vertices [m] (C-contiguous float64).
    faces : ndarray, shape (m, 3)
        Vertex indices of each triangle (intp), counter-clockwise seen from outside.
    S : ndarray, shape (m, 3)
        Face area vectors A n [m^2], n outward.
    d : ndarray, shape (n,)
        Signed distance of the vertices from the free surface [m], negative = wet.
    p : ndarray, shape (n,)
        Pressure at the vertices [Pa].
    R : ndarray, shape (3, 3)
        Rotation body -> earth.
    pos : ndarray, shape (3,)
        Earth-frame position of the body origin [m].
    ref : ndarray, shape (3,)
        Earth-frame point the moment is taken about [m].

    Returns
    -------
    ndarray, shape (6,)
        Force [N] and moment [N m], earth frame.
    """
    acc = np.zeros(6)
    accumulate(r, faces, S, d, p, acc)
    return _to_earth(acc, R, pos, ref, -1.0)
