"""Wall time of the DYNING pontoon flooding run (run 53, 60 s simulated; aim: under 2 s here).

Prints the total wall time, the real-time factor and each plugin's share (its force + advance
calls timed around the core's step loop), then the flooding plugin's parts per step.

    python benchmarks/bench_flooding.py [--duration 60] [--scenario pontoon_flooding.toml]
"""
from __future__ import annotations

import argparse
import time
import timeit

import numpy as np

from mjship.assets_path import asset_root
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation


def timed(obj, name, acc):
    f = getattr(obj, name)

    def wrapper(*a, **k):
        t0 = time.perf_counter()
        r = f(*a, **k)
        acc[0] += time.perf_counter() - t0
        return r
    setattr(obj, name, wrapper)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--scenario", default="pontoon_flooding.toml")
    args = ap.parse_args()
    sc = Scenario.from_toml(asset_root() / "scenarios" / args.scenario)
    sc = sc.replace(duration=args.duration)

    t0 = time.perf_counter()
    sim = Simulation(sc)
    t_setup = time.perf_counter() - t0
    ds = sim.run()
    n = int(round(sc.duration / sc.dt))
    print(f"{args.scenario}: {sc.duration:g} s simulated at dt = {sc.dt} ({n} steps)")
    print(f"  setup {t_setup:.2f} s, run {sim.wall_time:.2f} s, "
          f"real-time factor {sc.duration / sim.wall_time:.1f}x, {sim.wall_time / n * 1e6:.0f} us/step")
    print(f"  max heel {np.degrees(float(ds.position.sel(dof='Roll').max())):.2f} deg")

    # per-plugin split on a fresh run
    sim = Simulation(sc)
    accs = []
    for p in sim.plugins:
        acc = [0.0]
        timed(p, "force", acc)
        if p.n_states:
            timed(p, "advance", acc)
        accs.append(acc)
    sim.run()
    tot = sim.wall_time
    for name, acc in zip(sim.plugin_names, accs):
        print(f"  {name:24s} {acc[0]:.3f} s  ({100 * acc[0] / tot:4.1f} %)")
    print(f"  {'core (MuJoCo, loop, record)':24s} {tot - sum(a[0] for a in accs):.3f} s")

    fl = next(p for p in sim.plugins if p.name == "flooding")
    st = sim.state()
    x = sim.states[sim.plugins.index(fl)]
    fm = fl.fm
    k = 300
    us = lambda f: timeit.timeit(f, number=k) / k * 1e6
    snap = fm.snapshot(x, st.pos, st.R, sim.t, sim.dt)
    print("  flooding parts per call [us]: "
          f"levels {us(lambda: fm.cs.level(snap.n, x[:fm.nc])):.0f}, "
          f"snapshot {us(lambda: fm.snapshot(x, st.pos, st.R, sim.t, sim.dt)):.0f}, "
          f"flows {us(lambda: fm.flows(x, snap, sim.t)):.0f}, "
          f"rhs {us(lambda: fm.rhs(x, snap, sim.t)):.0f}, "
          f"numpy np.add(3) {us(lambda: np.add(x, x)):.1f}")


if __name__ == "__main__":
    main()
