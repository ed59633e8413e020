"""Plots of sea states: spectra, time series and the directional spectrum as a polar plot
(Goodrich's presentation of the Weather Reporter buoy spectrum, 1963 notes Fig. 4)."""
from __future__ import annotations

import numpy as np


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot_spectra(spectra, path, omega=None, labels=None, title="Wave spectra"):
    """Plot S(omega) of one or more spectra into a PNG.

    Parameters
    ----------
    spectra : callable or list of callable
        Spectra S(omega) [m^2 s/rad].
    path : str or Path
        Output image file.
    omega : array_like, optional
        Frequencies [rad/s]; default 0.05 .. 3 rad/s.
    labels : list of str, optional
        Legend entries; default each spectrum's ``name``.
    title : str, optional
        Axes title.

    Returns
    -------
    str or Path
        ``path``.
    """
    plt = _plt()
    spectra = spectra if isinstance(spectra, (list, tuple)) else [spectra]
    w = np.linspace(0.05, 3.0, 600) if omega is None else np.asarray(omega)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for i, s in enumerate(spectra):
        lab = labels[i] if labels else getattr(s, "name", f"spectrum {i}")
        ax.plot(w, s(w), label=lab)
    ax.set_xlabel("omega [rad/s]")
    ax.set_ylabel("S(omega) [m^2 s/rad]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_time_series(t, eta, path, title="Wave elevation", ylabel="eta [m]"):
    """Plot a time series (e.g. the wave elevation) into a PNG.

    Parameters
    ----------
    t : array_like
        Times [s].
    eta : array_like
        Values on ``t`` (elevation [m] by default).
    path : str or Path
        Output image file.
    title, ylabel : str, optional
        Axes title and y label.

    Returns
    -------
    str or Path
        ``path``.
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.plot(t, eta, lw=0.7)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_directional(spectrum, spreading, mean_direction, path, omega_max=2.0,
                     title="Directional spectrum S(omega) D(theta)"):
    """Polar plot of the directional spectrum S(omega) D(theta - mean_direction) into a PNG.

    Radius omega, angle the direction the waves travel towards (0 = +x, earth frame).

    Parameters
    ----------
    spectrum : callable
        Spectrum S(omega) [m^2 s/rad].
    spreading : Spreading or None
        Spreading D [1/rad]; None draws a narrow Gaussian (0.02 rad) for a long-crested sea.
    mean_direction : float
        Mean direction of travel [rad] (pi = head seas).
    path : str or Path
        Output image file.
    omega_max : float, optional
        Largest plotted frequency [rad/s].
    title : str, optional
        Figure title.

    Returns
    -------
    str or Path
        ``path``.
    """
    plt = _plt()
    w = np.linspace(0.02, omega_max, 160)
    th = np.linspace(-np.pi, np.pi, 361)
    W, TH = np.meshgrid(w, th)
    if spreading is None:
        d = np.exp(-0.5 * (np.angle(np.exp(1j * (TH - mean_direction))) / 0.02) ** 2) / (
            0.02 * np.sqrt(2 * np.pi))
    else:
        d = spreading(TH - mean_direction)
    E = spectrum(W.ravel()).reshape(W.shape) * d
    fig = plt.figure(figsize=(5.5, 5))
    ax = fig.add_subplot(projection="polar")
    pc = ax.pcolormesh(TH, W, E, shading="auto", cmap="viridis")
    fig.colorbar(pc, ax=ax, label="S(omega, theta) [m^2 s/rad^2]", shrink=0.75)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("radius: omega [rad/s]; angle: direction of travel [deg]", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
