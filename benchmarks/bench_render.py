"""Offscreen video speed at 640x480 for the default run's picture: the 100 m Wigley hull in the
default scenario's JONSWAP sea (Hs 3 m, Tp 9 s, 100 components), chase camera, overlay text.

Two configurations, frame by frame and stage by stage (sea heights on the height-field grid,
height-field upload, scene update + rasterising + readback on llvmpipe through EGL, and MP4
encoding: the pipe write in this process, then the ffmpeg process's own CPU):

* before: the former settings: 1920x1080 offscreen buffer with 4x MSAA, a sea patch of 4 ship
  lengths with up to 121 nodes a side, x264 preset "medium";
* after: the current ones (frame-sized buffer without MSAA, patch of 3 lengths with up to 61
  nodes a side, preset "veryfast").

Then ``render_record`` end to end with the current settings (encoding in a background thread
and the ffmpeg process, the file written and renamed), in frames/s against the 25 frames/s aim.
Wall and CPU (``time.process_time``: this process, llvmpipe's threads included) are printed; on
a shared machine the wall time includes waiting for cores.

    python benchmarks/bench_render.py [--frames 60] [--width 640 --height 480]
"""
from __future__ import annotations

import argparse
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

AIM_FPS = 25.0


def _default_ship_and_sea():
    """The default scenario's ship and sea (assets/scenarios/default.toml)."""
    import tomllib

    from mjship.assets_path import asset
    from mjship.ship import Ship
    from mjship.waves import sea_from_config

    path = Path(asset("scenarios/default.toml"))
    cfg = tomllib.loads(path.read_text())
    ship = Ship.from_toml((path.parent / cfg["ship"]).resolve())
    return ship, sea_from_config(cfg["waves"])


def _record(ship, sea, duration=40.0, dt=0.1):
    """A record with a prescribed heave, roll and pitch in ``sea``."""
    import xarray as xr

    from mjship.conventions import DOF_NAMES, quat_from_euler

    t = np.arange(0.0, duration + 1e-9, dt)
    disp = np.zeros((t.size, 6))
    disp[:, 2] = 0.5 * np.sin(0.6 * t)
    disp[:, 3] = np.radians(4) * np.sin(0.5 * t)
    disp[:, 4] = np.radians(1) * np.sin(0.7 * t)
    pos = disp.copy()
    pos[:, 2] += ship.z_equilibrium
    q = quat_from_euler(pos[:, 3], pos[:, 4], pos[:, 5]).T
    ds = xr.Dataset({"position": (("time", "dof"), pos), "displacement": (("time", "dof"), disp),
                     "quaternion": (("time", "quat"), q)},
                    coords={"time": t, "dof": list(DOF_NAMES), "quat": list("wxyz")})
    ds.attrs["ship_toml"] = ship.toml_text
    ds.attrs["ship_file"] = str(ship.file)
    return ds.merge(sea.to_dataset())


CONFIGS = {
    "before": dict(half=2.0, cells=30, nodes=121, samples=4, buffer=(1920, 1080),
                   preset="medium"),
    "after": dict(half=None, cells=None, nodes=None, samples=0, buffer=None, preset="veryfast"),
}


def _patch(ship, sea, cfg):
    """(half, n) of the sea patch: the current geometry, or the former one (half = 2 L,
    spacing min(L/30, shortest significant wave / 6), at most 121 nodes)."""
    from mjship import render

    if cfg["half"] is None:
        return render._sea_patch_geometry(ship, sea, render.SEA_RESOLUTION)
    L = float(ship.length)
    a, k = np.asarray(sea.amplitude, float), np.asarray(sea.k, float)
    lam_min = 2 * np.pi / k[a >= 0.05 * a.max()].max()
    half = cfg["half"] * L
    spacing = min(L / cfg["cells"], lam_min / 6.0)
    return half, int(np.clip(np.ceil(2 * half / spacing) + 1, 41, cfg["nodes"])) | 1


class _Clock:
    def __init__(self):
        self.wall, self.cpu = {}, {}

    def add(self, key, w0, c0):
        self.wall[key] = self.wall.get(key, 0.0) + time.perf_counter() - w0
        self.cpu[key] = self.cpu.get(key, 0.0) + time.process_time() - c0
        return time.perf_counter(), time.process_time()


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _stages(ship, ds, times, width, height, cfg):
    """Per-stage clock of one configuration, frames rendered and encoded one after the other;
    the ffmpeg process's CPU [s] (counted once it has exited) and the grid size."""
    import imageio.v2 as imageio
    import mujoco

    from mjship import render
    from mjship.io.records import sea_from_record
    from mjship.render.video import _overlay_text

    sea = sea_from_record(ds)
    half, n = _patch(ship, sea, cfg)
    rng = render._sea_amplitude_bound(sea)
    model = render.build_visual_model(ship, half, n, rng)
    data = mujoco.MjData(model)
    surf = render.SeaSurface(sea, half, n, rng)
    scr = render._Offscreen(model, width, height, samples=cfg["samples"], buffer=cfg["buffer"])
    hf = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, "sea")
    pos, quat = render.interpolate_pose(ds, times)
    labels, values = _overlay_text(ds, times)
    scr.cam.distance, scr.cam.elevation = 1.25 * ship.length, -18.0
    clock = _Clock()
    ch0 = _children_cpu()
    with tempfile.TemporaryDirectory() as tmp:
        writer = imageio.get_writer(f"{tmp}/b.mp4", fps=20, codec="libx264", quality=7,
                                    macro_block_size=2, pixelformat="yuv420p",
                                    output_params=["-preset", cfg["preset"]])
        for i, t in enumerate(times):
            w0, c0 = time.perf_counter(), time.process_time()
            cx, cy = surf.centre(pos[i, 0], pos[i, 1])
            model.hfield_data[:] = surf.hfield_data(cx, cy, t)
            w0, c0 = clock.add("sea heights", w0, c0)
            scr.upload_hfield(model, hf)
            w0, c0 = clock.add("height-field upload", w0, c0)
            data.qpos[0:3], data.qpos[3:7], data.mocap_pos[0] = pos[i], quat[i], [cx, cy, 0.0]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_camlight(model, data)
            scr.cam.lookat[:] = pos[i]
            scr.cam.azimuth = 35.0
            frame = scr.render(model, data, text=(labels, values[i]))
            w0, c0 = clock.add("render + readback", w0, c0)
            writer.append_data(frame)
            clock.add("MP4 pipe write", w0, c0)
        writer.close()
    scr.close()
    return n, clock, _children_cpu() - ch0


def _end_to_end(ds, times, width, height):
    """render_record with the current settings: (wall, CPU, ffmpeg CPU) [s]."""
    from mjship import render

    opts = render.VideoOptions(width=width, height=height, fps=20.0, speedup=1.0,
                               t_start=float(times[0]), t_end=float(times[-1]))
    with tempfile.TemporaryDirectory() as tmp:
        ch0 = _children_cpu()
        w0, c0 = time.perf_counter(), time.process_time()
        render.render_record(ds, Path(tmp) / "run.mp4", progress=False, options=opts)
        return time.perf_counter() - w0, time.process_time() - c0, _children_cpu() - ch0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=480)
    args = ap.parse_args()

    ship, sea = _default_ship_and_sea()
    ds = _record(ship, sea)
    times = 10.0 + np.arange(args.frames) / 20.0       # past the sea's 10 s ramp
    m = len(times)
    print(f"{ship.name if hasattr(ship, 'name') else 'ship'} in the default sea "
          f"({sea.k.size} components), {args.width}x{args.height}, {m} frames; "
          f"aim {AIM_FPS:.0f} frames/s")
    for label, cfg in CONFIGS.items():
        n, clock, ffmpeg = _stages(ship, ds, times, args.width, args.height, cfg)
        wall, cpu = sum(clock.wall.values()), sum(clock.cpu.values())
        print(f"{label}: {args.width}x{args.height} of a {cfg['buffer'] or 'frame-sized'} buffer, "
              f"MSAA {cfg['samples'] or 'off'}, sea grid {n}x{n}, x264 {cfg['preset']}")
        for key in clock.wall:
            print(f"  {key:22s} {1e3 * clock.wall[key] / m:7.1f} ms wall "
                  f"{1e3 * clock.cpu[key] / m:7.1f} ms CPU per frame")
        print(f"  {'ffmpeg process':22s} {'':15s} {1e3 * ffmpeg / m:7.1f} ms CPU per frame")
        print(f"  serial total: {1e3 * wall / m:.1f} ms wall/frame = {m / wall:.1f} frames/s "
              f"({'meets' if m / wall >= AIM_FPS else 'misses'} the {AIM_FPS:.0f} aim); "
              f"{1e3 * (cpu + ffmpeg) / m:.1f} ms CPU/frame with ffmpeg's")
    wall, cpu, ffmpeg = _end_to_end(ds, times, args.width, args.height)
    print(f"render_record end to end (after; set-up, background encoding, rename): "
          f"{m / wall:.1f} frames/s wall ({'meets' if m / wall >= AIM_FPS else 'misses'} the "
          f"{AIM_FPS:.0f} aim), {1e3 * wall / m:.1f} ms wall, {1e3 * cpu / m:.1f} ms CPU + "
          f"{1e3 * ffmpeg / m:.1f} ms ffmpeg CPU per frame")


if __name__ == "__main__":
    main()
