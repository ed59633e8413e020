"""Ship files: parsing, mass properties from draft or displacement, clear errors."""
import numpy as np
import pytest

from mjship.assets_path import asset
from mjship.errors import InputError, MeshError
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
{loading}
kg = 5.0
gyradius = [6.0, 25.0, 25.0]
"""


def box(loading="draft = 6.0"):
    return Ship.from_toml_text(BOX.format(loading=loading), file="box.toml")


def test_box_from_draft_and_from_displacement_agree():
    a = box()
    assert a.mass == pytest.approx(1025.0 * 100 * 16 * 6, rel=1e-12)
    b = box(f"displacement = {a.mass}")
    assert b.draft == pytest.approx(6.0, abs=1e-3)   # the 1 mm
    assert a.draft == pytest.approx(6.0, abs=1e-9)
    np.testing.assert_allclose(a.gyradius, [6.0, 25.0, 25.0])
    assert a.z_equilibrium == pytest.approx(-1.0)


def test_packaged_box_barge():
    s = Ship.from_toml(asset("ships/box_barge.toml"))
    assert s.draft == pytest.approx(6.0, abs=1e-9) and s.kg == 5.0


@pytest.mark.parametrize("text, field", [
    (BOX.format(loading="draft = 6.0").replace('type = "box"', 'type = "box"\ncolour = 3'),
     "hull.colour"),
    (BOX.format(loading="draft = 6.0").replace("beam = 16.0", "beam = -16.0"), "hull.beam"),
    (BOX.format(loading="draft = 6.0").replace("beam = 16.0", "beam = nan"), "hull.beam"),
    (BOX.format(loading="draft = 12.0"), "loading.draft"),
    (BOX.format(loading="displacement = 2e7"), "loading.displacement"),
    (BOX.format(loading="draft = 6.0").replace("[6.0, 25.0, 25.0]", "[6.0, 2.0, 25.0]"),
     "loading.gyradius"),
    (BOX.format(loading="draft = 6.0").replace("[6.0, 25.0, 25.0]", "[6.0, 25.0, 500.0]"),
     "loading.gyradius"),
    (BOX.format(loading="draft = 6.0").replace("[6.0, 25.0, 25.0]", "[6.0, -25.0, 25.0]"),
     "loading.gyradius"),
    (BOX.format(loading="draft = 6.0\ndisplacement = 1e6"), "loading.draft"),
])
def test_bad_ship_files_name_the_field(text, field):
    with pytest.raises(InputError) as err:
        Ship.from_toml_text(text, file="bad.toml")
    assert "bad.toml" in str(err.value) and field in str(err.value)


def test_sinking_ship_message_says_so():
    with pytest.raises(InputError, match="sinks"):
        box("displacement = 2e7")


def test_open_mesh_is_rejected(tmp_path):
    import trimesh

    m = trimesh.creation.box([10, 4, 3])
    m.apply_translation([0, 0, 1.5])
    m.update_faces(np.arange(len(m.faces)) != 0)
    m.export(tmp_path / "open.stl")
    text = f'[hull]\ntype = "mesh"\nfile = "open.stl"\n[loading]\ndraft = 1.0\nkg = 1.5\n' \
           f'gyradius = [1.5, 3, 3]\n'
    (tmp_path / "s.toml").write_text(text)
    with pytest.raises(MeshError, match="open"):
        Ship.from_toml(tmp_path / "s.toml")


def test_mesh_ship_matches_generated_box(tmp_path):
    import trimesh

    m = trimesh.creation.box([10, 4, 3])
    m.apply_translation([0, 0, 1.5])
    m.export(tmp_path / "box.stl")
    (tmp_path / "s.toml").write_text('[hull]\ntype = "mesh"\nfile = "box.stl"\n[loading]\n'
                                     'draft = 1.0\nkg = 1.5\ngyradius = [1.5, 3, 3]\n')
    s = Ship.from_toml(tmp_path / "s.toml")
    assert s.mass == pytest.approx(1025.0 * 10 * 4 * 1.0, rel=1e-9)
    assert s.length == pytest.approx(10.0) and s.beam == pytest.approx(4.0)
