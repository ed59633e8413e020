"""Decay analysis recovers the damping of a synthetic decay (scipy DOP853, rtol 1e-11)."""
import numpy as np
import pytest

from mjship.errors import InputError
from mjship.io.records import read_motion as read_record
from mjship.rolldamping.decay import analyse, synthetic_decay
from mjship.rolldamping.equivalent import RollDampingHook, equivalent_linear


@pytest.mark.parametrize("b1,b2", [(0.02, 0.15), (0.05, 0.0), (0.01, 0.4)])
def test_linear_quadratic_recovered(b1, b2):
    w0 = 0.6
    t, phi = synthetic_decay(b1, b2, w0, np.radians(20.0), 400.0)
    a = analyse(t, phi)
    assert a.b_direct[0] == pytest.approx(b1, rel=0.02)
    assert a.b_direct[1] == pytest.approx(b2, rel=0.02, abs=2e-3 * b1 / w0)
    assert a.omega_direct == pytest.approx(w0, rel=1e-3)
    # the classic extinction curve (light-damping approximation) within 2 % as well here
    assert a.b_extinction[0] == pytest.approx(b1, rel=0.02)
    assert a.b_extinction[1] == pytest.approx(b2, rel=0.02, abs=0.02 * b1 / w0)


def test_cubic_recovered():
    w0, b1, b3 = 0.5, 0.015, 0.8
    t, phi = synthetic_decay(b1, 0.0, w0, np.radians(25.0), 500.0, b3=b3)
    a = analyse(t, phi, cubic=True)
    assert a.b_direct[0] == pytest.approx(b1, rel=0.02)
    assert a.b_direct[2] == pytest.approx(b3, rel=0.02)


def test_zeta_per_cycle_linear_decay():
    zeta, w0 = 0.04, 0.7
    t, phi = synthetic_decay(2 * zeta * w0, 0.0, w0, 0.3, 200.0)
    a = analyse(t, phi)
    np.testing.assert_allclose(a.zeta_cycle, zeta, rtol=2e-3)


def test_quadratic_zeta_grows_with_amplitude():
    t, phi = synthetic_decay(0.01, 0.3, 0.6, 0.4, 400.0)
    a = analyse(t, phi)
    assert np.all(np.diff(a.zeta_cycle) < 0)   # amplitudes fall, so does the equivalent zeta


def test_csv_and_netcdf_records(tmp_path):
    import xarray as xr
    t, phi = synthetic_decay(0.02, 0.1, 0.6, 0.3, 200.0)
    csv = tmp_path / "roll.csv"
    np.savetxt(csv, np.column_stack([t, np.degrees(phi)]), delimiter=",", header="time,roll_deg", comments="")
    t2, p2 = read_record(csv)
    np.testing.assert_allclose(p2, phi, atol=1e-12)
    ds = xr.Dataset({"displacement": (("time", "dof"), np.column_stack([np.zeros((t.size, 3)), phi, np.zeros((t.size, 2))]))},
                    coords={"time": t, "dof": ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]})
    nc = tmp_path / "run.nc"
    ds.to_netcdf(nc, engine="h5netcdf")
    t3, p3 = read_record(nc)
    np.testing.assert_allclose(p3, phi)


def test_bad_records(tmp_path):
    with pytest.raises(InputError):
        analyse(np.arange(5.0), np.zeros(5))
    t = np.linspace(0, 10, 200)
    with pytest.raises(InputError, match="extrema"):
        analyse(t, 0.1 * np.exp(-t))           # no oscillation
    bad = tmp_path / "x.csv"
    bad.write_text("t,phi\n0,1\n")
    with pytest.raises(InputError, match="header"):
        read_record(bad)


def test_equivalent_linearisation_energy():
    """B_eq dissipates per cycle what the nonlinear law does (numerical quadrature)."""
    w, a, b1, b2, b3 = 0.7, 0.3, 1.0, 2.0, 3.0
    t = np.linspace(0, 2 * np.pi / w, 20001)
    v = -a * w * np.sin(w * t)
    work = np.trapezoid((b1 * v + b2 * v * np.abs(v) + b3 * v ** 3) * v, t)
    beq = equivalent_linear(w, a, b1, b2, b3)
    assert beq * np.trapezoid(v * v, t) == pytest.approx(work, rel=1e-8)
    hook = RollDampingHook(b1, b2, b3)
    m = hook.damping(w, np.array([0, 0, 0, a * np.exp(0.3j), 0, 0]))
    assert m.shape == (6, 6) and m[3, 3] == pytest.approx(beq) and np.count_nonzero(m) == 1
    with pytest.raises(InputError):
        equivalent_linear(w, -0.1, b1, b2)
