"""Lewis mapping: the mapped contour reproduces B, T and sigma; clamping follows DYNING
(Vredeveldt & Journee 1993)."""
import numpy as np
import pytest

from mjship.errors import InputError
from mjship.strip.lewis import lewis_coefficients, lewis_contour, sigma_limits


@pytest.mark.parametrize("beam,draft,sigma", [(16.0, 6.0, 0.9), (10.0, 2.0, 0.5), (4.0, 4.0, 0.6),
                                              (2.0, 3.0, 0.85)])
def test_contour_has_beam_draft_area(beam, draft, sigma):
    a1, a3, ms, clamped = lewis_coefficients(beam, draft, sigma)
    assert not clamped
    y, z = lewis_contour(beam, draft, sigma, n=4001)
    assert 2 * ms * (1 + a1 + a3) == pytest.approx(beam, rel=1e-12)
    assert -z[len(z) // 2] == pytest.approx(draft, rel=1e-12)   # keel point theta = 0
    area = -np.trapezoid(z, y)
    assert area / (beam * draft) == pytest.approx(sigma, rel=1e-6)   # trapezoid error O(n^-2)


def test_circle_is_exact():
    a1, a3, ms, clamped = lewis_coefficients(2.0, 1.0, np.pi / 4)
    assert (a1, a3, ms) == pytest.approx((0.0, 0.0, 1.0), abs=1e-12)
    y, z = lewis_contour(2.0, 1.0, np.pi / 4, n=33)
    assert np.hypot(y, z) == pytest.approx(np.ones(33), abs=1e-12)


def test_clamping_to_journee_limits():
    h0 = 2.4   # DYNING pontoon 3 m x 0.625 m: rectangle sigma = 1 is above sigma_max 0.999
    lo, hi = sigma_limits(h0)
    assert lo == pytest.approx(3 * np.pi / 32 * (2 - 1 / h0))
    assert hi == pytest.approx(np.pi / 32 * (10 + h0 + 1 / h0))
    *_, c = lewis_coefficients(3.0, 0.625, 1.0)
    assert c
    # a very thin triangle-like sigma below the lower bound is lifted onto the bound
    a1, a3, ms, c = lewis_coefficients(2.0, 1.0, 0.2)
    a1b, a3b, msb, cb = lewis_coefficients(2.0, 1.0, float(sigma_limits(1.0)[0]))
    assert c and not cb and (a1, a3) == pytest.approx((a1b, a3b))


def test_vectorised_matches_scalar():
    b = np.array([16.0, 10.0, 4.0]); t = np.array([6.0, 2.0, 4.0]); s = np.array([0.9, 0.5, 0.6])
    a1, a3, ms, c = lewis_coefficients(b, t, s)
    for i in range(3):
        assert (a1[i], a3[i], ms[i]) == pytest.approx(lewis_coefficients(b[i], t[i], s[i])[:3])


@pytest.mark.parametrize("args", [(0.0, 1.0, 0.8), (1.0, -1.0, 0.8), (1.0, 1.0, np.nan)])
def test_bad_input(args):
    with pytest.raises(InputError):
        lewis_coefficients(*args)
