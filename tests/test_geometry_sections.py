"""Section contours at stations (for strip theory)."""
import numpy as np
import pytest

from mjship.geometry import hulls
from mjship.geometry.hulls import _loft
from mjship.geometry.sections import section_properties, sections


def _shoelace(c):
    y, z = c[:, 0], c[:, 1]
    return 0.5 * np.sum(y * np.roll(z, -1) - np.roll(y, -1) * z)


def test_box_sections_exact_and_oriented():
    m = hulls.box(20.0, 6.0, 4.0, n_x=5, n_y=2, n_z=2)
    for cs in sections(m, [-7.5, 0.0, 5.0, 9.0], 1.5):        # 0 and 5 lie on vertex rings
        assert len(cs) == 1
        c = cs[0]
        assert _shoelace(c) == pytest.approx(6.0 * 1.5, rel=1e-12)   # positive: anticlockwise
        np.testing.assert_allclose(c[0], [-3.0, 0.0], atol=1e-12)     # starts at starboard WL
        np.testing.assert_allclose(c[-1], [3.0, 0.0], atol=1e-12)     # ends at port WL
        assert c[:, 1].min() == pytest.approx(-1.5) and c[:, 1].max() == pytest.approx(0.0)
    assert sections(m, [11.0], 1.5) == [[]]                   # outside the hull
    assert sections(m, [0.0], -1.0) == [[]]                   # waterline below the keel


def test_wigley_section_area_converges():
    """Wigley section: area 2 int y dz = (4/3) b(x) T with b the local half-beam."""
    L, B, T = 100.0, 10.0, 6.25
    x = np.array([0.0, 20.0, 40.0])
    exact = 4 / 3 * B / 2 * (1 - (2 * x / L) ** 2) * T
    errs = []
    for n in (8, 16, 32):
        m = hulls.wigley(L, B, T, 10.0, n_x=11, n_z=n)         # stations x lie on rings
        a = np.array([section_properties(cs[0])["area"] for cs in sections(m, x, T)])
        errs.append(np.abs(a / exact - 1).max())
    assert errs[-1] < 1e-3 and errs[0] / errs[1] > 3.5


def test_twin_hull_gives_two_contours_and_tunnel():
    """A catamaran prism (two demi-hulls joined by a dry cross-deck over a tunnel): one
    section loop, split into two immersed contours at a low waterline, one contour with the
    tunnel when the cross-deck is immersed."""
    ring = np.array([[-5, 0], [-3, 0], [-3, 3], [3, 3], [3, 0], [5, 0], [5, 5], [-5, 5]], float)
    x = np.linspace(-10.0, 10.0, 4)
    m = _loft(x, np.repeat(ring[None], 4, axis=0))
    cs = sections(m, [0.0, 5.0], 2.0)
    for st in cs:
        assert len(st) == 2
        assert st[0][:, 0].max() < 0 < st[1][:, 0].min()     # starboard hull first
        for c in st:
            assert _shoelace(c) == pytest.approx(4.0, rel=1e-12)
    (one,), = sections(m, [0.0], 4.0)
    assert _shoelace(one) == pytest.approx(10 * 4 - 6 * 3, rel=1e-12)   # minus the tunnel


def test_separate_demi_hulls_and_submerged_part():
    w = hulls.wigley(50.0, 4.0, 2.0, 4.0, n_x=11, n_z=6)
    port = w.copy()
    port.apply_translation([0, 6.0, 0])
    star = w.copy()
    star.apply_translation([0, -6.0, 0])
    cat = port + star
    (st,) = sections(cat, [0.0], 2.0)
    assert len(st) == 2
    np.testing.assert_allclose([c[:, 0].mean() for c in st], [-6.0, 6.0], atol=0.5)
    # the waterline above the whole hull: each section a closed, fully submerged loop
    (sub,) = sections(w, [0.0], 5.0)
    assert len(sub) == 1 and sub[0][:, 1].max() == pytest.approx(-1.0)
    assert _shoelace(sub[0]) > 0
