"""Hydrostatics checks for ``mjship validate``: the box barge against its closed forms
and an independent 2-D slicing, the Wigley hull's block coefficient under refinement, the
equilibrium draft, and the restoring matrix against Capytaine."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from mjship import hydrostatics as hs
from mjship.conventions import G, RHO_SEA
from mjship.geometry import hulls
from mjship.validate.registry import CheckResult, check

BOX = dict(L=100.0, B=16.0, D=10.0, T=6.0, KG=5.0)     # assets/ships/box_barge.toml
WIGLEY = dict(L=100.0, B=10.0, T=6.25, D=10.0)


def polygon_below(poly, n, c):
    """Area and centroid of the part of a convex polygon where p . n < c.

    One Sutherland-Hodgman pass and the shoelace formulas: an independent 2-D reference for the
    mesh clipping.

    Parameters
    ----------
    poly : ndarray (k, 2)
        Vertices in order [m].
    n : ndarray (2,)
        Unit normal of the cutting line.
    c : float
        Offset of the cutting line along ``n`` [m].

    Returns
    -------
    area : float
        Area of the kept part [m^2].
    centroid : ndarray (2,)
        Its centroid [m].
    """
    dist = poly @ n - c
    out = []
    k = len(poly)
    for i in range(k):
        p, q, dp, dq = poly[i], poly[(i + 1) % k], dist[i], dist[(i + 1) % k]
        if dp < 0:
            out.append(p)
        if (dp < 0) != (dq < 0):
            out.append(p + dp / (dp - dq) * (q - p))
    P = np.array(out)
    y, z = P[:, 0], P[:, 1]
    cr = y * np.roll(z, -1) - np.roll(y, -1) * z
    a = cr.sum() / 2
    return a, np.array([((y + np.roll(y, -1)) * cr).sum(),
                        ((z + np.roll(z, -1)) * cr).sum()]) / (6 * a)


def box_gz_slicing(B, D, T, KG, phi):
    """Independent GZ of a box barge (a prism, so no trim) by 2-D slicing.

    The rectangular section is clipped by the heeled waterline (:func:`polygon_below`), the
    waterline offset found by Brent's method so that the section area stays B T.

    Parameters
    ----------
    B, D, T, KG : float
        Beam, depth, draught and height of G above the keel [m].
    phi : float
        Heel [rad], positive lifting port.

    Returns
    -------
    float
        GZ [m]: the earth-horizontal distance from B to G, positive righting.
    """
    poly = np.array([[-B / 2, 0.0], [B / 2, 0.0], [B / 2, D], [-B / 2, D]])
    n = np.array([np.sin(phi), np.cos(phi)])            # earth up in hull (y, z) coordinates

    def clip(c):
        return polygon_below(poly, n, c)

    lo, hi = (poly @ n).min(), (poly @ n).max()
    c = brentq(lambda c: clip(c)[0] - B * T, lo + 1e-12, hi - 1e-12, xtol=1e-14)
    _, b = clip(c)
    e_y = np.array([np.cos(phi), -np.sin(phi)])          # earth horizontal y in hull (y, z)
    return float((np.array([0.0, KG]) - b) @ e_y)


def _plot(path, series, xlabel, ylabel, title, logy=False):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for x, y, style, label in series:
        ax.plot(x, y, style, label=label)
    if logy:
        ax.set_yscale("log")
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)


@check("hydrostatics_box_barge", reference="closed form: V = L B T, KB = T/2, BM = B^2/(12T), "
       "BM_L = L^2/(12T)")
def box_barge(outdir):
    """Volume, KB, BM_T, BM_L, GM_T, GM_L and waterplane area of the 100 x 16 x 10 m box mesh
    at 6 m draught against the closed forms. A plane cut of a planar mesh is exact, so the
    tolerance (1e-9 relative) is rounding only."""
    L, B, D, T, KG = (BOX[k] for k in ("L", "B", "D", "T", "KG"))
    r = hs.hydrostatics(hulls.box(L, B, D, n_x=5, n_y=2, n_z=3), T, kg=KG)
    exact = {"volume": L * B * T, "kb": T / 2, "bm_t": B ** 2 / (12 * T),
             "bm_l": L ** 2 / (12 * T), "gm_t": T / 2 + B ** 2 / (12 * T) - KG,
             "gm_l": T / 2 + L ** 2 / (12 * T) - KG, "waterplane_area": L * B}
    rows = [{"quantity": k, "mjship": float(getattr(r, k)), "exact": v,
             "rel_dev": abs(getattr(r, k) / v - 1)} for k, v in exact.items()]
    dev = max(row["rel_dev"] for row in rows)
    return CheckResult("V, KB, BM_T, BM_L, GM_T, GM_L, A_w", dev, 1e-9, dev <= 1e-9,
                       f"box {L} x {B} x {D} m at T = {T} m, KG = {KG} m: largest relative "
                       f"deviation {dev:.2e} (a plane cut of a planar mesh is exact)", rows)


@check("hydrostatics_box_gz", reference="wall-sided formula GZ = sin(phi)(GM + BM/2 tan^2 phi); "
       "2-D slicing of the box section beyond deck-edge immersion")
def box_gz(outdir):
    """GZ of the box barge from 0 to 90 deg heel (free sinkage and trim) against the wall-sided
    formula up to deck-edge immersion or bilge emergence, and against an independent 2-D slicing
    over the whole range. Both references are exact for a prism, so 1e-6 m allows only for
    rounding and the equilibrium solver's tolerance."""
    L, B, D, T, KG = (BOX[k] for k in ("L", "B", "D", "T", "KG"))
    heels = np.radians(np.arange(0.0, 90.1, 1.0))
    c = hs.gz_curve(hulls.box(L, B, D), RHO_SEA * L * B * T, [0.0, 0.0, KG], heels)
    BM, GM = B ** 2 / (12 * T), T / 2 + B ** 2 / (12 * T) - KG
    limit = min(np.arctan((D - T) / (B / 2)), np.arctan(T / (B / 2)))
    wall = heels <= limit
    ws = np.sin(heels) * (GM + BM / 2 * np.tan(heels) ** 2)
    ref = np.array([box_gz_slicing(B, D, T, KG, p) for p in heels])
    dev_ws = float(np.abs(c.gz[wall] - ws[wall]).max())
    dev_sl = float(np.abs(c.gz - ref).max())
    deg = np.degrees(heels)
    plot = _plot(Path(outdir) / "hydrostatics_box_gz.png",
                 [(deg, c.gz, "k-", "mjship (mesh, free sinkage and trim)"),
                  (deg[wall], ws[wall], "r--", "wall-sided formula"),
                  (deg[::5], ref[::5], "bo", "2-D slicing")],
                 "heel [deg]", "GZ [m]", f"Box barge {L:g} x {B:g} x {D:g} m, T {T:g} m, KG {KG:g} m")
    table = [{"heel_deg": float(d), "gz_mjship": float(g), "gz_slicing": float(s),
              "gz_wall_sided": float(w) if d <= np.degrees(limit) else float("nan")}
             for d, g, s, w in zip(deg[::10], c.gz[::10], ref[::10], ws[::10])]
    return [CheckResult("GZ vs wall-sided up to deck-edge immersion [m]", dev_ws, 1e-6,
                        dev_ws <= 1e-6, f"0 to {np.degrees(limit):.2f} deg: max |dGZ| = "
                        f"{dev_ws:.2e} m", table, [plot]),
            CheckResult("GZ vs 2-D slicing, 0-90 deg [m]", dev_sl, 1e-6, dev_sl <= 1e-6,
                        f"max |dGZ| = {dev_sl:.2e} m over 0-90 deg")]


@check("hydrostatics_wigley_cb", reference="Wigley hull, analytic Cb = 4/9")
def wigley_cb(outdir):
    """Block coefficient of Wigley meshes of 4 to 32 segments against the analytic 4/9. The
    piecewise-linear surface under-estimates the volume to second order: the finest mesh must be
    within 1e-3 and the observed order above 1.8."""
    L, B, T, D = (WIGLEY[k] for k in ("L", "B", "T", "D"))
    ns = np.array([4, 8, 16, 32])
    errs = []
    for n in ns:
        m = hulls.wigley(L, B, T, D, n_x=2 * n + 1, n_z=n, n_above=1)
        errs.append(abs(hs.hydrostatics(m, T).volume / (L * B * T) / (4 / 9) - 1))
    errs = np.array(errs)
    order = float(np.log2(errs[-2] / errs[-1]))
    plot = _plot(Path(outdir) / "hydrostatics_wigley_cb.png",
                 [(ns, errs, "ko-", "|Cb / (4/9) - 1|"),
                  (ns, errs[0] * (ns[0] / ns) ** 2, "r--", "second order")],
                 "segments per half length and per draft", "relative error", "Wigley volume",
                 logy=True)
    rows = [{"n": int(n), "rel_error": float(e)} for n, e in zip(ns, errs)]
    ok = errs[-1] < 1e-3 and order > 1.8
    return CheckResult("Cb relative error at the finest mesh", float(errs[-1]), 1e-3, ok,
                       f"errors {', '.join(f'{e:.2e}' for e in errs)}; observed order {order:.2f} "
                       "(piecewise-linear surface: 2 expected)", rows, [plot])


@check("hydrostatics_equilibrium_draft", reference="Wigley hull at its analytic displacement "
       "rho (4/9) L B T: design draft")
def equilibrium_draft(outdir):
    """Equilibrium draught of the Wigley mesh for its own displacement at T (solver accuracy,
    1e-9 m) and for the analytic displacement rho (4/9) L B T (1e-3 m: the 161 x 40 mesh's
    volume deficit under the curved surface makes it float deeper; measured 0.8 mm)."""
    L, B, T, D = (WIGLEY[k] for k in ("L", "B", "T", "D"))
    m = hulls.wigley(L, B, T, D, n_x=161, n_z=40, n_above=1)
    exact = hs.equilibrium(m, hs.hydrostatics(m, T).displacement, None).draft
    eq = hs.equilibrium(m, RHO_SEA * 4 / 9 * L * B * T, None)
    dev = abs(eq.draft - T)
    return [CheckResult("draft for the mesh's own displacement [m]", abs(exact - T), 1e-9,
                        abs(exact - T) <= 1e-9, f"solver accuracy: |d - T| = {abs(exact - T):.1e} m"),
            CheckResult("draft for the analytic displacement [m]", dev, 1e-3, dev <= 1e-3,
                        f"T = {T} m, found {eq.draft:.5f} m ({len(m.faces)} faces; the rest is the "
                        "mesh's volume deficit)")]


@check("hydrostatics_stiffness_capytaine", reference="Capytaine 3.0 compute_hydrostatic_stiffness "
       "(box, Richardson-extrapolated over two resolutions)", slow=True)
def stiffness_capytaine(outdir):
    """6x6 hydrostatic stiffness of a 20 x 6 x 4 m box with LCG 0.7 m against Capytaine's,
    Richardson-extrapolated over two resolutions. The box waterplane is integrated exactly by
    mjship and to second order by Capytaine; after extrapolation 1e-6 of max |C| remains."""
    import capytaine as cpt
    L, B, D, T = 20.0, 6.0, 4.0, 1.5
    cog = np.array([0.7, 0.0, 0.5 + T])
    mass = RHO_SEA * L * B * T
    ours = hs.stiffness_matrix(hulls.box(L, B, D), mass=mass, cog=cog, draft=T)
    res = []
    for n in (1, 2):
        mesh = cpt.mesh_parallelepiped(size=(L, B, D), center=(0, 0, D / 2 - T),
                                       resolution=(10 * n, 6 * n, 4 * n))
        c_e = cog - [0, 0, T]
        body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=c_e),
                                center_of_mass=c_e, mass=mass)
        res.append(body.compute_hydrostatic_stiffness(rho=RHO_SEA, g=G).values)
    extrap = (4 * res[1] - res[0]) / 3
    scale = np.abs(ours).max()
    dev = float(np.abs(extrap - ours).max() / scale)
    names = ["C33", "C44", "C55", "C35", "C46"]
    idx = [(2, 2), (3, 3), (4, 4), (2, 4), (3, 5)]
    rows = [{"term": n, "mjship": float(ours[i]), "capytaine_fine": float(res[1][i]),
             "capytaine_extrapolated": float(extrap[i])} for n, i in zip(names, idx)]
    return CheckResult("6x6 stiffness, max |dC| / max |C|", dev, 1e-6, dev <= 1e-6,
                       f"box {L} x {B} x {D} m at T = {T} m, LCG 0.7 m: {dev:.1e} (Capytaine's "
                       "waterplane quadrature is second order; extrapolated)", rows)
