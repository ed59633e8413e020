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
Unknown keys raise InputError naming the key.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mjship.errors import InputError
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


def _num(table, key, file, default=None, positive=False, required=False):
    if key not in table:
        if required:
            raise InputError("missing", file=file, field=key, value=None)
        return default
    v = table[key]
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise InputError("must be a number", file=file, field=key, value=v)
    if not np.isfinite(x) or (positive and not x > 0):
        raise InputError("must be a positive number" if positive else "must be finite",
                         file=file, field=key, value=v)
    return x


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
                         field="type", value=table.get("type"))
    for key in table:
        if key not in KEYS[kind]:
            raise InputError(f"unknown key for waves of type '{kind}' (known: "
                             f"{', '.join(sorted(KEYS[kind]))})", file=file, field=key,
                             value=table[key])
    try:
        return _build(kind, table, file)
    except InputError as exc:
        if exc.file is None and file is not None:
            raise InputError(str(exc), file=file) from exc
        raise


def _build(kind, table, file):
    from mjship.conventions import G, RHO_SEA
    common = dict(depth=table.get("depth", np.inf),
                  rho=_num(table, "rho", file, RHO_SEA, positive=True),
                  g=_num(table, "g", file, G, positive=True),
                  ramp=_num(table, "ramp", file, 0.0),
                  frame_speed=_num(table, "frame_speed", file, 0.0),
                  stretching=str(table.get("stretching", "none")),
                  precision=str(table.get("precision", "double")))
    if common["ramp"] < 0:
        raise InputError("ramp duration must be >= 0", file=file, field="ramp",
                         value=table["ramp"])
    beta = np.deg2rad(_num(table, "direction_deg", file, 180.0))
    info = {"type": kind, **{k: v for k, v in table.items() if k != "table_s"}}
    if kind == "regular":
        return _regular(table, file, beta, common, info)
    if kind == "record":
        return _record(table, file, beta, common, info)
    return _irregular(table, file, beta, common, info)


def _regular(table, file, beta, common, info):
    from mjship.waves.dispersion import check_depth, omega_from_k
    if ("amplitude" in table) == ("height" in table):
        raise InputError("give exactly one of amplitude or height", file=file, field="amplitude",
                         value=table.get("amplitude", table.get("height")))
    a = (_num(table, "amplitude", file, positive=True) if "amplitude" in table
         else 0.5 * _num(table, "height", file, positive=True))
    given = [k for k in ("period", "omega", "wavelength") if k in table]
    if len(given) != 1:
        raise InputError("give exactly one of period, omega, wavelength", file=file,
                         field="period", value=given)
    v = _num(table, given[0], file, positive=True)
    if given[0] == "period":
        omega = 2 * np.pi / v
    elif given[0] == "omega":
        omega = v
    else:
        omega = float(omega_from_k(2 * np.pi / v, check_depth(common["depth"]), common["g"]))
    phase = np.deg2rad(_num(table, "phase_deg", file, 0.0))
    return Sea([a], [omega], [beta], [phase], info=info, **common)


def _record(table, file, beta, common, info):
    if "file" not in table:
        raise InputError("record waves need a CSV file", file=file, field="file", value=None)
    path = Path(str(table["file"]))
    if not path.is_absolute() and file is not None:
        path = Path(file).parent / path
    t, eta = read_record(path)
    omega, amp, phase, mean = record_components(t, eta)
    x0 = _num(table, "x", file, 0.0)
    y0 = _num(table, "y", file, 0.0)
    sea = Sea(amp, omega, beta, phase, info={**info, "record_mean": mean}, **common)
    # shift the phases so that the record is reproduced at (x0, y0) rather than at the origin
    sea.phase = phase - sea.k * (x0 * np.cos(beta) + y0 * np.sin(beta))
    return sea


def _irregular(table, file, beta, common, info):
    name = str(table.get("spectrum", "jonswap")).lower()
    if name == "table":
        spec = _table_spectrum(table, file)
    else:
        for key in ("table_file", "table_omega", "table_s"):
            if key in table:
                raise InputError("only for spectrum = 'table'", file=file, field=key,
                                 value=table[key])
        spec = make_spectrum(name, hs=_num(table, "hs", file, positive=True),
                             tp=_num(table, "tp", file, positive=True),
                             tz=_num(table, "tz", file, positive=True),
                             t1=_num(table, "t1", file, positive=True),
                             gamma=_num(table, "gamma", file, 3.3, positive=True),
                             sigma_a=_num(table, "sigma_a", file, 0.07, positive=True),
                             sigma_b=_num(table, "sigma_b", file, 0.09, positive=True),
                             g=common["g"])
    seed = table.get("seed", 1)
    try:
        rng = np.random.default_rng(int(seed))
    except (TypeError, ValueError):
        raise InputError("seed must be an integer", file=file, field="seed", value=seed)
    n = table.get("n_components", 200)
    omega, amp = discretise(spec, n, str(table.get("discretisation", "equal_energy")), rng,
                            _num(table, "omega_min", file, positive=True),
                            _num(table, "omega_max", file, positive=True))
    phase = rng.uniform(0.0, 2 * np.pi, omega.size)
    kind = str(table.get("spreading", "none")).lower()
    if kind == "none":
        for key in ("spreading_s", "spreading_n"):
            if key in table:
                raise InputError("given without spreading = 'cos2s' or 'cosn'", file=file,
                                 field=key, value=table[key])
        direction = np.full(omega.size, beta)
    else:
        spr = Spreading(kind, s=table.get("spreading_s"), n=table.get("spreading_n"))
        direction = beta + spr.sample(rng, omega.size)
    info["spectrum_hs"] = spec.hs
    info["spectrum_tp"] = spec.tp
    return Sea(amp, omega, direction, phase, info=info, **common)


def _table_spectrum(table, file):
    if "table_file" in table:
        path = Path(str(table["table_file"]))
        if not path.is_absolute() and file is not None:
            path = Path(file).parent / path
        if not path.is_file():
            raise InputError("spectrum table not found", file=file, field="table_file",
                             value=str(path))
        data = np.loadtxt(path, delimiter=",", comments="#", ndmin=2)
        return TabulatedSpectrum(data[:, 0], data[:, 1], file=str(path))
    if "table_omega" not in table or "table_s" not in table:
        raise InputError("spectrum = 'table' needs table_file or table_omega + table_s",
                         file=file, field="table_omega", value=None)
    return TabulatedSpectrum(table["table_omega"], table["table_s"], file=file)
