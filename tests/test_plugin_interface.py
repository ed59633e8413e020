"""The plugin interface: contexts, per-instance names, the wrench helper, the batch form,
plugins found beside the scenario file, the immutable scenario and the example fin plugin."""
import math
import sys

import numpy as np
import pytest

import mjship
from mjship.assets_path import asset_root
from mjship.conventions import rotation_matrix
from mjship.errors import InputError
from mjship.sim.plugin import Plugin, ShipState, ShipStates
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation

BOX = asset_root() / "ships" / "box_barge.toml"
FINS = asset_root() / "examples" / "two_fins.toml"


def _scenario(body, file="<string>"):
    return Scenario.from_toml_text(f'ship = "{BOX.as_posix()}"\nduration = 0.1\ndt = 0.02\n'
                                   + body, file=file)


def test_two_fin_instances_run_with_their_own_names_and_the_closed_form_lift():
    """Two instances of the example fin plugin: bodies namespaced per label, records labelled,
    and at t = 0 each lift equals 1/2 rho U^2 A C_La sin(delta) (steady flow on a flat fin)."""
    sc = Scenario.from_toml(FINS).replace(duration=0.2)
    ds, sim = mjship.simulate(sc)
    names = [sim.model.body(i).name for i in range(sim.model.nbody)]
    assert "fin_port/fin" in names and "fin_starboard/fin" in names
    assert list(ds.plugin.values[-2:]) == ["fin_port", "fin_starboard"]
    rho, U, A, cla = sim.ship.rho, 5.0, 4.0, 3.0
    lift = 0.5 * rho * U ** 2 * A * cla * math.sin(math.radians(4.0))
    f0 = ds.force.isel(time=0)
    for label, sign in (("fin_port", 1.0), ("fin_starboard", -1.0)):
        F = f0.sel(plugin=label).values
        np.testing.assert_allclose(np.linalg.norm(F[:3]), lift, rtol=1e-12)
        assert np.sign(F[2]) == sign
        assert ds[f"out_{label}_lift"].attrs["units"] == "N"
    # opposite lifts 6 m either side of G: their roll moments add, 2 * 6 m * L cos(delta)
    roll = f0.sel(plugin=["fin_port", "fin_starboard"], dof="Roll").values.sum()
    np.testing.assert_allclose(roll, 2 * 6.0 * lift * math.cos(math.radians(4.0)), rtol=1e-12)


def test_fin_gives_no_lift_at_rest():
    sc = Scenario.from_toml(FINS).replace(duration=0.1, speed=0.0)
    ds, _ = mjship.simulate(sc)
    assert np.all(ds.force.sel(plugin=["fin_port", "fin_starboard"]).isel(time=0).values == 0)


def test_default_labels_are_numbered_and_given_labels_must_be_unique():
    sim = Simulation(_scenario('[[plugins]]\nname = "soft_mooring"\n'
                               '[[plugins]]\nname = "soft_mooring"\n'))
    assert sim.plugin_names == ["soft_mooring", "soft_mooring_2"]
    with pytest.raises(InputError, match=r"plugins\[1\].label"):
        _scenario('[[plugins]]\nname = "damping"\nlabel = "d"\n'
                  '[[plugins]]\nname = "soft_mooring"\nlabel = "d"\n')
    with pytest.raises(InputError, match=r"plugins\[0\].label"):
        _scenario('[[plugins]]\nname = "damping"\nlabel = "not a word"\n')


class TwoSameNames(Plugin):
    """Adds two bodies of one name: a clash inside one instance."""

    name = "two_same"

    def edit_spec(self, spec, ctx):
        ctx.hull.add_body(name="a")
        ctx.hull.add_body(name="a")

    def force(self, t, state, x):
        return np.zeros(6)


class Probe(Plugin):
    """Adds a site and finds it again through the setup context."""

    name = "probe"

    def edit_spec(self, spec, ctx):
        ctx.hull.add_site(name="tip", pos=[1.0, 0.0, 0.0])

    def setup(self, ctx):
        self.ctx = ctx
        self.site = ctx.id("site", "tip")

    def force(self, t, state, x):
        return np.zeros(6)


def test_names_clash_is_an_input_error_and_ids_resolve_through_the_context():
    with pytest.raises(InputError, match="repeated name"):
        Simulation(_scenario(f'[[plugins]]\nname = "{__name__}:TwoSameNames"\n'))
    sim = Simulation(_scenario(f'[[plugins]]\nname = "{__name__}:Probe"\n'
                               f'[[plugins]]\nname = "{__name__}:Probe"\n'))
    a, b = sim.plugins
    assert a.ctx.prefix == "Probe/" and b.ctx.prefix == "Probe_2/"
    assert sim.model.site(a.site).name == "Probe/tip" and sim.model.site(b.site).name == "Probe_2/tip"
    assert a.ctx.dt == 0.02 and a.ctx.sea is None and a.ctx.speed == 0.0
    with pytest.raises(KeyError):
        a.ctx.id("site", "no_such_site")


def test_module_class_is_found_beside_the_scenario_file(tmp_path, monkeypatch):
    """A user's plugin module next to the scenario, run from another folder."""
    (tmp_path / "my_push.py").write_text(
        "import numpy as np\nimport mjship\n\n"
        "class Push(mjship.Plugin):\n"
        "    def force(self, t, state, x):\n"
        "        return np.array([1.0e5, 0, 0, 0, 0, 0])\n")
    scen = tmp_path / "run.toml"
    scen.write_text(f'ship = "{BOX.as_posix()}"\nduration = 0.1\ndt = 0.02\n'
                    '[[plugins]]\nname = "my_push:Push"\n')
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    path_before = list(sys.path)
    ds, _ = mjship.simulate(scen)
    assert sys.path == path_before
    assert ds.force.sel(plugin="Push", dof="Surge").values[0] == 1.0e5
    with pytest.raises(InputError, match="cannot load plugin"):
        mjship.simulate(_scenario('[[plugins]]\nname = "no_such_module_here:Push"\n'))


def test_the_callers_scenario_is_not_changed():
    sc = _scenario("[waves]\ntype = 'regular'\namplitude = 0.5\nperiod = 8.0\nframe_speed = 2.0\n"
                   '[[plugins]]\nname = "soft_mooring"\n')
    sim = Simulation(sc)
    assert sc.speed is None and "frame_speed" in sc.waves
    assert sim.scenario.speed == 2.0 and sim.U == 2.0
    with pytest.raises(Exception):
        sc.duration = 5.0


def _state(euler, pos=(1.0, -2.0, 0.5), vel=(0.3, -0.1, 0.2), omega=(0.05, -0.02, 0.01), U=0.0):
    R = rotation_matrix(*euler)
    om = np.array(omega)
    eta = np.concatenate([np.array(pos) - [0, 0, 0.5], euler])
    nu = np.concatenate([vel, om])
    return ShipState(0.0, np.array(pos), R, np.array(euler), np.array(vel), om, R @ om, eta, nu,
                     np.zeros(6), U)


def test_wrench_of_point_forces_is_the_sum_of_r_cross_f():
    st = _state((0.3, -0.1, 0.7))
    p = np.array([[10.0, 2.0, -1.0], [-5.0, -3.0, 2.0]])
    F = np.array([[1.0e3, -2.0e3, 5.0e2], [0.0, 4.0e2, -1.0e3]])
    w = st.wrench(p, F)
    r = p @ st.R.T
    expect_m = np.cross(r[0], F[0]) + np.cross(r[1], F[1])
    np.testing.assert_allclose(w[:3], F.sum(0), rtol=1e-15)
    np.testing.assert_allclose(w[3:], expect_m, rtol=1e-13)
    np.testing.assert_allclose(st.wrench(p[0], F[0])[3:], np.cross(r[0], F[0]), rtol=1e-13)


@pytest.mark.parametrize("body", [
    '[[plugins]]\nname = "linear_hydrostatics"\n',
    '[[plugins]]\nname = "soft_mooring"\nperiods = [40.0, 50.0, 70.0]\n',
    '[[plugins]]\nname = "damping"\nlinear = [1e5, 2e5, 3e5, 4e6, 5e7, 6e7]\n'
    'quadratic = [1e4, 0, 0, 2e7, 0, 0]\n',
    '[[plugins]]\nname = "roll_damping"\nlinear = 1e7\nquadratic = 3e7\n',
    '[[plugins]]\nname = "external_force"\nforce = [1e4, 0, 0, 2e5, 0, 0]\nframe = "body"\n',
])
def test_force_batch_equals_one_force_per_member(body):
    sim = Simulation(_scenario(body))
    plugin = sim.plugins[0]
    rng = np.random.default_rng(4)
    states = [_state(tuple(rng.normal(0, 0.2, 3)), tuple(rng.normal(0, 1, 3)),
                     tuple(rng.normal(0, 0.5, 3)), tuple(rng.normal(0, 0.05, 3)))
              for _ in range(5)]
    X = np.zeros((5, plugin.n_states))
    one = np.stack([plugin.force(0.0, s, X[i]) for i, s in enumerate(states)])
    batch = plugin.force_batch(0.0, ShipStates.stack(states), X)
    np.testing.assert_allclose(batch, one, rtol=1e-12, atol=1e-9)
    assert ShipStates.stack(states).member(3).eta.tolist() == states[3].eta.tolist()


def test_public_api_names_resolve():
    for name in mjship.__all__:
        assert getattr(mjship, name) is not None
    import importlib
    for mod in (importlib.import_module("mjship.sim"), importlib.import_module("mjship.io")):
        for name in mod.__all__:
            assert getattr(mod, name) is not None
    assert issubclass(mjship.Plugin, object) and mjship.Scenario is Scenario
