"""``mjship waves ...``: spectrum statistics, record generation, encounter spectrum, directional
plot and long-term exceedance from a scatter diagram."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from mjship.errors import InputError


def _sea_args(p):
    p.add_argument("--spectrum", default="jonswap", help="jonswap | pm | bretschneider | ittc")
    p.add_argument("--hs", type=float, help="significant wave height [m]")
    p.add_argument("--tp", type=float, help="peak period [s]")
    p.add_argument("--tz", type=float, help="zero up-crossing period [s] (instead of tp)")
    p.add_argument("--t1", type=float, help="mean period [s] (instead of tp)")
    p.add_argument("--gamma", type=float, default=3.3)


def add_parser(sub):
    """Register ``mjship waves`` and its subcommands on the argparse subparsers ``sub``."""
    p = sub.add_parser("waves", help="sea states: spectra, statistics, records, long-term")
    ws = p.add_subparsers(dest="waves_command", metavar="WHAT")

    s = ws.add_parser("spectrum", help="moments, periods, amplitudes and extremes of a spectrum")
    _sea_args(s)
    s.add_argument("--hours", type=float, default=3.0, help="exposure for the extremes [h]")
    s.add_argument("--risk", type=float, default=0.01, help="Ochi's risk parameter (Lee eq 20)")
    s.add_argument("--plot", help="PNG of the spectrum")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=run_spectrum)

    g = ws.add_parser("generate", help="elevation record at a point (CSV), optionally the sea (netCDF)")
    g.add_argument("scenario", nargs="?", help="scenario TOML whose [waves] table defines the sea")
    _sea_args(g)
    g.add_argument("--n-components", type=int, default=200)
    g.add_argument("--seed", type=int, default=1)
    g.add_argument("--spreading", default="none", help="none | cos2s | cosn")
    g.add_argument("--spreading-s", type=float)
    g.add_argument("--direction", type=float, default=180.0, help="direction_deg (towards)")
    g.add_argument("--speed", type=float, default=0.0, help="frame speed along +x [m/s]")
    g.add_argument("--duration", type=float, default=10800.0)
    g.add_argument("--dt", type=float, default=0.5)
    g.add_argument("--x", type=float, default=0.0)
    g.add_argument("--y", type=float, default=0.0)
    g.add_argument("--out", default="wave_record.csv")
    g.add_argument("--sea-out", help="netCDF file for the sea's components")
    g.add_argument("--plot", help="PNG of the record")
    g.set_defaults(func=run_generate)

    e = ws.add_parser("encounter", help="encounter spectrum for a speed and heading")
    _sea_args(e)
    e.add_argument("--speed", type=float, required=True)
    e.add_argument("--direction", type=float, default=0.0, help="wave direction_deg (0 following)")
    e.add_argument("--depth", default="inf")
    e.add_argument("--plot")
    e.set_defaults(func=run_encounter)

    d = ws.add_parser("polar", help="polar plot of the directional spectrum")
    _sea_args(d)
    d.add_argument("--spreading", default="cos2s")
    d.add_argument("--spreading-s", type=float, default=10.0)
    d.add_argument("--spreading-n", type=float, default=2.0)
    d.add_argument("--direction", type=float, default=180.0)
    d.add_argument("--out", default="directional_spectrum.png")
    d.set_defaults(func=run_polar)

    lt = ws.add_parser("longterm", help="long-term exceedance of the wave amplitude from a scatter diagram")
    lt.add_argument("--scatter", help="scatter CSV (default: the packaged North Atlantic table)")
    lt.add_argument("--level", type=float, nargs="*", default=[2.0, 5.0, 10.0, 15.0],
                    help="amplitude levels [m]")
    lt.add_argument("--q", type=float, default=1e-8, help="probability for the design level")
    lt.add_argument("--years", type=float, default=0.0, help="also P(exceeded in this many years)")
    lt.add_argument("--spectrum", default="jonswap")
    lt.add_argument("--gamma", type=float, default=3.3)
    lt.add_argument("--json", action="store_true")
    lt.set_defaults(func=run_longterm)
    p.set_defaults(func=lambda a: (p.print_help(), 2)[1])


def _spectrum(a):
    from mjship.waves.spectra import make_spectrum
    return make_spectrum(a.spectrum, hs=a.hs, tp=a.tp, tz=a.tz, t1=a.t1, gamma=a.gamma)


def run_spectrum(a):
    """Run ``mjship waves spectrum`` with the parsed args ``a``; returns the exit code."""
    from mjship.waves import statistics as st
    spec = _spectrum(a)
    w = np.linspace(1e-3, 3.0, 30001)  # Lee: integrate to ~3 rad/s for ships over 30 m
    out = {"spectrum": spec.name, "hs_spectrum": spec.hs, "tp": spec.tp, "t1_exact": spec.t1,
           "tz_exact": spec.tz,
           **{k: float(v) for k, v in st.response_statistics(w, spec(w), a.hours * 3600.0,
                                                            a.risk).items()}}
    if a.plot:
        from mjship.waves.plots import plot_spectra
        plot_spectra([spec], a.plot, w)
        out["plot"] = a.plot
    out["s_peak"] = float(np.max(spec(w)))
    units = {k: _SPECTRUM_UNITS.get(k, "") for k in out}
    if a.json:
        print(json.dumps({**out, "units": units}, indent=1, default=str))
    else:
        print(f"# spectral density S(omega) [m^2 s/rad] integrated over {w[0]:g} to {w[-1]:g} "
              f"rad/s; moments m_n = int omega^n S domega")
        for k, v in out.items():
            u = f" {units[k]}" if units[k] else ""
            print(f"{k:24s} {v:.6g}{u}" if isinstance(v, float) else f"{k:24s} {v}{u}")
    return 0


#: units of ``mjship waves spectrum``'s figures ("-" dimensionless, "" a name)
_SPECTRUM_UNITS = {
    "spectrum": "", "plot": "", "hs_spectrum": "m", "hs": "m", "tp": "s", "t1_exact": "s",
    "tz_exact": "s", "t1": "s", "tz": "s", "tc": "s", "m0": "m^2", "m1": "m^2 rad/s",
    "m2": "m^2 (rad/s)^2", "m3": "m^2 (rad/s)^3", "m4": "m^2 (rad/s)^4", "epsilon": "-",
    "n_cycles": "-", "most_probable_extreme": "m", "expected_extreme": "m",
    "ochi_extreme": "m", "risk": "-", "amplitude_average": "m", "amplitude_significant": "m",
    "amplitude_one_tenth": "m", "amplitude_one_thousandth": "m", "s_peak": "m^2 s/rad"}


def run_generate(a):
    """Run ``mjship waves generate`` with the parsed args ``a`` (writes the CSV); returns the exit
    code."""
    from mjship.waves import sea_from_config
    from mjship.waves.record import write_record
    if a.scenario:
        import tomllib
        path = Path(a.scenario)
        if not path.is_file():
            raise InputError("scenario not found", file=str(path), field="scenario", value=str(path))
        table = tomllib.loads(path.read_text()).get("waves")
        if table is None:
            raise InputError("scenario has no [waves] table", file=str(path), field="waves", value=None)
        sea = sea_from_config(table, file=str(path))
    else:
        table = {"type": "irregular", "spectrum": a.spectrum, "hs": a.hs, "gamma": a.gamma,
                 "n_components": a.n_components, "seed": a.seed, "spreading": a.spreading,
                 "direction_deg": a.direction, "frame_speed": a.speed}
        for k in ("tp", "tz", "t1"):
            if getattr(a, k) is not None:
                table[k] = getattr(a, k)
        if a.spreading_s is not None:
            table["spreading_s"] = a.spreading_s
        sea = sea_from_config({k: v for k, v in table.items() if v is not None})
    if not (a.duration > 0 and a.dt > 0):
        raise InputError("duration and dt must be positive", field="duration/dt", value=(a.duration, a.dt))
    t = np.arange(0.0, a.duration, a.dt)
    eta = sea.elevation_series(t, a.x, a.y)
    write_record(a.out, t, eta, comment=f"mjship waves generate: {sea!r} at x={a.x}, y={a.y}")
    print(f"{a.out}: {t.size} samples, Hs(4 std) = {4 * eta.std():.3f} m, sea {sea!r}")
    if a.sea_out:
        sea.to_dataset().to_netcdf(a.sea_out, engine="h5netcdf")
        print(f"{a.sea_out}: {sea.n_components} components")
    if a.plot:
        from mjship.waves.plots import plot_time_series
        plot_time_series(t, eta, a.plot)
    return 0


def run_encounter(a):
    """Run ``mjship waves encounter`` with the parsed args ``a``; returns the exit code."""
    from mjship.waves.encounter import encounter_spectrum, encounter_variance, turning_point
    spec = _spectrum(a)
    beta = np.deg2rad(a.direction)
    tp = turning_point(a.speed, beta, a.depth)
    if tp is not None:
        print(f"turning point: omega = {tp[0]:.4f} rad/s, omega_e = {tp[1]:.4f} rad/s "
              "(up to three wave frequencies per encounter frequency below it)")
    m0e = encounter_variance(spec, a.speed, beta, a.depth)
    print(f"m0 of S(omega) = {spec.moment(0):.6g} m^2, integral of S_e(omega_e) = {m0e:.6g} m^2")
    if a.plot:
        from mjship.waves.plots import _plt
        plt = _plt()
        we = np.linspace(0.01, 2.5, 1500)
        fig, ax = plt.subplots(figsize=(6.5, 4))
        ax.plot(we, encounter_spectrum(we, spec, a.speed, beta, a.depth), label="S_e(omega_e)")
        ax.plot(we, spec(we), "--", label="S(omega)")
        ax.set_xlabel("frequency [rad/s]")
        ax.set_ylabel("spectral density [m^2 s/rad]")
        ax.set_ylim(0, 3 * spec(np.array([spec.wp]))[0])
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        plt.close(fig)
    return 0


def run_polar(a):
    """Run ``mjship waves polar`` with the parsed args ``a`` (writes the PNG); returns the exit
    code."""
    from mjship.waves.plots import plot_directional
    from mjship.waves.spreading import Spreading
    spr = None if a.spreading == "none" else Spreading(a.spreading, s=a.spreading_s, n=a.spreading_n)
    plot_directional(_spectrum(a), spr, np.deg2rad(a.direction), a.out)
    print(a.out)
    return 0


def run_longterm(a):
    """Run ``mjship waves longterm`` with the parsed args ``a``; returns the exit code."""
    from mjship.assets_path import asset
    from mjship.waves.longterm import (cell_moments, exceedance_in_time, level_for_probability,
                                       long_term_exceedance, read_scatter)
    sc = read_scatter(a.scatter or asset("waves/north_atlantic_iacs34_rev2.csv"))
    m0, m2 = cell_moments(sc, spectrum=a.spectrum, gamma=a.gamma)
    q = long_term_exceedance(sc, a.level, m0, m2)
    out = {"scatter": sc.source, "levels": a.level, "exceedance_per_cycle": q.tolist(),
           f"level_at_q={a.q:g}": level_for_probability(sc, a.q, m0, m2)}
    if a.years > 0:
        out[f"exceeded_within_{a.years:g}_years"] = exceedance_in_time(
            sc, a.level, a.years * 365.25 * 86400, m0, m2).tolist()
    if a.json:
        print(json.dumps(out, indent=1))
    else:
        for k, v in out.items():
            print(f"{k}: {v}")
    return 0
