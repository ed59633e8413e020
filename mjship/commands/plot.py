"""``mjship plot run.nc --out DIR``: time-series plots (PNG) of a simulation record."""
from __future__ import annotations

from pathlib import Path


def add_parser(sub):
    """Register the ``plot`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("plot", help="plot a simulation record (motions, forces, outputs)")
    p.add_argument("record", help="record netCDF written by `mjship simulate`")
    p.add_argument("--out", default=None, help="folder for the PNGs (default: <record>_plots)")
    p.set_defaults(func=run)


def run(args):
    """Run ``mjship plot`` with the parsed ``args`` (writes the PNGs); returns the exit code."""
    from mjship.io.records import load_record

    from mjship.errors import InputError
    from mjship.plots import plot_record

    src = Path(args.record)
    if not src.exists():
        raise InputError("record file not found", file=str(src))
    out = Path(args.out) if args.out else src.with_name(src.stem + "_plots")
    for p in plot_record(load_record(src), out):
        print(f"plot: {p}")
    return 0
