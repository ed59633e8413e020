"""``mjship simulate [SCENARIO.toml] [--out run.nc] [--plots DIR] [--video run.mp4] [--members N]``.

``--members N`` runs N members of the scenario's sea state (wave seeds seed, seed + 1, ...) as
one batch (:mod:`mjship.sim.batch`), writing ``<out>_m000.nc`` ... and a summary of their events.

Without a scenario it runs the built-in default (assets/scenarios/default.toml: a Wigley hull
in irregular bow seas) and writes the
record, plots and a video into ``mjship_out/``. The record is written even when the run ends on
an event (capsize, sinking, divergence) or a plugin raises: nothing computed is lost.
"""
from __future__ import annotations

import sys
from pathlib import Path

from mjship.assets_path import asset


def add_parser(sub):
    """Register the ``simulate`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("simulate", help="run a time-domain scenario (default: the built-in one)")
    p.add_argument("scenario", nargs="?", help="scenario TOML (default: built-in)")
    p.add_argument("--out", help="record netCDF (default: <outdir>/run.nc)")
    p.add_argument("--outdir", default="mjship_out", help="folder for the default outputs")
    p.add_argument("--plots", help="folder for plots (default with no scenario: <outdir>)")
    p.add_argument("--video", help="render an MP4/GIF of the run to this path")
    p.add_argument("--no-video", action="store_true", help="skip the default run's video")
    p.add_argument("--progress", action="store_true",
                   help="show progress bars (the video's is shown anyway on a terminal)")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bar for the video, even on a terminal")
    p.add_argument("--members", type=int, default=None,
                   help="run N members (wave seeds seed, seed+1, ...) as one batch")
    p.add_argument("--python", action="store_true",
                   help="use the Python step loop instead of the compiled step")
    p.set_defaults(func=run)


def run_members(args, scenario, out):
    """The ``--members`` batch: one record per member; returns the exit code."""
    from mjship.errors import InputError
    from mjship.io.records import check_writable, save_record
    from mjship.sim.batch import seed_members, simulate_batch
    from mjship.ship import Ship

    if args.members < 1:
        raise InputError("must be at least 1", field="--members", value=args.members)
    paths = [out.with_name(f"{out.stem}_m{i:03d}{out.suffix}") for i in range(args.members)]
    check_writable(paths[0], "records")
    members = seed_members(scenario, args.members)
    recs, batch = simulate_batch(members, Ship.from_toml(scenario.ship_path),
                                 progress=args.progress)
    events = {}
    for path, ds in zip(paths, recs):
        save_record(ds, path)
        events[ds.attrs["event"]] = events.get(ds.attrs["event"], 0) + 1
    hull_s = args.members * scenario.duration / max(batch.wall_time, 1e-9)
    print(f"{scenario.title or 'scenario'}: {args.members} members in {batch.wall_time:.2f} s "
          f"({hull_s:.0f} hull-seconds per second); events: "
          + ", ".join(f"{k} {v}" for k, v in sorted(events.items())))
    print(f"records: {paths[0]} ... {paths[-1]}")
    return 0 if "diverged" not in events else 3


def run(args):
    """Run ``mjship simulate`` with the parsed ``args``; returns the exit code (3 when the run
    ended on divergence or another event than capsize or sinking)."""
    from mjship.io.records import save_record as save
    from mjship.sim.simulation import Simulation
    from mjship.sim.scenario import Scenario

    default = args.scenario is None
    path = Path(args.scenario) if not default else asset("scenarios/default.toml")
    outdir = Path(args.outdir)
    out = Path(args.out) if args.out else outdir / "run.nc"
    plots = args.plots or (str(outdir) if default else None)
    video = args.video or (str(outdir / "run.mp4") if default and not args.no_video else None)
    out.parent.mkdir(parents=True, exist_ok=True)

    scenario = Scenario.from_toml(path)
    if args.members is not None:
        return run_members(args, scenario, out)
    sim = Simulation(scenario, compiled=False if args.python else None)
    try:
        ds = sim.run(progress=args.progress)
    except Exception:
        if sim.partial is not None:
            save(sim.partial, out)
            print(f"error during the run at t = {sim.t:.3f} s; record so far saved to {out}",
                  file=sys.stderr)
        raise
    save(ds, out)
    rt = scenario.duration / max(sim.wall_time, 1e-9)
    print(f"{scenario.title or path.name}: {ds.sizes['time']} records, {sim.t:.2f} s simulated in "
          f"{sim.wall_time:.2f} s ({rt:.0f}x real time); event: {ds.attrs['event']}"
          + (f" at t = {ds.attrs['event_time']:.2f} s ({ds.attrs['event_message']})"
             if ds.attrs["event"] != "completed" else ""))
    print(f"record: {out}")
    if plots:
        from mjship.plots import plot_record
        for p in plot_record(ds, plots):
            print(f"plot: {p}")
    if video:
        from mjship.render import render_record
        # the video's progress bar: shown when asked, hidden when refused, else on a terminal
        progress = False if args.no_progress else (True if args.progress else None)
        print(f"video: {render_record(ds, video, fps=20.0, speedup=3.0, progress=progress)}")
    return 0 if ds.attrs["event"] in ("completed", "capsize", "sinking") else 3
