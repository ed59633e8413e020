"""Recording a run: preallocated arrays filled in place each recorded step.

The Dataset is assembled once (:func:`mjship.io.records.make_record`, the one place that knows
the record's format), so a run that stops early (capsize, divergence, an error, an interrupt)
still yields everything up to that instant.
"""
from __future__ import annotations

import numpy as np

from mjship.io.records import make_record


class Recorder:
    """Arrays of one run's recorded instants.

    Parameters
    ----------
    n_max : int
        Most instants to keep (later ones are dropped).
    plugin_names : list of str
        Labels of the plugins whose forces are recorded, in order.
    units : dict, optional
        Units of the plugins' outputs (``"<plugin>_<name>" -> unit``).
    """

    def __init__(self, n_max, plugin_names, units=None):
        self.n = 0
        self.time = np.empty(n_max)
        self.qpos = np.empty((n_max, 7))
        self.qvel = np.empty((n_max, 6))
        self.force = np.empty((n_max, len(plugin_names), 6))
        self.plugin_names = list(plugin_names)
        self.outputs = {}
        self.units = dict(units or {})

    def record(self, t, qpos, qvel, forces, outputs):
        """Store one instant: time [s], free-joint qpos (7) and qvel (6), plugin forces
        (n_plugins, 6) and a dict of output values."""
        i = self.n
        if i >= self.time.size:
            return
        self.time[i] = t
        self.qpos[i] = qpos[:7]
        self.qvel[i] = qvel[:6]
        self.force[i] = forces
        for key, val in outputs.items():
            arr = self.outputs.get(key)
            if arr is None:
                arr = self.outputs[key] = np.full(self.time.size, np.nan)
            arr[i] = val
        self.n = i + 1

    def dataset(self, z_equilibrium=0.0, trim=0.0, attrs=None, sea=None):
        """The record so far as an xarray Dataset (see :mod:`mjship.io.records`)."""
        n = self.n
        return make_record(self.time[:n], self.qpos[:n], self.qvel[:n], self.force[:n],
                           self.plugin_names, {k: a[:n] for k, a in self.outputs.items()},
                           self.units, z_equilibrium, trim, attrs, sea)
