"""Timing of the geometry hot paths: wetted-surface pressure integration on a ~2000-face
hull per call, and the hydrostatics routines. Prints microseconds per call and ratios.

    python benchmarks/bench_geometry.py [--faces-nx 45] [--repeat 2000]
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from mjship.conventions import rotation_matrix
from mjship.geometry import hulls
from mjship.geometry.clip import WettedSurface, hydrostatic_wrench, pressure_wrench
from mjship import hydrostatics as hs

RHO, G = 1025.0, 9.81


def per_call(fn, repeat, clock=time.perf_counter):
    fn()
    best = np.inf
    for _ in range(3):                        # best of three batches: least disturbed by load
        t0 = clock()
        for _ in range(repeat):
            fn()
        best = min(best, (clock() - t0) / repeat)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--faces-nx", type=int, default=45)
    ap.add_argument("--repeat", type=int, default=2000)
    a = ap.parse_args()
    L, B, T, D = 100.0, 10.0, 6.25, 10.0
    mesh = hulls.wigley(L, B, T, D, n_x=a.faces_nx, n_z=9, n_above=2, n_deck=1)
    cog = np.array([0.0, 0.0, 5.0])
    body = mesh.vertices - cog
    faces = mesh.faces
    R = rotation_matrix(np.radians(10.0), np.radians(1.0), 0.0)
    pos = np.array([0.0, 0.0, cog[2] - T])
    ve = body @ R.T + pos
    ws = WettedSurface(body, faces)
    k, amp = 2 * np.pi / 80.0, 1.0
    eta = lambda x, y: amp * np.cos(k * x)                                     # noqa: E731
    p_wave = lambda p: RHO * G * (amp * np.exp(k * np.minimum(p[:, 2], 0)) * np.cos(k * p[:, 0])
                                  - p[:, 2])                                 # noqa: E731
    print(f"hull: Wigley {L} x {B} x {T} m, {len(faces)} faces, {len(mesh.vertices)} vertices; "
          f"pose heel 10 deg, trim 1 deg")
    rows = [
        ("WettedSurface.hydrostatic_wrench (hot path, calm)",
         lambda: ws.hydrostatic_wrench(R, pos, RHO, G)),
        ("WettedSurface.wrench (wave surface + FK pressure)",
         lambda: ws.wrench(R, pos, p_wave, eta)),
        ("clip.hydrostatic_wrench (earth vertices given)", lambda: hydrostatic_wrench(ve, faces, RHO, G, pos)),
        ("clip.pressure_wrench (wave surface + FK pressure)", lambda: pressure_wrench(ve, faces, eta, p_wave, pos)),
    ]
    base = None
    print("  (wall clock; CPU time of this process in brackets, steadier on a loaded machine)")
    for name, fn in rows:
        t = per_call(fn, a.repeat)
        cpu = per_call(fn, a.repeat, time.process_time)
        base = base or cpu
        print(f"  {name:52s} {t * 1e6:9.1f} us/call [{cpu * 1e6:7.1f} us cpu]  "
              f"({cpu / base:5.2f} x hot path)")
    mass = hs.hydrostatics(mesh, T).displacement
    heels = np.radians(np.arange(0, 91, 5.0))
    for name, fn, n in [
        ("hydrostatics(mesh, draft)", lambda: hs.hydrostatics(mesh, T), 50),
        ("equilibrium(mesh, mass, cog) with free trim",
         lambda: hs.equilibrium(mesh, mass, cog + [2, 0, 0]), 5),
        ("gz_curve 0..90 deg step 5, free trim", lambda: hs.gz_curve(mesh, mass, cog, heels), 1),
    ]:
        print(f"  {name:52s} {per_call(fn, n) * 1e3:9.2f} ms/call")


if __name__ == "__main__":
    main()
