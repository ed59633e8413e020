"""Long-term response statistics from a wave scatter diagram (Hs x period occurrence table).

Cycle-weighted mixture of Rayleigh laws over the sea states (Lee 1976 p. 18; Ochi 1978) and the
probability of exceedance in an exposure time (Poisson up-crossings). See docs/theory/waves.md.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import optimize

from mjship.errors import InputError
from mjship.waves.spectra import convert_period, make_spectrum


@dataclass
class ScatterDiagram:
    """Wave scatter diagram: occurrences of (Hs, period) classes.

    Parameters
    ----------
    hs : array_like, shape (n,)
        Hs class midpoints [m], positive and increasing.
    period : array_like, shape (m,)
        Period class midpoints [s], positive and increasing.
    counts : array_like, shape (n, m)
        Occurrences (any scale), finite, >= 0, not all zero.
    kind : {"tz", "tp", "t1"}, optional
        Which characteristic period ``period`` holds.
    source : str, optional
        File name, for error messages.
    """

    hs: np.ndarray
    period: np.ndarray
    counts: np.ndarray
    kind: str = "tz"
    source: str = ""

    def __post_init__(self):
        self.hs = np.asarray(self.hs, dtype=float)
        self.period = np.asarray(self.period, dtype=float)
        self.counts = np.asarray(self.counts, dtype=float)
        if self.counts.shape != (self.hs.size, self.period.size):
            raise InputError("counts must be (n_hs, n_period)", file=self.source or None,
                             field="counts", value=self.counts.shape)
        if np.any(self.hs <= 0) or np.any(self.period <= 0):
            raise InputError("Hs and period classes must be positive", file=self.source or None,
                             field="hs/period", value=(self.hs.min(), self.period.min()))
        if np.any(np.diff(self.hs) <= 0) or np.any(np.diff(self.period) <= 0):
            raise InputError("Hs and period classes must increase", file=self.source or None,
                             field="hs/period", value="not monotonic")
        if not np.all(np.isfinite(self.counts)) or np.any(self.counts < 0):
            raise InputError("occurrences must be finite and >= 0", file=self.source or None,
                             field="counts", value=float(np.nanmin(self.counts)))
        if not self.counts.sum() > 0:
            raise InputError("scatter diagram is empty", file=self.source or None,
                             field="counts", value=0)
        if self.kind not in ("tp", "tz", "t1"):
            raise InputError("period kind must be tp, tz or t1", file=self.source or None,
                             field="period", value=self.kind)

    @property
    def probability(self):
        """Occurrence probability of each cell, counts / counts.sum(), shape (n_hs, n_period)."""
        return self.counts / self.counts.sum()


def read_scatter(path):
    """Read a scatter diagram from CSV.

    Format (as assets/waves/north_atlantic_iacs34_rev2.csv): ``#`` comment lines, a header row
    whose first cell ends in the period kind after a backslash or ``/`` (e.g. ``hs/tz``;
    default tz) followed by the period class midpoints [s], then one row per Hs class: Hs [m]
    and the occurrences.

    Parameters
    ----------
    path : str or Path
        CSV file.

    Returns
    -------
    ScatterDiagram
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("scatter diagram not found", file=str(path), field="file",
                         value=str(path))
    rows = [ln.strip() for ln in path.read_text().splitlines()
            if ln.strip() and not ln.lstrip().startswith("#")]
    if len(rows) < 2:
        raise InputError("scatter diagram needs a header row and data rows", file=str(path),
                         field="rows", value=len(rows))
    head = [c.strip() for c in rows[0].split(",")]
    kind = head[0].lower().split("\\")[-1].split("/")[-1].strip() or "tz"
    try:
        period = np.array([float(c) for c in head[1:]])
        data = np.array([[float(c) for c in r.split(",")] for r in rows[1:]])
    except ValueError as exc:
        raise InputError(f"non-numeric cell ({exc})", file=str(path), field="cell", value=None)
    if data.shape[1] != period.size + 1:
        raise InputError("every row needs Hs plus one value per period class", file=str(path),
                         field="columns", value=data.shape[1])
    return ScatterDiagram(data[:, 0], period, data[:, 1:], kind, str(path))


def cell_moments(scatter, rao=None, spectrum="jonswap", gamma=3.3, omega=None):
    """Response moments m0 and m2 in every cell of a scatter diagram.

    Each cell's sea state is the named spectrum with its Hs and the cell period converted to Tp
    ("pm" uses the two-parameter Bretschneider form); moments by trapezoid rule on ``omega``.

    Parameters
    ----------
    scatter : ScatterDiagram
        Occurrence table of the sea states.
    rao : callable, optional
        omega [rad/s] -> response amplitude operator H(omega) (complex or magnitude) [unit/m];
        default 1 (the wave elevation itself).
    spectrum : str, optional
        Spectral family for :func:`~mjship.waves.spectra.make_spectrum`.
    gamma : float, optional
        JONSWAP peak enhancement.
    omega : array_like, optional
        Frequency grid [rad/s]; default 0.05 .. 5 rad/s, 2000 points (the truncation loses
        < 1e-3 of m0 for Tp > 4 s).

    Returns
    -------
    m0, m2 : ndarray, shape (n_hs, n_period)
        [unit^2] and [unit^2 rad^2/s^2]; zero in empty cells.
    """
    w = np.linspace(0.05, 5.0, 2000) if omega is None else np.asarray(omega, dtype=float)
    h2 = np.ones_like(w) if rao is None else np.abs(np.asarray(rao(w), dtype=complex)) ** 2
    m0 = np.zeros(scatter.counts.shape)
    m2 = np.zeros_like(m0)
    g = gamma if spectrum == "jonswap" else 1.0
    for j, t in enumerate(scatter.period):
        tp = convert_period(t, scatter.kind, "tp", spectrum, g)
        for i, hs in enumerate(scatter.hs):
            if scatter.counts[i, j] == 0:
                continue
            s = make_spectrum("bretschneider" if spectrum == "pm" else spectrum, hs=hs, tp=tp,
                              gamma=gamma)(w) * h2
            m0[i, j] = np.trapezoid(s, w)
            m2[i, j] = np.trapezoid(w * w * s, w)
    return m0, m2


def long_term_exceedance(scatter, levels, m0=None, m2=None, **kw):
    """Long-term probability that a random response amplitude exceeds each level.

    Q(x) = sum_ij p_ij nu_ij exp(-x^2 / (2 m0_ij)) / sum_ij p_ij nu_ij, with nu = sqrt(m2/m0)/(2 pi)
    the zero up-crossing rate: a cycle-weighted mixture of Rayleigh laws (Ochi 1978; Lee 1976).

    Parameters
    ----------
    scatter : ScatterDiagram
        Occurrence table of the sea states.
    levels : float or array_like
        Amplitude levels x [unit].
    m0, m2 : ndarray, optional
        Response moments per cell (n_hs, n_period) from :func:`cell_moments`; computed from
        ``kw`` when omitted.
    **kw
        Passed to :func:`cell_moments` (``rao``, ``spectrum``, ``gamma``, ``omega``).

    Returns
    -------
    ndarray
        Q(x) [-], one value per level.
    """
    if m0 is None:
        m0, m2 = cell_moments(scatter, **kw)
    p = scatter.probability
    used = (p > 0) & (m0 > 0)
    nu = np.zeros_like(m0)
    nu[used] = np.sqrt(m2[used] / m0[used]) / (2 * np.pi)
    x = np.atleast_1d(np.asarray(levels, dtype=float))
    e = np.exp(-x[:, None] ** 2 / (2 * m0[used][None, :]))
    w = (p * nu)[used]
    return (e @ w) / w.sum()


def exceedance_in_time(scatter, levels, duration, m0=None, m2=None, **kw):
    """Probability that a level is exceeded at least once in an exposure time.

    P_D(x) = 1 - exp(-D sum_ij p_ij nu_ij exp(-x^2 / (2 m0_ij))) (Poisson up-crossings).

    Parameters
    ----------
    scatter : ScatterDiagram
        Occurrence table of the sea states.
    levels : float or array_like
        Amplitude levels x [unit].
    duration : float
        Exposure time D [s].
    m0, m2 : ndarray, optional
        Response moments per cell (n_hs, n_period) from :func:`cell_moments`; computed from
        ``kw`` when omitted.
    **kw
        Passed to :func:`cell_moments` (``rao``, ``spectrum``, ``gamma``, ``omega``).

    Returns
    -------
    ndarray
        P_D(x) [-], one value per level.
    """
    if m0 is None:
        m0, m2 = cell_moments(scatter, **kw)
    p = scatter.probability
    used = (p > 0) & (m0 > 0)
    nu = np.sqrt(m2[used] / m0[used]) / (2 * np.pi)
    x = np.atleast_1d(np.asarray(levels, dtype=float))
    rate = np.exp(-x[:, None] ** 2 / (2 * m0[used][None, :])) @ (p[used] * nu)
    return -np.expm1(-float(duration) * rate)


def level_for_probability(scatter, q, m0=None, m2=None, **kw):
    """Amplitude level x with long-term exceedance Q(x) = q.

    Parameters
    ----------
    scatter : ScatterDiagram
        Occurrence table of the sea states.
    q : float
        Probability in (0, 1), e.g. 1e-8, the classical lifetime design level.
    m0, m2 : ndarray, optional
        Response moments per cell (n_hs, n_period) from :func:`cell_moments`; computed from
        ``kw`` when omitted.
    **kw
        Passed to :func:`cell_moments` (``rao``, ``spectrum``, ``gamma``, ``omega``).

    Returns
    -------
    float
        x [unit].
    """
    if m0 is None:
        m0, m2 = cell_moments(scatter, **kw)
    if not 0 < q < 1:
        raise InputError("probability must lie in (0, 1)", field="q", value=q)
    f = lambda lx: np.log(long_term_exceedance(scatter, [np.exp(lx)], m0, m2)[0]) - np.log(q)
    hi = np.sqrt(2 * m0.max() * np.log(1 / q)) * 2 + 1
    return float(np.exp(optimize.brentq(f, np.log(1e-6), np.log(hi), xtol=1e-12)))
