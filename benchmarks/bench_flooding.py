"""CPU and wall time of the DYNING pontoon flooding run (run 53, 60 s simulated; aim: <= 0.5 s CPU
on one core), with the flooding plugin on its compiled kernels (default) and on the numpy
reference path (``kernels = false``), against the MuJoCo floor (bare ``mj_step`` of the same
model for the same number of steps, measured in the same run).

Prints for both paths the run's CPU and wall time, the ratio to the floor and each plugin's
share (its force + advance calls timed around the core's step loop), then the flooding plugin's
parts per call at the run's final state, reference path and kernels.

    python benchmarks/bench_flooding.py [--duration 60] [--scenario pontoon_flooding.toml]
"""
from __future__ import annotations

import argparse
import time
import timeit

import mujoco
import numpy as np

from mjship.assets_path import asset_root
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation


def timed(obj, name, acc):
    f = getattr(obj, name)

    def wrapper(*a, **k):
        t0 = time.process_time()
        r = f(*a, **k)
        acc[0] += time.process_time() - t0
        return r
    setattr(obj, name, wrapper)


def with_kernels(sc, on):
    """The scenario with the flooding plugin's ``kernels`` parameter set."""
    pl = tuple(p._replace(params=dict(p.params, kernels=on)) if p.name == "flooding" else p
               for p in sc.plugins)
    return sc.replace(plugins=pl)


def floor(sim, n):
    """CPU seconds of n bare mj_step calls of the simulation's model from its initial state."""
    d = mujoco.MjData(sim.model)
    d.qpos[:] = sim.data.qpos
    d.qvel[:] = sim.data.qvel
    t0 = time.process_time()
    for _ in range(n):
        mujoco.mj_step(sim.model, d)
    return time.process_time() - t0


def run(sc, label):
    n = int(round(sc.duration / sc.dt))
    sim = Simulation(sc)
    Simulation(sc).run() if label == "kernels" else None      # compile / load the kernel cache
    c0, w0 = time.process_time(), time.perf_counter()
    ds = sim.run()
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    fl = floor(sim, n)
    fast = sim.plugins[sim.plugin_names.index("flooding")].fast is not None
    print(f"  {label:8s} ({'compiled' if fast else 'numpy'}): CPU {cpu:.3f} s, wall {wall:.3f} s, "
          f"{cpu / n * 1e6:.0f} us/step; MuJoCo floor {fl:.3f} s CPU, ratio {cpu / fl:.0f}x; "
          f"max heel {np.degrees(float(ds.position.sel(dof='Roll').max())):.4f} deg")
    # per-plugin split on a fresh run
    sim = Simulation(sc)
    accs = []
    for p in sim.plugins:
        acc = [0.0]
        timed(p, "force", acc)
        if p.n_states:
            timed(p, "advance", acc)
        accs.append(acc)
    c0 = time.process_time()
    sim.run()
    tot = time.process_time() - c0
    print("    " + ", ".join(f"{name} {acc[0]:.3f} s ({100 * acc[0] / tot:.0f} %)"
                             for name, acc in zip(sim.plugin_names, accs))
          + f", core (loop, MuJoCo, record) {tot - sum(a[0] for a in accs):.3f} s")
    return sim


def parts(sim):
    """Per-call CPU [us] of the flooding plugin's parts at the run's final state."""
    fl = next(p for p in sim.plugins if p.name == "flooding")
    st = sim.state()
    x = sim.states[sim.plugins.index(fl)]
    fm = fl.fm
    k = 300
    us = lambda f: timeit.timeit(f, number=k, timer=time.process_time) / k * 1e6
    snap = fm.snapshot(x, st.pos, st.R, sim.t, sim.dt)
    fm._d = None
    out = (f"levels {us(lambda: fm.cs.level(snap.n, x[:fm.nc])):.0f}, "
           f"snapshot {us(lambda: fm.snapshot(x, st.pos, st.R, sim.t, sim.dt)):.0f}, "
           f"flows {us(lambda: fm.flows(x, snap, sim.t)):.0f}, "
           f"rhs {us(lambda: fm.rhs(x, snap, sim.t)):.0f}, "
           f"step {us(lambda: fm.step(x, snap, sim.t, sim.dt)):.0f}")
    if fl.fast is not None:
        fp = fl.fast
        out += (f"\n    kernels: pose (levels, snapshot, bodies, flows + Jacobian, jet) "
                f"{us(lambda: fp.pose(x, st.pos, st.R, sim.t)):.1f}, "
                f"step {us(lambda: fp.step(x, sim.t, sim.dt)):.1f}, "
                f"outputs {us(lambda: fp.outputs(x, fl.x0)):.1f}, "
                f"plugin force {us(lambda: fl.force(sim.t, st, x)):.1f}, "
                f"plugin advance {us(lambda: fl.advance(sim.dt, sim.t, st, x)):.1f}, "
                f"plugin outputs {us(fl.outputs):.1f}")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--scenario", default="pontoon_flooding.toml")
    args = ap.parse_args()
    sc = Scenario.from_toml(asset_root() / "scenarios" / args.scenario)
    sc = sc.replace(duration=args.duration)
    n = int(round(sc.duration / sc.dt))
    print(f"{args.scenario}: {sc.duration:g} s simulated at dt = {sc.dt} ({n} steps)")
    ref = run(with_kernels(sc, False), "before")
    new = run(with_kernels(sc, True), "kernels")
    print("  flooding parts per call [us CPU], numpy reference path: " + parts(ref))
    print("  with the kernels: " + parts(new).split("\n", 1)[-1].strip())


if __name__ == "__main__":
    main()
