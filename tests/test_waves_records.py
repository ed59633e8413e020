"""Generated records: 3-hour Hs and Welch spectrum against the target within sampling error,
long- and short-crested, reproducibility from the random seed, no short repetition period, directional
sampling, and measured CSV records turned into components."""
import numpy as np
import pytest
from scipy import signal

from mjship.errors import InputError
from mjship.waves import sea_from_config
from mjship.waves.record import read_record, record_components, write_record
from mjship.waves.spectra import Jonswap
from mjship.waves.spreading import Spreading

DURATION, DT = 3 * 3600.0, 0.5
HS, TP = 4.0, 10.0


def record(spreading="none", seed=3, n=400, x=37.0, y=-12.0):
    table = {"type": "irregular", "hs": HS, "tp": TP, "n_components": n, "seed": seed,
             "spreading": spreading}
    if spreading != "none":
        table["spreading_s"] = 6.0
    sea = sea_from_config(table)
    t = np.arange(0.0, DURATION, DT)
    return t, sea.elevation_series(t, x, y), sea


@pytest.mark.parametrize("spreading", ["none", "cos2s"])
def test_three_hour_record_hs_and_welch(spreading):
    t, eta, sea = record(spreading)
    spec = Jonswap(HS, TP)
    w = np.linspace(1e-3, 6, 60001)
    # sampling std of the variance estimate of a Gaussian record of length T:
    # var(s^2) = (4 pi / T) integral S^2 d omega (one-sided S in omega); Hs = 4 s -> half of it
    rel_var_std = np.sqrt(4 * np.pi / DURATION * np.trapezoid(spec(w) ** 2, w)) / spec.m0
    hs = 4 * eta.std()
    assert abs(hs / HS - 1) < 4 * 0.5 * rel_var_std + 1e-3, (hs, rel_var_std)
    nseg = 256
    f, P = signal.welch(eta, fs=1 / DT, nperseg=nseg)
    om, S = 2 * np.pi * f, P / (2 * np.pi)
    dw = om[1] - om[0]
    k_segments = DURATION / (nseg * DT)  # non-overlapping count: a conservative dof
    edges = np.arange(0.45, 1.3, 0.1)
    worst = 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        m = (om >= a - dw / 2) & (om < b - dw / 2)
        est = S[m].sum() * dw
        lo, hi = om[m][0] - dw / 2, om[m][-1] + dw / 2
        ww = np.linspace(lo, hi, 400)
        target = np.trapezoid(spec(ww), ww)
        nu = 2 * k_segments * m.sum()  # chi-square degrees of freedom of the band estimate
        tol = 4 * np.sqrt(2 / nu) + 0.05  # + Hann leakage across the band edges (<~5 %)
        worst = max(worst, abs(est / target - 1) / tol)
    assert worst < 1.0


def test_same_seed_same_record_other_seed_other_record():
    a = record(seed=11, n=100)[1]
    b = record(seed=11, n=100)[1]
    c = record(seed=12, n=100)[1]
    np.testing.assert_array_equal(a, b)
    assert np.corrcoef(a, c)[0, 1] < 0.1


@pytest.mark.parametrize("method, repeats", [("uniform", True), ("random", False),
                                             ("equal_energy", False)])
def test_repetition_period(method, repeats):
    n = 120
    sea = sea_from_config({"type": "irregular", "hs": 2.0, "tp": 8.0, "n_components": n,
                           "seed": 5, "discretisation": method, "omega_min": 0.31,
                           "omega_max": 2.71})
    # a uniform grid omega_j = (j + 1/2 + 15) d omega (d omega = 0.02) repeats after 2 pi / d omega
    t_rep = 2 * np.pi / ((2.71 - 0.31) / n)
    t = np.arange(0, 600.0, 0.5)
    r = np.corrcoef(sea.elevation_series(t), sea.elevation_series(t + t_rep))[0, 1]
    assert (r > 0.999999) if repeats else (abs(r) < 0.5)


def test_equal_energy_variance_exact():
    for n in (5, 50, 500):
        sea = sea_from_config({"type": "irregular", "hs": 3.0, "tp": 9.0, "n_components": n})
        assert abs(sea.m0 / (3.0 ** 2 / 16) - 1) < 1e-12


@pytest.mark.parametrize("kind, p", [("cos2s", 4.0), ("cos2s", 15.0), ("cosn", 2.0), ("cosn", 8.0)])
def test_spreading_normalised_and_sampled(kind, p):
    spr = Spreading(kind, s=p, n=p)
    th = np.linspace(-np.pi, np.pi, 200001)
    assert abs(np.trapezoid(spr(th), th) - 1) < 1e-8
    assert abs(np.trapezoid(np.cos(th) * spr(th), th) - spr.mean_cos()) < 1e-8
    n = 20000
    d = spr.sample(np.random.default_rng(1), n)
    sd = np.sqrt(np.trapezoid(np.cos(th) ** 2 * spr(th), th) - spr.mean_cos() ** 2)
    assert abs(np.cos(d).mean() - spr.mean_cos()) < 4 * sd / np.sqrt(n)
    assert abs(np.sin(d).mean()) < 4 / np.sqrt(n)


def test_short_crested_directions_around_mean():
    sea = sea_from_config({"type": "irregular", "hs": 2.0, "tp": 8.0, "n_components": 2000,
                           "direction_deg": 200.0, "spreading": "cos2s", "spreading_s": 10.0})
    rel = np.angle(np.exp(1j * (sea.direction - np.deg2rad(200.0))))
    assert abs(np.cos(rel).mean() - 10 / 11) < 4 * 0.1 / np.sqrt(2000)
    long = sea_from_config({"type": "irregular", "hs": 2.0, "tp": 8.0, "direction_deg": 200.0})
    np.testing.assert_allclose(long.direction, np.deg2rad(200.0))


def test_record_csv_round_trip(tmp_path):
    t, eta, _ = record(n=80)
    t, eta = t[:2001], eta[:2001] + 0.2  # odd length, with a mean offset
    path = tmp_path / "wave.csv"
    write_record(path, t + 100.0, eta, comment="probe 1\nsynthetic")
    tt, ee = read_record(path)
    sea = sea_from_config({"type": "record", "file": "wave.csv", "direction_deg": 0.0},
                          file=str(tmp_path / "scenario.toml"))
    np.testing.assert_allclose(sea.elevation_series(tt) + sea.info["record_mean"], ee, atol=1e-8)
    assert abs(sea.info["record_mean"] - ee.mean()) < 1e-12
    # even length too, and the record placed at x0: reproduced there
    w, a, ph, mean = record_components(tt[:2000], ee[:2000])
    sea2 = sea_from_config({"type": "record", "file": str(path), "x": 50.0, "direction_deg": 30.0})
    assert np.abs(sea2.elevation_series(tt, 50.0, 0.0) + sea2.info["record_mean"] - ee).max() < 1e-8


def test_record_errors(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("t,eta\n0,0.1\n0.5,0.2\n1.5,0.1\n2.0,0.0\n2.5,0.3\n")
    with pytest.raises(InputError, match="uniformly"):
        read_record(p)
    p.write_text("t,eta\n0,0.1\n0.5,nan\n1.0,0.1\n1.5,0.0\n")
    with pytest.raises(InputError, match="NaN"):
        read_record(p)
    with pytest.raises(InputError, match="not found"):
        sea_from_config({"type": "record", "file": str(tmp_path / "none.csv")})
