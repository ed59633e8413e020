"""Frequency domain against time domain for a nonlinearly damped roll: the box barge
under a harmonic roll moment M0 cos(omega t), with linear + quadratic roll damping B1 p + B2 |p| p.
Frequency domain: mjship.frequency.solve_rao iterating Himeno's equivalent linear damping
(eq. 15; :class:`mjship.rolldamping.equivalent.RollDampingHook`). Time domain: MuJoCo with the
roll_damping and external_force plugins. Shared by the test and the validate check."""
from __future__ import annotations

import numpy as np
import xarray as xr

from mjship.assets_path import asset
from mjship.conventions import DOF_NAMES
from mjship.rolldamping.equivalent import RollDampingHook

SHIP = "ships/box_barge.toml"
A44 = 7.0e7
B1, B2 = 1.0e7, 5.0e7
M0 = 1.4e6


def roll_model():
    """(ship, C, omega_n): the box barge with only its vertical-plane restoring."""
    from mjship.hydrostatics import stiffness_matrix
    from mjship.ship import Ship

    ship = Ship.from_toml(asset(SHIP))
    C = np.diag(np.diag(stiffness_matrix(ship)))
    C[[0, 1, 5], [0, 1, 5]] = 0.0
    return ship, C, float(np.sqrt(C[3, 3] / (ship.inertia[0, 0] + A44)))


def frequency_domain_roll(ship, C, omegas):
    """Roll amplitude [rad] per unit moment M0 at each of omegas [rad/s] from the equivalent-linear
    frequency-domain solution (Himeno 1981 eq. 15 iterated in mjship.frequency.solve_rao)."""
    from mjship.frequency import solve_rao
    M = np.zeros((6, 6))
    M[:3, :3] = ship.mass * np.eye(3)
    M[3:, 3:] = ship.inertia
    n = omegas.size
    A = np.zeros((n, 6, 6))
    A[:, 3, 3] = A44
    F = np.zeros((n, 1, 6), complex)
    F[:, 0, 3] = M0
    dofs = list(DOF_NAMES)
    hdb = xr.Dataset(
        {"added_mass": (("omega", "radiating_dof", "influenced_dof"), A),
         "radiation_damping": (("omega", "radiating_dof", "influenced_dof"), np.zeros((n, 6, 6))),
         "excitation_force": (("omega", "wave_direction", "influenced_dof"), F),
         "inertia_matrix": (("influenced_dof", "radiating_dof"), M),
         "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), C)},
        coords={"omega": omegas, "wave_direction": [np.pi / 2], "radiating_dof": dofs,
                "influenced_dof": dofs}, attrs={"rho": ship.rho, "g": ship.g})
    bx = np.zeros((6, 6))
    bx[3, 3] = B1   # the linear part as extra damping keeps the first (linear) solve regular
    rao = solve_rao(hdb, extra_damping=bx, linearizers=[RollDampingHook(0.0, B2)], tol=1e-8)
    return np.abs(rao["rao"].sel(dof="Roll").values.ravel())


def time_domain_roll(omega, C):
    """Steady roll amplitude [rad] of the MuJoCo run under M0 cos(omega t) (last five periods)."""
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate
    diag = np.diag(C).tolist()
    text = f"""
ship = "{asset(SHIP)}"
duration = 420.0
dt = 0.02
[[plugins]]
name = "linear_hydrostatics"
stiffness = {diag}
[[plugins]]
name = "added_mass"
matrix = [0.0, 0.0, 0.0, {A44}, 0.0, 0.0]
[[plugins]]
name = "roll_damping"
linear = {B1}
quadratic = {B2}
[[plugins]]
name = "external_force"
force = [0.0, 0.0, 0.0, {M0}, 0.0, 0.0]
frame = "body"
omega = {omega}
"""
    ds = simulate(Scenario.from_toml_text(text))[0]
    t = ds["time"].values
    roll = ds["displacement"].sel(dof="Roll").values
    last = t > t[-1] - 5 * 2 * np.pi / omega
    return 0.5 * (roll[last].max() - roll[last].min())
