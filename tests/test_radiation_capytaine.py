"""Radiation memory from a Capytaine 3.0 database (assets/hydrodb/capytaine/pontoon_capytaine.nc, the DYNING
pontoon, coarse mesh): Ogilvie consistency, A_inf, the state-space fit, the plugin's checks."""

import numpy as np
import pytest

from mjship import radiation as rad
from mjship.errors import InputError
from mjship.hydrodb import load_hydrodb
from mjship.assets_path import asset_root

DATA = asset_root() / "hydrodb" / "capytaine"
SWAY, HEAVE, ROLL, PITCH = 1, 2, 3, 4


@pytest.fixture(scope="module")
def db():
    return load_hydrodb(DATA / "pontoon_capytaine.nc")


@pytest.fixture(scope="module")
def model(db):
    return rad.radiation_model(db)


def test_added_mass_rebuilt_from_K(model):
    """A(omega) = A_inf - (1/omega) int K sin: within 2 % (the issue's limit) of each entry's
    largest |A|, every significant entry of the 6-DOF pontoon (the coarse-mesh data's own
    inconsistency is about 1 %)."""
    dev = model.consistency()
    assert len(dev) == 10      # 6 diagonal, sway-roll and surge-pitch pairs
    for (i, j), (da, db_) in dev.items():
        assert da < 0.02, (i, j, da)
        assert db_ < 0.01, (i, j, db_)   # B(omega) = int K cos: the transform pair itself


def test_infinite_frequency_added_mass_from_data(db, model):
    m2 = rad.radiation_model(db.drop_vars("added_mass_inf"))
    assert m2.A_inf_source.startswith("Ogilvie")
    for i in (SWAY, HEAVE, ROLL, PITCH):
        assert m2.A_inf[i, i] == pytest.approx(model.A_inf[i, i], rel=0.02)


def test_state_space_fit_sway_roll(model, db):
    m = rad.radiation_model(db, dofs_active=[SWAY, ROLL])
    ss = rad.fit_state_space(m, tol=0.005)
    assert set(ss.entries) == {(1, 1), (1, 3), (3, 1), (3, 3)}
    assert all(e["ok"] for e in ss.entries.values())
    assert np.all(ss.poles.real < 0)
    assert ss.passive
    # frequency response against the database's own A and B (not only the fitted data)
    Hf = ss.response(m.omega)
    for i, j in ss.entries:
        B_fit = Hf[:, i, j].real
        A_fit = m.A_inf[i, j] + Hf[:, i, j].imag / m.omega
        # fit tolerance 0.5 % of max|H| plus the database's Ogilvie consistency (test above)
        assert np.abs(B_fit - m.B[:, i, j]).max() < 0.015 * np.abs(m.B[:, i, j]).max()
        assert np.abs(A_fit - m.A[:, i, j]).max() < 0.025 * np.abs(m.A[:, i, j]).max()
    # impulse response against K(t)
    k_fit = ss.impulse(m.t)
    for i, j in ss.entries:
        # 0.5 % in frequency over 0..3 omega_N; K near t = 0 also hangs on the tail beyond
        assert np.abs(k_fit[:, i, j] - m.K[:, i, j]).max() < 0.025 * np.abs(m.K[:, i, j]).max()


def test_frequency_coverage_errors(db):
    low = db.sel(omega=db.omega[db.omega > 2.5])
    with pytest.raises(InputError, match="below the lowest frequency"):
        rad.radiation_model(low)
    high = db.sel(omega=db.omega[db.omega < 3.0])
    with pytest.raises(InputError, match="higher frequencies"):
        rad.radiation_model(high)
    few = db.isel(omega=slice(0, None, 8))  # 10 of the 80 frequencies (the minimum is 12)
    assert few.sizes["omega"] < 12
    with pytest.raises(InputError, match="at least"):
        rad.radiation_model(few)
