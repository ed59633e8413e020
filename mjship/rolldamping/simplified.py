"""The simple prediction formula of Kawahara, Maekawa & Ikeda (2009/2012), "A simple prediction
formula of roll damping of conventional cargo ships on the basis of Ikeda's method and its
limitation", J. Shipping and Ocean Engineering 2 (2012) 201-210, with the coefficients of the
authors' program Roll_Damping.for (Osaka Prefecture University, 2009-07-08).

The published worked reference for :mod:`mjship.rolldamping.ikeda`. All results are Ikeda's
non-dimensional B_hat = B44 / (rho V B^2) sqrt(B / (2 g)), equivalent linear at amplitude phi_a;
OG is positive DOWN in this formula. Outside the authors' range of validity -> InputError.
Components and range: docs/theory/roll_damping.md ("Simple formula").
"""
from __future__ import annotations

import numpy as np

from mjship.conventions import G
from mjship.errors import InputError

KVC = 1.14e-6  # kinematic viscosity used by the authors [m^2/s]


def _range(name, v, lo, hi):
    v = np.asarray(v, dtype=float)
    if np.any(~np.isfinite(v) | (v < lo - 1e-12) | (v > hi + 1e-12)):
        raise InputError(f"outside the simple formula's range [{lo}, {hi}]", field=name,
                         value=np.asarray(v).ravel()[0].item())
    return v


def friction_hat(lpp, beam, draft, cb, ogd, phi_a, omega, nu=KVC, g=G):
    """Kato's laminar friction, as in the simple formula (S_f = L (1.75 d + C_B B), r_f from
    Kato with OG/d down-positive): B_F = 4/(3 pi) rho S_f r_f^3 phi_a omega C_f, C_f = 1.328 R_n^-0.5."""
    rf = draft * ((0.887 + 0.145 * cb) * (1.7 + cb * beam / draft) - 2.0 * ogd) / np.pi
    sf = lpp * (1.75 * draft + cb * beam)
    period = 2 * np.pi / omega
    cf = 1.328 * (3.22 * rf ** 2 * phi_a ** 2 / (period * nu)) ** -0.5
    bf = 4.0 / (3.0 * np.pi) * sf * rf ** 3 * phi_a * omega * cf      # per unit density
    return bf / (lpp * beam ** 3 * draft * cb) * np.sqrt(beam / (2 * g))


def wave_hat(bd, cb, cm, ogd, omega_hat):
    """Regression of the wave component B_W_hat (Kawahara et al., eqs. for A1, A2, A3):
    B_W_hat = A1 / x5 exp(-A2 (ln x5 - A3)^2 / 1.44), x1 = B/d, x2 = C_B, x3 = C_M, x4 = 1 - OG/d,
    x5 = omega_hat."""
    x1, x2, x3, x4, x5 = bd, cb, cm, 1 - ogd, omega_hat
    a111 = -0.002222 * x1 ** 3 + 0.040871 * x1 ** 2 - 0.286866 * x1 + 0.599424
    a112 = 0.010185 * x1 ** 3 - 0.161176 * x1 ** 2 + 0.904989 * x1 - 1.641389
    a113 = -0.015422 * x1 ** 3 + 0.220371 * x1 ** 2 - 1.084987 * x1 + 1.834167
    a121 = -0.0628667 * x1 ** 4 + 0.4989259 * x1 ** 3 + 0.52735 * x1 ** 2 - 10.7918672 * x1 + 16.616327
    a122 = 0.1140667 * x1 ** 4 - 0.8108963 * x1 ** 3 - 2.2186833 * x1 ** 2 + 25.1269741 * x1 - 37.7729778
    a123 = -0.0589333 * x1 ** 4 + 0.2639704 * x1 ** 3 + 3.1949667 * x1 ** 2 - 21.8126569 * x1 + 31.4113508
    a124 = 0.0107667 * x1 ** 4 + 0.0018704 * x1 ** 3 - 1.2494083 * x1 ** 2 + 6.9427931 * x1 - 10.2018992
    a131 = 0.192207 * x1 ** 3 - 2.787462 * x1 ** 2 + 12.507855 * x1 - 14.764856
    a132 = -0.350563 * x1 ** 3 + 5.222348 * x1 ** 2 - 23.974852 * x1 + 29.007851
    a133 = 0.237096 * x1 ** 3 - 3.535062 * x1 ** 2 + 16.368376 * x1 - 20.539908
    a134 = -0.067119 * x1 ** 3 + 0.966362 * x1 ** 2 - 4.407535 * x1 + 5.894703
    a11 = a111 * x2 ** 2 + a112 * x2 + a113
    a12 = a121 * x2 ** 3 + a122 * x2 ** 2 + a123 * x2 + a124
    a13 = a131 * x2 ** 3 + a132 * x2 ** 2 + a133 * x2 + a134
    aa111 = 17.945 * x1 ** 3 - 166.294 * x1 ** 2 + 489.799 * x1 - 493.142
    aa112 = -25.507 * x1 ** 3 + 236.275 * x1 ** 2 - 698.683 * x1 + 701.494
    aa113 = 9.077 * x1 ** 3 - 84.332 * x1 ** 2 + 249.983 * x1 - 250.787
    aa121 = -16.872 * x1 ** 3 + 156.399 * x1 ** 2 - 460.689 * x1 + 463.848
    aa122 = 24.015 * x1 ** 3 - 222.507 * x1 ** 2 + 658.027 * x1 - 660.665
    aa123 = -8.56 * x1 ** 3 + 79.549 * x1 ** 2 - 235.827 * x1 + 236.579
    aa11 = aa111 * x2 ** 2 + aa112 * x2 + aa113
    aa12 = aa121 * x2 ** 2 + aa122 * x2 + aa123
    aa1 = (aa11 * x3 + aa12) * (1 - x4) + 1.0
    a1 = (a11 * x4 ** 2 + a12 * x4 + a13) * aa1
    a2 = -1.402 * x4 ** 3 + 7.189 * x4 ** 2 - 10.993 * x4 + 9.45
    p = lambda c: sum(ci * x2 ** (6 - i) for i, ci in enumerate(c))  # noqa: E731 - sextic in C_B
    a31 = p((-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827))
    a32 = p((61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918))
    a33 = p((-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619))
    a34 = p((-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414))
    a35 = p((709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939, 46600.823))
    a36 = p((-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194, -55751.1528))
    a37 = p((299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143, 20467.0904))
    aa311 = ((-17.102 * x2 ** 3 + 41.495 * x2 ** 2 - 33.234 * x2 + 8.8007) * x4
             + 36.566 * x2 ** 3 - 89.203 * x2 ** 2 + 71.8 * x2 - 18.108)
    aa31 = (-0.3767 * x1 ** 3 + 3.39 * x1 ** 2 - 10.356 * x1 + 11.588) * aa311
    aa32 = -0.0727 * x1 ** 2 + 0.7 * x1 - 1.2818
    xx4 = x4 - aa32
    aa3 = aa31 * (-1.05584 * xx4 ** 9 + 12.688 * xx4 ** 8 - 63.70534 * xx4 ** 7 + 172.84571 * xx4 ** 6
                  - 274.05701 * xx4 ** 5 + 257.68705 * xx4 ** 4 - 141.40915 * xx4 ** 3
                  + 44.13177 * xx4 ** 2 - 7.1654 * xx4 - 0.0495 * x1 ** 2 + 0.4518 * x1 - 0.61655)
    a3 = a31 * x4 ** 6 + a32 * x4 ** 5 + a33 * x4 ** 4 + a34 * x4 ** 3 + a35 * x4 ** 2 + a36 * x4 + a37 + aa3
    return a1 / x5 * np.exp(-a2 * (np.log(x5) - a3) ** 2 / 1.44)


def eddy_hat(bd, cb, cm, ogd, phi_a, omega_hat):
    """Regression of the eddy component: B_E_hat = 4 omega_hat phi_a C_R / (3 pi C_B (B/d)^3),
    C_R = A_E exp(B_E1 + B_E2 C_M^B_E3) (Kawahara et al.)."""
    fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8) ** 3
    fe2 = -79.414 * cb ** 4 + 215.695 * cb ** 3 - 215.883 * cb ** 2 + 93.894 * cb - 14.848
    ae = fe1 + fe2
    be1 = ((3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd
           * ((0.9717 * cb ** 2 - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408))
    be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * cb ** 3 + 443.7 * cb ** 2 - 283.3 * cb + 59.6
    be3 = -15 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6
    cr = ae * np.exp(be1 + be2 * cm ** be3)
    return 4.0 * omega_hat * phi_a / (3.0 * np.pi * cb * bd ** 3) * cr


def bilge_keel_hat(bd, cb, cm, ogd, phi_a, omega_hat, lbk_l, bbk_b):
    """Regression of the bilge-keel component (normal force + hull pressure):
    B_BK_hat = A_BK exp(B_BK1 + B_BK2 C_M^B_BK3) omega_hat; phi_a enters in degrees as published."""
    phi = np.degrees(phi_a)
    fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) ** 2 - 2.21 * cb + 2.632
    fbk2 = 0.00255 * phi ** 2 + 0.122 * phi + 0.4794
    fbk3 = ((-0.8913 * bbk_b ** 2 - 0.0733 * bbk_b) * lbk_l ** 2
            + (5.2857 * bbk_b ** 2 - 0.01185 * bbk_b + 0.00189) * lbk_l)
    abk = fbk1 * fbk2 * fbk3
    bbk1 = (5.0 * bbk_b + 0.3 * bd - 0.2 * lbk_l + 0.00125 * phi ** 2 - 0.0425 * phi - 1.86) * ogd
    bbk2 = -15.0 * bbk_b + 1.2 * cb - 0.1 * bd - 0.0657 * ogd ** 2 + 0.0586 * ogd + 1.6164
    bbk3 = 2.5 * ogd + 15.75
    return abk * np.exp(bbk1 + bbk2 * cm ** bbk3) * omega_hat


def simple_formula(lpp, beam, draft, cb, cm, og_down, phi_a, omega, lbk=0.0, bbk=0.0, g=G, check=True):
    """All components of the simple formula as a dict of B_hat values: friction, wave, eddy,
    bilge_keel, total. og_down: OG positive DOWN (G below the waterline) as in the paper; phi_a
    in rad; lbk, bbk: bilge-keel length and breadth (0 = naked hull)."""
    bd = beam / draft
    ogd = og_down / draft
    omega_hat = omega * np.sqrt(beam / (2 * g))
    if check:
        _range("B/d", bd, 2.5, 4.5)
        _range("cb", cb, 0.5, 0.85)
        _range("cm", cm, 0.9, 0.99)
        _range("OG/d", ogd, -1.5, 0.2)
        _range("omega_hat", omega_hat, 0.0, 1.0)
        if lbk > 0:
            _range("lbk/L", lbk / lpp, 0.05, 0.4)
            _range("bbk/B", bbk / beam, 0.01, 0.06)
    if np.any(np.asarray(phi_a) <= 0):
        raise InputError("roll amplitude must be positive", field="roll_amplitude", value=phi_a)
    out = {
        "friction": friction_hat(lpp, beam, draft, cb, ogd, phi_a, omega, g=g),
        "wave": wave_hat(bd, cb, cm, ogd, omega_hat),
        "eddy": eddy_hat(bd, cb, cm, ogd, phi_a, omega_hat),
        "bilge_keel": bilge_keel_hat(bd, cb, cm, ogd, phi_a, omega_hat, lbk / lpp, bbk / beam)
        if lbk > 0 else np.zeros_like(np.asarray(omega_hat * phi_a, float)),
    }
    out["total"] = out["friction"] + out["wave"] + out["eddy"] + out["bilge_keel"]
    return out
