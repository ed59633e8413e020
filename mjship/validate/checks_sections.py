"""Checks of the 2-D section solvers: semicircle against Ursell's multipole solution,
close-fit against Lewis-form multipoles, energy flux / Haskind-Newman, twin circles."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mjship.validate.registry import CheckResult, check

RHO, G = 1025.0, 9.81


@check("sections_semicircle_ursell", reference="Ursell 1949 multipole solution (mjship.strip.multipole, "
       "converged series) for the semicircle")
def semicircle_ursell(outdir):
    """Sway and heave added mass and damping of a semicircle from the close-fit (Frank) source
    method with 64 panels, against Ursell's converged multipole series, over omega^2 R / g =
    0.05-1.5. A polygonal contour of 64 panels misses the circle's area and the source strength
    varies across a panel: 1 %. The multipole A33_inf against the exact rho pi R^2 / 2 to 1e-3."""
    from mjship.strip.section import semicircle_contour, solve_section
    xi = np.linspace(0.05, 1.5, 30)
    om = np.sqrt(xi * G)
    c = semicircle_contour(1.0, 400)
    cf = solve_section([c], om, n_panels=64)
    mp = solve_section([c], om, method="lewis")
    nd_a = RHO * np.pi / 2
    out = []
    rows = [{"omega2R/g": float(x), "A33_cf": float(a), "A33_urs": float(b), "B33_cf": float(c_), "B33_urs": float(d),
             "A22_cf": float(e), "A22_urs": float(f), "B22_cf": float(h), "B22_urs": float(k)}
            for x, a, b, c_, d, e, f, h, k in zip(
                xi, cf.added_mass[:, 1, 1] / nd_a, mp.added_mass[:, 1, 1] / nd_a,
                cf.damping[:, 1, 1] / (nd_a * om), mp.damping[:, 1, 1] / (nd_a * om),
                cf.added_mass[:, 0, 0] / nd_a, mp.added_mass[:, 0, 0] / nd_a,
                cf.damping[:, 0, 0] / (nd_a * om), mp.damping[:, 0, 0] / (nd_a * om))][::3]
    plots = []
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
        for j, name in ((1, "heave"), (0, "sway")):
            ax[0].plot(xi, mp.added_mass[:, j, j] / nd_a, "-", label=f"{name} Ursell")
            ax[0].plot(xi, cf.added_mass[:, j, j] / nd_a, "o", ms=3, label=f"{name} close-fit 64")
            ax[1].plot(xi, mp.damping[:, j, j] / (nd_a * om), "-", label=f"{name} Ursell")
            ax[1].plot(xi, cf.damping[:, j, j] / (nd_a * om), "o", ms=3, label=f"{name} close-fit 64")
        ax[0].set_ylabel("A / (rho pi R^2 / 2)"); ax[1].set_ylabel("B / (rho omega pi R^2 / 2)")
        for a in ax:
            a.set_xlabel("omega^2 R / g"); a.legend(fontsize=7)
        fig.tight_layout()
        p = Path(outdir) / "sections_semicircle.png"
        fig.savefig(p, dpi=100); plt.close(fig); plots.append(str(p))
    except Exception:      # plotting is optional for the check's verdict
        pass
    for j, name in ((1, "heave"), (0, "sway")):
        for what, a, b in (("added mass", cf.added_mass[:, j, j], mp.added_mass[:, j, j]),
                           ("damping", cf.damping[:, j, j], mp.damping[:, j, j])):
            dev = float(np.max(np.abs(a / b - 1)))
            out.append(CheckResult(f"{name} {what}", dev, 0.01, dev < 0.01,
                                   f"max relative deviation of close-fit (64 panels) from Ursell over "
                                   f"omega^2 R/g = 0.05..1.5 (30 frequencies): {dev:.4f}",
                                   table=rows if (j == 1 and what == "damping") else None,
                                   plots=plots if (j == 1 and what == "damping") else []))
    dev = float(abs(mp.a_inf[1, 1] / nd_a - 1))
    out.append(CheckResult("heave A_inf = rho pi R^2/2", dev, 1e-3, dev < 1e-3, f"multipole A33_inf / (rho pi R^2/2) - 1 = {dev:.2e}"))
    return out


@check("sections_lewis_vs_closefit", reference="Ursell-Tasai multipoles on Lewis forms vs Frank close-fit")
def lewis_vs_closefit(outdir):
    """Sway, heave and roll added mass and damping of three Lewis forms from the close-fit
    method (128 panels) against Ursell-Tasai multipoles on the exact mapping. Two independent
    solutions of the same potential problem; 1.5 % is the panel discretisation, roll (a moment
    of the pressure) converging slowest, as 1/n."""
    from mjship.strip.lewis import lewis_coefficients, lewis_contour
    from mjship.strip.multipole import solve_lewis
    from mjship.strip.section import solve_section
    out = []
    for beam, draft, sigma in ((10.0, 4.0, 0.9), (6.0, 6.0, 0.7), (16.0, 3.0, 0.95)):
        y, z = lewis_contour(beam, draft, sigma, n=801, closed=True)
        om = np.sqrt(np.linspace(0.1, 1.5, 8) * G / (beam / 2))
        # multipoles on the exact mapping coefficients (a contour dipping below T off the
        # centreline would give solve_section(method="lewis") a different draft)
        a1, a3, ms, _ = lewis_coefficients(beam, draft, sigma)
        A, B, _, _ = solve_lewis(a1, a3, ms, om, RHO, G)
        mp = type("MP", (), {"added_mass": A, "damping": B})
        cf = solve_section([np.c_[y, z]], om, n_panels=128)
        devs = []
        for j in range(3):
            for a, b in ((cf.added_mass, mp.added_mass), (cf.damping, mp.damping)):
                devs.append(np.max(np.abs(a[:, j, j] - b[:, j, j])) / np.max(np.abs(b[:, j, j])))
        dev = float(max(devs))
        out.append(CheckResult(f"B/T={beam / draft:.2f} sigma={sigma}", dev, 0.015, dev < 0.015,
                               "max |close-fit - multipole| / max|multipole| over A, B of sway, heave, "
                               f"roll (128 panels; roll converges as 1/n): {dev:.4f}"))
    return out


@check("sections_energy_haskind", reference="energy flux of the radiated waves; 2-D Haskind-Newman "
       "B_jj = omega/(2 rho g^2) sum |X_j|^2 (Newman 1962)")
def energy_haskind(outdir):
    """Internal consistency of one close-fit solution (Lewis form B 6, T 3 m, sigma 0.8): the
    radiation damping against the energy flux of the far-field waves and against the 2-D
    Haskind-Newman relation with the exciting forces (Newman 1962), and the symmetry of A and B.
    These are identities of the exact solution; 1 % (0.5 % for symmetry) is the discretisation."""
    from mjship.strip.lewis import lewis_contour
    from mjship.strip.section import solve_section
    y, z = lewis_contour(6.0, 3.0, 0.8, n=401, closed=True)
    om = np.sqrt(np.linspace(0.1, 1.5, 8) * G / 3.0)
    s = solve_section([np.c_[y, z]], om, n_panels=64)
    bff = np.diagonal(s.damping_farfield(), 0, 1, 2)
    fk, d = s.exciting_2d(np.array([np.pi / 2, -np.pi / 2]), method="direct")
    X = fk + d
    hn = om[:, None] / (2 * RHO * G ** 2) * (np.abs(X[:, 0]) ** 2 + np.abs(X[:, 1]) ** 2)
    bd = np.diagonal(s.damping, 0, 1, 2)
    out = []
    for j, name in ((0, "sway"), (1, "heave")):
        d1 = float(np.max(np.abs(bff[:, j] / bd[:, j] - 1)))
        d2 = float(np.max(np.abs(hn[:, j] / bd[:, j] - 1)))
        out.append(CheckResult(f"{name} far-field flux", d1, 0.01, d1 < 0.01, f"max |B_flux/B - 1| = {d1:.4f}"))
        out.append(CheckResult(f"{name} Haskind-Newman", d2, 0.01, d2 < 0.01, f"max |B_HN/B - 1| = {d2:.4f}"))
    sym = float(max(np.max(np.abs(M - M.transpose(0, 2, 1))) / np.max(np.abs(M)) for M in (s.added_mass, s.damping)))
    out.append(CheckResult("A_ij = A_ji, B_ij = B_ji", sym, 0.005, sym < 0.005, f"max asymmetry / max = {sym:.2e}"))
    return out


@check("sections_twin_circles", reference="single semicircle (gap -> inf); Lee 1976 eq. 21 trapped waves")
def twin_circles(outdir):
    """Twin semicircles: heave A_inf of the pair at half-spacing 20 R against twice the single
    hull (interaction decays with the gap, 0.5 %), and the sway added-mass jump at b/R = 1.5
    against Lee's (1976) trapped-wave frequency, eq. 21, which neglects the hull shape: 10 %."""
    from mjship.strip.section import semicircle_contour, solve_section
    om = np.array([np.sqrt(0.5 * G)])
    single = solve_section([semicircle_contour(1.0, 200)], om, n_panels=64)
    rows, out = [], []
    for b in (1.5, 2.0, 3.0, 5.0, 10.0, 20.0):
        t = solve_section([semicircle_contour(1.0, 200, -b), semicircle_contour(1.0, 200, b)], om, n_panels=96)
        rows.append({"b/R": b, "A33inf_twin/2single": float(t.a_inf[1, 1] / (2 * single.a_inf[1, 1])),
                     "A22inf_twin/2single": float(t.a_inf[0, 0] / (2 * single.a_inf[0, 0]))})
    dev = abs(rows[-1]["A33inf_twin/2single"] - 1)
    out.append(CheckResult("A_inf twin -> 2 x single", dev, 0.005, dev < 0.005,
                           "heave A_inf of two semicircles at half-spacing b over twice one; "
                           "interaction decays with the gap (finite-frequency values keep "
                           "oscillating: 2-D waves between hulls do not decay)", table=rows))
    b = 1.5
    xi = np.linspace(2.8, 3.6, 33)
    t = solve_section([semicircle_contour(1.0, 200, -b), semicircle_contour(1.0, 200, b)], np.sqrt(xi * G), n_panels=96)
    k = int(np.argmax(np.abs(np.diff(t.added_mass[:, 0, 0]))))
    xr = 0.5 * (xi[k] + xi[k + 1])
    xl = float(t.trapped_wave_omega[0] ** 2 / G)
    dev = abs(xr / xl - 1)
    out.append(CheckResult("sway resonance vs Lee eq. 21 (n=1)", dev, 0.1, dev < 0.1,
                           f"b/a = 1.5: sway added-mass jump at omega^2 R/g = {xr:.3f}, Lee's approximate "
                           f"formula {xl:.3f} (it neglects the hull shape: tolerance 10 %)"))
    return out
