"""Forward speed in the Cummins time domain: STF's speed terms on the zero-speed kernel
(the radiation plugin mjship.plugins.radiation, speed_terms = "stf") against mjship's strip
theory at speed (STF 1970, mjship.strip.strip3d): Wigley hull, head seas, Fn 0.2.
"""
import numpy as np
import pytest

from mjship import postpro
from mjship.cases import timedomain as td
from mjship.geometry import hulls
from mjship.hydrodb import matrix, save_hydrodb
from mjship.plugins.radiation import STF_L
from mjship.ship import Ship
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import simulate
from mjship.strip.strip3d import wigley_model

L_, B_, T_, KG = 10.0, 1.0, 0.625, 0.5
U = 0.2 * np.sqrt(9.81 * L_)
OMEGA = np.concatenate([np.linspace(0.1, 4.0, 40), np.linspace(4.3, 12.5, 15)])


@pytest.fixture(scope="module")
def wigley(tmp_path_factory):
    mass = 1025.0 * 4 / 9 * L_ * B_ * T_
    inertia = mass * np.array([0.35, 2.5, 2.5]) ** 2
    M = np.diag([mass] * 3 + list(inertia))
    sm = wigley_model(L_, B_, T_, cog=np.array([0.0, 0.0, KG]))
    ds = sm.hydrodb(OMEGA, np.array([np.pi]), forward_speed=[0.0, U], inertia_matrix=M)
    path = tmp_path_factory.mktemp("db") / "wigley_strip.nc"
    save_hydrodb(ds, path)
    ship = Ship(name="Wigley", mesh=hulls.wigley(L_, B_, T_, 1.0), mass=mass,
                cog=np.array([0.0, 0.0, KG]), inertia=np.diag(inertia), draft=T_,
                length=L_, beam=B_, depth=1.0)
    return ds, str(path), ship


def test_stf_terms_reproduce_strip_theory_at_speed(wigley):
    """The time-domain force for harmonic motion, with the zero-speed A0, B0 in the memory
    (K_c = B0 - i w (A0 - A_inf)), input r = (-i w + U L) X, memory of int r and the memory-free
    U (L^T A_inf - A_inf L) nu + U^2 L^T A_inf L eta, equals STF's T(U) = w^2 A + i w B."""
    ds, _, _ = wigley
    d0, dU = ds.isel(forward_speed=0), ds.isel(forward_speed=1)
    A0, B0 = matrix(d0, "added_mass")[:, 0], matrix(d0, "radiation_damping")[:, 0]
    Ainf = matrix(ds, "added_mass_inf")
    AU, BU = matrix(dU, "added_mass")[:, 0], matrix(dU, "radiation_damping")[:, 0]
    we = dU["encounter_omega"].values[:, 0]
    L = STF_L
    Binf = -U * (L.T @ Ainf - Ainf @ L)
    CU = -U ** 2 * (L.T @ Ainf @ L)
    idx = slice(2, 5, 2)   # heave, pitch
    for k in range(5, we.size - 10, 5):
        w = we[k]
        # zero-speed coefficients at the encounter frequency (linear in omega between nodes)
        a0 = np.array([[np.interp(w, OMEGA, A0[:, i, j]) for j in range(6)] for i in range(6)])
        b0 = np.array([[np.interp(w, OMEGA, B0[:, i, j]) for j in range(6)] for i in range(6)])
        Kc = b0 - 1j * w * (a0 - Ainf)
        R = -1j * w * np.eye(6) + U * L
        T_td = (w ** 2 * Ainf - Kc @ R + U * L.T @ Kc @ R / (-1j * w)
                + 1j * w * Binf - CU)
        T_db = w ** 2 * AU[k] + 1j * w * BU[k]
        scale = np.abs(T_db[idx, idx]).max()
        assert np.abs(T_td[idx, idx] - T_db[idx, idx]).max() < 0.02 * scale, w


def test_regular_waves_at_speed(wigley):
    ds, path, ship = wigley
    from mjship.frequency import solve_rao
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    Bx = np.zeros(6)   # sway, roll, yaw are not excited in head seas: damp them (see checks)
    Bx[1], Bx[3], Bx[5] = ship.mass, 2 * 0.3 * np.sqrt(C[3, 3] * ship.inertia[0, 0] * 1.5), \
        ship.inertia[2, 2]
    lock = Bx + np.array([1e12, 0, 0, 0, 0, 0])   # surge held (no surge forces in the run)
    r = solve_rao(ds, speeds=[U], headings=[np.pi], extra_damping=np.diag(lock))
    we = r["encounter_omega"].values[0, :, 0]
    rao = r["rao"].values[0, :, 0, :]
    for i in (14, 22):
        Te = 2 * np.pi / we[i]
        waves = {"type": "regular", "amplitude": 0.01, "omega": float(OMEGA[i]),
                 "direction_deg": 180.0, "ramp": 3 * Te, "frame_speed": float(U)}
        txt = td.scenario_text("wigley.toml", path, float(max(60, 20 * Te) + 10 * Te), 0.01,
                               waves, stiffness=C, damping=Bx, dofs=["Heave", "Pitch"])
        rec, sim = simulate(Scenario.from_toml_text(txt, file="x.toml"), ship=ship)
        X, _ = postpro.rao_from_record(rec, sim.sea, n_periods=5)
        for k in (2, 4):
            assert abs(abs(X[k]) / abs(rao[i][k]) - 1) < 0.01, (OMEGA[i], k)
