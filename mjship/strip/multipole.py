"""Ursell-Tasai multipole method for Lewis-form sections in deep water (heave, sway, roll).

Offers :func:`solve_lewis`: added mass, damping and radiation potentials per unit length of a
Lewis form, DOFs [sway +y, heave +z, roll about +x] about the waterline centre, time factor
exp(-i omega t). Ursell (1949) and Tasai (1959/1961), built in the Lewis-form mapped plane
(Vredeveldt & Journee 1993, ch. 3). See docs/theory/strip_theory.md.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError
from mjship.strip.closefit import exp_e1

_NQ = 96  # Gauss points on the half contour


def _source_terms(y, z, K):
    """Free-surface source at the origin G = -2 F(y, z) - 2 pi i exp(Kz) cos(Ky) (y > 0) and its
    horizontal derivative D = dG/dy, with their gradients (d/dy, d/dz)."""
    W = z + 1j * y                 # y > 0
    KW = K * W
    f = exp_e1(KW)
    f1 = K * f - 1 / W             # df/dW
    f2 = K * f1 + 1 / W ** 2
    e = np.exp(K * z)
    c, s = np.cos(K * y), np.sin(K * y)
    rad = 2j * np.pi * e
    G = -2 * (f.real - np.pi * e * s) - rad * c
    Gy = -2 * ((1j * f1).real - K * np.pi * e * c) + rad * K * s
    Gz = -2 * (f1.real - K * np.pi * e * s) - rad * K * c
    D = Gy
    Dy = -2 * ((-f2).real + K * K * np.pi * e * s) + rad * K * K * c
    Dz = -2 * ((1j * f2).real - K * K * np.pi * e * c) + rad * K * K * s
    return (G, Gy, Gz), (D, Dy, Dz)


def _multipole_parts(zeta, Xp, nX, a1, a3, orders, infinite):
    """Real multipole columns split by their dependence on K (M = 1 units):
    phi_n = Re w_n = P0 + K P1 and d phi_n/dn = Re[(dw_n/dX) n] = N0 + K N1, shapes (q, len(orders)).
    w_n = zeta^-n + i K P_n with dP_n/dzeta = X' zeta^-n; at infinite frequency w_n = i zeta^-n."""
    n = np.asarray(orders, float)[None, :]
    zt = zeta[:, None]
    nn = (nX / Xp)[:, None]
    if infinite:
        w, dw = 1j * zt ** -n, -1j * n * zt ** (-n - 1)
        return w.real, np.zeros_like(w.real), (dw * nn).real, np.zeros_like(w.real)
    P = -zt ** (1 - n) / (n - 1) + a1 * zt ** (-n - 1) / (n + 1) + 3 * a3 * zt ** (-n - 3) / (n + 3)
    Q = zt ** -n
    dQ = -n * zt ** (-n - 1)
    # Re(i K P) = -K Im P;  d(i K P)/dX = i K Q (since P' = X' Q), so Re(i K Q n) = -K Im(Q n)
    return Q.real, -P.imag, (dQ * nn).real, -(Q * nX[:, None]).imag


def _half_contour(a1, a3, theta):
    """Points X, mapped derivative X' and unit normal (into the fluid) on |zeta| = 1, M = 1."""
    zeta = np.exp(1j * theta)
    X = zeta + a1 / zeta + a3 / zeta ** 3
    Xp = 1 - a1 / zeta ** 2 - 3 * a3 / zeta ** 4
    nX = Xp * zeta / np.abs(Xp)
    return zeta, X, Xp, nX


def solve_lewis(a1, a3, ms, omega, rho=1025.0, g=9.81, n_terms=16, theta_eval=None):
    """Added mass and damping per unit length of a Lewis form at frequencies omega.

    Parameters
    ----------
    a1, a3 : float, Lewis coefficients; ms : float, scale factor M_s [m]
        (:func:`mjship.strip.lewis.lewis_coefficients`).
    omega : (n,) array, frequencies [rad/s].
    rho : float [kg/m^3]; g : float [m/s^2].
    n_terms : int, multipoles per symmetry class.
    theta_eval : (p,) array or None, Lewis parameters (0 = keel, +pi/2 port waterline,
        negative = starboard) where the radiation potentials per unit velocity are wanted
        (for exciting forces by Haskind relations).

    Returns
    -------
    added_mass : (n, 3, 3) array; damping : (n, 3, 3) array; a_inf : (3, 3) array
        DOFs [sway +y, heave +z, roll about +x through the waterline centre], per unit length.
    phi : (n, 3, p) complex array or None, potentials at ``theta_eval``.
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    if np.any(~np.isfinite(omega)) or np.any(omega <= 0):
        raise InputError("frequencies must be positive and finite", field="omega", value=omega.tolist())
    if ms <= 0 or abs(a3) >= 1:
        raise InputError("not a Lewis form", field="lewis", value=(a1, a3, ms))
    xg, wg = np.polynomial.legendre.leggauss(_NQ)
    theta = 0.25 * np.pi * (xg + 1)          # (0, pi/2): port half, waterline at 0, keel at pi/2
    zeta, X, Xp, nX = _half_contour(a1, a3, theta)
    ds = np.abs(Xp) * 0.25 * np.pi * wg      # arc length weights (M = 1)
    y, z = X.real, -X.imag
    ny, nz = nX.real, -nX.imag
    geom = {"a1": a1, "a3": a3, "zeta": zeta, "Xp": Xp, "nX": nX, "y": y, "z": z, "ny": ny,
            "nz": nz, "modes": np.stack([ny, nz, y * nz - z * ny]), "sw": np.sqrt(ds), "ds": ds}

    ev = None
    if theta_eval is not None:
        te = np.asarray(theta_eval, float)
        side = np.where(te >= 0, 1.0, -1.0)
        zeta_e, Xe, Xpe, nXe = _half_contour(a1, a3, 0.5 * np.pi - np.abs(te))
        ev = (zeta_e, Xe.real, -Xe.imag, side, Xpe, nXe)

    Kt = omega ** 2 / g * ms                  # K M: the frequency parameter in M = 1 units
    out = _fit_multipoles(geom, Kt, False, n_terms, ev)
    F = _contour_forces(geom, out)
    A = -rho * F.real
    B = -rho * omega[:, None, None] * F.imag
    phis = None
    if ev is not None:
        side = ev[3]
        phis = np.zeros((len(omega), 3, len(side)), complex)
        phis[:, 1] = out["heave"]["eval"][..., 0]
        phis[:, 0] = out["anti"]["eval"][..., 0] * side
        phis[:, 2] = out["anti"]["eval"][..., 1] * side
    a_inf = -rho * _contour_forces(geom, _fit_multipoles(geom, np.array([1.0]), True,
                                                         n_terms))[0].real
    # back to physical size: phi ~ M (unit velocity), forces ~ M^2, moments M^3, roll-roll M^4
    powers = np.array([[2, 2, 3], [2, 2, 3], [3, 3, 4]])
    scale = ms ** powers
    return A * scale, B * scale, a_inf * scale, (phis * np.array([ms, ms, ms ** 2])[None, :, None]
                                                  if phis is not None else None)


def _fit_multipoles(geom, K, infinite, n_terms, pts=None):
    """Heave and antisymmetric (sway, roll) potentials for all K (array) at once: weighted
    least squares by batched QR on the Gauss points of ``geom`` (M = 1 units). Returns per kind
    (coefficients (nK, m, r), phi on the Gauss points (nK, q, r)) and, with pts, phi there."""
    zeta, Xp, nX, a1, a3 = geom["zeta"], geom["Xp"], geom["nX"], geom["a1"], geom["a3"]
    y, z, ny, nz, modes, sw = (geom[k] for k in ("y", "z", "ny", "nz", "modes", "sw"))
    K = np.atleast_1d(K)
    out = {}
    for kind, orders in (("heave", 2 * np.arange(1, n_terms + 1)),
                         ("anti", 2 * np.arange(1, n_terms + 1) + 1)):
        if infinite:
            orders = orders - 1
        P0, P1, N0, N1 = _multipole_parts(zeta, Xp, nX, a1, a3, orders, infinite)
        Kc = K[:, None, None]
        cols_dn = (N0 + Kc * N1).astype(complex)                  # (nK, q, m)
        cols_phi = (P0 + Kc * P1).astype(complex)
        if not infinite:
            (G, Gy, Gz), (D, Dy, Dz) = _source_terms(y[None], z[None], K[:, None])
            if kind == "heave":
                s_phi, s_dn = G, Gy * ny + Gz * nz
            else:
                s_phi, s_dn = D, Dy * ny + Dz * nz
            cols_dn = np.concatenate([s_dn[..., None], cols_dn], axis=2)
            cols_phi = np.concatenate([s_phi[..., None], cols_phi], axis=2)
        rhs = (modes[[1]] if kind == "heave" else modes[[0, 2]]).T * sw[:, None]   # (q, r)
        Aw = cols_dn * sw[None, :, None]
        scale = np.linalg.norm(Aw, axis=1, keepdims=True)
        Qm, R = np.linalg.qr(Aw / scale)
        coef = np.linalg.solve(R, np.conj(np.swapaxes(Qm, 1, 2)) @ rhs) / np.swapaxes(scale, 1, 2)
        res = {"orders": orders, "coef": coef, "phi": cols_phi @ coef}
        if pts is not None:
            zeta_e, ye, ze, side, Xpe, nXe = pts
            E0, E1, _, _ = _multipole_parts(zeta_e, Xpe, nXe, a1, a3, orders, infinite)
            ecol = (E0 + Kc * E1).astype(complex)
            if not infinite:
                (Ge, *_), (De, *_) = _source_terms(ye[None], ze[None], K[:, None])
                ecol = np.concatenate([(Ge if kind == "heave" else De)[..., None], ecol], axis=2)
            res["eval"] = ecol @ coef
        out[kind] = res
    return out


def _contour_forces(geom, out):
    """F[i, k, j] = int phi_j n_k ds over the whole contour (twice the port half)."""
    phi = np.zeros((len(out["heave"]["phi"]), 3, _NQ), complex)
    phi[:, 1] = out["heave"]["phi"][..., 0]
    phi[:, 0], phi[:, 2] = out["anti"]["phi"][..., 0], out["anti"]["phi"][..., 1]
    F = 2 * np.einsum("kq,ijq->ikj", geom["modes"] * geom["ds"], phi)
    F[:, 1, [0, 2]] = 0.0                    # symmetry: no heave-sway/roll coupling
    F[:, [0, 2], 1] = 0.0
    return F
