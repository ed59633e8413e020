"""Offscreen video of a record: the hull is in view, the sea moves, the pose follows the record,
the height field carries the record's sea, and the files come out readable."""
import numpy as np
import pytest

from mjship.errors import InputError
from mjship.io.records import sea_from_record

render = pytest.importorskip("mjship.render")

W, H = 160, 120


@pytest.fixture(scope="module")
def ship():
    from mjship.assets_path import asset
    from mjship.ship import Ship

    return Ship.from_toml(asset("ships/box_barge.toml"))   # 100 x 16 x 10 m box, 6 m draft


SCENARIO = """
ship = "{ship}"
duration = 10.0
dt = 0.05
record_dt = 0.1
[initial]
heel_deg = 8.0
heave = 0.5
[waves]
type = "regular"
amplitude = 1.5
period = 9.0
direction_deg = 160.0
[[plugins]]
name = "linear_hydrostatics"
[[plugins]]
name = "damping"
critical_fraction = [0.0, 0.0, 0.1, 0.05, 0.1, 0.0]
"""


@pytest.fixture(scope="module")
def record(ship):
    """A real run: the box barge released at 8 degrees heel and 0.5 m heave in a regular sea
    (the waves are in the record; the linear plugins do not feel them)."""
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate

    sc = Scenario.from_toml_text(SCENARIO.format(ship=ship.file), file="<render test>")
    ds, _ = simulate(sc)
    assert ds.attrs["event"] == "completed" and "wave_amplitude" in ds
    return ds


def _record(ship, duration=4.0, dt=0.1, roll=np.radians(8), waves=True, moving=True):
    """A record per the record contract with a prescribed pose: roll oscillation about the
    equilibrium or a constant heel, in a two-component sea or calm water."""
    import xarray as xr

    from mjship.conventions import DOF_NAMES, quat_from_euler
    from mjship.waves import Sea

    t = np.arange(0.0, duration + 1e-9, dt)
    disp = np.zeros((t.size, 6))
    disp[:, 3] = roll * (np.sin(0.5 * t) if moving else 1.0)
    pos = disp.copy()
    pos[:, 2] += ship.z_equilibrium
    q = quat_from_euler(pos[:, 3], pos[:, 4], pos[:, 5]).T
    ds = xr.Dataset({"position": (("time", "dof"), pos), "displacement": (("time", "dof"), disp),
                     "quaternion": (("time", "quat"), q)},
                    coords={"time": t, "dof": list(DOF_NAMES), "quat": list("wxyz")},
                    attrs={"ship_toml": ship.toml_text, "ship_file": str(ship.file)})
    if waves:
        sea = Sea([1.5, 0.7], [2 * np.pi / 9.0, 2 * np.pi / 6.0], [np.pi, 2.3], [0.0, 1.0])
        ds = ds.merge(sea.to_dataset())
    return ds


@pytest.fixture(scope="module")
def record_still(ship):
    return _record(ship, moving=False, roll=0.0)


@pytest.fixture(scope="module")
def record_factory(ship):
    return lambda **kw: _record(ship, **kw)


def _is_hull(img):
    """Pixels of the hull's red-orange (the sea is blue, the sky pale blue-grey)."""
    r, g, b = (img[..., i].astype(int) for i in range(3))
    return (r > 90) & (r > 1.8 * g) & (r > 2.0 * b)


def _centre(mask):
    h, w = mask.shape
    return mask[h // 4: 3 * h // 4, w // 4: 3 * w // 4]


def test_hull_in_view_and_frames_change(record):
    times = [0.0, 2.5, 5.0]
    frames = list(render.render_frames(record, times, W, H, "chase"))
    assert len(frames) == 3 and frames[0].shape == (H, W, 3) and frames[0].dtype == np.uint8
    for f in frames:
        centre = _centre(_is_hull(f))
        assert centre.mean() > 0.02, "too few hull-coloured pixels in the centre of the frame"
    diff = [np.abs(frames[i + 1].astype(int) - frames[i].astype(int)).mean() for i in range(2)]
    assert min(diff) > 1.0, f"frames barely change over time (mean abs diff {diff})"


def test_sea_moves_with_the_hull_held(record_still):
    f0, f1 = render.render_frames(record_still, [0.0, 4.0], W, H, "side")
    sea = ~_is_hull(f0) & ~_is_hull(f1)
    sea[: H // 3] = False                       # below the horizon only
    change = np.abs(f1.astype(int) - f0.astype(int)).sum(axis=2)[sea]
    assert np.mean(change > 6) > 0.05, "the sea surface does not change between frames"


@pytest.mark.parametrize("roll_deg", [12.0, -12.0, 4.0])
def test_heel_shows_with_its_sign(record_factory, roll_deg):
    """Seen from astern at eye level (camera below the deck, so only the transom shows), the
    transom's top edge tilts by the roll angle: positive roll (port up, conventions.py) raises
    the left of the image (port) and lowers the right (starboard). The edge is fitted over
    ~40 pixel columns, so quantisation limits the angle to about 1 degree."""
    ds = record_factory(roll=np.radians(roll_deg), waves=False, moving=False)
    (frame,) = render.render_frames(ds, [0.0], 320, 240, "stern", elevation=-1.0)
    mask = _is_hull(frame)
    cols = np.nonzero(mask.any(axis=0))[0][5:-5]
    top_row = np.array([np.nonzero(mask[:, j])[0][0] for j in cols])
    angle = np.degrees(np.arctan(np.polyfit(cols, top_row, 1)[0]))  # rows grow downwards
    assert abs(angle - roll_deg) < 1.0


def test_heightfield_carries_the_record_sea(record, ship):
    """Rays cast down onto the height field hit the record's wave elevation. The field is
    piecewise linear on the grid: for a component a cos(k x) the interpolation error is at most
    a k^2 h^2 / 8 for node spacing h along the wave (h sqrt(2) across the triangles' diagonal)."""
    import mujoco

    sea = sea_from_record(record)
    half, n = render._sea_patch_geometry(ship, sea, 121)
    rng = render._sea_amplitude_bound(sea)
    model = render.build_visual_model(ship, half, n, rng)
    data = mujoco.MjData(model)
    surface = render.SeaSurface(sea, half, n, rng)
    t = 3.7
    cx, cy = surface.centre(13.3, -7.1)
    model.hfield_data[:] = surface.hfield_data(cx, cy, t)
    data.mocap_pos[0] = [cx, cy, 0.0]
    data.qpos[2] = 1e4                               # hull out of the way of the rays
    mujoco.mj_kinematics(model, data)
    pts = np.random.default_rng(0).uniform(-0.8 * half, 0.8 * half, (40, 2)) + [cx, cy]
    top = 100.0
    geom = np.zeros(1, np.int32)
    z = np.array([top - mujoco.mj_ray(model, data, np.array([x, y, top]), np.array([0, 0, -1.0]),
                                      None, 1, -1, geom) for x, y in pts])
    eta = sea.elevation(pts[:, 0], pts[:, 1], t)
    h = np.sqrt(2) * surface.spacing
    bound = np.sum(sea.amplitude * sea.k ** 2) * h ** 2 / 8 + 1e-6
    assert np.ptp(eta) > 1.0
    assert np.max(np.abs(z - eta)) <= bound


def test_grid_elevation_equals_the_sea():
    """The separable grid evaluation gives Sea.elevation at every node (row-major, rows along
    y), with a moving frame, short-crested directions and the ramp, to round-off."""
    from mjship.waves import Sea

    rng = np.random.default_rng(5)
    J = 40
    sea = Sea(rng.uniform(0.1, 1.0, J), rng.uniform(0.3, 1.5, J), rng.uniform(0, 2 * np.pi, J),
              rng.uniform(0, 2 * np.pi, J), depth=30.0, ramp=20.0, frame_speed=6.0)
    surface = render.SeaSurface(sea, 150.0, 31, 3.0)
    u = np.linspace(-150.0, 150.0, 31)
    X, Y = np.meshgrid(u, u)
    for t in (3.0, 47.5):
        eta = surface.elevation(12.0, -30.0, t)
        ref = sea.elevation(12.0 + X, -30.0 + Y, t).ravel()
        np.testing.assert_allclose(eta, ref, rtol=0, atol=1e-10 * np.sum(sea.amplitude))


def test_calm_water_is_flat_at_zero(record_factory, ship):
    import mujoco

    ds = record_factory(waves=False)
    assert sea_from_record(ds) is None
    half, n = render._sea_patch_geometry(ship, None, 121)
    model = render.build_visual_model(ship, half, n, 0.0)
    data = mujoco.MjData(model)
    surface = render.SeaSurface(None, half, n, 0.0)
    model.hfield_data[:] = surface.hfield_data(0.0, 0.0, 1.0)
    data.qpos[2] = 1e4
    mujoco.mj_kinematics(model, data)
    d = mujoco.mj_ray(model, data, np.array([3.0, 4.0, 10.0]), np.array([0, 0, -1.0]), None, 1,
                      -1, np.zeros(1, np.int32))
    assert abs(10.0 - d) < 1e-6 * ship.length + 1e-9


def test_pose_interpolation_matches_the_record(record):
    t = record["time"].values
    pos, quat = render.interpolate_pose(record, t[:5])
    np.testing.assert_allclose(pos, record["position"].values[:5, :3], atol=1e-12)
    np.testing.assert_allclose(np.abs(np.sum(quat * record["quaternion"].values[:5], axis=1)), 1,
                               atol=1e-12)


def test_slerp_halfway_is_half_the_rotation():
    from mjship.conventions import quat_from_euler

    q = np.array([quat_from_euler(0, 0, 0), quat_from_euler(0.8, 0, 0)])
    mid = render.slerp(q, np.array([0.0, 1.0]), np.array([0.5]))[0]
    np.testing.assert_allclose(mid, quat_from_euler(0.4, 0, 0), atol=1e-12)


def test_frame_times():
    import xarray as xr

    ds = xr.Dataset(coords={"time": np.linspace(0, 10, 101)})
    t = render.frame_times(ds, fps=10, speedup=2.0)
    np.testing.assert_allclose(t, np.arange(0, 10.0 + 1e-9, 0.2))
    with pytest.raises(InputError, match="fps"):
        render.frame_times(ds, fps=0)


def test_video_files_are_written(tmp_path, record):
    import imageio.v3 as iio

    mp4 = render.render_record(record, tmp_path / "run.mp4", width=64, height=48, fps=5,
                               speedup=2.0, progress=False)
    n = len(render.frame_times(record, 5, 2.0))
    frames = iio.imread(mp4, plugin="pyav") if _has_pyav() else np.stack(
        list(iio.imiter(mp4, plugin="FFMPEG")))
    assert frames.shape[0] == n and frames.shape[1:3] == (48, 64)
    gif = render.render_record(record, tmp_path / "run.gif", width=64, height=48, fps=5,
                               speedup=5.0, progress=False)
    g = iio.imread(gif)
    assert g.shape[0] == len(render.frame_times(record, 5, 5.0)) and g.shape[1:3] == (48, 64)


def _has_pyav():
    try:
        import av  # noqa: F401
        return True
    except ImportError:
        return False


def test_bad_input(tmp_path, record):
    with pytest.raises(InputError, match="camera"):
        next(render.render_frames(record, [0.0], W, H, "drone"))
    with pytest.raises(InputError, match="mp4 or .gif"):
        render.render_record(record, tmp_path / "run.avi", progress=False)
    with pytest.raises(InputError, match="even"):
        render.render_record(record, tmp_path / "run.mp4", width=65, progress=False)


def test_render_and_plot_commands(tmp_path, record):
    """`mjship render` and `mjship plot` on a saved record."""
    import imageio.v3 as iio

    from mjship.cli import main
    from mjship.io.records import save_record as save

    nc = save(record, tmp_path / "run.nc")
    gif = tmp_path / "run.gif"
    assert main(["render", str(nc), "--out", str(gif), "--width", "64", "--height", "48",
                 "--fps", "4", "--speedup", "5", "--camera", "side", "--quiet"]) == 0
    assert iio.imread(gif).shape[1:3] == (48, 64)
    assert main(["plot", str(nc), "--out", str(tmp_path / "plots")]) == 0
    assert {p.name for p in (tmp_path / "plots").iterdir()} >= {"motions.png", "forces.png",
                                                                "waves.png"}
    assert main(["render", str(tmp_path / "missing.nc")]) == 2


def test_overlay_only_touches_its_corner(record):
    (with_text,) = render.render_frames(record, [2.0], 320, 240, "chase")
    (plain,) = render.render_frames(record, [2.0], 320, 240, "chase", overlay=False)
    diff = np.abs(with_text.astype(int) - plain.astype(int)).sum(axis=2)
    assert diff[:60, :120].mean() > 5
    assert diff[120:, 160:].max() == 0
