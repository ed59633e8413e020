"""Naval architects' hull formats: offset tables (inline and CSV), Lewis sections per station,
Journee's modified Wigley forms, and frequency lists for `mjship rao` / `mjship coefficients`."""
import numpy as np
import pytest

from mjship import hydrostatics as hs
from mjship.assets_path import asset_root
from mjship.cli import main
from mjship.errors import InputError
from mjship.geometry import hulls
from mjship.hydrodb import load_hydrodb
from mjship.ship import Ship

LOADING = """
[loading]
draft = {draft}
kg = {kg}
gyradius = {gyr}
"""


def ship(hull, draft=6.0, kg=5.0, gyr="[6.0, 25.0, 25.0]", file="s.toml", base_dir="."):
    text = "[ship]\nname = \"t\"\n[hull]\n" + hull + LOADING.format(draft=draft, kg=kg, gyr=gyr)
    return Ship.from_toml_text(text, file=file, base_dir=base_dir)


BOX_OFFSETS = """type = "offsets"
stations = [0.0, 40.0, 100.0]
waterlines = [0.0, 2.5, 6.0, 10.0]
half_breadths = [[8, 8, 8, 8], [8, 8, 8, 8], [8, 8, 8, 8]]
"""


def test_box_as_offsets_is_exact_inline_and_from_csv(tmp_path):
    a = ship(BOX_OFFSETS)
    csv = tmp_path / "box.csv"
    csv.write_text("# box barge\nx, 0, 2.5, 6, 10\n0, 8, 8, 8, 8\n40; 8; 8; 8; 8\n"
                   "100\t8\t8\t8\t8\n")
    b = ship('type = "offsets"\nfile = "box.csv"\n', base_dir=tmp_path)
    for s in (a, b):
        assert s.hull_type == "offsets" and s.mesh.is_watertight
        assert (s.length, s.beam, s.depth) == (100.0, 16.0, 10.0)
        np.testing.assert_allclose(s.mesh.bounds, [[-50, -8, 0], [50, 8, 10]])
        h = hs.hydrostatics(s.mesh, 6.0)
        assert h.volume == pytest.approx(100 * 16 * 6, rel=1e-12)
        assert h.waterplane_area == pytest.approx(100 * 16, rel=1e-12)
        assert s.mass == pytest.approx(1025.0 * 9600, rel=1e-12)
        assert s.mesh.volume == pytest.approx(16000, rel=1e-12)


def test_wigley_offsets_converge_to_cb_4_9():
    L, B, T = 100.0, 10.0, 6.0
    errs = []
    for n in (11, 21, 41, 81):
        xs = np.linspace(-L / 2, L / 2, n)
        zs = np.linspace(0, T, n // 2 + 1)
        hb = B / 2 * (1 - (2 * xs[:, None] / L) ** 2) * (1 - ((zs[None, :] - T) / T) ** 2)
        m = hulls.offsets(xs, zs, hb)
        assert m.is_watertight
        errs.append(abs(m.volume / (4 / 9 * L * B * T) - 1))
    assert all(e2 < e1 / 3 for e1, e2 in zip(errs, errs[1:]))   # second order
    assert errs[-1] < 5e-4


def test_offsets_errors_name_the_field(tmp_path):
    with pytest.raises(InputError) as e:
        ship(BOX_OFFSETS.replace("[8, 8, 8, 8]]", "[8, 8, 8]]"))
    assert e.value.field == "hull.half_breadths"
    with pytest.raises(InputError) as e:
        ship(BOX_OFFSETS.replace("[0.0, 2.5", "[1.0, 2.5"))
    assert e.value.field == "hull.waterlines"
    with pytest.raises(InputError) as e:
        ship(BOX_OFFSETS.replace("40.0", "0.0"))
    assert e.value.field == "hull.stations"
    with pytest.raises(InputError) as e:
        ship(BOX_OFFSETS + 'file = "x.csv"\n')
    assert "not both" in e.value.message
    with pytest.raises(InputError):
        ship(BOX_OFFSETS + "alpha = 1.0\n")                 # a Wigley key
    (tmp_path / "bad.csv").write_text("x, 0, 1\n0, 1\n1, 1, 1\n")
    with pytest.raises(InputError) as e:
        ship('type = "offsets"\nfile = "bad.csv"\n', draft=0.5, kg=0.5,
             gyr="[0.3, 0.3, 0.3]", base_dir=tmp_path)
    assert "line 2" in e.value.message


def test_example_offsets_ship():
    s = Ship.from_toml(asset_root() / "examples" / "offsets_barge.toml")
    assert s.hull_type == "offsets" and s.mesh.is_watertight
    assert (s.length, s.beam, s.depth) == (60.0, 12.0, 4.0)


def test_lewis_stations_constant_sections_are_a_prism():
    L, B, T, sig = 100.0, 16.0, 6.0, 0.9
    s = ship(f"""type = "lewis_stations"
stations = [0.0, 30.0, {L}]
beams = [{B}, {B}, {B}]
drafts = [{T}, {T}, {T}]
sigmas = [{sig}, {sig}, {sig}]
depth = 10.0
resolution = {{n_z = 64}}
""")
    assert s.hull_type == "lewis_stations" and s.mesh.is_watertight
    h = hs.hydrostatics(s.mesh, T)
    assert h.volume == pytest.approx(L * B * T * sig, rel=2e-4)
    assert h.waterplane_area == pytest.approx(L * B, rel=1e-12)
    assert (s.length, s.beam, s.depth) == (L, B, 10.0)
    # a zero-beam station is a stem line; a shallower station's keel is above the baseline
    m = hulls.lewis_stations([0, 50, 100], [0, 16, 0], [6, 6, 4], [1, 0.9, 1], 10, n_z=16)
    assert m.is_watertight and m.bounds[0][2] == 0.0
    with pytest.raises(InputError) as e:
        hulls.lewis_stations([0, 100], [16, 16], [6, 6], [0.9, 1.2], 10)
    assert e.value.field == "sigmas"


WIGLEY = """type = "wigley"
length = 100.0
beam = 10.0
draft = 6.0
depth = 9.0
"""


def test_wigley_alpha_a2_zero_is_bit_identical():
    a = hulls.wigley(100, 10, 6, 9)
    b = hulls.wigley(100, 10, 6, 9, alpha=0.0, a2=0.0)
    assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)
    s0, s1 = ship(WIGLEY, kg=4.0, gyr="[4.0, 25.0, 25.0]"), ship(
        WIGLEY + "alpha = 0.0\na2 = 0\n", kg=4.0, gyr="[4.0, 25.0, 25.0]")
    assert np.array_equal(s0.mesh.vertices, s1.mesh.vertices) and s0.mass == s1.mass


@pytest.mark.parametrize("alpha,a2", [(0.0, 0.2), (1.0, 0.2), (1.0, 0.0)])
def test_modified_wigley_volume_matches_the_formula(alpha, a2):
    L, B, T = 100.0, 10.0, 6.0
    exact = hulls.wigley_volume(L, B, T, alpha, a2)
    errs = [abs(hs.hydrostatics(hulls.wigley(L, B, T, 9.0, n_x=nx, n_z=nz, alpha=alpha, a2=a2),
                                T).volume / exact - 1) for nx, nz in ((41, 12), (161, 48))]
    assert errs[1] < errs[0] / 10 and errs[1] < 5e-4
    # the waterline is the formula's: y(x, T) = B/2 (1 - xi^2)(1 + a2 xi^2)
    assert hs.hydrostatics(hulls.wigley(L, B, T, 9.0, n_x=401, alpha=alpha, a2=a2),
                           T).waterplane_area == pytest.approx(
        B * L / 2 * (4 / 3 + 4 * a2 / 15), rel=1e-4)
    s = ship(WIGLEY + f"alpha = {alpha}\na2 = {a2}\n", kg=4.0, gyr="[4.0, 25.0, 25.0]")
    assert s.mass == pytest.approx(1025.0 * exact, rel=1e-2)   # default n_x = 41, n_z = 12
    assert hulls.wigley_volume(L, B, T) == pytest.approx(4 / 9 * L * B * T, rel=1e-15)
    with pytest.raises(InputError):
        hulls.wigley(L, B, T, 9.0, a2=-1.0)


SHIPFILE = asset_root() / "ships" / "dyning_pontoon.toml"
FAST = ["--stations", "3", "--method", "lewis", "--panels", "16"]


@pytest.mark.parametrize("option,values,expect", [
    ("--omega-list", ["0.8", "0.3", "0.5"], lambda s: [0.3, 0.5, 0.8]),
    ("--periods", ["6", "8", "10"], lambda s: 2 * np.pi / np.array([10.0, 8.0, 6.0])),
    ("--lambda-over-l", ["0.5", "1", "1.5", "2"],
     lambda s: np.sqrt(2 * np.pi * s.g / (np.array([2, 1.5, 1, 0.5]) * s.length))),
])
def test_frequency_lists_through_the_cli(tmp_path, option, values, expect):
    s = Ship.from_toml(SHIPFILE)
    hdb = tmp_path / "h.nc"
    assert main(["coefficients", str(SHIPFILE), *FAST, option, *values, "--out", str(hdb)]) == 0
    np.testing.assert_allclose(load_hydrodb(hdb)["omega"].values, expect(s), rtol=1e-12)
    rao = tmp_path / "r.nc"
    assert main(["rao", str(SHIPFILE), *FAST, option, *values, "--out", str(rao)]) == 0
    import xarray as xr
    np.testing.assert_allclose(xr.open_dataset(rao, engine="h5netcdf")["omega"].values,
                               expect(s), rtol=1e-12)


def test_frequency_lists_exclusive_and_checked(tmp_path, capsys):
    out = str(tmp_path / "x.nc")
    with pytest.raises(SystemExit):
        main(["rao", str(SHIPFILE), "--omega", "0.5", "1", "3", "--periods", "6", "--out", out])
    with pytest.raises(SystemExit):
        main(["coefficients", str(SHIPFILE), "--periods", "6", "--lambda-over-l", "1",
              "--out", out])
    assert main(["rao", str(SHIPFILE), *FAST, "--periods", "6", "-1", "--out", out]) == 2
    assert "--periods" in capsys.readouterr().err
    assert main(["rao", str(SHIPFILE), *FAST, "--omega-list", "1", "1", "--out", out]) == 2
