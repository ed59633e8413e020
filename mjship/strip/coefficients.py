"""Strip-theory radiation coefficients with forward speed (Salvesen, Tuck & Faltinsen 1970).

:class:`StripRadiation` is a mixin of :class:`mjship.strip.strip3d.StripModel`: the section
matrix t(x) = omega_e^2 a + i omega_e b is spread to 6 DOF about G by STF's levers,
T = sum dx P_f^T t P_r with P_r at x - i U/omega_e and P_f at x + i U/omega_e; A = Re T /
omega_e^2, B = Im T / omega_e. Surge rows and columns are zero (Lee 1976). See
docs/theory/strip_theory.md.
"""
from __future__ import annotations

import numpy as np


class StripRadiation:
    """Mixin: 6-DOF added mass and damping from the sections (needs ``x``, ``h`` and
    :class:`~mjship.strip.sectiondata.SectionData`)."""

    def _levers(self, sign_u_over_w):
        """P (ns, m, 3, 6): section modes from the 6 DOF; sign_u_over_w (m,) = +-U/omega."""
        ns, m = self.x.size, sign_u_over_w.size
        P = np.zeros((ns, m, 3, 6), dtype=complex)
        lever = self.x[:, None] + 1j * sign_u_over_w[None, :]
        P[:, :, 0, 1] = 1.0
        P[:, :, 0, 5] = lever
        P[:, :, 1, 2] = 1.0
        P[:, :, 1, 4] = -lever
        P[:, :, 2, 3] = 1.0
        return P

    def radiation(self, omega_e, speed, n_grid=None, data=None):
        """Added mass and damping at encounter frequencies and speed U (STF 1970).

        Parameters
        ----------
        omega_e : (m,) array, encounter frequencies [rad/s].
        speed : float, forward speed U [m/s].
        n_grid : int or None, interpolate the sections from a geometric grid of this many
            frequencies (default: solve at each distinct frequency).
        data : dict or None, precomputed section data (``SectionData._interp``).

        Returns
        -------
        A, B : (m, 6, 6) arrays [influenced i, radiating j] about G (NaN where omega_e <= 0).
        """
        we = np.asarray(omega_e, dtype=float).reshape(-1)
        d = self._interp(we, n_grid) if data is None else data
        w = d["omega"]
        t = w[None, :, None, None] ** 2 * d["a"] + 1j * w[None, :, None, None] * d["b"]
        ratio = speed / w
        Pr = self._levers(-ratio)
        Pf = self._levers(ratio)
        Tm = np.einsum("s,smki,smkl,smlj->mij", self.h, Pf, t, Pr, optimize=True)
        A = np.full((we.size, 6, 6), np.nan)
        B = np.full((we.size, 6, 6), np.nan)
        A[d["good"]] = Tm.real / w[:, None, None] ** 2
        B[d["good"]] = Tm.imag / w[:, None, None]
        return A, B

    def added_mass_inf(self, omega_ref=None):
        """Infinite-frequency added mass: the sections' a_inf strip-integrated (speed terms vanish).

        Parameters
        ----------
        omega_ref : float or None, frequency [rad/s] of a section solve when none is cached.

        Returns
        -------
        (6, 6) array about G.
        """
        d = next(iter(self._cache.values())) if self._cache else self.section_data(
            np.atleast_1d(omega_ref if omega_ref is not None else 1.0))
        P0 = self._levers(np.zeros(1))[:, 0].real
        return np.einsum("s,ski,skl,slj->ij", self.h, P0, d["a_inf"], P0)
