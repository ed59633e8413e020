"""Checks of the Cummins time domain: radiation memory consistency, the state-space fit,
time-domain RAOs against the frequency domain, irregular-sea statistics, body-nonlinear
excitation. Databases: the Capytaine 3.0 databases in assets/hydrodb/capytaine (made by
assets/hydrodb/capytaine/make_capytaine_dbs.py).

The frequency-domain side is mjship.frequency.solve_rao with the same M, A, B, C, F (and the same
extra linear roll damping, DYNING's kappa = 0.05), so the comparison isolates the time-domain
machinery: K(t) from B, A_inf, the state-space fit, the excitation sum and MuJoCo's integration.
"""
from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from mjship.assets_path import asset_root
from mjship.validate.registry import CheckResult, check

DATA = asset_root() / "hydrodb" / "capytaine"
PONTOON_DB = DATA / "pontoon_capytaine.nc"
WIGLEY_DB = DATA / "wigley_capytaine.nc"
KAPPA = 0.05  # DYNING's linear roll damping coefficient (assets/reference/dyning_pontoon.md)


@functools.lru_cache(maxsize=None)
def _db(path):
    from mjship.hydrodb import load_hydrodb
    return load_hydrodb(path)


@functools.lru_cache(maxsize=None)
def _model(path, dofs=None):
    from mjship import radiation as rad
    return rad.radiation_model(_db(path), dofs_active=None if dofs is None else list(dofs))


def _pontoon():
    from mjship.cases import timedomain as td
    from mjship.geometry import hulls
    ds = _db(PONTOON_DB)
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    ship = td.linear_ship_for_hydrodb(ds, hulls.box(3.0, 2.1, 1.25), 0.625, length=3.0,
                                      beam=2.1, depth=1.25)
    A44 = float(_model(PONTOON_DB).A[:, 3, 3].mean())
    Bx = np.zeros(6)
    Bx[3] = 2 * KAPPA * np.sqrt(C[3, 3] * (ship.inertia[0, 0] + A44))
    return ds, C, ship, Bx


def _wigley():
    """Wigley fixture for the heave/pitch comparison. Its coarse-mesh surge, roll and yaw
    damping do not decay within the database (K(t) refuses them), so the radiation model
    holds heave and pitch; surge is held in the frequency domain too (its rows removed and a
    large damping), and sway, roll and yaw, not excited in head seas, get linear damping so that
    no free-floating drift or gyroscopic roll-yaw growth (see the report) disturbs the run."""
    from mjship.cases import timedomain as td
    from mjship.geometry import hulls
    ds = _db(WIGLEY_DB).copy()
    for v in ("added_mass", "radiation_damping"):
        a = ds[v].values.copy()
        a[..., 0, :] = 0.0
        a[..., :, 0] = 0.0
        ds[v] = (ds[v].dims, a)
    for v in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        f = ds[v].values.copy()
        f[..., 0] = 0.0
        ds[v] = (ds[v].dims, f)
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    ship = td.linear_ship_for_hydrodb(ds, hulls.wigley(10.0, 1.0, 0.625, 1.0), 0.625,
                                      length=10.0, beam=1.0, depth=1.0)
    Bx = np.zeros(6)
    Bx[1] = ship.mass * 1.0                                        # 1/s
    Bx[3] = 2 * 0.3 * np.sqrt(C[3, 3] * ship.inertia[0, 0] * 1.5)  # 30 % critical
    Bx[5] = ship.inertia[2, 2] * 1.0
    return ds, C, ship, Bx


@check("radiation_ogilvie_consistency", reference="Ogilvie (1964) relations (Vredeveldt & Journee 1993, sec. 3.2); "
       "Capytaine 3.0 pontoon and Wigley databases")
def ogilvie_consistency(outdir):
    """Added mass rebuilt from the retardation function, A(w) = A_inf - (1/w) int K(t) sin(w t)
    dt, against the database's A(w), for the pontoon and the Wigley hull. Ogilvie's relations are
    exact; 2 % of max |A| is what the coarse Capytaine databases' truncated frequency range and
    the finite t_max of K(t) leave."""
    out = []
    for label, path, names in (("pontoon", PONTOON_DB, ("Surge", "Sway", "Heave", "Roll",
                                                         "Pitch", "Yaw")),
                               ("wigley", WIGLEY_DB, ("Heave", "Pitch"))):
        dofs = None if label == "pontoon" else (2, 4)
        m = _model(path, dofs)
        rows, worst = [], 0.0
        for (i, j), (da, dbb) in m.consistency().items():
            rows.append({"entry": f"{i}-{j}", "dev_A": da, "dev_B": dbb})
            if i in names and j in names:
                worst = max(worst, da)
        out.append(CheckResult(
            f"{label}: A(omega) rebuilt from K(t) and A_inf", worst, 0.02, worst <= 0.02,
            f"max over omega of |A_rebuilt - A_db| / max|A_db| for the {'/'.join(names)} entries "
            f"(A_inf from the database, t_max = {m.t_max:.1f} s, top frequency "
            f"{m.omega[-1]:.1f} rad/s); all entries in the table", rows))
    return out


@check("radiation_state_space_fit", reference="vector fitting (Gustavsen & Semlyen 1999), "
       "Perez & Fossen (2008) properties; pontoon Capytaine database")
def state_space_fit(outdir):
    """Vector-fitted state-space radiation model of the pontoon: its fit error against H(i w) of
    K(t) (the fit's own 0.5 % target, with stable poles and passivity), and its B, A and impulse
    response against the database and K(t); the tolerances add the database's transform
    consistency to the fit error, as each summary says."""
    from mjship import radiation as rad
    m = _model(PONTOON_DB)
    ss = rad.fit_state_space(m)
    Hf = ss.response(m.omega)
    kf = ss.impulse(m.t)
    rows, wA, wB, wK = [], 0.0, 0.0, 0.0
    for (i, j), e in ss.entries.items():
        dB = np.abs(Hf[:, i, j].real - m.B[:, i, j]).max() / np.abs(m.B[:, i, j]).max()
        A_fit = m.A_inf[i, j] + Hf[:, i, j].imag / m.omega
        dA = np.abs(A_fit - m.A[:, i, j]).max() / np.abs(m.A[:, i, j]).max()
        dK = np.abs(kf[:, i, j] - m.K[:, i, j]).max() / np.abs(m.K[:, i, j]).max()
        rows.append({"entry": f"{i}-{j}", "order": e["order"], "fit_error": e["error"],
                     "dev_B_db": dB, "dev_A_db": dA, "dev_K": dK})
        wA, wB, wK = max(wA, dA), max(wB, dB), max(wK, dK)
    worst_fit = max(e["error"] for e in ss.entries.values())
    stable = bool(np.all(ss.poles.real < 0))
    return [
        CheckResult("fit error against H(i omega) of K(t)", worst_fit, ss.tol,
                    worst_fit <= ss.tol and stable and ss.passive,
                    f"{ss.n} states; all poles in the left half plane: {stable}; passive "
                    f"(min eig Re H / max = {ss.min_eig:.2g}): {ss.passive}", rows),
        CheckResult("fitted B against the database", wB, 0.015, wB <= 0.015,
                    "fit tolerance 0.5 % of max|H| plus the database's transform consistency"),
        CheckResult("fitted A against the database", wA, 0.025, wA <= 0.025,
                    "fit tolerance plus the Ogilvie consistency of the coarse database (~2 %)"),
        CheckResult("impulse response against K(t)", wK, 10 * ss.tol, wK <= 10 * ss.tol,
                    "max |C e^{At} B - K| / max |K|; tolerance: K = (1/pi) int H e^{i w t} dw "
                    "turns the 0.5 % error of H over 0..3 omega_N into up to (3 omega_N max|H| "
                    "/ int B dw) times that, about 10 x for these entries"),
    ]


def _rao_runs(setup, path, heading, dofs, indices, wave_dofs=None, form="statespace",
              fd_extra=None, radiation_params=None):
    from mjship import postpro
    from mjship.cases import timedomain as td
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate
    ds, C, ship, Bx = setup
    Bfd = np.zeros(6) if Bx is None else Bx.copy()
    if fd_extra is not None:
        Bfd = Bfd + fd_extra
    w_fd, rao_fd = td.frequency_rao(ds, heading, ship=ship, extra_damping=np.diag(Bfd))
    om = ds["omega"].values
    res = []
    for i in indices:
        w = float(om[i])
        T = 2 * np.pi / w
        waves = {"type": "regular", "amplitude": 0.01, "omega": w,
                 "direction_deg": float(np.degrees(heading)), "ramp": 3 * T}
        txt = td.scenario_text(str(DATA / "pontoon.toml"), str(path),
                               float(max(60, 20 * T) + 10 * T), 0.01, waves, form=form,
                               stiffness=C, damping=Bx, dofs=wave_dofs,
                               radiation_params=radiation_params)
        rec, sim = simulate(Scenario.from_toml_text(txt, file=str(DATA / "validate.toml")),
                            ship=ship)
        X, _ = postpro.rao_from_record(rec, sim.sea, n_periods=5)
        res.append((w, X, rao_fd[i]))
    return res


def _rao_results(label, res, dofs):
    out = []
    for k, name in dofs:
        dev = np.array([abs(abs(X[k]) - abs(F[k])) / abs(F[k]) for _, X, F in res])
        ph = np.array([np.degrees(np.angle(X[k] / F[k])) for _, X, F in res])
        rows = [{"omega": w, "td": abs(X[k]), "fd": abs(F[k]), "dev": d, "phase_dev_deg": p}
                for (w, X, F), d, p in zip(res, dev, ph)]
        out.append(CheckResult(f"{label} {name}: mean amplitude deviation", float(dev.mean()),
                               0.01, bool(dev.mean() <= 0.01),
                               f"{len(res)} frequencies; phase deviation max "
                               f"{np.abs(ph).max():.2f} deg", rows))
        out.append(CheckResult(f"{label} {name}: largest amplitude deviation", float(dev.max()),
                               0.03, bool(dev.max() <= 0.03),
                               f"at omega = {res[int(dev.argmax())][0]:.3f} rad/s"))
    return out


@check("timedomain_rao_pontoon", reference="DYNING Table 6.1 procedure (Vredeveldt & Journee 1993, ch. 6): "
       "regular-wave runs vs frequency-domain RAOs, pontoon beam seas", slow=True)
def rao_pontoon(outdir):
    """Sway and roll RAOs of the pontoon in beam seas from regular-wave time-domain runs (state
    space and direct convolution) against the frequency-domain RAOs of the same M, A, B, C, F.
    The same linear model on both sides: mean deviation 1 %, largest 3 %, for the radiation fit
    (~1-2 % in A) and the amplitude extraction from five periods."""
    out = []
    for form in ("statespace", "convolution"):
        res = _rao_runs(_pontoon(), PONTOON_DB, np.pi / 2, None,
                        (4, 8, 10, 12, 14, 17, 20, 24, 28, 39), form=form)
        out += _rao_results(f"pontoon beam seas ({form})", res, ((1, "sway"), (3, "roll")))
    return out


@check("timedomain_rao_wigley", reference="time-domain vs frequency-domain RAOs, Wigley hull "
       "head seas, zero speed (Capytaine database; Fn 0.2 in timedomain_rao_wigley_speed)",
       slow=True)
def rao_wigley(outdir):
    """Heave and pitch RAOs of the Wigley hull in head seas at zero speed, time domain against
    frequency domain with the same coefficients (surge held in both); tolerances as
    :func:`rao_pontoon`."""
    setup = _wigley()
    lock = np.zeros(6)
    lock[0] = 1e12  # surge held in the frequency domain, as in the time domain (no surge force)
    res = _rao_runs(setup, WIGLEY_DB, np.pi, None, (8, 12, 16, 18, 20, 22, 24, 28, 31, 34),
                    wave_dofs=["Heave", "Pitch"], fd_extra=lock)
    return _rao_results("Wigley head seas Fn 0", res, ((2, "heave"), (4, "pitch")))


@check("timedomain_irregular_3h", reference="spectral prediction sigma^2 = sum |RAO|^2 a^2 / 2 "
       "over the run's own components (Lewis's superposition; Davidson Laboratory TM-136, 1963)",
       slow=True)
def irregular_3h(outdir):
    """Beam seas for heave and roll, bow-quartering seas (135 deg) for pitch: at 135 deg the
    pontoon's roll is a fraction of a degree, below the second-order yaw-pitch coupling that a
    linear model lacks (a moment applied about earth axes to a body yawing +-6 deg). 5 %:
    the sampling error of a standard deviation from one 3-hour record."""
    beam, _ = irregular_run(duration=10800.0, heading_deg=90.0, dofs=((2, "heave"), (3, "roll")))
    bow, _ = irregular_run(duration=10800.0, heading_deg=135.0, dofs=((4, "pitch"),))
    return beam + bow


def irregular_run(duration=10800.0, n_components=100, form="statespace", dt=0.02, hs=0.3,
                  tp=3.5, heading_deg=135.0, dofs=((2, "heave"), (3, "roll"), (4, "pitch"))):
    """JONSWAP run of the pontoon (6 DOF, linear excitation) against the spectral prediction.

    Standard deviations of the motions against sum |RAO(omega_c)|^2 a_c^2 / 2 over the run's
    own components (frequency-domain RAO of the database linearly interpolated to the component
    frequencies, the same interpolation the excitation plugin uses). Soft horizontal springs
    keep the pontoon from wandering in yaw.

    Parameters
    ----------
    duration : float
        Run length [s].
    n_components : int
        Wave components.
    form : str
        Radiation form, ``"statespace"`` or ``"convolution"``.
    dt : float
        Time step [s].
    hs, tp : float
        Significant wave height [m] and peak period [s].
    heading_deg : float
        Wave direction [deg], 90 = beam seas.
    dofs : tuple of (int, str)
        DOF indices (0-5) and names compared.

    Returns
    -------
    results : list of CheckResult
        One per DOF, tolerance 5 %.
    simulation : Simulation
        The run.
    """
    from mjship.cases import timedomain as td
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate
    from mjship.waves import sea_from_config
    ds, C, ship, Bx = _pontoon()
    # soft horizontal springs (natural periods ~ 30 s, below every wave component) in both
    # domains: a free-floating pontoon wanders in yaw, and a linear excitation applied in the
    # earth frame to a body yawed by tens of degrees is no longer the linear model
    C = C.copy()
    C[0, 0] = C[1, 1] = ship.mass * 0.3 ** 2
    C[5, 5] = ship.inertia[2, 2] * 0.3 ** 2
    ds = ds.copy()
    ds["hydrostatic_stiffness"] = (("influenced_dof", "radiating_dof"), C)
    ds = ds.assign_coords(influenced_dof=ds["influenced_dof"].values,
                          radiating_dof=ds["radiating_dof"].values)
    waves = {"type": "irregular", "spectrum": "jonswap", "hs": hs, "tp": tp,
             "n_components": n_components, "seed": 3, "direction_deg": heading_deg,
             "omega_min": 0.45, "omega_max": 6.0, "ramp": 20.0}
    sea = sea_from_config(dict(waves))
    txt = td.scenario_text(str(DATA / "pontoon.toml"), str(PONTOON_DB), duration, dt, waves,
                           form=form, stiffness=C, damping=Bx, record_dt=0.1)
    rec, sim = simulate(Scenario.from_toml_text(txt, file=str(DATA / "validate.toml")),
                        ship=ship)
    dsi = ds.interp(omega=np.sort(sea.omega))
    w_fd, rao = td.frequency_rao(dsi, np.radians(heading_deg), ship=ship,
                                 extra_damping=np.diag(Bx))
    order = np.argsort(sea.omega)
    a = sea.amplitude[order]
    t = rec["time"].values
    sel = t > 200.0
    out = []
    yaw_sd = float(np.std(rec["displacement"].values[sel, 5]))
    for k, name in dofs:
        pred = float(np.sqrt(np.sum(np.abs(rao[:, k]) ** 2 * a ** 2 / 2)))
        x = rec["displacement"].values[sel, k]
        sim_sd = float(np.std(x))
        dev = abs(sim_sd / pred - 1)
        out.append(CheckResult(f"{name} standard deviation ({heading_deg:g} deg)", dev, 0.05,
                               dev <= 0.05,
                               f"simulated {sim_sd:.4g}, predicted {pred:.4g} "
                               f"({duration / 3600:.1f} h, {n_components} components, "
                               f"mean {np.mean(x):.2g}, yaw sd {yaw_sd:.2g} rad, "
                               f"event {rec.attrs['event']})"))
    return out, sim


@check("timedomain_froude_krylov", reference="Trincas / Lin & Kuang 2008: "
       "pressure on the instantaneous wetted hull; Maruo (1960) drift direction",
       slow=True)
def froude_krylov(outdir):
    """Body-nonlinear Froude-Krylov excitation (incident pressure on the instantaneous wetted
    hull) of the pontoon in beam seas. In small waves (a = 5 mm) it must reproduce the linear
    excitation's sway and heave to 2 %, the difference of integrating the pressure on the
    9 x 3 x 8 box mesh instead of Capytaine's. In steep waves the mean sway drift must be
    down-wave and grow as a^2 (Maruo 1960): ratio 4 for twice the amplitude, within 35 % for
    the higher-order terms and the drift's measurement over a finite run."""
    from mjship import postpro
    from mjship.cases import timedomain as td
    setup = td.pontoon_fk_case()   # the same runs as tests/test_timedomain_froude_krylov.py
    X = {}
    for exc in ("wave_excitation", "froude_krylov"):
        rec, sim = td.run_pontoon_fk(setup, exc, 0.005, 35.0)
        X[exc], _ = postpro.rao_from_record(rec, sim.sea, n_periods=5)
    r = np.abs(X["froude_krylov"][1:3]) / np.abs(X["wave_excitation"][1:3])
    dev = float(np.abs(r - 1).max())
    acc = {}
    for a in (0.075, 0.15):
        rec, _ = td.run_pontoon_fk(setup, "froude_krylov", a, 25.0)
        acc[a] = postpro.drift_acceleration(rec, 8.0)
    q = acc[0.15] / acc[0.075]
    return [CheckResult("small waves (a = 5 mm): body-nonlinear / linear sway and heave", dev,
                        0.02, dev <= 0.02, f"ratios {r.round(4).tolist()} at omega = {td.PONTOON_FK_OMEGA}"),
            CheckResult("steep waves: down-wave drift growing as a^2 (ratio for 2x amplitude)",
                        abs(q / 4 - 1), 0.35, bool(acc[0.15] > 0 and abs(q / 4 - 1) <= 0.35),
                        f"mean sway acceleration {acc[0.075]:.3g}, {acc[0.15]:.3g} m/s^2 for "
                        "a = 0.075, 0.15 m (+: towards the wave direction)")]


@check("timedomain_rao_wigley_speed", reference="STF (1970) strip theory at speed "
       "(mjship.strip.strip3d, frequency domain) vs the time domain with STF's speed terms on "
       "the zero-speed kernel; Wigley head seas Fn 0 and 0.2", slow=True)
def rao_wigley_speed(outdir):
    """Heave and pitch RAOs of a 10 m Wigley hull in head seas at Fn 0 and 0.2 against the
    encounter frequency: STF strip theory in the frequency domain against the time domain with
    STF's speed terms on the zero-speed kernel. Same linear model: tolerances as
    :func:`rao_pontoon`."""
    import tempfile

    from mjship import postpro
    from mjship.cases import timedomain as td
    from mjship.frequency import solve_rao
    from mjship.geometry import hulls
    from mjship.hydrodb import save_hydrodb
    from mjship.ship import Ship
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate
    from mjship.strip.strip3d import wigley_model

    L, B, T, KG = 10.0, 1.0, 0.625, 0.5
    U = 0.2 * np.sqrt(9.81 * L)
    om = np.concatenate([np.linspace(0.1, 4.0, 40), np.linspace(4.3, 12.5, 15)])
    mass = 1025.0 * 4 / 9 * L * B * T
    inertia = mass * np.array([0.35, 2.5, 2.5]) ** 2
    ds = wigley_model(L, B, T, cog=np.array([0.0, 0.0, KG])).hydrodb(
        om, np.array([np.pi]), forward_speed=[0.0, U],
        inertia_matrix=np.diag([mass] * 3 + list(inertia)))
    path = Path(tempfile.mkdtemp()) / "wigley_strip.nc"
    save_hydrodb(ds, path)
    ship = Ship(name="Wigley", mesh=hulls.wigley(L, B, T, 1.0), mass=mass,
                cog=np.array([0.0, 0.0, KG]), inertia=np.diag(inertia), draft=T, length=L,
                beam=B, depth=1.0)
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    Bx = np.zeros(6)
    Bx[1], Bx[3], Bx[5] = mass, 2 * 0.3 * np.sqrt(C[3, 3] * inertia[0] * 1.5), inertia[2]
    lock = Bx + np.array([1e12, 0, 0, 0, 0, 0])
    out = []
    for u, label in ((0.0, "Fn 0"), (U, "Fn 0.2")):
        r = solve_rao(ds, speeds=[u], headings=[np.pi], extra_damping=np.diag(lock))
        we = r["encounter_omega"].values[0, :, 0]
        rao = r["rao"].values[0, :, 0, :]
        res = []
        for i in (8, 12, 16, 20, 22, 24, 26, 28, 30, 34):
            Te = 2 * np.pi / we[i]
            waves = {"type": "regular", "amplitude": 0.01, "omega": float(om[i]),
                     "direction_deg": 180.0, "ramp": 3 * Te, "frame_speed": float(u)}
            # dt 5 ms: omega_e dt <= 0.03 at the speed resonance (omega_e ~ 4 rad/s), where
            # the explicit speed couplings U A_inf of the Euler step still show at 10 ms
            txt = td.scenario_text(str(DATA / "wigley.toml"), str(path),
                                   float(max(60, 20 * Te) + 10 * Te), 0.005, waves, stiffness=C,
                                   damping=Bx, dofs=["Heave", "Pitch"])
            rec, sim = simulate(Scenario.from_toml_text(txt, file=str(DATA / "v.toml")),
                                ship=ship)
            X, _ = postpro.rao_from_record(rec, sim.sea, n_periods=5)
            res.append((float(we[i]), X, rao[i]))
        out += _rao_results(f"Wigley strip theory head seas {label} (omega_e)", res,
                            ((2, "heave"), (4, "pitch")))
    return out
