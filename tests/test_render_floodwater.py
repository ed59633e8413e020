"""Floodwater drawing: the water surface drawn in each compartment encloses exactly the water
volume at the level the flooding geometry gives, and the triangle primitives reproduce it."""
import numpy as np
import pytest

from mjship.conventions import rotation_matrix

render = pytest.importorskip("mjship.render")
compartments = pytest.importorskip("mjship.flooding.compartments")


def _enclosed_volume(tri):
    """Divergence theorem over a closed, outward-wound triangle soup."""
    return np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0


@pytest.fixture(scope="module")
def cset():
    C = compartments.Compartment
    wing = C.from_boxes("wing", [((-0.5, 0.65, 0.0), (0.5, 1.05, 1.25))], permeability=0.9)
    ell = C.from_boxes("ell", [((-2.0, -1.0, 0.0), (-1.0, 1.0, 0.5)),
                               ((-2.0, -1.0, 0.5), (-1.5, 1.0, 1.2))])
    return compartments.CompartmentSet([wing, ell])


@pytest.mark.parametrize("heel_deg,trim_deg", [(0.0, 0.0), (20.0, 3.0), (-35.0, -5.0)])
def test_drawn_water_encloses_the_water_volume(cset, heel_deg, trim_deg):
    R = rotation_matrix(np.radians(heel_deg), np.radians(trim_deg), 0.3)
    n = R[2]                                        # earth up in the hull frame
    vw = np.array([0.2, 0.9])                       # m^3 of water (the wing tank is mu = 0.9)
    d = cset.level(n, vw)[0]
    for i in range(cset.n):
        sub = compartments.CompartmentSet([cset.items[i]])
        tri = render.water_triangles(sub, n, d[i:i + 1])
        assert _enclosed_volume(tri) == pytest.approx(vw[i] / cset.mu[i], rel=1e-9)
        assert np.all(tri.reshape(-1, 3) @ n <= d[i] + 1e-9)   # nothing above the free surface


def test_empty_compartment_draws_nothing(cset):
    n = np.array([0.0, 0.0, 1.0])
    d = cset.level(n, np.zeros(2))[0] - 1e-6
    assert render.water_triangles(cset, n, d).shape == (0, 3, 3)


def test_triangle_primitives_cover_each_triangle():
    """Each triangle becomes two right triangles at the foot of its altitude: same plane,
    same total area, corners among the triangle's corners and the foot."""
    rng = np.random.default_rng(1)
    tri = rng.normal(size=(30, 3, 3))
    geoms = render.triangle_geoms(tri, (0, 0, 1, 0.5))
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    drawn = sum(0.5 * g[1][0] * g[1][1] for g in geoms)
    assert drawn == pytest.approx(area.sum(), rel=1e-12)
    corners = []
    for _, size, pos, mat, _ in geoms:
        mat = np.asarray(mat)
        np.testing.assert_allclose(mat.T @ mat, np.eye(3), atol=1e-12)   # a rotation
        corners += [pos, pos + size[0] * mat[:, 0], pos + size[1] * mat[:, 1]]
    corners = np.array(corners)
    # every drawn corner lies in the plane of one of the input triangles
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    off = np.abs(np.einsum("pk,tk->pt", corners, normals) - np.einsum("tk,tk->t", tri[:, 0],
                                                                      normals))
    assert np.all(off.min(axis=1) < 1e-9)


def _green(img):
    """Floodwater pixels (WATER_RGBA is bright green; hull, sea and sky have less green)."""
    r, g, b = (img[..., i].astype(int) for i in range(3))
    return (g > r + 40) & (g > b + 10)


def test_flooding_run_shows_its_water(tmp_path):
    """A real 3 s run of the DYNING pontoon asset (damage orifice open at t = 0): no water drawn
    at the start, water drawn once the starboard wing tank fills, more of it later on."""
    from mjship.assets_path import asset
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate

    path = asset("scenarios/pontoon_flooding.toml")
    sc = Scenario.from_toml_text(path.read_text(), file=str(path), base_dir=path.parent)
    sc = sc.replace(duration=3.0)
    ds, _ = simulate(sc)
    v = ds["out_flooding_wing_sb_volume"].values
    assert v[0] == 0 and v[-1] > 0.02
    frames = list(render.render_frames(ds, [0.0, 1.0, 3.0], 160, 120, "stern"))
    green = [int(_green(f).sum()) for f in frames]
    assert green[0] == 0
    assert 0 < green[1] < green[2]
    mp4 = render.render_record(ds, tmp_path / "flood.mp4", width=96, height=72, fps=4,
                               progress=False)
    assert mp4.stat().st_size > 1000
