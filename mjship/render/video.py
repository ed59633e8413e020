"""Frames and video files (MP4, GIF) of a run record."""
from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from mjship.errors import InputError
from mjship.io.records import load_record, sea_from_record, ship_from_record
from mjship.render.context import _Offscreen
from mjship.render.floodwater import _Floodwater
from mjship.render.pose import _smooth_heading, frame_times, interpolate_pose
from mjship.render.sea import SEA_RESOLUTION, SeaSurface, _sea_amplitude_bound, _sea_patch_geometry
from mjship.render.visual import CAMERAS, _camera, build_visual_model


def _overlay_text(ds, times):
    """(labels, per-frame values) for the corner overlay: time and the motions about the
    equilibrium (``displacement``; ``position`` when the record lacks it)."""
    t = np.asarray(ds["time"].values, float)
    var = "displacement" if "displacement" in ds else "position"
    x = np.asarray(ds[var].values, float)
    heave = np.interp(times, t, x[:, 2])
    roll = np.degrees(np.interp(times, t, x[:, 3]))
    pitch = np.degrees(np.interp(times, t, x[:, 4]))
    labels = "time\nheave\nroll\npitch"
    values = [f"{ti:8.2f} s\n{h:+7.2f} m\n{r:+7.2f} deg\n{p:+7.2f} deg"
              for ti, h, r, p in zip(times, heave, roll, pitch)]
    return labels, values


def render_frames(ds, times=None, width=640, height=480, camera="chase", ship=None,
                  sea_resolution=None, fps=25.0, speedup=1.0, elevation=None, distance=None,
                  overlay=True):
    """Yield the RGB frames of a record.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record (see :mod:`mjship.io.records`).
    times : array_like, optional
        Record times of the frames [s]; default every ``speedup / fps`` seconds over the record.
    width, height : int
        Frame size [pixels], at least 16.
    camera : str
        One of :data:`CAMERAS`.
    ship : mjship.ship.Ship, optional
        The ship; default the one stored in the record.
    sea_resolution : int, optional
        Most height-field nodes a side (default :data:`SEA_RESOLUTION`).
    fps, speedup : float
        Frame rate [1/s] and simulated seconds per video second, used when ``times`` is None.
    elevation : float, optional
        Camera elevation [deg], negative looks down; overrides the named camera's.
    distance : float, optional
        Camera distance [ship lengths]; overrides the named camera's.
    overlay : bool
        Time, heave, roll and pitch in the top-left corner (frames at least 320 pixels wide).

    Yields
    ------
    numpy.ndarray
        (height, width, 3) uint8 frame.
    """
    if camera not in CAMERAS:
        raise InputError(f"unknown camera (choose from {', '.join(CAMERAS)})", field="camera",
                         value=camera)
    for key, v in (("width", width), ("height", height)):
        if int(v) != v or v < 16:
            raise InputError("must be an integer of at least 16 pixels", field=key, value=v)
    ship = ship_from_record(ds) if ship is None else ship
    sea = sea_from_record(ds)
    if times is None:
        times = frame_times(ds, fps, speedup)
    times = np.asarray(times, float)
    half, n = _sea_patch_geometry(ship, sea, sea_resolution or SEA_RESOLUTION)
    srange = _sea_amplitude_bound(sea)
    model = build_visual_model(ship, half, n, srange)
    data = mujoco.MjData(model)
    flood = _Floodwater.from_record(ds, ship, times)
    if flood is not None:
        flood.see_through(model, ship)
    surface = SeaSurface(sea, half, n, srange)
    hf_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, "sea")
    adr = model.hfield_adr[hf_id]
    pos, quat = interpolate_pose(ds, times)
    labels = _overlay_text(ds, times) if overlay and width >= 320 else None
    heading = np.degrees(_smooth_heading(ds, times))
    L = max(float(ship.length), 1e-3)
    z_look = float(np.mean(pos[:, 2]))
    initial = np.array([pos[0, 0], pos[0, 1], z_look])
    screen = _Offscreen(model, int(width), int(height), max_extra_geoms=4000)
    try:
        for i, t in enumerate(times):
            data.qpos[0:3] = pos[i]
            data.qpos[3:7] = quat[i]
            cx, cy = surface.centre(pos[i, 0], pos[i, 1])
            data.mocap_pos[0] = [cx, cy, 0.0]
            if sea is not None or i == 0:   # calm water: flat once and for all
                model.hfield_data[adr:adr + n * n] = surface.hfield_data(cx, cy, t)
                screen.upload_hfield(model, hf_id)
            mujoco.mj_kinematics(model, data)
            mujoco.mj_camlight(model, data)   # light directions live in data too
            look, dist, az, el = _camera(camera, L, np.array([pos[i, 0], pos[i, 1], z_look]),
                                         heading[i], initial)
            dist = dist if distance is None else distance * L
            el = el if elevation is None else elevation
            screen.cam.lookat[:] = look
            screen.cam.distance, screen.cam.azimuth, screen.cam.elevation = dist, az, el
            extra = flood.geoms(i, pos[i], quat[i]) if flood is not None else ()
            yield screen.render(model, data, extra,
                                None if labels is None else (labels[0], labels[1][i]))
    finally:
        screen.close()


def render_record(ds, out_path, width=640, height=480, fps=25.0, camera="chase", speedup=1.0,
                  progress=True, t_start=None, t_end=None, ship=None, elevation=None,
                  distance=None, overlay=True):
    """Render a record to an MP4 (H.264 through imageio-ffmpeg) or an animated GIF.

    Parameters
    ----------
    ds : xarray.Dataset or str or pathlib.Path
        Run record, or the path of its netCDF file.
    out_path : str or pathlib.Path
        Video file; the extension (.mp4 or .gif) picks the format. MP4 needs even sizes.
    width, height : int
        Frame size [pixels].
    fps : float
        Video frames per second.
    camera : str
        One of :data:`CAMERAS`.
    speedup : float
        Simulated seconds per video second.
    progress : bool
        Show a progress bar.
    t_start, t_end : float, optional
        Time window [s].
    ship : mjship.ship.Ship, optional
        The ship; default the one stored in the record.
    elevation : float, optional
        Camera elevation [deg], overriding the camera's.
    distance : float, optional
        Camera distance [ship lengths], overriding the camera's.
    overlay : bool
        Write time and motions in a corner.

    Returns
    -------
    pathlib.Path
        ``out_path``.
    """
    import imageio.v2 as imageio
    from tqdm import tqdm

    if isinstance(ds, (str, Path)):
        ds = load_record(ds)
    out_path = Path(out_path)
    ext = out_path.suffix.lower()
    if ext not in (".mp4", ".gif"):
        raise InputError("video file must end in .mp4 or .gif", field="out", value=str(out_path))
    times = frame_times(ds, fps, speedup, t_start, t_end)
    if ext == ".mp4":
        if width % 2 or height % 2:
            raise InputError("H.264 needs an even frame size", field="width/height",
                             value=(width, height))
        writer = imageio.get_writer(out_path, fps=fps, codec="libx264", quality=7,
                                    macro_block_size=2, pixelformat="yuv420p")
    else:
        writer = imageio.get_writer(out_path, mode="I", duration=1000.0 / fps, loop=0)
    frames = render_frames(ds, times, width, height, camera, ship=ship, elevation=elevation,
                           distance=distance, overlay=overlay)
    try:
        for frame in tqdm(frames, total=len(times), disable=not progress, unit="frame",
                          desc=f"render {out_path.name}"):
            writer.append_data(frame)
    finally:
        frames.close()
        writer.close()
    return out_path
