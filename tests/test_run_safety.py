"""Run safety: the time step against the ship's own modes, clean ends on SIGINT/SIGTERM with
the partial record, and output paths checked before the work."""
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from mjship.errors import InputError
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation
from mjship.sim import timestep

ROOT = Path(__file__).resolve().parents[1]
WIGLEY = ROOT / "assets" / "ships" / "wigley.toml"
PONTOON = ROOT / "assets" / "scenarios" / "pontoon_flooding.toml"


def decay(tmp_path, dt, plugin="linear_hydrostatics", extra="", duration=60.0, name="decay"):
    """A calm-water roll decay of the Wigley hull from 10 degrees."""
    path = tmp_path / f"{name}.toml"
    path.write_text(f'ship = "{WIGLEY}"\nduration = {duration}\ndt = {dt}\n'
                    f'record_dt = {max(dt, 0.1)}\n'
                    f'[initial]\nheel_deg = 10.0\n[[plugins]]\nname = "{plugin}"\n{extra}')
    return path


# -- 1. dt against the ship's own modes ---------------------------------------------------
@pytest.mark.parametrize("plugin", ["linear_hydrostatics", "nonlinear_hydrostatics"])
def test_calm_roll_decay_refuses_a_3_s_step(tmp_path, plugin):
    path = decay(tmp_path, 3.0, plugin)
    with pytest.raises(InputError) as exc:
        Simulation(Scenario.from_toml(path))
    msg = str(exc.value)
    assert exc.value.field == "dt" and exc.value.value == 3.0
    assert str(path) in msg and "natural period" in msg and "needs dt <=" in msg
    # the limit is a tenth of the fastest natural period, sqrt(C_ii / (M_ii + A_ii))
    sim = Simulation(Scenario.from_toml(decay(tmp_path, 0.05, plugin)))
    what, lim, _ = timestep.modes(sim)[0]
    from mjship.hydrostatics import stiffness_matrix
    C = np.diag(stiffness_matrix(sim.ship))
    M = np.r_[[sim.ship.mass] * 3, np.diag(sim.ship.inertia)] + np.diag(sim.A_inf)
    T = 2 * math.pi * np.sqrt(M[2:5] / C[2:5])
    assert lim == pytest.approx(T.min() / 10, rel=1e-12)
    assert f"{T.min():.3g} s" in what and f"{lim:.3g} s" in msg


def test_roll_period_names_roll(tmp_path):
    """With heave and pitch softer than roll (a declared restoring), the message names the roll
    period."""
    stiff = ('stiffness = [0, 0, 1e3, 1.03291431e+08, 1e3, 0]\n')
    sim = Simulation(Scenario.from_toml(decay(tmp_path, 0.05, extra=stiff)))
    T = 2 * math.pi * math.sqrt(sim.ship.inertia[0, 0] / 1.03291431e+08)
    path = decay(tmp_path, 0.2 * T, extra=stiff, name="roll")
    with pytest.raises(InputError, match=f"roll natural period {T:.3g} s needs dt <= "
                                         f"{T / 10:.3g} s"):
        Simulation(Scenario.from_toml(path))


def test_linear_damping_limit(tmp_path):
    """A heavily damped surge (no restoring): the explicit step's limit dt < 2 (M+A)/D."""
    path = tmp_path / "damped.toml"
    m = 4.0e6
    path.write_text(f'ship = "{WIGLEY}"\nduration = 10\ndt = 0.05\n'
                    '[[plugins]]\nname = "linear_hydrostatics"\n'
                    '[[plugins]]\nname = "damping"\n')
    sim = Simulation(Scenario.from_toml(path))      # no damping given: nothing to bound
    Mt = sim.ship.mass + sim.A_inf[0, 0]
    D = Mt / 0.01                                   # decay time 0.01 s
    txt = path.read_text() + f"linear = [{D}, 0, 0, 0, 0, 0]\n"
    path.write_text(txt)
    with pytest.raises(InputError, match="surge linear damping decay time"):
        Simulation(Scenario.from_toml(path))


def test_shipped_scenarios_still_pass():
    """The built-in scenarios are well inside their limits (the flooding one with its
    sloshing pendulums)."""
    for path in (ROOT / "assets" / "scenarios").glob("*.toml"):
        sim = Simulation(Scenario.from_toml(path))
        assert sim.dt <= timestep.modes(sim)[0][1]
    sim = Simulation(Scenario.from_toml(PONTOON))
    assert any("sloshing" in m[0] for m in timestep.modes(sim))


def test_hull_stiffness_cached():
    from mjship.ship import Ship
    ship = Ship.from_toml(WIGLEY)
    assert timestep.hull_stiffness(ship) is timestep.hull_stiffness(ship)
