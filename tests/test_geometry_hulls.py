"""Hull generators and mesh checks."""
import numpy as np
import pytest
import trimesh

from mjship.errors import InputError, MeshError
from mjship.geometry import hulls
from mjship.geometry.mesh import check_mesh, load_mesh


@pytest.mark.parametrize("make", [
    lambda: hulls.box(20.0, 6.0, 4.0),
    lambda: hulls.box(20.0, 6.0, 4.0, n_x=9, n_y=3, n_z=4),
    lambda: hulls.wigley(100.0, 10.0, 6.25, 10.0),
    lambda: hulls.lewis_hull(100.0, 16.0, 6.0, 10.0, cb=0.6),
])
def test_generated_hulls_are_closed_outward_in_hull_frame(make):
    m = make()
    check_mesh(m, "gen")
    assert m.is_watertight and m.is_winding_consistent and m.volume > 0
    lo, hi = m.bounds
    assert lo[2] == pytest.approx(0.0, abs=1e-12)           # keel on the baseline
    assert lo[0] == pytest.approx(-hi[0]) and lo[1] == pytest.approx(-hi[1])   # midships, symmetric


def test_box_volume_and_face_count_control():
    m = hulls.box(20.0, 6.0, 4.0, n_x=11, n_y=2, n_z=3)
    assert m.volume == pytest.approx(20 * 6 * 4, rel=1e-13)
    assert len(m.faces) > len(hulls.box(20.0, 6.0, 4.0).faces)


def test_wigley_design_waterline_shape():
    L, B, T, D = 100.0, 10.0, 6.25, 10.0
    m = hulls.wigley(L, B, T, D, n_x=21, n_z=6)
    v = m.vertices
    below = v[:, 2] <= T + 1e-12
    x, y, z = v[below].T
    expect = B / 2 * (1 - (2 * x / L) ** 2) * (1 - ((z - T) / T) ** 2)
    np.testing.assert_allclose(np.abs(y), expect, atol=1e-12)
    side = (v[:, 2] > T + 1e-12) & (v[:, 2] < D - 1e-12)      # wall-sided topside
    assert side.sum() > 0
    x, y = v[side, 0], v[side, 1]
    np.testing.assert_allclose(np.abs(y), B / 2 * (1 - (2 * x / L) ** 2), atol=1e-12)


def test_wigley_about_2000_faces():
    m = hulls.wigley(100.0, 10.0, 6.25, 10.0, n_x=41, n_z=8, n_above=2, n_deck=2)
    assert 1500 < len(m.faces) < 2500


def test_generator_bad_input():
    with pytest.raises(InputError, match="length"):
        hulls.box(-1.0, 2.0, 3.0)
    with pytest.raises(InputError, match="depth"):
        hulls.wigley(100.0, 10.0, 6.0, 5.0)
    with pytest.raises(InputError, match="cb"):
        hulls.lewis_hull(100.0, 16.0, 6.0, 10.0, cb=0.99, cm=0.98)


def test_open_mesh_reports_open_edges():
    m = hulls.box(10.0, 4.0, 3.0)
    opened = trimesh.Trimesh(m.vertices, m.faces[:-1], process=False)
    with pytest.raises(MeshError, match=r"2 open edges|3 open edges"):
        check_mesh(opened, "hull")


def test_inverted_mesh_reports_inward_normals():
    m = hulls.box(10.0, 4.0, 3.0)
    inverted = trimesh.Trimesh(m.vertices, m.faces[:, ::-1], process=False)
    with pytest.raises(MeshError, match="inward"):
        check_mesh(inverted, "hull")


def test_inconsistent_winding_reported():
    m = hulls.box(10.0, 4.0, 3.0, n_x=3)
    f = m.faces.copy()
    f[0] = f[0, ::-1]
    with pytest.raises(MeshError, match="inconsistent normals"):
        check_mesh(trimesh.Trimesh(m.vertices, f, process=False), "hull")


def test_degenerate_faces_reported():
    m = hulls.box(10.0, 4.0, 3.0)
    f = np.vstack([m.faces, [[0, 0, 1]]])
    with pytest.raises(MeshError, match="degenerate"):
        check_mesh(trimesh.Trimesh(m.vertices, f, process=False), "hull")


def test_units_millimetres_reported(tmp_path):
    m = hulls.box(10.0, 4.0, 3.0)
    big = trimesh.Trimesh(m.vertices * 1000, m.faces, process=False)
    with pytest.raises(MeshError, match="millimetres"):
        check_mesh(big, "hull")
    path = tmp_path / "hull_mm.stl"
    big.export(path)
    loaded = load_mesh(path, scale=0.001)
    check_mesh(loaded, "hull")
    assert loaded.volume == pytest.approx(120.0, rel=1e-9)


def test_load_mesh_formats(tmp_path):
    m = hulls.wigley(50.0, 5.0, 3.0, 5.0, n_x=11, n_z=4)
    for ext in ("stl", "obj", "ply"):
        path = tmp_path / f"hull.{ext}"
        m.export(path)
        loaded = check_mesh(load_mesh(path), ext)
        assert loaded.volume == pytest.approx(m.volume, rel=1e-6)
    with pytest.raises(InputError, match="format"):
        load_mesh(tmp_path / "hull.xyz")


@pytest.mark.parametrize("cb", [0.55, 0.75])
def test_lewis_hull_form_coefficients(cb):
    """The Lewis-section hull reproduces its block and waterplane coefficients (up to the
    piecewise-linear mesh and the flattened bilge bulge) and a Lewis midship section."""
    from mjship import hydrostatics as hs
    from mjship.geometry.sections import section_properties, sections
    from mjship.strip.lewis import lewis_contour
    L, B, T, D, cm = 100.0, 16.0, 6.0, 10.0, 0.98
    m = hulls.lewis_hull(L, B, T, D, cb, cm=cm, n_x=81, n_z=24)
    r = hs.hydrostatics(m, T)
    assert r.volume / (L * B * T) == pytest.approx(cb, rel=5e-3)
    assert r.waterplane_area / (L * B) == pytest.approx((1 + 2 * cb) / 3, rel=5e-3)
    (mid,), = sections(m, [0.0], T)
    assert section_properties(mid)["area"] == pytest.approx(cm * B * T, rel=1e-2)
    y, z = lewis_contour(B, T, cm, n=49)
    half = (y > 0) & (z > -T + 0.1)                         # port half, above the flattened bulge
    port = mid[(mid[:, 0] > 1e-9) & (mid[:, 1] > -T + 0.05)]  # bilge -> port waterline, z rising
    assert np.all(np.diff(port[:, 1]) > 0)
    np.testing.assert_allclose(np.interp(z[half], port[:, 1], port[:, 0]), y[half], atol=2e-2)
