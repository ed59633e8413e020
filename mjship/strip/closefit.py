"""Frank close-fit pulsating-source method for 2-D sections in deep water (Frank 1967).

Offers the free-surface Green function (:func:`green_regular`, :func:`exp_e1`), the panel
influence matrices (:class:`Panels`) and batched solves (:func:`solve`, :func:`solve_many`) for
any number of contours (twin hulls, submerged parts). Time factor exp(-i omega t), K = omega^2/g,
normals out of the body; irregular frequencies removed by an interior lid with the wall
condition (Lee 1976, after Ohmatsu 1975). Green function after Wehausen & Laitone (1960)
eq. 13.17. See docs/theory/strip_theory.md.
"""
from __future__ import annotations

import numpy as np

_GL_X, _GL_W = np.polynomial.legendre.leggauss(2)

# power-series bands for exp(z) E1(z): (|z| limit, number of terms); beyond the last, asymptotic
_SERIES_BANDS = ((2.0, 24), (6.0, 42), (12.0, 62), (20.0, 88))
_ASYMPTOTIC_TERMS = 22


def _exp_e1_series(z):
    """exp(z) E1(z) for complex z with Im z >= 0 (principal branch; limit from above on the negative
    real axis), vectorised. E1 = -gamma - ln z + Ein(z), Ein(z) = sum_k (-1)^(k+1) z^k / (k k!)
    (Abramowitz & Stegun 5.1.11) by Horner in bands of |z| <= 20 (rounding ~1e-9), and the
    asymptotic series sum_k (-1)^k k! / z^(k+1) (A&S 5.1.51, 22 terms, error < 1e-7 relative,
    including the omitted -i pi exp(z) near the negative axis) beyond. Used by :func:`exp_e1`
    outside its table (|z| > 24 or Re z > 0)."""
    z = np.asarray(z, dtype=complex)
    out = np.empty_like(z)
    a = np.abs(z)
    lo = 0.0
    for hi, n in _SERIES_BANDS:
        m = (a > lo) & (a <= hi) if lo > 0 else (a <= hi)
        if np.any(m):
            zm = z[m]
            k = np.arange(n, 0, -1)
            c = (-1.0) ** (k + 1) / (k * np.exp(np.cumsum(np.log(np.arange(1, n + 1))))[::-1])
            p = np.full(zm.shape, c[0], complex)
            for ck in c[1:]:
                p = p * zm + ck
            out[m] = np.exp(zm) * (-np.euler_gamma - np.log(zm) + p * zm)
        lo = hi
    m = a > lo
    if np.any(m):
        zm = z[m]
        inv = 1.0 / zm
        # nested form: inv * (1 - 1 inv (1 - 2 inv (1 - 3 inv (...))))
        q = np.ones(zm.shape, complex)
        for k in range(_ASYMPTOTIC_TERMS, 0, -1):
            q = 1.0 - k * inv * q
        out[m] = inv * q
    return out


# Table of Taylor coefficients of the entire function h(z) = exp(z) E1(z) + exp(z) ln z
# (= exp(z) (Ein(z) - gamma)) at centres c = -i d + i j d on the quadrant Re z <= 0 <= Im z,
# |Re z|, Im z <= _TAB_R, where the Green function's arguments K (Y + i|x|) lie; beyond it
# |z| > 24 and the asymptotic series is accurate to ~2e-9.
_TAB_D, _TAB_R, _TAB_TERMS = 0.25, 24.0, 9
_TAB = None


def _taylor_table():
    """Coefficients h_n (n < _TAB_TERMS) at the centres, flattened to (terms, centres).
    h' = h + q with q = (exp(z) - 1)/z gives h_(n+1) = (h_n + q_n)/(n + 1); q's coefficients
    follow from z q = exp(z) - 1: q_n = (exp(c)/n! - q_(n-1))/c (stable for |c| >= 1), by its
    power series sum_k C(k, n) c^(k-n)/(k+1)! for |c| < 1. h(c) from scipy.special.exp1
    (~1e-15 here); h(0) = -gamma. With |z - c| <= d/sqrt(2) the series' truncation error is below
    (0.18)^9/9! ~ 1e-12 times the size of h (|h| < ~4 on the table)."""
    from math import comb, factorial

    from scipy.special import exp1
    n = int(round(_TAB_R / _TAB_D)) + 1
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    c = (-i * _TAB_D + 1j * j * _TAB_D).ravel()
    ec = np.exp(c)
    small = np.abs(c) < 1.0
    cs = np.where(small, 1.0, c)
    q = np.empty((_TAB_TERMS, c.size), complex)
    q[0] = (ec - 1) / cs
    for m in range(1, _TAB_TERMS):
        q[m] = (ec / factorial(m) - q[m - 1]) / cs
    k = np.arange(40)
    for m in range(_TAB_TERMS):                  # the series where the recursion is unstable
        kk = k[k >= m]
        coef = np.array([comb(int(a), m) / factorial(int(a) + 1) for a in kk])
        q[m, small] = (c[small, None] ** (kk - m)[None, :]) @ coef
    h = np.empty((_TAB_TERMS, c.size), complex)
    zero = c == 0
    cz = np.where(zero, 1.0, c)
    # exp(c) E1(c): the power series where it is accurate to ~1e-11 (|c| <= 12, fast), scipy beyond
    near = np.abs(cz) <= 12.0
    f = np.empty_like(cz)
    f[near] = _exp_e1_series(cz[near])
    f[~near] = ec[~near] * exp1(cz[~near])
    h[0] = np.where(zero, -np.euler_gamma, f + ec * np.log(cz))
    for m in range(_TAB_TERMS - 1):
        h[m + 1] = (h[m] + q[m]) / (m + 1)
    return h, n


def _exp_e1_with_exp(z):
    """(exp(z) E1(z), exp(z)) for complex z with Im z >= 0 (see :func:`exp_e1`)."""
    global _TAB
    if _TAB is None:
        _TAB = _taylor_table()
    tab, n = _TAB
    z = np.asarray(z, dtype=complex)
    E = np.exp(z)
    u = -z.real / _TAB_D
    v = z.imag / _TAB_D
    iu = np.rint(u)
    iv = np.rint(v)
    inside = (iu >= 0) & (iu < n) & (iv >= 0) & (iv < n)
    every = bool(inside.all())
    if not every:
        iu = np.where(inside, iu, 0)
        iv = np.where(inside, iv, 0)
    idx = (iu * n + iv).astype(np.intp)
    d = z + (iu - 1j * iv) * _TAB_D                   # z - c
    coef = np.take(tab, idx, axis=1)                  # (terms, ...)
    f = coef[-1].copy()
    for m in range(_TAB_TERMS - 2, -1, -1):          # Horner in d
        f *= d
        f += coef[m]
    tiny = z == 0
    f -= E * np.log(np.where(tiny, 1.0, z))           # exp(z) E1(z) = h(z) - exp(z) ln z
    if not every:
        f[~inside] = _exp_e1_series(z[~inside])
    return f, E


def exp_e1(z):
    """exp(z) E1(z) for complex z with Im z >= 0, vectorised.

    Principal branch (limit from above on the negative real axis). On the quadrant
    Re z <= 0 <= Im z, |Re z|, Im z <= 24 (the Green function's arguments) exp(z) E1(z) =
    h(z) - exp(z) ln z with h entire, summed as a 9-term Taylor series about the nearest centre of
    a 0.25-spaced table (~1e-11 relative); elsewhere power and asymptotic series (Abramowitz &
    Stegun 5.1.11, 5.1.51). At z = 0 the finite part -gamma is returned.

    Parameters
    ----------
    z : complex array.

    Returns
    -------
    complex array like z.
    """
    return _exp_e1_with_exp(z)[0]


_BLOCK_EL = 16384    # elements per block: keeps the temporaries in cache


def green_regular(x, Y, K):
    """Regular part of the free-surface Green function and its derivatives.

    Greg = G - ln r - ln r1 = -2 [F + ln(K r1)] + 2 ln K - 2 pi i exp(KY) cos(Kx); with
    f = exp(KW) E1(KW), E = exp(KW): d/dx = -sgn(x) K (Im f + pi Re E), d/dY = K (Re f - pi Im E)
    (the 1/r1 parts cancel exactly). Evaluated in real arithmetic, in cache-sized blocks.

    Parameters
    ----------
    x : array, horizontal separation y - a [m].
    Y : array, z + b <= 0 [m].
    K : array, wavenumber omega^2 / g > 0 [1/m]; the three broadcast.

    Returns
    -------
    g, gx, gY : complex arrays, Greg and its d/dx, d/dY.
    """
    x, Y, K = np.broadcast_arrays(np.asarray(x, float), np.asarray(Y, float), np.asarray(K, float))
    shape = x.shape
    xf, Yf, Kf = x.ravel(), Y.ravel(), K.ravel()
    n = xf.size
    g = np.empty(n, complex); gx = np.empty(n, complex); gY = np.empty(n, complex)
    global _TAB
    if _TAB is None:
        _TAB = _taylor_table()
    tab, nt = _TAB
    cos_tab, sin_tab = np.cos(np.arange(nt) * _TAB_D), np.sin(np.arange(nt) * _TAB_D)
    two_pi = 2 * np.pi
    for a in range(0, n, _BLOCK_EL):           # blocks of elements, all vectorised inside
        sl = slice(a, a + _BLOCK_EL)
        k = Kf[sl]
        ax = np.abs(xf[sl])
        zr = k * Yf[sl]
        zi = k * ax
        r2 = zr * zr + zi * zi
        tiny = r2 < 1e-24
        if tiny.any():                           # W -> 0: F + ln(K r1) -> -gamma, slopes 0
            zr = np.where(tiny, -1e-12, zr)
        iu = np.rint(zr * (-1 / _TAB_D))
        iv = np.rint(zi * (1 / _TAB_D))
        inside = (iu < nt) & (iv < nt) & (iu >= 0)
        every = bool(inside.all())
        if not every:
            iu = np.where(inside, iu, 0.0); iv = np.where(inside, iv, 0.0)
        di = zi - iv * _TAB_D
        d = (zr + iu * _TAB_D) + 1j * di
        jv = iv.astype(np.intp)
        coef = np.take(tab, iu.astype(np.intp) * nt + jv, axis=1)    # take: ~3x fancy indexing
        h = coef[-1].copy()
        for m in range(_TAB_TERMS - 2, -1, -1):
            h *= d
            h += coef[m]
        # exp(i zi) = exp(i j d) exp(i di), |di| <= d/2: tabulated and by Taylor (error < 1e-15)
        d2 = di * di
        cd = 1 - d2 / 2 * (1 - d2 / 12 * (1 - d2 / 30 * (1 - d2 / 56)))
        sd = di * (1 - d2 / 6 * (1 - d2 / 20 * (1 - d2 / 42 * (1 - d2 / 72))))
        cj, sj = np.take(cos_tab, jv), np.take(sin_tab, jv)
        er = np.exp(zr)
        Er, Ei = er * (cj * cd - sj * sd), er * (sj * cd + cj * sd)
        lnr = 0.5 * np.log(np.where(tiny, 1e-24, r2))
        th = np.arctan2(zi, zr)
        fr = h.real - (Er * lnr - Ei * th)
        fi = h.imag - (Er * th + Ei * lnr)
        if not every:
            out = ~inside
            zo = zr[out] + 1j * zi[out]
            Er[out], Ei[out] = er[out] * np.cos(zi[out]), er[out] * np.sin(zi[out])
            fo = _exp_e1_series(zo)
            fr[out], fi[out] = fo.real, fo.imag
        A = fr - np.pi * Ei                      # Re f - pi Im E
        sg = np.sign(xf[sl])
        dx = -sg * k * (fi + np.pi * Er)
        dY = k * A
        freg = A + lnr
        if tiny.any():
            freg = np.where(tiny, -np.euler_gamma, freg)
            dx = np.where(tiny, 0.0, dx)
            dY = np.where(tiny, 0.0, dY)
        tk = two_pi * k
        g.real[sl] = -2 * freg + 2 * np.log(k)
        g.imag[sl] = -two_pi * Er
        gx.real[sl] = -2 * dx
        gx.imag[sl] = tk * sg * Ei
        gY.real[sl] = -2 * dY
        gY.imag[sl] = -tk * Er
    return g.reshape(shape), gx.reshape(shape), gY.reshape(shape)


def _rankine(p, q1, q2):
    """Exact integrals over straight panels q1 -> q2 (complex y + i z) of ln|p - q| ds (real) and of
    its gradient as u - i v (complex, u = d/dy, v = d/dz) at field points p; shapes (M, N)."""
    d = q2 - q1
    L = np.abs(d)
    e = d / L                                          # exp(i alpha)
    w = (p[:, None] - q1[None, :]) * np.conj(e)[None, :]   # field point in panel coordinates
    wl = w - L[None, :]

    def xlogx(u):
        au = np.abs(u)
        return np.where(au > 0, u * np.log(np.where(au > 0, u, 1.0)), 0.0)

    pot = (xlogx(w) - xlogx(wl)).real - L[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        vel = np.conj(e)[None, :] * np.log(w / wl)
    return pot, vel


SMOOTH_TURN = np.radians(30.0)   # turning angles above this are corners, not a sampled curve


def _smooth_turning(q1, q2):
    """Per panel, kappa * L of the curve the panels sample: the mean of the turning angles at its
    two vertices (positive where the body is convex), 0 at corners (turning > SMOOTH_TURN); a
    chain end (waterline) takes the turning of its one inner vertex. Also returns the index of
    the next panel (-1 at a chain end) and whether that joining vertex is smooth."""
    t = (q2 - q1) / np.abs(q2 - q1)
    nxt = np.full(len(q1), -1)
    match = np.abs(q2[:, None] - q1[None, :]) < 1e-9 * (1 + np.abs(q2[:, None]))
    i, j = np.nonzero(match)
    nxt[i] = j
    turn_end = np.zeros(len(q1))
    ok = nxt >= 0
    # panels run with the fluid on the side of t * (-i), so a convex body turns t anticlockwise
    turn_end[ok] = np.angle(t[nxt[ok]] / t[ok])
    smooth_end = ok & (np.abs(turn_end) <= SMOOTH_TURN)      # the end vertex joins a smooth curve
    turn_end[np.abs(turn_end) > SMOOTH_TURN] = 0.0
    turn_start = np.zeros(len(q1))
    turn_start[nxt[ok]] = turn_end[ok]
    # a chain end has one vertex turning only: use it for both (the curve continues smoothly)
    first = np.ones(len(q1), bool); first[nxt[ok]] = False
    turn_start[first] = turn_end[first]
    turn_end[~ok] = turn_start[~ok]
    return 0.5 * (turn_start + turn_end), nxt, smooth_end


class Panels:
    """Body panels (vertices q1 -> q2, complex y + i z, normal into the fluid) and lid panels on
    the inner waterlines (z = 0)."""

    def __init__(self, q1, q2, normal, lid_q1, lid_q2):
        self.q1, self.q2, self.normal = map(np.asarray, (q1, q2, normal))
        self.lid_q1, self.lid_q2 = np.asarray(lid_q1, complex), np.asarray(lid_q2, complex)
        self.mid = 0.5 * (self.q1 + self.q2)
        self.length = np.abs(self.q2 - self.q1)
        self.nb, self.nl = len(self.q1), len(self.lid_q1)
        self.turning, self._next, self._smooth_end = _smooth_turning(self.q1, self.q2)
        self.all_q1 = np.concatenate([self.q1, self.lid_q1])
        self.all_q2 = np.concatenate([self.q2, self.lid_q2])
        self.field = np.concatenate([self.mid, 0.5 * (self.lid_q1 + self.lid_q2)])
        n = self.normal
        y, z = self.mid.real, self.mid.imag
        # generalised normals for sway, heave, roll about the origin (r x n)_x = y n_z - z n_y
        self.modes = np.stack([n.real, n.imag, y * n.imag - z * n.real])     # (3, nb)
        self._rankine_cache()

    def _rankine_cache(self):
        p, q1, q2 = self.field, self.all_q1, self.all_q2
        pot_r, vel_r = _rankine(p, q1, q2)
        pot_i, vel_i = _rankine(p, np.conj(q1), np.conj(q2))
        nb = self.nb
        n = self.normal
        dn_r = (vel_r[:nb] * n[:, None]).real
        # jump pi (fluid side) + PV self part: 0 on a flat panel, kappa L / 2 on the smooth curve
        # the panels approximate (circular-arc panel); leaving it out is an O(1/n) error
        dn_r[np.arange(nb), np.arange(nb)] = np.pi + 0.5 * self.turning
        dn_i = (vel_i[:nb] * n[:, None]).real
        self.S_plus = pot_r + pot_i         # int (ln r + ln r1) ds, all field points
        self.S_minus = pot_r - pot_i        # int (ln r - ln r1) ds (infinite frequency)
        self.D_plus = dn_r + dn_i           # d/dn at body field points (includes the pi jump)
        # d/dz at lid points from inside the body: a lid source and its image coincide on z = 0,
        # so the self panel gives the jump -2 pi; collinear lid panels give no d/dz
        dz = -(vel_r[nb:] + vel_i[nb:]).imag
        li = np.arange(self.nl)
        dz[li, nb + li] = -2 * np.pi
        self.Dz_lid = dz
        self.D_minus = dn_r - dn_i
        # Gauss points on source panels, for the regular part
        t = 0.5 * (_GL_X + 1)
        d = q2 - q1
        self.gauss_pts = q1[:, None] + d[:, None] * t[None, :]            # (N, 4)
        self.gauss_w = 0.5 * np.abs(d)[:, None] * _GL_W[None, :]           # (N, 4)

    def influence(self, K):
        """Influence matrices of the free-surface Green function at one wavenumber.

        Parameters
        ----------
        K : float, omega^2 / g [1/m]; inf gives G_inf (body rows only).

        Returns
        -------
        S : (M, N) complex array, potential at all field points from all sources.
        D : (M, N) complex array, normal derivative at body points, d/dz from inside at lid points.
        """
        if np.isinf(K):
            return self.S_minus.astype(complex), self.D_minus.astype(complex)[: self.nb]
        S, D = self.influence_many(np.array([K], float))
        return S[0], D[0]

    # elements (frequencies x field points x Gauss points) per vectorised block: bounds memory
    _BLOCK = 400_000

    def _mirror_map(self):
        """Permutation m of the panels (field points = sources) under y -> -y if the panel set is
        mirror symmetric (to 1e-9 of its size; Gauss points, weights and normals included), else
        None. Then G(P_m(i), Q_m(j)) = G(P_i, Q_j) and the normal derivatives agree too (the
        mirrored normals are mirror images), so each influence row m(i) is row i with its columns
        permuted, and only one row of each mirror pair needs the Green function."""
        p = self.field
        tol = 1e-9 * (1 + np.abs(p).max())
        dist = np.abs(-np.conj(p)[:, None] - p[None, :])          # mirror of i against j
        m = np.argmin(dist, axis=1)
        if np.any(dist[np.arange(p.size), m] > tol) or np.any(m[m] != np.arange(p.size)):
            return None
        nb = self.nb
        if np.any((m < nb) != (np.arange(p.size) < nb)):
            return None
        gp, gw = self.gauss_pts, self.gauss_w
        ok = np.allclose(-np.conj(gp), gp[m, ::-1], rtol=0, atol=tol) and \
            np.allclose(gw, gw[m, ::-1], rtol=0, atol=tol) and \
            np.allclose(-np.conj(self.normal), self.normal[m[:nb]], rtol=0, atol=1e-9)
        return m if ok else None

    def influence_many(self, K):
        """:meth:`influence` for several finite wavenumbers at once.

        The Rankine part is frequency independent (cached); the regular part is evaluated for all K
        as one array, in memory-bounded blocks, for one row of each mirror pair of a symmetric section.

        Parameters
        ----------
        K : (n,) array [1/m].

        Returns
        -------
        S, D : (n, M, N) complex arrays.
        """
        K = np.asarray(K, float).reshape(-1)
        if not hasattr(self, "_mirror"):
            self._mirror = self._mirror_map()
        mir = self._mirror
        M = self.field.size
        rows = np.arange(M) if mir is None else np.nonzero(np.arange(M) <= mir)[0]
        p = self.field[rows]
        s = self.gauss_pts
        x = p.real[:, None, None] - s.real[None]
        Y = p.imag[:, None, None] + s.imag[None]
        nbr = int(np.sum(rows < self.nb))              # body rows first, then lid rows
        w0, w1 = self.gauss_w[:, 0], self.gauss_w[:, 1]
        nr = self.normal[rows[:nbr]][None, :, None, None]

        def gauss(v):                           # sum over the 2 Gauss points of each source
            return v[..., 0] * w0 + v[..., 1] * w1
        N = s.shape[0]
        S = np.empty((K.size, M, N), complex)
        D = np.empty((K.size, M, N), complex)
        step = max(1, self._BLOCK // x.size)
        for a in range(0, K.size, step):        # blocks of frequencies, not a loop per frequency
            kb = K[a:a + step, None, None, None]
            g, gx, gY = green_regular(x[None], Y[None], kb)
            Sr = gauss(g)
            Dr = np.empty_like(Sr)
            Dr[:, :nbr] = gauss(gx[:, :nbr] * nr.real + gY[:, :nbr] * nr.imag)
            Dr[:, nbr:] = gauss(gY[:, nbr:])
            blk = slice(a, a + step)
            S[blk, rows] = Sr
            D[blk, rows] = Dr
            if mir is not None:                 # mirrored rows: S[m(i), j] = S[i, m(j)]
                S[blk, mir[rows]] = Sr[:, :, mir]
                D[blk, mir[rows]] = Dr[:, :, mir]
        S += self.S_plus
        D[:, : self.nb] += self.D_plus
        D[:, self.nb:] += self.Dz_lid
        return S, D

    def far_field(self, sigma, K):
        """Outgoing far-field coefficients of phi ~ C exp(Kz) exp(iK|y|).

        Parameters
        ----------
        sigma : (..., N) complex array, source strengths.
        K : float, omega^2 / g [1/m].

        Returns
        -------
        C_plus, C_minus : complex arrays (...), for y -> +inf and y -> -inf.
        """
        s = self.gauss_pts
        base = np.exp(K * s.imag) * self.gauss_w
        n = sigma.shape[-1]
        cp = np.sum(base * np.exp(-1j * K * s.real), axis=-1)[:n]   # (N,)
        cm = np.sum(base * np.exp(1j * K * s.real), axis=-1)[:n]
        return -2j * np.pi * (sigma @ cp), -2j * np.pi * (sigma @ cm)


def solve(panels: Panels, K, rhs_body):
    """Source strengths for Neumann data on the body and the wall condition on the lid.

    Parameters
    ----------
    panels : Panels
    K : float, omega^2 / g [1/m] (inf: infinite frequency).
    rhs_body : (nb, m) array, normal velocities on the body panels.

    Returns
    -------
    sigma : (N, m) complex array; phi : (nb, m) complex array on the body panels;
    factor : (S, D), for :func:`resolve`.
    """
    S, D = panels.influence(K)
    nb = panels.nb
    if np.isinf(K):
        # G_inf vanishes on z = 0, so lid rows would be empty; no irregular frequencies there
        D = D[:, :nb]
        S = S[:, :nb]
    return _solve_lu(panels, S, D, rhs_body)


def solve_many(panels: Panels, K, rhs_body):
    """:func:`solve` for several finite wavenumbers: one batched solve of the stacked systems.

    Parameters
    ----------
    panels : Panels
    K : (n,) array [1/m].
    rhs_body : (nb, m) array.

    Returns
    -------
    sigma : (n, N, m); phi : (n, nb, m); factor : stacked (S, D).
    """
    S, D = panels.influence_many(K)
    return _solve_lu(panels, S, D, rhs_body)


def _solve_lu(panels, S, D, rhs_body):
    rhs = np.zeros(D.shape[:-1] + (rhs_body.shape[-1],), complex)
    rhs[..., : panels.nb, :] = rhs_body                  # lid rows: d phi/dz = 0
    sigma = np.linalg.solve(D, rhs)
    phi = S[..., : panels.nb, :] @ sigma
    return sigma, phi, (S, D)


def resolve(panels, factor, rhs_body):
    """More right-hand sides with a factorisation from :func:`solve` or :func:`solve_many`.

    Parameters
    ----------
    panels : Panels
    factor : (S, D), one frequency's or the stacked one.
    rhs_body : (nb, m) or (n, nb, m) array.

    Returns
    -------
    sigma, phi, factor : as :func:`solve` / :func:`solve_many`.
    """
    S, D = factor
    return _solve_lu(panels, S, D, rhs_body)
