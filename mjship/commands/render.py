"""``mjship render run.nc --out run.mp4 [--camera chase] [--width 640 --height 480 --fps 25]``:
an offscreen-rendered video (MP4 or GIF by extension) of a simulation record."""
from __future__ import annotations

from pathlib import Path


def add_parser(sub):
    """Register the ``render`` subcommand on the argparse subparsers ``sub``."""
    from mjship.render import CAMERAS

    p = sub.add_parser("render", help="render a simulation record to an MP4 or GIF video")
    p.add_argument("record", help="record netCDF written by `mjship simulate`")
    p.add_argument("--out", help="video path, .mp4 or .gif (default: the record's name .mp4)")
    p.add_argument("--camera", default="chase", choices=CAMERAS, help="view (default: chase)")
    p.add_argument("--elevation", type=float, help="camera elevation [deg], negative looks down")
    p.add_argument("--distance", type=float, help="camera distance [ship lengths]")
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    p.add_argument("--fps", type=float, default=25.0, help="video frames per second")
    p.add_argument("--speedup", type=float, default=1.0,
                   help="simulated seconds per video second (default: real time)")
    p.add_argument("--start", type=float, help="first record time to show [s]")
    p.add_argument("--end", type=float, help="last record time to show [s]")
    p.add_argument("--no-overlay", action="store_true", help="no time/motion text in the corner")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args):
    """Run ``mjship render`` with the parsed ``args`` (writes the video); returns the exit code."""
    from mjship.io.records import load_record

    from mjship.errors import InputError
    from mjship.render import render_record

    src = Path(args.record)
    if not src.exists():
        raise InputError("record file not found", file=str(src))
    out = Path(args.out) if args.out else src.with_suffix(".mp4")
    ds = load_record(src)
    path = render_record(ds, out, width=args.width, height=args.height, fps=args.fps,
                         camera=args.camera, speedup=args.speedup, progress=not args.quiet,
                         t_start=args.start, t_end=args.end, elevation=args.elevation,
                         distance=args.distance, overlay=not args.no_overlay)
    print(f"video: {path}")
    return 0
