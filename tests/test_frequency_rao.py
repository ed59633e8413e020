"""Frequency-domain solver: closed-form 1-DOF responses, Capytaine's RAO, equivalent
linearisation, point kinematics and response statistics."""

import numpy as np
import pytest

from mjship.errors import InputError
from mjship.frequency import point_motion, relative_motion, response_spectrum, \
    response_statistics, solve_rao
from mjship.hydrodb import load_hydrodb, make_hydrodb
from mjship.assets_path import asset_root

DATA = asset_root() / "hydrodb" / "capytaine"


def _heave_db(w, m=2.0e6, a=1.0e6, b=3.0e5, c=4.0e6, f=1.0e6 + 2.0e5j):
    n = w.size
    A = np.zeros((n, 6, 6)); B = np.zeros((n, 6, 6))
    A[:, 2, 2], B[:, 2, 2] = a, b
    M = np.eye(6) * m
    C = np.zeros((6, 6)); C[2, 2] = c
    for i in (0, 1, 3, 4, 5):       # keep the other DOFs regular and unexcited
        C[i, i] = 1.0
    F = np.zeros((n, 1, 6), complex); F[:, 0, 2] = f
    return make_hydrodb(w, [np.pi], A, B, F, np.zeros_like(F), C, M)


def test_single_dof_closed_form():
    w = np.linspace(0.2, 3.0, 15)
    X = solve_rao(_heave_db(w))["rao"].sel(dof="Heave").values[0, :, 0]
    expect = (1.0e6 + 2.0e5j) / (-w ** 2 * 3.0e6 - 1j * w * 3.0e5 + 4.0e6)
    assert X == pytest.approx(expect, rel=1e-12)


def test_matches_capytaine_rao():
    cpt = pytest.importorskip("capytaine")
    import xarray as xr
    ds = load_hydrodb(DATA / "pontoon_capytaine.nc")
    raw = xr.open_dataset(DATA / "pontoon_capytaine.nc")
    from capytaine.io.xarray import merge_complex_values
    raw = merge_complex_values(raw).sel(omega=ds["omega"])
    ref = cpt.post_pro.rao(raw).transpose("omega", "wave_direction", "radiating_dof").values
    got = solve_rao(ds)["rao"].isel(forward_speed=0).values
    assert np.abs(got - ref).max() <= 1e-10 * np.abs(ref).max()


class QuadraticHeaveDamping:
    """B_eq = 8/(3 pi) omega |X| b2 (Lee 1976 eq 37 for u|u| drag)."""

    def __init__(self, b2):
        self.b2 = b2

    def damping(self, omega, motion):
        B = np.zeros((omega.size, 6, 6))
        B[:, 2, 2] = 8 / (3 * np.pi) * omega * np.abs(motion[:, 2]) * self.b2
        return B


def test_equivalent_linearisation_converges_to_the_describing_function_solution():
    w = np.array([0.8, np.sqrt(4.0e6 / 3.0e6), 1.6])
    zeta_a, b2 = 2.0, 5.0e6
    out = solve_rao(_heave_db(w), linearizers=[QuadraticHeaveDamping(b2)], wave_amplitude=zeta_a,
                    tol=1e-10)
    assert out["converged"].values.all()
    X = out["rao"].sel(dof="Heave").values[0, :, 0] * zeta_a
    # independent: |X| solves |F| zeta = |(-w^2 M + C) - i w (b + 8/(3pi) w |X| b2)| |X|
    from scipy.optimize import brentq
    for wi, xi in zip(w, X):
        r = lambda x: abs(1.0e6 + 2.0e5j) * zeta_a - abs(-wi ** 2 * 3.0e6 + 4.0e6 - 1j * wi * (
            3.0e5 + 8 / (3 * np.pi) * wi * x * b2)) * x   # noqa: E731
        assert abs(xi) == pytest.approx(brentq(r, 1e-9, 100.0), rel=1e-8)
    lin = solve_rao(_heave_db(w), wave_amplitude=zeta_a)["rao"].sel(dof="Heave").values[0, :, 0]
    assert abs(X[1]) < abs(lin[1]) * zeta_a        # extra damping lowers the resonant peak


def test_point_motion_and_relative_motion():
    w = np.array([0.05, 1.0])
    ds = _heave_db(w)
    out = solve_rao(ds)
    out["rao"].values[...] = 0
    out["rao"].loc[dict(dof="Roll")] = 0.01      # 0.01 rad roll only
    pm = point_motion(out, [[10.0, 2.0, 3.0]])
    u = pm["displacement"].values[0, :, 0, 0]
    # rotation (0.01, 0, 0) x (10, 2, 3) = (0, -0.03, 0.02)
    assert u == pytest.approx(np.tile([0, -0.03, 0.02], (2, 1)))
    assert pm["acceleration"].values[0, :, 0, 0, 2] == pytest.approx(-(w ** 2) * 0.02)
    out["rao"].values[...] = 0
    out["rao"].loc[dict(dof="Heave")] = 1.0
    s = relative_motion(out, [[0.0, 0.0, 0.0], [20.0, 0.0, 0.0]])
    k = w ** 2 / 9.81
    assert s.values[0, :, 0, 1] == pytest.approx(1 - np.exp(1j * k * 20.0 * np.cos(np.pi)))
    assert np.abs(s.values[0, :, 0, 0]).max() < 1e-12   # a point riding the wave at G


def test_response_statistics_of_a_unit_transfer_function():
    from mjship.waves.spectra import make_spectrum
    spec = make_spectrum("jonswap", hs=4.0, tp=10.0)
    w = np.linspace(0.2, 3.0, 2000)
    import xarray as xr
    H = xr.DataArray(np.ones((w.size, 1), complex), dims=("omega", "wave_direction"),
                     coords={"omega": w, "wave_direction": [np.pi]})
    st = response_statistics(response_spectrum(H, spec)).isel(wave_direction=0)
    assert float(st["m0"]) == pytest.approx(4.0 ** 2 / 16, rel=2e-3)   # tail above 3 rad/s
    assert float(st["significant"]) == pytest.approx(2.0 * np.sqrt(float(st["m0"])))


def test_bad_input():
    ds = _heave_db(np.array([0.5, 1.0]))
    with pytest.raises(InputError, match="speed"):
        solve_rao(ds, speeds=[3.0])
    with pytest.raises(InputError, match="heading"):
        solve_rao(ds, headings=[0.3])
    with pytest.raises(InputError, match="extra_damping"):
        solve_rao(ds, extra_damping=np.eye(3))
