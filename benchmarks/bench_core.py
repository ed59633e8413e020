"""Real-time factor of the core step loop.

600 s of simulated roll decay at dt = 0.02 s (30 000 steps, recorded every 0.1 s) of the box barge:
  1. linear plugins: linear hydrostatics, constant added mass, linear + quadratic damping;
  2. body-nonlinear hydrostatics on a ~2000-face hull, with the same added mass and damping.
Each through the Python step loop and, where every plugin has a compiled form, the compiled
step (mjship.sim.fast). Prints wall and CPU time, the real-time factor (simulated s per CPU s),
the time per step, the MuJoCo floor (bare mj_step of the same model, measured in the same run)
and the ratio to it. Aims: linear >= 7500x (compiled), body-nonlinear >= 200x, one core.
"""
import time

import mujoco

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


def floor(sim, n):
    """CPU seconds of n bare mj_step calls on the run's model."""
    d = mujoco.MjData(sim.model)
    d.qpos[:] = sim.data.qpos
    c0 = time.process_time()
    for _ in range(n):
        mujoco.mj_step(sim.model, d)
    return time.process_time() - c0


def run(hydro, res, compiled=False):
    ship = Ship.from_toml_text(SHIP.format(res=res), file="bench_box.toml")
    sc = Scenario.from_toml_text(
        'ship = "x"\nduration = 600.0\ndt = 0.02\nrecord_dt = 0.1\n[initial]\nheel_deg = 10.0\n'
        f'[[plugins]]\nname = "{hydro}"\n' + COMMON)
    sim = Simulation(sc, ship, compiled=compiled)
    if compiled:
        Simulation(sc.replace(duration=1.0), ship, compiled=True).run()   # JIT cache load
    t0, c0 = time.perf_counter(), time.process_time()
    sim.run()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    n = round(sc.duration / sc.dt)
    mj = floor(sim, n)
    # CPU time as well: on a shared machine the wall clock includes other processes' turns
    label = f"{hydro}{' (compiled)' if compiled else ''}"
    print(f"{label:35s} faces {len(ship.mesh.faces):5d}: {wall:7.3f} s wall "
          f"({sc.duration / wall:6.0f}x real time), {cpu:7.3f} s CPU ({sc.duration / cpu:6.0f}x), "
          f"{cpu / n * 1e6:6.1f} us CPU/step; MuJoCo floor {mj / n * 1e6:4.2f} us/step, "
          f"x{cpu / mj:5.1f}")
    return sc.duration / cpu


if __name__ == "__main__":
    lin = run("linear_hydrostatics", "")
    fast = run("linear_hydrostatics", "", compiled=True)
    nl = run("nonlinear_hydrostatics", "n_x = 30, n_y = 7, n_z = 5")
    print(f"compiled / Python step, linear: {fast / lin:.1f}; linear / body-nonlinear: "
          f"{lin / nl:.1f}")
