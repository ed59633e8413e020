"""The characteristics of Table 6.2 of Vredeveldt & Journee (1993) from a heel time history.

Table 6.2 lists per test: the maximum angle of heel [deg], the time required to reach zero heel
[s] (the first return to upright after the maximum) and the area below the heel curve [deg s]
(from the start to that time).
"""
from __future__ import annotations

import math

import numpy as np


def heel_metrics(t, heel_deg):
    """(max heel [deg], time to zero heel [s], area below the heel curve [deg s]) with NaN time
    and area when the heel does not come back to zero within the record."""
    t = np.asarray(t, float)
    h = np.asarray(heel_deg, float)
    k = int(np.argmax(h))
    hmax = float(h[k])
    after = np.nonzero(h[k:] <= 0.0)[0]
    if after.size == 0:
        return hmax, math.nan, math.nan
    j = k + int(after[0])
    tz = float(t[j - 1] - h[j - 1] * (t[j] - t[j - 1]) / (h[j] - h[j - 1]))
    seg = np.clip(h[:j], 0.0, None)
    area = float(np.sum(0.5 * (seg[1:] + seg[:-1]) * np.diff(t[:j])) + 0.5 * h[j - 1] * (tz - t[j - 1]))
    return hmax, tz, area
