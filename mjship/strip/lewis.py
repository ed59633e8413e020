"""Lewis two-parameter conformal mapping of ship sections, with DYNING's validity clamping.

Offers :func:`lewis_coefficients`, :func:`lewis_contour`, :func:`lewis_map` and
:func:`sigma_limits`. y to port, z up, z = 0 the waterline; theta = 0 keel, +pi/2 port
waterline. Lewis (1929) in Journee's (1992) notation with the limits of Vredeveldt & Journee
(1993, sect. 2.1 and 3.3). See docs/theory/strip_theory.md.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError

H0_MIN, H0_MAX = 0.01, 100.0   # Vredeveldt & Journee 1993: B/2 > 0.01 T and T > 0.01 B/2
SIGMA_MAX = 0.999              # Vredeveldt & Journee 1993 sect. 3.3 numerical restriction


def sigma_limits(h0):
    """Journee's (1992) bounds of the area coefficient sigma for half-beam/draft h0.

    Parameters
    ----------
    h0 : float or array, H0 = B / (2 T).

    Returns
    -------
    lower, upper : arrays like h0.
    """
    h0 = np.asarray(h0, dtype=float)
    lower = np.where(h0 <= 1.0, 3 * np.pi / 32 * (2 - h0), 3 * np.pi / 32 * (2 - 1 / h0))
    upper = np.pi / 32 * (10 + h0 + 1 / h0)
    return lower, upper


def lewis_coefficients(beam, draft, area_coefficient):
    """Lewis coefficients of sections of waterline beam B, draft T and area coefficient sigma.

    Parameters
    ----------
    beam, draft : float or array [m].
    area_coefficient : float or array, sigma = A / (B T); arrays broadcast.

    Returns
    -------
    a1, a3 : float or array, Lewis coefficients.
    M_s : float or array, scale factor [m].
    clamped : bool or array, True where H0 or sigma had to be moved into DYNING's valid range
        (then a1, a3 describe the clamped form, which keeps B, and keeps T unless H0 was
        clamped).
    """
    beam = np.asarray(beam, dtype=float)
    draft = np.asarray(draft, dtype=float)
    sigma = np.asarray(area_coefficient, dtype=float)
    for name, v in (("beam", beam), ("draft", draft), ("area_coefficient", sigma)):
        bad = ~np.isfinite(v) | (v <= 0)
        if np.any(bad):
            raise InputError("must be positive and finite", field=name, value=np.asarray(v)[bad].ravel()[0].item())
    beam, draft, sigma = np.broadcast_arrays(beam, draft, sigma)
    h0_raw = beam / (2 * draft)
    h0 = np.clip(h0_raw, H0_MIN, H0_MAX)
    lo, hi = sigma_limits(h0)
    s = np.clip(sigma, lo, np.minimum(hi, SIGMA_MAX))
    clamped = (h0 != h0_raw) | (s != sigma)
    k = (h0 - 1) / (h0 + 1)
    c1 = 3 + 4 * s / np.pi + (1 - 4 * s / np.pi) * k ** 2
    a3 = (-c1 + 3 + np.sqrt(9 - 2 * c1)) / c1
    a1 = k * (a3 + 1)
    ms = beam / (2 * (1 + a1 + a3))
    if ms.ndim == 0:
        return float(a1), float(a3), float(ms), bool(clamped)
    return a1, a3, ms, clamped


def lewis_contour(beam, draft, area_coefficient, n=65, closed=False):
    """Wetted contour of the Lewis form of one section.

    Points run from the starboard waterline (y = -B/2, z = 0) through the keel to the port
    waterline, theta = -pi/2 .. pi/2, with the clamped coefficients of :func:`lewis_coefficients`.

    Parameters
    ----------
    beam, draft : float [m]; area_coefficient : float.
    n : int, number of points (>= 3).
    closed : bool, append the starboard point again (the waterline lid closes the polygon, the
        form used for ``solve_section`` contours).

    Returns
    -------
    y, z : (n,) arrays [m] (n + 1 with ``closed``).
    """
    a1, a3, ms, _ = lewis_coefficients(beam, draft, area_coefficient)
    if np.ndim(a1):
        raise InputError("lewis_contour takes one section (scalars)", field="beam", value=np.shape(a1))
    if int(n) < 3:
        raise InputError("need at least 3 points", field="n", value=n)
    y, z = lewis_map(a1, a3, ms, np.linspace(-np.pi / 2, np.pi / 2, int(n)))
    z[[0, -1]] = 0.0  # exact waterline ends (round-off)
    if closed:
        y, z = np.append(y, y[0]), np.append(z, z[0])
    return y, z


def lewis_map(a1, a3, ms, theta):
    """Points of the Lewis contour at parameter theta (0 = keel, +pi/2 = port waterline).

    Parameters
    ----------
    a1, a3 : float, Lewis coefficients; ms : float, scale factor [m].
    theta : float or array [rad].

    Returns
    -------
    y, z : arrays like theta [m].
    """
    theta = np.asarray(theta, dtype=float)
    y = ms * ((1 + a1) * np.sin(theta) - a3 * np.sin(3 * theta))
    z = -ms * ((1 - a1) * np.cos(theta) + a3 * np.cos(3 * theta))
    return y, z
