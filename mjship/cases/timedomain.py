"""Linear Cummins runs against the frequency domain: the reference cases that run scenarios.

:func:`scenario_text` and :func:`linear_ship_for_hydrodb` build the runs that compare the time
domain (MuJoCo with the radiation, wave_excitation and linear_hydrostatics plugins) with the
frequency-domain solution of the same linear equations (same M, A, B, C, F;
:func:`frequency_rao`); :func:`pontoon_fk_case` is the DYNING pontoon in beam seas for the
body-nonlinear Froude-Krylov comparison.
"""
from __future__ import annotations

import json

import numpy as np

from mjship.conventions import DOF_NAMES
from mjship.errors import InputError


def linear_ship_for_hydrodb(ds, hull_mesh, draft, name="hydrodb ship", length=0.0, beam=0.0,
                            depth=0.0):
    """A :class:`mjship.ship.Ship` whose mass and inertia are the HydroDB's ``inertia_matrix``
    and whose G is its rotation centre (Capytaine frame: the earth frame at equilibrium), with
    the hull mesh (hull frame, keel at z = 0) for the MuJoCo model. Used to run linear
    comparisons independent of the mesh hydrostatics (restoring from the DB's stiffness)."""
    from mjship.ship import Ship

    M = ds["inertia_matrix"].transpose("influenced_dof", "radiating_dof").sel(
        influenced_dof=list(DOF_NAMES), radiating_dof=list(DOF_NAMES)).values
    rc = np.asarray(ds.attrs["rotation_center"], float)
    frame = str(ds.attrs.get("rotation_center_frame", "capytaine mesh"))
    if "hull" in frame:
        raise InputError("needs a database in the equilibrium (Capytaine) frame",
                         field="rotation_center_frame", value=frame)
    cog = np.array([rc[0], rc[1], rc[2] + draft])
    return Ship(name=name, mesh=hull_mesh, mass=float(M[0, 0]), cog=cog, inertia=M[3:, 3:].copy(),
                draft=float(draft), length=length, beam=beam, depth=depth)


def scenario_text(ship_file, hydrodb, duration, dt, waves=None, form="statespace",
                  stiffness=None, damping=None, excitation="wave_excitation", dofs=None,
                  initial=None, extra_plugins="", record_dt=None, position=None,
                  radiation_params=None):
    """TOML text of a linear Cummins run: linear hydrostatics (the DB's or a given stiffness),
    radiation, linear (or body-nonlinear) excitation, optional extra linear damping."""
    lines = [f'ship = "{ship_file}"', f"duration = {duration}", f"dt = {dt}"]
    if record_dt:
        lines.append(f"record_dt = {record_dt}")
    if initial:
        lines.append("[initial]")
        lines += [f"{k} = {json.dumps(v)}" for k, v in initial.items()]
    if waves:
        lines.append("[waves]")
        lines += [f"{k} = {json.dumps(v)}" for k, v in waves.items()]
    dof_line = f"dofs = {json.dumps(list(dofs))}" if dofs else ""
    if excitation != "froude_krylov":
        lines += ["[[plugins]]", 'name = "linear_hydrostatics"']
        if stiffness is not None:
            lines.append(f"stiffness = {json.dumps(np.asarray(stiffness).tolist())}")
    lines += ["[[plugins]]", 'name = "radiation"', f'hydrodb = "{hydrodb}"', f'form = "{form}"',
              dof_line]
    lines += [f"{k} = {json.dumps(v)}" for k, v in (radiation_params or {}).items()]
    if waves:
        lines += ["[[plugins]]", f'name = "{excitation}"', f'hydrodb = "{hydrodb}"', dof_line]
        if position:
            lines.append(f'position = "{position}"')
    if damping is not None:
        lines += ["[[plugins]]", 'name = "damping"',
                  f"linear = {json.dumps(np.asarray(damping).tolist())}"]
    return "\n".join(lines) + "\n" + extra_plugins


def frequency_rao(ds, heading, speed=0.0, ship=None, extra_damping=None):
    """Frequency-domain RAO (mjship.frequency.solve_rao) of the same linear equations the time
    domain integrates: the database's A, B, C, F and the ship's mass matrix (M replaced so that
    both sides use one inertia). Returns (omega_e (n,), rao (n, 6))."""
    from mjship.frequency import solve_rao

    ds = ds.copy()
    if ship is not None:
        M = np.zeros((6, 6))
        M[:3, :3] = ship.mass * np.eye(3)
        M[3:, 3:] = ship.inertia
        ds["inertia_matrix"] = (("influenced_dof", "radiating_dof"), M)
        ds = ds.assign_coords(influenced_dof=list(DOF_NAMES), radiating_dof=list(DOF_NAMES))
    r = solve_rao(ds, speeds=[speed], headings=[heading], extra_damping=extra_damping)
    return (r["encounter_omega"].values[0, :, 0], r["rao"].values[0, :, 0, :])


# -- the body-nonlinear Froude-Krylov case (a test and a validate check share it) ---------

def pontoon_fk_case():
    """The DYNING pontoon (Vredeveldt & Journee 1993, ch. 6) as a linear ship on the packaged Capytaine database,
    with the box's exact hydrostatic stiffness (the mesh the Froude-Krylov plugin integrates
    over) and kappa = 0.05 roll damping. Returns (ship, C, B_extra)."""
    from mjship.assets_path import asset_root
    from mjship.conventions import G
    from mjship.geometry import hulls
    from mjship.hydrodb import load_hydrodb

    ds = load_hydrodb(asset_root() / "hydrodb" / "capytaine" / "pontoon_capytaine.nc")
    mesh = hulls.box(3.0, 2.1, 1.25, n_x=9, n_y=3, n_z=8)
    ship = linear_ship_for_hydrodb(ds, mesh, 0.625, length=3.0, beam=2.1, depth=1.25)
    rho, L, B, T, KG = 1025.0, 3.0, 2.1, 0.625, 0.8
    V = L * B * T
    C = np.zeros((6, 6))
    C[2, 2] = rho * G * L * B
    C[3, 3] = rho * G * V * (T / 2 + B ** 2 / (12 * T) - KG)
    C[4, 4] = rho * G * V * (T / 2 + L ** 2 / (12 * T) - KG)
    Bx = np.zeros(6)
    Bx[3] = 2 * 0.05 * np.sqrt(C[3, 3] * (ship.inertia[0, 0] + 130.0))
    return ship, C, Bx


PONTOON_FK_OMEGA = 3.328  # rad/s: lambda = 5.6 m, about 2.7 beams


def run_pontoon_fk(case, excitation, amplitude, duration, position="actual"):
    """Beam-sea regular-wave run of :func:`pontoon_fk_case` with the linear ("wave_excitation")
    or body-nonlinear ("froude_krylov") excitation. Returns (record, simulation)."""
    from mjship.assets_path import asset_root
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate

    ship, C, Bx = case
    data = asset_root() / "hydrodb" / "capytaine"
    T = 2 * np.pi / PONTOON_FK_OMEGA
    waves = {"type": "regular", "amplitude": amplitude, "omega": PONTOON_FK_OMEGA,
             "direction_deg": 90.0, "ramp": 3 * T, "stretching": "wheeler"}
    txt = scenario_text(str(data / "pontoon.toml"), str(data / "pontoon_capytaine.nc"), duration,
                        0.01, waves, stiffness=C, damping=Bx, dofs=["Sway", "Heave", "Roll"],
                        excitation=excitation, position=position)
    return simulate(Scenario.from_toml_text(txt, file=str(data / "x.toml")), ship=ship)
