"""Regenerate the small Capytaine 3.0 HydroDBs used by the time-domain tests (a few seconds each).

    python assets/hydrodb/capytaine/make_capytaine_dbs.py [pontoon] [wigley]

pontoon_capytaine.nc: DYNING's 3 m test pontoon (Vredeveldt & Journee 1993, ch. 6; L 3.0, B 2.1,
T 0.625, KG 0.800, k_xx = 0.337 B), all 6 DOF about G, 80 frequencies 0.1-14 rad/s (0.134 rad/s steps to 4, then
0.2 rad/s) plus omega = inf, headings 0..pi in steps of pi/4 (about 35 s on 2 cores, 190 kB).
Spacing and top frequency are set by Ogilvie's relation, A(omega) rebuilt from K(t) (2 %): with
0.59 rad/s steps above 4 rad/s and the top at 12.5 rad/s the box's surge-pitch and yaw entries
missed (2.5 %: the PCHIP interpolation of B between sparse points, and the tail above the top,
where the surge and yaw damping were still 11 % of their peaks); 0.2 rad/s steps to 12.6 rad/s
give 1.85 % (yaw) but the Ogilvie A_inf of sway is then 2.1 % off Capytaine's; to 14 rad/s the
worst entry is 1.4 % and A_inf within 1.1 %. Higher is not better on this mesh: panel radius
0.114 m is 8 panels per wavelength only up to 8.4 rad/s (Capytaine's warning), and at 16 rad/s
its damping rises again; the data above about 8 rad/s are the mesh's own smooth continuation
(consistent with its A by Kramers-Kronig, which is what the checks need), not converged values.
A mesh resolving 14 rad/s would need some 8 times the panels (minutes per frequency).
wigley_capytaine.nc: Wigley hull y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2),
L 10 m, B 1 m, T 0.625 m, KG 0.5 m, k_yy = 0.25 L, head and following seas. Both coarse meshes (about
500 immersed panels) with a lid against irregular frequencies; they are test fixtures,
not converged hydrodynamics. Meshes sit in the earth frame at equilibrium (calm waterline z = 0);
rotation_center = G there.
"""
from pathlib import Path

import numpy as np
import xarray as xr

import capytaine as cpt

HERE = Path(__file__).parent
RHO, G = 1025.0, 9.81
# denser where the damping rises; above 12.5 rad/s this coarse mesh gives irregular-frequency noise
OMEGAS = np.concatenate([np.linspace(0.1, 4.0, 30), np.linspace(4.3, 12.5, 15)])
OMEGAS_PONTOON = np.concatenate([np.linspace(0.1, 4.0, 30), np.linspace(4.2, 14.0, 50)])


def _solve(mesh, cog_earth, radii, omegas, headings, out):
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(z=0.0),
                            dofs=cpt.rigid_body_dofs(rotation_center=cog_earth),
                            center_of_mass=cog_earth).immersed_part()
    hs = body.compute_hydrostatics(rho=RHO, g=G)
    mass = hs["disp_mass"]
    test = xr.Dataset(coords={"omega": np.concatenate([omegas, [np.inf]]),
                              "wave_direction": headings,
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [RHO], "g": [G]})
    ds = cpt.BEMSolver().fill_dataset(test, body, hydrostatics=True)
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[3:, 3:] = mass * np.diag(np.asarray(radii) ** 2)
    ds["inertia_matrix"] = (("influenced_dof", "radiating_dof"), M)
    ds.attrs["rotation_center"] = np.asarray(cog_earth, float)
    ds.attrs["note"] = "mjship test fixture, coarse mesh; see assets/hydrodb/capytaine/make_capytaine_dbs.py"
    ds = ds.squeeze(drop=False)
    cpt.export_dataset(str(out), ds)
    print(out, body.mesh.nb_faces, "panels", ds.sizes)


def pontoon():
    L, B, D, T, KG = 3.0, 2.1, 1.25, 0.625, 0.800
    mesh = cpt.mesh_parallelepiped(size=(L, B, D), center=(0, 0, D / 2 - T), resolution=(18, 14, 8))
    _solve(mesh, (0.0, 0.0, KG - T), (0.337 * B, 0.25 * L, 0.25 * L),
           OMEGAS_PONTOON, np.linspace(0, np.pi, 5), HERE / "pontoon_capytaine.nc")


def wigley(L=10.0, B=1.0, T=0.625, D=1.0, KG=0.5, nx=32, nz=8):
    x = np.linspace(-L / 2, L / 2, nx + 1)
    zs = np.linspace(-T, D - T, nz + 1)
    X, Z = np.meshgrid(x, zs, indexing="ij")
    zeta = np.clip(-Z / T, 0.0, 1.0)  # wall-sided above the waterline
    Y = B / 2 * (1 - (2 * X / L) ** 2) * (1 - zeta ** 2)
    idx = np.arange((nx + 1) * (nz + 1)).reshape(nx + 1, nz + 1)
    vs = [np.stack([X, Y, Z], -1).reshape(-1, 3), np.stack([X, -Y, Z], -1).reshape(-1, 3)]
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    q = np.stack([a, b, c, d], -1).reshape(-1, 4)
    n = vs[0].shape[0]
    faces = np.concatenate([q[:, ::-1], q + n])  # port side outward, starboard mirrored
    mesh = cpt.Mesh(np.concatenate(vs), faces)
    mesh = mesh.immersed_part()
    _solve(mesh, (0.0, 0.0, KG - T), (0.35 * B, 0.25 * L, 0.25 * L),
           OMEGAS, np.array([0.0, np.pi]), HERE / "wigley_capytaine.nc")


if __name__ == "__main__":
    import sys
    which = sys.argv[1:] or ["pontoon", "wigley"]
    for name in which:
        {"pontoon": pontoon, "wigley": wigley}[name]()
