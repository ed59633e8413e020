"""``mjship simulate [SCENARIO.toml] [--out run.nc] [--plots DIR] [--video run.mp4] [--members N]``.

``--members N`` runs N members of the scenario's sea state (wave seeds seed, seed + 1, ...) as
one batch (:mod:`mjship.sim.batch`), writing ``<out>_m000.nc`` ... and a summary of their events.

Without a scenario it runs the built-in default (assets/scenarios/default.toml: a Wigley hull
in irregular bow seas) and writes the
record, plots and a video into ``mjship_out/``. The record is written even when the run ends on
an event (capsize, sinking, divergence) or a plugin raises: nothing computed is lost.
"""
from __future__ import annotations

import os
import signal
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


def _folder(path, what, create):
    """Make sure ``path``'s folder (for a file) exists and is writable before the work:
    ``create`` makes a missing one (the default ``mjship_out/``); otherwise a missing folder is
    an error naming the path (a typo in an explicit ``--out`` should not silently make folders).
    """
    from mjship.errors import InputError
    from mjship.io.records import check_writable

    folder = path.parent if str(path.parent) else Path(".")
    if create and not folder.exists():
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"cannot create the folder for the {what}: "
                             f"{exc.strerror or exc}", file=str(path), field="out",
                             value=str(folder)) from None
    check_writable(path, what)


def _plots_folder(plots, create):
    """The plots folder: an existing writable folder, or one that can be made in an existing
    writable parent (``plot_record`` makes it)."""
    from mjship.errors import InputError

    d = Path(plots)
    if d.exists():
        if not d.is_dir():
            raise InputError("the plots path is not a folder", file=str(d), field="plots")
        if not os.access(d, os.W_OK):
            raise InputError("the plots folder is not writable", file=str(d), field="plots")
        return
    _folder(d / "motions.png", "plots", create)


def _written(fn, what, path):
    """Call ``fn()`` (a write); an OS error becomes a one-line InputError naming ``path``."""
    from mjship.errors import InputError

    try:
        return fn()
    except OSError as exc:
        raise InputError(f"cannot write the {what}: {exc.strerror or exc}",
                         file=str(getattr(exc, "filename", None) or path)) from None


def _exit_on_signal(signum, frame):
    """SIGTERM after the run (plots, video): unwind like Ctrl-C, so partial files go."""
    raise KeyboardInterrupt(signum)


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
        _written(lambda: save_record(ds, path), "record", path)
        events[ds.attrs["event"]] = events.get(ds.attrs["event"], 0) + 1
    hull_s = args.members * scenario.duration / max(batch.wall_time, 1e-9)
    print(f"{scenario.title or 'scenario'}: {args.members} members in {batch.wall_time:.2f} s "
          f"({hull_s:.0f} hull-seconds per second); events: "
          + ", ".join(f"{k} {v}" for k, v in sorted(events.items())))
    print(f"records: {paths[0]} ... {paths[-1]}")
    return 0 if "diverged" not in events else 3


def run(args):
    """Run ``mjship simulate`` with the parsed ``args``; returns the exit code: 0, 3 when the
    run ended on divergence or another event than capsize or sinking, 128 + the signal number
    (130 SIGINT, 143 SIGTERM) when interrupted, with the record so far written."""
    old = signal.getsignal(signal.SIGTERM)
    try:
        signal.signal(signal.SIGTERM, _exit_on_signal)
    except ValueError:          # not the main thread
        old = None
    try:
        return _run(args)
    except KeyboardInterrupt as exc:
        signum = exc.args[0] if exc.args and isinstance(exc.args[0], int) else signal.SIGINT
        print(f"mjship simulate: interrupted by {signal.Signals(signum).name}",
              file=sys.stderr)
        return 128 + int(signum)
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)


def _run(args):
    from mjship.io.records import save_record
    from mjship.sim.simulation import Simulation
    from mjship.sim.scenario import Scenario

    default = args.scenario is None
    path = Path(args.scenario) if not default else asset("scenarios/default.toml")
    outdir = Path(args.outdir)
    out = Path(args.out) if args.out else outdir / "run.nc"
    plots = args.plots or (str(outdir) if default else None)
    video = args.video or (str(outdir / "run.mp4") if default and not args.no_video else None)

    scenario = Scenario.from_toml(path)
    # every output path checked before the work; only the default folder is made
    if args.members is not None:
        _folder(out.with_name(f"{out.stem}_m000{out.suffix}"), "records", not args.out)
        return run_members(args, scenario, out)
    _folder(out, "record", not args.out)
    if plots:
        _plots_folder(plots, not args.plots)
    if video:
        _folder(Path(video), "video", not args.video)

    def save(ds):
        _written(lambda: save_record(ds, out), "record", out)

    sim = Simulation(scenario, compiled=False if args.python else None)
    print(f"mjship simulate: started {path.name} ({scenario.duration:g} s, dt {scenario.dt:g} s)",
          file=sys.stderr, flush=True)
    try:
        ds = sim.run(progress=args.progress, signals=True)
    except Exception:
        if sim.partial is not None:
            save(sim.partial)
            print(f"error during the run at t = {sim.t:.3f} s; record so far saved to {out}",
                  file=sys.stderr)
        raise
    save(ds)
    if ds.attrs["event"] == "interrupted":
        print(f"mjship simulate: {ds.attrs['event_message']}; record so far saved to {out}",
              file=sys.stderr)
        return 128 + int(sim.signal)
    rt = scenario.duration / max(sim.wall_time, 1e-9)
    print(f"{scenario.title or path.name}: {ds.sizes['time']} records, {sim.t:.2f} s simulated in "
          f"{sim.wall_time:.2f} s ({rt:.0f}x real time); event: {ds.attrs['event']}"
          + (f" at t = {ds.attrs['event_time']:.2f} s ({ds.attrs['event_message']})"
             if ds.attrs["event"] != "completed" else ""))
    print(f"record: {out}")
    if plots:
        from mjship.plots import plot_record
        for p in _written(lambda: plot_record(ds, plots), "plots", plots):
            print(f"plot: {p}")
    if video:
        from mjship.render import render_record
        # the video's progress bar: shown when asked, hidden when refused, else on a terminal
        progress = False if args.no_progress else (True if args.progress else None)
        v = _written(lambda: render_record(ds, video, fps=20.0, speedup=3.0, progress=progress),
                     "video", video)
        print(f"video: {v}")
    return 0 if ds.attrs["event"] in ("completed", "capsize", "sinking") else 3
