"""Short-term statistics of a zero-mean, stationary Gaussian response from its spectrum.

Spectral moments and periods, Rayleigh amplitude statistics (Lee 1976 eqs 14-17), extremes
(Longuet-Higgins 1952; Ochi 1973, Lee eq. 20) and slamming rates (Lee eq. 18, Ochi 1964).
See docs/theory/waves.md.
"""
from __future__ import annotations

import numpy as np
from scipy import special

from mjship.errors import InputError

AMPLITUDE_COEFFICIENTS = {"average": 1.253, "significant": 2.0, "one_tenth": 2.546}  # Lee eq 17
EULER_GAMMA = 0.5772156649015329


def _pos(v, field):
    x = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(x)) or np.any(x <= 0):
        raise InputError("must be positive and finite", field=field, value=v)
    return x


def moments(omega, S, orders=(0, 1, 2, 4)):
    """Spectral moments of a tabulated one-sided spectrum (trapezoid rule on the given grid).

    Parameters
    ----------
    omega : array_like, shape (n,)
        Frequencies [rad/s], strictly increasing, n >= 2.
    S : array_like, shape (..., n)
        One-sided spectral density [unit^2 s/rad] on ``omega`` (leading axes are batched).
    orders : sequence of int, optional
        Moment orders to compute.

    Returns
    -------
    dict
        {n: m_n} [unit^2 (rad/s)^n], each a float or an array of the leading shape of ``S``.
    """
    w = np.asarray(omega, dtype=float)
    s = np.asarray(S, dtype=float)
    if w.ndim != 1 or w.shape != s.shape[-1:] or w.size < 2:
        raise InputError("omega and S must be 1-D of equal length >= 2", field="omega",
                         value=w.shape)
    if np.any(np.diff(w) <= 0):
        raise InputError("omega must increase strictly", field="omega", value="not monotonic")
    return {n: np.trapezoid(w ** n * s, w, axis=-1) for n in orders}


def periods(m):
    """Characteristic periods and bandwidth from spectral moments.

    T1 = 2 pi m0/m1, Tz = 2 pi sqrt(m0/m2), Tc = 2 pi sqrt(m2/m4) (mean crest period) and
    epsilon = sqrt(1 - m2^2 / (m0 m4)) (Cartwright & Longuet-Higgins 1956).

    Parameters
    ----------
    m : dict
        {n: m_n} as from :func:`moments`; missing orders give NaN.

    Returns
    -------
    dict
        ``t1``, ``tz``, ``tc`` [s] and ``epsilon`` [-].
    """
    m0, m1, m2, m4 = (m.get(k, np.nan) for k in (0, 1, 2, 4))
    with np.errstate(divide="ignore", invalid="ignore"):
        return {"t1": 2 * np.pi * m0 / m1, "tz": 2 * np.pi * np.sqrt(m0 / m2),
                "tc": 2 * np.pi * np.sqrt(m2 / m4),
                "epsilon": np.sqrt(np.clip(1 - m2 ** 2 / (m0 * m4), 0, 1))}


def peak_period(omega, S):
    """Peak period Tp = 2 pi / omega at the maximum of S on the grid.

    Parameters
    ----------
    omega : array_like
        Frequencies [rad/s].
    S : array_like
        Spectral density on ``omega``.

    Returns
    -------
    float
        Tp [s].
    """
    w = np.asarray(omega, dtype=float)
    return 2 * np.pi / w[np.argmax(np.asarray(S))]


def amplitude(m0, kind="significant"):
    """Rayleigh amplitude statistic C sqrt(m0) (Lee 1976 eq. 17).

    Parameters
    ----------
    m0 : float or array_like
        Response variance [unit^2], > 0.
    kind : {"average", "significant", "one_tenth"}
        C = 1.253, 2.0 or 2.546: the mean amplitude, the mean of the highest third, the mean of
        the highest tenth.

    Returns
    -------
    float or ndarray
        Amplitude [unit] (single amplitude; double it for a height).
    """
    if kind not in AMPLITUDE_COEFFICIENTS:
        raise InputError(f"kind must be one of {list(AMPLITUDE_COEFFICIENTS)}", field="kind",
                         value=kind)
    return AMPLITUDE_COEFFICIENTS[kind] * np.sqrt(_pos(m0, "m0"))


def rayleigh_mean_of_highest(fraction):
    """Mean of the highest ``fraction`` of Rayleigh amplitudes, in units of sqrt(m0).

    a_q + sqrt(pi/2) erfc(a_q / sqrt 2) / q with a_q = sqrt(2 ln(1/q)).

    Parameters
    ----------
    fraction : float
        q in (0, 1]; 1 gives the mean amplitude sqrt(pi/2), 1/3 the significant one (~2.0).

    Returns
    -------
    float
        Mean amplitude / sqrt(m0) [-].
    """
    q = float(fraction)
    if not 0 < q <= 1:
        raise InputError("fraction must lie in (0, 1]", field="fraction", value=fraction)
    aq = np.sqrt(2 * np.log(1 / q))
    return aq + np.sqrt(np.pi / 2) * special.erfc(aq / np.sqrt(2)) / q


def n_cycles(duration, m0, m2):
    """Number of zero up-crossings in a duration: duration / Tz.

    Parameters
    ----------
    duration : float
        Exposure time [s].
    m0, m2 : float
        Spectral moments [unit^2], [unit^2 rad^2/s^2].

    Returns
    -------
    float
        Expected number of cycles [-].
    """
    return float(duration) / (2 * np.pi * np.sqrt(m0 / m2))


def most_probable_extreme(m0, n):
    """Most probable largest amplitude in n cycles, sqrt(2 m0 ln n) (large-n mode).

    Parameters
    ----------
    m0 : float or array_like
        Response variance [unit^2].
    n : float or array_like
        Number of cycles, > 0.

    Returns
    -------
    float or ndarray
        Amplitude [unit].
    """
    n = _pos(n, "n_cycles")
    return np.sqrt(2 * _pos(m0, "m0") * np.log(n))


def expected_extreme(m0, n):
    """Expected largest amplitude in n cycles (Longuet-Higgins 1952).

    sqrt(2 m0) (sqrt(ln n) + gamma_E / (2 sqrt(ln n))), gamma_E the Euler constant.

    Parameters
    ----------
    m0 : float or array_like
        Response variance [unit^2].
    n : float or array_like
        Number of cycles, > 0.

    Returns
    -------
    float or ndarray
        Amplitude [unit].
    """
    ln = np.log(_pos(n, "n_cycles"))
    return np.sqrt(2 * _pos(m0, "m0")) * (np.sqrt(ln) + 0.5 * EULER_GAMMA / np.sqrt(ln))


def extreme_exceedance(level, m0, n):
    """Probability that the largest of n independent Rayleigh amplitudes exceeds a level.

    P = 1 - (1 - exp(-a^2 / (2 m0)))^n.

    Parameters
    ----------
    level : float or array_like
        Amplitude a [unit].
    m0 : float
        Response variance [unit^2].
    n : float
        Number of cycles.

    Returns
    -------
    float or ndarray
        Probability [-].
    """
    q = np.exp(-np.asarray(level, dtype=float) ** 2 / (2 * _pos(m0, "m0")))
    return -np.expm1(n * np.log1p(-q))


def ochi_extreme(m0, m2, hours, risk=0.01):
    """Design extreme amplitude exceeded with probability ``risk`` (Ochi 1973; Lee 1976 eq. 20).

    sqrt(2 m0 ln(n / risk)) with n = 3600 hours / (2 pi) sqrt(m2 / m0) cycles.

    Parameters
    ----------
    m0, m2 : float
        Spectral moments [unit^2], [unit^2 rad^2/s^2].
    hours : float
        Exposure time [h].
    risk : float or array_like, optional
        Probability of exceedance in (0, 1].

    Returns
    -------
    float or ndarray
        Amplitude [unit].
    """
    m0 = _pos(m0, "m0")
    m2 = _pos(m2, "m2")
    risk = np.asarray(risk, dtype=float)
    if np.any(risk <= 0) or np.any(risk > 1):
        raise InputError("risk must lie in (0, 1]", field="risk", value=risk)
    n = 3600.0 * _pos(hours, "hours") / (2 * np.pi) * np.sqrt(m2 / m0)
    return np.sqrt(2 * m0 * np.log(n / risk))


def slamming_rate(var_motion, var_velocity, clearance, threshold_velocity=0.0, duration=3600.0):
    """Expected number of slams, emergences or deck wettings (Ochi 1964; Lee 1976 eq. 18).

    rate = duration / (2 pi) sqrt(Ev/E) exp(-Co^2/(2E) - VT^2/(2Ev)). With VT = 0 it counts
    bottom emergences (Co = local draught) or deck wettings (Co = freeboard); with VT > 0, slams.

    Parameters
    ----------
    var_motion : float or array_like
        Variance E of the relative vertical motion at the point [m^2].
    var_velocity : float or array_like
        Variance Ev of the relative vertical velocity [m^2/s^2].
    clearance : float or array_like
        Clearance Co: draught at the point or freeboard [m].
    threshold_velocity : float or array_like, optional
        Threshold relative velocity VT [m/s] (0: emergences only).
    duration : float, optional
        Exposure time [s], default one hour.

    Returns
    -------
    float or ndarray
        Expected number of events in ``duration``.
    """
    E = _pos(var_motion, "var_motion")
    Ev = _pos(var_velocity, "var_velocity")
    co = np.asarray(clearance, dtype=float)
    vt = np.asarray(threshold_velocity, dtype=float)
    return (float(duration) / (2 * np.pi) * np.sqrt(Ev / E)
            * np.exp(-co ** 2 / (2 * E) - vt ** 2 / (2 * Ev)))


def response_statistics(omega, S, duration=3 * 3600.0, risk=0.01):
    """Short-term statistics of a tabulated response spectrum.

    Parameters
    ----------
    omega : array_like
        Frequencies [rad/s], strictly increasing.
    S : array_like
        One-sided response spectrum [unit^2 s/rad].
    duration : float, optional
        Exposure time [s] for the extremes, default 3 h.
    risk : float, optional
        Probability for :func:`ochi_extreme`.

    Returns
    -------
    dict
        ``m0, m1, m2, m4``, ``t1, tz, tc, tp`` [s], ``epsilon``, ``n_cycles``,
        ``most_probable_extreme``, ``expected_extreme``, ``ochi_extreme``, ``risk``,
        ``amplitude_average / _significant / _one_tenth`` and ``hs`` = 4 sqrt(m0) [unit].
    """
    m = moments(omega, S)
    p = periods(m)
    n = n_cycles(duration, m[0], m[2])
    out = {"m0": m[0], "m1": m[1], "m2": m[2], "m4": m[4], **p, "tp": peak_period(omega, S),
           "n_cycles": n, "most_probable_extreme": most_probable_extreme(m[0], n),
           "expected_extreme": expected_extreme(m[0], n),
           "ochi_extreme": ochi_extreme(m[0], m[2], duration / 3600.0, risk), "risk": risk}
    out.update({f"amplitude_{k}": amplitude(m[0], k) for k in AMPLITUDE_COEFFICIENTS})
    out["hs"] = 4 * np.sqrt(m[0])
    return out


# -- record analysis (for checks against generated or measured time series) -------------------
def zero_upcrossing_waves(t, eta):
    """Individual waves of a record between zero up-crossings.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    eta : array_like
        Zero-mean signal on ``t`` (e.g. elevation [m]).

    Returns
    -------
    heights, crests, periods : ndarray
        Crest-to-trough heights and crest amplitudes [unit], periods between linearly
        interpolated up-crossings [s]; empty arrays with fewer than two up-crossings.
    """
    eta = np.asarray(eta, dtype=float)
    t = np.asarray(t, dtype=float)
    up = np.nonzero((eta[:-1] < 0) & (eta[1:] >= 0))[0]
    if up.size < 2:
        return np.array([]), np.array([]), np.array([])
    # linear interpolation of the crossing times
    tc = t[up] - eta[up] * (t[up + 1] - t[up]) / (eta[up + 1] - eta[up])
    seg = np.split(eta, up + 1)[1:-1]
    crest = np.array([s.max() for s in seg])
    trough = np.array([s.min() for s in seg])
    return crest - trough, crest, np.diff(tc)
