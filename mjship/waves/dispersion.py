"""Linear (Airy) dispersion relation omega^2 = g k tanh(k h), solved for k to machine precision.

Deep water (h = inf) gives k = omega^2 / g; the shallow limit is k = omega / sqrt(g h).
The finite-depth root starts from the explicit approximation of Fenton & McKee (1990, Coastal
Eng. 14, 499-513: k h ~ k0 h coth((k0 h)^(3/4))^(2/3), error below 1.5 %), then takes Newton steps
on f(k) = omega^2 - g k tanh(k h), whose convergence is quadratic from that start.
"""
from __future__ import annotations

import numpy as np

from mjship.conventions import G
from mjship.errors import InputError


def check_depth(depth, field="depth"):
    """Validate a water depth.

    Parameters
    ----------
    depth : float, str or None
        Depth [m] > 0; None, inf, "inf", "infinite" or "deep" for deep water.
    field : str, optional
        Field name for the error message.

    Returns
    -------
    float
        Depth [m], inf for deep water.

    Raises
    ------
    InputError
        For depth <= 0, NaN or a non-number.
    """
    if depth is None:
        return np.inf
    if isinstance(depth, str) and depth.strip().lower() in ("inf", "infinite", "deep"):
        return np.inf
    try:
        h = float(depth)
    except (TypeError, ValueError):
        raise InputError("water depth must be a positive number or 'inf'", field=field, value=depth)
    if not h > 0:  # also catches NaN
        raise InputError("water depth must be positive", field=field, value=depth)
    return h


def wavenumber(omega, depth=np.inf, g=G):
    """Wavenumber of Airy waves from omega^2 = g k tanh(k h).

    The residual |omega^2 - g k tanh(kh)| / omega^2 is at the level of double-precision
    rounding (tested).

    Parameters
    ----------
    omega : float or array_like
        Angular frequency [rad/s], finite and >= 0 (k(0) = 0).
    depth : float, optional
        Water depth [m]; inf for deep water (k = omega^2 / g).
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    float or ndarray
        k [rad/m], the shape of ``omega``.
    """
    h = check_depth(depth)
    w = np.asarray(omega, dtype=float)
    if np.any(w < 0) or np.any(~np.isfinite(w)):
        raise InputError("wave frequencies must be finite and >= 0", field="omega",
                         value=w[(w < 0) | ~np.isfinite(w)].ravel()[:3].tolist())
    k0 = w * w / g
    if not np.isfinite(h):
        return k0
    x0 = k0 * h
    with np.errstate(divide="ignore", invalid="ignore"):
        kh = np.where(x0 > 0, x0 / np.tanh(x0 ** 0.75) ** (2.0 / 3.0), 0.0)
        for _ in range(6):  # quadratic convergence: 1.5 % -> 1e-16 in <= 4 steps
            t = np.tanh(kh)
            f = kh * t - x0
            df = t + kh * (1.0 - t * t)
            kh = np.where(df > 0, kh - f / df, kh)
    return kh / h


def omega_from_k(k, depth=np.inf, g=G):
    """Angular frequency of Airy waves of a given wavenumber, omega = sqrt(g k tanh(k h)).

    Parameters
    ----------
    k : float or array_like
        Wavenumber [rad/m], >= 0.
    depth : float, optional
        Water depth [m]; inf for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    float or ndarray
        omega [rad/s].
    """
    h = check_depth(depth)
    k = np.asarray(k, dtype=float)
    return np.sqrt(g * k * (np.tanh(k * h) if np.isfinite(h) else 1.0))


def phase_velocity(omega, depth=np.inf, g=G):
    """Phase velocity c = omega / k; the shallow-water limit sqrt(g h) at omega = 0.

    Parameters
    ----------
    omega : float or array_like
        Angular frequency [rad/s], >= 0.
    depth : float, optional
        Water depth [m]; inf for deep water (c = g / omega, inf at omega = 0).
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray
        c [m/s].
    """
    h = check_depth(depth)
    w = np.asarray(omega, dtype=float)
    k = wavenumber(w, h, g)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = w / k
    limit = np.sqrt(g * h) if np.isfinite(h) else np.inf
    return np.where(k > 0, c, limit)


def group_velocity(omega, depth=np.inf, g=G):
    """Group velocity c_g = d omega / d k = c/2 (1 + 2 k h / sinh(2 k h)).

    Parameters
    ----------
    omega : float or array_like
        Angular frequency [rad/s], >= 0.
    depth : float, optional
        Water depth [m]; inf for deep water (c_g = g / (2 omega)).
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray
        c_g [m/s].
    """
    h = check_depth(depth)
    w = np.asarray(omega, dtype=float)
    c = phase_velocity(w, h, g)
    if not np.isfinite(h):
        return 0.5 * c
    kh = wavenumber(w, h, g) * h
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        n = 0.5 * (1.0 + np.where(kh > 1e-8, 2 * kh / np.sinh(2 * kh), 1.0))
    return n * c
