"""Directional spreading D(theta) of short-crested seas, S(omega, theta) = S(omega) D(theta - theta0).

Both forms integrate to 1 over the circle (theta in rad, relative to the mean direction theta0):
- "cos2s": D = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^(2s)(theta/2), |theta| <= pi
  (Longuet-Higgins, Cartwright & Smith 1963; Mitsuyasu 1975). Goodrich (1963 seminar notes)
  fitted the buoy data of Weather Reporter with this cos^2s(theta/2) form and found s varying with
  frequency, up to about 15. Mean cos(theta) = s / (s + 1).
- "cosn": D = Gamma(n/2+1) / (sqrt(pi) Gamma(n/2+1/2)) cos^n(theta), |theta| <= pi/2
  (the ITTC / St. Denis-Pierson cos^2 for n = 2). Mean cos(theta) = Gamma(n/2+1)^2 /
  (Gamma(n/2+1/2) Gamma(n/2+3/2)) (closed form from the Beta integral).
"""
from __future__ import annotations

import numpy as np
from scipy import special

from mjship.errors import InputError


class Spreading:
    """Directional spreading function D(theta) [1/rad], unit integral over the circle.

    Calling an instance with theta [rad] relative to the mean direction returns D(theta).

    Parameters
    ----------
    kind : {"cos2s", "cosn"}, optional
        Form (aliases "cos-2s", "mitsuyasu"; "cos-n", "cos^n"); see the module docstring.
    s : float, optional
        Exponent of "cos2s", > 0 (default 10).
    n : float, optional
        Exponent of "cosn", > 0 (default 2, the ITTC cos^2).
    """

    def __init__(self, kind="cos2s", s=None, n=None):
        self.kind = str(kind).lower()
        if self.kind in ("cos2s", "cos-2s", "mitsuyasu"):
            self.kind = "cos2s"
            self.p = _param(s if s is not None else 10.0, "spreading_s")
            self.half_width = np.pi
            self.norm = np.exp(special.gammaln(self.p + 1) - special.gammaln(self.p + 0.5)) / (
                2 * np.sqrt(np.pi))
        elif self.kind in ("cosn", "cos-n", "cos^n"):
            self.kind = "cosn"
            self.p = _param(n if n is not None else 2.0, "spreading_n")
            self.half_width = np.pi / 2
            self.norm = np.exp(special.gammaln(self.p / 2 + 1) - special.gammaln(self.p / 2 + 0.5)
                               ) / np.sqrt(np.pi)
        else:
            raise InputError("spreading must be 'none', 'cos2s' or 'cosn'", field="spreading",
                             value=kind)

    def __call__(self, theta):
        """D(theta) [1/rad] for theta relative to the mean direction (any real value)."""
        th = np.angle(np.exp(1j * np.asarray(theta, dtype=float)))  # wrap to (-pi, pi]
        if self.kind == "cos2s":
            return self.norm * np.abs(np.cos(th / 2)) ** (2 * self.p)
        return np.where(np.abs(th) <= np.pi / 2, self.norm * np.abs(np.cos(th)) ** self.p, 0.0)

    def mean_cos(self):
        """First circular moment E[cos theta] under D (closed form, see the module docstring).

        Returns
        -------
        float
            s / (s + 1) for cos2s; Gamma(n/2+1)^2 / (Gamma(n/2+1/2) Gamma(n/2+3/2)) for cosn.
        """
        if self.kind == "cos2s":
            return self.p / (self.p + 1)
        m = self.p / 2
        return np.exp(2 * special.gammaln(m + 1) - special.gammaln(m + 0.5)
                      - special.gammaln(m + 1.5))

    def sample(self, rng, size):
        """Directions drawn from D by inverting its tabulated CDF (4001 points).

        Parameters
        ----------
        rng : numpy.random.Generator
            Random generator.
        size : int or tuple of int
            Number (shape) of samples.

        Returns
        -------
        ndarray
            Directions relative to the mean [rad], within +-half_width.
        """
        th = np.linspace(-self.half_width, self.half_width, 4001)
        d = self(th)
        cdf = np.concatenate([[0.0], np.cumsum(0.5 * (d[1:] + d[:-1]) * np.diff(th))])
        cdf /= cdf[-1]
        return np.interp(rng.random(size), cdf, th)

    def describe(self):
        """Summary for reports.

        Returns
        -------
        dict
            ``spreading`` (kind) and ``spreading_s`` or ``spreading_n`` (the exponent).
        """
        return {"spreading": self.kind, ("spreading_s" if self.kind == "cos2s" else "spreading_n"): self.p}


def _param(v, field):
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise InputError("spreading exponent must be a number", field=field, value=v)
    if not (x > 0 and np.isfinite(x)):
        raise InputError("spreading exponent must be positive", field=field, value=v)
    return x
