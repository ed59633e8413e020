"""Frames and video files (MP4, GIF) of a run record."""
from __future__ import annotations

import os
import queue
import sys
import threading
from dataclasses import dataclass, fields
from pathlib import Path

import mujoco
import numpy as np

from mjship.errors import InputError
from mjship.io.records import load_record, sea_from_record, ship_from_record
from mjship.render.context import _Offscreen
from mjship.render.floodwater import _Floodwater
from mjship.render.pose import _smooth_heading, frame_times, interpolate_pose
from mjship.render.sea import SEA_RESOLUTION, SeaSurface, _sea_amplitude_bound, _sea_patch_geometry
from mjship.render.visual import (CAMERAS, _camera, _mean_wave_direction, _sun_direction,
                                  build_visual_model, view_size)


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


@dataclass(frozen=True)
class VideoOptions:
    """Video options shared by :func:`render_frames` and :func:`render_record`.

    Parameters
    ----------
    width, height : int
        Frame size [pixels], at least 16 (even for MP4).
    fps : float
        Video frames per second.
    camera : str
        One of :data:`CAMERAS`.
    speedup : float
        Simulated seconds per video second.
    t_start, t_end : float, optional
        Time window [s] of the frames, clipped to the record.
    elevation : float, optional
        Camera elevation [deg], negative looks down; overrides the named camera's.
    distance : float, optional
        Camera distance [ship lengths]; overrides the named camera's.
    overlay : bool
        Time, heave, roll and pitch in the top-left corner (frames at least 320 pixels wide).
    preset : str
        x264 speed preset of an MP4 (one of :data:`X264_PRESETS`): "veryfast" encodes a
        640x480 frame in ~7-9 ms CPU against ~20 ms for x264's own default "medium", at about
        the same file size for these pictures.
    """

    width: int = 640
    height: int = 480
    fps: float = 25.0
    camera: str = "chase"
    speedup: float = 1.0
    t_start: float | None = None
    t_end: float | None = None
    elevation: float | None = None
    distance: float | None = None
    overlay: bool = True
    preset: str = "veryfast"


X264_PRESETS = ("ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow",
                "slower", "veryslow")


def _video_options(options, **given):
    """The VideoOptions: ``options``, or built from the keyword arguments (not both)."""
    if options is None:
        return VideoOptions(**given)
    if not isinstance(options, VideoOptions):
        raise InputError("must be a VideoOptions", field="options", value=type(options).__name__)
    defaults = {f.name: f.default for f in fields(VideoOptions)}
    clash = [k for k, v in given.items() if not (v is defaults[k] or v == defaults[k])]
    if clash:
        raise InputError("give the video options either as options= or as keyword arguments",
                         field=clash[0], value=given[clash[0]])
    return options


def _check_frame_options(opts):
    """Refuse an unknown camera or a frame size that is not an integer of at least 16."""
    if opts.camera not in CAMERAS:
        raise InputError(f"unknown camera (choose from {', '.join(CAMERAS)})", field="camera",
                         value=opts.camera)
    for key, v in (("width", opts.width), ("height", opts.height)):
        if int(v) != v or v < 16:
            raise InputError("must be an integer of at least 16 pixels", field=key, value=v)


class _Scene:
    """Visual model, sea surface, floodwater, poses and camera targets of a record's frames."""

    def __init__(self, ds, times, ship, sea_resolution, opts):
        self.ship = ship = ship_from_record(ds) if ship is None else ship
        self.sea = sea = sea_from_record(ds)
        if times is None:
            times = frame_times(ds, opts.fps, opts.speedup, opts.t_start, opts.t_end)
        self.times = times = np.asarray(times, float)
        half, self.n = _sea_patch_geometry(ship, sea, sea_resolution or SEA_RESOLUTION)
        srange = _sea_amplitude_bound(sea)
        self.model = model = build_visual_model(ship, half, self.n, srange)
        self.data = mujoco.MjData(model)
        self.flood = _Floodwater.from_record(ds, ship, times)
        if self.flood is not None:
            self.flood.see_through(model, ship)
        self.surface = SeaSurface(sea, half, self.n, srange)
        self.hf_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, "sea")
        self.adr = model.hfield_adr[self.hf_id]
        pos, quat = interpolate_pose(ds, times)
        self.pos, self.quat = pos, quat
        self.labels = _overlay_text(ds, times) if opts.overlay and opts.width >= 320 else None
        self.heading = np.degrees(_smooth_heading(ds, times))
        self.L = max(float(ship.length), 1e-3)
        self.size = view_size(ship)     # camera distances: the length, or more for a pontoon
        self.z_look = float(np.mean(pos[:, 2]))
        self.initial = np.array([pos[0, 0], pos[0, 1], self.z_look])
        sun = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_LIGHT, "mjship_sun")
        if sun >= 0:     # a low sun along the waves, on the first frame's camera side
            az0 = _camera(opts.camera, self.size, self.initial, self.heading[0], self.initial)[2]
            model.light_dir[sun] = _sun_direction(az0, _mean_wave_direction(sea))

    def pose(self, i, t, screen):
        """Set frame i's ship pose and sea height field, then the kinematics and lights."""
        model, data, n = self.model, self.data, self.n
        data.qpos[0:3] = self.pos[i]
        data.qpos[3:7] = self.quat[i]
        cx, cy = self.surface.centre(self.pos[i, 0], self.pos[i, 1])
        data.mocap_pos[0] = [cx, cy, 0.0]
        if self.sea is not None or i == 0:   # calm water: flat once and for all
            model.hfield_data[self.adr:self.adr + n * n] = self.surface.hfield_data(cx, cy, t)
            screen.upload_hfield(model, self.hf_id)
        mujoco.mj_kinematics(model, data)
        mujoco.mj_camlight(model, data)   # light directions live in data too

    def aim(self, i, cam, opts):
        """Point the free camera for frame i (named camera, elevation and distance overrides)."""
        pos, L = self.pos, self.L
        look, dist, az, el = _camera(opts.camera, self.size,
                                     np.array([pos[i, 0], pos[i, 1], self.z_look]),
                                     self.heading[i], self.initial)
        dist = dist if opts.distance is None else opts.distance * L
        el = el if opts.elevation is None else opts.elevation
        cam.lookat[:] = look
        cam.distance, cam.azimuth, cam.elevation = dist, az, el

    def render(self, i, screen):
        """Frame i's pixels, with its floodwater and overlay text."""
        extra = self.flood.geoms(i, self.pos[i], self.quat[i]) if self.flood is not None else ()
        return screen.render(self.model, self.data, extra,
                             None if self.labels is None else (self.labels[0], self.labels[1][i]))


def render_frames(ds, times=None, width=640, height=480, camera="chase", ship=None,
                  sea_resolution=None, fps=25.0, speedup=1.0, elevation=None, distance=None,
                  overlay=True, *, options=None):
    """Yield the RGB frames of a record.

    Parameters
    ----------
    ds : xarray.Dataset
        Run record (see :mod:`mjship.io.records`).
    times : array_like, optional
        Record times of the frames [s]; default every ``speedup / fps`` seconds over the record
        (over ``options.t_start`` to ``options.t_end`` when given).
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
    options : VideoOptions, optional
        All the video options at once, instead of the keyword arguments above (not both).

    Yields
    ------
    numpy.ndarray
        (height, width, 3) uint8 frame.
    """
    opts = _video_options(options, width=width, height=height, fps=fps, camera=camera,
                          speedup=speedup, elevation=elevation, distance=distance,
                          overlay=overlay)
    _check_frame_options(opts)
    scene = _Scene(ds, times, ship, sea_resolution, opts)
    screen = _Offscreen(scene.model, int(opts.width), int(opts.height), max_extra_geoms=4000)
    try:
        for i, t in enumerate(scene.times):
            scene.pose(i, t, screen)
            scene.aim(i, screen.cam, opts)
            yield scene.render(i, screen)
    finally:
        screen.close()


def render_record(ds, out_path, width=640, height=480, fps=25.0, camera="chase", speedup=1.0,
                  progress=None, t_start=None, t_end=None, ship=None, elevation=None,
                  distance=None, overlay=True, *, options=None):
    """Render a record to an MP4 (H.264 through imageio-ffmpeg) or an animated GIF.

    The frames are encoded in a background thread (and the ffmpeg process) while the next one
    renders. The video is written to a temporary file beside ``out_path`` (``.NAME.partial-PID``
    with the same extension) and renamed to ``out_path`` once complete: an error or an interrupt
    (KeyboardInterrupt) during rendering removes the partial file and leaves any previous
    ``out_path`` as it was.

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
    progress : bool, optional
        Show a progress bar (tqdm, on stderr); default: when stderr is a terminal.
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
    options : VideoOptions, optional
        All the video options at once, instead of the keyword arguments above (not both).

    Returns
    -------
    pathlib.Path
        ``out_path``.
    """
    from tqdm import tqdm

    opts = _video_options(options, width=width, height=height, fps=fps, camera=camera,
                          speedup=speedup, t_start=t_start, t_end=t_end, elevation=elevation,
                          distance=distance, overlay=overlay)
    if isinstance(ds, (str, Path)):
        ds = load_record(ds)
    out_path = Path(out_path)
    ext = out_path.suffix.lower()
    if ext not in (".mp4", ".gif"):
        raise InputError("video file must end in .mp4 or .gif", field="out", value=str(out_path))
    if progress is None:
        progress = _is_terminal(sys.stderr)
    times = frame_times(ds, opts.fps, opts.speedup, opts.t_start, opts.t_end)
    partial = _partial_path(out_path)
    writer = _video_writer(partial, ext, opts)
    frames = render_frames(ds, times, ship=ship, options=opts)
    encoder = _BackgroundWriter(writer)
    done = False
    try:
        for frame in tqdm(frames, total=len(times), disable=not progress, unit="frame",
                          desc=f"render {out_path.name}"):
            encoder.append(frame)
        encoder.finish()
        writer.close()
        os.replace(partial, out_path)
        done = True
    finally:
        frames.close()
        if not done:
            encoder.abort()
            try:
                writer.close()
            except Exception:   # noqa: BLE001  the error being raised matters, not ffmpeg's
                pass
            partial.unlink(missing_ok=True)
    return out_path


def _is_terminal(stream):
    """Whether ``stream`` is an interactive terminal (False for files, pipes, captured output)."""
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):   # no isatty, or a closed stream
        return False


def _partial_path(out_path):
    """The temporary file a video is written to before it is renamed to ``out_path``: hidden,
    beside it (same file system, so the rename is atomic), with the same extension (imageio picks
    the format from it)."""
    out_path = Path(out_path)
    return out_path.with_name(f".{out_path.stem}.partial-{os.getpid()}{out_path.suffix}")


class _BackgroundWriter:
    """Feeds frames to an imageio writer from a thread, a few frames behind the renderer.

    The first frame is written in the caller's thread, before the thread starts: imageio-ffmpeg
    starts its ffmpeg process on the first frame, and a fork from the writer thread while the
    renderer's thread is inside a multithreaded OpenBLAS product (the sea heights) can hang
    it (OpenBLAS's fork handler stops its thread pool under the running product).

    Parameters
    ----------
    writer : imageio writer
        Anything with ``append_data(frame)``.
    depth : int
        Frames queued at most before :meth:`append` waits.
    """

    def __init__(self, writer, depth=4):
        self.writer = writer
        self.queue = queue.Queue(depth)
        self.error = None
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._run, name="mjship-video-writer", daemon=True)

    def _run(self):
        while True:
            frame = self.queue.get()
            if frame is None:
                return
            if self.error is None and not self._stop.is_set():
                try:
                    self.writer.append_data(frame)
                except BaseException as exc:   # noqa: BLE001  re-raised in the caller's thread
                    self.error = exc

    def append(self, frame):
        """Queue a frame (waits while the queue is full); raises the writer's error, if any."""
        if self.error is not None:
            raise self.error
        if not self.thread.is_alive() and self.thread.ident is None:
            self.writer.append_data(frame)     # the first frame: starts ffmpeg in this thread
            self.thread.start()
            return
        self.queue.put(frame)

    def finish(self):
        """Write the queued frames and stop the thread; raises the writer's error, if any."""
        if self.thread.ident is None:       # no frame at all
            return
        self.queue.put(None)
        self.thread.join()
        if self.error is not None:
            raise self.error

    def abort(self):
        """Drop the queued frames and stop the thread (after an error elsewhere)."""
        self._stop.set()
        if self.thread.ident is None:
            return
        while True:
            try:
                self.queue.get_nowait()
            except queue.Empty:
                break
        try:
            self.queue.put(None, timeout=5.0)
        except queue.Full:
            pass
        self.thread.join(timeout=5.0)


def _video_writer(out_path, ext, opts):
    """imageio writer for an H.264 MP4 (even frame size, x264 preset ``opts.preset``) or a
    looping GIF."""
    import imageio.v2 as imageio

    if ext == ".mp4":
        if opts.width % 2 or opts.height % 2:
            raise InputError("H.264 needs an even frame size", field="width/height",
                             value=(opts.width, opts.height))
        if opts.preset not in X264_PRESETS:
            raise InputError(f"unknown x264 preset (choose from {', '.join(X264_PRESETS)})",
                             field="preset", value=opts.preset)
        return imageio.get_writer(out_path, fps=opts.fps, codec="libx264", quality=7,
                                  macro_block_size=2, pixelformat="yuv420p",
                                  output_params=["-preset", opts.preset])
    return imageio.get_writer(out_path, mode="I", duration=1000.0 / opts.fps, loop=0)
