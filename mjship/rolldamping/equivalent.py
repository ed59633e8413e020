"""Equivalent linearisation of nonlinear roll damping and the frequency-domain hook.

Roll damping moment (opposing roll; phi_dot the roll velocity):
M = -(B1 phi_dot + B2 phi_dot |phi_dot| + B3 phi_dot^3); for harmonic roll phi = phi_a cos(omega t)
the linear coefficient dissipating the same energy per cycle is
B_eq = B1 + (8 / 3 pi) omega phi_a B2 + (3 / 4) omega^2 phi_a^2 B3 (Himeno 1981 eq. 15; Lin &
Kuang 2008 eq. 15; Vredeveldt & Journee 1993 sect. 3.3). Derivation: docs/theory/roll_damping.md.
"""
from __future__ import annotations

import numpy as np

from mjship.errors import InputError

ROLL = 3  # index of roll in DOF_NAMES


def equivalent_linear(omega, phi_a, b1=0.0, b2=0.0, b3=0.0):
    """Equivalent linear damping B_eq = B1 + 8/(3 pi) omega phi_a B2 + 3/4 omega^2 phi_a^2 B3
    (Himeno 1981 eq. 15).

    Parameters
    ----------
    omega : array_like
        Roll frequency [rad/s], > 0.
    phi_a : array_like
        Roll amplitude [rad], >= 0.
    b1, b2, b3 : float
        Linear [N m s/rad], quadratic [N m s^2/rad^2] and cubic [N m s^3/rad^3] coefficients.

    Returns
    -------
    numpy.ndarray
        B_eq [N m s/rad].
    """
    omega = np.asarray(omega, dtype=float)
    phi_a = np.asarray(phi_a, dtype=float)
    if np.any(phi_a < 0) or np.any(~np.isfinite(phi_a)):
        raise InputError("must be a finite amplitude >= 0", field="roll_amplitude", value=phi_a.ravel()[0].item())
    if np.any(omega <= 0):
        raise InputError("must be positive", field="omega", value=omega.ravel()[0].item())
    return b1 + 8.0 / (3.0 * np.pi) * omega * phi_a * b2 + 0.75 * omega ** 2 * phi_a ** 2 * b3


def fit_velocity_form(b_eq, omega, phi_a, cubic=False):
    """Inverse of :func:`equivalent_linear`: least-squares velocity-form coefficients.

    Exact when b_eq follows the form (Ikeda's friction, lift and wave are linear, eddy is
    quadratic, the bilge-keel normal force linear + quadratic); for the bilge-keel hull pressure
    it is the best such form over the amplitudes given.

    Parameters
    ----------
    b_eq : array_like
        Equivalent linear damping at each amplitude [N m s/rad].
    omega : float
        The (single) roll frequency [rad/s].
    phi_a : array_like
        Roll amplitudes [rad], > 0.
    cubic : bool
        Fit B3 too.

    Returns
    -------
    tuple of float
        (B1, B2[, B3]).
    """
    b_eq = np.asarray(b_eq, float)
    phi_a = np.asarray(phi_a, float)
    if np.any(phi_a <= 0):
        raise InputError("fitting a velocity form needs amplitudes > 0", field="roll_amplitude",
                         value=float(phi_a.min()))
    cols = [np.ones_like(phi_a), 8.0 / (3.0 * np.pi) * omega * phi_a]
    if cubic:
        cols.append(0.75 * omega ** 2 * phi_a ** 2)
    coef, *_ = np.linalg.lstsq(np.stack(cols, axis=1), b_eq, rcond=None)
    return tuple(float(c) for c in coef)


class RollDampingHook:
    """Frequency-domain equivalent-linear roll damping for mjship.frequency's iteration.

    ``damping(omega, motion_amplitudes) -> (6, 6)``: a matrix with only the roll-roll entry,
    B_eq(omega, |roll amplitude|) [N m s/rad] about G. motion_amplitudes is the complex (or real)
    6-vector of motion amplitudes at omega (roll in rad, index 3). Two sources:

    - ``RollDampingHook(b1=..., b2=..., b3=...)``: coefficients of the velocity form;
    - ``RollDampingHook(function=f)``: f(omega, phi_a) -> B_eq, e.g. Ikeda's components
      (:func:`from_ikeda`).

    phi_floor [rad]: the amplitude used when the iteration's roll amplitude is below it (the
    nonlinear damping is undefined at exactly zero roll: the first iterate of an RAO solver
    starts from the linear response, so this only matters for vanishing excitation)."""

    def __init__(self, b1=0.0, b2=0.0, b3=0.0, function=None, phi_floor=1e-4):
        self.b1, self.b2, self.b3 = float(b1), float(b2), float(b3)
        self.function = function
        if phi_floor <= 0:
            raise InputError("must be positive", field="phi_floor", value=phi_floor)
        self.phi_floor = float(phi_floor)

    def roll_damping(self, omega, phi_a):
        """B_eq [N m s/rad] at frequency omega [rad/s] and roll amplitude |phi_a| [rad] (at least
        ``phi_floor``)."""
        phi_a = np.maximum(np.abs(phi_a), self.phi_floor)
        if self.function is not None:
            return np.asarray(self.function(omega, phi_a), float)
        return equivalent_linear(omega, phi_a, self.b1, self.b2, self.b3)

    def damping(self, omega, motion_amplitudes):
        """Damping matrix with only the roll-roll entry.

        Parameters
        ----------
        omega : float
            Frequency [rad/s].
        motion_amplitudes : array_like
            (..., 6) complex or real motion amplitudes (roll [rad] at index 3).

        Returns
        -------
        numpy.ndarray
            (..., 6, 6) damping about G [N m s/rad in the roll entry].
        """
        amp = np.asarray(motion_amplitudes)
        if amp.shape[-1] != 6:
            raise InputError("needs the 6 motion amplitudes", field="motion_amplitudes", value=amp.shape)
        out = np.zeros(amp.shape[:-1] + (6, 6))
        out[..., ROLL, ROLL] = self.roll_damping(omega, np.abs(amp[..., ROLL]))
        return out


def from_ikeda(hull, keels=None, speed=0.0, wave_damping=0.0, include_wave=False, **kw):
    """A :class:`RollDampingHook` whose B_eq is Ikeda's damping at each (omega, phi_a).

    Parameters
    ----------
    hull : mjship.rolldamping.ikeda.HullStrips
        The hull.
    keels : mjship.rolldamping.ikeda.BilgeKeelStrips, optional
        Bilge keels (None: naked hull).
    speed : float
        Ship speed [m/s].
    wave_damping : float or callable
        B_W0 at zero speed [N m s/rad] (see :func:`mjship.rolldamping.ikeda.ikeda`).
    include_wave : bool
        Add the wave component; normally the strip theory's own B44 provides it in the RAO
        solver, so only the viscous part (friction + eddy + lift + bilge keel) is returned.
    **kw
        Further arguments of :func:`mjship.rolldamping.ikeda.ikeda`.

    Returns
    -------
    RollDampingHook
    """
    from mjship.rolldamping.ikeda import ikeda

    def f(omega, phi_a):
        r = ikeda(hull, omega, phi_a, speed, wave_damping, keels, **kw)
        return r.total if include_wave else r.viscous

    return RollDampingHook(function=f)


def critical_roll_damping(db, kappa):
    """Roll damping as a fraction of critical: B44 = 2 kappa sqrt((I44 + A44(w_n)) C44).

    w_n solves w_n^2 = C44 / (I44 + A44(w_n)) (fixed point on the zero-speed roll added inertia;
    Vredeveldt & Journee 1993 sect. 3.3, kappa their non-dimensional damping coefficient).

    Parameters
    ----------
    db : xarray.Dataset
        HydroDB with ``inertia_matrix``, ``hydrostatic_stiffness`` and ``added_mass``.
    kappa : float
        Fraction of critical damping.

    Returns
    -------
    (B, w_n) : 6x6 damping matrix [N m s/rad in B[3, 3]], natural roll frequency [rad/s]
    """
    from mjship.hydrodb import matrix
    I44 = float(db["inertia_matrix"].sel(influenced_dof="Roll", radiating_dof="Roll"))
    C44 = float(db["hydrostatic_stiffness"].sel(influenced_dof="Roll", radiating_dof="Roll"))
    ds = db.isel(forward_speed=0) if "forward_speed" in db.dims else db
    a = matrix(ds, "added_mass")
    a44 = a[..., 3, 3] if a.ndim == 3 else a[:, 0, 3, 3]
    w = ds["omega"].values
    wn = np.sqrt(C44 / I44)
    for _ in range(50):
        wn = np.sqrt(C44 / (I44 + np.interp(wn, w, a44)))
    B = np.zeros((6, 6))
    B[3, 3] = 2 * kappa * np.sqrt((I44 + np.interp(wn, w, a44)) * C44)
    return B, wn
