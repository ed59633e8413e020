"""Capytaine (3-D BEM, zero speed) on a hull mesh, returned as a HydroDB: the peer of strip theory.

The hull mesh (trimesh, hull frame: keel at z = 0) is moved so that the calm waterline is z = 0
and G lies on x = y = 0 (so wave phases refer to G's horizontal position, as mjship's strip
theory), clipped to its immersed part, and given a lid on the waterplane against irregular
frequencies (Capytaine's ``generate_lid``). Coefficients are about G (``rotation_center``).
Capytaine is an optional dependency (``pip install mjship[validate]``).
"""
from __future__ import annotations

import time

import numpy as np
import xarray as xr

from mjship.conventions import DOF_NAMES, G, RHO_SEA
from mjship.errors import InputError
from mjship.hydrodb import normalise


def _capytaine():
    try:
        import capytaine as cpt
    except ImportError:
        raise ImportError("Capytaine is needed for the 3-D BEM peer: pip install 'capytaine>=2.2' "
                          "(or pip install mjship[validate])") from None
    return cpt


def capytaine_body(mesh, draft, cog, lid=True):
    """Capytaine FloatingBody of the immersed hull with rigid-body DOFs about G."""
    cpt = _capytaine()
    v = np.asarray(mesh.vertices, dtype=float) - np.array([cog[0], cog[1], draft])
    f = np.asarray(mesh.faces)
    cmesh = cpt.Mesh(v, f, name="hull")
    rc = (0.0, 0.0, float(cog[2] - draft))
    kw = {"lid_mesh": cmesh.generate_lid(z=0.0)} if lid else {}
    body = cpt.FloatingBody(mesh=cmesh, dofs=cpt.rigid_body_dofs(rotation_center=rc),
                            center_of_mass=rc, **kw).immersed_part()
    return body


def run_capytaine(mesh, draft, cog, mass, inertia, omega, wave_direction, rho=RHO_SEA, g=G,
                  lid=True, n_jobs=1):
    """Zero-speed Capytaine HydroDB of a hull: omega [rad/s], wave_direction [rad] arrays; mass
    [kg] and inertia (3x3 about G) fill ``inertia_matrix``. Returns (HydroDB, seconds, panels)."""
    cpt = _capytaine()
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if np.any(~np.isfinite(omega)) or np.any(omega <= 0):
        raise InputError("frequencies must be positive and finite", field="omega",
                         value=omega.tolist())
    body = capytaine_body(mesh, draft, cog, lid=lid)
    test = xr.Dataset(coords={"omega": omega,
                              "wave_direction": np.atleast_1d(np.asarray(wave_direction, float)),
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [rho], "g": [g]})
    t0 = time.perf_counter()
    ds = cpt.BEMSolver().fill_dataset(test, body, hydrostatics=True, n_jobs=n_jobs,
                                      progress_bar=False)
    seconds = time.perf_counter() - t0
    ds = ds.squeeze([d for d in ("rho", "g", "water_depth") if d in ds.dims], drop=False)
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[3:, 3:] = np.asarray(inertia, dtype=float)
    ds["inertia_matrix"] = (("influenced_dof", "radiating_dof"), M)
    ds = ds.assign_coords(radiating_dof=list(DOF_NAMES), influenced_dof=list(DOF_NAMES))
    ds.attrs["rotation_center"] = np.asarray(cog, dtype=float)
    ds.attrs["rotation_center_frame"] = "hull"
    ds.attrs["source"] = f"Capytaine {cpt.__version__} BEM, {body.mesh.nb_faces} immersed panels"
    ds.attrs["n_panels"] = int(body.mesh.nb_faces)
    hdb = normalise(ds, source="capytaine")
    return hdb, seconds, int(body.mesh.nb_faces)
