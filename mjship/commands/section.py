"""``mjship section``: 2-D added mass and damping of one section (checking and teaching).

Offsets file: two columns y z (whitespace or comma separated, '#' comments), one closed contour;
a blank line starts another contour (twin hulls). Coefficients are per unit length, DOFs
[sway, heave, roll] about the waterline on the centreline (see mjship.strip.section)."""
from __future__ import annotations

import json

import numpy as np

from mjship.errors import InputError


#: units of the printed sectional coefficients per unit length, (sway, heave, roll, sway-roll):
#: 3-D kg, kg m^2, kg m and N s/m, N m s, N s over a metre of length
_A_UNITS = ("kg/m", "kg/m", "kg m", "kg")
_B_UNITS = ("N s/m^2", "N s/m^2", "N s", "N s/m")


def _unit_matrix(u):
    """3x3 units [sway, heave, roll] from (22, 33, 44, 24) (heave-roll coupling as sway-roll)."""
    return [[u[0], u[0], u[3]], [u[0], u[1], u[3]], [u[3], u[3], u[2]]]


def add_parser(sub):
    """Register the ``section`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("section", help="2-D section added mass and damping (Lewis or close-fit)")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--circle", type=float, metavar="R", help="semicircle of radius R")
    g.add_argument("--rectangle", type=float, nargs=2, metavar=("B", "T"), help="box section")
    g.add_argument("--offsets", metavar="FILE", help="closed contour(s): lines 'y z'")
    p.add_argument("--omega", type=float, nargs="+", required=True, help="frequencies [rad/s]")
    p.add_argument("--method", choices=("closefit", "lewis"), default="closefit")
    p.add_argument("--panels", type=int, default=64, help="panels over the wetted contour")
    p.add_argument("--rho", type=float, default=1025.0)
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=run)


def read_offsets(path):
    """Section contours from an offsets file (module docstring).

    Parameters
    ----------
    path : str
        The file: lines ``y z`` [m], a blank line between contours.

    Returns
    -------
    list of ndarray (n, 2)
        Contours (y, z) [m].
    """
    contours, cur = [], []
    try:
        lines = open(path).read().splitlines()
    except OSError as exc:
        raise InputError(f"cannot read offsets: {exc}", file=path) from exc
    for n, line in enumerate(lines + [""], 1):
        line = line.split("#")[0].strip()
        if not line:
            if cur:
                contours.append(np.array(cur)); cur = []
            continue
        try:
            y, z = (float(v) for v in line.replace(",", " ").split())
        except ValueError:
            raise InputError("expected two numbers 'y z'", file=path, field=f"line {n}", value=line)
        cur.append((y, z))
    if not contours:
        raise InputError("no offsets", file=path)
    return contours


def run(args):
    """Run ``mjship section`` with the parsed ``args`` (prints a table or JSON); returns the
    exit code."""
    from mjship.strip.section import rectangle_contour, semicircle_contour, solve_section
    if args.circle is not None:
        if args.circle <= 0:
            raise InputError("radius must be positive", field="--circle", value=args.circle)
        contours = [semicircle_contour(args.circle, 400)]
    elif args.rectangle is not None:
        b, t = args.rectangle
        if b <= 0 or t <= 0:
            raise InputError("beam and draft must be positive", field="--rectangle", value=(b, t))
        contours = [rectangle_contour(b, t)]
    else:
        contours = read_offsets(args.offsets)
    s = solve_section(contours, np.array(args.omega), method=args.method, n_panels=args.panels,
                      rho=args.rho)
    names = ("sway", "heave", "roll")
    if args.json:
        out = {"method": s.method, "omega": s.omega.tolist(),
               "added_mass": s.added_mass.tolist(), "damping": s.damping.tolist(),
               "a_inf": s.a_inf.tolist(), "dofs": names,
               "trapped_wave_omega": s.trapped_wave_omega.tolist(),
               "near_trapped": s.near_trapped.tolist(), "units": "SI per unit length",
               "units_added_mass": _unit_matrix(_A_UNITS),
               "units_damping": _unit_matrix(_B_UNITS), "units_omega": "rad/s",
               "lewis": None if s.lewis is None else [float(v) for v in s.lewis]}
        print(json.dumps(out, indent=1))
        return 0
    print(f"# {s.method}: per unit length, about the waterline centre; rho = {s.rho} kg/m^3")
    heads = [f"A_{k} [{u}]" for k, u in zip(("22", "33", "44", "24"), _A_UNITS)] + \
            [f"B_{k} [{u}]" for k, u in zip(("22", "33", "44", "24"), _B_UNITS)]
    print(f"{'omega [rad/s]':>13} " + " ".join(f"{h:>14}" for h in heads))
    for i, w in enumerate(s.omega):
        A, B = s.added_mass[i], s.damping[i]
        vals = [A[0, 0], A[1, 1], A[2, 2], A[0, 2], B[0, 0], B[1, 1], B[2, 2], B[0, 2]]
        flag = "  near trapped-wave frequency" if s.near_trapped.size and s.near_trapped[i] else ""
        print(f"{w:13.4f} " + " ".join(f"{v:14.4g}" for v in vals) + flag)
    print(f"{'inf':>13} " + " ".join(f"{v:14.4g}" for v in (s.a_inf[0, 0], s.a_inf[1, 1], s.a_inf[2, 2], s.a_inf[0, 2])))
    if s.lewis is not None:
        print(f"# Lewis a1 = {s.lewis[0]:.4f}, a3 = {s.lewis[1]:.4f}, M_s = {s.lewis[2]:.4f}"
              + (" (area coefficient clamped)" if s.lewis[3] else ""))
    return 0
