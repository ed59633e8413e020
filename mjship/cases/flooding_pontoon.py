"""The DYNING pontoon's sudden-ingress tests (Vredeveldt & Journee 1993, Table 6.2) run with the
shipped pontoon scenarios, beside the table's measured (M) and DYNING-calculated (C) values.
"""
from __future__ import annotations

import csv
import dataclasses
import math

import numpy as np

from mjship.assets_path import asset_root
from mjship.flooding.analysis import heel_metrics

REFERENCE = "reference/dyning_table_6_2.csv"   # Vredeveldt & Journee (1993) Table 6.2

# Table 6.2 rows -> the scenario that runs them (assets/scenarios/pontoon_flooding*.toml)
VARIANTS = [
    ("duct_area", "0.018", "pontoon_flooding_duct018.toml"),
    ("duct_area", "0.027", "pontoon_flooding.toml"),
    ("duct_area", "0.036", "pontoon_flooding_duct036.toml"),
    ("airhole_area", "0.000078", "pontoon_flooding_air078.toml"),
    ("airhole_area", "0.000157", "pontoon_flooding.toml"),
    ("airhole_area", "0.000235", "pontoon_flooding_air235.toml"),
    ("orifice_area", "0.029864", "pontoon_flooding_orifice030.toml"),
    ("orifice_area", "0.059828", "pontoon_flooding_orifice060.toml"),
    ("orifice_area", "0.125663", "pontoon_flooding.toml"),
    ("KG", "0.747", "pontoon_flooding.toml"),
    ("KG", "other", "pontoon_flooding_kg800.toml"),
]


def reference_rows(path=REFERENCE):
    """Table 6.2 as dicts keyed (variation, value)."""
    rows = {}
    p = asset_root() / path
    with open(p) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    for r in csv.DictReader(lines):
        rows[(r["variation"], r["value_m2_or_m"])] = r
    return rows


def run_scenario(name, duration=None):
    """Run one pontoon scenario from assets/scenarios; returns (record, metrics)."""
    from mjship.sim.scenario import Scenario
    from mjship.sim.simulation import simulate

    path = asset_root() / "scenarios" / name
    sc = Scenario.from_toml(path)
    if duration is not None:
        sc = dataclasses.replace(sc, duration=duration)
    ds, _ = simulate(sc)
    heel = np.degrees(ds.position.sel(dof="Roll").values)
    return ds, heel_metrics(ds.time.values, heel)


def table_6_2(duration=None, runs=None):
    """Rows of Table 6.2 beside mjship's values (one run per distinct scenario)."""
    ref = reference_rows()
    cache = {} if runs is None else runs
    out = []
    for var, val, scen in VARIANTS:
        if scen not in cache:
            cache[scen] = run_scenario(scen, duration)
        _, (hmax, tz, area) = cache[scen]
        r = ref.get((var, val), {})
        f = lambda k: float(r[k]) if r.get(k) not in (None, "") else math.nan
        out.append(dict(variation=var, value=val, run=r.get("run", ""),
                        maxheel_M=f("maxheel_M"), maxheel_C=f("maxheel_C"), maxheel_mjship=hmax,
                        t_zero_M=f("t_zero_M"), t_zero_C=f("t_zero_C"), t_zero_mjship=tz,
                        area_M=f("area_M"), area_C=f("area_C"), area_mjship=area))
    return out, cache
