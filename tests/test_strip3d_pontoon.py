"""DYNING test pontoon (Vredeveldt & Journee 1993, Table 6.1; 3 x 2.1 x 0.625 m, KG 0.8 m, k_xx = 0.337 B)
in beam waves with Lewis sections as SEAWAY: natural roll period, long-wave sway and roll, the
table as SEAWAY computed it (relative-motion loads with relative roll), and why exact potential
flow cannot give its short-wave roll. The full comparison is ``mjship validate
strip_dyning_pontoon_table_6_1``."""

import numpy as np
import pytest

from mjship.rolldamping.equivalent import critical_roll_damping
from mjship.frequency import solve_rao
from mjship.ship import Ship
from mjship.strip.strip3d import box_model
from mjship.assets_path import asset_root

REF = asset_root() / "reference" / "dyning_table_6_1.csv"


@pytest.fixture(scope="module")
def setup():
    if not REF.exists():
        pytest.skip("reference table not available")
    ref = np.loadtxt(REF, delimiter=",", comments="#", skiprows=3, usecols=range(7))
    ship = Ship.from_toml(asset_root() / "ships" / "dyning_pontoon.toml")
    M = np.zeros((6, 6))
    M[:3, :3] = ship.mass * np.eye(3)
    M[3:, 3:] = ship.inertia
    model = box_model(3.0, 2.1, 0.625, ship.cog, n_stations=3, method="lewis", n_panels=40)
    return ref, model, M


def test_natural_roll_period_and_long_waves(setup):
    ref, model, M = setup
    w = ref[:, 0]
    db = model.hydrodb(w, [np.pi / 2], 0.0, inertia_matrix=M)
    B, wn = critical_roll_damping(db, 0.05)       # Vredeveldt & Journee: kappa = 0.05
    assert 2 * np.pi / wn == pytest.approx(5.139, rel=0.01)    # Vredeveldt & Journee: T_phi = 5.139 s
    r = solve_rao(db, extra_damping=B)["rao"].isel(forward_speed=0, wave_direction=0)
    sway = np.abs(r.sel(dof="Sway").values)
    roll = np.degrees(np.abs(r.sel(dof="Roll").values))
    low = w <= 1.0            # long waves: strip theory and SEAWAY's loads agree
    assert np.abs(sway[low] / ref[low, 1] - 1).max() < 0.05
    assert np.abs(roll[low] / ref[low, 3] - 1).max() < 0.05
    # roll phase (SEAWAY's epsilon = -Capytaine's angle) pins the damping reading kappa = 0.05
    ph = (-np.degrees(np.angle(r.sel(dof="Roll").values))) % 360
    near = w <= 1.5
    assert np.abs(ph[near] - ref[near, 5]).max() < 2.0


def test_seaway_sway_with_relative_motion_loads(setup):
    ref, model, M = setup
    w = ref[:, 0]
    db = model.hydrodb(w, [np.pi / 2], 0.0, inertia_matrix=M, diffraction="relative_motion")
    B, _ = critical_roll_damping(db, 0.05)
    sway = np.abs(solve_rao(db, extra_damping=B)["rao"].sel(dof="Sway").values[0, :, 0])
    assert np.abs(sway / ref[:, 1] - 1).max() < 0.10


def test_table_6_1_as_seaway_computed_it(setup):
    """Relative-motion loads with the section's relative roll about O (strip3d
    ``relative_motion_roll``, no fitted coefficient) against SEAWAY's sway, roll and roll phase.
    Tolerances: the issue's 10 % away from the roll resonance at every listed frequency; where
    the roll is neither resonant nor cancelling (table roll >= 15 % of its peak) 2 %, the size of
    the remaining differences in the Lewis coefficients (T_n agrees to 0.1 %, amplified by the
    dynamics) over the table's 3-digit rounding (<= 0.6 %); the phase to 1 deg (the table's
    resolution is 0.1 deg; kappa 0.05 +- 0.005 moves it by ~1.3 deg at 1 rad/s)."""
    ref, model, M = setup
    w = ref[:, 0]
    db = model.hydrodb(w, [np.pi / 2], 0.0, inertia_matrix=M, diffraction="relative_motion_roll")
    B, wn = critical_roll_damping(db, 0.05)
    r = solve_rao(db, extra_damping=B)["rao"].isel(forward_speed=0, wave_direction=0)
    sway = np.abs(r.sel(dof="Sway").values)
    roll = np.degrees(np.abs(r.sel(dof="Roll").values))
    away = np.abs(w / wn - 1) >= 0.3
    clean = away & (ref[:, 3] >= 0.15 * ref[:, 3].max())
    assert np.abs(sway / ref[:, 1] - 1).max() < 0.02
    assert np.abs(roll[away] / ref[away, 3] - 1).max() < 0.10
    assert np.abs(roll[clean] / ref[clean, 3] - 1).max() < 0.02
    ph = (-np.degrees(np.angle(r.sel(dof="Roll").values))) % 360
    assert np.abs((ph - ref[:, 5] + 180) % 360 - 180).max() < 1.0


def test_relative_roll_has_the_wave_slope_long_wave_limit():
    """xi_4* = int y xi_z dA / int y^2 dA -> the wave slope k sin(beta) as kB -> 0 (Froude's
    relative roll), and vanishes in head seas on a symmetric section."""
    model = box_model(3.0, 2.1, 0.625, [0.0, 0.0, 0.8], n_stations=3, method="lewis", n_panels=40)
    w = np.array([0.05, 0.1])
    k = w ** 2 / 9.81
    xi4 = model._mean_orbital_roll(w, np.array([np.pi / 2, np.pi / 6, np.pi]))
    assert np.allclose(xi4[:, 0, 0], 1j * k, rtol=2e-3)           # kT = 1.6e-4 .. 6.4e-4
    assert np.allclose(xi4[:, 1, 0], 1j * k * 0.5, rtol=2e-3)
    assert np.abs(xi4[:, 2]).max() < 1e-12

def test_roll_moment_obeys_haskind_newman():
    """|F_j| = sqrt(rho g^2 B_jj L / omega) in beam waves on a prismatic hull (energy flux of the
    radiated waves, Newman 1962): exact for the 2-D potential problem, so the close-fit sections
    meet it to their discretisation error (64 panels on a box with sharp corners: ~1.5 %,
    halving with 128 panels)."""
    from mjship.validate.checks_strip import haskind_newman_amplitude

    ship = Ship.from_toml(asset_root() / "ships" / "dyning_pontoon.toml")
    w = np.arange(1.0, 5.01, 0.5)
    model = box_model(3.0, 2.1, 0.625, ship.cog, n_stations=3, method="closefit", n_panels=64)
    db = model.hydrodb(w, [np.pi / 2], 0.0)
    F = np.abs(db["excitation_force"].isel(wave_direction=0).values)
    for dof, j in (("Sway", 1), ("Roll", 3)):
        hn = haskind_newman_amplitude(db, dof, 3.0)
        assert np.abs(F[:, j] / hn - 1).max() < 0.025


def test_seaway_short_wave_roll_exceeds_potential_flow_bound(setup):
    """The reason the table's roll at 4-5 rad/s cannot be matched by potential-flow wave loads:
    with the Lewis sections' own B44 and the table's sway, no roll moment within the
    Haskind-Newman bound gives SEAWAY's roll (checks_strip module docstring). The margin (> 10 %)
    is well above the ~4 % to which the Lewis model itself meets the relation."""
    from mjship.validate.checks_strip import roll_upper_bound

    ref, model, M = setup
    w = ref[:, 0]
    db = model.hydrodb(w, [np.pi / 2], 0.0, inertia_matrix=M)
    B, _ = critical_roll_damping(db, 0.05)
    bound = np.degrees(roll_upper_bound(db, B, ref[:, 1], 3.0))
    short = w >= 4.0
    assert np.all(ref[short, 3] > 1.10 * bound[short])
