"""Strip-theory timing: Wigley hull (L 100, B 16, T 6 m), 21 stations, 28 frequencies, 10 headings,
2 speeds, all 6 DOF, coefficients + RAOs; and Capytaine's time for the zero-speed part on an
~800-panel mesh. Prints wall times and their ratio (the aim is < 0.5 s for the strip job).

    python benchmarks/bench_strip.py [--no-capytaine] [--method closefit|lewis] [--grid N | --exact]
                                     [--panels P]

The time splits into the 2-D section solves (mjship.strip.section: all frequencies of a section in
one vectorised solve; stations with identical sections share it) and the strip integration +
exciting forces + 6x6 RAO solves (mjship.strip.strip3d, mjship.frequency), reported separately.
Default: sections solved on a 24-frequency grid spanning all encounter frequencies of both speeds
and interpolated (--grid 24); --exact solves every distinct encounter frequency. Wall time and the
process's CPU time (time.process_time, steadier on a shared machine) are printed; the job runs
once to warm up (imports, table set-up) and is then timed best of --repeat runs.
"""
from __future__ import annotations

import argparse
import os
import time

import mjship  # noqa: F401  (first: single-threaded BLAS must be set before numpy loads)
import numpy as np

from mjship.frequency import solve_rao
from mjship.strip.strip3d import wigley_model

L, B, T, D, KG = 100.0, 16.0, 6.0, 10.0, 5.0


def strip_job(method, grid, n_panels):
    """One full job; returns the timings (wall, CPU) and the RAO dataset."""
    omega = np.linspace(0.25, 1.6, 28)
    beta = np.radians(np.linspace(0, 180, 10))
    speeds = [0.0, 7.5]
    k = np.array([5.6, 25.0, 25.0])
    t0, c0 = time.perf_counter(), time.process_time()
    model = wigley_model(L, B, T, [0.0, 0.0, KG], n_stations=21, n_points=24, method=method,
                         n_panels=n_panels)
    V = 4 / 9 * L * B * T
    m = 1025.0 * V
    M = np.diag(np.r_[m, m, m, m * k ** 2])
    solve = model._solve
    spent = {"t": 0.0, "c": 0.0, "n": 0, "sections": 0, "freq": 0}

    def timed(w):          # time the 2-D section solves inside the job
        t, c = time.perf_counter(), time.process_time()
        out = solve(w)
        spent["t"] += time.perf_counter() - t
        spent["c"] += time.process_time() - c
        distinct = len({id(s) for s in out})
        spent["sections"] = distinct
        spent["freq"] += np.size(w)
        spent["n"] += distinct * np.size(w)
        return out

    model._solve = timed
    t1, c1 = time.perf_counter(), time.process_time()
    db = model.hydrodb(omega, beta, speeds, inertia_matrix=M, n_grid=grid)
    t_int = time.perf_counter() - t1 - spent["t"]
    c_int = time.process_time() - c1 - spent["c"]
    t2, c2 = time.perf_counter(), time.process_time()
    rao = solve_rao(db)
    t_rao, c_rao = time.perf_counter() - t2, time.process_time() - c2
    total, ctotal = time.perf_counter() - t0, time.process_time() - c0
    return {"total": (total, ctotal), "sections": (spent["t"], spent["c"]),
            "integration": (t_int, c_int), "rao": (t_rao, c_rao), "n_solves": spent["n"],
            "n_sections": spent["sections"], "n_freq": spent["freq"], "rao_ds": rao}


def capytaine_job():
    from mjship.io.capytaine import run_capytaine
    from mjship.geometry.hulls import wigley
    mesh = wigley(L, B, T, D, n_x=21, n_z=10)     # 800 immersed triangles
    m = 1025.0 * 4 / 9 * L * B * T
    I = m * np.diag([5.6, 25.0, 25.0]) ** 2
    omega = np.linspace(0.25, 1.6, 28)
    beta = np.radians(np.linspace(0, 180, 10))
    _, seconds, panels = run_capytaine(mesh, T, [0.0, 0.0, KG], m, I, omega, beta)
    return seconds, panels


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--no-capytaine", action="store_true")
    p.add_argument("--method", default="closefit", choices=("closefit", "lewis"))
    p.add_argument("--grid", type=int, default=24, help="interpolation grid size (default 24)")
    p.add_argument("--exact", action="store_true", help="solve at every encounter frequency")
    p.add_argument("--panels", type=int, default=64, help="panels per section (default 64, "
                                                          "the StripModel default)")
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    grid = None if a.exact else a.grid
    cold = strip_job(a.method, grid, a.panels)                # warm-up (reported too)
    runs = [strip_job(a.method, grid, a.panels) for _ in range(max(1, a.repeat))]
    r = min(runs, key=lambda r: r["total"][1])

    def fmt(key):
        w, c = r[key]
        return f"{w:.3f} s wall ({c:.3f} s CPU)"
    print(f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}; best of {len(runs)} "
          f"after a first run of {cold['total'][0]:.3f} s wall ({cold['total'][1]:.3f} s CPU)")
    print(f"strip theory ({a.method}, {a.panels} panels, "
          f"{'grid %d' % grid if grid else 'exact'}): total {fmt('total')}")
    per = 1e3 * r["sections"][1] / max(r["n_solves"], 1)
    print(f"  2-D section solves: {fmt('sections')}: {r['n_sections']} distinct sections of 21 "
          f"stations x {r['n_freq']} frequencies = {r['n_solves']} section-frequency solves, "
          f"{per:.2f} ms CPU each")
    print(f"  strip integration + exciting forces (cached sections): {fmt('integration')}")
    print(f"  6x6 RAO solves ({r['rao_ds']['rao'].size // 6} cells): {fmt('rao')}")
    print("  aim for the whole job: 0.5 s; a compiled strip-theory program: about 5 s")
    if not a.no_capytaine:
        sec, panels = capytaine_job()
        print(f"Capytaine zero-speed part: {sec:.1f} s on {panels} immersed panels "
              f"(28 frequencies, 10 headings)")
        print(f"ratio Capytaine (zero speed only) / strip theory (both speeds): "
              f"{sec / r['total'][0]:.1f}")


if __name__ == "__main__":
    main()
