"""Cummins time domain in MuJoCo against the frequency domain of the same linear equations
(mjship.frequency.solve_rao with the database's A, B, C, F): pontoon, beam seas, sway and roll.
"""

import numpy as np
import pytest

from mjship import postpro
from mjship.cases import timedomain as td
from mjship.errors import InputError
from mjship.geometry import hulls
from mjship.hydrodb import load_hydrodb
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import simulate
from mjship.assets_path import asset_root

DATA = asset_root() / "hydrodb" / "capytaine"
DB = str(DATA / "pontoon_capytaine.nc")
SHIP = str(DATA / "pontoon.toml")
DOFS = ["Sway", "Heave", "Roll"]


@pytest.fixture(scope="module")
def setup():
    ds = load_hydrodb(DB)
    C = ds["hydrostatic_stiffness"].transpose("influenced_dof", "radiating_dof").values
    ship = td.linear_ship_for_hydrodb(ds, hulls.box(3.0, 2.1, 1.25), 0.625, length=3.0,
                                      beam=2.1, depth=1.25)
    # DYNING's linear roll damping kappa = 0.05 (Vredeveldt & Journee 1993, ch. 6):
    # B44 = 2 kappa sqrt(C44 I44')
    Bx = np.zeros(6)
    Bx[3] = 2 * 0.05 * np.sqrt(C[3, 3] * (ship.inertia[0, 0] + 130.0))
    return ds, C, ship, Bx


def run(setup, text_kw, **kw):
    ds, C, ship, Bx = setup
    txt = td.scenario_text(SHIP, DB, stiffness=C, damping=Bx, dofs=DOFS, **text_kw)
    sc = Scenario.from_toml_text(txt, file=str(DATA / "scenario.toml"))
    return simulate(sc, ship=ship)


def test_harmonic_fit_recovers_amplitude_phase_with_drift():
    t = np.linspace(0, 60, 6001)
    w = 1.3
    X = 0.7 * np.exp(1j * 0.4)
    x = 0.2 + 0.05 * t + (X * np.exp(-1j * w * t)).real
    Xf, rel = postpro.harmonic_fit(t, x, w, n_periods=5)
    assert Xf == pytest.approx(X, rel=1e-9)
    assert rel < 1e-9


def test_rao_sway_roll_beam_seas(setup):
    """Three frequencies (below, at and above the roll resonance): amplitude within 3 % of the
    frequency domain (the issue's largest deviation; at the lightly damped roll resonance the
    coarse database's own Ogilvie inconsistency, about 1 % in A, shows most). The 10-frequency
    set with its mean deviation is the validate check timedomain_rao_pontoon."""
    ds, C, ship, Bx = setup
    w_fd, rao_fd = td.frequency_rao(ds, np.pi / 2, ship=ship, extra_damping=np.diag(Bx))
    om = ds["omega"].values
    for i in (8, 20, 28):
        w = float(om[i])
        T = 2 * np.pi / w
        waves = {"type": "regular", "amplitude": 0.01, "omega": w, "direction_deg": 90.0,
                 "ramp": 3 * T}
        rec, sim = run(setup, dict(duration=float(max(60, 20 * T) + 10 * T), dt=0.01,
                                   waves=waves))
        X, _ = postpro.rao_from_record(rec, sim.sea, n_periods=5)
        dev = np.abs(np.abs(X) - np.abs(rao_fd[i])) / np.abs(rao_fd[i])
        assert dev[1] < 0.03, (w, "sway", dev[1])
        assert dev[3] < 0.03, (w, "roll", dev[3])
        assert dev[2] < 0.03, (w, "heave", dev[2])


def test_convolution_equals_state_space_free_decay(setup):
    recs = {}
    for form in ("statespace", "convolution"):
        rec, _ = run(setup, dict(duration=20.0, dt=0.01, form=form,
                                 initial={"heel_deg": 5.0, "heave": 0.05}))
        recs[form] = rec["displacement"].values
    a, b = recs["statespace"], recs["convolution"]
    for k, amp in ((2, 0.05), (3, np.radians(5))):
        # the fit's 0.5 % (of max |H|) error in the memory gives well under 2 % of the motion
        assert np.abs(a[:, k] - b[:, k]).max() < 0.02 * amp


def test_time_step_limits(setup):
    ds, C, ship, Bx = setup
    txt = (f'ship = "{SHIP}"\nduration = 5.0\ndt = 0.2\n[waves]\ntype = "regular"\n'
           'amplitude = 0.01\nomega = 4.0\ndirection_deg = 90.0\n'
           f'[[plugins]]\nname = "wave_excitation"\nhydrodb = "{DB}"\n')
    with pytest.raises(InputError, match="shortest wave component"):
        simulate(Scenario.from_toml_text(txt, file=str(DATA / "x.toml")), ship=ship)
    with pytest.raises(InputError, match="fitted radiation model"):
        run(setup, dict(duration=5.0, dt=0.2))


def test_headings_and_frequencies_outside_database(setup):
    ds, C, ship, Bx = setup
    wig = str(DATA / "wigley_capytaine.nc")   # heads and following seas only
    txt = td.scenario_text(SHIP, wig, 5.0, 0.01, stiffness=C, dofs=["Heave", "Pitch"],
                           waves={"type": "regular", "amplitude": 0.01, "omega": 2.0,
                                  "direction_deg": 90.0})
    with pytest.raises(InputError, match="wave directions outside"):
        simulate(Scenario.from_toml_text(txt, file=str(DATA / "x.toml")), ship=ship)
    with pytest.raises(InputError, match="frequencies outside"):
        run(setup, dict(duration=5.0, dt=0.01,
                        waves={"type": "regular", "amplitude": 0.01, "omega": 0.05,
                               "direction_deg": 90.0}))
