"""Checks of the sea-state module: spectra, dispersion, kinematics, encounter
transform, generated records and extreme-value statistics against closed forms and Monte Carlo."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mjship.validate.registry import CheckResult, check

G = 9.81


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


@check("waves_spectra_m0", reference="m0 = Hs^2/16 (definition of Hs); JONSWAP(gamma=1) = "
       "Pierson-Moskowitz; Lee 1976 eq 16 constants")
def spectra_m0(outdir):
    """Zeroth moment of four spectra (PM, Bretschneider, JONSWAP gamma 3.3 and 7) integrated on
    a fine grid against Hs^2 / 16 (0.5 %, the accuracy of the closed-form JONSWAP normalisations
    in use), and JONSWAP with gamma = 1 against Pierson-Moskowitz (identical formulas: 1e-12)."""
    from mjship.waves.spectra import Bretschneider, Jonswap, PiersonMoskowitz
    w = np.geomspace(0.02, 60.0, 400001)
    specs = [PiersonMoskowitz(hs=4.0), Bretschneider(4.0, 10.0), Jonswap(4.0, 10.0),
             Jonswap(4.0, 10.0, gamma=7.0)]
    rows, worst = [], 0.0
    for s in specs:
        dev = np.trapezoid(s(w), w) / (s.hs ** 2 / 16) - 1
        worst = max(worst, abs(dev))
        rows.append({"spectrum": f"{s.name} gamma={getattr(s, 'gamma', 1.0)}", "Hs": s.hs,
                     "Tp": s.tp, "T1/Tp": s.t1 / s.tp, "Tz/Tp": s.tz / s.tp, "m0 dev": dev})
    pm = PiersonMoskowitz(hs=4.0)
    d1 = float(np.max(np.abs(Jonswap(4.0, pm.tp, 1.0)(w) - pm(w))) / pm(np.array([pm.wp]))[0])
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ww = np.linspace(0.1, 2.0, 500)
    for s, r in zip(specs, rows):
        ax.plot(ww, s(ww), label=r["spectrum"])
    ax.set_xlabel("omega [rad/s]")
    ax.set_ylabel("S [m^2 s/rad]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = Path(outdir) / "waves_spectra.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return [CheckResult("m0 / (Hs^2/16) - 1", worst, 0.005, worst < 0.005,
                        f"worst relative m0 deviation {worst:.2e} over 4 spectra", rows, [str(path)]),
            CheckResult("JONSWAP(1) - PM", d1, 1e-12, d1 < 1e-12,
                        f"max |S_J(gamma=1) - S_PM| / S_peak = {d1:.1e}")]


@check("waves_dispersion", reference="omega^2 = g k tanh(kh); deep-water k = omega^2/g; "
       "shallow-water k = omega/sqrt(gh)")
def dispersion(outdir):
    """Wave numbers against the dispersion relation (residual to rounding, 1e-14), the deep-water
    limit for kh >= 10 (the relation's own 2 exp(-2 kh) difference) and the shallow-water limit
    at kh ~ 1e-3 (1e-6)."""
    from mjship.waves.dispersion import wavenumber
    w = np.geomspace(1e-3, 10, 2000)
    res = max(float(np.max(np.abs(w ** 2 - G * wavenumber(w, h) * np.tanh(wavenumber(w, h) * h)) / w ** 2))
              for h in (0.5, 10.0, 300.0))
    h = 50.0
    wd = np.linspace(np.sqrt(G * 10 / h), 5, 100)
    deep = float(np.max(np.abs(wavenumber(wd, h) / (wd ** 2 / G) - 1)))
    ws = np.array([1e-3])
    shallow = float(abs(wavenumber(ws, 2.0)[0] / (ws[0] / np.sqrt(G * 2.0)) - 1))
    return [CheckResult("residual", res, 1e-14, res < 1e-14, f"max relative residual {res:.1e}"),
            CheckResult("deep water kh >= 10", deep, 4.2e-9, deep < 4.2e-9,
                        f"max |k h / (omega^2 h/g) - 1| = {deep:.2e} (2 exp(-20) = 4.1e-9 allowed)"),
            CheckResult("shallow water", shallow, 1e-6, shallow < 1e-6,
                        f"kh = {wavenumber(ws, 2.0)[0] * 2:.1e}: relative deviation {shallow:.1e}")]


@check("waves_free_surface_conditions", reference="linear free-surface conditions and Laplace "
       "equation (4th-order finite differences of the velocity potential)")
def free_surface(outdir):
    """The irregular short-crested sea's velocity potential in 25 m water against the Laplace
    equation, the combined free-surface condition and the kinematic condition, by 4th-order
    finite differences at random points. Tolerances are the finite-difference truncation and
    rounding bounds (computed for Laplace, as the comments derive)."""
    from mjship.waves import sea_from_config
    sea = sea_from_config({"type": "irregular", "hs": 3.0, "tp": 8.0, "depth": 25.0,
                           "n_components": 60, "omega_max": 3.0, "spreading": "cos2s"})
    h = 1e-3
    d1 = lambda f, h=h: (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h)
    d2 = lambda f, h=h: (-f(2 * h) + 16 * f(h) - 30 * f(0.0) + 16 * f(-h) - f(-2 * h)) / (12 * h * h)
    r = np.random.default_rng(0)
    x, y = r.uniform(-80, 80, 30), r.uniform(-40, 40, 30)
    z, z0, t = r.uniform(-12, -0.5, 30), np.zeros(30), 13.7
    phi = sea.potential
    hl = 0.05  # balances the truncation and rounding errors of the second differences
    lap = np.abs(d2(lambda e: phi(x + e, y, z, t), hl) + d2(lambda e: phi(x, y + e, z, t), hl)
                 + d2(lambda e: phi(x, y, z + e, t), hl)).max()
    kz2 = np.abs(d2(lambda e: phi(x, y, z + e, t), hl)).max()
    comb = np.abs(d2(lambda e: phi(x, y, z0, t + e), 1e-2) + G * d1(lambda e: phi(x, y, z0 + e, t))).max()
    ptt = np.abs(d2(lambda e: phi(x, y, z0, t + e), 1e-2)).max()
    kin = np.abs(d1(lambda e: sea.elevation(x, y, t + e)) - sea.velocity(x, y, z0, t)[:, 2]).max()
    # 5-point second differences: truncation (k h)^4 / 90 relative; rounding: each evaluation of
    # phi carries eps sum_j |phi_j| (1 + |theta_j|) (the phase theta_j ~ k x is rounded too),
    # amplified by (1 + 16 + 30 + 16 + 1) / (12 h^2) per direction, three directions
    s_phi = float(np.sum(G * sea.amplitude / sea.omega))
    theta = float(np.max(sea.k) * np.max(np.abs(np.r_[x, y])) + np.max(sea.omega) * t + 2 * np.pi)
    tol_lap = float((sea.k.max() * hl) ** 4 / 90
                    + 3 * 64 / 12 * np.finfo(float).eps * s_phi * (1 + theta) / (hl * hl) / kz2)
    return [CheckResult("Laplace", float(lap / kz2), tol_lap, lap / kz2 < tol_lap,
                        f"|lap phi| / |phi_zz| = {lap / kz2:.1e} (finite-difference bound "
                        f"{tol_lap:.1e})"),
            CheckResult("phi_tt + g phi_z = 0", float(comb / ptt), 1e-5, comb / ptt < 1e-5,
                        f"combined free-surface condition residual / |phi_tt| = {comb / ptt:.1e}"),
            CheckResult("kinematic", float(kin), 1e-8, kin < 1e-8,
                        f"|d eta/dt - w(0)| max = {kin:.1e} m/s")]


@check("waves_encounter_variance", reference="energy conservation of the encounter transform "
       "(Goodrich 1963 overlap in following seas)")
def encounter_variance(outdir):
    """Variance of the encounter spectrum of a JONSWAP sea at 9 m/s, headings 0-180 deg, deep
    and 25 m water, against the variance of the sea: the transform conserves energy, including
    the folded following-sea branches, to the integration's 1e-6."""
    from mjship.waves.encounter import encounter_spectrum, encounter_variance
    from mjship.waves.spectra import Jonswap
    spec = Jonswap(4.0, 9.0)
    U = 9.0
    rows, worst = [], 0.0
    for depth in (np.inf, 25.0):
        for bdeg in (0.0, 45.0, 90.0, 135.0, 180.0):
            dev = encounter_variance(spec, U, np.deg2rad(bdeg), depth) / spec.m0 - 1
            worst = max(worst, abs(dev))
            rows.append({"depth": depth, "beta_deg": bdeg, "m0_e / m0 - 1": dev})
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.5))
    we = np.linspace(0.01, 1.5, 1500)
    ax.plot(we, encounter_spectrum(we, spec, U, 0.0), label="S_e, following seas U = 9 m/s")
    ax.plot(we, spec(we), "--", label="S(omega)")
    ax.set_ylim(0, 12)
    ax.set_xlabel("frequency [rad/s]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = Path(outdir) / "waves_encounter.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return CheckResult("integral S_e = m0", worst, 1e-6, worst < 1e-6,
                       f"worst |m0_e/m0 - 1| = {worst:.1e} over headings 0-180 deg", rows, [str(path)])


@check("waves_record_3h", reference="target JONSWAP spectrum; sampling error of a 3-hour "
       "Gaussian record")
def record_3h(outdir):
    """Hs = 4 std(eta) of 3-hour records (400 components, long- and short-crested) against the
    target 4 m; tolerance four standard deviations of the sampling error of a Gaussian record of
    that length."""
    from scipy import signal

    from mjship.waves import sea_from_config
    from mjship.waves.spectra import Jonswap
    out = []
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.5))
    spec = Jonswap(4.0, 10.0)
    w = np.linspace(1e-3, 6, 60001)
    rel = np.sqrt(4 * np.pi / 10800 * np.trapezoid(spec(w) ** 2, w)) / spec.m0 / 2
    for spr in ("none", "cos2s"):
        tab = {"type": "irregular", "hs": 4.0, "tp": 10.0, "n_components": 400, "seed": 3,
               "spreading": spr}
        sea = sea_from_config(tab)
        t = np.arange(0, 10800.0, 0.5)
        eta = sea.elevation_series(t, 37.0, -12.0)
        dev = 4 * eta.std() / 4.0 - 1
        out.append(CheckResult(f"Hs {spr}", abs(dev), 4 * rel, abs(dev) < 4 * rel,
                               f"Hs = {4 * eta.std():.3f} m vs 4.000 (sampling std {rel:.3f})"))
        f, P = signal.welch(eta, fs=2.0, nperseg=256)
        ax.plot(2 * np.pi * f, P / (2 * np.pi), lw=0.8, label=f"Welch, {spr}")
    ax.plot(w[w < 2], spec(w[w < 2]), "k--", label="target")
    ax.set_xlim(0, 2)
    ax.set_xlabel("omega [rad/s]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = Path(outdir) / "waves_record_welch.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    out[0].plots.append(str(path))
    return out


@check("waves_extremes_monte_carlo", reference="Ochi 1973 (Lee eq 20), Longuet-Higgins 1952 "
       "(Trincas) against 400 simulated 3-hour Gaussian records")
def extremes(outdir):
    """Exceedance probabilities of Ochi's extreme values at three risk levels and the
    Longuet-Higgins expected maximum, against the maxima of 400 simulated 3-hour records:
    four binomial standard deviations plus 0.03 in probability, and four standard deviations of
    the mean of 400 Gumbel maxima plus 1.5 %; the additions cover the asymptotic formulas' bias
    at a finite number of cycles."""
    from mjship.waves import statistics as st
    from mjship.waves.components import synthesise_fft
    from mjship.waves.spectra import Jonswap
    spec = Jonswap(4.0, 10.0)
    rng = np.random.default_rng(2024)
    n_rec = 400
    mx = np.array([synthesise_fft(spec, 10800.0, 0.5, rng)[1].max() for _ in range(n_rec)])
    w = np.linspace(1e-3, 8, 80001)
    m0, m2 = np.trapezoid(spec(w), w), np.trapezoid(w * w * spec(w), w)
    n = st.n_cycles(10800.0, m0, m2)
    rows, out = [], []
    for risk in (1.0, 0.5, 0.1):
        xi = float(st.ochi_extreme(m0, m2, 3.0, risk))
        p_th = float(-np.expm1(-risk))
        p_mc = float(np.mean(mx > xi))
        sd = np.sqrt(p_th * (1 - p_th) / n_rec)
        rows.append({"risk": risk, "xi [m]": xi, "P theory": p_th, "P Monte Carlo": p_mc,
                     "binomial sd": sd})
        out.append(CheckResult(f"Ochi risk {risk}", abs(p_mc - p_th), 4 * sd + 0.03,
                               abs(p_mc - p_th) < 4 * sd + 0.03,
                               f"P(max > {xi:.3f} m): {p_mc:.3f} simulated vs {p_th:.3f}"))
    ex = float(st.expected_extreme(m0, n))
    sd = np.pi / np.sqrt(6) * np.sqrt(m0 / (2 * np.log(n))) / np.sqrt(n_rec)
    dev = abs(mx.mean() - ex) / ex
    out.append(CheckResult("Longuet-Higgins expected maximum", dev, (4 * sd + 0.015 * ex) / ex,
                           dev < (4 * sd + 0.015 * ex) / ex,
                           f"mean of maxima {mx.mean():.3f} m vs {ex:.3f} m (N = {n:.0f} cycles)"))
    out[0].table = rows
    return out


@check("waves_groups_kimura", reference="Kimura 1980 Markov-chain run law (kappa from the "
       "spectrum, Battjes & van Vledder 1984) and the independent-wave law of Trincas, against "
       "runs of zero-up-crossing heights in 30 simulated 3-hour JONSWAP records")
def groups_kimura(outdir):
    """Mean run length of heights above Hs and 1.2 Hs in 30 simulated 3-hour records against
    Kimura's Markov-chain law and the independent-wave law: Kimura within 10 % (the Markov
    approximation) and closer than the independent law."""
    from mjship.waves.components import synthesise_fft
    from mjship.waves.groups import correlation_parameter, mean_run_length
    from mjship.waves.spectra import Jonswap
    from mjship.waves.statistics import zero_upcrossing_waves
    spec = Jonswap(4.0, 10.0, gamma=3.3)
    w = np.linspace(1e-3, 6, 60001)
    kappa = correlation_parameter(w, spec(w))
    rng = np.random.default_rng(1)
    heights = [zero_upcrossing_waves(*synthesise_fft(spec, 10800.0, 0.25, rng))[0] for _ in range(30)]
    rows, out = [], []
    for ratio in (1.0, 1.2):
        lens = []
        for h in heights:
            d = np.diff(np.r_[0, (h > ratio * 4.0).astype(int), 0])
            lens.append(np.nonzero(d == -1)[0] - np.nonzero(d == 1)[0])
        lens = np.concatenate(lens)
        sim, sd = lens.mean(), lens.std() / np.sqrt(lens.size)
        kim, ind = mean_run_length(ratio * 4.0, 4.0, kappa), mean_run_length(ratio * 4.0, 4.0)
        rows.append({"H/Hs": ratio, "simulated": sim, "sd": sd, "Kimura": kim, "independent": ind,
                     "runs": lens.size})
        dev = abs(kim / sim - 1)
        out.append(CheckResult(f"mean run length H = {ratio} Hs", dev, 0.10,
                               dev < 0.10 and abs(kim - sim) < abs(ind - sim),
                               f"simulated {sim:.3f} +- {sd:.3f}, Kimura {kim:.3f}, independent "
                               f"{ind:.3f} (kappa = {kappa:.3f}); tolerance 10 % for the Markov "
                               "approximation, and Kimura must beat the independent law"))
    out[0].table = rows
    return out
