"""HydroDB: netCDF round trip with split complex values, Capytaine files as HydroDBs."""

import numpy as np
import pytest
import xarray as xr

from mjship.conventions import DOF_NAMES
from mjship.errors import InputError
from mjship.hydrodb import load_hydrodb, make_hydrodb, matrix, save_hydrodb, stack_speeds
from mjship.assets_path import asset_root

DATA = asset_root() / "hydrodb" / "capytaine"


def _db(speed=0.0, seed=0):
    rng = np.random.default_rng(seed)
    w = np.array([0.5, 1.0, 1.5])
    b = np.array([0.0, np.pi / 2, np.pi])
    shape = (3, 3, 6, 6) if speed else (3, 6, 6)
    A, B = rng.normal(size=shape), rng.normal(size=shape)
    fk = rng.normal(size=(3, 3, 6)) + 1j * rng.normal(size=(3, 3, 6))
    fd = rng.normal(size=(3, 3, 6)) + 1j * rng.normal(size=(3, 3, 6))
    we = w[:, None] + w[:, None] ** 2 / 9.81 * speed * np.cos(b)[None] if speed else None
    return make_hydrodb(w, b, A, B, fk, fd, np.eye(6), 2 * np.eye(6), np.eye(6),
                        rotation_center=(1.0, 0.0, 5.0), forward_speed=speed, encounter_omega=we), A


def test_layout_and_index_convention():
    ds, A = _db()
    assert ds["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert list(ds["radiating_dof"].values) == list(DOF_NAMES)
    # A_ij = force in i due to motion j sits at (influenced=i, radiating=j)
    assert ds["added_mass"].sel(influenced_dof="Heave", radiating_dof="Pitch").values == \
        pytest.approx(A[:, 2, 4])
    assert matrix(ds, "added_mass") == pytest.approx(A)
    assert ds["excitation_force"].values == pytest.approx(
        ds["Froude_Krylov_force"].values + ds["diffraction_force"].values)


def test_netcdf_round_trip(tmp_path):
    ds, _ = _db(speed=3.0)
    path = save_hydrodb(ds, tmp_path / "h.nc")
    raw = xr.open_dataset(path, engine="h5netcdf")
    assert list(raw["complex"].values) == ["re", "im"]     # Capytaine's split of complex values
    assert raw["excitation_force"].dims[0] == "complex"
    raw.close()
    back = load_hydrodb(path)
    for v in ("added_mass", "radiation_damping", "excitation_force", "diffraction_force",
              "hydrostatic_stiffness", "inertia_matrix", "added_mass_inf", "encounter_omega"):
        assert back[v].dims == ds[v].dims
        np.testing.assert_array_equal(back[v].values, ds[v].values)
    assert back.attrs["rotation_center"] == pytest.approx([1.0, 0.0, 5.0])
    assert float(back["forward_speed"]) == 3.0


def test_stack_speeds_broadcasts_zero_speed():
    z, _ = _db(0.0)
    s, _ = _db(2.0, seed=1)
    st = stack_speeds([z, s])
    assert st.sizes["forward_speed"] == 2
    a0 = st["added_mass"].isel(forward_speed=0)
    assert np.all(a0.isel(wave_direction=0).values == a0.isel(wave_direction=2).values)
    assert st["encounter_omega"].isel(forward_speed=0).values == pytest.approx(
        np.broadcast_to(z["omega"].values[:, None], (3, 3)))


def test_capytaine_file_loads_as_hydrodb():
    ds = load_hydrodb(DATA / "pontoon_capytaine.nc")
    assert ds["added_mass"].dims[-2:] == ("radiating_dof", "influenced_dof")
    assert np.iscomplexobj(ds["excitation_force"].values)
    assert np.all(np.isfinite(ds["omega"].values))             # omega = inf moved out ...
    assert ds["added_mass_inf"].shape == (6, 6)                 # ... into added_mass_inf
    assert ds.attrs["rho"] == 1025.0 and ds.attrs["g"] == 9.81
    assert ds.attrs["rotation_center"] == pytest.approx([0.0, 0.0, 0.175])


def test_bad_files(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_hydrodb(tmp_path / "missing.nc")
    xr.Dataset({"added_mass": (("omega",), [1.0])}, coords={"omega": [1.0]}).to_netcdf(
        tmp_path / "bad.nc", engine="h5netcdf")
    with pytest.raises(InputError, match="radiation_damping"):
        load_hydrodb(tmp_path / "bad.nc")
