"""Build a :class:`~mjship.waves.sea.Sea` from a scenario's ``[waves]`` table.

Keys common to all types: ``type`` ("regular" | "irregular" | "record"), ``depth`` (m or "inf",
default inf), ``rho`` (default 1025), ``ramp`` (s, default 0), ``frame_speed`` (m/s, the
speed along +x of the frame the coordinates are given in, default 0), ``stretching`` ("none" |
"wheeler" | "vertical"), ``precision`` ("double" | "single"), ``direction_deg`` (direction the
waves travel towards; 0 following, 180 head seas; default 180).

regular: ``amplitude`` or ``height``; one of ``period``, ``omega``, ``wavelength``; ``phase_deg``.
irregular: ``spectrum`` ("jonswap" | "pm" | "bretschneider" | "ittc" | "table"), ``hs`` and one of
``tp``, ``tz``, ``t1`` (PM: one of hs / a period), ``gamma``, ``sigma_a``, ``sigma_b``,
``n_components`` (default 200), ``seed`` (default 1), ``discretisation`` ("equal_energy" |
"random" | "uniform"), ``omega_min``, ``omega_max``, ``spreading`` ("none" | "cos2s" | "cosn"),
``spreading_s``, ``spreading_n``; for spectrum = "table": ``table_file`` (CSV omega, S) or
``table_omega`` and ``table_s`` lists.
record: ``file`` (CSV time, elevation; relative paths are taken relative to the scenario file),
``x``, ``y`` (where the record was measured, default 0), ``direction_deg``.
Unknown keys raise InputError naming the key. Values are type-checked
(:class:`mjship.inputs.TableReader`): numbers must be finite TOML numbers (not strings such as
``"2"``, not booleans, not ``nan``), ``seed`` and ``n_components`` integers, the names strings;
``depth`` is a positive number, ``inf`` or "inf". Errors name the file, the field
(``waves.<key>``) and the value.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from mjship.errors import InputError
from mjship.inputs import TableReader
from mjship.waves.components import discretise
from mjship.waves.record import read_record, record_components
from mjship.waves.sea import Sea
from mjship.waves.spectra import TabulatedSpectrum, make_spectrum
from mjship.waves.spreading import Spreading

COMMON = {"type", "depth", "rho", "ramp", "frame_speed", "stretching", "precision",
          "direction_deg", "g"}
KEYS = {
    "regular": COMMON | {"amplitude", "height", "period", "omega", "wavelength", "phase_deg"},
    "irregular": COMMON | {"spectrum", "hs", "tp", "tz", "t1", "gamma", "sigma_a", "sigma_b",
                           "n_components", "seed", "discretisation", "omega_min", "omega_max",
                           "spreading", "spreading_s", "spreading_n", "table_file",
                           "table_omega", "table_s"},
    "record": COMMON | {"file", "x", "y"},
}


# finite numbers of the [waves] table (other than seed) beyond these magnitudes overflow the
# spectra and the dispersion relation
_TINY, _HUGE = 1e-12, 1e12


def _reader(table, file):
    """A :class:`~mjship.inputs.TableReader` of the ``[waves]`` table (fields ``waves.<key>``)."""
    return TableReader(table, None if file is None else str(file), prefix="waves")


def _opt(r, key, **kw):
    """A finite number from ``r`` (see :meth:`TableReader.number`), None when absent."""
    return r.number(key, **kw) if r.has(key) else None


def _depth(r):
    """Water depth: a positive number, TOML ``inf``, or "inf" / "infinite" / "deep"."""
    if not r.has("depth"):
        return np.inf
    v = r.table["depth"]
    if isinstance(v, str):
        if v.strip().lower() in ("inf", "infinite", "deep"):
            return np.inf
        raise r.error("depth", "water depth must be a positive number or 'inf'")
    if isinstance(v, float) and v == np.inf:
        return np.inf
    return r.number("depth", positive=True)


def sea_from_config(table, file=None):
    """Build a :class:`~mjship.waves.sea.Sea` from a scenario's ``[waves]`` table.

    Keys and defaults are listed in the module docstring; ``type`` defaults to "irregular" when
    ``hs`` is given, else "regular".

    Parameters
    ----------
    table : dict or None
        The ``[waves]`` table.
    file : str or Path, optional
        Scenario path, for error messages and for relative record / spectrum-table paths.

    Returns
    -------
    Sea or None
        None for a missing table or ``type = "calm"``.

    Raises
    ------
    InputError
        For an unknown type or key or an invalid value (naming the scenario file).
    """
    if table is None:
        return None
    if not isinstance(table, dict):
        raise InputError("[waves] must be a table", file=file, field="waves", value=table)
    kind = str(table.get("type", "irregular" if "hs" in table else "regular")).lower()
    if kind == "calm":
        return None
    if kind not in KEYS:
        raise InputError(f"unknown wave type (known: calm, {', '.join(KEYS)})", file=file,
                         field="waves.type", value=table.get("type"))
    for key in table:
        if key not in KEYS[kind]:
            raise InputError(f"unknown key for waves of type '{kind}' (known: "
                             f"{', '.join(sorted(KEYS[kind]))})", file=file,
                             field=f"waves.{key}", value=table[key])
    for key, v in table.items():
        if (key != "seed" and isinstance(v, (int, float)) and not isinstance(v, bool)
                and math.isfinite(v) and v != 0 and not _TINY <= abs(v) <= _HUGE):
            raise InputError(f"out of the range the wave model computes in ({_TINY:g} to "
                             f"{_HUGE:g} in magnitude)", file=file, field=f"waves.{key}", value=v)
    try:
        return _build(kind, table, file)
    except (OverflowError, ZeroDivisionError, FloatingPointError) as exc:
        raise InputError(f"the wave model cannot compute these values ({exc})", file=file,
                         field="waves", value=None) from None
    except InputError as exc:
        if exc.file is None and file is not None:
            # an error of the spectrum, spreading or sea code: name the file and [waves] field
            field = exc.field or "type"
            if not field.startswith("waves."):
                field = f"waves.{field}"
            raise InputError(exc.message, file=str(file), field=field, value=exc.value) from exc
        raise


def _build(kind, table, file):
    from mjship.conventions import G, RHO_SEA
    r = _reader(table, file)
    common = dict(depth=_depth(r),
                  rho=r.number("rho", RHO_SEA, positive=True),
                  g=r.number("g", G, positive=True),
                  ramp=r.number("ramp", 0.0),
                  frame_speed=r.number("frame_speed", 0.0),
                  stretching=r.string("stretching", "none"),
                  precision=r.string("precision", "double"))
    if common["ramp"] < 0:
        raise r.error("ramp", "ramp duration must be >= 0")
    beta = np.deg2rad(r.number("direction_deg", 180.0))
    info = {"type": kind, **{k: v for k, v in table.items() if k != "table_s"}}
    if kind == "regular":
        return _regular(r, file, beta, common, info)
    if kind == "record":
        return _record(r, file, beta, common, info)
    return _irregular(r, file, beta, common, info)


def _regular(r, file, beta, common, info):
    from mjship.waves.dispersion import omega_from_k
    table = r.table
    if ("amplitude" in table) == ("height" in table):
        raise InputError("give exactly one of amplitude or height", file=r.file,
                         field=r.field("amplitude"),
                         value=table.get("amplitude", table.get("height")))
    a = (r.number("amplitude", positive=True) if "amplitude" in table
         else 0.5 * r.number("height", positive=True))
    given = [k for k in ("period", "omega", "wavelength") if k in table]
    if len(given) != 1:
        raise InputError("give exactly one of period, omega, wavelength", file=r.file,
                         field=r.field("period"), value=given)
    v = r.number(given[0], positive=True)
    if given[0] == "period":
        omega = 2 * np.pi / v
    elif given[0] == "omega":
        omega = v
    else:
        omega = float(omega_from_k(2 * np.pi / v, common["depth"], common["g"]))
    phase = np.deg2rad(r.number("phase_deg", 0.0))
    return Sea([a], [omega], [beta], [phase], info=info, **common)


def _record(r, file, beta, common, info):
    if not r.has("file"):
        raise InputError("record waves need a CSV file", file=r.file, field=r.field("file"),
                         value=None)
    path = Path(r.string("file"))
    if not path.is_absolute() and file is not None:
        path = Path(file).parent / path
    t, eta = read_record(path)
    omega, amp, phase, mean = record_components(t, eta)
    x0 = r.number("x", 0.0)
    y0 = r.number("y", 0.0)
    sea = Sea(amp, omega, beta, phase, info={**info, "record_mean": mean}, **common)
    # shift the phases so that the record is reproduced at (x0, y0) rather than at the origin
    sea.phase = phase - sea.k * (x0 * np.cos(beta) + y0 * np.sin(beta))
    return sea


def _irregular(r, file, beta, common, info):
    table = r.table
    name = r.string("spectrum", "jonswap").lower()
    if name == "table":
        spec = _table_spectrum(r, file)
    else:
        for key in ("table_file", "table_omega", "table_s"):
            if key in table:
                raise r.error(key, "only for spectrum = 'table'")
        spec = make_spectrum(name, hs=_opt(r, "hs", positive=True),
                             tp=_opt(r, "tp", positive=True),
                             tz=_opt(r, "tz", positive=True),
                             t1=_opt(r, "t1", positive=True),
                             gamma=r.number("gamma", 3.3, positive=True),
                             sigma_a=r.number("sigma_a", 0.07, positive=True),
                             sigma_b=r.number("sigma_b", 0.09, positive=True),
                             g=common["g"])
    rng = np.random.default_rng(r.integer("seed", 1, minimum=0))
    # more components than this hold gigabytes and make each step take seconds
    n = r.integer("n_components", 200, minimum=1, maximum=100_000)
    omega, amp = discretise(spec, n, r.string("discretisation", "equal_energy"), rng,
                            _opt(r, "omega_min", positive=True),
                            _opt(r, "omega_max", positive=True))
    phase = rng.uniform(0.0, 2 * np.pi, omega.size)
    kind = r.string("spreading", "none").lower()
    if kind == "none":
        for key in ("spreading_s", "spreading_n"):
            if key in table:
                raise r.error(key, "given without spreading = 'cos2s' or 'cosn'")
        direction = np.full(omega.size, beta)
    else:
        spr = Spreading(kind, s=_opt(r, "spreading_s"),
                        n=_opt(r, "spreading_n"))
        direction = beta + spr.sample(rng, omega.size)
    info["spectrum_hs"] = spec.hs
    info["spectrum_tp"] = spec.tp
    return Sea(amp, omega, direction, phase, info=info, **common)


def _table_spectrum(r, file):
    if r.has("table_file"):
        path = Path(r.string("table_file"))
        if not path.is_absolute() and file is not None:
            path = Path(file).parent / path
        if not path.is_file():
            raise InputError("spectrum table not found", file=r.file,
                             field=r.field("table_file"), value=str(path))
        try:
            data = np.loadtxt(path, delimiter=",", comments="#", ndmin=2)
        except (ValueError, OSError, UnicodeDecodeError) as exc:
            raise InputError(f"spectrum table {path} is not CSV rows of two numbers "
                             f"(omega, S): {exc}", file=r.file, field=r.field("table_file"),
                             value=r.table["table_file"]) from None
        if data.ndim != 2 or data.shape[1] != 2:
            raise InputError(f"spectrum table {path} must have two columns (omega, S), it has "
                             f"{data.shape[1] if data.ndim == 2 else 0}", file=r.file,
                             field=r.field("table_file"), value=r.table["table_file"])
        return TabulatedSpectrum(data[:, 0], data[:, 1], file=str(path))
    if not r.has("table_omega") or not r.has("table_s"):
        raise InputError("spectrum = 'table' needs table_file or table_omega + table_s",
                         file=r.file, field=r.field("table_omega"), value=None)
    for key in ("table_omega", "table_s"):
        v = r.table[key]
        if (not isinstance(v, (list, tuple, np.ndarray)) or
                any(isinstance(x, bool) or not isinstance(x, (int, float, np.number))
                    for x in v)):
            raise r.error(key, "must be a list of numbers")
    return TabulatedSpectrum(r.table["table_omega"], r.table["table_s"], file=file)
