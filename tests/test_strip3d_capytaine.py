"""Strip theory against Capytaine (3-D BEM) on a small Wigley hull at zero speed in head seas,
using the stored Capytaine fixture (assets/hydrodb/capytaine/wigley_capytaine.nc, L 10, B 1, T 0.625 m,
KG 0.5 m, k_yy = 0.25 L; ~500 panels) so that no BEM runs here. The full-size side-by-side check
is ``mjship validate strip_wigley_vs_capytaine``. Tolerances as there: strip theory lacks the
3-D end effects, 5 % for lambda/L >= 2 and 10 % for 1 <= lambda/L < 2."""

import numpy as np

from mjship.frequency import solve_rao
from mjship.hydrodb import load_hydrodb
from mjship.strip.strip3d import wigley_model
from mjship.assets_path import asset_root

DATA = asset_root() / "hydrodb" / "capytaine"


def test_wigley_heave_pitch_raos_match_capytaine():
    cdb = load_hydrodb(DATA / "wigley_capytaine.nc")
    L, B, T, KG = 10.0, 1.0, 0.625, 0.5
    lam = np.array([4.0, 3.0, 2.0, 1.5, 1.0])
    omega = np.sqrt(2 * np.pi * 9.81 / (lam * L))
    cdb = cdb.interp(omega=omega, method="cubic")
    M = cdb["inertia_matrix"].transpose("influenced_dof", "radiating_dof").values
    model = wigley_model(L, B, T, [0.0, 0.0, KG], n_stations=15, n_points=16, method="closefit",
                         n_panels=24)
    sdb = model.hydrodb(omega, [np.pi], 0.0, inertia_matrix=M)
    rs = solve_rao(sdb)["rao"].isel(forward_speed=0, wave_direction=0)
    rc = solve_rao(cdb, headings=[np.pi])["rao"].isel(forward_speed=0, wave_direction=0)
    for dof in ("Heave", "Pitch"):
        dev = np.abs(np.abs(rs.sel(dof=dof).values) / np.abs(rc.sel(dof=dof).values) - 1)
        assert dev[lam >= 2].max() < 0.05, (dof, dev)
        assert dev[lam < 2].max() < 0.10, (dof, dev)
