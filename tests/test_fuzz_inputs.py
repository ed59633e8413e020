"""Property-based fuzzing of the input files: ship files, scenario files, meshes, [waves],
[[compartments]] / [[openings]] and plugin tables.

Each example is TOML text made from a shipped file (assets/ships, assets/scenarios) with a few
mutations (keys removed, values replaced by wrong types, extreme and non-finite values, empty
tables, unknown keys; broken mesh files), read with ``Ship.from_toml_text`` /
``Scenario.from_toml_text`` and, when it reads, run for a few time steps with ``mjship.simulate``.

Property: no Python traceback. Every failure is an :class:`InputError` or :class:`MeshError` whose
message names the file and the field (and, for an InputError with a field, the value); a run
that diverges or capsizes ends with its event, not an exception.

Deterministic (``derandomize=True``); the examples are counted (at least 1000 in all).
"""
from __future__ import annotations

import copy
import json
import math
import tempfile
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mjship
from mjship.errors import InputError, MeshError
from mjship.ship import Ship
from mjship.sim.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
SHIPS = ROOT / "assets" / "ships"
SCENARIOS = ROOT / "assets" / "scenarios"

# examples per test function (the total is asserted below)
N_SHIP, N_MESH, N_SCENARIO, N_PLUGINS, N_WAVES, N_FLOODING, N_RAW = 300, 150, 300, 300, 250, 250, 100
TOTAL = N_SHIP + N_MESH + N_SCENARIO + N_PLUGINS + N_WAVES + N_FLOODING + N_RAW
COUNT = {}
OUTCOMES = {}  # 'ok' (read and ran) / 'error' (an input error), for information

EVENTS = {"completed", "diverged", "capsize", "sinking"}


def _settings(n):
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much])


# -- TOML text from a dict (inline tables, so any nesting and any value type can be written) -----

def _str(s):
    return json.dumps(s, ensure_ascii=False).replace("\x7f", "\\u007f")


def _value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _str(v)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_str(k)} = {_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    raise TypeError(type(v))


def dumps(d):
    """TOML text of a dict: every top-level key as ``key = <inline value>``."""
    return "\n".join(f"{_str(k)} = {_value(v)}" for k, v in d.items()) + "\n"


def _load(path):
    return tomllib.loads(Path(path).read_text())


# -- mutations ---------------------------------------------------------------------------------

SPECIAL = [math.nan, math.inf, -math.inf, 0, 0.0, -0.0, -1, -1.0, 1, 1e308, -1e308, 1e-308,
           5e-324, 10 ** 18, 2 ** 63 - 1, -(2 ** 63), True, False, "", "x", "nan", "inf", "1.0",
           [], {}, [1.0, 2.0, 3.0], [math.nan] * 6, [[1, 2], [3]], {"a": 1}, [{}], ["a", 1],
           [math.inf] * 3, [0.0] * 6, [-1.0] * 6, [1e300] * 6, [[0.0] * 3] * 3]
bad_value = st.one_of(
    st.sampled_from(SPECIAL).map(copy.deepcopy),  # copies: later mutations must not touch SPECIAL
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(2 ** 63), 2 ** 63 - 1),
    st.text(max_size=6),
    st.lists(st.one_of(st.floats(), st.integers(-5, 5)), max_size=7),
    st.dictionaries(st.sampled_from(["a", "n_x", "x"]), st.integers(-3, 3), max_size=2),
)
FACTORS = [-1.0, 0.0, 1e-12, 1e-3, 0.5, 2.0, 10.0, 1e6, 1e300, math.nan, math.inf]
UNKNOWN_KEYS = ["foo", "Type", "lenght", "draft ", "", "name", "file", "value"]


def _paths(obj, out=None):
    """(container, key) for every value in nested dicts and lists."""
    out = [] if out is None else out
    items = obj.items() if isinstance(obj, dict) else enumerate(obj)
    for k, v in list(items):
        out.append((obj, k))
        if isinstance(v, (dict, list)):
            _paths(v, out)
    return out


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def mutate(draw, d, n_max=3, where=None, soft=None):
    """Apply 1..n_max random mutations to ``d`` (in place); ``where`` restricts them to the
    value of one top-level key (when present). ``soft`` mutations (drawn when None) only scale
    numbers (extreme and non-finite values of the right type), so that more files read and run."""
    if soft is None:
        soft = draw(st.integers(0, 2)) == 0
    for _ in range(draw(st.integers(1, n_max))):
        root = d
        if where is not None and isinstance(d.get(where), (dict, list)) and d[where]:
            root = d[where]
        paths = _paths(root) if root else []
        if soft:
            paths = [(c, k) for c, k in paths if _is_number(c[k])]
            if not paths:
                continue
        op = "scale" if soft else draw(st.sampled_from(
            ["delete", "bad", "bad", "scale", "unknown", "empty", "wrap"]))
        if not paths or op == "unknown":
            target = root if isinstance(root, dict) else d
            if paths and draw(st.booleans()):
                dicts = [v for c, k in paths for v in [c[k]] if isinstance(v, dict)]
                if dicts:
                    target = draw(st.sampled_from(dicts))
            target[draw(st.sampled_from(UNKNOWN_KEYS))] = draw(bad_value)
            continue
        c, k = draw(st.sampled_from(paths))
        v = c[k]
        if op == "delete":
            del c[k]
        elif op == "bad":
            c[k] = draw(bad_value)
        elif op == "scale":
            f = draw(st.sampled_from(FACTORS))
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                c[k] = draw(bad_value)
            elif isinstance(v, int) and math.isfinite(f) and abs(f) < 1e18:
                c[k] = int(v * f)
            else:
                c[k] = v * f
        elif op == "empty":
            c[k] = copy.deepcopy(draw(st.sampled_from([{}, [], ""])))
        else:
            c[k] = draw(st.sampled_from(["list", "str", "table"]))
            c[k] = [v] if c[k] == "list" else (str(v) if c[k] == "str" else {"value": v})
    return d


# -- the property --------------------------------------------------------------------------------

def _check_error(exc, file):
    """An input error names the file, the field and (InputError with a field) the value."""
    msg = str(exc)
    if exc.file is not None and exc.file != file and Path(exc.file).parent in REFERENCED:
        # a file the input names (the scenario's ship file, a spectrum table, a wave record):
        # the message names that file
        assert exc.file in msg, msg
        return
    if exc.file == "<fuzz scenario>" and exc.field == "dt":
        # the fuzz test's own scenario: a time step too long for the fuzzed ship's motions
        return
    assert file in msg, f"the message does not name the file {file}: {msg}"
    if isinstance(exc, InputError):
        assert exc.field is not None or "not valid TOML" in msg, \
            f"the message names no field: {msg}"
        if exc.field is not None:
            assert f"'{exc.field}'" in msg and "value" in msg, msg
    else:
        assert any(w in msg for w in ("hull", "compartment", "field")), \
            f"the mesh error names no field: {msg}"


def _events_ok(sim):
    assert sim.event in EVENTS, (sim.event, sim.event_message)
    if sim.event != "completed":
        assert sim.event_message, "an event without a message"


def _short(sc, steps=3):
    """The scenario cut to a few steps (the fuzzed duration has been validated already)."""
    dt = sc.dt
    return sc.replace(duration=steps * dt, record_dt=min(sc.record_dt, steps * dt))


def outcome(fn, file):
    """Run ``fn``; an InputError / MeshError is checked (returned as 'error'), anything else
    propagates (a failure of the property)."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            fn()
    except (InputError, MeshError) as exc:
        _check_error(exc, file)
        OUTCOMES["error"] = OUTCOMES.get("error", 0) + 1
        return "error"
    OUTCOMES["ok"] = OUTCOMES.get("ok", 0) + 1
    return "ok"


def _count(name):
    COUNT[name] = COUNT.get(name, 0) + 1


def _run_ship_text(text, file, base, plugins=("linear_hydrostatics",)):
    def go():
        ship = Ship.from_toml_text(text, file=file, base_dir=base)
        if ship.compartments_raw or ship.openings_raw:
            ship.compartments()
        body = {"ship": "unused.toml", "duration": 3 * 0.02, "dt": 0.02,
                "plugins": [{"name": p} for p in plugins]}
        sc = Scenario.from_toml_text(dumps(body), file="<fuzz scenario>", base_dir=base)
        _, sim = mjship.simulate(sc, ship=ship)
        _events_ok(sim)
    return outcome(go, file)


# -- shared fixtures ---------------------------------------------------------------------------

_TMP = Path(tempfile.mkdtemp(prefix="mjship_fuzz_"))
# folders of the files that inputs refer to (errors there name that file)
REFERENCED = {_TMP, _TMP.parent / "ships", SHIPS}
_SHIP_CACHE = {}


def _ship(name):
    if name not in _SHIP_CACHE:
        _SHIP_CACHE[name] = Ship.from_toml(SHIPS / name)
    return _SHIP_CACHE[name]


BASE_SHIPS = {n: _load(SHIPS / n) for n in ("box_barge.toml", "wigley.toml",
                                              "dyning_pontoon_damaged.toml")}
LEWIS = {"ship": {"name": "Lewis"},
         "hull": {"type": "lewis", "length": 100.0, "beam": 16.0, "depth": 10.0, "draft": 6.0,
                  "cb": 0.6, "cm": 0.95, "resolution": {"n_x": 11, "n_z": 4}},
         "loading": {"displacement": 5.0e6, "kg": 5.0, "lcg": 0.0,
                     "inertia": [[2.0e8, 0, 0], [0, 3.0e9, 0], [0, 0, 3.1e9]]}}
BASE_SHIPS["lewis"] = LEWIS
# the Wigley hull at a coarse resolution (the shipped one: 41 x 10 stations)
BASE_SHIPS["wigley.toml"]["hull"]["resolution"] = {"n_x": 11, "n_z": 4}


# -- 1. ship files -------------------------------------------------------------------------------

@st.composite
def ship_texts(draw):
    name = draw(st.sampled_from(sorted(BASE_SHIPS)))
    d = mutate(draw, copy.deepcopy(BASE_SHIPS[name]), where=draw(st.sampled_from(
        [None, "hull", "loading", "ship", "compartments", "openings"])))
    if draw(st.integers(0, 9)) == 0:  # whole sections removed or of the wrong kind
        d[draw(st.sampled_from(["hull", "loading", "ship", "appendages", "compartments",
                                "openings"]))] = draw(bad_value)
    return dumps(d)


@_settings(N_SHIP)
@given(ship_texts())
def _fuzz_ship(text):
    _count("ship")
    _run_ship_text(text, "fuzz_ship.toml", _TMP)


def test_fuzz_ship_files():
    _fuzz_ship()
    assert COUNT["ship"] >= N_SHIP


# -- 2. mesh hulls -------------------------------------------------------------------------------

def _box_mesh():
    from mjship.geometry import hulls
    m = hulls.box(20.0, 6.0, 4.0, n_x=3, n_y=1, n_z=1)
    return np.asarray(m.vertices, float), np.asarray(m.faces, int)


def _write_stl(path, tri, binary):
    if binary:
        import struct
        with open(path, "wb") as f:
            f.write(b"\0" * 80 + struct.pack("<I", len(tri)))
            for t in tri:
                f.write(struct.pack("<12fH", 0, 0, 0, *t.ravel(), 0))
    else:
        lines = ["solid fuzz"]
        for t in tri:
            lines += ["facet normal 0 0 0", "outer loop",
                      *(f"vertex {x!r} {y!r} {z!r}" for x, y, z in t), "endloop", "endfacet"]
        Path(path).write_text("\n".join(lines + ["endsolid fuzz"]) + "\n")


def _write_obj(path, v, f):
    text = "".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in v)
    text += "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)
    Path(path).write_text(text)


BREAKS = ["none", "open", "zero_area", "inverted", "one_flipped", "nan_vertex", "inf_vertex",
          "garbage", "empty", "truncated", "huge", "tiny", "below_keel", "duplicate_face",
          "single_triangle", "bad_index"]


@st.composite
def mesh_cases(draw):
    v, f = _box_mesh()
    v = v.copy()
    f = f.copy()
    brk = draw(st.sampled_from(BREAKS))
    fmt = draw(st.sampled_from(["stl", "stl_binary", "obj", "ply", "txt"]))
    raw = None
    if brk == "open":
        f = np.delete(f, draw(st.integers(0, len(f) - 1)), axis=0)
    elif brk == "zero_area":
        i = draw(st.integers(0, len(f) - 1))
        f = np.vstack([f, [f[i, 0], f[i, 1], f[i, 1]]])
    elif brk == "inverted":
        f = f[:, ::-1]
    elif brk == "one_flipped":
        i = draw(st.integers(0, len(f) - 1))
        f[i] = f[i, ::-1]
    elif brk in ("nan_vertex", "inf_vertex"):
        v[draw(st.integers(0, len(v) - 1)), draw(st.integers(0, 2))] = \
            math.nan if brk == "nan_vertex" else math.inf
    elif brk == "garbage":
        raw = draw(st.binary(max_size=200))
    elif brk == "empty":
        raw = b""
    elif brk == "huge":
        v *= 1e3
    elif brk == "tiny":
        v *= 1e-4
    elif brk == "below_keel":
        v[:, 2] -= 2.0
    elif brk == "duplicate_face":
        f = np.vstack([f, f[:1]])
    elif brk == "single_triangle":
        f = f[:1]
    elif brk == "bad_index":
        f = f.copy()
        f[0, 0] = len(v) + 5
    ext = {"stl": "stl", "stl_binary": "stl", "obj": "obj", "ply": "ply", "txt": "txt"}[fmt]
    path = _TMP / f"hull_{brk}_{fmt}.{ext}"
    if raw is not None or fmt == "ply":
        path.write_bytes(raw if raw is not None else b"ply\nformat ascii 1.0\nelement vertex 3\n")
    elif fmt == "obj":
        _write_obj(path, v, f)
    elif brk == "bad_index":
        _write_obj(path.with_suffix(".obj"), v, f)
        path = path.with_suffix(".obj")
    else:
        _write_stl(path, v[np.clip(f, 0, len(v) - 1)], binary=fmt == "stl_binary")
    if brk == "truncated" and path.stat().st_size > 10:
        data = path.read_bytes()
        path.write_bytes(data[: draw(st.integers(1, len(data) - 1))])
    hull = {"type": "mesh", "file": path.name}
    if draw(st.booleans()):
        hull["origin"] = draw(st.sampled_from(["keel", "waterline", "deck", 1.0]))
    if draw(st.booleans()):
        hull["offset"] = draw(st.sampled_from([[0.0, 0.0, 2.0], [0.0, 0.0, -5.0], [math.nan] * 3,
                                               [1.0, 2.0], "up"]))
    if draw(st.booleans()):
        hull["scale"] = draw(st.sampled_from([1.0, 0.0, -1.0, math.inf, math.nan, 1e-3, "1"]))
    if draw(st.integers(0, 7)) == 0:
        hull["file"] = draw(st.sampled_from(["missing.stl", "", ".", "hull.step", 3]))
    d = {"ship": {"name": "mesh fuzz"}, "hull": hull,
         "loading": {"draft": 2.0, "kg": 2.0, "gyradius": [2.0, 6.0, 6.0]}}
    return dumps(d)


@_settings(N_MESH)
@given(mesh_cases())
def _fuzz_mesh(text):
    _count("mesh")
    _run_ship_text(text, "fuzz_mesh_ship.toml", _TMP)


def test_fuzz_mesh_hulls():
    _fuzz_mesh()
    assert COUNT["mesh"] >= N_MESH


# -- 3. scenario files (top level, [initial], [limits]) --------------------------------------------

BOX = str(SHIPS / "box_barge.toml")
BASE_SCENARIO = {"title": "fuzz", "ship": BOX, "duration": 0.06, "dt": 0.02, "record_dt": 0.02,
                 "speed": 0.0,
                 "initial": {"heel_deg": 5.0, "pitch_deg": 1.0, "yaw_deg": 0.0, "heave": 0.1,
                             "surge": 0.0, "sway": 0.0, "velocity": [0.0] * 6},
                 "limits": {"capsize_roll_deg": 60.0, "max_pitch_deg": 30.0, "max_speed": 50.0},
                 "plugins": [{"name": "linear_hydrostatics"},
                             {"name": "damping", "critical_fraction": [0.1] * 6}]}


def _run_scenario_text(text, file, ship=None):
    def go():
        sc = Scenario.from_toml_text(text, file=file, base_dir=_TMP)
        _, sim = mjship.simulate(_short(sc), ship=ship)
        _events_ok(sim)
    return outcome(go, file)


@st.composite
def scenario_texts(draw):
    d = copy.deepcopy(BASE_SCENARIO)
    if draw(st.integers(0, 3)) == 0:  # a violent start: capsize or divergence, not an exception
        d["initial"]["heel_deg"] = draw(st.sampled_from([89.0, 120.0, 179.0, -170.0, 1e6]))
        d["initial"]["velocity"] = [draw(st.sampled_from([0.0, 10.0, -1e3, 1e6, 1e150]))
                                    for _ in range(6)]
        d["speed"] = draw(st.sampled_from([0.0, 30.0, -1e4, 1e200]))
    d = mutate(draw, d, where=draw(st.sampled_from([None, "initial", "limits"])))
    return dumps(d)


@_settings(N_SCENARIO)
@given(scenario_texts())
def _fuzz_scenario(text):
    _count("scenario")
    ship = _ship("box_barge.toml") if BOX in text else None
    _run_scenario_text(text, "fuzz_scenario.toml", ship)


def test_fuzz_scenario_files():
    _fuzz_scenario()
    assert COUNT["scenario"] >= N_SCENARIO


# -- 4. plugin names and parameters ------------------------------------------------------------

PLUGINS = [
    {"name": "linear_hydrostatics"},
    {"name": "linear_hydrostatics", "stiffness": [[0.0] * 6] * 6},
    {"name": "nonlinear_hydrostatics"},
    {"name": "damping", "linear": [1e5] * 6, "quadratic": [0.0] * 6},
    {"name": "damping", "critical_fraction": [0.05] * 6, "added_mass": [0.0] * 6},
    {"name": "soft_mooring", "periods": [60.0, 60.0, 60.0], "damping_ratio": 0.2},
    {"name": "roll_damping", "mode": "coefficients", "linear": 1e6, "quadratic": 1e7},
    {"name": "external_force", "force": [0.0, 0.0, 0.0, 1e6, 0.0, 0.0], "ramp": 1.0,
     "frame": "earth", "omega": 0.5, "phase_deg": 0.0},
    {"name": "added_mass", "matrix": [1e5] * 6},
]
BAD_NAMES = ["", "no_such_plugin", ":", "nosuchmodule:X", "../plugins/damping", "damping ",
             "DAMPING", "mjship.plugins.damping", "a.b:c", ":x", "x:", "plugins", "_x", "a:b:c",
             "mjship.sim.plugin:NoSuchClass", "os.path:", 1, True, ["damping"], {"a": 1}]
# "module:Class" names that import but are not Plugin classes (registry.find returns them):
# kept out of the fuzzing until the registry checks the class (see test_not_a_plugin_class)
NOT_PLUGINS = ["os:path", "os:getcwd", "math:pi", "mjship.ship:Ship", "builtins:dict",
               "json:loads"]


@st.composite
def plugin_texts(draw):
    d = copy.deepcopy(BASE_SCENARIO)
    d["plugins"] = [copy.deepcopy(p) for p in draw(st.lists(st.sampled_from(PLUGINS),
                                                            min_size=1, max_size=3))]
    mutate(draw, d, where="plugins")
    first = d.get("plugins")
    first = first[0] if isinstance(first, list) and first and isinstance(first[0], dict) else {}
    if draw(st.integers(0, 5)) == 0:
        first["name"] = copy.deepcopy(draw(st.sampled_from(BAD_NAMES)))
    if draw(st.integers(0, 9)) == 0:
        first["label"] = draw(st.sampled_from(["a b", "", 3, "x", "hydro"]))
    return dumps(d)


@_settings(N_PLUGINS)
@given(plugin_texts())
def _fuzz_plugins(text):
    _count("plugins")
    _run_scenario_text(text, "fuzz_plugins.toml", _ship("box_barge.toml"))


def test_fuzz_plugin_tables():
    _fuzz_plugins()
    assert COUNT["plugins"] >= N_PLUGINS


@pytest.mark.parametrize("name", NOT_PLUGINS)
def test_not_a_plugin_class(name):
    d = copy.deepcopy(BASE_SCENARIO)
    d["plugins"] = [{"name": name}]
    assert _run_scenario_text(dumps(d), "fuzz_plugins.toml", _ship("box_barge.toml")) == "error"


# -- 5. [waves] ----------------------------------------------------------------------------------

(_TMP / "waves.csv").write_text("".join(f"{0.1 * i},{0.3 * math.sin(0.5 * i)}\n"
                                        for i in range(200)))
(_TMP / "spectrum.csv").write_text("0.2,0.0\n0.5,2.0\n0.8,1.0\n1.5,0.0\n")
(_TMP / "bad.csv").write_text("omega,S\nx,y\n1,2,3\n")
WAVES = [
    {"type": "regular", "amplitude": 1.0, "period": 8.0, "direction_deg": 180.0,
     "phase_deg": 0.0, "ramp": 1.0, "depth": 50.0},
    {"type": "regular", "height": 2.0, "wavelength": 100.0, "depth": "inf"},
    {"type": "irregular", "spectrum": "jonswap", "hs": 3.0, "tp": 9.0, "gamma": 3.3,
     "n_components": 20, "seed": 7, "direction_deg": 165.0, "ramp": 5.0},
    {"type": "irregular", "spectrum": "pm", "hs": 2.0, "n_components": 10,
     "spreading": "cos2s", "spreading_s": 10.0, "discretisation": "random"},
    {"type": "irregular", "spectrum": "bretschneider", "hs": 2.0, "tz": 7.0, "n_components": 10,
     "omega_min": 0.2, "omega_max": 2.0, "stretching": "wheeler"},
    {"type": "irregular", "spectrum": "table", "hs": 1.0, "table_omega": [0.2, 0.5, 0.8, 1.5],
     "table_s": [0.0, 2.0, 1.0, 0.0], "n_components": 10},
    {"type": "irregular", "spectrum": "table", "table_file": "spectrum.csv", "n_components": 8},
    {"type": "record", "file": "waves.csv", "x": 0.0, "y": 0.0},
    {"type": "calm"},
]


@st.composite
def wave_texts(draw):
    d = copy.deepcopy(BASE_SCENARIO)
    d["waves"] = copy.deepcopy(draw(st.sampled_from(WAVES)))
    d["plugins"].append({"name": "froude_krylov"} if draw(st.booleans())
                        else {"name": "external_force"})
    mutate(draw, d, where="waves")
    if draw(st.integers(0, 9)) == 0 and isinstance(d.get("waves"), dict):
        d["waves"][draw(st.sampled_from(["file", "table_file"]))] = draw(st.sampled_from(
            ["bad.csv", "missing.csv", ".", "fuzz_ship.toml"]))
    return dumps(d)


@_settings(N_WAVES)
@given(wave_texts())
def _fuzz_waves(text):
    _count("waves")
    _run_scenario_text(text, str(_TMP / "fuzz_waves.toml"), _ship("box_barge.toml"))


def test_fuzz_waves():
    _fuzz_waves()
    assert COUNT["waves"] >= N_WAVES


# -- 6. [[compartments]] and [[openings]] with the flooding plugin ---------------------------------

@st.composite
def flooding_texts(draw):
    d = copy.deepcopy(BASE_SHIPS["dyning_pontoon_damaged.toml"])
    mutate(draw, d, n_max=2, where=draw(st.sampled_from(["compartments", "openings"])))
    if draw(st.integers(0, 9)) == 0 and isinstance(d.get("compartments"), list) \
            and d["compartments"] and isinstance(d["compartments"][0], dict):
        c = d["compartments"][0]
        for k in ("min", "max", "boxes"):
            c.pop(k, None)
        c["mesh"] = draw(st.sampled_from(["hull_garbage_stl.stl", "missing.stl",
                                          "hull_open_obj.obj", "hull_none_stl.stl", 5]))
    return dumps(d)


@_settings(N_FLOODING)
@given(flooding_texts())
def _fuzz_flooding(text):
    _count("flooding")
    _run_ship_text(text, "fuzz_flooding_ship.toml", _TMP,
                   plugins=("linear_hydrostatics", "flooding"))


def test_fuzz_flooding_tables():
    _fuzz_flooding()
    assert COUNT["flooding"] >= N_FLOODING


# -- 7. text that is not TOML, or TOML of the wrong shape -----------------------------------------

@st.composite
def raw_texts(draw):
    base = draw(st.sampled_from([(SHIPS / "box_barge.toml").read_text(),
                                 (SCENARIOS / "default.toml").read_text()]))
    kind = draw(st.sampled_from(["cut", "insert", "text", "dup"]))
    if kind == "cut":
        return base[: draw(st.integers(0, len(base)))]
    if kind == "insert":
        i = draw(st.integers(0, len(base)))
        return base[:i] + draw(st.sampled_from(["=", "[", "]]", '"', "\n[hull]\n", "\x00",
                                                "nan", "= inf", "\n[[hull]]\n"])) + base[i:]
    if kind == "dup":
        return base + "\n" + base
    return draw(st.text(max_size=80))


@_settings(N_RAW)
@given(raw_texts(), st.booleans())
def _fuzz_raw(text, as_ship):
    _count("raw")
    if as_ship:
        _run_ship_text(text, "fuzz_raw_ship.toml", _TMP)
    else:
        _run_scenario_text(text, "fuzz_raw_scenario.toml")


def test_fuzz_raw_text():
    _fuzz_raw()
    assert COUNT["raw"] >= N_RAW


def test_fuzz_example_budget():
    """The fuzz tests above draw at least 1000 examples in all."""
    assert TOTAL >= 1000


@pytest.fixture(scope="module", autouse=True)
def _cleanup():
    yield
    print("fuzz examples:", COUNT, "outcomes:", OUTCOMES)
    import shutil
    shutil.rmtree(_TMP, ignore_errors=True)
