"""One-sided wave spectra S(omega) [m^2 s / rad], omega in rad/s; m0 = integral S d omega.

Pierson-Moskowitz (1964, as Lee 1976 eq. 16), Bretschneider / ITTC (1978) two-parameter,
JONSWAP (Hasselmann et al. 1973, scaled to m0 = Hs^2/16 exactly) and tabulated spectra, with
the period conversions Tp, T1, Tz. See docs/theory/waves.md.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy import integrate, special

from mjship.conventions import G
from mjship.errors import InputError

ALPHA_PM = 0.0081  # Phillips constant of the Pierson-Moskowitz spectrum


def _positive(value, field):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError("must be a positive number", field=field, value=value)
    if not (v > 0 and np.isfinite(v)):
        raise InputError("must be a positive finite number", field=field, value=value)
    return v


class Spectrum:
    """Base of the parametric spectra: ``S(omega)`` via ``__call__``; moments by quadrature.

    Calling an instance with omega [rad/s] (scalar or array) returns the one-sided density
    S(omega) [m^2 s/rad], zero for omega <= 0. Subclasses set ``hs`` [m] and ``tp`` [s] and
    define ``_density``.
    """

    name = "spectrum"
    hs: float
    tp: float

    def __call__(self, omega):
        w = np.asarray(omega, dtype=float)
        out = np.zeros_like(w)
        pos = w > 0
        out[pos] = self._density(w[pos])
        return out

    @property
    def wp(self):
        """Peak frequency omega_p = 2 pi / Tp [rad/s]."""
        return 2 * np.pi / self.tp

    def _support(self):
        """Frequency range holding all but ~1e-7 of the variance (for quadrature and sampling)."""
        return 0.25 * self.wp, 40.0 * self.wp

    def moment(self, n, omega_max=None, omega_min=0.0):
        """Spectral moment m_n = integral omega^n S(omega) d omega over [omega_min, omega_max].

        m_n for n >= 4 diverges for the omega^-5 tail: pass omega_max (Lee 1976 suggests 3 rad/s
        for ships longer than 30 m).

        Parameters
        ----------
        n : int or float
            Order of the moment.
        omega_max : float, optional
            Upper integration limit [rad/s]; None integrates to infinity (needs n < 4).
        omega_min : float, optional
            Lower integration limit [rad/s], default 0.

        Returns
        -------
        float
            m_n [m^2 (rad/s)^n].

        Raises
        ------
        InputError
            If n >= 4 and omega_max is None.
        """
        lo, hi = self._support()
        lo = max(lo, omega_min)
        if omega_max is None:
            if n >= 4:
                raise InputError("m_n for n >= 4 diverges for a w^-5 tail; give omega_max",
                                 field="omega_max", value=None)
            upper = np.inf
        else:
            upper = float(omega_max)
        f = lambda w: w ** n * float(self(np.array([w]))[0])
        pts = [p for p in (self.wp, 2 * self.wp) if lo < p < min(hi, upper)]
        val, _ = integrate.quad(f, lo, min(hi, upper), points=pts or None, limit=200,
                                epsabs=0, epsrel=1e-11)
        if upper > hi:
            val += integrate.quad(f, hi, upper, limit=200, epsabs=0, epsrel=1e-10)[0]
        return val

    @property
    def m0(self):
        """Zeroth moment m0 = Hs^2 / 16 [m^2] (exact for the normalised parametric forms)."""
        return self.hs ** 2 / 16.0

    @property
    def t1(self):
        """Mean period T1 = 2 pi m0 / m1 [s]."""
        return 2 * np.pi * self.moment(0) / self.moment(1)

    @property
    def tz(self):
        """Mean zero-upcrossing period Tz = 2 pi sqrt(m0 / m2) [s]."""
        return 2 * np.pi * np.sqrt(self.moment(0) / self.moment(2))

    def describe(self):
        """Summary of the spectrum for reports.

        Returns
        -------
        dict
            ``spectrum`` (name), ``hs`` [m], ``tp``, ``t1``, ``tz`` [s].
        """
        return {"spectrum": self.name, "hs": self.hs, "tp": self.tp, "t1": self.t1, "tz": self.tz}


class Bretschneider(Spectrum):
    """Two-parameter Bretschneider / ITTC spectrum (Lee 1976 eq. 16; ITTC 1978).

    S(omega) = c1 omega^-5 exp(-c2 omega^-4), c1 = 5/16 Hs^2 omega_p^4, c2 = 5/4 omega_p^4.

    Parameters
    ----------
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].
    """

    name = "bretschneider"

    def __init__(self, hs, tp):
        self.hs = _positive(hs, "hs")
        self.tp = _positive(tp, "tp")
        self.c1 = 5.0 / 16.0 * self.hs ** 2 * self.wp ** 4
        self.c2 = 1.25 * self.wp ** 4

    def _density(self, w):
        return self.c1 * w ** -5 * np.exp(-self.c2 * w ** -4)

    def moment(self, n, omega_max=None, omega_min=0.0):
        """Spectral moment m_n, in closed form when the whole axis is integrated.

        m_n = c1/4 c2^((n-4)/4) Gamma(1 - n/4) for n < 4 over [0, inf); otherwise by quadrature
        as :meth:`Spectrum.moment`.

        Parameters
        ----------
        n : int or float
            Order of the moment.
        omega_max : float, optional
            Upper integration limit [rad/s]; None for infinity.
        omega_min : float, optional
            Lower integration limit [rad/s], default 0.

        Returns
        -------
        float
            m_n [m^2 (rad/s)^n].
        """
        if omega_max is None and omega_min == 0.0 and n < 4:
            return self.c1 / 4 * self.c2 ** ((n - 4) / 4) * special.gamma(1 - n / 4)
        return super().moment(n, omega_max, omega_min)


class PiersonMoskowitz(Bretschneider):
    """Pierson-Moskowitz spectrum (Pierson & Moskowitz 1964; Lee 1976 eq. 16).

    S = 0.78 omega^-5 exp(-3.12 / (Hs^2 omega^4)), i.e. Phillips constant alpha = 0.0081.
    One parameter: give hs or tp, the other follows from omega_p = (4/5 C2)^(1/4),
    C2 = 4 alpha g^2 / Hs^2.

    Parameters
    ----------
    hs : float, optional
        Significant wave height [m].
    tp : float, optional
        Peak period [s]. Exactly one of ``hs`` and ``tp`` must be given.
    g : float, optional
        Gravitational acceleration [m/s^2].
    """

    name = "pierson_moskowitz"

    def __init__(self, hs=None, tp=None, g=G):
        if (hs is None) == (tp is None):
            raise InputError("Pierson-Moskowitz takes exactly one of hs or tp (it is a "
                             "one-parameter spectrum; use bretschneider for both)", field="hs",
                             value=hs)
        if hs is not None:
            hs = _positive(hs, "hs")
            wp = (0.8 * 4 * ALPHA_PM * g ** 2 / hs ** 2) ** 0.25
            tp = 2 * np.pi / wp
        else:
            tp = _positive(tp, "tp")
            wp = 2 * np.pi / tp
            hs = np.sqrt(4 * ALPHA_PM * g ** 2 / (1.25 * wp ** 4))
        super().__init__(hs, tp)


class Jonswap(Spectrum):
    """JONSWAP spectrum (Hasselmann et al. 1973) normalised to m0 = Hs^2/16 exactly.

    Bretschneider shape times gamma^r, r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
    scaled so that its zeroth moment is Hs^2/16.

    Parameters
    ----------
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].
    gamma : float, optional
        Peak enhancement factor, 1 <= gamma <= 20 (3.3 the JONSWAP mean).
    sigma_a, sigma_b : float, optional
        Peak widths below / above omega_p (0.07, 0.09).
    """

    name = "jonswap"

    def __init__(self, hs, tp, gamma=3.3, sigma_a=0.07, sigma_b=0.09):
        self.hs = _positive(hs, "hs")
        self.tp = _positive(tp, "tp")
        self.gamma = _positive(gamma, "gamma")
        if not 1.0 <= self.gamma <= 20.0:
            raise InputError("JONSWAP gamma must lie in [1, 20]", field="gamma", value=gamma)
        self.sigma_a = _positive(sigma_a, "sigma_a")
        self.sigma_b = _positive(sigma_b, "sigma_b")
        self._base = Bretschneider(self.hs, self.tp)
        self.scale = 1.0 / _jonswap_shape_m0(self.gamma, self.sigma_a, self.sigma_b)

    def _density(self, w):
        wp = self.wp
        sigma = np.where(w <= wp, self.sigma_a, self.sigma_b)
        r = np.exp(-((w - wp) ** 2) / (2 * sigma ** 2 * wp ** 2))
        return self.scale * self._base._density(w) * self.gamma ** r


@lru_cache(maxsize=256)
def _jonswap_shape_m0(gamma, sigma_a, sigma_b):
    """m0 of the un-normalised JONSWAP shape divided by that of Bretschneider (dimensionless:
    computed for wp = 1, Hs = 4 so that the Bretschneider m0 is 1)."""
    c1, c2 = 5.0 / 16.0 * 16.0, 1.25

    def f(w):
        s = sigma_a if w <= 1 else sigma_b
        return c1 * w ** -5 * np.exp(-c2 * w ** -4) * gamma ** np.exp(-(w - 1) ** 2 / (2 * s * s))

    parts = [(0.2, 1 - 6 * sigma_a), (1 - 6 * sigma_a, 1.0), (1.0, 1 + 6 * sigma_b),
             (1 + 6 * sigma_b, 40.0)]
    total = sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-12, limit=200)[0] for a, b in parts)
    # tail beyond 40 wp, where gamma^r = 1: closed form of the Bretschneider tail
    total += c1 / (4 * c2) * -np.expm1(-c2 * 40.0 ** -4)
    return total


class TabulatedSpectrum(Spectrum):
    """User spectrum from a table, linear in between the rows and zero outside.

    Hs = 4 sqrt(m0) (trapezoidal m0) and Tp (the period of the table's peak) follow from the
    table.

    Parameters
    ----------
    omega : array_like
        Frequencies [rad/s], >= 0 and strictly increasing, at least 3 rows.
    density : array_like
        S(omega) [m^2 s/rad], >= 0 and not all zero, same length as ``omega``.
    file : str, optional
        Source file name, only used in error messages.
    """

    name = "table"

    def __init__(self, omega, density, file=None):
        w = np.asarray(omega, dtype=float).ravel()
        s = np.asarray(density, dtype=float).ravel()
        if w.size != s.size or w.size < 3:
            raise InputError("spectrum table needs >= 3 (omega, S) rows of equal length",
                             file=file, field="omega", value=w.size)
        if not np.all(np.isfinite(w)) or not np.all(np.isfinite(s)):
            raise InputError("spectrum table holds NaN or inf", file=file, field="S",
                             value="non-finite")
        bad = np.nonzero(np.diff(w) <= 0)[0]
        if bad.size:
            raise InputError("spectrum table frequencies must increase strictly (row "
                             f"{bad[0] + 1} -> {bad[0] + 2})", file=file, field="omega",
                             value=w[bad[0]:bad[0] + 2].tolist())
        if w[0] < 0 or np.any(s < 0):
            raise InputError("spectrum table needs omega >= 0 and S >= 0", file=file,
                             field="S", value=float(s.min()))
        if not np.any(s > 0):
            raise InputError("spectrum table is all zero", file=file, field="S", value=0.0)
        self.omega_table, self.s_table = w, s
        self.hs = 4 * np.sqrt(np.trapezoid(s, w))
        self.tp = 2 * np.pi / w[np.argmax(s)] if w[np.argmax(s)] > 0 else np.inf

    def _density(self, w):
        return np.interp(w, self.omega_table, self.s_table, left=0.0, right=0.0)

    def _support(self):
        return max(self.omega_table[0], 1e-9), self.omega_table[-1]

    def moment(self, n, omega_max=None, omega_min=0.0):
        # exact for the piecewise-linear table on its own knots (plus the cut points)
        """Spectral moment m_n of the piecewise-linear table, exact by Gauss-Legendre per segment.

        Parameters
        ----------
        n : int
            Order of the moment.
        omega_max : float, optional
            Upper limit [rad/s]; None (or beyond the table) stops at the last row.
        omega_min : float, optional
            Lower limit [rad/s], default 0 (the first row if larger).

        Returns
        -------
        float
            m_n [m^2 (rad/s)^n].
        """
        hi = self.omega_table[-1] if omega_max is None else min(float(omega_max), self.omega_table[-1])
        lo = max(omega_min, self.omega_table[0])
        w = self.omega_table[(self.omega_table > lo) & (self.omega_table < hi)]
        w = np.concatenate([[lo], w, [hi]])
        # integrate w^n (linear S) exactly with 4-point Gauss-Legendre on each segment
        x, q = np.polynomial.legendre.leggauss(max(2, (n + 3) // 2 + 1))
        a, b = w[:-1, None], w[1:, None]
        pts = 0.5 * (b - a) * x + 0.5 * (a + b)
        return float(np.sum(0.5 * (b - a) * q * pts ** n * self(pts)))

    @property
    def m0(self):
        """Zeroth moment of the piecewise-linear table [m^2]."""
        return self.moment(0)


_NAMES = {"jonswap": Jonswap, "pm": PiersonMoskowitz, "pierson_moskowitz": PiersonMoskowitz,
          "pierson-moskowitz": PiersonMoskowitz, "bretschneider": Bretschneider,
          "ittc": Bretschneider, "issc": Bretschneider}

# Mean-period ratios of the two-parameter Bretschneider shape (closed form, see module doc).
T1_OVER_TP_BRETSCHNEIDER = 1.25 ** -0.25 / special.gamma(0.75)
TZ_OVER_TP_BRETSCHNEIDER = (1.25 * np.pi) ** -0.25


def period_ratios(name="jonswap", gamma=3.3, sigma_a=0.07, sigma_b=0.09):
    """Mean-period ratios of a spectral family (independent of Hs).

    Parameters
    ----------
    name : str, optional
        Family: "jonswap", "pm", "bretschneider", "ittc", ... (case-insensitive).
    gamma : float, optional
        JONSWAP peak enhancement; gamma = 1 gives the Bretschneider ratios.
    sigma_a, sigma_b : float, optional
        JONSWAP peak widths.

    Returns
    -------
    tuple of float
        (T1/Tp, Tz/Tp).

    Raises
    ------
    InputError
        For an unknown family.
    """
    return _period_ratios(str(name).lower(), float(gamma), float(sigma_a), float(sigma_b))


@lru_cache(maxsize=256)
def _period_ratios(key, gamma, sigma_a, sigma_b):
    if key in ("jonswap",) and gamma != 1.0:
        s = Jonswap(4.0, 2 * np.pi, gamma, sigma_a, sigma_b)
        return s.t1 / s.tp, s.tz / s.tp
    if key in _NAMES:
        return T1_OVER_TP_BRETSCHNEIDER, TZ_OVER_TP_BRETSCHNEIDER
    raise InputError(f"unknown spectrum (known: {sorted(_NAMES)})", field="spectrum", value=key)


def convert_period(value, source="tz", target="tp", name="jonswap", gamma=3.3,
                   sigma_a=0.07, sigma_b=0.09):
    """Convert a characteristic period between Tp, T1 and Tz for a spectral family.

    Parameters
    ----------
    value : float
        Period to convert [s].
    source, target : {"tp", "t1", "tz"}
        Kind of ``value`` and of the result.
    name : str, optional
        Spectral family (see :func:`period_ratios`).
    gamma, sigma_a, sigma_b : float, optional
        JONSWAP shape parameters.

    Returns
    -------
    float
        The period of kind ``target`` [s].
    """
    r1, rz = period_ratios(name, gamma, sigma_a, sigma_b)
    ratio = {"tp": 1.0, "t1": r1, "tz": rz}
    for k in (source, target):
        if k not in ratio:
            raise InputError("period kind must be tp, t1 or tz", field="period", value=k)
    return _positive(value, source) / ratio[source] * ratio[target]


def make_spectrum(name, hs=None, tp=None, tz=None, t1=None, gamma=3.3, sigma_a=0.07,
                  sigma_b=0.09, g=G):
    """Spectrum by name from Hs and one period.

    Parameters
    ----------
    name : str
        "jonswap", "pm" / "pierson_moskowitz", "bretschneider" / "ittc" / "issc".
    hs : float, optional
        Significant wave height [m]; required except for Pierson-Moskowitz.
    tp, tz, t1 : float, optional
        At most one characteristic period [s]; tz and t1 are converted to Tp with
        :func:`convert_period`. Pierson-Moskowitz takes hs or a period, not both.
    gamma, sigma_a, sigma_b : float, optional
        JONSWAP shape parameters.
    g : float, optional
        Gravitational acceleration [m/s^2] (Pierson-Moskowitz only).

    Returns
    -------
    Spectrum
        A :class:`Jonswap`, :class:`PiersonMoskowitz` or :class:`Bretschneider`.

    Raises
    ------
    InputError
        For an unknown name, several periods, or a missing hs / period.
    """
    key = str(name).lower()
    if key not in _NAMES:
        raise InputError(f"unknown spectrum (known: {sorted(_NAMES)})", field="spectrum",
                         value=name)
    given = {k: v for k, v in (("tp", tp), ("tz", tz), ("t1", t1)) if v is not None}
    if len(given) > 1:
        raise InputError("give one of tp, tz, t1", field="/".join(given), value=list(given.values()))
    if given:
        kind, val = next(iter(given.items()))
        tp = convert_period(val, kind, "tp", key, gamma if key == "jonswap" else 1.0,
                            sigma_a, sigma_b)
    cls = _NAMES[key]
    if cls is PiersonMoskowitz:
        if hs is not None and tp is not None:
            raise InputError("Pierson-Moskowitz is one-parameter: give hs or a period, not both "
                             "(use bretschneider for two parameters)", field="tp", value=tp)
        return PiersonMoskowitz(hs=hs, tp=tp, g=g)
    if hs is None:
        raise InputError("significant wave height missing", field="hs", value=None)
    if tp is None:
        raise InputError("a period (tp, tz or t1) is required", field="tp", value=None)
    if cls is Jonswap:
        return Jonswap(hs, tp, gamma, sigma_a, sigma_b)
    return Bretschneider(hs, tp)


__all__ = ["Spectrum", "Bretschneider", "PiersonMoskowitz", "Jonswap", "TabulatedSpectrum",
           "make_spectrum", "period_ratios", "convert_period"]
