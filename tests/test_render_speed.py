"""What the faster video path adds, as behaviour (no timings here; benchmarks/bench_render.py
measures them): the progress bar is shown or hidden as asked (by default on a terminal only), the
video is written to a temporary file beside the target and renamed when complete, an error or an
interrupt during rendering leaves no partial file (and any previous video untouched), errors of
the background encoder reach the caller, the offscreen buffer is the frame's size, and
``mjship simulate`` passes its progress flags on."""
import io

import numpy as np
import pytest

from mjship.errors import InputError

render = pytest.importorskip("mjship.render")
video = pytest.importorskip("mjship.render.video")

W, H = 32, 24


@pytest.fixture(scope="module")
def ship():
    from mjship.assets_path import asset
    from mjship.ship import Ship

    return Ship.from_toml(asset("ships/box_barge.toml"))


@pytest.fixture(scope="module")
def record(ship):
    """Two seconds of a prescribed roll in a two-component sea."""
    import xarray as xr

    from mjship.conventions import DOF_NAMES, quat_from_euler
    from mjship.waves import Sea

    t = np.arange(0.0, 2.0 + 1e-9, 0.1)
    pos = np.zeros((t.size, 6))
    pos[:, 2] = ship.z_equilibrium
    pos[:, 3] = np.radians(5) * np.sin(0.5 * t)
    q = quat_from_euler(pos[:, 3], pos[:, 4], pos[:, 5]).T
    ds = xr.Dataset({"position": (("time", "dof"), pos), "quaternion": (("time", "quat"), q)},
                    coords={"time": t, "dof": list(DOF_NAMES), "quat": list("wxyz")},
                    attrs={"ship_toml": ship.toml_text, "ship_file": str(ship.file)})
    sea = Sea([1.0, 0.5], [2 * np.pi / 9.0, 2 * np.pi / 6.0], [np.pi, 2.0], [0.0, 1.0])
    return ds.merge(sea.to_dataset())


def _render(record, out, **kw):
    return render.render_record(record, out, width=W, height=H, fps=5, speedup=1.0, **kw)


def _n_frames(record):
    return len(render.frame_times(record, 5, 1.0))


class _Terminal(io.StringIO):
    def isatty(self):
        return True


@pytest.mark.parametrize("progress, shown", [(True, True), (False, False)])
def test_progress_bar_shown_or_hidden_as_asked(tmp_path, record, capsys, progress, shown):
    _render(record, tmp_path / "run.gif", progress=progress)
    err = capsys.readouterr().err
    assert ("render run.gif" in err) is shown
    if shown:
        assert f"{_n_frames(record)}/{_n_frames(record)}" in err


def test_progress_bar_by_default_on_a_terminal_only(tmp_path, record, monkeypatch, capsys):
    terminal = _Terminal()
    monkeypatch.setattr("sys.stderr", terminal)
    _render(record, tmp_path / "a.gif")
    assert "render a.gif" in terminal.getvalue()
    monkeypatch.undo()
    _render(record, tmp_path / "b.gif")            # stderr captured by pytest: not a terminal
    assert "render b.gif" not in capsys.readouterr().err


def _frames_then(record, exc, after, seen):
    """A stand-in for render_frames: ``after`` real frames, then raise ``exc``; ``seen`` gets
    the folder's files at each frame."""
    real = video.render_frames

    def frames(ds, times, ship=None, options=None):
        inner = real(ds, times, ship=ship, options=options)
        try:
            for i, frame in enumerate(inner):
                if i == after:
                    raise exc
                yield frame
                seen.append(sorted(p.name for p in seen.folder.iterdir()))
        finally:
            inner.close()
    return frames


class _Seen(list):
    def __init__(self, folder):
        super().__init__()
        self.folder = folder


@pytest.mark.parametrize("ext", [".mp4", ".gif"])
def test_written_to_a_temporary_file_then_renamed(tmp_path, record, monkeypatch, ext):
    seen = _Seen(tmp_path)
    monkeypatch.setattr(video, "render_frames",
                        _frames_then(record, RuntimeError("unused"), 10 ** 6, seen))
    out = _render(record, tmp_path / f"run{ext}", progress=False)
    assert len(seen) == _n_frames(record)
    for names in seen:                         # while rendering: only a partial file
        assert f"run{ext}" not in names
        assert len(names) <= 1 and all(n.startswith(".run.partial-") and n.endswith(ext)
                                       for n in names)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"run{ext}"]
    assert out == tmp_path / f"run{ext}" and out.stat().st_size > 0


@pytest.mark.parametrize("exc", [RuntimeError("renderer failed"), KeyboardInterrupt()])
@pytest.mark.parametrize("ext", [".mp4", ".gif"])
def test_error_during_rendering_leaves_no_partial_video(tmp_path, record, monkeypatch, exc, ext):
    seen = _Seen(tmp_path)
    monkeypatch.setattr(video, "render_frames", _frames_then(record, exc, 3, seen))
    with pytest.raises(type(exc)):
        _render(record, tmp_path / f"run{ext}", progress=False)
    assert len(seen) == 3
    assert list(tmp_path.iterdir()) == []


def test_error_keeps_the_previous_video(tmp_path, record, monkeypatch):
    out = tmp_path / "run.mp4"
    _render(record, out, progress=False)
    before = out.read_bytes()
    monkeypatch.setattr(video, "render_frames",
                        _frames_then(record, RuntimeError("boom"), 2, _Seen(tmp_path)))
    with pytest.raises(RuntimeError, match="boom"):
        _render(record, out, progress=False)
    assert out.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["run.mp4"]


class _FailingWriter:
    def __init__(self, path, fail_at):
        self.path, self.fail_at, self.frames, self.closed = path, fail_at, 0, False

    def append_data(self, frame):
        if self.frames == self.fail_at:
            raise OSError("disk full")
        self.frames += 1
        self.path.write_bytes(b"x" * self.frames)     # a partial file on disk

    def close(self):
        self.closed = True


def test_encoder_error_reaches_the_caller(tmp_path, record, monkeypatch):
    writers = []

    def writer(path, ext, opts):
        writers.append(_FailingWriter(path, fail_at=2))
        return writers[-1]

    monkeypatch.setattr(video, "_video_writer", writer)
    with pytest.raises(OSError, match="disk full"):
        _render(record, tmp_path / "run.mp4", progress=False)
    assert writers[0].closed
    assert list(tmp_path.iterdir()) == []


def test_background_writer_keeps_the_order():
    class Sink:
        def __init__(self):
            self.got = []

        def append_data(self, frame):
            self.got.append(int(frame[0]))

    sink = Sink()
    bg = video._BackgroundWriter(sink, depth=2)
    for i in range(50):
        bg.append(np.array([i]))
    bg.finish()
    assert sink.got == list(range(50)) and not bg.thread.is_alive()


def test_offscreen_buffer_is_the_frame_size(ship):
    model = render.build_visual_model(ship, 100.0, 21, 1.0)
    assert model.vis.global_.offwidth == 1920          # the builder's, before
    screen = render._Offscreen(model, 64, 48)
    try:
        assert (model.vis.global_.offwidth, model.vis.global_.offheight) == (64, 48)
        assert model.vis.quality.offsamples == 0
        import mujoco
        mujoco.mj_kinematics(model, mujoco.MjData(model))
        assert screen.render(model, mujoco.MjData(model)).shape == (48, 64, 3)
    finally:
        screen.close()


def test_video_options_exported_and_preset_checked(tmp_path, record):
    assert render.VideoOptions is video.VideoOptions
    assert render.VideoOptions().preset in render.X264_PRESETS
    with pytest.raises(InputError, match="preset"):
        render.render_record(record, tmp_path / "run.mp4", progress=False,
                             options=render.VideoOptions(width=W, height=H, preset="warp"))
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("flags, progress", [([], None), (["--progress"], True),
                                             (["--no-progress"], False)])
def test_simulate_passes_its_progress_flags_to_the_video(tmp_path, monkeypatch, ship, flags,
                                                         progress):
    import mjship.render
    from mjship.cli import main

    scenario = tmp_path / "s.toml"
    scenario.write_text(f'ship = "{ship.file}"\nduration = 0.5\ndt = 0.05\nrecord_dt = 0.1\n'
                        '[[plugins]]\nname = "linear_hydrostatics"\n')
    calls = []
    monkeypatch.setattr(mjship.render, "render_record",
                        lambda ds, path, **kw: calls.append(kw) or path)
    assert main(["simulate", str(scenario), "--out", str(tmp_path / "r.nc"),
                 "--video", str(tmp_path / "r.mp4")] + flags) == 0
    assert len(calls) == 1 and calls[0]["progress"] is progress
