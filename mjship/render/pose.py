"""Frame times and the ship's pose at them, interpolated from a run record."""
from __future__ import annotations

import numpy as np

from mjship.conventions import quat_from_euler
from mjship.errors import InputError


def frame_times(ds, fps, speedup=1.0, t_start=None, t_end=None):
    """Record times shown by each video frame.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record (coordinate ``time`` [s]).
    fps : float
        Video frames per second.
    speedup : float
        Simulated seconds per video second.
    t_start, t_end : float, optional
        Time window [s], clipped to the record.

    Returns
    -------
    numpy.ndarray
        Frame times [s], every ``speedup / fps`` from the window's start.
    """
    if fps <= 0:
        raise InputError("must be positive", field="fps", value=fps)
    if speedup <= 0:
        raise InputError("must be positive", field="speedup", value=speedup)
    t = np.asarray(ds["time"].values, float)
    t0 = t[0] if t_start is None else max(float(t_start), t[0])
    t1 = t[-1] if t_end is None else min(float(t_end), t[-1])
    if t1 < t0:
        raise InputError(f"empty time window [{t0}, {t1}] for a record over [{t[0]}, {t[-1]}] s",
                         field="t_start", value=t_start)
    dt = speedup / fps
    n = int(np.floor((t1 - t0) / dt + 1e-9)) + 1
    return t0 + dt * np.arange(n)


def _record_quaternions(ds):
    """The record's attitude quaternions (n, 4), w first, kept in one hemisphere."""
    if "quaternion" in ds:
        q = np.asarray(ds["quaternion"].values, float)
    else:
        ang = np.asarray(ds["position"].values, float)[:, 3:6]
        q = quat_from_euler(ang[:, 0], ang[:, 1], ang[:, 2]).T
    # one hemisphere along the record so interpolation never takes the long way round
    dots = np.sum(q[1:] * q[:-1], axis=1)
    flips = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
    return q * flips[:, None]


def slerp(q, t, times):
    """Spherical-linear interpolation of unit quaternions.

    Parameters
    ----------
    q : numpy.ndarray
        (n, 4) unit quaternions (MuJoCo order, w first) at times ``t``.
    t : numpy.ndarray
        (n,) increasing sample times [s].
    times : numpy.ndarray
        (m,) times to interpolate to [s]; clamped to [t[0], t[-1]].

    Returns
    -------
    numpy.ndarray
        (m, 4) unit quaternions.
    """
    if len(t) == 1:
        return np.repeat(q[:1], len(times), axis=0)
    idx = np.clip(np.searchsorted(t, times, side="right") - 1, 0, len(t) - 2)
    q0, q1 = q[idx], q[idx + 1]
    u = np.clip((times - t[idx]) / (t[idx + 1] - t[idx]), 0.0, 1.0)[:, None]
    cos = np.clip(np.sum(q0 * q1, axis=1), -1.0, 1.0)[:, None]
    theta = np.arccos(cos)
    s = np.sin(theta)
    small = s < 1e-8
    w0 = np.where(small, 1 - u, np.sin((1 - u) * theta) / np.where(small, 1, s))
    w1 = np.where(small, u, np.sin(u * theta) / np.where(small, 1, s))
    out = w0 * q0 + w1 * q1
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def interpolate_pose(ds, times):
    """Pose of the hull at ``times`` from the record.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record with ``position`` (6 DOF, earth frame) and optionally ``quaternion``.
    times : array_like
        (n,) times [s].

    Returns
    -------
    (pos, quat) : position of G in the earth frame (n, 3) [m] (linear interpolation) and the
        body-to-earth quaternion (n, 4), w first (spherical-linear interpolation)
    """
    t = np.asarray(ds["time"].values, float)
    p = np.asarray(ds["position"].values, float)[:, :3]
    pos = np.column_stack([np.interp(times, t, p[:, i]) for i in range(3)])
    return pos, slerp(_record_quaternions(ds), t, np.asarray(times, float))


def _smooth_heading(ds, times, window=20.0):
    """Yaw low-passed over ``window`` seconds: the camera follows course changes, not yaw
    oscillations (which then stay visible)."""
    t = np.asarray(ds["time"].values, float)
    yaw = np.unwrap(np.asarray(ds["position"].values, float)[:, 5])
    if len(t) < 2:
        return np.full(len(times), yaw[0])
    # running mean through the cumulative trapezoid integral
    c = np.concatenate([[0.0], np.cumsum(0.5 * (yaw[1:] + yaw[:-1]) * np.diff(t))])
    lo = np.clip(times - window / 2, t[0], t[-1])
    hi = np.clip(times + window / 2, t[0], t[-1])
    span = hi - lo
    mean = (np.interp(hi, t, c) - np.interp(lo, t, c)) / np.where(span > 0, span, 1.0)
    return np.where(span > 0, mean, np.interp(times, t, yaw))
