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


# -- fused body-nonlinear Froude-Krylov step (mjship.plugins.froude_krylov, evaluation "fast") --

from mjship.waves._kernels import fcos, fexp  # noqa: E402  (same branch-free cos / exp)


@njit(**_OPTS)
def fk_wrench(r, faces, S, R, pos, t, ramp, kx, ky, c, amp, k, q, coef, finite, stretch,
              depth, rho_g, a_sum, edge, s_t, s_x, t0, r0, xy0, eta0, need, idx, xs, ys, zs,
              es, ps, out_p):
    """One step of the Froude-Krylov plugin in one pass: earth vertices, the vertices whose
    faces may be wet (crest bound and the dry-vertex bound of the plugin's ``_surely_dry``),
    the incident elevation and dynamic pressure there (component sums with the sea kernels'
    cos / exp), the total pressure, the clipping and the pressure integral. The same
    arithmetic as the plugin's numpy path (Sea.elevation_and_pressure with wet_only, then
    WettedSurface.wrench), so the wrench agrees to round-off.

    r (n, 3) body vertices about G; faces (m, 3); S (m, 3) area vectors; R, pos: pose;
    t, ramp: time and ramp factor; kx, ky, c, amp, k, q, coef (n_c,): component wavenumber
    components, phase at t (phase - omega_e t), amplitude, wavenumber, exp(-2 k h), pressure
    coefficient rho g a / (1 + q); finite: finite depth; stretch: 0 none, 1 wheeler,
    2 vertical; depth [m]; rho_g; a_sum, edge, s_t, s_x: the bounds; t0, r0, xy0, eta0: last
    evaluation per vertex (updated); need (n,) bool, idx (n,) intp, xs, ys, zs, es, ps (n,)
    work arrays; out_p (n,) total pressure at the vertices (written).

    Returns (6,) force [N] and moment about G [N m], earth frame.
    """
    n = r.shape[0]
    v = np.empty((n, 3))
    for i in range(n):
        x, y, z = r[i, 0], r[i, 1], r[i, 2]
        for kk in range(3):
            v[i, kk] = R[kk, 0] * x + R[kk, 1] * y + R[kk, 2] * z + pos[kk]
    crest = ramp * a_sum + edge
    # surely dry vertices (the plugin's _surely_dry): z above the last eta plus the bound
    for i in range(n):
        dx = v[i, 0] - xy0[i, 0]
        dy = v[i, 1] - xy0[i, 1]
        if t0[i] == -np.inf:
            need[i] = False        # never evaluated: not provably dry
        else:
            b = s_t * abs(t - t0[i]) + a_sum * abs(ramp - r0[i]) + s_x * np.sqrt(dx * dx + dy * dy)
            need[i] = v[i, 2] > eta0[i] + b       # provably dry (for now)
    # a vertex is kept when one of its faces is not wholly provably dry
    keep = np.zeros(n, np.bool_)
    for f in range(faces.shape[0]):
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        if not (need[i0] and need[i1] and need[i2]):
            keep[i0] = True
            keep[i1] = True
            keep[i2] = True
    m = 0
    for i in range(n):
        need[i] = keep[i] and v[i, 2] < crest
        if need[i]:
            idx[m] = i
            xs[m] = v[i, 0]
            ys[m] = v[i, 1]
            m += 1
    nc = kx.shape[0]
    for i in range(m):
        es[i] = 0.0
    for j in range(nc):
        kxj, kyj, cj, aj = kx[j], ky[j], c[j], amp[j]
        for i in range(m):
            es[i] += aj * fcos(xs[i] * kxj + ys[i] * kyj + cj)
    # wet ones among them, with the mapped z
    w = 0
    for i in range(m):
        vi = idx[i]
        e = ramp * es[i]
        eta0[vi] = e
        t0[vi] = t
        r0[vi] = ramp
        xy0[vi, 0] = xs[i]
        xy0[vi, 1] = ys[i]
        z = v[vi, 2]
        if z <= e:
            if stretch == 1:
                zm = depth * (z - e) / (depth + e) if finite else z - e
            elif stretch == 2:
                zm = min(z, 0.0)
            else:
                zm = z
            idx[w] = vi          # reuse the front of idx / xs / ys for the wet subset
            xs[w] = xs[i]
            ys[w] = ys[i]
            zs[w] = zm
            w += 1
    for i in range(w):
        ps[i] = 0.0
    for j in range(nc):
        kxj, kyj, cj, kj, qj, aj = kx[j], ky[j], c[j], k[j], q[j], coef[j]
        if finite:
            for i in range(w):
                e = fexp(kj * zs[i])
                ps[i] += aj * ((e + qj / e) * fcos(xs[i] * kxj + ys[i] * kyj + cj))
        else:
            for i in range(w):
                ps[i] += aj * (fexp(kj * zs[i]) * fcos(xs[i] * kxj + ys[i] * kyj + cj))
    d = np.empty(n)
    for i in range(n):
        d[i] = v[i, 2] - eta0[i]
        out_p[i] = -rho_g * d[i]            # dry: the hydrostatic extension
    for i in range(w):
        vi = idx[i]
        out_p[vi] = ramp * ps[i] - rho_g * v[vi, 2]
    acc = np.zeros(6)
    accumulate(r, faces, S, d, out_p, acc)
    return _to_earth(acc, R, pos, pos, -1.0)


# -- single-precision variant with a proven error bound (evaluation "fast") --

from mjship.waves._kernels import fcos32, fexp32  # noqa: E402


@njit(fastmath=True, cache=True, nogil=True, boundscheck=False)
def _dot32(a, b, n):
    """sum_j a_j b_j in float32, any order (reassociated: vectorised); |error| <= n u sum|a_j b_j|
    with u = 2^-24 (the bound of any summation order, Higham, Accuracy and Stability, 4.2, plus
    the products' rounding)."""
    s = np.float32(0.0)
    for j in range(n):
        s += a[j] * b[j]
    return s


@njit(**_OPTS)
def fk_wrench32(r, faces, S, area, rnorm, R, pos, t, ramp, kx, ky, c, kx32, ky32, amp, amp32,
                k32, q32, coef32, finite, stretch, depth, rho_g, a_sum, edge, s_t, s_x,
                d_eta1, d_p1, t0, r0, xy0, eta0, need, keep, cb, pb, c032, out_p, bound):
    """fk_wrench with the component sums in float32 and a proven bound on the error.

    As :func:`fk_wrench` (vertex placement, dry-vertex bounds, clipping and the pressure
    integral in float64), but the cosines and exponentials of the sea sums in float32
    (mjship.waves._kernels.fcos32 / fexp32), one vertex at a time over the components (8 lanes),
    the elevation's cosines reused for the pressure (same phase at the vertex's horizontal
    position). Phases about G: theta_j = kx_j (x - x_G) + ky_j (y - y_G) + c0_j with
    c0_j = c_j + kx_j x_G + ky_j y_G reduced to [-pi, pi] in float64, so |theta_j| <=
    k_j max|r| + pi whatever the ship's position.

    d_eta1, d_p1: bounds (ramp factor 1) on the error of the elevation and of the dynamic pressure
    at a vertex (the plugin's ``_bounds``); every vertex with |z - eta| <= ramp d_eta1 has its
    elevation recomputed in float64 (fcos), so wet / dry is decided as in float64. ``bound``
    (2,) receives the bounds on |F_fast - F_exact| and |M_fast - M_exact| (each component), from
    the faces: the wet part of a face changes only inside the strip |d| <= d_eta, a fraction
    <= 4 d_eta / (d_max - d_min) of its area (the density of a linear function over a triangle
    is at most 2 / (d_max - d_min)), so |dF| <= sum_f A_f (dp + frac_f (P_f + dp)) with dp the
    pressure error bound at the vertices and P_f the largest |p| of its vertices, and |dM| the
    same sum weighted by the face's largest |r - r_G|.

    Returns (6,) force [N] and moment about G [N m], earth frame.
    """
    n = r.shape[0]
    nc = kx.shape[0]
    v = np.empty((n, 3))
    for i in range(n):
        x, y, z = r[i, 0], r[i, 1], r[i, 2]
        for kk in range(3):
            v[i, kk] = R[kk, 0] * x + R[kk, 1] * y + R[kk, 2] * z + pos[kk]
    d_eta = ramp * d_eta1
    crest = ramp * a_sum + edge + d_eta1
    for i in range(n):
        dx = v[i, 0] - xy0[i, 0]
        dy = v[i, 1] - xy0[i, 1]
        if t0[i] == -np.inf:
            need[i] = False
        else:
            b = (s_t * abs(t - t0[i]) + a_sum * abs(ramp - r0[i])
                 + s_x * np.sqrt(dx * dx + dy * dy) + d_eta1)
            need[i] = v[i, 2] > eta0[i] + b
    for i in range(n):
        keep[i] = False
    for f in range(faces.shape[0]):
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        if not (need[i0] and need[i1] and need[i2]):
            keep[i0] = True
            keep[i1] = True
            keep[i2] = True
    two_pi = 2.0 * np.pi
    for j in range(nc):
        c0 = c[j] + kx[j] * pos[0] + ky[j] * pos[1]
        c0 -= two_pi * np.floor(c0 / two_pi + 0.5)
        c032[j] = np.float32(c0)
    d = np.empty(n)
    rg = ramp * rho_g
    for i in range(n):
        z = v[i, 2]
        if not (keep[i] and z < crest):
            d[i] = z - eta0[i]
            out_p[i] = -rho_g * d[i]
            continue
        dx32 = np.float32(v[i, 0] - pos[0])
        dy32 = np.float32(v[i, 1] - pos[1])
        for j in range(nc):
            cb[j] = fcos32(kx32[j] * dx32 + ky32[j] * dy32 + c032[j])
        e = ramp * np.float64(_dot32(amp32, cb, nc))
        if abs(z - e) <= d_eta:          # wet or dry not certain in float32: float64 sum
            s = 0.0
            for j in range(nc):
                s += amp[j] * fcos(v[i, 0] * kx[j] + v[i, 1] * ky[j] + c[j])
            e = ramp * s
        eta0[i] = e
        t0[i] = t
        r0[i] = ramp
        xy0[i, 0] = v[i, 0]
        xy0[i, 1] = v[i, 1]
        d[i] = z - e
        if z <= e:
            if stretch == 1:
                zm = depth * (z - e) / (depth + e) if finite else z - e
            elif stretch == 2:
                zm = min(z, 0.0)
            else:
                zm = z
            zm32 = np.float32(zm)
            if finite:
                for j in range(nc):
                    ex = fexp32(k32[j] * zm32)
                    pb[j] = (ex + q32[j] / ex) * cb[j]
            else:
                for j in range(nc):
                    pb[j] = fexp32(k32[j] * zm32) * cb[j]
            out_p[i] = ramp * np.float64(_dot32(coef32, pb, nc)) - rho_g * z
        else:
            out_p[i] = -rho_g * d[i]
    acc = np.zeros(6)
    accumulate(r, faces, S, d, out_p, acc)
    # the error bound, face by face
    dp = max(ramp * d_p1, rho_g * d_eta)
    bf = 0.0
    bm = 0.0
    for f in range(faces.shape[0]):
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        d0, d1, d2 = d[i0], d[i1], d[i2]
        dmin = min(d0, min(d1, d2))
        if dmin >= 0.0:
            continue
        dmax = max(d0, max(d1, d2))
        bb = dp
        if dmax >= 0.0:
            pm = max(abs(out_p[i0]), max(abs(out_p[i1]), abs(out_p[i2]))) + dp
            span = dmax - dmin - 2.0 * d_eta
            frac = 1.0 if span <= 4.0 * d_eta else 4.0 * d_eta / span
            bb += frac * pm
        bb *= area[f]
        bf += bb
        bm += bb * max(rnorm[i0], max(rnorm[i1], rnorm[i2]))
    bound[0] = bf
    bound[1] = bm
    return _to_earth(acc, R, pos, pos, -1.0)
