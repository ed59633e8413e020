"""Discretisation of a spectrum into wave components (Lewis / St. Denis-Pierson superposition).

Methods "equal_energy" (default; no repetition period, variance exactly m0), "random" and
"uniform"; short-crested seas by single summation (one direction per component). All random
numbers come from ``numpy.random.default_rng(seed)`` in a fixed order. See docs/theory/waves.md.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError

METHODS = ("equal_energy", "random", "uniform")


def _cdf_table(spectrum, lo, hi, n=20001):
    w = np.geomspace(lo, hi, n)
    s = spectrum(w)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))])
    return w, s, cdf


def frequency_range(spectrum, q_lo=1e-5, q_hi=1e-3):
    """Frequency interval holding all but q_lo (below) and q_hi (above) of the variance.

    Parameters
    ----------
    spectrum : Spectrum
        Spectrum with ``_support()`` and ``__call__``.
    q_lo, q_hi : float, optional
        Fractions of m0 left out below and above.

    Returns
    -------
    tuple of float
        (omega_min, omega_max) [rad/s].
    """
    lo, hi = spectrum._support()
    w, _, cdf = _cdf_table(spectrum, lo, hi)
    total = cdf[-1]
    return (float(np.interp(q_lo * total, cdf, w)), float(np.interp((1 - q_hi) * total, cdf, w)))


def discretise(spectrum, n_components, method="equal_energy", rng=None, omega_min=None,
               omega_max=None):
    """Frequencies and amplitudes of wave components representing a spectrum.

    "equal_energy": one frequency drawn in each of n equal-variance bins of the cumulative
    spectrum, all amplitudes sqrt(2 m0 / n) (no repetition period, variance exactly m0);
    "random" / "uniform": n equal bins domega of :func:`frequency_range` (or the given range),
    the frequency at a random point / the centre of each, a = sqrt(2 S d omega).

    Parameters
    ----------
    spectrum : Spectrum
        Wave spectrum S(omega) [m^2 s/rad].
    n_components : int
        Number of components, > 0.
    method : {"equal_energy", "random", "uniform"}, optional
        Discretisation.
    rng : numpy.random.Generator, optional
        Random generator; default ``numpy.random.default_rng(0)``.
    omega_min, omega_max : float, optional
        Frequency range [rad/s]; default the spectrum's support (equal_energy) or
        :func:`frequency_range`.

    Returns
    -------
    omega, amplitude : ndarray, shape (n_components,)
        Frequencies [rad/s] and amplitudes [m].
    """
    n = _count(n_components)
    if method not in METHODS:
        raise InputError(f"discretisation must be one of {METHODS}", field="discretisation",
                         value=method)
    rng = np.random.default_rng(0) if rng is None else rng
    if method == "equal_energy":
        lo, hi = spectrum._support()
        lo = lo if omega_min is None else float(omega_min)
        hi = hi if omega_max is None else float(omega_max)
        _check_range(lo, hi)
        w, _, cdf = _cdf_table(spectrum, lo, hi)
        # cdf is strictly increasing where S > 0; drop flat parts so the inverse is a function
        keep = np.concatenate([[True], np.diff(cdf) > 0])
        u = (np.arange(n) + rng.random(n)) / n
        omega = np.interp(u * cdf[-1], cdf[keep], w[keep])
        m0 = spectrum.moment(0) if (omega_min is None and omega_max is None) else cdf[-1]
        amp = np.full(n, np.sqrt(2 * m0 / n))
        return omega, amp
    q_lo, q_hi = frequency_range(spectrum)
    lo = q_lo if omega_min is None else float(omega_min)
    hi = q_hi if omega_max is None else float(omega_max)
    _check_range(lo, hi)
    dw = (hi - lo) / n
    offset = rng.random(n) if method == "random" else np.full(n, 0.5)
    omega = lo + (np.arange(n) + offset) * dw
    amp = np.sqrt(2 * spectrum(omega) * dw)
    return omega, amp


def _count(n):
    try:
        ok = int(n) == n and int(n) > 0
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise InputError("component count must be a positive integer", field="n_components",
                         value=n)
    return int(n)


def _check_range(lo, hi):
    if not (0 < lo < hi and np.isfinite(hi)):
        raise InputError("need 0 < omega_min < omega_max", field="omega_min/omega_max",
                         value=(lo, hi))


def synthesise_fft(spectrum, duration, dt, rng=None, random_amplitudes=True):
    """Fast Gaussian record of a long-crested sea at one point by inverse FFT.

    Frequencies on the grid omega_j = 2 pi j / duration (the record is one period of the sum,
    so its own length is the only repetition); phases uniform; with ``random_amplitudes`` the
    amplitudes are Rayleigh with E[a^2 / 2] = S d omega (Tucker et al. 1984), which makes every
    sample exactly Gaussian (deterministic amplitudes make it only asymptotically Gaussian).
    Used for Monte Carlo checks of the extremes.

    Parameters
    ----------
    spectrum : callable
        One-sided wave spectrum S(omega) [m^2 s/rad].
    duration : float
        Record length [s].
    dt : float
        Sample interval [s]; duration / dt rounded gives the sample count (>= 4).
    rng : numpy.random.Generator, optional
        Random generator; default ``numpy.random.default_rng(0)``.
    random_amplitudes : bool, optional
        Rayleigh (True) or deterministic sqrt(2 S d omega) (False) amplitudes.

    Returns
    -------
    t, eta : ndarray
        Times [s] starting at 0 and elevations [m].
    """
    rng = np.random.default_rng(0) if rng is None else rng
    n = int(round(float(duration) / float(dt)))
    if n < 4:
        raise InputError("record needs at least 4 samples", field="duration", value=duration)
    dw = 2 * np.pi / (n * dt)
    omega = np.arange(n // 2 + 1) * dw
    var = spectrum(omega) * dw  # a^2 / 2 per bin
    var[0] = 0.0
    if random_amplitudes:
        c = (rng.normal(size=omega.size) + 1j * rng.normal(size=omega.size)) * np.sqrt(var)
    else:
        c = np.sqrt(2 * var) * np.exp(1j * rng.uniform(0, 2 * np.pi, omega.size))
    if n % 2 == 0:
        c[-1] = 2 * c[-1].real  # real Nyquist bin, which irfft does not double
    eta = np.fft.irfft(c, n) * (n / 2)  # = sum_j Re(c_j exp(i omega_j t))
    return np.arange(n) * dt, eta
