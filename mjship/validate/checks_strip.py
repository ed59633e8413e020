"""Strip theory (mjship.strip.strip3d + mjship.frequency) against 3-D BEM and DYNING's table.

- Wigley hull L 100, B 16, T 6 m at zero speed in head seas: heave and pitch RAOs against
  Capytaine side by side. Tolerances: strip theory neglects 3-D end effects, which matter more
  as the waves shorten: 5 % for lambda/L >= 2 and 10 % for 1 <= lambda/L < 2.
- DYNING pontoon (Vredeveldt & Journee 1993, Table 6.1): sway and roll in beam waves against SEAWAY
  (the frequency-domain strip program of the table), Lewis sections as SEAWAY uses, with the table's
  linear roll damping kappa = 0.05 read as the fraction of critical damping of the roll mode,
  B44_add = 2 kappa sqrt((I44 + A44(w_n)) C44) (Journee's non-dimensional roll damping, Vredeveldt &
  Journee 1993, sect. 3.3; its linear decay phi'' + 2 kappa w_n phi' + w_n^2 phi = 0). 10 % away
  from the roll resonance (|w/w_n - 1| < 0.3 excluded, shaded in the plot). The table is compared
  with the table program's method: Korvin-Kroukovsky's relative-motion wave loads with the section's
  relative sway, heave and roll as area means of the incident orbital displacements, referred to the
  waterline origin O of the 2-D coefficients (strip3d ``diffraction="relative_motion_roll"``, no
  fitted coefficient; rebuilt from the principle, as the SEAWAY manuals' equations could not be
  reached to cite). Measured: sway within 0.15 % and roll within 0.7 % at every listed frequency
  (2.5 % at the 2 rad/s roll cancellation), roll phase within 0.11 deg; the table's 3-digit rounding
  is 0.1-0.6 %. Beside it: the exact 2-D diffraction (Haskind/STF, strip3d's default) and Capytaine
  (3-D BEM) agree with each other and with SEAWAY to 8 % up to 2 rad/s, but from 2.5 rad/s they give
  13-21 % less sway (2x more at 5 rad/s, where the sway nearly vanishes) and 41-54 % less roll. The
  relative-motion idea takes one "equivalent" orbital motion for a section 0.2-0.85 wavelengths wide
  and no shadowing of the lee side; it is not energy-consistent: for a 2-D section in waves from one
  side the Haskind-Newman relation fixes |f_j| = sqrt(rho g^2 b_jj / omega) per unit length (energy
  flux of the radiated waves), so with the sections' own B44 the roll is bounded whatever the
  phases, |phi| <= (|M4|_HN + |Z42| |y|) / |Z44| with the table's sway |y|, and SEAWAY's roll at 4-5
  rad/s lies 13-38 % above that bound. The relative-motion variant without relative roll (SEAWAY's
  sway within 2.4 %) misses the roll by up to 97 %; referring the relative roll to G instead of O
  misses it by up to 11 % (39 % at the cancellation) and the sway by up to 18 %.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from mjship.validate.registry import CheckResult, check

from mjship.assets_path import asset_root

REF_DIR = asset_root() / "reference"   # tables transcribed from the papers


def _ship(name):
    from mjship.ship import Ship
    return Ship.from_toml(asset_root() / "ships" / name)


def _mass_matrix(ship):
    M = np.zeros((6, 6))
    M[:3, :3] = ship.mass * np.eye(3)
    M[3:, 3:] = ship.inertia
    return M


@check("strip_wigley_vs_capytaine", reference="Capytaine 3.0 BEM (3-D, zero speed)",
       slow=True)
def wigley_vs_capytaine(outdir):
    """Heave and pitch RAOs of a Wigley hull (L 100, B 16, T 6 m) at zero speed in head seas:
    strip theory (21 close-fit stations) against Capytaine's 3-D BEM. Strip theory neglects the
    3-D end effects, which grow as the waves shorten: 5 % for lambda/L >= 2, 10 % for
    1 <= lambda/L < 2."""
    from mjship.io.capytaine import run_capytaine
    from mjship.frequency import solve_rao
    from mjship.geometry.hulls import wigley
    from mjship.strip.strip3d import wigley_model

    L, B, T, D = 100.0, 16.0, 6.0, 10.0
    ship = _ship("wigley.toml")
    lam = np.array([4.0, 3.0, 2.5, 2.0, 1.75, 1.5, 1.25, 1.0])
    omega = np.sqrt(2 * np.pi * ship.g / (lam * L))
    t0 = time.perf_counter()
    model = wigley_model(L, B, T, ship.cog, n_stations=21, n_points=24, method="closefit",
                         n_panels=32, rho=ship.rho, g=ship.g)
    M = _mass_matrix(ship)
    strip_db = model.hydrodb(omega, [np.pi], 0.0, inertia_matrix=M)
    t_strip = time.perf_counter() - t0
    mesh = wigley(L, B, T, D, n_x=31, n_z=8)
    cpt_db, t_cpt, n_pan = run_capytaine(mesh, ship.draft, ship.cog, ship.mass, ship.inertia,
                                         omega, [np.pi], rho=ship.rho, g=ship.g)
    rs = solve_rao(strip_db)["rao"].isel(forward_speed=0, wave_direction=0)
    rc = solve_rao(cpt_db)["rao"].isel(forward_speed=0, wave_direction=0)
    results, table = [], []
    for i in range(lam.size):
        table.append({"lambda/L": float(lam[i]), "omega": float(omega[i]),
                      "heave_strip": float(abs(rs.sel(dof="Heave")[i])),
                      "heave_capytaine": float(abs(rc.sel(dof="Heave")[i])),
                      "pitch_strip_deg": float(np.degrees(abs(rs.sel(dof="Pitch")[i]))),
                      "pitch_capytaine_deg": float(np.degrees(abs(rc.sel(dof="Pitch")[i])))})
    plot = _plot_wigley(outdir, lam, rs, rc)
    for dof in ("Heave", "Pitch"):
        dev = np.abs(np.abs(rs.sel(dof=dof).values) / np.abs(rc.sel(dof=dof).values) - 1)
        for mask, tol, label in ((lam >= 2, 0.05, "lambda/L >= 2"),
                                 ((lam >= 1) & (lam < 2), 0.10, "1 <= lambda/L < 2")):
            d = float(dev[mask].max())
            results.append(CheckResult(
                f"Wigley {dof.lower()} RAO, {label}", d, tol, d <= tol,
                f"max |strip|/|Capytaine| - 1 = {d:.3f} over lambda/L {lam[mask].tolist()}; strip "
                f"21 stations closefit {t_strip:.1f} s, Capytaine {n_pan} panels {t_cpt:.1f} s",
                table=table if (dof == "Heave" and tol == 0.05) else None, plots=[plot]))
    return results


def _plot_wigley(outdir, lam, rs, rc):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for a, dof, s in ((ax[0], "Heave", 1.0), (ax[1], "Pitch", np.degrees(1))):
        a.plot(lam, np.abs(rs.sel(dof=dof).values) * s, "o-", label="mjship strip theory")
        a.plot(lam, np.abs(rc.sel(dof=dof).values) * s, "s--", label="Capytaine 3-D BEM")
        a.set_xlabel("lambda / L")
        a.set_ylabel(f"{dof} RAO [{'m/m' if dof == 'Heave' else 'deg/m'}]")
        a.set_title(f"Wigley L100 B16 T6, head seas, {dof.lower()}")
        a.grid(alpha=0.3)
        a.legend()
    fig.tight_layout()
    path = Path(outdir) / "strip_wigley_vs_capytaine.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)


def _table_6_1():
    """Vredeveldt & Journee (1993), Table 6.1 as an array (one row per frequency)."""
    rows = np.loadtxt(REF_DIR / "dyning_table_6_1.csv", delimiter=",", comments="#", skiprows=3,
                      usecols=range(7))
    return rows   # omega, sway_seaway, sway_dyning, roll_seaway, roll_dyning, phase_s, phase_d


def haskind_newman_amplitude(db, dof, length):
    """Exciting-force magnitude allowed by the Haskind-Newman relation for a prismatic hull in
    beam waves.

    Per unit length of a 2-D section in deep water with waves from one side
    |f_j|^2 = rho g^2 b_jj / omega (the exciting force is fixed by the amplitude of the waves that
    mode j radiates, whose energy flux is b_jj |v|^2 / 2; Newman 1962). Every strip sees the wave
    in phase, so |F_j| = L |f_j| = sqrt(rho g^2 B_jj L / omega) with B_jj = L b_jj.

    Parameters
    ----------
    db : xarray.Dataset
        Hydrodynamic database (zero speed; about its rotation centre).
    dof : str
        Mode name, e.g. ``"Roll"``.
    length : float
        Hull length [m].

    Returns
    -------
    ndarray (n_omega,)
        |F_j| [N or N m per m wave amplitude].
    """
    from mjship.hydrodb import matrix
    from mjship.conventions import DOF_NAMES

    j = list(DOF_NAMES).index(dof)
    ds = db.isel(forward_speed=0) if "forward_speed" in db.dims else db
    b = matrix(ds, "radiation_damping")[..., j, j]
    w = ds["omega"].values
    return np.sqrt(np.maximum(b, 0.0) * ds.attrs["rho"] * ds.attrs["g"] ** 2 * length / w)


def roll_upper_bound(db, extra_damping, sway_amplitude, length):
    """Largest roll that a roll moment of at most the Haskind-Newman magnitude gives with a given
    sway, whatever the phases.

    From the roll row of the equations of motion Z44 phi + Z42 y = M4
    (Z = -w^2 (M + A) - i w (B + B_x) + C, zero speed): |phi| <= (|M4|_HN + |Z42| |y|) / |Z44|.

    Parameters
    ----------
    db : xarray.Dataset
        Hydrodynamic database with inertia and stiffness.
    extra_damping : ndarray (6, 6)
        Damping added to the potential damping [SI].
    sway_amplitude : ndarray (n_omega,)
        Sway amplitude [m per m wave amplitude].
    length : float
        Hull length [m].

    Returns
    -------
    ndarray (n_omega,)
        Roll amplitude bound [rad per m wave amplitude].
    """
    from mjship.hydrodb import matrix

    ds = db.isel(forward_speed=0) if "forward_speed" in db.dims else db
    w = ds["omega"].values[:, None, None]
    M = ds["inertia_matrix"].transpose("influenced_dof", "radiating_dof").values
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    Z = (-w ** 2 * (M + matrix(ds, "added_mass")) - 1j * w * (matrix(ds, "radiation_damping")
         + extra_damping) + C)
    m4 = haskind_newman_amplitude(db, "Roll", length)
    return (m4 + np.abs(Z[:, 3, 1]) * np.asarray(sway_amplitude)) / np.abs(Z[:, 3, 3])


@check("strip_dyning_pontoon_table_6_1", reference="Vredeveldt & Journee 1993, Table 6.1, "
       "SEAWAY strip theory; Haskind/STF and Capytaine beside it", slow=True)
def dyning_pontoon(outdir):
    """Sway and roll of the DYNING pontoon in beam waves against SEAWAY in Vredeveldt & Journee
    (1993), Table 6.1, with the table's method (relative-motion loads with relative roll): 10 %
    on the amplitudes away from the roll resonance, where the result rests on the loads and not
    on the reading of the damping, and 2 deg on the roll phase; beside it the exact 2-D
    diffraction (10 % in long waves), the Haskind-Newman relation that bounds SEAWAY's roll
    (5 %, Lewis potentials on 40 panels) and the natural roll period (1 %, the table's 5.139 s).
    The module docstring gives the reasoning."""
    ship = _ship("dyning_pontoon.toml")
    L = 3.0
    kappa = 0.05
    ref = _table_6_1()
    w_ref = ref[:, 0]
    w = np.unique(np.concatenate([w_ref, np.linspace(0.3, 5.5, 53)]))
    p = _pontoon_raos(ship, w, kappa)
    at = np.searchsorted(w, w_ref)
    cpt = _pontoon_capytaine(ship, w_ref, p["Bx"])
    runs = _pontoon_runs(p, at, cpt)
    wn = p["wn"]
    away = np.abs(w_ref / wn - 1) >= 0.3
    # the roll cancellation above resonance (table 1.28 deg/m at 2 rad/s): a relative deviation
    # there measures the cancellation, not the loads; reported, excluded from the 10 % figure
    meaningful = ~((w_ref > wn) & (ref[:, 3] < 0.15 * ref[:, 3].max()))
    rows = away & meaningful
    bound = np.degrees(roll_upper_bound(p["db"], p["Bx"], np.interp(w, w_ref, ref[:, 1]), L))
    table = _pontoon_table(ref, runs, bound[at])
    why = _pontoon_why(ref, runs, rows, bound[at])
    note = (f"roll damping: kappa = {kappa} of critical, B44 = {p['Bx'][3, 3]:.4g} N m s added to "
            f"the potential damping; w_n = {wn:.4f} rad/s (T_n = {2 * np.pi / wn:.3f} s; "
            "Vredeveldt & Journee: 5.139 s); resonance region |w/w_n - 1| < 0.3 excluded (shaded "
            "in the plot); Lewis sections (area coefficient clamped to 0.999 as DYNING)")
    plot = _plot_pontoon(outdir, w, p["r"], p["r0"], ref, wn, cpt, p["r_rm"], p["r_sw"], bound)
    res = _seaway_results(ref, runs, away, rows, p["r_sw"].sel(dof="Roll").values[at], note,
                          why, table, plot)
    res.append(_haskind_vs_seaway(ref, runs, rows))
    res.append(_haskind_newman_obeyed(p["db"], w, L))
    tn = 2 * np.pi / wn
    dev_t = abs(tn / 5.139 - 1)
    res.append(CheckResult("DYNING pontoon natural roll period", dev_t, 0.01, dev_t <= 0.01,
                           f"T_n = {tn:.3f} s from C44 / (I44 + A44(w_n)); Vredeveldt & Journee "
                           "(1993): 5.139 s"))
    return res


def _pontoon_raos(ship, w, kappa):
    """RAOs of the pontoon's Lewis-section strip model with each diffraction method.

    Parameters
    ----------
    ship : Ship
        The intact DYNING pontoon.
    w : ndarray
        Wave frequencies [rad/s].
    kappa : float
        Linear roll damping as a fraction of critical.

    Returns
    -------
    dict
        ``db`` (Haskind/STF database), ``Bx`` (6x6 extra roll damping [N m s]), ``wn`` (roll
        natural frequency [rad/s]) and the beam-sea RAOs ``r`` (Haskind/STF), ``r0`` (the same
        with potential damping only), ``r_rm`` (relative motion without relative roll) and
        ``r_sw`` (SEAWAY's relative-motion loads with relative roll).
    """
    from mjship.frequency import solve_rao
    from mjship.rolldamping.equivalent import critical_roll_damping
    from mjship.strip.strip3d import box_model

    M = _mass_matrix(ship)
    model = box_model(3.0, 2.1, 0.625, ship.cog, n_stations=3, method="lewis", n_panels=40,
                      rho=ship.rho, g=ship.g)

    def rao(method, damped=True):
        db = model.hydrodb(w, [np.pi / 2], 0.0, inertia_matrix=M, diffraction=method)
        extra = critical_roll_damping(db, kappa)[0] if damped else None
        return db, solve_rao(db, extra_damping=extra)["rao"].isel(forward_speed=0,
                                                                  wave_direction=0)

    db, r = rao("haskind")                       # exact 2-D diffraction (STF / Haskind)
    Bx, wn = critical_roll_damping(db, kappa)
    return dict(db=db, r=r, Bx=Bx, wn=wn, r0=rao("haskind", damped=False)[1],
                r_rm=rao("relative_motion")[1],            # without relative roll
                r_sw=rao("relative_motion_roll")[1])       # SEAWAY's loads (strip3d)


def _pontoon_runs(p, at, cpt):
    """Sway [m/m] and roll [deg/m] amplitudes of each method at the table's frequencies (indices
    ``at`` into the computed ones), by label; Capytaine's when it ran."""
    def amp(rr):
        return (np.abs(rr.sel(dof="Sway").values)[at],
                np.degrees(np.abs(rr.sel(dof="Roll").values))[at])

    runs = {"SEAWAY relative motion": amp(p["r_sw"]), "Haskind/STF": amp(p["r"]),
            "relative motion, no relative roll": amp(p["r_rm"])}
    if cpt is not None:
        runs["Capytaine"] = cpt
    return runs


def _pontoon_table(ref, runs, bound):
    """Report rows: the table's sway and roll beside each method's and the roll bound [deg/m]."""
    table = []
    for j in range(len(ref)):
        row = {"omega": float(ref[j, 0]), "sway_SEAWAY": float(ref[j, 1]),
               "roll_SEAWAY": float(ref[j, 3])}
        for label, key in (("SEAWAY relative motion", "rm_roll"), ("Haskind/STF", "haskind"),
                           ("Capytaine", "capytaine")):
            if label in runs:
                row[f"sway_{key}"] = float(runs[label][0][j])
                row[f"roll_{key}"] = float(runs[label][1][j])
        row["roll_bound_deg"] = float(bound[j])
        table.append(row)
    return table


def _pontoon_why(ref, runs, rows, bound):
    """Text: where each method meets 10 %, and why the methods part at short waves."""
    w_ref = ref[:, 0]

    def within(dev, mask):   # the listed frequencies where a method meets 10 %
        return [float(x) for x in w_ref[mask & (np.abs(dev) <= 0.10)]]

    verdict = "; ".join(
        f"{label}: sway within 10 % at {within(s_ / ref[:, 1] - 1, np.ones(len(w_ref), bool))}, "
        f"roll at {within(r_ / ref[:, 3] - 1, rows)} rad/s" for label, (s_, r_) in runs.items())
    over = ref[:, 3] / bound
    return (f"{verdict}. Why the methods part at short waves (lambda = 2 pi g / w^2 = 9.9 m at "
            "2.5 rad/s, 5.0 m at 3.5, 2.5 m at 5 against B = 2.1 m): the relative-motion loads "
            "take one 'equivalent' (area-mean) orbital motion per section and no lee-side "
            "shadowing, which is what SEAWAY computed; Haskind (exact 2-D diffraction by "
            "reciprocity) and Capytaine (3-D) agree with each other, and SEAWAY's roll exceeds "
            "the largest roll any potential-flow moment allows (Haskind-Newman magnitude with "
            "the sections' B44, table sway, any phases) by the factors "
            f"{np.round(over[w_ref >= 4.0], 2).tolist()} at {w_ref[w_ref >= 4.0].tolist()} rad/s")


def _seaway_results(ref, runs, away, rows, roll_sw, note, why, table, plot):
    """Sway, roll and roll phase of the table's method against SEAWAY.

    Parameters
    ----------
    ref : ndarray (n, 7)
        Table 6.1 rows.
    runs : dict
        Amplitudes by method (:func:`_pontoon_runs`).
    away, rows : ndarray of bool (n,)
        Table frequencies outside the resonance region; and also off the roll cancellation.
    roll_sw : ndarray of complex (n,)
        Roll RAO [rad/m] of the table's method at the table's frequencies.
    note, why : str
        Text for the summaries.
    table : list of dict
        Report rows.
    plot : str
        Path of the plot.

    Returns
    -------
    list of CheckResult
    """
    w_ref = ref[:, 0]
    sw_s, sw_r = runs["SEAWAY relative motion"]
    dev_s = np.abs(sw_s / ref[:, 1] - 1)
    dev_r = np.abs(sw_r / ref[:, 3] - 1)
    res = []
    d = float(dev_s.max())
    res.append(CheckResult(
        "DYNING pontoon sway vs SEAWAY, as the table's program computed (relative-motion loads "
        "with relative roll)", d, 0.10, d <= 0.10,
        f"max relative deviation {d:.4f} at {w_ref[np.argmax(dev_s)]:.2f} rad/s over all listed "
        f"omega {w_ref.tolist()}; {note}. {why}", table=table, plots=[plot]))
    d = float(dev_r[away].max())
    res.append(CheckResult(
        "DYNING pontoon roll vs SEAWAY away from resonance, as the table's program computed", d,
        0.10, d <= 0.10,
        f"max relative deviation {d:.4f} at {w_ref[away][np.argmax(dev_r[away])]:.2f} rad/s over "
        f"omega {w_ref[away].tolist()} (the largest at the 2 rad/s cancellation, 1.28 deg/m; "
        f"elsewhere <= {dev_r[rows].max():.4f}; inside the resonance region "
        f"{np.round(dev_r[~away], 4).tolist()} at {w_ref[~away].tolist()} rad/s); {note}",
        plots=[plot]))
    # roll phase: SEAWAY's epsilon in phi = phi_a cos(omega t + epsilon) is minus Capytaine's
    # phase angle; sensitive to the roll damping near resonance (kappa 0 / 0.1 give 270.0 /
    # 244.2 deg at 1 rad/s against the table's 256.4) and to the wave loads above it
    ph = (-np.degrees(np.angle(roll_sw))) % 360
    dph = float(np.abs((ph - ref[:, 5] + 180) % 360 - 180).max())
    res.append(CheckResult(
        "DYNING pontoon roll phase vs SEAWAY at all listed omega (kappa reading and loads)", dph,
        2.0, dph <= 2.0, f"max |phase - SEAWAY| = {dph:.2f} deg: {np.round(ph, 1).tolist()} vs "
        f"{ref[:, 5].tolist()} deg (deviation in degrees)"))
    return res


def _haskind_vs_seaway(ref, runs, rows):
    """Exact potential flow (Haskind/STF) against the table in long waves (not the table's
    method): 10 % at w <= 2 rad/s, the shorter waves reported."""
    w_ref = ref[:, 0]
    hs, hr = runs["Haskind/STF"]
    dh = np.abs(hs / ref[:, 1] - 1)
    dhr = np.abs(hr / ref[:, 3] - 1)
    low = w_ref <= 2.0
    d = float(max(dh[low].max(), dhr[low & rows].max()))
    return CheckResult(
        "DYNING pontoon Haskind/STF (exact 2-D diffraction) vs SEAWAY, long waves (w <= 2 rad/s)",
        d, 0.10, d <= 0.10,
        f"max relative deviation {d:.3f} (sway over {w_ref[low].tolist()}, roll over "
        f"{w_ref[low & rows].tolist()}); shorter waves: sway "
        f"{np.round(hs[~low] / ref[~low, 1] - 1, 2).tolist()}, roll "
        f"{np.round(hr[~low] / ref[~low, 3] - 1, 2).tolist()} at {w_ref[~low].tolist()} rad/s, "
        "the relative-motion approximation and not a defect of either (module docstring)")


def _haskind_newman_obeyed(db, w, L):
    """The roll bound on SEAWAY rests on the Haskind-Newman relation: mjship's roll moments must
    obey it. Lewis potentials on 40 panels of the mapped contour: ~4 %, so 5 % (close-fit
    converges to < 1 %, see tests/test_strip3d_pontoon.py). Below 1 rad/s B44 -> 0 and the
    relative measure is void."""
    hn = haskind_newman_amplitude(db, "Roll", L)
    f4 = np.abs(db["excitation_force"].isel(wave_direction=0).sel(influenced_dof="Roll").values)
    sel = w >= 1.0
    d = float(np.max(np.abs(f4[sel] / hn[sel] - 1)))
    return CheckResult(
        "DYNING pontoon roll moment obeys Haskind-Newman (grounds the bound on SEAWAY's roll)", d,
        0.05, d <= 0.05, f"max | |M4| / sqrt(rho g^2 B44 L / w) - 1 | = {d:.3f} over "
        f"{w[sel].min():.1f}-{w[sel].max():.1f} rad/s (Haskind/STF loads, Lewis sections)")


def _pontoon_capytaine(ship, w, Bx):
    try:
        from mjship.io.capytaine import run_capytaine
    except ImportError:
        return None
    from mjship.frequency import solve_rao
    from mjship.geometry.hulls import box
    try:
        db, _, _ = run_capytaine(box(3.0, 2.1, 1.25, n_x=13, n_y=4, n_z=4), ship.draft, ship.cog,
                                 ship.mass, ship.inertia, w, [np.pi / 2], rho=ship.rho, g=ship.g)
    except ImportError:
        return None
    r = solve_rao(db, extra_damping=Bx)["rao"].isel(forward_speed=0, wave_direction=0)
    return np.abs(r.sel(dof="Sway").values), np.degrees(np.abs(r.sel(dof="Roll").values))


def _plot_pontoon(outdir, w, r, r0, ref, wn, cpt, r_rm, r_sw, bound):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    for a, dof, s, col, unit in ((ax[0], "Sway", 1.0, 1, "m/m"),
                                 (ax[1], "Roll", np.degrees(1), 3, "deg/m")):
        a.axvspan(0.7 * wn, 1.3 * wn, color="0.9", label="roll resonance region (excluded)")
        a.plot(w, np.abs(r_sw.sel(dof=dof).values) * s, "-", color="C2", lw=2,
               label="mjship, relative-motion loads with relative roll (SEAWAY's)")
        a.plot(w, np.abs(r.sel(dof=dof).values) * s, "-", color="C0",
               label="mjship, Haskind/STF loads (exact 2-D diffraction)")
        a.plot(w, np.abs(r0.sel(dof=dof).values) * s, ":", color="C1",
               label="mjship, Haskind/STF, potential damping only")
        a.plot(w, np.abs(r_rm.sel(dof=dof).values) * s, "-.", color="C4",
               label="mjship, relative motion without relative roll")
        a.plot(ref[:, 0], ref[:, col], "ko", label="SEAWAY (Table 6.1)")
        a.plot(ref[:, 0], ref[:, col + 1], "k+", ms=9, label="DYNING (Table 6.1)")
        if cpt is not None:
            a.plot(ref[:, 0], cpt[0 if dof == "Sway" else 1], "s", mfc="none", color="C3",
                   label="Capytaine 3-D BEM")
        a.set_xlabel("omega [rad/s]")
        a.set_ylabel(f"{dof} [{unit}]")
        a.set_title(f"DYNING pontoon, beam waves: {dof.lower()} (kappa 0.05)")
        a.grid(alpha=0.3)
    ax[1].plot(w, bound, "--", color="0.4", label="largest potential-flow roll (Haskind-Newman)")
    ax[1].set_ylim(0, 25)
    ax[0].legend(fontsize=7)
    ax[1].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    path = Path(outdir) / "strip_dyning_pontoon.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)
