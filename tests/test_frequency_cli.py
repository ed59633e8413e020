"""`mjship coefficients` and `mjship rao`: files written, readable, consistent with each other."""

import numpy as np
import pytest
import xarray as xr

from mjship.cli import main
from mjship.hydrodb import load_hydrodb, merge_complex_values
from mjship.assets_path import asset_root

SHIP = asset_root() / "ships" / "dyning_pontoon.toml"
FAST = ["--omega", "0.5", "3.0", "4", "--stations", "3", "--method", "lewis", "--panels", "16"]


def test_coefficients_then_rao_from_the_file(tmp_path):
    hdb = tmp_path / "hydro.nc"
    assert main(["coefficients", str(SHIP), *FAST, "--heading", "90", "180", "--out", str(hdb)]) == 0
    db = load_hydrodb(hdb)
    assert db.sizes["omega"] == 4 and db.sizes["wave_direction"] == 2
    assert db.attrs["rotation_center"][2] == pytest.approx(0.8)        # about G (KG 0.8)
    out1, out2 = tmp_path / "a.nc", tmp_path / "b.nc"
    png = tmp_path / "rao.png"
    assert main(["rao", str(SHIP), *FAST, "--heading", "90", "--roll-damping", "0.05",
                 "--out", str(out1), "--plot", str(png)]) == 0
    assert main(["rao", str(SHIP), "--hydrodb", str(hdb), "--heading", "90",
                 "--roll-damping", "0.05", "--out", str(out2)]) == 0
    r1 = merge_complex_values(xr.open_dataset(out1, engine="h5netcdf").load())["rao"].values
    r2 = merge_complex_values(xr.open_dataset(out2, engine="h5netcdf").load())["rao"].values
    assert np.allclose(r1, r2, rtol=1e-10, atol=0)
    assert png.stat().st_size > 10_000


def test_bad_cli_input(tmp_path, capsys):
    assert main(["rao", str(SHIP), "--omega", "2", "1", "4", "--out", str(tmp_path / "x.nc")]) == 2
    assert "--omega" in capsys.readouterr().err
    assert main(["rao", str(SHIP), "--speed", "-1", "--out", str(tmp_path / "x.nc")]) == 2
