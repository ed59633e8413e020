"""Encounter frequency and the spectrum seen from a ship with speed (Goodrich, 1963 notes).

omega_e = omega - k(omega) U cos(beta) (beta: direction of travel, 0 following, pi head); the
encounter spectrum conserves energy over the up to three wave frequencies of one apparent
frequency in following seas. See docs/theory/waves.md.
"""
from __future__ import annotations

import numpy as np
from scipy import optimize

from mjship.conventions import G
from mjship.waves.dispersion import check_depth, group_velocity, wavenumber


def encounter_frequency(omega, U, beta, depth=np.inf, g=G):
    """Encounter frequency omega_e = omega - k(omega) U cos(beta).

    Parameters
    ----------
    omega : float or array_like
        Wave frequency [rad/s], >= 0.
    U : float
        Ship speed along +x (earth frame, x along the mean course) [m/s].
    beta : float
        Wave direction of travel [rad]: 0 towards +x (following seas), pi head seas.
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray
        omega_e [rad/s], signed (negative when the ship overtakes the waves); take abs for the
        apparent frequency.
    """
    omega = np.asarray(omega, dtype=float)
    return omega - wavenumber(omega, depth, g) * U * np.cos(beta)


def _ucos(U, beta):
    """U cos(beta), with the rounding of cos(pi/2) = 6e-17 taken as beam seas."""
    c = np.cos(beta)
    return float(U * c) if abs(c) > 1e-12 else 0.0


def _branches(U, beta, depth, g):
    """Monotonic branches [(lo, hi), ...] of omega_e(omega) on omega in (0, inf)."""
    uc = _ucos(U, beta)
    h = check_depth(depth)
    if uc <= 0:
        return [(0.0, np.inf)]
    cg0 = np.sqrt(g * h) if np.isfinite(h) else np.inf
    if uc >= cg0:  # faster than the shallow-water wave speed: omega_e decreases throughout
        return [(0.0, np.inf)]
    if not np.isfinite(h):
        w1 = g / (2 * uc)
    else:
        w1 = optimize.brentq(lambda w: float(group_velocity(w, h, g)) - uc, 1e-12,
                             g / (2 * uc) * 4 + 10, xtol=1e-15, rtol=1e-15, maxiter=500)
    return [(0.0, w1), (w1, np.inf)]


def _invert(fun, target, lo, hi, increasing):
    """Vectorised bisection for fun(w) = target on [lo, hi] (fun monotonic there)."""
    a = np.full_like(target, lo)
    b = np.full_like(target, hi)
    for _ in range(200):
        m = 0.5 * (a + b)
        f = fun(m) - target
        up = f < 0 if increasing else f > 0
        a = np.where(up, m, a)
        b = np.where(up, b, m)
        if np.all(b - a <= 4e-16 * np.maximum(np.abs(b), 1e-300)):
            break
    return 0.5 * (a + b)


def encounter_roots(omega_e, U, beta, depth=np.inf, g=G):
    """Wave frequencies seen at a given encounter frequency.

    Solves |omega_e(omega_i)| = omega_e: one root in head and beam seas, up to three in
    following and quartering seas (two below the turning point, one where the ship overtakes
    the waves).

    Parameters
    ----------
    omega_e : float or array_like
        Apparent encounter frequency [rad/s], >= 0.
    U : float
        Ship speed along +x (earth frame, x along the mean course) [m/s].
    beta : float
        Wave direction of travel [rad]: 0 towards +x (following seas), pi head seas.
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray, shape (n, 3)
        Roots omega_i [rad/s] for the n values of ``omega_e``; NaN where a root is absent.
    """
    we = np.atleast_1d(np.asarray(omega_e, dtype=float))
    fe = lambda w: encounter_frequency(w, U, beta, depth, g)
    out = np.full((we.size, 3), np.nan)
    br = _branches(U, beta, depth, g)
    uc = _ucos(U, beta)
    if len(br) == 1:
        # monotonic: omega_e grows (head seas) or falls to -inf (faster than all waves)
        inc = uc <= 0
        hi = _upper(fe, np.max(we) if inc else -np.max(we), inc)
        out[:, 0] = _invert(fe, we if inc else -we, 0.0, hi, inc)
        return out
    w1 = br[0][1]
    we_max = float(fe(w1))
    # the zero crossing omega_c: phase speed = U cos beta
    wc = optimize.brentq(lambda w: float(fe(w)), w1, 64 * w1 + 10, xtol=1e-15, rtol=1e-15)
    ok = we <= we_max
    if np.any(ok):
        out[ok, 0] = _invert(fe, we[ok], 0.0, w1, True)
        out[ok, 1] = _invert(fe, we[ok], w1, wc, False)
    hi = _upper(fe, -np.max(we), False, start=wc)
    out[:, 2] = _invert(fe, -we, wc, hi, False)
    return out


def _upper(fe, target, increasing, start=1.0):
    hi = max(start, 1.0) * 2
    for _ in range(200):
        f = float(fe(hi))
        if (f >= target) if increasing else (f <= target):
            return hi
        hi *= 2
    return hi


def encounter_spectrum(omega_e, spectrum, U, beta, depth=np.inf, g=G):
    """Encounter spectrum S_e(omega_e) of a long-crested sea.

    Sums S(omega_i) / |1 - U cos(beta) / c_g(omega_i)| over the (up to three) roots of
    :func:`encounter_roots`, so that the variance is conserved; the density is infinite
    exactly at the turning frequency.

    Parameters
    ----------
    omega_e : float or array_like
        Apparent encounter frequency [rad/s], >= 0.
    spectrum : callable
        One-sided wave spectrum S(omega) [m^2 s/rad] taking an array of omega [rad/s].
    U : float
        Ship speed along +x (earth frame, x along the mean course) [m/s].
    beta : float
        Wave direction of travel [rad]: 0 towards +x (following seas), pi head seas.
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray
        S_e [m^2 s/rad] on ``omega_e`` (1-D).
    """
    we = np.atleast_1d(np.asarray(omega_e, dtype=float))
    roots = encounter_roots(we, U, beta, depth, g)
    valid = np.isfinite(roots)
    r = np.where(valid, roots, 1.0)
    jac = np.abs(1.0 - _ucos(U, beta) / group_velocity(r, depth, g))
    with np.errstate(divide="ignore"):
        dens = np.where(valid, spectrum(r.ravel()).reshape(r.shape) / jac, 0.0)
    return dens.sum(axis=1)


def encounter_spectrum_directional(omega_e, spectrum, spreading, U, beta0, depth=np.inf, g=G,
                                   n_directions=181):
    """Encounter spectrum of a short-crested sea.

    S_e(omega_e) = integral D(theta) S_e(omega_e; beta0 + theta) d theta, trapezoid rule over
    the spreading's support with D renormalised to unit integral.

    Parameters
    ----------
    omega_e : float or array_like
        Apparent encounter frequency [rad/s], >= 0.
    spectrum : callable
        One-sided wave spectrum S(omega) [m^2 s/rad].
    spreading : Spreading
        Directional spreading D(theta) [1/rad] with ``half_width`` [rad].
    U : float
        Ship speed along +x [m/s].
    beta0 : float
        Mean wave direction of travel [rad] (0 following, pi head seas).
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].
    n_directions : int, optional
        Number of directions in the quadrature.

    Returns
    -------
    ndarray
        S_e [m^2 s/rad] on ``omega_e``.
    """
    th = np.linspace(-spreading.half_width, spreading.half_width, n_directions)
    w = spreading(th)
    w = w / np.trapezoid(w, th)
    parts = np.array([encounter_spectrum(omega_e, spectrum, U, beta0 + t, depth, g) for t in th])
    return np.trapezoid(parts * w[:, None], th, axis=0)


def turning_point(U, beta, depth=np.inf, g=G):
    """Turning point of omega_e(omega), where d omega_e / d omega = 0 (c_g = U cos beta).

    Parameters
    ----------
    U : float
        Ship speed along +x (earth frame, x along the mean course) [m/s].
    beta : float
        Wave direction of travel [rad]: 0 towards +x (following seas), pi head seas.
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    tuple of float or None
        (omega, omega_e) [rad/s] in following or quartering seas with U cos(beta) below the
        shallow-water wave speed; None otherwise (omega_e monotonic).
    """
    br = _branches(U, beta, depth, g)
    if len(br) == 1:
        return None
    w1 = br[0][1]
    return w1, float(encounter_frequency(w1, U, beta, depth, g))


def _panels(a, b, n_panels, order=8):
    """Nodes and weights of composite Gauss-Legendre on [a, b]: spectra have a kink at the
    JONSWAP peak (sigma switches), so many low-order panels beat one high-order rule."""
    x, q = np.polynomial.legendre.leggauss(order)
    e = np.linspace(a, b, n_panels + 1)
    lo, hi = e[:-1, None], e[1:, None]
    return (0.5 * (hi - lo) * x + 0.5 * (hi + lo)).ravel(), (0.5 * (hi - lo) * q).ravel()


def encounter_variance(spectrum, U, beta, depth=np.inf, g=G, n_panels=400):
    """Variance of the encounter spectrum, integral of S_e over omega_e >= 0.

    Composite Gauss-Legendre quadrature. Below the turning frequency w_t the density has a
    1/sqrt(w_t - omega_e) singularity: the substitution omega_e = w_t (1 - s^2) makes the
    integrand smooth there; above it panels cover [w_t, w_t + 20] rad/s and
    omega_e = w_t + 20 + s / (1 - s) maps the rest onto [0, 1). Equals m0 of the wave
    spectrum up to quadrature error.

    Parameters
    ----------
    spectrum : callable
        One-sided wave spectrum S(omega) [m^2 s/rad].
    U : float
        Ship speed along +x (earth frame, x along the mean course) [m/s].
    beta : float
        Wave direction of travel [rad]: 0 towards +x (following seas), pi head seas.
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].
    n_panels : int, optional
        Number of 8-point panels on each finite range.

    Returns
    -------
    float
        Variance [m^2].
    """
    tp = turning_point(U, beta, depth, g)
    total = 0.0
    wt = 0.0
    if tp is not None:
        wt = tp[1]
        s, q = _panels(0.0, 1.0, n_panels)
        total += np.sum(q * encounter_spectrum(wt * (1 - s * s), spectrum, U, beta, depth, g)
                        * 2 * wt * s)
    we, q = _panels(wt, wt + 20.0, n_panels)
    total += np.sum(q * encounter_spectrum(we, spectrum, U, beta, depth, g))
    s, q = _panels(0.0, 1.0, 50)
    we = wt + 20.0 + s / (1 - s)
    total += np.sum(q * encounter_spectrum(we, spectrum, U, beta, depth, g) / (1 - s) ** 2)
    return float(total)
