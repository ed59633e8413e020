"""Body-nonlinear excitation (the froude_krylov plugin, mjship.plugins.froude_krylov) against the
linear model.

Small waves: hydrostatic + Froude-Krylov pressure on the instantaneous wetted mesh plus linear
diffraction reproduces the linear model (C eta + F_FK + F_diff with the box's exact stiffness).
Steep waves: the pressure integrated up to the instantaneous wave surface carries the
second-order mean (drift) force that a linear model lacks; for a floating box in beam seas it
pushes the body along the direction the waves travel (Maruo 1960: the mean drift force of a
reflecting body is rho g a^2 / 2 times the reflected fraction, down-wave) and grows as a^2.
"""

import numpy as np
import pytest

from mjship import postpro
from mjship.cases import timedomain as td
from mjship.errors import InputError
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import simulate
from mjship.assets_path import asset_root

DATA = asset_root() / "hydrodb" / "capytaine"
DB = str(DATA / "pontoon_capytaine.nc")
SHIP = str(DATA / "pontoon.toml")
DOFS = ["Sway", "Heave", "Roll"]
W = td.PONTOON_FK_OMEGA


@pytest.fixture(scope="module")
def setup():
    return td.pontoon_fk_case()


run = td.run_pontoon_fk
_drift_acceleration = postpro.drift_acceleration


def test_small_waves_converge_to_linear(setup):
    X = {}
    for exc in ("wave_excitation", "froude_krylov"):
        rec, sim = run(setup, exc, 0.005, 35.0)
        X[exc], _ = postpro.rao_from_record(rec, sim.sea, n_periods=5)
    ratio = np.abs(X["froude_krylov"][:3]) / np.abs(X["wave_excitation"][:3] + 1e-300)
    # the mesh integral of the pressure vs Capytaine's panel Froude-Krylov force: 2 %
    assert ratio[1] == pytest.approx(1.0, abs=0.02)   # sway
    assert ratio[2] == pytest.approx(1.0, abs=0.02)   # heave


def test_steep_waves_drift_down_wave_as_amplitude_squared(setup):
    acc = {}
    for a in (0.075, 0.15):      # H / lambda = 2.7 % and 5.4 %
        rec, _ = run(setup, "froude_krylov", a, 25.0)
        acc[a] = _drift_acceleration(rec, 8.0)
    rec, _ = run(setup, "wave_excitation", 0.15, 25.0, position="mean")  # the linear model
    acc_lin = _drift_acceleration(rec, 8.0)
    assert acc[0.15] > 0                              # towards +y, where the waves travel
    assert abs(acc_lin) < 0.1 * acc[0.15]             # the linear model has no mean force
    assert acc[0.15] / acc[0.075] == pytest.approx(4.0, rel=0.35)


def test_refuses_double_hydrostatics(setup):
    ship, C, Bx = setup
    txt = td.scenario_text(SHIP, DB, 1.0, 0.01, {"type": "regular", "amplitude": 0.01,
                                                 "omega": W, "direction_deg": 90.0},
                           stiffness=C, excitation="froude_krylov", dofs=DOFS)
    txt += '[[plugins]]\nname = "linear_hydrostatics"\n'
    with pytest.raises(InputError, match="do not also use"):
        simulate(Scenario.from_toml_text(txt, file=str(DATA / "x.toml")), ship=ship)


def test_dry_vertex_skipping_is_exact(setup):
    """The plugin evaluates the sea only at vertices that may be wet or on a cut face (bounds
    on how fast eta changes since its last evaluation there); the wrench equals that of a
    fresh instance that evaluates every vertex, along a moving, rolling pose in steep waves."""
    from mjship.conventions import rotation_matrix
    ship, C, Bx = setup
    waves = {"type": "irregular", "spectrum": "jonswap", "hs": 0.3, "tp": 3.5,
             "n_components": 60, "seed": 3, "direction_deg": 135.0, "omega_min": 0.45,
             "omega_max": 6.0, "ramp": 2.0, "stretching": "wheeler"}
    txt = td.scenario_text(SHIP, DB, 0.2, 0.02, waves, stiffness=C, damping=Bx, dofs=DOFS,
                           excitation="froude_krylov")
    _, sim = simulate(Scenario.from_toml_text(txt, file=str(DATA / "x.toml")), ship=ship)
    fk = next(p for p in sim.plugins if type(p).__name__ == "FroudeKrylov")
    st = sim.state()
    skipped = 0
    for k in range(60):
        t = 0.05 * k
        st.R = rotation_matrix(0.3 * np.sin(1.3 * t), 0.05 * np.sin(0.7 * t), 0.0)
        st.pos = np.array([0.02 * t, 0.1 * np.sin(t), -0.45 + 0.1 * np.cos(2 * t)])
        f = fk.force(t, st, np.zeros(0))
        skipped += int(np.sum(fk._t0 < t))
        fk._t0, saved = np.full_like(fk._t0, -np.inf), fk._t0   # a fresh, full evaluation
        f_full = fk.force(t, st, np.zeros(0))
        fk._t0 = saved
        assert np.allclose(f, f_full, rtol=1e-12, atol=1e-9 * np.abs(f_full).max()), (t, f, f_full)
    assert skipped > 0          # the bound does skip dry vertices
