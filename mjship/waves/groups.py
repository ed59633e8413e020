"""Wave groups: runs of successive waves higher than a given height (Trincas; Kimura 1980).

Run-length law P(j) = p^(j-1) (1 - p) for independent Rayleigh heights, or with Kimura's
Markov-chain transition probability from the correlation kappa of successive amplitudes.
See docs/theory/waves.md.
"""
from __future__ import annotations

import numpy as np
from scipy import special

from mjship.errors import InputError


def exceedance_probability(height, hs):
    """Rayleigh probability that one wave height exceeds ``height``: exp(-2 (H/Hs)^2).

    Parameters
    ----------
    height : float or array_like
        Wave height H (crest to trough) [m].
    hs : float
        Significant wave height [m], > 0.

    Returns
    -------
    float or ndarray
        Probability [-].
    """
    h = np.asarray(height, dtype=float)
    if not float(hs) > 0:
        raise InputError("Hs must be positive", field="hs", value=hs)
    return np.exp(-2 * (h / float(hs)) ** 2)


def correlation_parameter(omega, S, tau=None):
    """Correlation kappa of successive wave amplitudes from a tabulated spectrum (Kimura 1980).

    kappa = |integral S(omega) exp(i omega tau) d omega| / m0 (trapezoid rule).

    Parameters
    ----------
    omega : array_like
        Frequencies [rad/s].
    S : array_like
        One-sided spectrum [m^2 s/rad] on ``omega``.
    tau : float, optional
        Time lag [s]; default Tz = 2 pi sqrt(m0/m2).

    Returns
    -------
    float
        kappa in [0, 1].
    """
    w = np.asarray(omega, dtype=float)
    s = np.asarray(S, dtype=float)
    m0 = np.trapezoid(s, w)
    if tau is None:
        tau = 2 * np.pi * np.sqrt(m0 / np.trapezoid(w * w * s, w))
    return float(np.abs(np.trapezoid(s * np.exp(1j * w * tau), w)) / m0)


def joint_exceedance(xi, kappa, n=160):
    """Joint exceedance P(X1 > xi, X2 > xi) of the two-dimensional Rayleigh law (Kimura 1980).

    Amplitudes normalised as x = a / sqrt(m0). Gauss-Legendre quadrature on [xi, xi + 12]^2,
    split at xi + 1 and xi + 3 where the density concentrates (beyond xi + 12 it is below
    exp(-72) of its peak).

    Parameters
    ----------
    xi : float
        Normalised amplitude threshold [-].
    kappa : float
        Correlation of successive amplitudes, 0 <= kappa < 1 (0 gives exp(-xi^2)).
    n : int, optional
        Gauss-Legendre points per sub-interval.

    Returns
    -------
    float
        Probability [-].
    """
    k = float(kappa)
    if not 0 <= k < 1:
        raise InputError("kappa must lie in [0, 1)", field="kappa", value=kappa)
    xi = float(xi)
    if k == 0:
        return float(np.exp(-xi * xi))
    c = 1 - k * k
    upper = xi + 12.0
    x, wq = np.polynomial.legendre.leggauss(n)
    # split the range: the density is concentrated near xi for large xi
    edges = np.array([xi, xi + 1.0, xi + 3.0, upper])
    pts, wts = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        pts.append(0.5 * (b - a) * x + 0.5 * (a + b))
        wts.append(0.5 * (b - a) * wq)
    p = np.concatenate(pts)
    q = np.concatenate(wts)
    x1, x2 = np.meshgrid(p, p, indexing="ij")
    z = k * x1 * x2 / c
    f = x1 * x2 / c * np.exp(-(x1 ** 2 + x2 ** 2) / (2 * c) + z) * special.i0e(z)
    return float(q @ f @ q)


def run_probability(j, height, hs, kappa=0.0):
    """Probability that a run of waves above ``height`` has length exactly j.

    P(j) = p^(j-1) (1 - p), with p the probability that a wave above H is followed by another:
    the Rayleigh exceedance for independent waves (kappa = 0), Kimura's (1980) p22 otherwise.

    Parameters
    ----------
    j : int or array_like
        Run length, >= 1.
    height : float
        Wave height threshold H [m].
    hs : float
        Significant wave height [m].
    kappa : float, optional
        Correlation of successive amplitudes (see :func:`correlation_parameter`).

    Returns
    -------
    float or ndarray
        Probability [-].
    """
    p = transition_probability(height, hs, kappa)
    j = np.asarray(j)
    if np.any(j < 1):
        raise InputError("run length must be >= 1", field="j", value=j)
    return p ** (j - 1) * (1 - p)


def transition_probability(height, hs, kappa=0.0):
    """Kimura's (1980) p22 = P(next wave > H | this wave > H).

    Parameters
    ----------
    height : float
        Wave height threshold H [m].
    hs : float
        Significant wave height [m].
    kappa : float, optional
        Correlation of successive amplitudes; 0 gives exp(-2 (H/Hs)^2).

    Returns
    -------
    float
        Probability [-].
    """
    p1 = float(exceedance_probability(height, hs))
    if kappa == 0:
        return p1
    xi = 2.0 * float(height) / float(hs)  # amplitude H/2 over sqrt(m0) = Hs/4
    return joint_exceedance(xi, kappa) / p1


def mean_run_length(height, hs, kappa=0.0):
    """Expected number of successive waves above H in a run: 1 / (1 - p22).

    Parameters
    ----------
    height : float
        Wave height threshold H [m].
    hs : float
        Significant wave height [m].
    kappa : float, optional
        Correlation of successive amplitudes.

    Returns
    -------
    float
        Mean run length [waves].
    """
    return 1.0 / (1.0 - transition_probability(height, hs, kappa))
