"""The flooding plugin in the MuJoCo core: static heel against residual GZ, the pontoon run's
conservation, capsize ending a run."""
import math

import numpy as np
import pytest

from mjship.flooding.residual import residual_gz
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import simulate
from mjship.ship import Ship
from mjship.assets_path import asset_root

ASSETS = asset_root()

PONTOON_STATIC = """
[ship]
name = "pontoon with water frozen in the starboard tank"
[hull]
type = "box"
length = 3.0
beam = 2.1
depth = 1.25
[loading]
draft = 0.625
kg = 0.747
gyradius = [0.7077, 0.75, 0.75]
[[compartments]]
name = "wing_sb"
min = [-0.5, -1.05, 0.0]
max = [0.5, -0.65, 1.25]
initial_volume = 0.26
[[compartments]]
name = "wing_ps"
min = [-0.5, 0.65, 0.0]
max = [0.5, 1.05, 1.25]
"""


def _run(tmp_path, ship_text, plugins, duration, dt=0.02, limits=""):
    (tmp_path / "ship.toml").write_text(ship_text)
    sc = f"""ship = "ship.toml"
duration = {duration}
dt = {dt}
record_dt = {dt * 5}
{limits}
[[plugins]]
name = "nonlinear_hydrostatics"
{plugins}
"""
    (tmp_path / "sc.toml").write_text(sc)
    return simulate(Scenario.from_toml(tmp_path / "sc.toml"))


@pytest.mark.parametrize("mode", ["quasi_static", "pendulum"])
def test_static_heel_matches_residual_gz(tmp_path, mode):
    """Water frozen in one wing tank: the simulated ship settles at the heel where the residual
    GZ curve (ship + floodwater with its free surface, Vredeveldt & Journee 1993 eq. 26) crosses
    zero; two independent paths (MuJoCo bodies + wetted-hull pressure vs gz_curve + compartment centres)."""
    ds, sim = _run(tmp_path, PONTOON_STATIC, f"""
[[plugins]]
name = "damping"
critical_fraction = [0.0, 0.3, 0.3, 0.3, 0.3, 0.3]
[[plugins]]
name = "flooding"
sloshing = "{mode}"
damping_ratio = 0.5
""", 30.0)
    heel = float(ds.position.sel(dof="Roll")[-1])
    ship = Ship.from_toml(tmp_path / "ship.toml")
    r = residual_gz(ship, ship.compartments(), [0.26, 0.0], np.radians(np.arange(0, 31, 1.0)))
    assert math.degrees(heel) == pytest.approx(math.degrees(r.equilibrium_heel()), abs=0.05)
    assert 14.0 < math.degrees(heel) < 18.0


def test_pontoon_run_conserves_water_and_heels(tmp_path):
    """The DYNING pontoon asset (run 53): after 4 s of flooding the water in the tanks equals
    what came through the damage orifice to 1e-9, the pontoon heels to starboard (positive roll)
    and sinks."""
    text = (ASSETS / "scenarios" / "pontoon_flooding.toml").read_text()
    sc = Scenario.from_toml_text(text, file=str(ASSETS / "scenarios" / "pontoon_flooding.toml"),
                                 base_dir=ASSETS / "scenarios")
    sc = sc.replace(duration=4.0)
    ds, sim = simulate(sc)
    assert ds.attrs["event"] == "completed"
    cons = ds["out_flooding_conservation"].values
    assert np.nanmax(cons) < 1e-9
    v = ds["out_flooding_wing_sb_volume"].values
    assert v[-1] > 0.05 and ds["out_flooding_damage_flow"].values.max() > 0
    assert float(ds.position.sel(dof="Roll").max()) > math.radians(3)
    assert float(ds.displacement.sel(dof="Heave")[-1]) < -0.01


BARGE = """
[ship]
name = "tender barge with a big starboard wing tank"
[hull]
type = "box"
length = 10.0
beam = 4.0
depth = 2.0
[loading]
draft = 1.0
kg = 1.75
gyradius = [1.5, 2.5, 2.5]
[[compartments]]
name = "wing"
min = [-3.0, -2.0, 0.0]
max = [3.0, -0.5, 2.0]
air = "atmospheric"
[[openings]]
name = "hole"
type = "damage"
to = "wing"
position = [0.0, -2.0, 0.5]
diameter = 0.8
"""


def test_capsize_ends_the_run_with_the_event(tmp_path):
    ds, sim = _run(tmp_path, BARGE, """
[[plugins]]
name = "damping"
critical_fraction = [0.0, 0.0, 0.0, 0.1, 0.0, 0.0]
[[plugins]]
name = "flooding"
""", 60.0, limits="[limits]\ncapsize_roll_deg = 50.0")
    assert ds.attrs["event"] == "capsize"
    assert ds.attrs["event_time"] < 60.0
    assert abs(math.degrees(float(ds.position.sel(dof="Roll")[-1]))) > 50.0
    assert len(ds.time) > 10                      # the record up to the event is kept
