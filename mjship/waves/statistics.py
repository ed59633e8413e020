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
    """{n: m_n} of a tabulated one-sided spectrum (trapezoid rule on the given grid)."""
    w = np.asarray(omega, dtype=float)
    s = np.asarray(S, dtype=float)
    if w.ndim != 1 or w.shape != s.shape[-1:] or w.size < 2:
        raise InputError("omega and S must be 1-D of equal length >= 2", field="omega",
                         value=w.shape)
    if np.any(np.diff(w) <= 0):
        raise InputError("omega must increase strictly", field="omega", value="not monotonic")
    return {n: np.trapezoid(w ** n * s, w, axis=-1) for n in orders}


def periods(m):
    """T1, Tz, Tc [s] and bandwidth eps from a dict of moments (missing ones give NaN)."""
    m0, m1, m2, m4 = (m.get(k, np.nan) for k in (0, 1, 2, 4))
    with np.errstate(divide="ignore", invalid="ignore"):
        return {"t1": 2 * np.pi * m0 / m1, "tz": 2 * np.pi * np.sqrt(m0 / m2),
                "tc": 2 * np.pi * np.sqrt(m2 / m4),
                "epsilon": np.sqrt(np.clip(1 - m2 ** 2 / (m0 * m4), 0, 1))}


def peak_period(omega, S):
    """Tp = 2 pi / omega at the spectral maximum (on the grid)."""
    w = np.asarray(omega, dtype=float)
    return 2 * np.pi / w[np.argmax(np.asarray(S))]


def amplitude(m0, kind="significant"):
    """Lee eq 17: C sqrt(m0); kind in average / significant / one_tenth."""
    if kind not in AMPLITUDE_COEFFICIENTS:
        raise InputError(f"kind must be one of {list(AMPLITUDE_COEFFICIENTS)}", field="kind",
                         value=kind)
    return AMPLITUDE_COEFFICIENTS[kind] * np.sqrt(_pos(m0, "m0"))


def rayleigh_mean_of_highest(fraction):
    """Mean of the highest ``fraction`` of Rayleigh amplitudes, in units of sqrt(m0):
    a_q + sqrt(pi/2) erfc(a_q / sqrt 2) / q with a_q = sqrt(2 ln(1/q)) (fraction = 1: mean)."""
    q = float(fraction)
    if not 0 < q <= 1:
        raise InputError("fraction must lie in (0, 1]", field="fraction", value=fraction)
    aq = np.sqrt(2 * np.log(1 / q))
    return aq + np.sqrt(np.pi / 2) * special.erfc(aq / np.sqrt(2)) / q


def n_cycles(duration, m0, m2):
    """Number of zero up-crossings in ``duration`` seconds: duration / Tz."""
    return float(duration) / (2 * np.pi * np.sqrt(m0 / m2))


def most_probable_extreme(m0, n):
    """Most probable largest amplitude in n cycles, sqrt(2 m0 ln n) (large-n mode)."""
    n = _pos(n, "n_cycles")
    return np.sqrt(2 * _pos(m0, "m0") * np.log(n))


def expected_extreme(m0, n):
    """Expected largest amplitude in n cycles (Longuet-Higgins 1952, as Trincas):
    sqrt(2 m0) (sqrt(ln n) + 0.2886 / sqrt(ln n))."""
    ln = np.log(_pos(n, "n_cycles"))
    return np.sqrt(2 * _pos(m0, "m0")) * (np.sqrt(ln) + 0.5 * EULER_GAMMA / np.sqrt(ln))


def extreme_exceedance(level, m0, n):
    """P(largest of n independent Rayleigh amplitudes > level) = 1 - (1 - e^(-a^2/2m0))^n."""
    q = np.exp(-np.asarray(level, dtype=float) ** 2 / (2 * _pos(m0, "m0")))
    return -np.expm1(n * np.log1p(-q))


def ochi_extreme(m0, m2, hours, risk=0.01):
    """Lee eq 20 (Ochi 1973): amplitude exceeded with probability ~risk in ``hours``."""
    m0 = _pos(m0, "m0")
    m2 = _pos(m2, "m2")
    risk = np.asarray(risk, dtype=float)
    if np.any(risk <= 0) or np.any(risk > 1):
        raise InputError("risk must lie in (0, 1]", field="risk", value=risk)
    n = 3600.0 * _pos(hours, "hours") / (2 * np.pi) * np.sqrt(m2 / m0)
    return np.sqrt(2 * m0 * np.log(n / risk))


def slamming_rate(var_motion, var_velocity, clearance, threshold_velocity=0.0, duration=3600.0):
    """Lee eq 18: expected number of slams (threshold_velocity > 0), bottom emergences or deck
    wettings (threshold 0, clearance = freeboard) in ``duration`` seconds (default per hour).

    var_motion: variance E of the relative vertical motion [m^2] at the point; var_velocity: the
    variance Ev of the relative velocity [m^2/s^2]; clearance Co [m]; threshold VT [m/s]."""
    E = _pos(var_motion, "var_motion")
    Ev = _pos(var_velocity, "var_velocity")
    co = np.asarray(clearance, dtype=float)
    vt = np.asarray(threshold_velocity, dtype=float)
    return (float(duration) / (2 * np.pi) * np.sqrt(Ev / E)
            * np.exp(-co ** 2 / (2 * E) - vt ** 2 / (2 * Ev)))


def response_statistics(omega, S, duration=3 * 3600.0, risk=0.01):
    """All of the above for a tabulated response spectrum (dict, SI units)."""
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
    """Individual waves between zero up-crossings: (heights, crest amplitudes, periods)."""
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
