"""Run safety: the time step against the ship's own modes, clean ends on SIGINT/SIGTERM with
the partial record, and output paths checked before the work."""
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from mjship.errors import InputError
from mjship.sim.scenario import Scenario
from mjship.sim.simulation import Simulation
from mjship.sim import timestep

ROOT = Path(__file__).resolve().parents[1]
WIGLEY = ROOT / "assets" / "ships" / "wigley.toml"
PONTOON = ROOT / "assets" / "scenarios" / "pontoon_flooding.toml"


def decay(tmp_path, dt, plugin="linear_hydrostatics", extra="", duration=60.0, name="decay"):
    """A calm-water roll decay of the Wigley hull from 10 degrees."""
    path = tmp_path / f"{name}.toml"
    path.write_text(f'ship = "{WIGLEY}"\nduration = {duration}\ndt = {dt}\n'
                    f'record_dt = {max(dt, 0.1)}\n'
                    f'[initial]\nheel_deg = 10.0\n[[plugins]]\nname = "{plugin}"\n{extra}')
    return path


# -- 1. dt against the ship's own modes ---------------------------------------------------
@pytest.mark.parametrize("plugin", ["linear_hydrostatics", "nonlinear_hydrostatics"])
def test_calm_roll_decay_refuses_a_3_s_step(tmp_path, plugin):
    path = decay(tmp_path, 3.0, plugin)
    with pytest.raises(InputError) as exc:
        Simulation(Scenario.from_toml(path))
    msg = str(exc.value)
    assert exc.value.field == "dt" and exc.value.value == 3.0
    assert str(path) in msg and "natural period" in msg and "needs dt <=" in msg
    # the limit is a tenth of the fastest natural period, sqrt(C_ii / (M_ii + A_ii))
    sim = Simulation(Scenario.from_toml(decay(tmp_path, 0.05, plugin)))
    what, lim, _ = timestep.modes(sim)[0]
    from mjship.hydrostatics import stiffness_matrix
    C = np.diag(stiffness_matrix(sim.ship))
    M = np.r_[[sim.ship.mass] * 3, np.diag(sim.ship.inertia)] + np.diag(sim.A_inf)
    T = 2 * math.pi * np.sqrt(M[2:5] / C[2:5])
    assert lim == pytest.approx(T.min() / 10, rel=1e-12)
    assert f"{T.min():.3g} s" in what and f"{lim:.3g} s" in msg


def test_roll_period_names_roll(tmp_path):
    """With heave and pitch softer than roll (a declared restoring), the message names the roll
    period."""
    stiff = ('stiffness = [0, 0, 1e3, 1.03291431e+08, 1e3, 0]\n')
    sim = Simulation(Scenario.from_toml(decay(tmp_path, 0.05, extra=stiff)))
    T = 2 * math.pi * math.sqrt(sim.ship.inertia[0, 0] / 1.03291431e+08)
    path = decay(tmp_path, 0.2 * T, extra=stiff, name="roll")
    with pytest.raises(InputError, match=f"roll natural period {T:.3g} s needs dt <= "
                                         f"{T / 10:.3g} s"):
        Simulation(Scenario.from_toml(path))


def test_linear_damping_limit(tmp_path):
    """A heavily damped surge (no restoring): the explicit step's limit dt < 2 (M+A)/D."""
    path = tmp_path / "damped.toml"
    m = 4.0e6
    path.write_text(f'ship = "{WIGLEY}"\nduration = 10\ndt = 0.05\n'
                    '[[plugins]]\nname = "linear_hydrostatics"\n'
                    '[[plugins]]\nname = "damping"\n')
    sim = Simulation(Scenario.from_toml(path))      # no damping given: nothing to bound
    Mt = sim.ship.mass + sim.A_inf[0, 0]
    D = Mt / 0.01                                   # decay time 0.01 s
    txt = path.read_text() + f"linear = [{D}, 0, 0, 0, 0, 0]\n"
    path.write_text(txt)
    with pytest.raises(InputError, match="surge linear damping decay time"):
        Simulation(Scenario.from_toml(path))


def test_shipped_scenarios_still_pass():
    """The built-in scenarios are well inside their limits (the flooding one with its
    sloshing pendulums)."""
    for path in (ROOT / "assets" / "scenarios").glob("*.toml"):
        sim = Simulation(Scenario.from_toml(path))
        assert sim.dt <= timestep.modes(sim)[0][1]
    sim = Simulation(Scenario.from_toml(PONTOON))
    assert any("sloshing" in m[0] for m in timestep.modes(sim))


def test_hull_stiffness_cached():
    from mjship.ship import Ship
    ship = Ship.from_toml(WIGLEY)
    assert timestep.hull_stiffness(ship) is timestep.hull_stiffness(ship)


# -- 2. SIGINT / SIGTERM end a run cleanly with the partial record ------------------------
def _long(tmp_path, duration=2.0e6):
    return decay(tmp_path, 0.05, duration=duration, name="long").read_text().replace(
        "record_dt = 0.1", "record_dt = 5.0")


def _interrupt(tmp_path, sig, extra=()):
    from mjship.io.records import load_record

    scen = tmp_path / "long.toml"
    scen.write_text(_long(tmp_path))
    out = tmp_path / "run.nc"
    env = dict(os.environ, MUJOCO_GL="egl", MPLBACKEND="Agg")
    proc = subprocess.Popen([sys.executable, "-m", "mjship.cli", "simulate", str(scen), "--out",
                             str(out), *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)
    line = proc.stderr.readline()
    assert "started" in line, line
    time.sleep(2.0)                       # stepping (the handlers are in place)
    assert proc.poll() is None
    t0 = time.perf_counter()
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=60)
    latency = time.perf_counter() - t0
    assert proc.returncode == 128 + sig, stderr
    assert "Traceback" not in stderr and "interrupted" in stderr
    ds = load_record(out)
    assert ds.attrs["event"] == "interrupted"
    assert signal.Signals(sig).name in ds.attrs["event_message"]
    t_end = float(ds.attrs["event_time"])
    assert 0 < t_end < 2.0e6 and float(ds.time[-1]) == pytest.approx(t_end)
    return ds, latency


def test_sigint_compiled_run(tmp_path):
    ds, latency = _interrupt(tmp_path, signal.SIGINT)
    assert latency < 10.0                 # the compiled loop came back to see the flag


def test_sigterm_python_loop(tmp_path):
    _interrupt(tmp_path, signal.SIGTERM, ["--python"])


def test_interrupted_video_leaves_no_mp4(tmp_path):
    _interrupt(tmp_path, signal.SIGINT, ["--video", str(tmp_path / "run.mp4")])
    assert not list(tmp_path.glob("*.mp4*")) and not list(tmp_path.glob(".*mp4*"))


def test_handlers_restored_and_chunks_do_not_change_the_record(tmp_path):
    """The compiled loop in small chunks gives the same record bit for bit; the previous
    handlers are back after the run."""
    path = decay(tmp_path, 0.05, duration=20.0)
    sim = Simulation(Scenario.from_toml(path))
    before = signal.getsignal(signal.SIGINT)
    ref = sim.run(signals=True)
    assert signal.getsignal(signal.SIGINT) is before
    sim = Simulation(Scenario.from_toml(path))
    sim.CHUNK_WALL, sim.CHUNK_MIN = 0.0, 7
    ds = sim.run()
    assert sim.compiled and ds.sizes["time"] == ref.sizes["time"] == 201
    for v in list(ref.data_vars) + ["time"]:
        np.testing.assert_array_equal(ds[v].values, ref[v].values)


# -- 3. output paths checked before the work ----------------------------------------------
def _cli(*argv):
    from mjship.cli import main
    return main(list(argv))


def test_out_in_missing_folder_fails_before_the_run(tmp_path, capsys):
    scen = decay(tmp_path, 0.05, duration=1.0e6)       # would take minutes
    t0 = time.perf_counter()
    rc = _cli("simulate", str(scen), "--out", str(tmp_path / "no" / "such" / "run.nc"))
    assert rc == 2 and time.perf_counter() - t0 < 30
    err = capsys.readouterr().err
    assert "does not exist" in err and str(tmp_path / "no" / "such") in err
    assert not (tmp_path / "no").exists()


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes anywhere")
def test_unwritable_folders(tmp_path, capsys):
    scen = decay(tmp_path, 0.05, duration=1.0e6)
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        assert _cli("simulate", str(scen), "--out", str(ro / "run.nc")) == 2
        assert _cli("simulate", str(scen), "--out", str(tmp_path / "r.nc"),
                    "--video", str(ro / "v.mp4")) == 2
        assert "not writable" in capsys.readouterr().err
    finally:
        ro.chmod(0o700)


def test_plots_and_video_paths_checked_first(tmp_path, capsys):
    scen = decay(tmp_path, 0.05, duration=1.0e6)
    (tmp_path / "file").write_text("x")
    assert _cli("simulate", str(scen), "--out", str(tmp_path / "r.nc"),
                "--plots", str(tmp_path / "file")) == 2
    assert "not a folder" in capsys.readouterr().err
    assert _cli("simulate", str(scen), "--out", str(tmp_path / "r.nc"),
                "--video", str(tmp_path / "missing" / "v.mp4")) == 2
    assert "does not exist" in capsys.readouterr().err
    assert not (tmp_path / "r.nc").exists()


def test_default_outdir_is_created(tmp_path, capsys):
    scen = decay(tmp_path, 0.05, duration=1.0)
    outdir = tmp_path / "new" / "mjship_out"
    assert _cli("simulate", str(scen), "--outdir", str(outdir)) == 0
    assert (outdir / "run.nc").exists()
