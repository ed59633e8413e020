"""Residual stability with frozen floodwater (Vredeveldt & Journee 1993, ch. 5 and Fig. 6.3).

At an instant of a flooding run the water volume in each compartment is frozen; for each heel
the water settles with its free surface horizontal and GZ_res(phi) = M_r / (rho g V), with
M_r = rho g V (KN(phi) - KG sin phi) - M_k(phi) and M_k the heeling moment of the floodwater
(Vredeveldt & Journee 1993 eq. 26; added-weight method). Angles in rad, lengths in m, hull frame.
Details: docs/theory/flooding.md ("Residual stability with frozen floodwater").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mjship.conventions import rotation_matrix


@dataclass
class ResidualGZ:
    """Residual stability curve of :func:`residual_gz` (fields commented below)."""
    heel: np.ndarray          # rad
    gz: np.ndarray            # residual lever [m], positive righting
    gz_ship: np.ndarray       # lever of the ship's weight and buoyancy alone at that displacement
    heeling_lever: np.ndarray  # M_k / (rho g V)
    volumes: np.ndarray       # frozen water volumes [m^3]
    displacement: float       # kg

    def equilibrium_heel(self):
        """Smallest heel >= 0 where GZ_res changes sign from negative to positive, or the first
        zero crossing (rad; NaN when none)."""
        g, h = self.gz, self.heel
        i = np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) <= 0)[0]
        i = i[h[i] >= 0] if np.any(h[i] >= 0) else i
        if i.size == 0:
            return float("nan")
        k = i[0]
        if g[k + 1] == g[k]:
            return float(h[k])
        return float(h[k] - g[k] * (h[k + 1] - h[k]) / (g[k + 1] - g[k]))


def residual_gz(ship, definition, volumes, heels, free_trim=True):
    """Residual GZ of ``ship`` with water ``volumes`` (m^3 per compartment) frozen."""
    from mjship.hydrostatics import gz_curve

    cs = definition.compartment_set
    vol = np.asarray(volumes, float)
    heels = np.atleast_1d(np.asarray(heels, float))
    rho, g = ship.rho, ship.g
    m_w = rho * vol
    M = ship.mass + m_w.sum()
    curve = gz_curve(ship.mesh, M, ship.cog, heels, rho=rho, free_trim=free_trim, g=g)
    lever = np.zeros(len(heels))
    for k, (phi, th) in enumerate(zip(heels, curve.trim)):
        R = rotation_matrix(phi, th, 0.0)
        c = cs.level(R[2], vol)[2]
        r = (c - ship.cog) @ R.T                    # earth-frame arm of each water centre from G
        # heeling moment of the water's weight about G, as a lever of the total displacement;
        # gz_curve's GZ is positive righting for positive heel (moment about -x), so the
        # water's moment about +x (weight -m g e_z at arm r: M_x = -r_y m g) is subtracted
        lever[k] = (-m_w * r[:, 1]).sum() / M
    gz = curve.gz - lever
    return ResidualGZ(heel=heels, gz=gz, gz_ship=curve.gz, heeling_lever=lever, volumes=vol,
                      displacement=M)
