"""Physics checks of the step loop with the hydrostatic plugins on real ship files."""
import math

import numpy as np
import pytest

from mjship.conventions import G
from mjship.hydrostatics import gz_curve, stiffness_matrix
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation
from mjship.ship import Ship

BOX = """
[hull]
type = "box"
length = 100.0
beam = 16.0
depth = 10.0
resolution = {{ {res} }}
[loading]
draft = 6.0
kg = 5.0
gyradius = [6.0, 25.0, 25.0]
"""


def zero_up_period(t, s):
    idx = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    tc = t[idx] - s[idx] * (t[idx + 1] - t[idx]) / (s[idx + 1] - s[idx])
    return np.diff(tc).mean()


def run(ship, text):
    return Simulation(Scenario.from_toml_text('ship = "x"\n' + text), ship).run()


def test_free_decay_periods_linear_restoring():
    """Heave and roll periods 2 pi sqrt((M + A)/C) to 0.1 %. C from the hydrostatics
    module (C33 = rho g A_wp, C44 = rho g V GM); the time step makes the Euler period error
    (omega dt)^2/24 < 1e-5."""
    ship = Ship.from_toml_text(BOX.format(res=""), file="box.toml")
    C = stiffness_matrix(ship)
    A33, A44 = 9.0e6, 2.0e7
    plugins = f"""[[plugins]]\nname = "linear_hydrostatics"
[[plugins]]\nname = "added_mass"\nmatrix = [0, 0, {A33}, {A44}, 0, 0]
"""
    # separate decays: the body-frame added mass rotates with the heel, which couples a heave
    # decay to a simultaneous roll at second order
    heave = run(ship, "duration = 80.0\ndt = 0.01\n[initial]\nheave = 0.3\n" + plugins)
    roll = run(ship, "duration = 80.0\ndt = 0.01\n[initial]\nheel_deg = 4\n" + plugins)
    T3 = 2 * math.pi * math.sqrt((ship.mass + A33) / C[2, 2])
    T4 = 2 * math.pi * math.sqrt((ship.inertia[0, 0] + A44) / C[3, 3])
    z = heave.displacement.sel(dof="Heave").values
    phi = roll.displacement.sel(dof="Roll").values
    assert zero_up_period(heave.time.values, z) == pytest.approx(T3, rel=1e-3)
    assert zero_up_period(roll.time.values, phi) == pytest.approx(T4, rel=1e-3)


def test_nonlinear_hydrostatics_small_amplitude_matches_linear():
    """For small motions the wetted-surface pressure integral must reproduce C: same periods."""
    ship = Ship.from_toml_text(BOX.format(res=""), file="box.toml")
    C = stiffness_matrix(ship)
    plugin = '[[plugins]]\nname = "nonlinear_hydrostatics"\n'
    heave = run(ship, "duration = 40.0\ndt = 0.01\n[initial]\nheave = 0.01\n" + plugin)
    roll = run(ship, "duration = 40.0\ndt = 0.01\n[initial]\nheel_deg = 0.2\n" + plugin)
    T3 = 2 * math.pi * math.sqrt(ship.mass / C[2, 2])
    T4 = 2 * math.pi * math.sqrt(ship.inertia[0, 0] / C[3, 3])
    z = heave.displacement.sel(dof="Heave").values
    phi = roll.displacement.sel(dof="Roll").values
    # amplitude-dependent terms are O(amplitude^2): 1e-5 relative here; 1e-3 is the Euler margin
    assert zero_up_period(heave.time.values, z) == pytest.approx(T3, rel=1e-3)
    assert zero_up_period(roll.time.values, phi) == pytest.approx(T4, rel=1e-3)


@pytest.mark.parametrize("heel_target_deg", [12.0, 35.0])
def test_steady_heeling_moment_gives_gz_heel(heel_target_deg):
    """With body-nonlinear hydrostatics a steady heeling moment M settles at the heel
    where m g GZ(phi) = M (free sinkage and trim), to 0.2 deg. 35 deg is past deck-edge
    immersion of the box (atan(2 * 4 / 16) = 26.6 deg), where GZ is no longer wall-sided."""
    ship = Ship.from_toml_text(BOX.format(res=""), file="box.toml")
    phi = math.radians(heel_target_deg)
    gz = gz_curve(ship.mesh, ship.mass, ship.cog, np.array([phi]), rho=ship.rho).gz[0]
    M = ship.mass * G * gz
    ds = run(ship, f"""duration = 150.0\ndt = 0.02\nrecord_dt = 0.5\n
[[plugins]]\nname = "nonlinear_hydrostatics"
[[plugins]]\nname = "added_mass"\nmatrix = [0, 0, 9.0e6, 2.0e7, 1.0e9, 0]
[[plugins]]\nname = "damping"\nlinear = [0, 0, 2.0e7, 3.0e8, 3.0e10, 0]
[[plugins]]\nname = "external_force"\nforce = [0, 0, 0, {M}, 0, 0]\nramp = 20.0
""")
    roll = ds.position.sel(dof="Roll").values
    assert np.ptp(roll[-20:]) < math.radians(0.02)  # settled
    assert math.degrees(roll[-1]) == pytest.approx(heel_target_deg, abs=0.2)


def test_large_roll_decay_conserves_horizontal_momentum():
    """Hydrostatic pressure has no net horizontal force and the added mass is constant in the
    seakeeping frame, so a hull released at 15 deg heel must not drift sideways."""
    ship = Ship.from_toml_text(BOX.format(res=""), file="box.toml")
    ds = run(ship, """duration = 30.0\ndt = 0.02\n[initial]\nheel_deg = 15\nheave = 0.5\n
[[plugins]]\nname = "nonlinear_hydrostatics"
[[plugins]]\nname = "added_mass"\nmatrix = [0, 0, 9.0e6, 2.0e7, 0, 0]
""")
    assert np.abs(ds.displacement.sel(dof="Sway").values).max() < 1e-6
    assert np.abs(ds.displacement.sel(dof="Roll").values).max() == pytest.approx(math.radians(15))
