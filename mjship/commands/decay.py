"""``mjship decay run.nc [--plot PNG]``: roll decay analysis of a record (netCDF from
``mjship simulate`` or a CSV with columns time, roll|roll_deg): extinction curve, damping
coefficients (linear, quadratic, optionally cubic) and the equivalent damping ratio per cycle."""
from __future__ import annotations

from pathlib import Path

import numpy as np


#: units of the printed coefficients: the extinction curve's a, b, c (phi in rad), the damping
#: per unit virtual inertia b1, b2, b3 and the dimensional B1, B2, B3
EXTINCTION_UNITS = ("-", "1/rad", "1/rad^2")
B_UNITS = ("1/s", "1/rad", "s/rad^2")
DIMENSIONAL_UNITS = ("N m s/rad", "N m s^2/rad^2", "N m s^3/rad^3")


def _values(names, values, units):
    """``name [unit] = value`` for each coefficient, two spaces apart."""
    return "  ".join(f"{n} [{u}] = {v:.5g}" for n, v, u in zip(names, values, units))


def add_parser(sub):
    """Register the ``decay`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("decay", help="roll decay analysis (extinction curve, damping coefficients)")
    p.add_argument("record", help="record netCDF or CSV (time, roll [rad] or roll_deg)")
    p.add_argument("--cubic", action="store_true", help="fit a cubic term too")
    p.add_argument("--c44", type=float, default=None, help="roll restoring C44 [N m/rad] for dimensional B")
    p.add_argument("--plot", nargs="?", const="", default=None,
                   help="write the extinction-curve PNG (default: <record>_decay.png)")
    p.set_defaults(func=run)


def run(args):
    """Run ``mjship decay`` with the parsed ``args`` (prints the analysis, optionally plots it);
    returns the exit code."""
    from mjship.io.records import read_motion as read_record
    from mjship.rolldamping.decay import analyse

    t, phi = read_record(args.record)
    a = analyse(t, phi, cubic=args.cubic)
    print(f"record: {args.record}   peaks analysed: {a.peaks.size}")
    print(f"damped natural frequency omega0 = {a.omega0:.5f} rad/s (period {2 * np.pi / a.omega0:.3f} s)")
    print("extinction curve  Delta phi = a phi_m + b phi_m^2" + (" + c phi_m^3" if a.cubic else "")
          + " (phi in rad):  " + _values("abc", a.extinction, EXTINCTION_UNITS))
    print("per unit virtual inertia (extinction): "
          + _values(("b1", "b2", "b3"), a.b_extinction, B_UNITS))
    if a.b_direct is not None:
        print("per unit virtual inertia (equation fit): "
              + _values(("b1", "b2", "b3"), a.b_direct, B_UNITS)
              + f"  omega_n = {a.omega_direct:.5f} rad/s")
    if args.c44:
        print(f"dimensional, C44 = {args.c44:.6g} N m/rad: "
              + _values(("B1", "B2", "B3"), a.dimensional(args.c44), DIMENSIONAL_UNITS))
    else:
        print("dimensional B_i = b_i C44 / omega0^2 [N m s^i/rad^i]: give --c44 [N m/rad]")
    print("cycle  amplitude[deg]  zeta_eq[-]")
    for i, (amp, z) in enumerate(zip(a.zeta_cycle_amplitude, a.zeta_cycle)):
        print(f"{i:5d}  {np.degrees(amp):14.3f}  {z:.5f}")
    if args.plot is not None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        out = Path(args.plot) if args.plot else Path(args.record).with_name(Path(args.record).stem + "_decay.png")
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        ax1.plot(t, np.degrees(phi), lw=0.8)
        ax1.plot(a.peak_times, np.degrees(a.peaks), "o", ms=3)
        ax1.set_xlabel("time [s]"), ax1.set_ylabel("roll [deg]")
        pm = np.linspace(0, a.phi_mean.max() * 1.05, 50)
        fit = sum(c * pm ** (k + 1) for k, c in enumerate(a.extinction))
        ax2.plot(np.degrees(a.phi_mean), np.degrees(a.decrement), "o", ms=4, label="half cycles")
        ax2.plot(np.degrees(pm), np.degrees(fit), "-", label="fit")
        ax2.set_xlabel("mean amplitude phi_m [deg]"), ax2.set_ylabel("decrement [deg]")
        ax2.legend()
        fig.tight_layout()
        fig.savefig(out, dpi=110)
        plt.close(fig)
        print(f"plot: {out}")
    return 0
