"""Timing of the sea kinematics hot path: 200 components at 2000 points per call (the aim:
under 2 ms per call, CPU time of one core), elevation / dynamic pressure / velocity, double
and single precision, deep and finite depth; plus a 3-hour record at one point. Double
precision elevation and pressure run the compiled kernels (mjship.waves._kernels) unless
MJSHIP_NO_NUMBA=1; ``--numpy`` adds the numpy rows for comparison. Prints figures only.

    python benchmarks/bench_waves.py [--numpy]
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

from mjship.waves import sea as sea_mod
from mjship.waves import sea_from_config

AIM = 2e-3


def per_call(f, repeat=30):
    """(wall, cpu) seconds per call, best of 3 x repeat (CPU: time.process_time)."""
    f()
    best_w = best_c = np.inf
    for _ in range(3):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(repeat):
            f()
        best_w = min(best_w, (time.perf_counter() - t0) / repeat)
        best_c = min(best_c, (time.process_time() - c0) / repeat)
    return best_w, best_c


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--numpy", action="store_true", help="also time the numpy path")
    a = ap.parse_args()
    rng = np.random.default_rng(0)
    x, y = rng.uniform(-100, 100, 2000), rng.uniform(-20, 20, 2000)
    z = rng.uniform(-10, 0, 2000)
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores (wall times scale "
          f"with it; CPU time is the figure); compiled kernels: "
          f"{'yes' if sea_mod._kernels() is not None else 'no'}")
    print(f"{'depth':>6} {'precision':>9} {'path':>8} {'call':>10} {'wall ms':>8} {'cpu ms':>8}"
          f" {'aim/cpu':>8}")
    paths = ["default"] + (["numpy"] if a.numpy else [])
    for depth in ("inf", 40.0):
        for prec in ("double", "single"):
            sea = sea_from_config({"type": "irregular", "hs": 4.0, "tp": 10.0, "n_components": 200,
                                   "spreading": "cos2s", "depth": depth, "precision": prec})
            for path in paths:
                if path == "numpy" and prec == "single":
                    continue
                saved = list(sea_mod._KERNELS)
                if path == "numpy":
                    sea_mod._KERNELS[:] = [None]
                try:
                    for name, f in (("elevation", lambda: sea.elevation(x, y, 12.3)),
                                    ("pressure", lambda: sea.pressure(x, y, z, 12.3)),
                                    ("velocity", lambda: sea.velocity(x, y, z, 12.3))):
                        w, c = per_call(f)
                        print(f"{str(depth):>6} {prec:>9} {path:>8} {name:>10} {w * 1e3:8.3f}"
                              f" {c * 1e3:8.3f} {AIM / c:8.2f}")
                finally:
                    sea_mod._KERNELS[:] = saved
    sea = sea_from_config({"type": "irregular", "hs": 4.0, "tp": 10.0, "n_components": 200})
    t = np.arange(0, 10800.0, 0.5)
    t0, c0 = time.perf_counter(), time.process_time()
    sea.elevation_series(t)
    print(f"3-hour record, 21600 samples x 200 components: {time.perf_counter() - t0:.3f} s wall"
          f" {time.process_time() - c0:.3f} s cpu")


if __name__ == "__main__":
    main()
