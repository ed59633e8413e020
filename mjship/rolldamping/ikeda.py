"""Ikeda's component method for the roll damping of a ship (Ikeda, Himeno & Tanaka 1978; the
algorithm as programmed in Vredeveldt & Journee 1993 sect. 3.3, with its numerical limits;
forward-speed corrections and the lift component after Himeno 1981 sect. 3).

Every component is an equivalent linear damping coefficient B [N m s/rad] about the roll axis
through G for harmonic roll phi = phi_a cos(omega t); the roll moment is M = -B phi_dot.
OG = height of G above the calm waterline, positive up (Ikeda and Himeno measure it down).
Components: friction, eddy, lift, wave, bk_normal, bk_hull (:data:`COMPONENTS`). Equations,
sources and limits: docs/theory/roll_damping.md.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mjship.conventions import G, NU_SEA, RHO_SEA
from mjship.errors import InputError
from mjship.strip.lewis import H0_MAX, H0_MIN, SIGMA_MAX, lewis_coefficients, sigma_limits

COMPONENTS = ("friction", "eddy", "lift", "wave", "bk_normal", "bk_hull")


def _positive(name, v, allow_zero=False):
    v = np.asarray(v, dtype=float)
    bad = ~np.isfinite(v) | ((v < 0) if allow_zero else (v <= 0))
    if np.any(bad):
        raise InputError("must be positive and finite" + (" or zero" if allow_zero else ""),
                         field=name, value=np.asarray(v)[bad].ravel()[0].item())
    return v


@dataclass
class HullStrips:
    """Strip description of the underwater hull for Ikeda's method.

    x, dx: station positions and strip lengths (integration weights) [m]; beam, draft: sectional
    waterline beam B_s and draft d_s [m]; sigma: area coefficient A_s/(B_s d_s); length (L), beam
    (B), draft (mean d), cb, cm: main particulars; og: OG, G above the calm waterline [m];
    wetted_surface: S_f [m^2] (default: Kato's approximation L (1.7 d + C_B B)); bilge_radius_s:
    the sections' bilge radii R_b [m] when known (default: Ikeda's estimate from B_s, d_s and
    sigma, :func:`bilge_radius`)."""

    x: np.ndarray
    dx: np.ndarray
    beam_s: np.ndarray
    draft_s: np.ndarray
    sigma_s: np.ndarray
    length: float
    beam: float
    draft: float
    cb: float
    cm: float
    og: float
    wetted_surface: float | None = None
    volume: float | None = None
    bilge_radius_s: np.ndarray | None = None

    def __post_init__(self):
        for k in ("x", "dx", "beam_s", "draft_s", "sigma_s"):
            setattr(self, k, np.atleast_1d(np.asarray(getattr(self, k), dtype=float)))
        n = self.x.size
        if self.bilge_radius_s is not None:
            self.bilge_radius_s = np.broadcast_to(
                np.asarray(self.bilge_radius_s, dtype=float), (n,)).copy()
            _positive("bilge_radius_s", self.bilge_radius_s)
        for k in ("dx", "beam_s", "draft_s", "sigma_s"):
            if getattr(self, k).size != n:
                raise InputError(f"needs one value per station ({n})", field=k, value=getattr(self, k).size)
        _positive("dx", self.dx)
        _positive("beam_s", self.beam_s)
        _positive("draft_s", self.draft_s)
        _positive("sigma_s", self.sigma_s)
        for k in ("length", "beam", "draft", "cb", "cm"):
            _positive(k, getattr(self, k))
        if not np.isfinite(self.og):
            raise InputError("must be finite", field="og", value=self.og)

    @property
    def sf(self):
        """Wetted surface S_f [m^2]: ``wetted_surface`` or Kato's L (1.7 d + C_B B)."""
        if self.wetted_surface is not None:
            return float(self.wetted_surface)
        return self.length * (1.7 * self.draft + self.cb * self.beam)

    @property
    def displacement_volume(self):
        """Displacement volume [m^3]: ``volume`` or sum B_s d_s sigma_s dx."""
        if self.volume is not None:
            return float(self.volume)
        return float(np.sum(self.beam_s * self.draft_s * self.sigma_s * self.dx))


@dataclass
class BilgeKeelStrips:
    """Bilge keels as strips along the hull (for Ikeda's BK component): x, dx [m] of each strip,
    height b_bk (span, normal to the hull) [m], r_bk distance from the roll axis (G) to the keel
    [m], and the number of keels sharing the strip (2 for a symmetric pair). The section data at
    the same x are interpolated from the HullStrips."""

    x: np.ndarray
    dx: np.ndarray
    height: np.ndarray
    r: np.ndarray
    count: np.ndarray

    def __post_init__(self):
        for k in ("x", "dx", "height", "r", "count"):
            setattr(self, k, np.atleast_1d(np.asarray(getattr(self, k), dtype=float)))
        _positive("bilge_keel.dx", self.dx)
        _positive("bilge_keel.span", self.height)
        _positive("bilge_keel.r", self.r)


def kinematic_viscosity(rho):
    """Sea-water kinematic viscosity from density (Vredeveldt & Journee 1993, "eliminating the temperature"):
    nu 1e6 = 1.063 + 0.1039 (rho - 1025) + 0.02602 (rho - 1025)^2 (rho in kg/m^3); fresh water
    for rho < 1012 is not covered by this fit and returns conventions.NU_SEA scaled by 1.14/1.19."""
    rho = float(rho)
    if rho < 1012.0:
        return NU_SEA * 1.14 / 1.19
    return 1e-6 * (1.063 + 0.1039 * (rho - 1025.0) + 0.02602 * (rho - 1025.0) ** 2)


# ---------------------------------------------------------------------------------- friction
def friction(hull: HullStrips, omega, phi_a, speed=0.0, rho=RHO_SEA, nu=None, turbulent=True):
    """Frictional component B_F (Kato 1958; Vredeveldt & Journee 1993 "Friction damping"; speed factor of Tamiya
    & Komura as given by Himeno 1981 eq. 20):

        r_f = [(0.887 + 0.145 C_B) S_f / L + 2 OG] / pi           (OG up-positive)
        R_n = 0.512 (r_f phi_a)^2 omega / nu
        C_f = 1.328 R_n^-0.5 + 0.014 R_n^-0.114    (Kato; turbulent=False drops the second,
                                                    turbulent term as Ikeda did; DYNING keeps it)
        B_F0 = (4 / 3 pi) rho S_f r_f^3 phi_a omega C_f
        B_F = B_F0 (1 + 4.1 U / (omega L))
    """
    omega = _positive("omega", omega)
    phi_a = _positive("roll_amplitude", phi_a)
    speed = _positive("speed", speed, allow_zero=True)
    nu = kinematic_viscosity(rho) if nu is None else float(nu)
    rf = ((0.887 + 0.145 * hull.cb) * hull.sf / hull.length + 2.0 * hull.og) / np.pi
    if rf <= 0:
        raise InputError("G so low that Kato's mean radius r_f <= 0", field="og", value=hull.og)
    rn = 0.512 * (rf * phi_a) ** 2 * omega / nu
    cf = 1.328 * rn ** -0.5 + (0.014 * rn ** -0.114 if turbulent else 0.0)
    bf0 = 4.0 / (3.0 * np.pi) * rho * hull.sf * rf ** 3 * phi_a * omega * cf
    return bf0 * (1.0 + 4.1 * speed / (omega * hull.length))


# ---------------------------------------------------------------------------------- eddy
def bilge_radius(beam, draft, sigma):
    """Ikeda's bilge radius of a section (Vredeveldt & Journee 1993 eq. 21; Himeno 1981 eq. 27):
    R_b = 2 d sqrt(H0 (sigma - 1) / (pi - 4)), limited to d when H0 > 1 and to B/2 when H0 < 1."""
    beam, draft, sigma = np.broadcast_arrays(*(np.asarray(a, float) for a in (beam, draft, sigma)))
    h0 = beam / (2 * draft)
    rb = 2 * draft * np.sqrt(np.clip(h0 * (sigma - 1.0) / (np.pi - 4.0), 0.0, None))
    rb = np.where((h0 > 1) & (rb > draft), draft, rb)
    rb = np.where((h0 <= 1) & (rb > h0 * draft), beam / 2, rb)
    return rb


def lewis_sigma(beam, draft, sigma):
    """The area coefficient as clamped into Journee's Lewis range and to sigma <= 0.999 (Vredeveldt & Journee 1993;
    the same clamp as mjship.strip.lewis.lewis_coefficients), so every formula of a section
    sees the form whose a1, a3 it uses."""
    h0 = np.clip(np.asarray(beam, float) / (2 * np.asarray(draft, float)), H0_MIN, H0_MAX)
    lo, hi = sigma_limits(h0)
    return np.clip(sigma, lo, np.minimum(hi, SIGMA_MAX))


def _og_clamped(og, draft, sigma):
    """Vredeveldt & Journee 1993 limit: OG >= -sigma_s d_s (G no deeper than sigma d below the waterline)."""
    return np.maximum(og, -sigma * draft * (1.0 - 1e-9))


def eddy_coefficient(beam, draft, sigma, og, rb=None):
    """Ikeda's (1978) sectional eddy coefficient C_R for zero speed (Vredeveldt & Journee 1993 "Eddy damping";
    Himeno 1981 eqs. 24-33), from the Lewis form of the section (mjship.strip.lewis, clamped):

        C_R = (r_max/d)^2 C_p [(1 - f1 R_b/d)(1 + OG/d - f1 R_b/d) + f2 (H0 - f1 R_b/d)^2]
        C_p = 0.5 [0.87 exp(-gamma) - 4 exp(-0.187 gamma) + 3]
        gamma = sqrt(pi) f3 (r_max + 2 M/H sqrt(A^2 + B^2)) / (2 d (1 + OG/d) sqrt(H0' sigma'))
        f1 = 0.5 [1 + tanh(20 sigma - 14)],  f2 = 0.5 [1 - cos(pi sigma)] - 1.5 [1 - exp(5 - 5 sigma)] sin^2(pi sigma)
        f3 = 1 + 4 exp(-1.65e5 (1 - sigma)^2),  H0' = H0/(1 + OG/d),  sigma' = (sigma + OG/d)/(1 + OG/d)

    r_max is the larger of the Lewis radius at psi1 = 0 and psi2 = arccos(a1 (1 + a3)/(4 a3))/2
    (psi from the keel); H, A, B are evaluated at that psi. ``rb``: the sections' bilge radii
    [m] when known (default Ikeda's estimate). Returns C_R (dimensionless)."""
    beam, draft, sigma, og = np.broadcast_arrays(*(np.asarray(a, float) for a in (beam, draft, sigma, og)))
    a1, a3, ms, _ = lewis_coefficients(beam, draft, sigma)
    a1, a3, ms = (np.asarray(v, float) for v in (a1, a3, ms))
    sig = lewis_sigma(beam, draft, sigma)
    og = _og_clamped(og, draft, sig)
    h0 = beam / (2 * draft)
    ogd = og / draft

    def radius(psi):
        return ms * np.sqrt(((1 + a1) * np.sin(psi) - a3 * np.sin(3 * psi)) ** 2
                            + ((1 - a1) * np.cos(psi) + a3 * np.cos(3 * psi)) ** 2)

    with np.errstate(divide="ignore", invalid="ignore"):
        arg = a1 * (1 + a3) / (4 * a3)
    ok2 = np.isfinite(arg) & (np.abs(arg) <= 1.0)
    psi2 = np.where(ok2, 0.5 * np.arccos(np.clip(arg, -1, 1)), 0.0)
    r1, r2 = radius(np.zeros_like(psi2)), radius(psi2)
    use2 = ok2 & (r2 > r1)
    rmax = np.where(use2, r2, r1)
    psi = np.where(use2, psi2, 0.0)

    hh = (1 + a1 ** 2 + 9 * a3 ** 2 + 2 * a1 * (1 - 3 * a3) * np.cos(2 * psi) - 6 * a3 * np.cos(4 * psi))
    aa = (-2 * a3 * np.cos(5 * psi) + a1 * (1 - a3) * np.cos(3 * psi)
          + ((6 - 3 * a1) * a3 ** 2 + (a1 ** 2 - 3 * a1) * a3 + a1 ** 2) * np.cos(psi))
    bb = (-2 * a3 * np.sin(5 * psi) + a1 * (1 - a3) * np.sin(3 * psi)
          + ((6 + 3 * a1) * a3 ** 2 + (a1 ** 2 + 3 * a1) * a3 + a1 ** 2) * np.sin(psi))
    h0p = h0 / (1 + ogd)
    sigp = np.maximum((sig + ogd) / (1 + ogd), 1e-12)
    f3 = 1 + 4 * np.exp(-1.65e5 * (1 - sig) ** 2)
    # H is |d zeta / d psi|^2 / M^2 > 0 on a regular Lewis contour; at the clamped limit forms it
    # can vanish (a corner), where the velocity ratio gamma is infinite (C_p -> 1.5).
    with np.errstate(divide="ignore", invalid="ignore"):
        gamma = np.where(hh > 1e-12, (np.sqrt(np.pi) * f3 * (rmax + 2 * ms / hh * np.sqrt(aa ** 2 + bb ** 2))
                                      / (2 * draft * (1 + ogd) * np.sqrt(h0p * sigp))), np.inf)
    cp = 0.5 * (0.87 * np.exp(-gamma) - 4 * np.exp(-0.187 * gamma) + 3)
    rb = bilge_radius(beam, draft, sig) if rb is None else np.broadcast_to(rb, beam.shape)
    f1 = 0.5 * (1 + np.tanh(20 * sig - 14))
    f2 = 0.5 * (1 - np.cos(np.pi * sig)) - 1.5 * (1 - np.exp(5 - 5 * sig)) * np.sin(np.pi * sig) ** 2
    rbd = f1 * rb / draft
    cr = (rmax / draft) ** 2 * cp * ((1 - rbd) * (1 + ogd - rbd) + f2 * (h0 - rbd) ** 2)
    # The fit can dip below zero for some fine sections (f2 < 0); a negative dissipation is
    # unphysical, so such sections contribute nothing (as in Himeno's program).
    return np.maximum(cr, 0.0)


def eddy(hull: HullStrips, omega, phi_a, speed=0.0, rho=RHO_SEA):
    """Eddy-making component B_E (Ikeda 1978; Vredeveldt & Journee 1993 "Eddy damping"):
    B'_E0 = (4 / 3 pi) rho d_s^4 omega phi_a C_R per unit length, B_E0 = sum B'_E0 dx, and the
    forward-speed reduction of Ikeda (Himeno 1981 eq. 34): B_E = B_E0 (0.04 K)^2 / (1 + (0.04 K)^2),
    K = L omega / U. Quadratic in roll velocity (B_E proportional to omega phi_a)."""
    omega = _positive("omega", omega)
    phi_a = _positive("roll_amplitude", phi_a)
    speed = _positive("speed", speed, allow_zero=True)
    cr = eddy_coefficient(hull.beam_s, hull.draft_s, hull.sigma_s, hull.og, hull.bilge_radius_s)
    be0_unit = 4.0 / (3.0 * np.pi) * rho * np.sum(hull.draft_s ** 4 * cr * hull.dx)
    be0 = be0_unit * omega * phi_a
    k = 0.04 * hull.length * omega / np.where(speed > 0, speed, 1.0)
    factor = np.where(speed > 0, k ** 2 / (1 + k ** 2), 1.0)
    return be0 * factor


# ---------------------------------------------------------------------------------- lift
def lift(hull: HullStrips, speed, rho=RHO_SEA):
    """Hull lift component (Ikeda et al. 1978; Himeno 1981 eq. 35-38):

        B_L = (rho/2) L d U k_N l_0 l_R [1 + 1.4 OG/l_R + 0.7 OG^2 / (l_0 l_R)]   (OG up-positive)
        k_N = 2 pi d / L + kappa (4.1 B/L - 0.045),  l_0 = 0.3 d,  l_R = 0.5 d,
        kappa = 0 (C_M <= 0.92), 0.1 (0.92 < C_M <= 0.97), 0.3 (C_M > 0.97).

    Linear in roll velocity; zero at zero speed. (Ikeda writes OG down-positive: 1 - 1.4 OG/l_R;
    the lever from G to the lift centre grows as G rises, hence the + here.)"""
    speed = _positive("speed", speed, allow_zero=True)
    d, L = hull.draft, hull.length
    kappa = 0.0 if hull.cm <= 0.92 else (0.1 if hull.cm <= 0.97 else 0.3)
    kn = 2 * np.pi * d / L + kappa * (4.1 * hull.beam / L - 0.045)
    l0, lr = 0.3 * d, 0.5 * d
    og = hull.og
    return 0.5 * rho * L * d * speed * kn * l0 * lr * (1 + 1.4 * og / lr + 0.7 * og ** 2 / (l0 * lr))


# ---------------------------------------------------------------------------------- wave
def wave_speed_factor(omega, speed, draft, g=G):
    """Ikeda's forward-speed factor of the wave component (Himeno 1981 eq. 19):
    B_W / B_W0 = 0.5 [(A2 + 1) + (A2 - 1) tanh(20 (Om - 0.3)) + (2 A1 - A2 - 1) exp(-150 (Om - 0.25)^2)],
    Om = U omega / g, A1 = 1 + xi^-1.2 exp(-2 xi), A2 = 0.5 + xi^-1 exp(-2 xi), xi = omega^2 d / g.
    The factor is 1 at U = 0, peaks near A1 at Om = 0.25 and tends to A2 at high speed."""
    omega = _positive("omega", omega)
    speed = _positive("speed", speed, allow_zero=True)
    om = speed * omega / g
    xi = omega ** 2 * draft / g
    a1 = 1 + xi ** -1.2 * np.exp(-2 * xi)
    a2 = 0.5 + xi ** -1.0 * np.exp(-2 * xi)
    return 0.5 * ((a2 + 1) + (a2 - 1) * np.tanh(20 * (om - 0.3))
                  + (2 * a1 - a2 - 1) * np.exp(-150 * (om - 0.25) ** 2))


# ---------------------------------------------------------------------------------- bilge keels
def bilge_keel_sectional(beam, draft, sigma, og, height, r_bk, omega, phi_a, rho=RHO_SEA, rb=None):
    """Sectional bilge-keel damping per unit length for a PAIR of keels (Ikeda 1979 as written in
    Vredeveldt & Journee 1993 "Bilge keel damping", eqs. 21-24; Himeno 1981 eqs. 39-49). Returns (B'_N, B'_H).

    Normal force:  B'_N = (8 / 3 pi) rho r^3 b omega phi_a f^2 C_D,
                   C_D = 22.5 b / (pi r phi_a f) + 2.4,  f = 1 + 0.3 exp(-160 (1 - sigma))
    Hull pressure: B'_H = (4 / 3 pi) rho r^2 d^2 omega phi_a f^2 (-A C_p- + B C_p+),
                   C_p+ = 1.2,  C_p- = -22.5 b / (pi f r phi_a) - 1.2,
                   S_0 = 0.3 pi f r phi_a + 1.95 b (length of the negative-pressure region),
                   m1 = R_b/d, m2 = -OG/d, m3 = 1 - m1 - m2, m4 = H0 - m1,
                   m5, m6 Ikeda's shape factors, m7 = S_0/d - pi m1/4 (0 if S_0 < pi R_b/4),
                   m8 = m7 + 0.414 m1 (S_0 > pi R_b/4) else m7 + 1.414 m1 (1 - cos(S_0/R_b)),
                   A = (m3 + m4) m8 - m7^2,
                   B = m4^3/(3 (H0 - 0.215 m1)) + (1 - m1)^2 (2 m3 - m2)/(6 (1 - 0.215 m1)) + m1 (m3 m5 + m4 m6).
    (Ikeda's m8 as printed in Vredeveldt & Journee 1993 reads 0.414 in the second branch; 1.414
    is taken, for continuity of m8 at S_0 = pi R_b / 4, as in Himeno 1981.) b = keel height, r = distance from the roll axis;
    ``rb``: the sections' bilge radii [m] when known (default Ikeda's estimate)."""
    args = np.broadcast_arrays(*(np.asarray(a, float) for a in
                                 (beam, draft, sigma, og, height, r_bk, omega, phi_a)))
    beam, draft, sigma, og, b, r, omega, phi_a = args
    sig = lewis_sigma(beam, draft, sigma)
    og = _og_clamped(og, draft, sig)
    h0 = beam / (2 * draft)
    f = 1 + 0.3 * np.exp(-160 * (1 - sig))
    cd = 22.5 * b / (np.pi * r * phi_a * f) + 2.4
    bn = 8.0 / (3.0 * np.pi) * rho * r ** 3 * b * omega * phi_a * f ** 2 * cd

    rb = np.maximum(bilge_radius(beam, draft, sig) if rb is None else np.broadcast_to(rb, beam.shape),
                    1e-6 * draft)
    m1 = rb / draft
    m2 = -og / draft
    m3 = 1 - m1 - m2
    m4 = h0 - m1
    den = (h0 - 0.215 * m1) * (1 - 0.215 * m1)
    m5 = (0.414 * h0 + 0.0651 * m1 ** 2 - (0.382 * h0 + 0.0106) * m1) / den
    m6 = (0.414 * h0 + 0.0651 * m1 ** 2 - (0.382 + 0.0106 * h0) * m1) / den
    s0 = 0.3 * np.pi * f * r * phi_a + 1.95 * b
    long = s0 > 0.25 * np.pi * rb
    m7 = np.where(long, s0 / draft - 0.25 * np.pi * m1, 0.0)
    m8 = np.where(long, m7 + 0.414 * m1, m7 + 1.414 * m1 * (1 - np.cos(s0 / rb)))
    a_ = (m3 + m4) * m8 - m7 ** 2
    b_ = (m4 ** 3 / (3 * (h0 - 0.215 * m1)) + (1 - m1) ** 2 * (2 * m3 - m2) / (6 * (1 - 0.215 * m1))
          + m1 * (m3 * m5 + m4 * m6))
    cpp = 1.2
    cpm = -22.5 * b / (np.pi * f * r * phi_a) - 1.2
    bh = 4.0 / (3.0 * np.pi) * rho * r ** 2 * draft ** 2 * omega * phi_a * f ** 2 * (-a_ * cpm + b_ * cpp)
    return bn, bh


def bilge_keel_radius(beam, draft, sigma, og):
    """Ikeda's estimate of the distance from the roll axis to a keel fitted at the bilge
    (Vredeveldt & Journee 1993 eq. 24): r_bk = d sqrt((H0 - 0.293 R_b/d)^2 + (1 + OG/d - 0.293 R_b/d)^2)."""
    beam, draft, sigma, og = np.broadcast_arrays(*(np.asarray(a, float) for a in (beam, draft, sigma, og)))
    rb = bilge_radius(beam, draft, lewis_sigma(beam, draft, sigma))
    h0 = beam / (2 * draft)
    return draft * np.sqrt((h0 - 0.293 * rb / draft) ** 2 + (1 + og / draft - 0.293 * rb / draft) ** 2)


def bilge_keel(hull: HullStrips, keels: BilgeKeelStrips, omega, phi_a, rho=RHO_SEA):
    """Bilge-keel components (B_BKN, B_BKH) integrated over the keel strips. The pair formulas of
    :func:`bilge_keel_sectional` are scaled by count/2 (count keels share a strip). No forward-
    speed correction (Ikeda: the normal-force and hull-pressure parts hardly depend on speed at
    the Froude numbers of the method)."""
    omega = _positive("omega", omega)
    phi_a = _positive("roll_amplitude", phi_a)
    order = np.argsort(hull.x)
    xs = hull.x[order]
    interp = [np.interp(keels.x, xs, v[order]) for v in (hull.beam_s, hull.draft_s, hull.sigma_s)]
    w = keels.dx * keels.count / 2.0
    rb = None if hull.bilge_radius_s is None else np.interp(keels.x, xs, hull.bilge_radius_s[order])
    bn, bh = bilge_keel_sectional(*interp, hull.og, keels.height, keels.r,
                                  np.asarray(omega)[..., None], np.asarray(phi_a)[..., None], rho,
                                  rb)
    return np.sum(bn * w, axis=-1), np.sum(bh * w, axis=-1)


# ---------------------------------------------------------------------------------- total
@dataclass
class IkedaResult:
    """Equivalent linear roll damping [N m s/rad] per component at (omega, phi_a, speed)."""

    omega: np.ndarray
    phi_a: np.ndarray
    speed: np.ndarray
    friction: np.ndarray
    eddy: np.ndarray
    lift: np.ndarray
    wave: np.ndarray
    bk_normal: np.ndarray
    bk_hull: np.ndarray
    scale: float = field(default=1.0)  # rho V B^2 sqrt(2 g / B): B_hat = B / scale

    @property
    def bilge_keel(self):
        """B_BKN + B_BKH [N m s/rad]."""
        return self.bk_normal + self.bk_hull

    @property
    def viscous(self):
        """Friction + eddy + lift + bilge keels [N m s/rad] (all but wave)."""
        return self.friction + self.eddy + self.lift + self.bilge_keel

    @property
    def total(self):
        """All components [N m s/rad]."""
        return self.viscous + self.wave

    def as_dict(self, nondimensional=False):
        """Components, ``bilge_keel`` and ``total`` as a dict of arrays.

        Parameters
        ----------
        nondimensional : bool
            Divide by :attr:`scale` (Ikeda's B_hat) instead of N m s/rad.

        Returns
        -------
        dict of str to numpy.ndarray
        """
        s = self.scale if nondimensional else 1.0
        out = {k: np.asarray(getattr(self, k)) / s for k in COMPONENTS}
        out["bilge_keel"] = np.asarray(self.bilge_keel) / s
        out["total"] = np.asarray(self.total) / s
        return out


def ikeda(hull: HullStrips, omega, phi_a, speed=0.0, wave_damping=0.0, keels=None,
          rho=RHO_SEA, nu=None, g=G, turbulent_friction=True):
    """All Ikeda components at roll frequency omega [rad/s], amplitude phi_a [rad] and ship speed
    U [m/s] (arrays broadcast). wave_damping: B_W0 at zero speed about G [N m s/rad] from strip
    theory (a number, an array broadcasting with omega, or a callable of omega); it gets Ikeda's
    speed factor. keels: :class:`BilgeKeelStrips` or None (naked hull)."""
    omega, phi_a, speed = np.broadcast_arrays(_positive("omega", omega),
                                              _positive("roll_amplitude", phi_a),
                                              _positive("speed", speed, allow_zero=True))
    bw0 = wave_damping(omega) if callable(wave_damping) else np.broadcast_to(
        np.asarray(wave_damping, float), omega.shape)
    bw = bw0 * np.where(speed > 0, wave_speed_factor(omega, speed, hull.draft, g), 1.0)
    if keels is None:
        bn = bh = np.zeros(omega.shape)
    else:
        bn, bh = bilge_keel(hull, keels, omega, phi_a, rho)
    vol = hull.displacement_volume
    scale = rho * vol * hull.beam ** 2 * np.sqrt(2 * g / hull.beam)
    return IkedaResult(omega, phi_a, speed, friction(hull, omega, phi_a, speed, rho, nu, turbulent_friction),
                       eddy(hull, omega, phi_a, speed, rho), lift(hull, speed, rho) * np.ones(omega.shape),
                       bw, bn, bh, scale)


def nondimensional(b44, rho, volume, beam, g=G):
    """Ikeda's B_hat = B44 / (rho V B^2) sqrt(B / (2 g))."""
    return np.asarray(b44) / (rho * volume * beam ** 2) * np.sqrt(beam / (2 * g))
