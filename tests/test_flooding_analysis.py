"""Table 6.2 characteristics from a heel history, and the residual-GZ command on a record."""
import math

import numpy as np
import pytest

from mjship.cases.flooding_pontoon import reference_rows
from mjship.flooding.analysis import heel_metrics


def test_heel_metrics_of_a_triangle():
    """Heel rising linearly to 20 deg at 5 s and falling to 0 at 15 s, then negative: max 20,
    zero at 15 s, area 20 * 15 / 2 = 150 deg s."""
    t = np.linspace(0, 30, 3001)
    h = np.where(t < 5, 4 * t, 20 - 2 * (t - 5))
    hmax, tz, area = heel_metrics(t, h)
    assert hmax == pytest.approx(20.0, abs=1e-9)
    assert tz == pytest.approx(15.0, abs=1e-9)
    assert area == pytest.approx(150.0, rel=1e-6)
    assert math.isnan(heel_metrics(t, np.abs(h) + 1)[1])


def test_reference_table_is_packaged():
    rows = reference_rows()
    base = rows[("duct_area", "0.027")]
    assert float(base["maxheel_M"]) == 18.2 and float(base["t_zero_C"]) == 22.0
