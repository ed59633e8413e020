"""``mjship rao SHIP.toml --speed ... --heading ... --out rao.nc --plot rao.png``: coupled 6-DOF
RAOs (mjship.frequency) from strip theory, or from a HydroDB file (--hydrodb, e.g. Capytaine's),
at the database's own frequencies (--omega with --hydrodb is refused)."""
from __future__ import annotations

import numpy as np

from mjship.commands.coefficients import add_common, build, headings, speeds
from mjship.errors import InputError


def add_parser(sub):
    """Register the ``rao`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("rao", help="response amplitude operators in regular waves")
    add_common(p)
    p.add_argument("--heading", type=float, nargs="+", default=[180.0],
                   help="wave directions [deg] (180 head seas)")
    p.add_argument("--speed", type=float, nargs="+", default=[0.0], help="forward speeds [m/s]")
    p.add_argument("--hydrodb", help="use this HydroDB netCDF instead of strip theory")
    p.add_argument("--roll-damping", type=float, default=0.0, metavar="KAPPA",
                   help="extra linear roll damping as a fraction of critical, B44 = 2 kappa "
                        "sqrt((I44 + A44) C44) at the roll natural frequency")
    p.add_argument("--out", required=True, help="output netCDF file")
    p.add_argument("--plot", help="PNG of |RAO| per DOF")
    # --omega left unset is told apart from --omega given: with --hydrodb it is refused
    p.set_defaults(func=run, omega=None, omega_default=p.get_default("omega"))


def run(args):
    """Run ``mjship rao`` with the parsed ``args`` (writes the RAO netCDF, optionally a plot);
    returns the exit code."""
    from mjship.frequency import solve_rao
    from mjship.rolldamping.equivalent import critical_roll_damping
    from mjship.hydrodb import load_hydrodb, separate_complex_values
    from mjship.io.records import check_writable

    for path, what in ((args.out, "RAO file"), (getattr(args, "plot", None), "plot")):
        if path:
            check_writable(path, what)

    u, b = speeds(args.speed), headings(args.heading)
    if args.hydrodb:
        db = load_hydrodb(args.hydrodb)
        if args.omega is not None:
            w = db["omega"].values
            raise InputError(
                f"--omega does not apply with --hydrodb: the RAOs are solved at the database's "
                f"own {w.size} frequencies, {w.min():g} to {w.max():g} rad/s (its coefficients "
                f"are not interpolated); leave out --omega, or make a database at these "
                f"frequencies with `mjship coefficients --omega`", file=args.hydrodb,
                field="--omega", value=list(args.omega))
        name = db.attrs.get("source", args.hydrodb)
    else:
        if args.omega is None:
            args.omega = args.omega_default
        ship, db = build(args, u, b)
        name = ship.name
    Bx, wn = critical_roll_damping(db, args.roll_damping) if args.roll_damping else (None, None)
    out = solve_rao(db, speeds=u, headings=b, extra_damping=Bx)
    out.attrs["ship"] = str(name)
    if wn is not None:
        out.attrs["roll_damping"] = f"kappa = {args.roll_damping}, B44 = {Bx[3, 3]:.6g} N m s, w_n = {wn:.4f} rad/s"
    separate_complex_values(out).to_netcdf(args.out, engine="h5netcdf")
    print(f"wrote {args.out}")
    if args.plot:
        plot_rao(out, args.plot, title=str(name))
        print(f"wrote {args.plot}")
    return 0


#: a DOF whose largest |RAO| is below this fraction of the largest |RAO| of all DOFs (m/m and
#: rad/m alike) is zero to round-off (e.g. sway, roll and yaw in head seas on a symmetric hull)
ROUNDOFF = 1e-9


def plot_rao(out, path, title=""):
    """Plot |RAO| of the six DOFs against wave frequency, one curve per speed and heading.

    A curve whose largest value is round-off (below :data:`ROUNDOFF` of the largest |RAO| of
    all DOFs) is drawn as 0 and its legend entry says "0 to round-off" with the bound; a panel
    where every curve is so has "0 to round-off" in its title, on a fixed axis instead of
    an autoscaled one.

    Parameters
    ----------
    out : xarray.Dataset
        :func:`mjship.frequency.solve_rao` output (complex ``rao`` [m/m, rad/m]).
    path : str or Path
        PNG file.
    title : str
        Added to the figure title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure written.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 6.5), layout="constrained")
    axes = fig.subplots(2, 3, sharex=True)
    w = out["omega"].values
    dofs = [str(d) for d in out["dof"].values]
    amp = np.abs(out["rao"].values)
    peak_all = float(np.nanmax(amp)) if amp.size else 0.0
    for ax, dof in zip(axes.ravel(), dofs):
        rot = dof in ("Roll", "Pitch", "Yaw")
        scale, unit = (np.degrees(1), "deg/m") if rot else (1.0, "m/m")
        zero_all, zero_any = True, False
        for iu, U in enumerate(out["forward_speed"].values):
            for ib, beta in enumerate(out["wave_direction"].values):
                y = amp[iu, :, ib, dofs.index(dof)]
                label = f"U {U:g} m/s, beta {np.degrees(beta):.0f} deg"
                peak = float(np.nanmax(y)) if y.size else 0.0
                if peak_all > 0 and peak < ROUNDOFF * peak_all:
                    zero_any = True
                    ax.plot(w, np.zeros_like(y), "--",
                            label=f"{label}: 0 to round-off (max {peak * scale:.1e} {unit})")
                else:
                    zero_all = False
                    ax.plot(w, y * scale, label=label)
        if zero_all:
            ax.set_title(f"{dof}: 0 to round-off")
            ax.set_ylim(-0.05, 1.0)
            ax.legend(fontsize=7, loc="upper right")
        else:
            ax.set_title(dof)
            if zero_any:
                ax.legend(fontsize=7)
        ax.set_ylabel(f"|{dof}| [{unit}]")
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("wave frequency omega [rad/s]")
    if not axes[0, 0].get_legend():
        axes[0, 0].legend(fontsize=7)
    fig.suptitle(f"RAOs {title}")
    fig.savefig(path, dpi=110)
    return fig
