"""Scenario files: which ship, how long, from where, in which sea, with which force models.

The MuJoCo world is the seakeeping frame: it moves with the ship's mean forward speed U
(``speed``), so the hull oscillates about a fixed point and the sea is evaluated in that moving
frame (mjship.waves ``frame_speed``); plugins read U as ``scenario.speed``.

    ship = "../ships/box_barge.toml"     # relative to the scenario file
    duration = 60.0                      # s
    dt = 0.02                            # s (MuJoCo time step)
    record_dt = 0.1                      # s, optional (default: every step)
    speed = 5.0                          # m/s, mean forward speed U along +x (default 0)
    title = "..."

    [initial]                            # offsets from the calm-water equilibrium
    heel_deg = 10.0                      # roll; also pitch_deg, yaw_deg
    heave = 0.5                          # m; also surge, sway
    velocity = [0, 0, 0, 0, 0, 0]        # nu: earth-frame linear [m/s], body angular [rad/s]

    [waves]                              # passed to mjship.waves.sea_from_config; absent = calm

    [limits]                             # events that end a run cleanly
    capsize_roll_deg = 90.0
    max_pitch_deg = 60.0

    [[plugins]]
    name = "linear_hydrostatics"         # a shipped plugin, an entry point or "module:Class"
    label = "hydrostatics"               # optional: its name in the record (default: name)
    # ... the plugin's own parameters

A Scenario is immutable: :meth:`Scenario.replace` gives a changed copy.
"""
from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from mjship.errors import InputError
from mjship.inputs import TableReader, check_keys, parse_toml, read_text

_KEYS = {"ship", "duration", "dt", "record_dt", "title", "initial", "waves", "plugins", "limits",
         "speed"}
# bounds on a run's size: more steps take days, more recorded instants gigabytes of memory
MAX_STEPS = 1e9
MAX_RECORDS = 1e7
_INITIAL = {"heel_deg", "pitch_deg", "yaw_deg", "heave", "surge", "sway", "velocity"}
_LIMITS = {"capsize_roll_deg", "max_pitch_deg", "max_speed"}


class PluginEntry(NamedTuple):
    """One ``[[plugins]]`` table: the plugin's name, its parameters and its instance label."""

    name: str
    params: dict
    label: str


def _labels(names, given, file):
    """Instance labels: the given ``label`` or the plugin's name (``Class`` of "module:Class"),
    numbered from the second use on (``fin``, ``fin_2``); a given label must be unique."""
    out = []
    for i, (name, lab) in enumerate(zip(names, given)):
        if lab is not None and lab in given[:i]:
            raise InputError("two plugins have this label", file=file,
                             field=f"plugins[{i}].label", value=lab)
        base = lab if lab is not None else str(name).rsplit(":", 1)[-1].rsplit(".", 1)[-1]
        label, k = base, 1
        while label in out:
            k += 1
            label = f"{base}_{k}"
        out.append(label)
    return out


_DOTTED = re.compile(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*")


def _check_plugin_name(name, file, field):
    """A plugin name is ``"module:Class"`` (a dotted module path and an attribute name) or the
    name of a shipped or registered plugin (:func:`mjship.sim.registry.available`)."""
    if not isinstance(name, str) or not name:
        raise InputError("plugin name must be a non-empty string", file=file, field=field,
                         value=name)
    if ":" in name:
        mod, _, attr = name.partition(":")
        if not _DOTTED.fullmatch(mod) or not attr.isidentifier():
            raise InputError("a \"module:Class\" plugin name needs a dotted module path and a "
                             "class name", file=file, field=field, value=name)
        return
    from mjship.sim import registry
    known = registry.available()
    if name not in known:
        raise InputError(f"no such plugin (available: {', '.join(known)})", file=file,
                         field=field, value=name)


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario file (see the module docstring for the format).

    Attributes are SI: ``duration``, ``dt``, ``record_dt`` [s]; ``initial`` offsets from the
    equilibrium (surge, sway, heave [m], roll, pitch, yaw [rad]); ``velocity`` (6,) initial
    ``nu``; ``speed`` U [m/s] (None until resolved by the simulation: then the sea's frame
    speed or 0); ``plugins`` a tuple of :class:`PluginEntry`.
    """

    ship_path: str
    duration: float
    dt: float
    record_dt: float | None = None
    title: str = ""
    initial: dict = field(default_factory=dict)   # surge, sway, heave, roll, pitch, yaw (SI)
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(6))
    waves: dict | None = None
    plugins: tuple = ()                           # PluginEntry(name, params, label)
    limits: dict = field(default_factory=dict)
    file: str = "<string>"
    toml_text: str = ""
    speed: float | None = None                    # mean forward speed [m/s]; None: the sea's
    ship_text: str | None = None                  # inline ship (records carry it)

    def replace(self, **changes):
        """A copy with some fields changed (the scenario itself is immutable)."""
        return dataclasses.replace(self, **changes)

    def resolve(self, path):
        """A path given in the scenario file, relative to that file's folder."""
        p = Path(path)
        return p if p.is_absolute() else Path(self.file).resolve().parent / p

    @classmethod
    def from_toml(cls, path):
        """Read a scenario file; errors name the file, the field and the value."""
        text = read_text(path, "scenario")
        return cls.from_toml_text(text, file=str(path), base_dir=Path(path).parent)

    @classmethod
    def from_toml_text(cls, text, file="<string>", base_dir="."):
        """Parse scenario TOML text; relative paths are taken from ``base_dir``."""
        d = parse_toml(text, file)
        check_keys(d, _KEYS, file)

        top = TableReader(d, file)

        def num(table, key, prefix="", default=None, positive=False):
            r = top if table is d else TableReader(table, file, prefix.rstrip("."))
            return r.number(key, default, positive=positive, required=default is None)

        if "ship" not in d or not isinstance(d["ship"], str):
            raise InputError("must name the ship file", file=file, field="ship", value=d.get("ship"))
        ship = d["ship"]
        ship_path = ship if Path(ship).is_absolute() else str((Path(base_dir) / ship).resolve())
        duration = num(d, "duration", positive=True)
        dt = num(d, "dt", positive=True)
        if dt > duration:
            raise InputError("time step longer than the duration", file=file, field="dt", value=dt)
        record_dt = num(d, "record_dt", default=dt, positive=True)
        speed = top.number("speed") if "speed" in d else None
        if record_dt < dt * (1 - 1e-9):
            raise InputError(f"must be at least dt = {dt}", file=file, field="record_dt",
                             value=record_dt)
        n_steps = duration / dt
        if not n_steps <= MAX_STEPS:
            raise InputError(f"the run would take {n_steps:.3g} time steps of dt = {dt} s, over "
                             f"{MAX_STEPS:.0e}: shorten it or lengthen dt", file=file,
                             field="duration", value=duration)
        if not duration / record_dt <= MAX_RECORDS:
            raise InputError(f"the run would record {duration / record_dt:.3g} instants, over "
                             f"{MAX_RECORDS:.0e} (gigabytes of memory): lengthen record_dt",
                             file=file, field="record_dt", value=record_dt)

        ini = d.get("initial", {})
        check_keys(ini, _INITIAL, file, "initial")
        initial = {
            "roll": math.radians(num(ini, "heel_deg", "initial.", 0.0)),
            "pitch": math.radians(num(ini, "pitch_deg", "initial.", 0.0)),
            "yaw": math.radians(num(ini, "yaw_deg", "initial.", 0.0)),
            "heave": num(ini, "heave", "initial.", 0.0),
            "surge": num(ini, "surge", "initial.", 0.0),
            "sway": num(ini, "sway", "initial.", 0.0),
        }
        vel = TableReader(ini, file, "initial").vector("velocity", 6, np.zeros(6))

        lim = d.get("limits", {})
        check_keys(lim, _LIMITS, file, "limits")
        limits = {
            "capsize_roll": math.radians(num(lim, "capsize_roll_deg", "limits.", 90.0, True)),
            "max_pitch": math.radians(num(lim, "max_pitch_deg", "limits.", 60.0, True)),
            "max_speed": num(lim, "max_speed", "limits.", 1e3, True),
        }

        raw = d.get("plugins", [])
        if not isinstance(raw, list):
            raise InputError("must be an array of tables [[plugins]]", file=file, field="plugins")
        names, given, params = [], [], []
        for i, p in enumerate(raw):
            if not isinstance(p, dict) or "name" not in p:
                raise InputError("each [[plugins]] table needs a name", file=file,
                                 field=f"plugins[{i}].name")
            lab = p.get("label")
            if lab is not None and not (isinstance(lab, str) and re.fullmatch(r"\w+", lab)):
                raise InputError("must be a word (letters, digits, _)", file=file,
                                 field=f"plugins[{i}].label", value=lab)
            _check_plugin_name(p["name"], file, f"plugins[{i}].name")
            names.append(p["name"])
            given.append(lab)
            params.append({k: v for k, v in p.items() if k not in ("name", "label")})
        plugins = tuple(PluginEntry(n, q, lab)
                        for n, q, lab in zip(names, params, _labels(names, given, file)))
        waves = d.get("waves")
        if waves is not None and not isinstance(waves, dict):
            raise InputError("must be a table", file=file, field="waves", value=waves)
        return cls(ship_path=ship_path, duration=duration, dt=dt, record_dt=record_dt,
                   title=str(d.get("title", "")), initial=initial, velocity=vel, waves=waves,
                   plugins=plugins, limits=limits, file=file, toml_text=text, speed=speed)
