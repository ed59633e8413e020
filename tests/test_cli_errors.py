"""Clear one-line errors (exit 2) and warnings of the command line for bad or unusual input:
corrupt or wrong-kind record files, mistyped [waves] values, unknown validation checks, records
without flooding, unstable ships, --omega with --hydrodb, and the validation report's Markdown."""
import math

import numpy as np
import pytest

from mjship.assets_path import asset_root
from mjship.cli import main
from mjship.errors import InputError

SHIP = asset_root() / "ships" / "dyning_pontoon.toml"


def _one_line_error(capsys, name):
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert "error" in lines[0] and name in lines[0], err
    return lines[0]


# ---- 1. corrupt or wrong-kind .nc files -------------------------------------------------------

def _hydrodb(path):
    from mjship.hydrodb import make_hydrodb, save_hydrodb

    w, b = np.array([0.5, 1.0]), np.array([np.pi])
    z = np.zeros((2, 6, 6))
    f = np.zeros((2, 1, 6), complex)
    ds = make_hydrodb(w, b, z, z, f, f, np.eye(6), np.eye(6), np.eye(6))
    save_hydrodb(ds, path)
    return path


@pytest.fixture(params=["random", "csv", "hydrodb"])
def bad_nc(request, tmp_path):
    p = tmp_path / f"bad_{request.param}.nc"
    if request.param == "random":
        p.write_bytes(np.random.default_rng(0).bytes(4096))
    elif request.param == "csv":
        p.write_text("time,roll\n0.0,0.1\n0.1,0.09\n0.2,0.07\n")
    else:
        _hydrodb(p)
    return p


@pytest.mark.parametrize("command", [
    ["render", "{f}", "--out", "{d}/v.gif", "--quiet"],
    ["plot", "{f}", "--out", "{d}/plots"],
    ["decay", "{f}"],
    ["residual-gz", "{f}", "--times", "1"],
])
def test_bad_record_files_give_one_line_errors(command, bad_nc, capsys):
    argv = [a.format(f=bad_nc, d=bad_nc.parent) for a in command]
    assert main(argv) == 2
    line = _one_line_error(capsys, str(bad_nc))
    if "hydrodb" in bad_nc.name:
        assert "HydroDB" in line


# ---- 2. typed [waves] values ---------------------------------------------------------------

REGULAR = {"type": "regular", "amplitude": 1.0, "period": 8.0}
IRREGULAR = {"type": "irregular", "hs": 2.0, "tp": 8.0}


@pytest.mark.parametrize("base, key", [(IRREGULAR, "hs"), (IRREGULAR, "tp"),
                                       (REGULAR, "amplitude"), (REGULAR, "period"),
                                       (REGULAR, "direction_deg"), (IRREGULAR, "direction_deg")])
@pytest.mark.parametrize("value", ["2", True, math.nan, -1.0])
def test_waves_numbers_are_type_checked(base, key, value):
    from mjship.waves import sea_from_config

    if key == "direction_deg" and value == -1.0:
        # a direction is an angle: -1 deg is 359 deg, not an error
        sea = sea_from_config({**base, key: value}, file="scen.toml")
        ref = sea_from_config({**base, key: 359.0}, file="scen.toml")
        assert np.allclose(np.cos(sea.direction), np.cos(ref.direction))
        assert np.allclose(np.sin(sea.direction), np.sin(ref.direction))
        return
    with pytest.raises(InputError) as err:
        sea_from_config({**base, key: value}, file="scen.toml")
    msg = str(err.value)
    assert "scen.toml" in msg and f"waves.{key}" in msg and repr(value) in msg


def test_waves_string_hs_from_a_scenario_file(tmp_path):
    from mjship.inputs import parse_toml
    from mjship.waves import sea_from_config

    p = tmp_path / "s.toml"
    for text, pattern in [('hs = "2"\ntp = 8.0', r"waves\.hs', value '2': must be a finite"),
                          ("hs = 2.0\ntp = 8.0\nramp = nan", r"waves\.ramp', value nan"),
                          ("hs = 2.0\ntp = -inf", r"waves\.tp', value -inf"),
                          ("hs = 2.0\ntp = true", r"waves\.tp', value True")]:
        p.write_text('[waves]\ntype = "irregular"\n' + text + "\n")
        table = parse_toml(p.read_text(), str(p))["waves"]
        with pytest.raises(InputError, match=pattern) as err:
            sea_from_config(table, file=p)
        assert str(p) in str(err.value)


@pytest.mark.parametrize("key, value", [("seed", 1.5), ("seed", True), ("n_components", "100"),
                                        ("rho", "1025"), ("gamma", False), ("omega_max", math.inf),
                                        ("depth", "25"), ("depth", True), ("spectrum", 3)])
def test_other_waves_fields_are_type_checked(key, value):
    from mjship.waves import sea_from_config

    with pytest.raises(InputError, match=f"waves.{key}"):
        sea_from_config({**IRREGULAR, key: value}, file="scen.toml")


def test_waves_valid_values_still_accepted():
    from mjship.waves import sea_from_config

    a = sea_from_config({**IRREGULAR, "depth": "inf", "seed": 3, "n_components": 50})
    b = sea_from_config({**IRREGULAR, "depth": math.inf, "seed": 3, "n_components": 50, "hs": 2})
    assert np.array_equal(a.amplitude, b.amplitude) and a.amplitude.size == 50


# ---- 3. unknown validation checks ------------------------------------------------------------

def test_validate_unknown_check_is_an_error(tmp_path, capsys):
    assert main(["validate", "nosuchcheck", "--out", str(tmp_path / "rep")]) == 2
    line = _one_line_error(capsys, "nosuchcheck")
    assert "available" in line or "closest" in line
    assert not (tmp_path / "rep" / "report.md").exists()


def test_validate_misspelt_check_suggests_the_closest(tmp_path):
    from mjship.validate.registry import discover

    name = sorted(discover())[0]
    typo = name[:-1] + ("x" if name[-1] != "x" else "y") + "zz"
    from mjship.validate.registry import run_checks
    with pytest.raises(InputError, match=name):
        run_checks(tmp_path / "rep", [typo])
    assert not (tmp_path / "rep").exists()


# ---- 4. residual-gz without flooding -----------------------------------------------------------

def test_residual_gz_of_a_run_without_flooding(tmp_path, capsys):
    from mjship.io.records import make_record, save_record

    t = np.linspace(0.0, 2.0, 5)
    qpos = np.zeros((5, 7))
    qpos[:, 3] = 1.0
    ds = make_record(t, qpos, np.zeros((5, 6)), np.zeros((5, 1, 6)), ["hydrostatics"],
                     attrs={"ship_toml": SHIP.read_text(), "ship_file": str(SHIP)})
    path = save_record(ds, tmp_path / "run.nc")
    assert main(["residual-gz", str(path), "--times", "1"]) == 2
    out, err = capsys.readouterr()
    assert "water []" not in out
    assert "no flooding outputs" in err and str(path) in err and len(err.splitlines()) == 1


# ---- 5. unstable ship warning -------------------------------------------------------------------

def test_hydrostatics_warns_on_negative_gm(tmp_path, capsys):
    p = tmp_path / "tender.toml"
    p.write_text(SHIP.read_text().replace("kg = 0.800", "kg = 1.000"))
    assert main(["hydrostatics", str(p), "--heel", "0:10:5"]) == 0
    out, err = capsys.readouterr()
    assert "GM_T -" in out
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "warning" in lines[0] and "GM_T" in lines[0] and "unstable" in lines[0]
    assert main(["hydrostatics", str(p), "--heel", "0:10:5", "--json"]) == 0
    assert "unstable" in capsys.readouterr().err
    assert main(["hydrostatics", str(SHIP), "--heel", "0:10:5"]) == 0
    assert capsys.readouterr().err == ""


# ---- 6. rao --hydrodb with --omega ----------------------------------------------------------

def test_rao_refuses_omega_with_hydrodb(tmp_path, capsys):
    db = _hydrodb(tmp_path / "db.nc")
    out = tmp_path / "rao.nc"
    assert main(["rao", str(SHIP), "--hydrodb", str(db), "--omega", "0.3", "1.2", "5",
                 "--out", str(out)]) == 2
    line = _one_line_error(capsys, "--omega")
    assert "--hydrodb" in line and "0.5" in line and "1" in line
    assert not out.exists()


# ---- 7. validation report Markdown -----------------------------------------------------------

def test_report_is_valid_markdown(tmp_path):
    from mjship.validate.registry import CheckResult, CheckSpec, write_report

    spec = CheckSpec("demo|check", lambda d: None, "Smith | Jones (1999)", False)
    results = [(spec, [
        CheckResult("a|b", 0.01, 0.05, True, "ratio |x| = 1"),
        CheckResult("raised", math.nan, math.nan, False, "check raised ValueError('x|y')",
                    table=[{"col|1": "v|w", "n": math.nan}]),
    ])]
    text = write_report(results, tmp_path).read_text()
    assert "nan" not in text.lower()
    rows = [ln for ln in text.splitlines() if ln.startswith("|")]
    assert rows
    for ln in rows:
        # unescaped pipes are exactly the cell separators of the header
        cells = ln.replace("\\|", "").count("|")
        assert cells in (7, 3), ln
    assert "a\\|b" in text and "Smith \\| Jones" in text
    summary = [ln for ln in rows if "raised" in ln][0]
    assert "| - | - | FAIL |" in summary
