"""Exact clipping and wetted-surface integrals."""
import numpy as np
import pytest

from mjship.conventions import rotation_matrix
from mjship.geometry import hulls
from mjship.geometry.clip import (Immersed, WettedSurface, clip_mesh, hydrostatic_wrench,
                                  plane_distance, pressure_wrench, surface_distance, wet_triangles)

from mjship.validate.checks_hydrostatics import polygon_below

RHO, G = 1025.0, 9.81


def _box_section_heeled(B, T, phi):
    """Independent 2-D reference: the box section (-B/2..B/2 x 0..D) clipped by the heeled
    waterline through (0, T), as a shoelace polygon area and centroid (hull frame)."""
    D = 100.0
    poly = np.array([[-B / 2, 0], [B / 2, 0], [B / 2, D], [-B / 2, D]])
    n = np.array([np.sin(phi), np.cos(phi)])    # earth up in hull (y, z): roll lifts port
    return polygon_below(poly, n, np.array([0.0, T]) @ n)


@pytest.mark.parametrize("phi", [0.0, 0.2, 0.5])
def test_immersed_box_matches_polygon_clipping(phi):
    L, B, D, T = 40.0, 10.0, 6.0, 2.5
    m = hulls.box(L, B, D, n_x=3, n_y=2, n_z=3)
    R = rotation_matrix(phi, 0.0, 0.0)
    im = Immersed((m.vertices - [0, 0, T]) @ R.T, m.faces)
    area, c = _box_section_heeled(B, T, phi)
    assert im.volume == pytest.approx(L * area, rel=1e-12)
    b_hull = im.centroid @ R + [0, 0, T]
    np.testing.assert_allclose(b_hull, [0.0, c[0], c[1]], atol=1e-12)
    if phi < np.arctan(2 * T / B):                         # bilge not emerged: full-width waterline
        assert im.waterplane_area == pytest.approx(L * B / np.cos(phi), rel=1e-12)
        assert im.i11 == pytest.approx(L * (B / np.cos(phi)) ** 3 / 12, rel=1e-12)


def test_box_wetted_area_and_waterplane_upright():
    L, B, D, T = 40.0, 10.0, 6.0, 2.5
    m = hulls.box(L, B, D, n_x=4, n_y=2, n_z=2)
    im = Immersed(m.vertices - [0, 0, T], m.faces)
    assert im.wetted_area == pytest.approx(L * B + 2 * T * (L + B), rel=1e-12)
    assert im.waterplane_area == pytest.approx(L * B, rel=1e-12)
    assert im.i22 == pytest.approx(B * L ** 3 / 12, rel=1e-12)
    np.testing.assert_allclose(im.waterplane_centroid, 0.0, atol=1e-12)


def _poses():
    return [(rotation_matrix(0.05, 0.01, 0.0), np.array([0.0, 0.0, -1.25])),
            (rotation_matrix(1.2, 0.1, 0.3), np.array([1.0, 2.0, -1.25])),
            (rotation_matrix(-0.4, -0.2, 2.0), np.array([-3.0, 0.5, 0.4]))]


@pytest.mark.parametrize("k", range(3))
def test_hydrostatic_wrench_is_archimedes(k):
    m = hulls.wigley(100.0, 10.0, 6.25, 10.0, n_x=21, n_z=6)
    R, pos = _poses()[k]
    body = m.vertices - [0.0, 0.0, 5.0]
    ve = body @ R.T + pos
    im = Immersed(ve, m.faces)
    f, mo = hydrostatic_wrench(ve, m.faces, RHO, G, pos)
    w = RHO * G * im.volume
    np.testing.assert_allclose(f, [0, 0, w], atol=1e-9 * w)
    np.testing.assert_allclose(mo, np.cross(im.centroid - pos, [0, 0, w]), atol=1e-9 * w * 100)


@pytest.mark.parametrize("k", range(3))
def test_three_wrench_paths_agree(k):
    m = hulls.wigley(100.0, 10.0, 6.25, 10.0, n_x=21, n_z=6)
    R, pos = _poses()[k]
    body = m.vertices - [0.0, 0.0, 5.0]
    ve = body @ R.T + pos
    ref = pos + [1.0, -2.0, 0.5]
    f1, m1 = hydrostatic_wrench(ve, m.faces, RHO, G, ref)
    f2, m2 = pressure_wrench(ve, m.faces, None, lambda p: -RHO * G * p[:, 2], ref)
    ws = WettedSurface(body, m.faces)
    f3, m3 = ws.hydrostatic_wrench(R, pos, RHO, G, ref)
    f4, m4 = ws.wrench(R, pos, lambda p: -RHO * G * p[:, 2], ref_point=ref)
    scale = RHO * G * 100 * 10 * 6
    for f, mo in ((f2, m2), (f3, m3), (f4, m4)):
        np.testing.assert_allclose(f, f1, atol=1e-10 * scale)
        np.testing.assert_allclose(mo, m1, atol=1e-10 * scale * 100)


def test_linear_surface_equals_plane_clip():
    """A tilted plane eta = a x + b y + c clipped as a surface equals the plane clip."""
    m = hulls.wigley(100.0, 10.0, 6.25, 10.0, n_x=21, n_z=6)
    v = m.vertices - [0, 0, 6.0]
    a, b, c = 0.02, -0.1, 0.3
    eta = lambda x, y: a * x + b * y + c      # noqa: E731
    d_surf = surface_distance(v, eta)
    normal = np.array([-a, -b, 1.0])
    d_plane = plane_distance(v, [0, 0, c], normal)
    np.testing.assert_allclose(d_surf / np.linalg.norm(normal), d_plane, atol=1e-12)
    im = Immersed(v, m.faces, point=[0, 0, c], normal=normal)
    # hydrostatic-like pressure p = rho g (eta - z) is linear, so its force is exact:
    # -int p n dS over the wet hull = rho g V * (unit normal of the plane) * |n| (closure)
    f, _ = pressure_wrench(v, m.faces, eta, lambda p: RHO * G * (eta(p[:, 0], p[:, 1]) - p[:, 2]),
                           np.zeros(3))
    np.testing.assert_allclose(f, RHO * G * im.volume * normal, rtol=1e-10, atol=1e-6)


def test_wave_surface_clip_converges():
    """Box in a cosine wave: with p = y / (B/2) (+1 on the port wall, -1 starboard, linear),
    F_y = -(wet area of both walls) = -2 int (T + A cos kx) dx exactly; the piecewise-linear
    waterline converges at second order."""
    L, B, D, T, A, k = 40.0, 10.0, 6.0, 2.5, 0.8, 2 * np.pi / 25.0
    exact = -2 * (T * L + A * 2 * np.sin(k * L / 2) / k)
    errs = []
    for n_x in (21, 41, 81):
        m = hulls.box(L, B, D, n_x=n_x, n_y=1, n_z=2)
        v = m.vertices - [0, 0, T]
        f, _ = pressure_wrench(v, m.faces, lambda x, y: A * np.cos(k * x),
                               lambda p: p[:, 1] / (B / 2), np.zeros(3))
        errs.append(abs(f[1] - exact) / abs(exact))
    assert errs[-1] < 1e-3
    assert errs[0] / errs[1] > 3.5 and errs[1] / errs[2] > 3.5


def test_wet_triangles_and_clip_mesh():
    m = hulls.box(20.0, 6.0, 4.0, n_x=5, n_y=2, n_z=4)
    v = m.vertices - [0, 0, 1.7]
    tri = wet_triangles(v, m.faces, v[:, 2])
    assert np.all(tri[:, :, 2] <= 1e-12)
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
    assert area == pytest.approx(20 * 6 + 2 * 1.7 * 26, rel=1e-12)
    wet = clip_mesh(v, m.faces, v[:, 2])
    assert wet.area == pytest.approx(area, rel=1e-12)
    assert len(wet.outline().entities) == 1               # one closed waterline
