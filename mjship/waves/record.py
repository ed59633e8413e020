"""Measured elevation records: CSV in and out, and a record turned into wave components by FFT.

CSV format: optional ``#`` comment lines, an optional header row, then two columns: time [s]
(uniformly sampled) and elevation [m]. A record of N samples at spacing dt becomes the
components omega_j = 2 pi j / (N dt), j = 1 .. N/2, with a_j = 2 |X_j| / N (|X_j| / N at the
Nyquist bin) and phase phi_j = omega_j t0 - arg X_j, where X = FFT(eta - mean): with the
convention eta = sum a_j cos(-omega_j t + phi_j) of :mod:`mjship.waves.sea` the components
reproduce the samples exactly (to rounding) and repeat with the record length N dt. The mean is
removed (a calm-water offset is not a wave) and reported in ``info``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mjship.errors import InputError


def read_record(path, time_column=0, elevation_column=1):
    """Read an elevation record from CSV (format in the module docstring).

    Parameters
    ----------
    path : str or Path
        CSV file; ``;`` also separates columns.
    time_column, elevation_column : int, optional
        Zero-based column indices of time [s] and elevation [m].

    Returns
    -------
    t, eta : ndarray
        Times [s] (uniform, checked) and elevations [m], at least 4 samples.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("elevation record not found", file=str(path), field="file",
                         value=str(path))
    rows = []
    for i, line in enumerate(path.read_text().splitlines()):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = [p.strip() for p in line.replace(";", ",").split(",")]
        try:
            rows.append([float(parts[time_column]), float(parts[elevation_column])])
        except (ValueError, IndexError):
            if rows:
                raise InputError(f"line {i + 1} is not two numbers", file=str(path),
                                 field="line", value=line)
            continue  # header
    data = np.array(rows, dtype=float).reshape(-1, 2)
    if data.shape[0] < 4:
        raise InputError("record needs at least 4 samples", file=str(path), field="rows",
                         value=data.shape[0])
    t, eta = data[:, 0], data[:, 1]
    check_record(t, eta, file=str(path))
    return t, eta


def check_record(t, eta, file=None):
    """Check that a record is finite and uniformly sampled (relative tolerance 1e-6 on dt).

    Parameters
    ----------
    t : ndarray
        Times [s], strictly increasing.
    eta : ndarray
        Elevations [m].
    file : str, optional
        Source file, for error messages.

    Returns
    -------
    None

    Raises
    ------
    InputError
        For NaN/inf, non-increasing or non-uniform times.
    """
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(eta))):
        raise InputError("record holds NaN or inf", file=file, field="elevation", value="NaN")
    dt = np.diff(t)
    if np.any(dt <= 0):
        raise InputError("record times must increase", file=file, field="time",
                         value=float(dt.min()))
    if np.max(np.abs(dt - dt.mean())) > 1e-6 * dt.mean() + 1e-9:
        raise InputError("record must be uniformly sampled (resample it first)", file=file,
                         field="time", value=(float(dt.min()), float(dt.max())))


def record_components(t, eta):
    """Wave components of a uniformly sampled record by FFT (see the module docstring).

    Parameters
    ----------
    t : array_like
        Times [s], uniformly sampled.
    eta : array_like
        Elevations [m].

    Returns
    -------
    omega, amplitude, phase : ndarray
        Component frequencies [rad/s], amplitudes [m] and phases [rad] for
        eta = mean + sum a_j cos(-omega_j t + phi_j); components of zero amplitude are dropped.
    mean : float
        Removed mean elevation [m].
    """
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    check_record(t, eta)
    n = t.size
    dt = (t[-1] - t[0]) / (n - 1)
    mean = float(eta.mean())
    X = np.fft.rfft(eta - mean)
    j = np.arange(1, X.size)
    omega = 2 * np.pi * j / (n * dt)
    amp = 2 * np.abs(X[1:]) / n
    if n % 2 == 0:
        amp[-1] *= 0.5  # the Nyquist bin is not doubled
    phase = omega * t[0] - np.angle(X[1:])
    keep = amp > 0
    return omega[keep], amp[keep], phase[keep], mean


def write_record(path, t, eta, comment=""):
    """Write an elevation record as CSV with a comment header and a ``time_s,elevation_m`` row.

    Parameters
    ----------
    path : str or Path
        Output file (overwritten).
    t : array_like
        Times [s].
    eta : array_like
        Elevations [m].
    comment : str, optional
        Text written as ``#`` lines (one per line of ``comment``).

    Returns
    -------
    None
    """
    lines = [f"# {c}" for c in comment.splitlines() if c] + ["time_s,elevation_m"]
    lines += [f"{a:.6f},{b:.9g}" for a, b in zip(np.asarray(t), np.asarray(eta))]
    Path(path).write_text("\n".join(lines) + "\n")
