"""Real-time factors of the Cummins time domain, one core.

    python benchmarks/bench_timedomain.py [--hours 3] [--dt 0.04]

1. linear: DYNING pontoon (assets/hydrodb/capytaine), 6 DOF, JONSWAP 100 components, state-space radiation,
   linear excitation, linear hydrostatics, 3 simulated hours, through the Python step loop and
   the compiled step (mjship.sim.fast);
2. the same with the convolution form (shorter run, factor extrapolated per step);
3. body-nonlinear: Froude-Krylov + hydrostatic pressure on a ~2000-face box mesh (plus
   state-space radiation and linear diffraction), shorter run, with the sea's double and
   single precision trigonometry ([waves] precision, mjship.waves.sea).
Prints simulated seconds per wall second (real-time factor) and the per-step cost, and the CPU
time (time.process_time) of each whole run beside it (the machine is shared), and the MuJoCo
floor (bare mj_step of the same model, measured in the same run) with the ratio to it. dt 0.04 s: the
state-space fit of the pontoon database (to 14 rad/s) has its fastest mode at 14 rad/s, which
admits dt <= 0.045 s (10 steps per period, the radiation plugin mjship.plugins.radiation).
"""
from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

from mjship.assets_path import asset_root  # noqa: E402
from mjship.cases import timedomain as td  # noqa: E402
from mjship.geometry import hulls  # noqa: E402
from mjship.hydrodb import load_hydrodb  # noqa: E402
from mjship.sim.scenario import Scenario  # noqa: E402
from mjship.sim.simulation import simulate  # noqa: E402

DATA = asset_root() / "hydrodb" / "capytaine"
DB = DATA / "pontoon_capytaine.nc"
WAVES = {"type": "irregular", "spectrum": "jonswap", "hs": 0.3, "tp": 3.5, "n_components": 100,
         "seed": 3, "direction_deg": 135.0, "omega_min": 0.45, "omega_max": 6.0, "ramp": 20.0,
         "stretching": "wheeler"}


def run(mesh, duration, dt, form="statespace", excitation="wave_excitation", precision="double",
        compiled=False):
    ds = load_hydrodb(DB)
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    ship = td.linear_ship_for_hydrodb(ds, mesh, 0.625, length=3.0, beam=2.1, depth=1.25)
    Bx = np.zeros(6)
    Bx[3] = 2 * 0.05 * np.sqrt(C[3, 3] * (ship.inertia[0, 0] + 130.0))
    txt = td.scenario_text(str(DATA / "pontoon.toml"), str(DB), duration, dt,
                           dict(WAVES, precision=precision), form=form,
                           stiffness=C, damping=Bx, excitation=excitation, record_dt=0.5)
    sc = Scenario.from_toml_text(txt, file=str(DATA / "bench.toml"))
    t0, c0 = time.perf_counter(), time.process_time()
    rec, sim = simulate(sc, ship=ship, compiled=compiled)
    total, cpu = time.perf_counter() - t0, time.process_time() - c0
    steps = int(round(duration / dt))
    return sim.wall_time, total, steps, rec.attrs["event"], cpu, mujoco_floor(sim, steps)


def mujoco_floor(sim, steps):
    """CPU seconds of bare mj_step on the run's model for ``steps`` steps."""
    d = mujoco.MjData(sim.model)
    mujoco.mj_resetData(sim.model, d)
    d.qpos[:] = sim.data.qpos
    c0 = time.process_time()
    for _ in range(steps):
        mujoco.mj_step(sim.model, d)
    return time.process_time() - c0


def report(label, duration, dt, wall, total, steps, event, cpu, floor):
    # the machine is shared: CPU time of the whole run (setup included) beside the loop's wall
    print(f"{label:58s} {duration:8.0f} s sim  {wall:8.2f} s loop ({total - wall:5.1f} s setup)"
          f"  RTF {duration / wall:8.0f}x  {1e6 * wall / steps:6.1f} us/step"
          f"  (CPU {cpu:7.2f} s, RTF {duration / cpu:6.0f}x incl. setup)  [{event}]"
          f"  MuJoCo floor {1e6 * floor / steps:4.2f} us/step, x{wall / floor:5.1f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hours", type=float, default=3.0)
    ap.add_argument("--dt", type=float, default=0.04)
    ap.add_argument("--short", type=float, default=300.0, help="s simulated for 2 and 3")
    a = ap.parse_args()
    box = hulls.box(3.0, 2.1, 1.25)
    fine = hulls.box(3.0, 2.1, 1.25, n_x=21, n_y=6, n_z=15)
    print(f"dt = {a.dt} s; body-nonlinear mesh: {len(fine.faces)} faces")
    run(box, 10 * a.dt, a.dt)  # fit and cache the state space once (not timed)
    run(box, 10 * a.dt, a.dt, compiled=True)  # and load the compiled kernels
    d = a.hours * 3600
    report("linear, state space, 100 components, 6 DOF", d, a.dt, *run(box, d, a.dt))
    report("the same, compiled step", d, a.dt, *run(box, d, a.dt, compiled=True))
    report("linear, convolution", a.short, a.dt,
           *run(box, a.short, a.dt, form="convolution"))
    for prec in ("double", "single"):
        report(f"body-nonlinear FK, {len(fine.faces)} faces, {prec}-precision trig", a.short,
               a.dt, *run(fine, a.short, a.dt, excitation="froude_krylov", precision=prec))


if __name__ == "__main__":
    main()
