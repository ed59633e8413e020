"""A steady heeling moment balanced by the pressure wrench on the wetted mesh gives the heel read
off the GZ curve ("steady heel from GZ"; the simulation test is the core's, this is the
static counterpart through the plugins' hot path)."""
import numpy as np
import pytest
from scipy.optimize import fsolve

from mjship import hydrostatics as hs
from mjship.conventions import rotation_matrix
from mjship.geometry import hulls
from mjship.geometry.clip import WettedSurface

RHO, G = 1025.0, 9.81


@pytest.mark.parametrize("target_deg", [8.0, 25.0])
def test_heel_under_moment_matches_gz_curve(target_deg):
    L, B, D, T, KG = 100.0, 16.0, 10.0, 6.0, 5.0
    mesh = hulls.box(L, B, D, n_x=5, n_y=2, n_z=4)
    mass = RHO * L * B * T
    cog = np.array([0.0, 0.0, KG])
    curve = hs.gz_curve(mesh, mass, cog, np.radians(np.arange(0.0, 60.1, 1.0)))
    m_heel = float(np.interp(np.radians(target_deg), curve.heel, curve.moment))
    phi_gz = curve.heel_for_moment(m_heel)

    ws = WettedSurface(mesh.vertices - cog, mesh.faces)

    def residual(u):
        z_g, phi = u
        f, m = ws.hydrostatic_wrench(rotation_matrix(phi, 0.0, 0.0), [0.0, 0.0, z_g], RHO, G)
        return [(f[2] - mass * G) / (mass * G), (m[0] + m_heel) / (mass * G * B)]

    z_g, phi = fsolve(residual, [KG - T, np.radians(target_deg) * 0.8], xtol=1e-13)
    assert np.max(np.abs(residual([z_g, phi]))) < 1e-10
    assert np.degrees(abs(phi - phi_gz)) < 0.2
    # on the exact (non-interpolated) GZ the heel is the target itself
    assert np.degrees(phi) == pytest.approx(target_deg, abs=0.2)
