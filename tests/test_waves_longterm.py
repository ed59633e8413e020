"""Long-term exceedance from a scatter diagram; the shipped North Atlantic table."""

import numpy as np
import pytest

from mjship.assets_path import asset_root
from mjship.errors import InputError
from mjship.waves.longterm import (ScatterDiagram, cell_moments, exceedance_in_time,
                                   level_for_probability, long_term_exceedance, read_scatter)

ASSET = asset_root() / "waves" / "north_atlantic_iacs34_rev2.csv"


def test_asset_loads():
    s = read_scatter(ASSET)
    assert s.kind == "t1" and s.counts.shape == (19, 16)
    assert abs(s.counts.sum() - 100000.0) < 1e-6
    assert s.hs[0] == 0.5 and s.period[0] == 4.5
    assert abs(s.counts[1, 2] - 12750.82) < 1e-9  # Hs 1.5 m, T1 6.5 s: the largest cell


def test_single_cell_is_rayleigh():
    s = ScatterDiagram([3.0], [8.0], [[5.0]], kind="tz")
    m0, m2 = cell_moments(s)
    x = np.linspace(0, 6, 13)
    np.testing.assert_allclose(long_term_exceedance(s, x, m0, m2), np.exp(-x ** 2 / (2 * m0[0, 0])),
                               rtol=1e-12)
    # the wave elevation (RAO = 1) of Hs = 3 m: m0 = Hs^2/16 up to the 0.05..5 rad/s truncation
    assert abs(m0[0, 0] / (9 / 16) - 1) < 2e-3


def test_two_cells_weighted_by_occurrence_and_cycle_rate():
    s = ScatterDiagram([1.0, 5.0], [6.0, 10.0], [[3.0, 0.0], [0.0, 1.0]], kind="tz")
    m0, m2 = cell_moments(s)
    nu = np.sqrt(m2 / np.where(m0 > 0, m0, 1)) / (2 * np.pi)
    x = 2.0
    w1, w2 = 0.75 * nu[0, 0], 0.25 * nu[1, 1]
    ref = (w1 * np.exp(-x * x / (2 * m0[0, 0])) + w2 * np.exp(-x * x / (2 * m0[1, 1]))) / (w1 + w2)
    assert abs(long_term_exceedance(s, [x], m0, m2)[0] - ref) < 1e-14
    # exceedance in time: Poisson with the summed up-crossing rate
    d = 3600.0
    rate = 0.75 * nu[0, 0] * np.exp(-x * x / (2 * m0[0, 0])) + 0.25 * nu[1, 1] * np.exp(-x * x / (2 * m0[1, 1]))
    assert abs(exceedance_in_time(s, [x], d, m0, m2)[0] - (1 - np.exp(-d * rate))) < 1e-14


def test_north_atlantic_long_term_wave_amplitude():
    s = read_scatter(ASSET)
    m0, m2 = cell_moments(s)
    q = long_term_exceedance(s, [0.0, 2.0, 5.0, 10.0], m0, m2)
    assert q[0] == pytest.approx(1.0) and np.all(np.diff(q) < 0)
    x8 = level_for_probability(s, 1e-8, m0, m2)
    assert long_term_exceedance(s, [x8], m0, m2)[0] == pytest.approx(1e-8, rel=1e-6)
    # the 1e-8 amplitude lies between the Rayleigh extremes of the mildest and roughest cells
    assert 2 * np.sqrt(m0[m0 > 0].min()) < x8 < np.sqrt(2 * m0.max() * np.log(1e8))


def test_scatter_errors(tmp_path):
    with pytest.raises(InputError, match="empty"):
        ScatterDiagram([1.0], [5.0], [[0.0]])
    with pytest.raises(InputError, match=">= 0"):
        ScatterDiagram([1.0, 2.0], [5.0], [[1.0], [-1.0]])
    with pytest.raises(InputError, match="increase"):
        ScatterDiagram([2.0, 1.0], [5.0], [[1.0], [1.0]])
    p = tmp_path / "s.csv"
    p.write_text("hs\\tz,5.5,6.5\n1.0,3,x\n")
    with pytest.raises(InputError, match="non-numeric"):
        read_scatter(p)
    p.write_text("hs\\tq,5.5\n1.0,3\n")
    with pytest.raises(InputError, match="period kind"):
        read_scatter(p)
