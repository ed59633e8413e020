"""Plots of simulation records and of time-domain against frequency-domain results.

Figures are drawn on :class:`matplotlib.figure.Figure` objects directly (no pyplot state, no GUI
backend), saved as PNG and closed. Rotations are shown in degrees, everything else in SI.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from mjship.conventions import DOF_NAMES
from mjship.errors import InputError
from mjship.io.records import load_record, sea_from_record

_UNITS = ("m", "m", "m", "deg", "deg", "deg")
_FORCE_UNITS = ("N", "N", "N", "N m", "N m", "N m")


def _dof_scale(i):
    return np.degrees(1.0) if i >= 3 else 1.0


def _save(fig, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return path


def _flatten_roundoff(ax, y, scale, what):
    """A panel whose signal is round-off next to ``scale`` (below 1e-9 of it) is drawn at the
    scale of the others so noise does not look like a signal."""
    peak = float(np.nanmax(np.abs(y))) if np.size(y) else 0.0
    if scale > 0 and peak < 1e-9 * scale:
        ax.set_ylim(-1e-3 * scale, 1e-3 * scale)
        ax.text(0.02, 0.9, f"|{what}| < {peak:.1e} (round-off)", transform=ax.transAxes,
                fontsize=7)


def _title(ds, what):
    name = ds.attrs.get("title") or ds.attrs.get("ship_name") or ""
    event = ds.attrs.get("event", "completed")
    tail = ("" if event == "completed"
            else f" (ended: {event} at {ds.attrs.get('event_time', 0):.1f} s)")
    return f"{name}: {what}{tail}" if name else what + tail


def plot_motions(ds, path):
    """Six panels: displacement from the calm-water equilibrium of each DOF against time
    (translations in m, rotations in deg).

    Parameters
    ----------
    ds : xarray.Dataset
        Run record (see :mod:`mjship.io.records`).
    path : str or pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The PNG written.
    """
    t = ds["time"].values
    var = "displacement" if "displacement" in ds else "position"
    x = ds[var].values
    fig = Figure(figsize=(10, 8), layout="constrained")
    axes = fig.subplots(3, 2, sharex=True)
    for i, name in enumerate(DOF_NAMES):
        ax = axes[i % 3, i // 3]
        y = x[:, i] * _dof_scale(i)
        ax.plot(t, y, lw=1.0)
        ax.set_ylabel(f"{name} [{_UNITS[i]}]")
        ax.grid(alpha=0.3)
        # 1 m or 1 degree: translations and rotations below a nanometre/nanodegree are round-off
        _flatten_roundoff(ax, y, 1.0, name)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(_title(ds, "motions about the equilibrium" if var == "displacement"
                        else "position of G and Euler angles"))
    return _save(fig, path)


def plot_forces(ds, path):
    """Six panels: each plugin's force (earth frame) [N] and moment about G [N m] against time.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record (see :mod:`mjship.io.records`).
    path : str or pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The PNG written.
    """
    t = ds["time"].values
    f = ds["force"].values
    plugins = [str(p) for p in ds["plugin"].values]
    fig = Figure(figsize=(10, 8), layout="constrained")
    axes = fig.subplots(3, 2, sharex=True)
    fscale = float(np.nanmax(np.abs(f[:, :, :3]))) if f.size else 0.0
    mscale = float(np.nanmax(np.abs(f[:, :, 3:]))) if f.size else 0.0
    for i, name in enumerate(("Fx", "Fy", "Fz", "Mx", "My", "Mz")):
        ax = axes[i % 3, i // 3]
        for j, p in enumerate(plugins):
            ax.plot(t, f[:, j, i], lw=1.0, label=p)
        ax.set_ylabel(f"{name} [{_FORCE_UNITS[i]}]")
        ax.grid(alpha=0.3)
        _flatten_roundoff(ax, f[:, :, i], fscale if i < 3 else mscale, name)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    if plugins:
        axes[0, 0].legend(fontsize=7, loc="best")
    fig.suptitle(_title(ds, "plugin forces (earth frame), moments about G"))
    return _save(fig, path)


def _output_groups(ds):
    """out_<plugin>_<name> variables grouped by plugin (longest plugin name that matches)."""
    names = ds["plugin"].values if "plugin" in ds.coords else []
    plugins = sorted((str(p) for p in names), key=len, reverse=True)
    groups = {}
    for v in ds.data_vars:
        v = str(v)
        if not v.startswith("out_") or ds[v].dims != ("time",):
            continue
        rest = v[4:]
        owner = next((p for p in plugins if rest.startswith(p + "_")), "outputs")
        label = rest[len(owner) + 1:] if owner != "outputs" else rest
        groups.setdefault(owner, []).append((label, v))
    return groups


def unit_label(name, units):
    """Axis label ``name [units]`` from a variable's ``units`` attribute: dimensionless ("1",
    "-", "") reads ``[-]``; a missing or "unknown" attribute says so instead of leaving the name
    bare."""
    u = "" if units is None else str(units).strip()
    if u in ("1", "-", "dimensionless"):
        u = "-"
    elif u in ("", "unknown", "?"):
        u = "units not recorded"
    return f"{name} [{u}]"


OUTPUTS_PER_PAGE = 24


def output_figures(ds, owner, items, per_page=OUTPUTS_PER_PAGE):
    """Figures of a plugin's recorded outputs, one panel per output, every output drawn: a grid
    sized to the count (up to three columns), a further page for every ``per_page`` outputs.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record.
    owner : str
        The plugin (figure title).
    items : list of (label, variable)
        The outputs, as :func:`_output_groups` gives them.
    per_page : int
        Most panels on one figure.

    Returns
    -------
    list of matplotlib.figure.Figure
        One figure per page, each panel's y label naming the output and its unit.
    """
    t = ds["time"].values
    pages = [items[i:i + per_page] for i in range(0, len(items), per_page)] or [[]]
    figs = []
    for k, page in enumerate(pages):
        n = max(len(page), 1)
        cols = 1 if n <= 3 else (2 if n <= 8 else 3)
        rows = int(np.ceil(n / cols))
        fig = Figure(figsize=(10 if cols < 3 else 13, 2.0 + 1.8 * rows), layout="constrained")
        axes = np.atleast_1d(fig.subplots(rows, cols, sharex=True, squeeze=False)).ravel()
        for ax, (label, v) in zip(axes, page):
            ax.plot(t, ds[v].values, lw=1.0)
            ax.set_ylabel(unit_label(label, ds[v].attrs.get("units")), fontsize=8)
            ax.grid(alpha=0.3)
        for ax in axes[len(page):]:
            ax.set_visible(False)
        for ax in axes[max(len(page) - cols, 0):len(page)]:
            ax.set_xlabel("time [s]")
            ax.tick_params(axis="x", labelbottom=True)   # above an empty cell of the last row
        what = f"{owner} outputs"
        if len(pages) > 1:
            what += f" (page {k + 1} of {len(pages)}, {len(items)} outputs)"
        fig.suptitle(_title(ds, what))
        figs.append(fig)
    return figs


def plot_outputs(ds, owner, items, path, per_page=OUTPUTS_PER_PAGE):
    """Every recorded output of a plugin, one panel each (:func:`output_figures`): ``path``
    holds the first page, ``<stem>_2<suffix>``... the further ones.

    Returns
    -------
    list of pathlib.Path
        The PNGs written, first page first.
    """
    path = Path(path)
    out = []
    for k, fig in enumerate(output_figures(ds, owner, items, per_page)):
        p = path if k == 0 else path.with_name(f"{path.stem}_{k + 1}{path.suffix}")
        out.append(_save(fig, p))
    return out


def plot_wave_elevation(ds, sea, path):
    """Wave elevation at the mean position of G, with heave, against time.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record.
    sea : mjship.waves.Sea
        The record's sea.
    path : str or pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The PNG written.
    """
    t = ds["time"].values
    p = ds["position"].values
    x0, y0 = float(np.mean(p[:, 0])), float(np.mean(p[:, 1]))
    te = t
    eta = sea.elevation_series(t, x0, y0)
    fig = Figure(figsize=(10, 3.5), layout="constrained")
    ax = fig.subplots()
    ax.plot(te, eta, lw=1.0, label=f"wave elevation at x = {x0:.1f} m, y = {y0:.1f} m")
    if "displacement" in ds:
        ax.plot(t, ds["displacement"].values[:, 2], lw=1.0, label="heave")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("elevation, heave [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(_title(ds, "sea at the ship"))
    return _save(fig, path)




def plot_record(ds, outdir, prefix=""):
    """Time-series plots of a record: motions, plugin forces, the wave elevation at the ship
    (when the record has a sea) and each plugin's recorded outputs.

    Parameters
    ----------
    ds : xarray.Dataset or str or pathlib.Path
        Run record, or the path of its netCDF file (at least two time steps).
    outdir : str or pathlib.Path
        Directory for the PNG files.
    prefix : str
        Prefix of the file names.

    Returns
    -------
    list of pathlib.Path
        The PNGs written.
    """
    if isinstance(ds, (str, Path)):
        ds = load_record(ds)
    if "time" not in ds.coords or ds.sizes.get("time", 0) < 2:
        raise InputError("the record needs at least two time steps to plot", field="time",
                         value=ds.sizes.get("time", 0))
    out = Path(outdir)
    paths = [plot_motions(ds, out / f"{prefix}motions.png")]
    if "force" in ds and ds.sizes.get("plugin", 0):
        paths.append(plot_forces(ds, out / f"{prefix}forces.png"))
    sea = sea_from_record(ds)
    if sea is not None:
        paths.append(plot_wave_elevation(ds, sea, out / f"{prefix}waves.png"))
    for owner, items in _output_groups(ds).items():
        paths.extend(plot_outputs(ds, owner, items, out / f"{prefix}outputs_{owner}.png"))
    return paths


# --------------------------------------------------------------------------------------------
# Time domain against frequency domain


def response_spectrum(t, x, segment=None):
    """One-sided response spectrum S(omega) [units^2 s/rad] of a uniformly sampled record by
    Welch's method (Hann window, 50 % overlap), so that the integral of S over omega equals the
    variance of x. ``segment``: segment length [s] (default: an eighth of the record, which
    trades frequency resolution for about 15 averaged segments)."""
    from scipy.signal import welch

    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if t.ndim != 1 or t.shape != x.shape or t.size < 16:
        raise InputError("t and x must be 1-D arrays of the same length (at least 16 samples)",
                         field="x", value=getattr(x, "shape", None))
    dt = np.diff(t)
    if np.any(np.abs(dt - dt[0]) > 1e-6 * dt[0]):
        raise InputError("the record must be uniformly sampled", field="t")
    fs = 1.0 / dt[0]
    nper = x.size // 8 if segment is None else int(round(segment * fs))
    nper = int(np.clip(nper, 16, x.size))
    f, s = welch(x, fs=fs, nperseg=nper, detrend="constant")
    return 2 * np.pi * f, s / (2 * np.pi)


def plot_response_spectrum(omega_sim, s_sim, omega_fd, s_fd, path, dof="Heave", units="m",
                           title=None, omega_label="omega [rad/s]"):
    """Response spectrum from a simulation beside the frequency-domain prediction, with the
    standard deviations sqrt(m0) of both in the legend."""
    omega_sim, s_sim = np.asarray(omega_sim, float), np.asarray(s_sim, float)
    omega_fd, s_fd = np.asarray(omega_fd, float), np.asarray(s_fd, float)
    sd_sim = np.sqrt(np.trapezoid(s_sim, omega_sim))
    sd_fd = np.sqrt(np.trapezoid(s_fd, omega_fd))
    fig = Figure(figsize=(7, 4.5), layout="constrained")
    ax = fig.subplots()
    ax.plot(omega_fd, s_fd, "k-", lw=1.5, label=f"frequency domain (sd {sd_fd:.4g} {units})")
    ax.plot(omega_sim, s_sim, "C0-", lw=1.0, label=f"simulation (sd {sd_sim:.4g} {units})")
    ax.set_xlabel(omega_label)
    ax.set_ylabel(f"S [{units}^2 s/rad]")
    ax.set_xlim(0, max(omega_fd.max(), omega_sim[s_sim > 1e-3 * s_sim.max()].max()
                       if np.any(s_sim > 0) else omega_fd.max()))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or f"{dof} response spectrum")
    return _save(fig, path)


def plot_rao_comparison(omega_sim, rao_sim, omega_fd, rao_fd, path, dof="Heave", units="m/m",
                        title=None, x_label="omega [rad/s]"):
    """RAO from regular-wave simulations (points) over the frequency-domain RAO (line).

    Complex arrays give amplitude and phase panels (phase in degrees, the sign convention of
    the inputs); real arrays give the amplitude only. The largest and mean relative amplitude
    deviations at the simulated frequencies are printed in the title."""
    omega_sim, omega_fd = np.asarray(omega_sim, float), np.asarray(omega_fd, float)
    rao_sim, rao_fd = np.asarray(rao_sim), np.asarray(rao_fd)
    if omega_sim.shape != rao_sim.shape or omega_fd.shape != rao_fd.shape:
        raise InputError("each RAO must have the shape of its frequency array", field="rao_sim",
                         value=(rao_sim.shape, omega_sim.shape))
    order = np.argsort(omega_fd)
    amp_fd_at_sim = np.interp(omega_sim, omega_fd[order], np.abs(rao_fd)[order])
    dev = np.abs(np.abs(rao_sim) - amp_fd_at_sim) / np.where(amp_fd_at_sim > 0, amp_fd_at_sim, 1)
    complex_ = np.iscomplexobj(rao_sim) and np.iscomplexobj(rao_fd)
    fig = Figure(figsize=(7, 6 if complex_ else 4.5), layout="constrained")
    axes = np.atleast_1d(fig.subplots(2 if complex_ else 1, 1, sharex=True))
    ax = axes[0]
    ax.plot(omega_fd[order], np.abs(rao_fd)[order], "k-", lw=1.5, label="frequency domain")
    ax.plot(omega_sim, np.abs(rao_sim), "C3o", ms=5, label="time domain (regular waves)")
    ax.set_ylabel(f"|{dof}| [{units}]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if complex_:
        axes[1].plot(omega_fd[order], np.degrees(np.angle(rao_fd[order])), "k-", lw=1.5)
        axes[1].plot(omega_sim, np.degrees(np.angle(rao_sim)), "C3o", ms=5)
        axes[1].set_ylabel("phase [deg]")
        axes[1].set_ylim(-185, 185)
        axes[1].grid(alpha=0.3)
    axes[-1].set_xlabel(x_label)
    ax.set_title((title or f"{dof} RAO") +
                 f"\namplitude deviation: mean {100 * dev.mean():.2f} %, "
                 f"largest {100 * dev.max():.2f} %",
                 fontsize=10)
    return _save(fig, path)
