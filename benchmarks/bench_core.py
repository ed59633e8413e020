"""Real-time factor of the core step loop.

600 s of simulated roll decay at dt = 0.02 s (30 000 steps, recorded every 0.1 s) of the box barge:
  1. linear plugins: linear hydrostatics, constant added mass, linear + quadratic damping;
  2. body-nonlinear hydrostatics on a ~2000-face hull, with the same added mass and damping.
Prints the wall time, the real-time factor (simulated s per wall s) and the time per step.
Aim: linear >= 2000x, body-nonlinear >= 200x on one core here.
"""
import time

from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation
from mjship.ship import Ship

SHIP = """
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
COMMON = """
[[plugins]]
name = "added_mass"
matrix = [1.0e6, 2.0e7, 9.0e6, 2.0e7, 1.0e9, 1.0e9]
[[plugins]]
name = "damping"
critical_fraction = [0.0, 0.0, 0.1, 0.02, 0.1, 0.0]
quadratic = [0.0, 0.0, 0.0, 1.0e8, 0.0, 0.0]
"""


def run(hydro, res):
    ship = Ship.from_toml_text(SHIP.format(res=res), file="bench_box.toml")
    sc = Scenario.from_toml_text(
        'ship = "x"\nduration = 600.0\ndt = 0.02\nrecord_dt = 0.1\n[initial]\nheel_deg = 10.0\n'
        f'[[plugins]]\nname = "{hydro}"\n' + COMMON)
    sim = Simulation(sc, ship)
    t0, c0 = time.perf_counter(), time.process_time()
    sim.run()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    n = round(sc.duration / sc.dt)
    # CPU time as well: on a shared machine the wall clock includes other processes' turns
    print(f"{hydro:24s} faces {len(ship.mesh.faces):5d}: {wall:7.3f} s wall "
          f"({sc.duration / wall:6.0f}x real time), {cpu:7.3f} s CPU ({sc.duration / cpu:6.0f}x), "
          f"{cpu / n * 1e6:6.1f} us CPU/step")
    return sc.duration / cpu


if __name__ == "__main__":
    lin = run("linear_hydrostatics", "")
    nl = run("nonlinear_hydrostatics", "n_x = 30, n_y = 7, n_z = 5")
    print(f"ratio linear / body-nonlinear: {lin / nl:.1f}")
