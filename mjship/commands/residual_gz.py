"""``mjship residual-gz RECORD.nc --times 9 16 23 [--heel 0:30:1] [--plot gz.png] [--json]``.

Residual stability curves of a flooding run (Vredeveldt & Journee 1993, Fig. 6.3): at each
chosen instant the floodwater volumes recorded by the flooding plugin are frozen and the GZ curve
of ship plus water (free surfaces level at every heel) is computed
(:func:`mjship.flooding.residual.residual_gz`). The ship comes from the record's own ship file.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from mjship.errors import InputError


def add_parser(sub):
    """Register the ``residual-gz`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("residual-gz", help="residual GZ curves of a flooding record at instants")
    p.add_argument("record", help="netCDF record of a run with the flooding plugin")
    p.add_argument("--times", type=float, nargs="+", required=True, help="instants [s]")
    p.add_argument("--heel", default="0:30:1", help="heels in degrees, start:stop:step")
    p.add_argument("--plot", help="write the curves to this PNG")
    p.add_argument("--json", action="store_true", help="print the curves as JSON")
    p.set_defaults(func=run)


def curves_from_record(ds, times, heels_rad, file=None):
    """Residual GZ curves at instants of a flooding record.

    Parameters
    ----------
    ds : xarray.Dataset
        Record with ``out_flooding_<compartment>_volume`` variables and the ship's TOML.
    times : list of float
        Instants [s] within the record.
    heels_rad : ndarray
        Heels [rad], positive lifting port.
    file : str, optional
        The record's file, for error messages.

    Returns
    -------
    list of (float, ResidualGZ)
        Time and curve with the floodwater volumes of that instant frozen.

    Raises
    ------
    InputError
        For a record without flooding outputs (a run without the flooding plugin, or a ship
        without compartments) or an instant outside the record.
    """
    from mjship.flooding.residual import residual_gz
    from mjship.ship import Ship

    f = ds.attrs.get("ship_file", "")
    base = Path(f).parent if f else Path(".")
    ship = Ship.from_toml_text(ds.attrs["ship_toml"], file=f or "<record>", base_dir=base)
    defn = ship.compartments()
    names = [c.name for c in defn.compartments]
    keys = [f"out_flooding_{n}_volume" for n in names]
    missing = [k for k in keys if k not in ds]
    if not keys or missing:
        why = ("its ship has no compartments" if not keys
               else f"no variable {missing[0]}: was the flooding plugin on?")
        raise InputError(f"the record has no flooding outputs ({why}); residual GZ curves "
                         "need a run with the flooding plugin", file=file)
    out = []
    for t in times:
        if not ds.time.values[0] <= t <= ds.time.values[-1]:
            raise InputError(f"instant outside the record ({ds.time.values[0]:g} to "
                             f"{ds.time.values[-1]:g} s)", file=file, field="--times", value=t)
        vol = [float(ds[k].interp(time=t)) for k in keys]
        out.append((t, residual_gz(ship, defn, vol, heels_rad)))
    return out


def run(args):
    """Run ``mjship residual-gz`` with the parsed ``args``: print, optionally plot, the curves
    (returns None: exit code 0)."""
    from mjship.io.records import load_record

    try:
        a, b, c = (float(v) for v in args.heel.split(":"))
    except ValueError:
        raise InputError("must be start:stop:step in degrees", field="--heel",
                         value=args.heel) from None
    heels = np.radians(np.arange(a, b + 0.5 * c, c))
    ds = load_record(args.record)
    res = curves_from_record(ds, args.times, heels, file=str(args.record))
    if args.json:
        print(json.dumps({f"{t:g}": {"heel_deg": np.degrees(r.heel).tolist(), "gz": r.gz.tolist(),
                                     "volumes": r.volumes.tolist()} for t, r in res}))
    else:
        for t, r in res:
            eq = np.degrees(r.equilibrium_heel())
            print(f"t = {t:g} s: water {r.volumes.round(4).tolist()} m^3, residual GZ zero at "
                  f"{eq:.2f} deg, GZ(max heel) = {r.gz[-1]:.4f} m")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for t, r in res:
            ax.plot(np.degrees(r.heel), r.gz, label=f"after {t:g} s")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("angle of heel [deg]")
        ax.set_ylabel("residual GZ [m]")
        ax.set_title("cross curves of residual stability (cf. Vredeveldt & Journee 1993, Fig. 6.3)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print(f"plot: {args.plot}")
