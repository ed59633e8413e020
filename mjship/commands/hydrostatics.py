"""``mjship hydrostatics SHIP.toml [--heel 0:90:5] [--json]``: upright hydrostatics at the
ship's loading, the 6x6 restoring matrix about G, and the GZ / KN curve with free sinkage and
trim (angles in degrees at this edge, SI otherwise)."""
from __future__ import annotations

import json
import sys

import numpy as np

from mjship.errors import InputError


def parse_heels(spec):
    """Heel angles from ``--heel``.

    Parameters
    ----------
    spec : str
        ``start:stop:step`` (stop included) or a comma list ``0,10,30``, in degrees.

    Returns
    -------
    ndarray
        Heels [deg] in [-180, 180].
    """
    text = str(spec).strip()
    try:
        if ":" in text:
            parts = [float(p) for p in text.split(":")]
            if len(parts) != 3:
                raise ValueError
            start, stop, step = parts
            if step <= 0 or stop < start:
                raise InputError("need start <= stop and a positive step", field="--heel",
                                 value=spec)
            n = int(np.floor((stop - start) / step + 1e-9)) + 1
            heels = start + step * np.arange(n)
        else:
            heels = np.array([float(p) for p in text.split(",") if p.strip()])
    except ValueError:
        raise InputError("heel angles as start:stop:step or a comma list, in degrees",
                         field="--heel", value=spec) from None
    if heels.size == 0 or not np.all(np.isfinite(heels)) or np.any(np.abs(heels) > 180):
        raise InputError("heel angles must be finite degrees in [-180, 180]", field="--heel",
                         value=spec)
    return heels


def add_parser(sub):
    """Register the ``hydrostatics`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("hydrostatics", help="hydrostatics, restoring matrix and GZ/KN curve")
    p.add_argument("ship", help="ship definition file (TOML)")
    p.add_argument("--heel", default="0:90:5",
                   help="heel angles in degrees, start:stop:step or a list (default 0:90:5)")
    p.add_argument("--fixed-trim", action="store_true",
                   help="GZ at the upright trim instead of free trim")
    p.add_argument("--json", action="store_true", help="print JSON instead of tables")
    p.set_defaults(func=run)


def compute(ship, heels_deg, free_trim=True):
    """All figures of the command as a JSON-ready dict.

    Parameters
    ----------
    ship : Ship
        The ship at its loading.
    heels_deg : ndarray
        Heels for the GZ curve [deg], positive lifting port.
    free_trim : bool
        Free trim (else the upright trim) at each heel.

    Returns
    -------
    dict
        Upright hydrostatics, the 6x6 restoring matrix about G and the GZ / KN curve (SI,
        angles in degrees; hull frame x forward, y port, z up from the keel).
    """
    from mjship import hydrostatics as hs

    h = hs.hydrostatics(ship.mesh, ship.draft, trim=ship.trim, rho=ship.rho, g=ship.g,
                        kg=float(ship.cog[2]))
    C = hs.stiffness_matrix(ship) + 0.0            # no signed zeros in the output
    gz = hs.gz_curve(ship.mesh, ship.mass, ship.cog, np.radians(heels_deg), rho=ship.rho,
                     free_trim=free_trim, g=ship.g)
    up = h.as_dict()
    up["heel"] = float(np.degrees(up["heel"]))
    up["trim_deg"] = float(np.degrees(ship.trim))
    return {
        "ship": getattr(ship, "name", ""),
        "units": "SI (m, kg, N, m^4); angles in degrees; GZ/KN in m; C in N/m, N, N m/rad",
        "conventions": "heel > 0 lifts port (starboard down), trim > 0 bow down; hull frame "
                       "x forward, y port, z up from the keel",
        "mass": float(ship.mass), "cog": [float(c) for c in ship.cog],
        "upright": up,
        "stiffness_about_G": C.tolist(),
        "gz_curve": {"heel_deg": heels_deg.tolist(), "gz": gz.gz.tolist(), "kn": gz.kn.tolist(),
                     "trim_deg": np.degrees(gz.trim).tolist(), "draft": gz.draft.tolist(),
                     "z_G_earth": gz.z_g.tolist(), "free_trim": bool(free_trim)},
    }


def restoring_unit(i, j):
    """Unit of the restoring coefficient C_ij (DOFs 0..5, translations in m, rotations in rad):
    a force (i < 3, N) or a moment (N m) per metre or per radian of displacement j."""
    num = "N" if i < 3 else "N m"
    if j >= 3:
        return f"{num}/rad"
    return "N/m" if i < 3 else "N"


def warn_unstable(upright, file):
    """Print one warning line to stderr when GM_T or GM_L <= 0 (unstable upright).

    Parameters
    ----------
    upright : dict
        Upright hydrostatics (``gm_t``, ``gm_l`` [m]).
    file : str
        The ship file, named in the warning.

    Returns
    -------
    bool
        Whether a warning was printed.
    """
    bad = [f"{k} {upright[key]:.4f} m" for k, key in (("GM_T", "gm_t"), ("GM_L", "gm_l"))
           if not upright[key] > 0]
    if bad:
        print(f"mjship hydrostatics: warning: {', '.join(bad)} <= 0: the ship is unstable "
              f"upright ({file}); the GZ curve shows where it comes to rest", file=sys.stderr)
    return bool(bad)


def _json_safe(o):
    """NaN (e.g. the draft at 90 deg heel) -> null, so the output is strict JSON."""
    if isinstance(o, dict):
        return {k: _json_safe(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_json_safe(v) for v in o]
    if isinstance(o, float) and not np.isfinite(o):
        return None
    return o


def run(args):
    """Run ``mjship hydrostatics`` with the parsed ``args`` (prints tables or JSON); returns the
    exit code."""
    from mjship.ship import Ship

    heels = parse_heels(args.heel)
    ship = Ship.from_toml(args.ship)
    res = compute(ship, heels, free_trim=not args.fixed_trim)
    warn_unstable(res["upright"], args.ship)
    if args.json:
        json.dump(_json_safe(res), sys.stdout, indent=2, allow_nan=False)
        print()
        return 0
    u = res["upright"]
    out = [f"Hydrostatics of {res['ship']} ({args.ship})",
           f"  mass {res['mass']:.6g} kg, G = ({', '.join(f'{c:.4f}' for c in res['cog'])}) m",
           f"  draft {u['draft']:.4f} m, trim {u['trim_deg']:.4f} deg (bow down +)",
           f"  volume {u['volume']:.6g} m^3, displacement {u['displacement']:.6g} kg",
           f"  B = ({', '.join(f'{c:.4f}' for c in u['cob'])}) m, KB {u['kb']:.4f} m",
           f"  waterplane {u['waterplane_area']:.6g} m^2, LCF {u['cof'][0]:.4f} m, "
           f"wetted area {u['wetted_area']:.6g} m^2",
           f"  I_T {u['i_t']:.6g} m^4, I_L {u['i_l']:.6g} m^4",
           f"  BM_T {u['bm_t']:.4f} m, BM_L {u['bm_l']:.4f} m, KM_T {u['km_t']:.4f} m, "
           f"KM_L {u['km_l']:.4f} m",
           f"  GM_T {u['gm_t']:.4f} m, GM_L {u['gm_l']:.4f} m",
           "  restoring matrix about G (heave, roll, pitch), C_ij force or moment i per unit "
           "displacement j:"]
    C = np.array(res["stiffness_about_G"])
    for i in (2, 3, 4):
        out.append("    " + "  ".join(f"C{i + 1}{j + 1} {C[i, j]:13.6g} {restoring_unit(i, j):9s}"
                                      for j in (2, 3, 4)).rstrip())
    g = res["gz_curve"]
    out.append(f"  GZ curve ({'free' if g['free_trim'] else 'fixed'} trim):")
    out.append("    heel[deg]     GZ[m]     KN[m]  trim[deg]  draft[m]")
    for row in zip(g["heel_deg"], g["gz"], g["kn"], g["trim_deg"], g["draft"]):
        out.append("    {:9.2f} {:9.4f} {:9.4f} {:10.4f} {:9.4f}".format(*row))
    print("\n".join(out))
    return 0
