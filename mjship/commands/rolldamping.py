"""``mjship rolldamping SHIP.toml``: Ikeda's roll-damping components of a ship as a table over
roll amplitude (and a PNG plot of the components with --plot)."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def add_parser(sub):
    """Register the ``rolldamping`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("rolldamping", help="Ikeda roll damping components of a ship (table, plot)")
    p.add_argument("ship", help="ship TOML file")
    p.add_argument("--omega", type=float, default=None,
                   help="roll frequency [rad/s] (default: natural roll frequency with 20 %% added inertia)")
    p.add_argument("--speed", type=float, default=0.0, help="ship speed [m/s]")
    p.add_argument("--amplitudes", type=float, nargs="+", default=[2, 5, 10, 15, 20, 25, 30],
                   help="roll amplitudes [deg]")
    p.add_argument("--wave-damping", type=float, default=0.0,
                   help="zero-speed wave damping B_W0 from strip theory [N m s/rad]")
    p.add_argument("--strip", action="store_true",
                   help="take B_W0 from mjship's strip theory (roll about G, zero speed) instead of --wave-damping")
    p.add_argument("--nondimensional", action="store_true", help="print B_hat = B/(rho V B^2) sqrt(B/2g)")
    p.add_argument("--plot", default=None, help="write a PNG of the components to this path")
    p.set_defaults(func=run)


def natural_roll_frequency(ship, added_fraction=0.2):
    """First estimate of the roll natural frequency when no strip theory is at hand.

    Parameters
    ----------
    ship : Ship
        The ship.
    added_fraction : float
        Roll added inertia as a fraction of I44.

    Returns
    -------
    float
        sqrt(C44 / (I44 (1 + added_fraction))) [rad/s].
    """
    from mjship.hydrostatics import stiffness_matrix
    c44 = float(stiffness_matrix(ship)[3, 3])
    return float(np.sqrt(max(c44, 0.0) / (ship.inertia[0, 0] * (1 + added_fraction))))


def table(ship, omega, amplitudes_deg, speed=0.0, wave_damping=0.0, nondimensional=False):
    """Ikeda's roll-damping components of a ship over roll amplitude.

    Parameters
    ----------
    ship : Ship
        The ship (with any ``[[appendages.bilge_keels]]``).
    omega : float
        Roll frequency [rad/s].
    amplitudes_deg : list of float
        Roll amplitudes [deg].
    speed : float
        Ship speed [m/s].
    wave_damping : float
        Zero-speed wave damping B_W0 [N m s/rad].
    nondimensional : bool
        Components as B_hat = B / (rho V B^2) sqrt(B / 2g).

    Returns
    -------
    hull : HullStrips
        The strips the components were computed on.
    res : IkedaResult
        The components.
    d : dict of ndarray
        Components by name, one value per amplitude [N m s/rad or -].
    """
    from mjship.rolldamping.hull import keel_strips, strips_from_ship
    from mjship.rolldamping.ikeda import ikeda
    hull = strips_from_ship(ship)
    amps = np.radians(np.asarray(amplitudes_deg, float))
    res = ikeda(hull, np.full(amps.shape, omega), amps, speed, wave_damping, keel_strips(ship),
                rho=ship.rho, g=ship.g)
    return hull, res, res.as_dict(nondimensional)


def run(args):
    """Run ``mjship rolldamping`` with the parsed ``args`` (prints the table, optionally plots
    it); returns the exit code."""
    from mjship.errors import InputError
    from mjship.ship import Ship

    ship = Ship.from_toml(args.ship)
    omega = args.omega if args.omega is not None else natural_roll_frequency(ship)
    if not omega > 0:
        raise InputError("roll frequency must be positive", field="omega", value=omega)
    bw0 = args.wave_damping
    if args.strip:
        from mjship.strip.strip3d import StripModel
        _, b = StripModel.from_ship(ship).radiation(np.array([omega]), 0.0)
        bw0 = float(np.asarray(b).reshape(-1, 6, 6)[0, 3, 3])
        print(f"strip theory: B_W0 = {bw0:.4g} N m s/rad at omega = {omega:.4f} rad/s")
    hull, res, d = table(ship, omega, args.amplitudes, args.speed, bw0, args.nondimensional)
    keys = ["friction", "eddy", "lift", "wave", "bk_normal", "bk_hull", "total"]
    unit = "B_hat [-]" if args.nondimensional else "B [N m s/rad]"
    print(f"{ship.name}: Ikeda roll damping, omega = {omega:.4f} rad/s, U = {args.speed:.2f} m/s, {unit}")
    print(f"  L {hull.length:.2f} m  B {hull.beam:.2f} m  d {hull.draft:.2f} m  C_B {hull.cb:.3f}  "
          f"C_M {hull.cm:.3f}  OG {hull.og:.3f} m")
    print("phi_a[deg] " + " ".join(f"{k:>11s}" for k in keys) + f"   (each {unit})")
    for i, a in enumerate(args.amplitudes):
        print(f"{a:10.2f} " + " ".join(f"{d[k][i]:11.4g}" for k in keys))
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        base = np.zeros(len(args.amplitudes))
        for k in keys[:-1]:
            ax.fill_between(args.amplitudes, base, base + d[k], label=k, alpha=0.8)
            base = base + d[k]
        ax.set_xlabel("roll amplitude [deg]")
        ax.set_ylabel(unit)
        ax.set_title(f"{ship.name}: Ikeda components at omega = {omega:.3f} rad/s")
        ax.legend(loc="upper left", fontsize=8)
        fig.tight_layout()
        Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.plot, dpi=110)
        plt.close(fig)
        print(f"plot: {args.plot}")
    return 0
