"""The frigate pair, the Ikeda plugin's velocity forms and the two commands."""
import numpy as np
import pytest

from mjship.assets_path import asset
from mjship.ship import Ship


@pytest.fixture(scope="module")
def pair():
    return [Ship.from_toml(asset(f"ships/frigate_{h}.toml")) for h in ("tumblehome", "flared")]


def test_same_underwater_hull_different_topsides(pair):
    from mjship.hydrostatics import gz_curve, stiffness_matrix
    th, fl = pair
    assert th.mesh.is_watertight and fl.mesh.is_watertight
    assert th.mass == pytest.approx(fl.mass, rel=1e-9)
    assert th.draft == pytest.approx(fl.draft, abs=1e-6)
    np.testing.assert_allclose(stiffness_matrix(th)[3, 3], stiffness_matrix(fl)[3, 3], rtol=1e-6)
    heels = np.radians([5.0, 30.0])
    g_th = gz_curve(th.mesh, th.mass, th.cog, heels, rho=th.rho).gz
    g_fl = gz_curve(fl.mesh, fl.mass, fl.cog, heels, rho=fl.rho).gz
    # the same GM (above); as soon as the tilted topsides immerse the arms part ways
    assert np.all(g_th < g_fl) and g_th[1] < 0.7 * g_fl[1]


def test_keels_on_frigate_and_ikeda_forms(pair):
    from mjship.rolldamping.bilge_keel import keel_geometry
    from mjship.rolldamping.hull import keel_strips, strips_from_ship
    from mjship.rolldamping.ikeda import ikeda
    from mjship.plugins.roll_damping import PLUGIN
    th = pair[0]
    g = keel_geometry(th)
    assert g.total_length == pytest.approx(2 * 102.67, rel=0.01)
    assert np.all(g.root[:, 2] < th.draft)
    hull = strips_from_ship(th)
    assert hull.cb == pytest.approx(0.53, abs=0.02) and hull.length == pytest.approx(154.0, rel=0.01)
    w = 0.45
    p = PLUGIN(th, {"mode": "ikeda", "omega": w})
    phi = np.radians(12.0)
    r = ikeda(hull, w, phi, 0.0, 0.0, keel_strips(th), rho=th.rho)
    beq = p.b1 + 8 / (3 * np.pi) * w * phi * p.b2
    # exact for all parts but the hull-pressure term, which the B1 + B2 fit approximates
    assert beq == pytest.approx(float(r.viscous), rel=0.02)
    assert p.forms["eddy"][0] == pytest.approx(0.0, abs=1e-6 * abs(p.forms["eddy"][1]))


def test_commands(tmp_path, capsys):
    from mjship.cli import main
    from mjship.rolldamping.decay import synthetic_decay
    assert main(["rolldamping", str(asset("ships/frigate_flared.toml")), "--omega", "0.45",
                 "--amplitudes", "5", "10", "--plot", str(tmp_path / "c.png")]) == 0
    out = capsys.readouterr().out
    assert "bk_normal" in out and (tmp_path / "c.png").exists()
    t, phi = synthetic_decay(0.02, 0.1, 0.6, 0.3, 150.0)
    csv = tmp_path / "d.csv"
    np.savetxt(csv, np.column_stack([t, phi]), delimiter=",", header="time,roll", comments="")
    assert main(["decay", str(csv), "--plot", str(tmp_path / "d.png")]) == 0
    assert "b2 [1/rad]" in capsys.readouterr().out and (tmp_path / "d.png").exists()
    assert main(["decay", str(tmp_path / "missing.csv")]) == 2
