"""Post-processing of time-domain records: harmonic amplitudes, RAOs, mean drift.

:func:`harmonic_fit` takes the steady-state complex amplitude of a record at a known frequency by
linear least squares over whole periods, x(t) ~ c0 + c1 t + Re(X exp(-i omega t)) (Capytaine's
time sign, :mod:`mjship.conventions`); the mean and trend absorb the drift of unrestrained DOFs
(surge, sway, yaw). :func:`rao_from_record` divides by the incident wave's complex amplitude at
the reference point: the definition of :func:`mjship.frequency.solve_rao`.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError


def harmonic_fit(t, x, omega, n_periods=None, t_start=None, trend=True):
    """Complex amplitude X of x(t) at omega, x ~ c0 + c1 t + Re(X e^{-i omega t}).

    Parameters
    ----------
    t : ndarray (n,)
        Times [s].
    x : ndarray (n,) or (n, m)
        Record(s).
    omega : float
        Frequency [rad/s].
    n_periods : int, optional
        Use the last ``n_periods`` whole periods (default: all whole periods after ``t_start``).
    t_start : float, optional
        Earliest time used [s] (default: the record's start).
    trend : bool
        Fit a linear trend c1 t too (for drifting DOFs).

    Returns
    -------
    X : complex or ndarray (m,)
        Complex amplitude, in x's units.
    rel : float or ndarray (m,)
        RMS residual of the fit over |X|.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if omega <= 0:
        raise InputError("must be positive", field="omega", value=omega)
    T = 2 * np.pi / omega
    t0 = t[0] if t_start is None else t_start
    avail = int(np.floor((t[-1] - t0) / T + 1e-9))
    if avail < 1:
        raise InputError(f"record shorter than one period {T:.3g} s after t = {t0:.3g} s",
                         field="t_start", value=t_start)
    n = avail if n_periods is None else min(int(n_periods), avail)
    sel = t >= t[-1] - n * T - 1e-9
    ts, xs = t[sel], x[sel]
    cols = [np.ones_like(ts)] + ([ts - ts.mean()] if trend else []) + \
        [np.cos(omega * ts), np.sin(omega * ts)]
    Mx = np.stack(cols, 1)
    coef, *_ = np.linalg.lstsq(Mx, xs.reshape(ts.size, -1), rcond=None)
    X = coef[-2] + 1j * coef[-1]
    res = xs.reshape(ts.size, -1) - Mx @ coef
    rel = np.sqrt(np.mean(res ** 2, axis=0)) / np.maximum(np.abs(X), 1e-300)
    return (X.reshape(x.shape[1:]), rel.reshape(x.shape[1:]))


def rao_from_record(rec, sea, omega=None, n_periods=None, t_start=None, ref=(0.0, 0.0)):
    """RAO of a regular-wave record: the displacement's harmonic amplitude at the encounter
    frequency over the wave's complex amplitude at ``ref``.

    Parameters
    ----------
    rec : xarray.Dataset
        Run record with ``time`` and ``displacement`` (n, 6).
    sea : Sea
        The run's regular (one-component) sea.
    omega : float, optional
        Frequency [rad/s] (default: the encounter frequency of the component).
    n_periods, t_start : optional
        As :func:`harmonic_fit`.
    ref : tuple of float
        Earth-frame (x, y) [m] of the wave's reference point.

    Returns
    -------
    rao : ndarray (6,) complex
        [m/m] for translations, [rad/m] for rotations.
    rel : ndarray (6,)
        Relative RMS residual of each fit.
    """
    if sea.n_components != 1:
        raise InputError("a regular (one-component) sea is needed", field="waves",
                         value=sea.n_components)
    we = float(sea.encounter_omega[0]) if omega is None else omega
    a = sea.amplitude[0] * np.exp(1j * (sea.k[0] * (ref[0] * np.cos(sea.direction[0]) +
                                                   ref[1] * np.sin(sea.direction[0])) +
                                        sea.phase[0]))
    X, rel = harmonic_fit(rec["time"].values, rec["displacement"].values, we, n_periods, t_start)
    return X / a, rel


def drift_acceleration(rec, t0):
    """Mean sway acceleration from a quadratic fit of the sway record, the signature of a steady
    drift force.

    Parameters
    ----------
    rec : xarray.Dataset
        Run record with ``time`` and ``displacement``.
    t0 : float
        Start of the fit [s].

    Returns
    -------
    float
        Sway acceleration [m/s^2], in the sense of the record's sway.
    """
    t = rec["time"].values
    y = rec["displacement"].sel(dof="Sway").values
    sel = t >= t0
    return np.polyfit(t[sel], y[sel], 2)[0] * 2
