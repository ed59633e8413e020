"""What the default video looks like, as behaviour rather than exact pixels: the visual model
has a deck and a superstructure sized from the ship (none on a box pontoon, none in the physics
model), the chase camera keeps a 3 m pontoon and a 100 m hull in the frame at a reasonable size,
and waves show as luminance variation across the sea that calm water does not have."""
import numpy as np
import pytest

render = pytest.importorskip("mjship.render")

from mjship.assets_path import asset  # noqa: E402
from mjship.ship import Ship  # noqa: E402

W, H = 320, 240


def _ship(name):
    return Ship.from_toml(asset(f"ships/{name}.toml"))


@pytest.fixture(scope="module")
def wigley():
    return _ship("wigley")


@pytest.fixture(scope="module")
def pontoon():
    return _ship("dyning_pontoon")


def _record(ship, waves=True, duration=2.0):
    """A record with the ship still at its equilibrium, in a two-component sea (8 s and 5.5 s,
    1.2 m and 0.5 m, scaled to the ship) or calm water."""
    import xarray as xr

    from mjship.conventions import DOF_NAMES, quat_from_euler
    from mjship.waves import Sea

    t = np.arange(0.0, duration + 1e-9, 0.1)
    disp = np.zeros((t.size, 6))
    pos = disp.copy()
    pos[:, 2] += ship.z_equilibrium
    q = quat_from_euler(pos[:, 3], pos[:, 4], pos[:, 5]).T
    ds = xr.Dataset({"position": (("time", "dof"), pos), "displacement": (("time", "dof"), disp),
                     "quaternion": (("time", "quat"), q)},
                    coords={"time": t, "dof": list(DOF_NAMES), "quat": list("wxyz")},
                    attrs={"ship_toml": ship.toml_text, "ship_file": str(ship.file)})
    if waves:
        s = ship.length / 100.0                       # Froude-scaled to the ship
        k = 2 * np.pi / (9.81 * np.array([8.0, 5.5]) ** 2 / (2 * np.pi)) / s
        sea = Sea([1.2 * s, 0.5 * s], np.sqrt(9.81 * k), [np.pi, 2.6], [0.0, 1.3])
        ds = ds.merge(sea.to_dataset())
    return ds


def _frames(ds, camera="chase"):
    """(frame, hull mask) of the record's first frame: the mask is where the frame changes
    when every geom of the hull body (hull, deck, superstructure) is hidden."""
    import mujoco

    from mjship.render.context import _Offscreen
    from mjship.render.video import VideoOptions, _Scene

    opts = VideoOptions(width=W, height=H, camera=camera, overlay=False)
    scene = _Scene(ds, [0.5], None, None, opts)
    screen = _Offscreen(scene.model, W, H, max_extra_geoms=4000)
    try:
        scene.pose(0, 0.5, screen)
        scene.aim(0, screen.cam, opts)
        full = scene.render(0, screen)
        model = scene.model
        hull = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "hull")
        model.geom_group[model.geom_bodyid == hull] = 5      # the hidden group
        bare = scene.render(0, screen)
    finally:
        screen.close()
    mask = np.abs(full.astype(int) - bare.astype(int)).max(axis=2) > 12
    return full, mask


def _geom_names(model):
    import mujoco

    return {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(model.ngeom)}


def test_superstructure_geoms_in_the_visual_model_only(wigley):
    import mujoco

    from mjship.sim.builder import HULL, build_spec

    half, n = render._sea_patch_geometry(wigley, None, 41)
    model = render.build_visual_model(wigley, half, n, 0.0)
    names = _geom_names(model)
    assert {"hull_topside", "hull_bottom", "hull_deck", *render.visual.SUPERSTRUCTURE} <= names
    hull = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, HULL)
    for name in render.visual.SUPERSTRUCTURE:
        g = model.geom(name)
        assert g.bodyid[0] == hull and g.contype[0] == 0 and g.conaffinity[0] == 0
    # the physics model is untouched: no deck, no superstructure, same hull mass
    phys = build_spec(wigley).compile()
    assert not ({"hull_deck", *render.visual.SUPERSTRUCTURE} & _geom_names(phys))
    assert np.isclose(model.body_mass[hull], phys.body_mass[hull])
    # sized from the ship: on the deck (hull frame z = D, the body frame's origin at G),
    # aft of midships, inside the beam, a few per cent of L high
    house = model.geom("deckhouse")
    x, y, z = house.pos + wigley.cog
    hx, hy, hz = house.size
    assert np.isclose(z - hz, wigley.depth, atol=1e-6)
    assert -0.5 * wigley.length < x - hx and x + hx < 0.0
    assert hy < 0.5 * wigley.beam and 0.02 * wigley.length < 2 * hz < 0.1 * wigley.length
    assert model.geom("funnel").pos[2] > house.pos[2] and model.geom("mast").pos[2] > z + hz


def test_no_superstructure_on_a_box_pontoon(pontoon):
    half, n = render._sea_patch_geometry(pontoon, None, 41)
    names = _geom_names(render.build_visual_model(pontoon, half, n, 0.0))
    assert "hull_deck" in names and not (set(render.visual.SUPERSTRUCTURE) & names)


@pytest.mark.parametrize("name", ["dyning_pontoon", "wigley"])
def test_hull_in_frame_at_a_reasonable_size(name):
    """The chase camera's view of the hull (deck and superstructure included) covers a fair
    part of the frame and stays clear of its edges: the 3 m pontoon is not cropped."""
    ship = _ship(name)
    _, mask = _frames(_record(ship))
    frac = mask.mean()
    assert 0.03 < frac < 0.5, f"hull covers {frac:.1%} of the frame"
    rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    m = 3
    assert rows[0] >= m and rows[-1] < H - m and cols[0] >= m and cols[-1] < W - m, \
        "the hull touches the frame's edge"
    assert cols[-1] - cols[0] > 0.25 * W


def _sea_texture(frame, mask):
    """Luminance variation across the sea below the horizon: the spread of luminance about each
    row's median (fog and haze change with the row, not along it), hull pixels left out."""
    lum = frame.astype(float) @ np.array([0.299, 0.587, 0.114])
    rows = range(int(0.45 * H), H)
    dev = []
    for r in rows:
        sea = ~mask[r]
        dev.append(np.abs(lum[r, sea] - np.median(lum[r, sea])))
    return float(np.mean(np.concatenate(dev)))


def test_waves_show_as_luminance_variation(wigley):
    f_wave, m_wave = _frames(_record(wigley, waves=True))
    f_calm, m_calm = _frames(_record(wigley, waves=False))
    wave, calm = _sea_texture(f_wave, m_wave), _sea_texture(f_calm, m_calm)
    assert wave > 3.5 and wave > 3.0 * calm, (wave, calm)   # 2.7 with the former lighting
