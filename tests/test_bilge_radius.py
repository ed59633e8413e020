"""A bilge radius given in the ship file reaches Ikeda's eddy and bilge-keel damping."""
import numpy as np
import pytest

from mjship.assets_path import asset_root
from mjship.errors import InputError
from mjship.rolldamping import ikeda as ik
from mjship.rolldamping.hull import keel_strips, strips_from_ship
from mjship.ship import Ship

FRIGATE = asset_root() / "ships" / "frigate_flared.toml"


def _ship(extra=""):
    text = FRIGATE.read_text().replace("[hull]\n", f"[hull]\n{extra}", 1)
    return Ship.from_toml_text(text, file=str(FRIGATE), base_dir=FRIGATE.parent)


def test_given_bilge_radius_reaches_the_strips_and_the_components():
    base = _ship()
    assert base.bilge_radius is None and strips_from_ship(base).bilge_radius_s is None
    omega, phi = np.array([0.5]), np.array([np.radians(10.0)])
    ref = ik.ikeda(strips_from_ship(base), omega, phi, keels=keel_strips(base))
    results = []
    for rb in (0.5, 1.0, 2.0, 3.0):
        ship = _ship(f"bilge_radius = {rb}\n")
        strips = strips_from_ship(ship)
        assert ship.bilge_radius == rb
        np.testing.assert_allclose(strips.bilge_radius_s,
                                   np.minimum(rb, np.minimum(strips.beam_s / 2, strips.draft_s)))
        results.append(ik.ikeda(strips, omega, phi, keels=keel_strips(ship)))
    # Ikeda's eddy coefficient and the keels' hull-pressure term fall as the bilge rounds (the
    # (1 - f1 R_b/d) factors; m1 = R_b/d in the pressure lengths): a sharper bilge damps more.
    # Friction and the keels' normal force do not depend on the radius.
    eddy = [r.eddy[0] for r in results]
    hull = [r.bk_hull[0] for r in results]
    assert all(a > b for a, b in zip(eddy, eddy[1:]))
    assert all(a > b for a, b in zip(hull, hull[1:]))
    for r in results:
        assert r.friction[0] == ref.friction[0] and r.bk_normal[0] == ref.bk_normal[0]
    # the frigate's estimated midship radius (its draft) rounds more than 3 m: less damping
    assert ref.eddy[0] < eddy[-1] and ref.bk_hull[0] < hull[-1]


def test_eddy_coefficient_with_the_estimated_radius_is_the_default():
    b, d, s = 0.28, 0.112, 0.95
    rb = ik.bilge_radius(b, d, ik.lewis_sigma(b, d, s))
    assert ik.eddy_coefficient(b, d, s, 0.0, rb) == ik.eddy_coefficient(b, d, s, 0.0)


@pytest.mark.parametrize("value", [-1.0, 0.0, "1.5", float("nan")])
def test_bad_bilge_radius_is_refused(value):
    v = f'"{value}"' if isinstance(value, str) else ("nan" if value != value else value)
    with pytest.raises(InputError, match="bilge_radius"):
        _ship(f"bilge_radius = {v}\n")
