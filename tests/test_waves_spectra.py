"""Spectra: m0 = Hs^2/16, JONSWAP(gamma=1) = PM/Bretschneider, Lee eq 16 and ITTC constants,
period conversions, tables and bad input."""
import numpy as np
import pytest
from scipy import special

from mjship.errors import InputError
from mjship.waves import sea_from_config
from mjship.waves.spectra import (Bretschneider, Jonswap, PiersonMoskowitz, TabulatedSpectrum,
                                  convert_period, make_spectrum, period_ratios)

W = np.geomspace(0.02, 60.0, 400001)  # independent quadrature grid (trapezoid)


def trapz_m0(s):
    return np.trapezoid(s(W), W)


@pytest.mark.parametrize("spec", [
    PiersonMoskowitz(hs=3.0), PiersonMoskowitz(tp=12.0), Bretschneider(5.0, 11.0),
    Jonswap(4.0, 10.0), Jonswap(2.0, 6.0, gamma=1.0), Jonswap(8.0, 14.0, gamma=7.0),
    Jonswap(6.0, 9.0, gamma=2.0, sigma_a=0.05, sigma_b=0.12)])
def test_m0_is_hs2_over_16_within_half_percent(spec):
    assert abs(trapz_m0(spec) / (spec.hs ** 2 / 16) - 1) < 0.005
    assert abs(spec.moment(0) / (spec.hs ** 2 / 16) - 1) < 1e-8


def test_jonswap_gamma_one_equals_pierson_moskowitz():
    pm = PiersonMoskowitz(hs=4.0)
    js = Jonswap(4.0, pm.tp, gamma=1.0)
    np.testing.assert_allclose(js(W), pm(W), rtol=1e-12, atol=0)


def test_lee_eq16_constants():
    # PM: C1 = alpha g^2 = 0.78, C2 = 3.12 / Hs^2; Bretschneider C1 = 487.06 Hs^2/T0^4,
    # C2 = 1948.24 / T0^4 (Lee 1976 eq 16, T0 modal period)
    hs, t0 = 3.0, 9.0
    pm = PiersonMoskowitz(hs=hs)
    assert abs(pm.c1 / 0.78 - 1) < 0.002 and abs(pm.c2 * hs ** 2 / 3.12 - 1) < 0.002
    b = Bretschneider(hs, t0)
    assert abs(b.c1 * t0 ** 4 / hs ** 2 / 487.06 - 1) < 1e-4
    assert abs(b.c2 * t0 ** 4 / 1948.24 - 1) < 1e-4
    # ITTC in T1: 173 Hs^2 / T1^4, 691 / T1^4
    t1 = b.t1
    assert abs(b.c1 * t1 ** 4 / hs ** 2 / 173 - 1) < 0.003
    assert abs(b.c2 * t1 ** 4 / 691 - 1) < 0.003


def test_period_ratios_closed_form_and_numeric():
    b = Bretschneider(2.0, 10.0)
    r1, rz = 1.25 ** -0.25 / special.gamma(0.75), (1.25 * np.pi) ** -0.25
    # closed form vs. numerical moments of the same spectrum
    m0 = trapz_m0(b)
    m1 = np.trapezoid(W * b(W), W)
    m2 = np.trapezoid(W ** 2 * b(W), W)
    assert abs(2 * np.pi * m0 / m1 / 10.0 - r1) < 1e-5
    assert abs(2 * np.pi * np.sqrt(m0 / m2) / 10.0 - rz) < 1e-4
    assert abs(b.t1 / b.tp - r1) < 1e-12 and abs(b.tz / b.tp - rz) < 1e-12
    assert abs(r1 - 0.7718) < 1e-4 and abs(rz - 0.7104) < 1e-4
    j1, jz = period_ratios("jonswap", 3.3)
    assert 0.83 < j1 < 0.84 and 0.77 < jz < 0.78  # the classical 0.834 and 0.777 for gamma 3.3


def test_convert_period_round_trip_and_make_spectrum():
    tz = 7.5
    tp = convert_period(tz, "tz", "tp", "jonswap", 3.3)
    assert abs(convert_period(tp, "tp", "tz", "jonswap", 3.3) - tz) < 1e-12
    s = make_spectrum("jonswap", hs=3.0, tz=tz)
    assert abs(s.tz - tz) < 1e-6
    s = make_spectrum("ittc", hs=3.0, t1=8.0)
    assert abs(s.t1 - 8.0) < 1e-9
    pm = make_spectrum("pm", tz=8.0)
    assert abs(pm.tz - 8.0) < 1e-9 and abs(pm.hs - PiersonMoskowitz(tp=pm.tp).hs) < 1e-12


def test_table_spectrum():
    w = np.linspace(0.2, 2.0, 50)
    s = Jonswap(3.0, 9.0)(w)
    t = TabulatedSpectrum(w, s)
    assert abs(t.m0 - np.trapezoid(s, w)) < 1e-12
    assert abs(t.moment(2) - np.trapezoid(w ** 2 * s, w)) / t.moment(2) < 1e-3
    sea = sea_from_config({"type": "irregular", "spectrum": "table", "table_omega": w.tolist(),
                           "table_s": s.tolist(), "n_components": 100})
    assert abs(sea.m0 / t.m0 - 1) < 1e-9


@pytest.mark.parametrize("kwargs, field", [
    (dict(hs=0.0, tp=10.0), "hs"), (dict(hs=-1.0, tp=10.0), "hs"), (dict(hs=2.0, tp=0.0), "tp"),
    (dict(hs=2.0, tp=-4.0), "tp"), (dict(hs=float("nan"), tp=8.0), "hs")])
def test_bad_hs_tp(kwargs, field):
    with pytest.raises(InputError, match=field):
        Jonswap(**kwargs)
    with pytest.raises(InputError, match=field):
        sea_from_config({"type": "irregular", **kwargs})


def test_bad_tables():
    with pytest.raises(InputError, match="increase strictly"):
        TabulatedSpectrum([0.3, 0.5, 0.4, 0.8], [0.1, 0.2, 0.3, 0.1])
    with pytest.raises(InputError, match="increase strictly"):
        TabulatedSpectrum([0.3, 0.5, 0.5, 0.8], [0.1, 0.2, 0.3, 0.1])
    with pytest.raises(InputError, match="S >= 0"):
        TabulatedSpectrum([0.3, 0.5, 0.6, 0.8], [0.1, -0.2, 0.3, 0.1])
    with pytest.raises(InputError):
        make_spectrum("neumann", hs=1.0, tp=5.0)
    with pytest.raises(InputError, match="gamma"):
        Jonswap(2.0, 8.0, gamma=0.5)
