"""The simulation core: exact added mass, frames, plugin states, events, partial records."""
import math

import numpy as np
import pytest
import trimesh

from mjship.conventions import G, RHO_SEA
from mjship.errors import InputError
from mjship.sim.plugin import Plugin
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation
from mjship.ship import Ship

L, B, D, T = 100.0, 16.0, 10.0, 6.0


def box_ship():
    mesh = trimesh.creation.box([L, B, D])
    mesh.apply_translation([0, 0, D / 2])
    mass = RHO_SEA * L * B * T
    return Ship(name="box", mesh=mesh, mass=mass, cog=np.array([0.0, 0.0, 5.0]),
                inertia=mass * np.diag([6.0 ** 2, 25.0 ** 2, 25.0 ** 2]), draft=T, length=L,
                beam=B, depth=D)


class Spring(Plugin):
    """Diagonal linear springs about the equilibrium plus the static buoyancy."""
    name = "spring"

    def __init__(self, ship, params=None, scenario=None):
        super().__init__(ship, params, scenario)
        self.C = np.diag(params.get("C", [0.0] * 6))
        self.A = np.array(params.get("A", np.zeros((6, 6)).tolist()), dtype=float)

    def added_mass(self):
        return self.A

    def force(self, t, state, x):
        f = -self.C @ state.eta
        f[2] += self.ship.mass * G
        return f


def scenario(text, plugins=""):
    return Scenario.from_toml_text('ship = "none.toml"\n' + text + plugins)


def zero_up_period(t, s):
    idx = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    tc = t[idx] - s[idx] * (t[idx + 1] - t[idx]) / (s[idx + 1] - s[idx])
    return np.diff(tc).mean()


SPRING = f"""
[[plugins]]
name = "{__name__}:Spring"
C = [0, 0, {RHO_SEA * G * L * B}, 2.0e8, 0, 0]
"""


def test_heave_roll_periods_with_constant_added_mass():
    """Undamped oscillators: T = 2 pi sqrt((M + A)/C); semi-implicit Euler's period error is
    O((omega dt)^2 / 24) ~ 1e-5 here, far inside 0.1 %."""
    ship = box_ship()
    A = np.diag([0, 0, 2.0e6, 3.0e7, 0, 0]).tolist()
    sc = scenario("duration = 60\ndt = 0.01\n[initial]\nheave = 0.2\nheel_deg = 3\n",
                  SPRING + f"A = {A}\n")
    ds = Simulation(sc, ship).run()
    t = ds.time.values
    C33, C44 = RHO_SEA * G * L * B, 2.0e8
    T3 = 2 * math.pi * math.sqrt((ship.mass + 2.0e6) / C33)
    T4 = 2 * math.pi * math.sqrt((ship.inertia[0, 0] + 3.0e7) / C44)
    assert zero_up_period(t, ds.displacement.sel(dof="Heave").values) == pytest.approx(T3, rel=1e-3)
    assert zero_up_period(t, ds.displacement.sel(dof="Roll").values) == pytest.approx(T4, rel=1e-3)


def test_coupled_added_mass_has_no_lag():
    """A full (coupled) A_inf must give the acceleration of (M + A) a = F exactly, at once."""
    ship = box_ship()
    rng = np.random.default_rng(1)
    X = rng.normal(size=(6, 6))
    A = X @ X.T * 1e6
    sc = scenario("duration = 0.02\ndt = 0.01\n", f"""
[[plugins]]
name = "{__name__}:Spring"
A = {A.tolist()}
[[plugins]]
name = "external_force"
force = [1e5, -2e5, 3e5, 4e6, -5e6, 6e6]
""")
    sim = Simulation(sc, ship)
    sim.step()
    M = np.zeros((6, 6))
    M[:3, :3] = ship.mass * np.eye(3)
    M[3:, 3:] = ship.inertia
    expected = np.linalg.solve(M + A, [1e5, -2e5, 3e5, 4e6, -5e6, 6e6])
    np.testing.assert_allclose(sim.data.qacc[:6], expected, rtol=1e-9, atol=1e-12)


def test_moment_frame_mapping_at_large_heel():
    """An earth-frame moment about z on a heeled hull: MuJoCo's body-frame angular
    acceleration must equal I^-1 R^T M (the core maps earth moments to body axes)."""
    ship = box_ship()
    sc = scenario("duration = 0.01\ndt = 0.01\n[initial]\nheel_deg = 40\n", f"""
[[plugins]]
name = "{__name__}:Spring"
[[plugins]]
name = "external_force"
force = [0, 0, 0, 0, 0, 1e7]
""")
    sim = Simulation(sc, ship)
    sim.step()
    R = sim.state().R  # after the step: kinematics at the new pose, rotation barely changed
    alpha = np.linalg.solve(ship.inertia, R.T @ np.array([0, 0, 1e7]))
    np.testing.assert_allclose(sim.data.qacc[3:6], alpha, rtol=1e-6)


class Decaying(Plugin):
    """x' = -x / tau integrated by the core: checks plugin states advance each step."""
    name = "decaying"
    n_states = 1

    def initial_state(self):
        return np.ones(1)

    def force(self, t, state, x):
        f = np.zeros(6)
        f[2] = self.ship.mass * G
        return f

    def derivatives(self, t, state, x):
        return -x / 2.0

    def outputs(self):
        return {"calls": 1.0}


def test_plugin_state_integrated_with_step():
    ship = box_ship()
    sc = scenario("duration = 2.0\ndt = 0.001\n", f'[[plugins]]\nname = "{__name__}:Decaying"\n')
    sim = Simulation(sc, ship)
    ds = sim.run()
    assert sim.states[0][0] == pytest.approx(math.exp(-1.0), rel=1e-3)  # explicit Euler, O(dt)
    assert "out_Decaying_calls" in ds


class Exploding(Plugin):
    name = "exploding"

    def force(self, t, state, x):
        f = np.zeros(6)
        f[2] = self.ship.mass * G * (1.0 + (1e308 if t > 0.5 else 0.0))
        return f


class Broken(Plugin):
    name = "broken"

    def force(self, t, state, x):
        if t > 0.3:
            raise RuntimeError("plugin failed")
        f = np.zeros(6)
        f[2] = self.ship.mass * G
        return f


def test_divergence_ends_cleanly_with_record():
    sc = scenario("duration = 2.0\ndt = 0.01\n", f'[[plugins]]\nname = "{__name__}:Exploding"\n')
    ds = Simulation(sc, box_ship()).run()
    assert ds.attrs["event"] == "diverged"
    assert 0.5 < ds.attrs["event_time"] < 0.6
    assert ds.sizes["time"] >= 50 and np.all(np.isfinite(ds.position.values))


def test_capsize_event():
    sc = scenario("duration = 20.0\ndt = 0.01\n", f"""
[[plugins]]
name = "{__name__}:Spring"
[[plugins]]
name = "external_force"
force = [0, 0, 0, 5e8, 0, 0]
""")
    ds = Simulation(sc, box_ship()).run()
    assert ds.attrs["event"] == "capsize"
    assert abs(ds.position.sel(dof="Roll").values[-1]) > math.pi / 2


def test_plugin_error_keeps_partial_record():
    sc = scenario("duration = 2.0\ndt = 0.01\n", f'[[plugins]]\nname = "{__name__}:Broken"\n')
    sim = Simulation(sc, box_ship())
    with pytest.raises(RuntimeError):
        sim.run()
    assert sim.partial is not None and sim.partial.attrs["event"] == "error"
    assert sim.partial.time.values[-1] == pytest.approx(0.3, abs=0.011)


def test_scenario_errors_name_field():
    with pytest.raises(InputError, match="duratoin"):
        scenario("duratoin = 3\ndt = 0.1\nduration = 4\n")
    with pytest.raises(InputError, match="dt"):
        scenario("duration = 3\ndt = nan\n")
    with pytest.raises(InputError, match="initial.heel"):
        scenario("duration = 3\ndt = 0.1\n[initial]\nheel = 3\n")
    with pytest.raises(InputError, match="no such plugin"):
        Simulation(scenario("duration = 3\ndt = 0.1\n[[plugins]]\nname = 'nope'\n"), box_ship())
    with pytest.raises(InputError, match="plugins.damping.lineer"):
        Simulation(scenario("duration = 3\ndt = 0.1\n[[plugins]]\nname = 'damping'\n"
                            "lineer = [1,1,1,1,1,1]\n"), box_ship())


def test_record_roundtrip(tmp_path):
    from mjship.io.records import save_record as save
    import xarray as xr

    sc = scenario("duration = 1.0\ndt = 0.01\nrecord_dt = 0.1\n[initial]\nheel_deg = 5\n", SPRING)
    ds = Simulation(sc, box_ship()).run()
    assert ds.sizes["time"] == 11
    path = save(ds, tmp_path / "run.nc")
    back = xr.load_dataset(path, engine="h5netcdf")
    np.testing.assert_allclose(back.position.values, ds.position.values)
    assert back.attrs["event"] == "completed"
    assert math.degrees(back.position.sel(dof="Roll").values[0]) == pytest.approx(5.0)


def test_linear_terms_path_equals_force_path():
    """A plugin's linear_terms (summed once by the core) must give the same run as its force()."""
    from mjship.plugins.damping import Damping
    from mjship.plugins.linear_hydrostatics import LinearHydrostatics

    class ViaForce(LinearHydrostatics):
        """The same terms evaluated every step as a wrench (moment about the earth axes)."""

        def linear_terms(self):
            return None

        def force(self, t, state, x):
            q = LinearHydrostatics.linear_terms(self).generalised(state.eta, state.nu)
            return np.concatenate((q[:3], state.R @ q[3:]))

    class DampViaForce(Damping):
        def linear_terms(self):
            return None

    globals().update(ViaForce=ViaForce, DampViaForce=DampViaForce)
    C = [0, 0, RHO_SEA * G * L * B, 2.0e8, 5.0e9, 0]
    text = "duration = 20\ndt = 0.01\n[initial]\nheel_deg = 8\nheave = 0.3\n"
    runs = []
    for hyd, damp in (("linear_hydrostatics", "damping"),
                      (f"{__name__}:ViaForce", f"{__name__}:DampViaForce")):
        sc = scenario(text, f'[[plugins]]\nname = "{hyd}"\nstiffness = {C}\n'
                      f'[[plugins]]\nname = "{damp}"\nlinear = [0, 0, 1e6, 1e7, 1e8, 0]\n')
        runs.append(Simulation(sc, box_ship()).run())
    np.testing.assert_allclose(runs[0].position.values, runs[1].position.values, rtol=0,
                               atol=1e-12)
    np.testing.assert_allclose(runs[0].force.values, runs[1].force.values, rtol=1e-9, atol=1e-3)


def test_scenario_speed_moves_the_sea_frame():
    waves = "[waves]\ntype = 'regular'\namplitude = 1.0\nperiod = 8.0\ndirection_deg = 180\n"
    sc = scenario("duration = 0.1\ndt = 0.01\nspeed = 5.0\n" + waves, SPRING)
    sim = Simulation(sc, box_ship())
    assert sim.sea.frame_speed == 5.0 and sc.speed == 5.0
    sc = scenario("duration = 0.1\ndt = 0.01\nspeed = 5.0\n" + waves + "frame_speed = 3.0\n",
                  SPRING)
    with pytest.raises(InputError, match="waves.frame_speed"):
        Simulation(sc, box_ship())


def test_soft_mooring_period():
    """Surge on the soft mooring alone: T = the requested period (no other surge force)."""
    sc = scenario("duration = 200\ndt = 0.05\n[initial]\nsurge = 1.0\n", SPRING +
                  '[[plugins]]\nname = "soft_mooring"\nperiods = [40, 60, 80]\ndamping_ratio = 0\n')
    ds = Simulation(sc, box_ship()).run()
    x = ds.displacement.sel(dof="Surge").values
    assert zero_up_period(ds.time.values, x) == pytest.approx(40.0, rel=1e-3)
