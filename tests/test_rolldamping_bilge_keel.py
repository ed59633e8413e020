"""Bilge-keel geometry, exact submerged length, W_block and the blocking plugin."""
import numpy as np
import pytest

from mjship.conventions import rotation_matrix
from mjship.errors import InputError
from mjship.rolldamping import bilge_keel as bk
from mjship.ship import Ship

BOX = """
[ship]
name = "box"
[hull]
type = "box"
length = 100.0
beam = 16.0
depth = 10.0
[loading]
draft = 6.0
kg = 5.0
gyradius = [6.0, 25.0, 25.0]
"""


def ship_with(keel_toml):
    return Ship.from_toml_text(BOX + keel_toml)


KEEL = """
[[appendages.bilge_keels]]
x_start = -25.0
x_end = 25.0
span = 0.5
root = [[-25.0, 8.0, 1.0], [25.0, 8.0, 1.0]]
segments = 10
"""


def test_geometry_on_box_side():
    s = ship_with(KEEL)
    g = bk.keel_geometry(s)
    assert g.total_length == pytest.approx(100.0)           # two keels of 50 m
    port = g.root[:, 1] > 0
    np.testing.assert_allclose(g.span_dir[port], [[0, 1, 0]] * port.sum(), atol=1e-12)
    np.testing.assert_allclose(g.mid[port][:, 1], 8.25)     # mid-span line half a span out


def test_half_out_of_water_gives_half_length():
    """Pitch the ship about G and lift it so the keels' mid-span line crosses the calm surface
    exactly at midships: half of each keel is out of the water."""
    s = ship_with(KEEL)
    g = bk.keel_geometry(s)
    p = 0.05
    R = rotation_matrix(0.0, p, 0.0)
    zb = 1.0 - s.cog[2]                                      # mid-span line, body frame z
    pos = np.array([0.0, 0.0, -zb * np.cos(p)])              # its x = 0 point at earth z = 0
    L = bk.submerged_length(g, s.cog, pos, R)
    assert L.sum() == pytest.approx(0.5 * g.total_length, rel=1e-12)
    assert bk.submerged_length(g, s.cog, pos + [0, 0, -10.0], R).sum() == pytest.approx(g.total_length)
    assert bk.submerged_length(g, s.cog, pos + [0, 0, 10.0], R).sum() == 0.0
    # a wave surface: a crest that lifts the surface everywhere by 10 m submerges the keels
    L2 = bk.submerged_length(g, s.cog, pos + [0, 0, 5.0], R, eta_fn=lambda x, y, t: 10.0 + 0 * x)
    assert L2.sum() == pytest.approx(g.total_length)


def test_automatic_root_on_bilge():
    s = ship_with("""
[[appendages.bilge_keels]]
x_start = -20.0
x_end = 20.0
span = 0.6
angle_deg = 20.0
""")
    g = bk.keel_geometry(s)
    # ray from (0, 6) down at 20 deg meets the side y = 8 at z = 6 - 8 tan 20
    port = g.root[:, 1] > 0
    np.testing.assert_allclose(g.root[port][:, 2], 6.0 - 8.0 * np.tan(np.radians(20.0)), atol=1e-9)
    np.testing.assert_allclose(g.root[port][:, 1], 8.0, atol=1e-9)


@pytest.mark.parametrize("bad,match", [
    ("span = -0.5\nx_start = -10.0\nx_end = 10.0", "span"),
    ("span = 0.5\nroot = [[-10.0, 9.0, 1.0], [10.0, 9.0, 1.0]]", "off the hull"),
    ("span = 0.5\nroot = [[-10.0, 6.0, 1.0], [10.0, 6.0, 1.0]]", "off the hull"),
    ("span = 0.5\nx_start = -60.0\nx_end = 10.0", "length"),
    ("span = 0.5\nx_start = 10.0\nx_end = -10.0", "x_end"),
    ("span = 0.5\nx_start = -10.0\nx_end = 10.0\nside = \"middle\"", "side"),
])
def test_bad_keels(bad, match):
    s = ship_with("\n[[appendages.bilge_keels]]\n" + bad + "\n")
    with pytest.raises(InputError, match=match):
        bk.keel_geometry(s)


def test_w_block_series():
    c = bk.block_coefficients(3)
    assert c.sum() == pytest.approx(1.0)                     # normalisation, eq. 23
    x = 0.4
    assert bk.w_block(1.0, x) == pytest.approx(0.25 * (x + x ** 3 + x ** 5 + x ** 7))
    assert bk.w_block(0.0, 2.0) == 0.0
    assert bk.weighted_frequency([1.0, 3.0], [0.4, 0.8]) == pytest.approx(0.7)
    with pytest.raises(InputError):
        bk.weighted_frequency([0.0], [0.5])
    with pytest.raises(InputError):
        bk.w_block(-0.1, 1.0)


def _state(s, roll_rate, roll=0.0):
    from mjship.sim.plugin import ShipState
    R = rotation_matrix(roll, 0, 0)
    om = np.array([roll_rate, 0, 0])
    pos = np.array([0, 0, s.cog[2] - s.draft])
    return ShipState(0.0, pos, R, np.array([roll, 0, 0]), np.zeros(3), om, R @ om,
                     np.zeros(6), np.zeros(6), np.zeros(6))


@pytest.mark.parametrize("pressure", ["stagnation", "total"])
def test_blocking_moment_opposes_roll(pressure):
    from mjship.plugins.bilge_keel_blocking import PLUGIN
    s = ship_with(KEEL.replace("root = [[-25.0, 8.0, 1.0], [25.0, 8.0, 1.0]]", "angle_deg = 35.0"))
    p = PLUGIN(s, {"pressure": pressure, "theta_m_deg": 10.0, "omega": 0.5})
    p.setup(type("Sim", (), {"sea": None})())
    for rate in (0.05, -0.05):
        f = p.force(0.0, _state(s, rate), np.zeros(0))
        assert f[3] * rate < 0
    if pressure == "stagnation":   # quadratic in roll rate
        m1 = p.force(0.0, _state(s, 0.05), np.zeros(0))[3]
        m2 = p.force(0.0, _state(s, 0.10), np.zeros(0))[3]
        assert m2 / m1 == pytest.approx(4.0, rel=1e-9)
    with pytest.raises(InputError, match="pressure"):
        PLUGIN(s, {"pressure": "hydro"})
