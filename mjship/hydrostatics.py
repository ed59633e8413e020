"""Hydrostatics of a closed hull mesh: volume, centres, waterplane, metacentres, the 6x6
restoring matrix, equilibrium draft and trim, GZ / KN curves with free sinkage and trim.

Integrated exactly over the mesh clipped by the plane waterline (:mod:`mjship.geometry.clip`).
Heel = Euler roll phi, trim = Euler pitch theta, R = Ry(theta) Rx(phi); positive heel lifts the
port side, positive trim is bow down. ``hydrostatics(mesh, draft, heel, trim)`` puts the hull
point (0, 0, draft) in the calm water plane; ``equilibrium`` / ``gz_curve`` turn the hull about
G. GZ and KN as Rawson & Tupper (Basic Ship Theory, ch. 4). See docs/theory/hydrostatics.md.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mjship.conventions import G, RHO_SEA, rotation_matrix
from mjship.errors import InputError
from mjship.geometry.clip import Immersed


def _mesh_arrays(mesh):
    return np.asarray(mesh.vertices, float), np.asarray(mesh.faces)


def _check_positive(name, value):
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise InputError("must be positive and finite", field=name, value=value)
    return v


def _check_finite(name, value):
    v = float(value)
    if not np.isfinite(v):
        raise InputError("must be finite", field=name, value=value)
    return v


@dataclass
class Hydrostatics:
    """Hydrostatic properties at one floating position (lengths in m, hull frame unless said).

    volume [m^3]; displacement [kg] = rho V; cob: centre of buoyancy B (3,); waterplane_area
    [m^2]; cof: centre of flotation F (3,), the waterplane centroid; lcf = cof[0];
    i_t, i_l: waterplane second moments [m^4] about the axes through F parallel to the earth x
    (transverse moment, for heel) and y (longitudinal, for trim); bm_t = I_T/V, bm_l = I_L/V;
    kb = height of B above the keel (cob[2]); km_t = KB + BM_T, km_l = KB + BM_L; gm_t, gm_l =
    KM - KG when ``kg`` was given (else NaN); wetted_area [m^2] (hull surface below water).
    At a heel or trim other than zero the same definitions apply to the inclined waterplane
    (initial stability about that position; KB is then the hull-frame height of B)."""

    draft: float
    heel: float
    trim: float
    rho: float
    g: float
    volume: float
    displacement: float
    cob: np.ndarray
    waterplane_area: float
    cof: np.ndarray
    i_t: float
    i_l: float
    bm_t: float
    bm_l: float
    kb: float
    km_t: float
    km_l: float
    wetted_area: float
    kg: float = float("nan")
    gm_t: float = float("nan")
    gm_l: float = float("nan")

    @property
    def lcb(self):
        """Longitudinal centre of buoyancy, hull-frame x of B [m]."""
        return float(self.cob[0])

    @property
    def lcf(self):
        """Longitudinal centre of flotation, hull-frame x of F [m]."""
        return float(self.cof[0])

    @property
    def tpc(self):
        """Mass per unit immersion rho A_w [kg/m] (per metre, not per centimetre)."""
        return self.rho * self.waterplane_area

    def as_dict(self):
        """All fields as plain Python values (arrays as lists), e.g. for JSON.

        Returns
        -------
        dict
            Field name -> float or list, in the units of the class docstring.
        """
        out = {}
        for k, v in self.__dict__.items():
            out[k] = v.tolist() if isinstance(v, np.ndarray) else float(v)
        return out


def hydrostatics(mesh, draft, heel=0.0, trim=0.0, rho=RHO_SEA, g=G, kg=None):
    """Hydrostatic properties of a hull floating at a given draft, heel and trim.

    The hull point (0, 0, draft) lies in the calm water plane (see the module docstring).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed hull mesh in the hull frame (x forward, y port, z up, keel at z = 0) [m].
    draft : float
        Draft at midships (x = 0) [m].
    heel : float, optional
        Heel = Euler roll [rad], positive lifts the port side.
    trim : float, optional
        Trim = Euler pitch [rad], positive bow down.
    rho : float, optional
        Water density [kg/m^3].
    g : float, optional
        Gravitational acceleration [m/s^2].
    kg : float, optional
        Height of G above the keel [m]; adds ``gm_t`` and ``gm_l``.

    Returns
    -------
    Hydrostatics

    Raises
    ------
    InputError
        If the hull is out of the water at this draft.
    """
    draft = _check_finite("draft", draft)
    heel, trim = _check_finite("heel", heel), _check_finite("trim", trim)
    rho, g = _check_positive("rho", rho), _check_positive("g", g)
    v, f = _mesh_arrays(mesh)
    R = rotation_matrix(heel, trim, 0.0)
    p0 = np.array([0.0, 0.0, draft])
    im = Immersed((v - p0) @ R.T, f)
    vol = im.volume
    if vol <= 0:
        raise InputError("the hull is out of the water at this draft", field="draft", value=draft)
    cob = im.centroid @ R + p0
    cof = im.waterplane_centroid @ R + p0
    bm_t, bm_l = im.i11 / vol, im.i22 / vol
    kb = float(cob[2])
    res = Hydrostatics(draft=draft, heel=heel, trim=trim, rho=rho, g=g, volume=vol,
                       displacement=rho * vol, cob=cob, waterplane_area=im.waterplane_area,
                       cof=cof, i_t=im.i11, i_l=im.i22, bm_t=bm_t, bm_l=bm_l, kb=kb,
                       km_t=kb + bm_t, km_l=kb + bm_l, wetted_area=im.wetted_area)
    if kg is not None:
        res.kg = _check_finite("kg", kg)
        res.gm_t, res.gm_l = res.km_t - res.kg, res.km_l - res.kg
    return res


# --- floating about G ------------------------------------------------------------------------

def _immersed_about_g(v, f, cog, heel, trim, z_g):
    R = rotation_matrix(heel, trim, 0.0)
    ve = (v - cog) @ R.T
    ve[:, 2] += z_g
    return Immersed(ve, f), R


@dataclass
class Equilibrium:
    """Free-floating equilibrium at a fixed heel: heave z_g (earth z of G), trim [rad, bow down
    positive], draft at midships along the hull z axis (NaN where the centreline does not meet
    the water plane, e.g. at 90 deg heel), the immersed volume and B (earth frame, G at x = y =
    0), and the Newton iterations used. ``gz`` = righting lever about the earth x axis
    (positive when it rights a positive heel); ``kn`` = the same lever about the keel point."""

    heel: float
    trim: float
    z_g: float
    draft: float
    volume: float
    cob_earth: np.ndarray
    gz: float
    kn: float
    iterations: int


def _draft_at_midships(cog, heel, trim, z_g):
    R = rotation_matrix(heel, trim, 0.0)
    z_k = z_g - (R @ cog)[2]                        # earth z of the keel point (0, 0, 0)
    c = R[2, 2]
    return float(-z_k / c) if abs(c) > 1e-9 else float("nan")


def _heave_bracket(v, cog, heel, trim):
    R = rotation_matrix(heel, trim, 0.0)
    z = (v - cog) @ R[2]
    return -z.max(), -z.min()                       # z_g: hull just out, hull just under


def _solve_heave(v, f, cog, heel, trim, target):
    """z_G giving the target volume at fixed heel and trim: Newton (dV/dz_G = -A_w) kept inside
    a bracket, bisection where Newton leaves it."""
    lo, hi = _heave_bracket(v, cog, heel, trim)     # V(lo) = 0 (out), V(hi) = full
    tol = 1e-14 * (hi - lo)
    z = lo + (hi - lo) * 0.5
    for _ in range(200):
        im = _immersed_about_g(v, f, cog, heel, trim, z)[0]
        r = im.volume - target
        if r > 0:
            lo = z                                  # too deep: G must rise
        else:
            hi = z
        if abs(r) <= 1e-15 * target:
            return z
        aw = im.waterplane_area
        z_new = z + r / aw if aw > 0 else 0.5 * (lo + hi)
        if not lo < z_new < hi:
            z_new = 0.5 * (lo + hi)
        if abs(z_new - z) <= tol:
            return z_new
        z = z_new
    return z


def _float_at_heel(v, f, mass, cog, rho, heel, free_trim, guess=None, max_iter=50):
    """Newton on (z_G, theta) with the analytic hydrostatic Jacobian (derived for rotation about
    G: dV/dz = -A_w, dV/dtheta = int_wp x dA, d(int x dV)/dtheta = int_wp x^2 dA + V (z_B - z_G)),
    safeguarded by a bracketed heave solve."""
    target = mass / rho
    scale_l = float(np.ptp(v[:, 0]))
    trim = 0.0 if guess is None else guess[1]
    z_g = _solve_heave(v, f, cog, heel, trim, target)
    it = 0
    if free_trim:
        for it in range(1, max_iter + 1):
            im, _ = _immersed_about_g(v, f, cog, heel, trim, z_g)
            r1 = im.volume - target
            r2 = im.volume * im.centroid[0]           # int x dV, G at x = 0
            if abs(r1) <= 1e-13 * target and abs(r2) <= 1e-13 * target * scale_l:
                break
            aw, mx, mxx = im.waterplane_area, im.wp_m1[0], im.wp_m2[0, 0]
            jac = np.array([[-aw, mx], [-mx, mxx + im.volume * (im.centroid[2] - z_g)]])
            try:
                dz, dth = np.linalg.solve(jac, [-r1, -r2])
            except np.linalg.LinAlgError:
                dz, dth = 0.0, -np.sign(r2) * 0.01
            step = max(1.0, abs(dth) / 0.05)            # at most ~3 deg of trim per step
            trim += dth / step
            z_g = z_g + dz / step if step == 1.0 else _solve_heave(v, f, cog, heel, trim, target)
            if abs(dth) < 1e-15 and abs(dz) < 1e-14 * scale_l:
                break                                   # converged to round-off
        else:
            raise InputError(f"no free-trim equilibrium found at heel {np.degrees(heel):.2f} deg "
                             f"(trim residual {r2:.3g} m^4)", field="heel", value=heel)
    im, R = _immersed_about_g(v, f, cog, heel, trim, z_g)
    b = im.centroid
    k_earth = R @ (-cog)                          # keel point relative to G, earth axes
    gz = float(-b[1])                             # G at y = 0
    kn = float(k_earth[1] - b[1])
    return Equilibrium(heel=heel, trim=trim, z_g=z_g, draft=_draft_at_midships(cog, heel, trim, z_g),
                       volume=im.volume, cob_earth=b, gz=gz, kn=kn, iterations=it)


def _check_mass(v, f, mass, rho):
    mass = _check_positive("mass", mass)
    full = Immersed(v - [0.0, 0.0, v[:, 2].max() + 1.0], f).volume
    if mass >= rho * full:
        raise InputError(f"the ship is heavier than its whole hull can float "
                         f"({rho * full:.6g} kg at rho = {rho}): it sinks", field="mass", value=mass)
    return mass


def equilibrium(mesh, mass, cog=None, rho=RHO_SEA, heel=0.0, g=G, free_trim=True):
    """Free-floating equilibrium of the hull at a fixed heel.

    Displacement = mass and, with free trim, B and G on one vertical (LCB = LCG in the upright
    case). Solved by Newton on exact volumes to round-off (residuals 1e-13 relative), so the
    draft is exact to far below a millimetre for the mesh.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed hull mesh in the hull frame (x forward, y port, z up, keel at z = 0) [m].
    mass : float
        Ship mass [kg], below the mass of the fully immersed hull.
    cog : array_like, shape (3,), optional
        Centre of gravity G in the hull frame [m]; None: upright at zero trim (only the draft).
    rho : float, optional
        Water density [kg/m^3].
    heel : float, optional
        Fixed heel [rad].
    g : float, optional
        Gravitational acceleration [m/s^2] (not used by the solution).
    free_trim : bool, optional
        Solve for the trim as well as the sinkage.

    Returns
    -------
    Equilibrium
        Draft at midships [m], trim [rad] bow-down positive, z_g, GZ, KN, ...
    """
    v, f = _mesh_arrays(mesh)
    rho = _check_positive("rho", rho)
    mass = _check_mass(v, f, mass, rho)
    heel = _check_finite("heel", heel)
    if cog is None:
        cog, free_trim = np.zeros(3), False
    cog = np.asarray(cog, float)
    if cog.shape != (3,) or not np.all(np.isfinite(cog)):
        raise InputError("centre of gravity must be 3 finite numbers", field="cog", value=cog)
    return _float_at_heel(v, f, mass, cog, rho, heel, free_trim)


@dataclass
class GZCurve:
    """Righting levers over heel with free sinkage (and trim): heel [rad], gz [m], kn [m],
    trim [rad], z_g [m] (earth z of G), draft [m] at midships (NaN near 90 deg), volume [m^3];
    righting moment = rho g V GZ. Also ``mass``, ``cog``, ``rho``, ``g``."""

    heel: np.ndarray
    gz: np.ndarray
    kn: np.ndarray
    trim: np.ndarray
    z_g: np.ndarray
    draft: np.ndarray
    volume: np.ndarray
    mass: float
    cog: np.ndarray
    rho: float
    g: float = G
    extra: dict = field(default_factory=dict)

    @property
    def moment(self):
        """Righting moment rho g V GZ at each heel [N m]."""
        return self.rho * self.g * self.volume * self.gz

    def heel_for_moment(self, heeling_moment):
        """Smallest positive heel at which the righting moment equals a heeling moment.

        Linear interpolation between the computed heels.

        Parameters
        ----------
        heeling_moment : float
            Heeling moment [N m].

        Returns
        -------
        float
            Heel [rad]; NaN if never reached on the curve.
        """
        m = self.moment - heeling_moment
        idx = np.nonzero((m[:-1] <= 0) & (m[1:] > 0) | (m[:-1] > 0) & (m[1:] <= 0))[0]
        idx = idx[self.heel[idx] >= 0]
        if idx.size == 0:
            return float("nan")
        i = idx[0]
        return float(self.heel[i] - m[i] * (self.heel[i + 1] - self.heel[i]) / (m[i + 1] - m[i]))


def gz_curve(mesh, mass, cog, heels, rho=RHO_SEA, free_trim=True, g=G):
    """GZ and KN curves with free sinkage (and trim) over heel.

    At each heel the hull sinks (and trims, with ``free_trim``) to keep displacement = mass and
    LCB = LCG, then GZ is the horizontal lever between G and B about the earth x axis, positive
    righting (Rawson & Tupper). Each heel starts from the previous one's solution.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed hull mesh in the hull frame (x forward, y port, z up, keel at z = 0) [m].
    mass : float
        Ship mass [kg].
    cog : array_like, shape (3,)
        Centre of gravity G in the hull frame [m].
    heels : array_like
        Heel angles [rad] (any range, e.g. 0 .. pi/2).
    rho : float, optional
        Water density [kg/m^3].
    free_trim : bool, optional
        Let the hull trim freely.
    g : float, optional
        Gravitational acceleration [m/s^2] (for the righting moment).

    Returns
    -------
    GZCurve
    """
    v, f = _mesh_arrays(mesh)
    rho = _check_positive("rho", rho)
    mass = _check_mass(v, f, mass, rho)
    cog = np.asarray(cog, float)
    heels = np.atleast_1d(np.asarray(heels, float))
    if not np.all(np.isfinite(heels)):
        raise InputError("heel angles must be finite", field="heels", value=heels.tolist())
    out = []
    guess = None
    for h in heels:
        eq = _float_at_heel(v, f, mass, cog, rho, float(h), free_trim, guess)
        guess = (eq.z_g, eq.trim)
        out.append(eq)
    arr = {k: np.array([getattr(e, k) for e in out]) for k in
           ("gz", "kn", "trim", "z_g", "draft", "volume")}
    return GZCurve(heel=heels, mass=mass, cog=cog, rho=rho, g=g, **arr)


def cross_curves(mesh, masses, heels, lcg=0.0, rho=RHO_SEA, free_trim=True, g=G):
    """Cross curves of stability: KN for several displacements and heels.

    KN is the righting lever about the keel point K, the GZ of a G placed at K's height:
    cog = (lcg, 0, 0), so GZ = KN - KG sin(phi) for any KG on the centreline (Vredeveldt &
    Journee 1993, eqs 24-29, interpolate in such tables). With free trim the trim balance uses
    this G; a real KG moves the trimmed waterline only through the trim (second order at small
    trim).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Closed hull mesh in the hull frame (x forward, y port, z up, keel at z = 0) [m].
    masses : array_like, shape (n,)
        Ship masses [kg].
    heels : array_like, shape (k,)
        Heel angles [rad].
    lcg : float, optional
        Longitudinal position of G, hull-frame x [m].
    rho : float, optional
        Water density [kg/m^3].
    free_trim : bool, optional
        Let the hull trim freely.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray, shape (n, k)
        KN [m].
    """
    masses = np.atleast_1d(np.asarray(masses, float))
    cog = np.array([float(lcg), 0.0, 0.0])
    return np.array([gz_curve(mesh, m, cog, heels, rho=rho, free_trim=free_trim, g=g).gz
                     for m in masses])


def stiffness_matrix(ship_or_mesh, mass=None, cog=None, draft=None, trim=0.0, rho=None, g=None):
    """6x6 hydrostatic restoring matrix about G at the upright floating position.

    Definition and sign convention of Capytaine 3.0 (``compute_hydrostatic_stiffness`` for rigid
    dofs with rotation centre c = G; rows = influenced dof, columns = radiating dof, order
    surge..yaw):

        C33 = rho g A_w,        C34 = C43 = rho g int_wp (y - y_c) dA,
        C35 = C53 = -rho g int_wp (x - x_c) dA,    C45 = C54 = -rho g int_wp (x - x_c)(y - y_c) dA,
        C44 = rho g [int_wp (y - y_c)^2 dA + V (z_B - z_c)] - m g (z_G - z_c),
        C55 = rho g [int_wp (x - x_c)^2 dA + V (z_B - z_c)] - m g (z_G - z_c),
        C46 = -rho g V (x_B - x_c) + m g (x_G - x_c),  C56 = -rho g V (y_B - y_c) + m g (y_G - y_c)

    (earth axes at the floating position; the m g terms vanish about G). So C44 = rho g V GM_T
    and C55 = rho g V GM_L at equilibrium.

    Parameters
    ----------
    ship_or_mesh : mjship.ship.Ship or trimesh.Trimesh
        A Ship (its mesh, mass, cog, draft, trim, rho and g are used unless given here) or a
        closed hull mesh in the hull frame.
    mass : float, optional
        Ship mass [kg] (required for a bare mesh).
    cog : array_like, shape (3,), optional
        Centre of gravity in the hull frame [m] (required for a bare mesh).
    draft : float, optional
        Draft at midships [m] (required for a bare mesh).
    trim : float, optional
        Trim [rad], bow down positive.
    rho : float, optional
        Water density [kg/m^3]; default the Ship's or 1025.
    g : float, optional
        Gravitational acceleration [m/s^2]; default the Ship's or 9.81.

    Returns
    -------
    ndarray, shape (6, 6)
        C [N/m, N, N m/rad] about G, earth axes.
    """
    if hasattr(ship_or_mesh, "mesh") and hasattr(ship_or_mesh, "cog"):
        s = ship_or_mesh
        mesh = s.mesh
        mass = s.mass if mass is None else mass
        cog = s.cog if cog is None else cog
        draft = s.draft if draft is None else draft
        trim = getattr(s, "trim", 0.0) if trim == 0.0 else trim
        rho = s.rho if rho is None else rho
        g = s.g if g is None else g
    else:
        mesh = ship_or_mesh
    rho = RHO_SEA if rho is None else _check_positive("rho", rho)
    g = G if g is None else _check_positive("g", g)
    if mass is None or cog is None or draft is None:
        raise InputError("stiffness_matrix needs mass, cog and draft for a bare mesh", field="mass",
                         value=mass)
    v, f = _mesh_arrays(mesh)
    R = rotation_matrix(0.0, float(trim), 0.0)
    p0 = np.array([0.0, 0.0, float(draft)])
    im = Immersed((v - p0) @ R.T, f)
    c = R @ (np.asarray(cog, float) - p0)            # G in the earth frame
    xc, yc, zc = c
    aw, (mx, my), m2 = im.waterplane_area, im.wp_m1, im.wp_m2
    iyy = m2[1, 1] - 2 * yc * my + yc ** 2 * aw      # int (y - yc)^2
    ixx = m2[0, 0] - 2 * xc * mx + xc ** 2 * aw
    ixy = m2[0, 1] - xc * my - yc * mx + xc * yc * aw
    vol, b = im.volume, im.centroid
    rg, mg = rho * g, float(mass) * g
    C = np.zeros((6, 6))
    C[2, 2] = rg * aw
    C[2, 3] = C[3, 2] = rg * (my - yc * aw)
    C[2, 4] = C[4, 2] = -rg * (mx - xc * aw)
    C[3, 3] = rg * (iyy + vol * (b[2] - zc)) - mg * (c[2] - zc)
    C[3, 4] = C[4, 3] = -rg * ixy
    C[4, 4] = rg * (ixx + vol * (b[2] - zc)) - mg * (c[2] - zc)
    C[3, 5] = -rg * vol * (b[0] - xc) + mg * (c[0] - xc)
    C[4, 5] = -rg * vol * (b[1] - yc) + mg * (c[1] - yc)
    return C
