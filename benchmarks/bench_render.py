"""Offscreen render speed at 640x480: the box barge in calm water and in an irregular sea (100
components), end to end (frames per second of render_frames, model and GL set-up included) and
per frame for each stage: sea heights on the height-field grid, height-field upload, scene
update + rasterising + readback (llvmpipe through EGL on the CPU), and MP4 encoding. Wall and
CPU (process) times are printed: on a shared machine the wall time includes waiting for cores.

    python benchmarks/bench_render.py [--frames 30] [--width 640 --height 480]
"""
from __future__ import annotations

import argparse
import tempfile
import time

import numpy as np


def _record(ship, sea, duration=20.0, dt=0.1):
    import xarray as xr

    from mjship.conventions import DOF_NAMES, quat_from_euler

    t = np.arange(0.0, duration + 1e-9, dt)
    pos = np.zeros((t.size, 6))
    pos[:, 2] = ship.z_equilibrium + 0.5 * np.sin(0.6 * t)
    pos[:, 3] = np.radians(8) * np.sin(0.5 * t)
    q = quat_from_euler(pos[:, 3], pos[:, 4], pos[:, 5]).T
    ds = xr.Dataset({"position": (("time", "dof"), pos), "quaternion": (("time", "quat"), q)},
                    coords={"time": t, "dof": list(DOF_NAMES), "quat": list("wxyz")})
    ds.attrs["ship_toml"] = ship.toml_text
    ds.attrs["ship_file"] = str(ship.file)
    return ds.merge(sea.to_dataset()) if sea is not None else ds


class _Clock:
    def __init__(self):
        self.wall, self.cpu = {}, {}

    def add(self, key, w0, c0):
        self.wall[key] = self.wall.get(key, 0.0) + time.perf_counter() - w0
        self.cpu[key] = self.cpu.get(key, 0.0) + time.process_time() - c0


def _stages(ship, ds, times, width, height):
    import imageio.v2 as imageio
    import mujoco

    from mjship import render
    from mjship.io.records import sea_from_record

    sea = sea_from_record(ds)
    half, n = render._sea_patch_geometry(ship, sea, render.SEA_RESOLUTION)
    rng = render._sea_amplitude_bound(sea)
    model = render.build_visual_model(ship, half, n, rng)
    data = mujoco.MjData(model)
    surf = render.SeaSurface(sea, half, n, rng)
    scr = render._Offscreen(model, width, height)
    scr.cam.lookat[:] = [0, 0, ship.z_equilibrium]
    scr.cam.distance, scr.cam.azimuth, scr.cam.elevation = 1.5 * ship.length, 35.0, -18.0
    clock = _Clock()
    with tempfile.TemporaryDirectory() as tmp:
        writer = imageio.get_writer(f"{tmp}/b.mp4", fps=25, codec="libx264", quality=7,
                                    macro_block_size=2, pixelformat="yuv420p")
        for t in times:
            w0, c0 = time.perf_counter(), time.process_time()
            model.hfield_data[:] = surf.hfield_data(0.0, 0.0, t)
            clock.add("sea heights", w0, c0)
            w0, c0 = time.perf_counter(), time.process_time()
            scr.upload_hfield(model, 0)
            clock.add("height-field upload", w0, c0)
            w0, c0 = time.perf_counter(), time.process_time()
            mujoco.mj_kinematics(model, data)
            mujoco.mj_camlight(model, data)
            frame = scr.render(model, data)
            clock.add("render + readback", w0, c0)
            w0, c0 = time.perf_counter(), time.process_time()
            writer.append_data(frame)
            clock.add("MP4 encoding", w0, c0)
        writer.close()
    scr.close()
    return n, clock


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=480)
    args = ap.parse_args()

    from mjship import render
    from mjship.assets_path import asset
    from mjship.ship import Ship
    from mjship.waves import sea_from_config

    ship = Ship.from_toml(asset("ships/box_barge.toml"))
    irregular = sea_from_config({"type": "irregular", "spectrum": "jonswap", "hs": 4.0,
                                 "tp": 10.0, "n_components": 100, "seed": 2})
    times = np.linspace(0.0, 19.0, args.frames)
    for label, sea in (("calm water", None), ("irregular sea, 100 components", irregular)):
        ds = _record(ship, sea)
        w0, c0 = time.perf_counter(), time.process_time()
        for _ in render.render_frames(ds, times, args.width, args.height, "chase"):
            pass
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
        n, clock = _stages(ship, ds, times, args.width, args.height)
        print(f"{label}, {args.width}x{args.height}, sea grid {n}x{n}, {len(times)} frames:")
        print(f"  render_frames end to end: {len(times) / wall:.1f} frames/s wall "
              f"({1e3 * wall / len(times):.0f} ms/frame wall, {1e3 * cpu / len(times):.0f} ms "
              f"CPU incl. llvmpipe threads)")
        for key in clock.wall:
            print(f"  {key:22s} {1e3 * clock.wall[key] / len(times):7.1f} ms wall "
                  f"{1e3 * clock.cpu[key] / len(times):7.1f} ms CPU per frame")


if __name__ == "__main__":
    main()
