"""Roll decay analysis: extinction curve, damping coefficients and the equivalent linear damping
ratio per cycle, from a free-roll time history (read one with :func:`mjship.io.records.read_motion`).

Model (per unit virtual inertia I44 + A44):
phi_dd + b1 phi_d + b2 phi_d |phi_d| + b3 phi_d^3 + omega0^2 phi = 0, b1 [1/s], b2 [1/rad],
b3 [s/rad^2]; dimensional B_i = b_i C44 / omega0^2. Two readings: Froude's extinction curve
(Himeno 1981 sect. 2) and a direct least-squares regression of the equation of motion.
Method notes: docs/theory/roll_damping.md ("Decay analysis").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from mjship.errors import InputError


@dataclass
class DecayAnalysis:
    """Result of :func:`analyse`: extrema, extinction curve and damping coefficients of a decay
    (roll in rad, time in s; fields commented below)."""

    omega0: float               # damped natural frequency from the zero crossings [rad/s]
    peak_times: np.ndarray      # times of the extrema [s]
    peaks: np.ndarray           # |phi| at the extrema [rad]
    phi_mean: np.ndarray        # extinction curve abscissa [rad]
    decrement: np.ndarray       # Delta phi per half cycle [rad]
    extinction: tuple           # (a, b[, c]) of Delta phi = a phi_m + b phi_m^2 (+ c phi_m^3)
    b_extinction: tuple         # (b1, b2[, b3]) from the extinction curve
    b_direct: tuple | None      # (b1, b2[, b3]) from the regression of the equation
    omega_direct: float | None  # undamped natural frequency from the regression [rad/s]
    zeta_cycle_amplitude: np.ndarray  # amplitude at which each zeta is taken (phi_{n+1}) [rad]
    zeta_cycle: np.ndarray      # equivalent linear damping ratio per cycle
    cubic: bool

    def dimensional(self, c44, use="direct"):
        """Dimensional damping coefficients B_i = b_i C44 / omega0^2.

        Parameters
        ----------
        c44 : float
            Roll restoring coefficient [N m/rad].
        use : str
            "direct" (the regression, when available) or "extinction".

        Returns
        -------
        tuple of float
            (B1 [N m s], B2 [N m s^2][, B3 [N m s^3]]).
        """
        b = self.b_direct if (use == "direct" and self.b_direct is not None) else self.b_extinction
        w2 = (self.omega_direct if (use == "direct" and self.omega_direct) else self.omega0) ** 2
        return tuple(bi * c44 / w2 for bi in b)


def _extrema(t, phi):
    """Times and values of the extrema of a sampled signal, refined by a parabola through the
    three samples around each sample maximum of |phi| between zero crossings."""
    s = np.sign(phi)
    s[s == 0] = 1
    cross = np.flatnonzero(s[1:] != s[:-1])
    times, vals = [], []
    for i0, i1 in zip(cross[:-1], cross[1:]):
        seg = np.abs(phi[i0 + 1:i1 + 1])
        if seg.size < 3:
            continue
        k = i0 + 1 + int(np.argmax(seg))
        if k <= 0 or k >= phi.size - 1:
            continue
        y0, y1, y2 = np.abs(phi[k - 1:k + 2])
        den = y0 - 2 * y1 + y2
        dk = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        dt = t[k + 1] - t[k]
        times.append(t[k] + dk * dt)
        vals.append(y1 - 0.25 * (y0 - y2) * dk)
    # the first lobe (before the first crossing) holds the release extremum
    if cross.size:
        seg = np.abs(phi[:cross[0] + 1])
        k = int(np.argmax(seg))
        if 0 < k < cross[0]:
            y0, y1, y2 = np.abs(phi[k - 1:k + 2])
            den = y0 - 2 * y1 + y2
            dk = 0.5 * (y0 - y2) / den if den != 0 else 0.0
            times.insert(0, t[k] + dk * (t[k + 1] - t[k]))
            vals.insert(0, y1 - 0.25 * (y0 - y2) * dk)
        elif k == 0:
            times.insert(0, t[0])
            vals.insert(0, abs(phi[0]))
    return np.asarray(times), np.asarray(vals), cross


def analyse(t, phi, cubic=False, min_amplitude=None, direct=True):
    """Decay analysis of a free-roll time history.

    Parameters
    ----------
    t : array_like
        Sample times [s] (at least 10).
    phi : array_like
        Roll angle [rad] (mean removed by the caller if needed).
    cubic : bool
        Fit the cubic term b3 too.
    min_amplitude : float, optional
        Ignore extrema below it [rad] (noise floor); default 2 % of the first peak.
    direct : bool
        Also regress the equation of motion (when sampled at least 20 times a period).

    Returns
    -------
    DecayAnalysis
    """
    t = np.asarray(t, float)
    phi = np.asarray(phi, float)
    if t.ndim != 1 or t.shape != phi.shape or t.size < 10:
        raise InputError("needs matching 1-D time and roll arrays of >= 10 samples", field="roll",
                         value=phi.shape)
    if np.any(np.diff(t) <= 0):
        raise InputError("time must increase", field="time", value=float(np.min(np.diff(t))))
    tp, pk, cross = _extrema(t, phi)
    if pk.size < 4:
        raise InputError("fewer than 4 extrema: not a decay record", field="roll", value=int(pk.size))
    floor = 0.02 * pk[0] if min_amplitude is None else float(min_amplitude)
    keep = pk >= floor
    last = np.argmin(keep) if not keep.all() else pk.size
    tp, pk = tp[:last], pk[:last]
    if pk.size < 4:
        raise InputError("fewer than 4 extrema above the noise floor", field="min_amplitude", value=floor)
    # zero crossings (linear interpolation) within the analysed span give the damped period
    tc = t[cross] - phi[cross] * (t[cross + 1] - t[cross]) / (phi[cross + 1] - phi[cross])
    tc = tc[(tc >= tp[0]) & (tc <= tp[-1])]
    half = np.diff(tc)
    omega0 = float(np.pi / np.mean(half)) if half.size else float(np.pi / np.mean(np.diff(tp)))

    dphi = pk[:-1] - pk[1:]
    phim = 0.5 * (pk[:-1] + pk[1:])
    cols = [phim, phim ** 2] + ([phim ** 3] if cubic else [])
    ext, *_ = np.linalg.lstsq(np.stack(cols, axis=1), dphi, rcond=None)
    ext = tuple(float(v) for v in ext)
    b_ext = [2 * omega0 * ext[0] / np.pi, 0.75 * ext[1]]
    if cubic:
        b_ext.append(8 * ext[2] / (3 * np.pi * omega0))

    delta = np.log(pk[:-2] / pk[2:])
    zeta = delta / np.sqrt(4 * np.pi ** 2 + delta ** 2)

    b_dir = w_dir = None
    if direct:
        sel = (t >= tp[0]) & (t <= tp[-1])
        n_per = np.sum(sel) / max((tp[-1] - tp[0]) * omega0 / (2 * np.pi), 1e-9)
        if n_per >= 20:
            cs = CubicSpline(t, phi)
            ts = t[sel][2:-2]
            p, pd, pdd = cs(ts), cs(ts, 1), cs(ts, 2)
            cols = [pd, pd * np.abs(pd)] + ([pd ** 3] if cubic else []) + [p]
            coef, *_ = np.linalg.lstsq(np.stack(cols, axis=1), -pdd, rcond=None)
            b_dir = tuple(float(c) for c in coef[:-1])
            w_dir = float(np.sqrt(max(coef[-1], 0.0)))
    return DecayAnalysis(omega0, tp, pk, phim, dphi, ext, tuple(b_ext), b_dir, w_dir,
                         pk[1:-1], zeta, cubic)


def synthetic_decay(b1, b2, omega0, phi0, duration, b3=0.0, dt=None, rtol=1e-11, atol=1e-13):
    """A free decay of the model equation, integrated with scipy (DOP853) at tight tolerance.

    Parameters
    ----------
    b1, b2 : float
        Linear [1/s] and quadratic [1/rad] damping per unit virtual inertia.
    omega0 : float
        Undamped natural frequency [rad/s].
    phi0 : float
        Initial roll [rad], released from rest.
    duration : float
        Length of the record [s].
    b3 : float
        Cubic damping [s/rad^2].
    dt : float, optional
        Sampling interval [s]; default T0/100.
    rtol, atol : float
        Integrator tolerances.

    Returns
    -------
    (t, phi) : sample times [s] and roll [rad]
    """
    from scipy.integrate import solve_ivp

    dt = 2 * np.pi / omega0 / 100 if dt is None else dt
    t = np.arange(0.0, duration, dt)

    def rhs(_, y):
        p, v = y
        return [v, -(b1 * v + b2 * v * abs(v) + b3 * v ** 3 + omega0 ** 2 * p)]

    sol = solve_ivp(rhs, (0.0, t[-1]), [phi0, 0.0], method="DOP853", t_eval=t, rtol=rtol, atol=atol)
    return sol.t, sol.y[0]
