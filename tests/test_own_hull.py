"""A newcomer's own hull: a CAD mesh with its origin on the waterline, a HydroDB made with
``mjship coefficients``' defaults for the time domain, and plugin parameters refused before the
slow radiation fit."""

import re

import numpy as np
import pytest

from mjship.cli import main
from mjship.errors import InputError
from mjship.ship import Ship

LOADING = '[loading]\ndraft = 1.0\nkg = 1.5\ngyradius = [1.5, 3, 3]\n'


def _box_stl(path, z_low):
    """A 10 x 4 x 3 m box mesh whose lowest point is at z = z_low."""
    import trimesh

    m = trimesh.creation.box([10, 4, 3])
    m.apply_translation([0, 0, 1.5 + z_low])
    m.export(path)
    return path


def _ship(tmp_path, hull_extra, stl="hull.stl"):
    (tmp_path / "s.toml").write_text(f'[hull]\ntype = "mesh"\nfile = "{stl}"\n{hull_extra}'
                                     + LOADING)
    return Ship.from_toml(tmp_path / "s.toml")


# ---------------------------------------------------------------------------------------------
# 1. the hull frame of a mesh
def test_waterline_origin_mesh_is_detected_and_says_what_to_set(tmp_path):
    _box_stl(tmp_path / "hull.stl", z_low=-1.0)      # CAD export: z = 0 on the waterline
    with pytest.raises(InputError) as err:
        _ship(tmp_path, "")
    msg = str(err.value)
    assert "s.toml" in msg and "hull.origin" in msg and "'keel'" in msg
    assert 'origin = "waterline"' in msg and "offset = [0.0, 0.0, 1]" in msg


@pytest.mark.parametrize("extra", ['origin = "waterline"\n', "offset = [0.0, 0.0, 1.0]\n"])
def test_waterline_origin_mesh_shifted_matches_keel_origin_mesh(tmp_path, extra):
    _box_stl(tmp_path / "hull.stl", z_low=-1.0)
    _box_stl(tmp_path / "keel.stl", z_low=0.0)
    s = _ship(tmp_path, extra)
    ref = _ship(tmp_path, "", stl="keel.stl")
    assert s.mesh.bounds[0][2] == pytest.approx(0.0, abs=1e-12)
    assert s.mass == pytest.approx(ref.mass, rel=1e-12) == pytest.approx(1025.0 * 40.0)
    assert s.draft == pytest.approx(ref.draft, abs=1e-9)
    assert s.depth == pytest.approx(3.0)


def test_origin_and_offset_combine_and_keel_origin_is_unchanged(tmp_path):
    _box_stl(tmp_path / "hull.stl", z_low=0.0)
    s = _ship(tmp_path, 'origin = "keel"\noffset = [2.0, 0.0, 0.0]\n')
    assert np.allclose(s.mesh.bounds, [[-3.0, -2.0, 0.0], [7.0, 2.0, 3.0]])
    _box_stl(tmp_path / "hull.stl", z_low=-1.0)
    s = _ship(tmp_path, 'origin = "waterline"\noffset = [0.0, 0.0, 0.5]\n')
    assert s.mesh.bounds[0][2] == pytest.approx(0.5)  # the offset applies after the shift
    with pytest.raises(InputError, match=r"hull\.offset.*set the offset's z to 1"):
        _ship(tmp_path, "offset = [0.0, 0.0, 0.5]\n")
    with pytest.raises(InputError, match=r"hull\.origin.*must be one of"):
        _ship(tmp_path, 'origin = "deck"\n')


@pytest.mark.parametrize("key, value", [("length", "10.0"), ("beam", "4.0"), ("depth", "3.0"),
                                        ("draft", "1.0"), ("resolution", "{ n_x = 5 }")])
def test_keys_of_other_hull_types_are_refused_for_a_mesh(tmp_path, key, value):
    _box_stl(tmp_path / "hull.stl", z_low=0.0)
    with pytest.raises(InputError) as err:
        _ship(tmp_path, f"{key} = {value}\n")
    msg = str(err.value)
    assert "s.toml" in msg and f"hull.{key}" in msg and "does not apply to a mesh hull" in msg


@pytest.mark.parametrize("kind, extra, key", [
    ("box", 'file = "hull.stl"', "file"), ("box", "draft = 5.0", "draft"),
    ("wigley", "draft = 5.0\ncb = 0.6", "cb"), ("box", "offset = [0.0, 0.0, 1.0]", "offset"),
    ("lewis", 'draft = 5.0\ncb = 0.6\norigin = "keel"', "origin")])
def test_keys_of_other_hull_types_are_refused_for_generated_hulls(kind, extra, key):
    text = (f'[hull]\ntype = "{kind}"\nlength = 50.0\nbeam = 8.0\ndepth = 8.0\n{extra}\n'
            '[loading]\ndraft = 4.0\nkg = 3.0\ngyradius = [3.0, 12.0, 12.0]\n')
    with pytest.raises(InputError) as err:
        Ship.from_toml_text(text, file="gen.toml")
    msg = str(err.value)
    assert "gen.toml" in msg and f"hull.{key}" in msg and f"does not apply to a {kind} hull" in msg


# ---------------------------------------------------------------------------------------------
# 2. the HydroDB frequency range
SMALL = ['[hull]\ntype = "box"\nlength = 20.0\nbeam = 4.0\ndepth = 3.0\n',
         '[loading]\ndraft = 1.5\nkg = 1.5\ngyradius = [1.5, 5.0, 5.0]\n']
FAST = ["--stations", "5", "--panels", "16"]


def _radiation(path):
    from mjship.plugins.radiation import Radiation, _CACHE

    _CACHE.clear()
    return Radiation(Ship.from_toml(path.parent / "small.toml"), {"hydrodb": str(path)})


def test_default_coefficients_range_is_accepted_by_the_radiation_plugin(tmp_path):
    from mjship.hydrodb import load_hydrodb

    (tmp_path / "small.toml").write_text("".join(SMALL))
    hdb = tmp_path / "hydro.nc"
    assert main(["coefficients", str(tmp_path / "small.toml"), *FAST, "--out", str(hdb)]) == 0
    w = load_hydrodb(hdb)["omega"].values
    assert w.size == 100 and w[0] == pytest.approx(0.102) and w[-1] == pytest.approx(10.2)
    rad = _radiation(hdb)
    assert rad.n_states > 0


def test_refused_range_gives_the_coefficients_line_that_works(tmp_path):
    (tmp_path / "small.toml").write_text("".join(SMALL))
    hdb = tmp_path / "hydro.nc"
    assert main(["coefficients", str(tmp_path / "small.toml"), *FAST, "--omega", "0.2", "2.0",
                 "28", "--out", str(hdb)]) == 0
    with pytest.raises(InputError) as err:
        _radiation(hdb)
    msg = str(err.value)
    assert "hydro.nc" in msg and "higher frequencies" in msg
    assert msg.count("field 'omega'") == 1          # the plugin does not repeat the prefix
    fix = re.search(r"mjship coefficients \S+ --out \S+ --omega (\S+) (\S+) (\d+)", msg)
    assert fix, msg
    assert main(["coefficients", str(tmp_path / "small.toml"), *FAST, "--omega", *fix.groups(),
                 "--out", str(hdb)]) == 0
    assert _radiation(hdb).n_states > 0


# ---------------------------------------------------------------------------------------------
# 3. plugin parameters refused before the slow work
@pytest.fixture
def no_slow_work(monkeypatch):
    import mjship.radiation as rad_pkg
    from mjship.plugins.radiation import _CACHE

    def slow(*a, **k):
        raise AssertionError("slow radiation work started before the parameters were checked")

    _CACHE.clear()
    monkeypatch.setattr(rad_pkg, "fit_state_space", slow)
    monkeypatch.setattr(rad_pkg, "radiation_model", slow)


@pytest.mark.parametrize("params, field", [
    ({"form": "ss"}, "form"), ({"tol": -0.1}, "tol"), ({"tol": "small"}, "tol"),
    ({"tol": 5.0}, "tol"), ({"tolerance": 0.01}, "tolerance"), ({"t_max": -3.0}, "t_max"),
    ({"t_max": "long"}, "t_max"), ({"speed": "fast"}, "speed"), ({"heading_deg": "head"},
                                                                  "heading_deg"),
    ({"dofs": ["Heave", "Jump"]}, "dofs"), ({"a_inf": "guess"}, "a_inf"),
    ({"speed_terms": "none"}, "speed_terms"),
    ({"speed": 2.0, "form": "convolution"}, "form"), ({"hydrodb": None}, "hydrodb")])
def test_bad_radiation_parameters_are_refused_before_the_fit(no_slow_work, params, field):
    from mjship.assets_path import asset_root
    from mjship.plugins.radiation import Radiation

    ship = Ship.from_toml(asset_root() / "ships" / "wigley.toml")
    p = {"hydrodb": str(asset_root() / "hydrodb" / "wigley_strip.nc"), **params}
    if p["hydrodb"] is None:
        del p["hydrodb"]
    with pytest.raises(InputError) as err:
        Radiation(ship, p)
    assert f"plugins.radiation.{field}" in str(err.value)
