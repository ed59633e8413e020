"""Parametric hull generators: box barge, Wigley hull, Lewis-section monohull.

All return a watertight :class:`trimesh.Trimesh` with outward normals in the hull frame of
:mod:`mjship.conventions`: x forward from -L/2 (stern) to +L/2 (bow), midships at x = 0, y to
port, z up with the keel (baseline) at z = 0, deck at z = depth.

Construction: each hull is lofted through ``n_x`` stations; at each station the section is a
closed ring running from the keel on the centreline up the port side, across the deck to
starboard and down the starboard side. Neighbouring rings are joined by two triangles per
segment; ends with a finite section are closed by a fan to the section centroid; ends whose section
has zero beam (Wigley, Lewis hull) collapse onto the centreline stem, and the resulting duplicate
vertices and zero-area triangles are merged away. Face count (before merging) is about
``2 (n_x - 1) n_ring`` with ``n_ring`` the ring's point count (see each generator), so a
~2000-face hull is e.g. ``wigley(..., n_x=45, n_z=9, n_above=2, n_deck=1)``. The triangulation
is mirror-symmetric about the centre plane, so upright hydrostatics have y_B = 0 exactly.
"""
from __future__ import annotations

import numpy as np
import trimesh

from mjship.errors import InputError, MeshError


# at most this many stations / points per section edge: beyond it a hull of millions of
# triangles would take minutes and gigabytes to build (a typo such as n_x = 40000 for 40)
MAX_COUNT = 2000


def _positive(name, value):
    if isinstance(value, (bool, str)) or not isinstance(value, (int, float, np.number)):
        raise InputError("must be a positive finite number", field=name, value=value)
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise InputError("must be a positive finite number", field=name, value=value)
    return v


def _count(name, value, minimum):
    if (isinstance(value, (bool, str)) or not isinstance(value, (int, float, np.number))
            or not np.isfinite(value) or int(value) != value or int(value) < minimum):
        raise InputError(f"must be an integer >= {minimum}", field=name, value=value)
    if int(value) > MAX_COUNT:
        raise InputError(f"must be at most {MAX_COUNT} (a finer hull takes minutes to build and "
                         "gigabytes to hold)", field=name, value=value)
    return int(value)


def _ring(half_y, half_z, deck_z, n_deck):
    """Closed section ring from the port half-contour (keel -> deck edge, y >= 0).

    half_y, half_z: (n_x, k) arrays; the first point is on the centreline (y = 0) at the keel.
    Returns (n_x, n_ring, 2) ring in (y, z), counter-clockwise seen from ahead (y right, z up),
    i.e. its right-hand axis is +x. ``n_deck`` deck segments per half beam, so the deck has a
    point on the centreline and the ring has an even number of points, mirror-symmetric."""
    n_x, k = half_y.shape
    edge = half_y[:, -1:]
    s = np.linspace(1.0, -1.0, 2 * n_deck + 1)[1:-1]    # interior deck points, port -> starboard
    deck_y = edge * s[None, :]
    deck_zz = np.full_like(deck_y, deck_z)
    # starboard half: reversed, without the shared keel point
    star_y = -half_y[:, :0:-1]
    star_z = half_z[:, :0:-1]
    y = np.concatenate([half_y, deck_y, star_y], axis=1)
    z = np.concatenate([half_z, deck_zz, star_z], axis=1)
    return np.stack([y, z], axis=-1)


def _loft(x, rings):
    """Triangulate rings (n_x, n_r, 2) at stations x (n_x,) into a closed, outward mesh."""
    n_x, n_r, _ = rings.shape
    verts = np.concatenate([np.repeat(x, n_r)[:, None], rings.reshape(-1, 2)], axis=1)
    i = np.arange(n_x - 1)[:, None] * n_r
    j = np.arange(n_r)[None, :]
    jn = (j + 1) % n_r
    a, b, c, d = (np.broadcast_to(q, (n_x - 1, n_r)) for q in
                  (i + j, i + jn, i + n_r + jn, i + n_r + j))
    # port segments split along a-c, their starboard mirrors along b-d: the triangulation is
    # then mirror-symmetric about y = 0 (ring point j mirrors to n_r - j; n_r is even)
    port = np.broadcast_to(j < n_r // 2, a.shape)
    t1 = np.where(port[..., None], np.stack([a, b, c], -1), np.stack([a, b, d], -1))
    t2 = np.where(port[..., None], np.stack([a, c, d], -1), np.stack([b, c, d], -1))
    faces = [t1.reshape(-1, 3), t2.reshape(-1, 3)]
    extra = []
    for end, sign in ((0, -1), (n_x - 1, 1)):
        ring = rings[end]
        if np.max(np.abs(ring[:, 0])) <= 1e-12 * max(1.0, np.ptp(ring[:, 1])):
            continue  # zero-beam end: the ring collapses onto the stem line when merged
        centre = len(verts) + len(extra)
        extra.append([x[end], *ring.mean(axis=0)])
        k = end * n_r + np.arange(n_r)
        kn = end * n_r + (np.arange(n_r) + 1) % n_r
        fan = np.stack([np.full(n_r, centre), kn, k], -1) if sign < 0 else \
            np.stack([np.full(n_r, centre), k, kn], -1)
        faces.append(fan)
    if extra:
        verts = np.concatenate([verts, np.array(extra)], axis=0)
    mesh = trimesh.Trimesh(verts, np.concatenate(faces), process=False)
    # merge the collapsed stem / shared points, then drop the zero-area triangles they leave
    mesh.merge_vertices(digits_vertex=9)
    mesh.update_faces(mesh.nondegenerate_faces(height=1e-12))
    # where port and starboard meet on a collapsed stem the same triangle can appear twice with
    # opposite winding (a zero-volume flap): drop both copies
    key = np.sort(mesh.faces, axis=1)
    _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    mesh.update_faces(cnt[inv.ravel()] == 1)
    mesh.remove_unreferenced_vertices()
    if not mesh.is_watertight or mesh.volume <= 0:
        raise MeshError("hull generator produced an open or inverted mesh "
                        f"(watertight={mesh.is_watertight}, volume={mesh.volume:.6g}); "
                        "increase the resolution")
    return mesh


def box(length, beam, depth, n_x=2, n_y=1, n_z=1):
    """Rectangular box barge L x B x D: x in [-L/2, L/2], y in [-B/2, B/2], z in [0, D].

    Planar faces, so any hydrostatic integral of it is exact; the resolution only serves to give
    a wanted face count (about 4 (n_x - 1)(2 n_y + n_z) + 2 n_ring).

    Parameters
    ----------
    length, beam, depth : float
        L, B, D [m], > 0.
    n_x : int, optional
        Number of stations, >= 2.
    n_y : int, optional
        Bottom / deck segments per half beam, >= 1.
    n_z : int, optional
        Segments up each side, >= 1.

    Returns
    -------
    trimesh.Trimesh
        Closed mesh in the hull frame (x forward, y port, z up, keel at z = 0), outward normals.
    """
    L, B, D = (_positive(n, v) for n, v in (("length", length), ("beam", beam), ("depth", depth)))
    n_x, n_y, n_z = _count("n_x", n_x, 2), _count("n_y", n_y, 1), _count("n_z", n_z, 1)
    x = np.linspace(-L / 2, L / 2, n_x)
    hy = np.concatenate([np.linspace(0, B / 2, n_y + 1), np.full(n_z, B / 2)])
    hz = np.concatenate([np.zeros(n_y + 1), np.linspace(0, D, n_z + 1)[1:]])
    ring = _ring(np.tile(hy, (n_x, 1)), np.tile(hz, (n_x, 1)), D, n_y)
    return _loft(x, ring)


def wigley(length, beam, draft, depth, n_x=41, n_z=12, n_above=2, n_deck=1):
    """Wigley hull (Wigley 1934; the ITTC seakeeping form with a parabolic waterline and section).

        y = B/2 (1 - (2x/L)^2) (1 - (zeta/T)^2),   -T <= zeta <= 0,

    with zeta = z - T measured up from the design waterline (hull frame z = T + zeta). Its exact
    displaced volume at the design draft is (4/9) L B T, i.e. Cb = 4/9. Above the design
    waterline (T < z <= depth) the sides continue vertically, y = B/2 (1 - (2x/L)^2): the analytic
    surface has dy/dzeta = 0 at zeta = 0, so this wall-sided topside joins it with a continuous
    slope. The deck is flat at z = depth and the ends are vertical stem and stern lines (zero
    beam at x = +-L/2). The design waterline z = T is a row of vertices, so the design draft is
    captured exactly.

    Parameters
    ----------
    length, beam, draft, depth : float
        L, B, T, D [m], > 0, with D > T.
    n_x : int, optional
        Stations, uniform in x, >= 3.
    n_z : int, optional
        Segments below the waterline (uniform: both parabolas have constant curvature), >= 2.
    n_above : int, optional
        Segments of topside, >= 1.
    n_deck : int, optional
        Deck segments per half beam, >= 1.

    Returns
    -------
    trimesh.Trimesh
        Closed mesh in the hull frame (x forward from midships, y port, z up, keel at z = 0).
    """
    L, B, T, D = (_positive(n, v) for n, v in
                  (("length", length), ("beam", beam), ("draft", draft), ("depth", depth)))
    if D <= T:
        raise InputError(f"the depth must exceed the draft {T} m", field="depth", value=depth)
    n_x, n_z = _count("n_x", n_x, 3), _count("n_z", n_z, 2)
    n_above, n_deck = _count("n_above", n_above, 1), _count("n_deck", n_deck, 1)
    x = np.linspace(-L / 2, L / 2, n_x)
    zeta = np.linspace(-T, 0.0, n_z + 1)       # uniform: the section parabola's curvature is constant
    z_half = np.concatenate([T + zeta, np.linspace(T, D, n_above + 1)[1:]])
    zeta_c = np.minimum(z_half - T, 0.0)
    hy = B / 2 * (1 - (2 * x[:, None] / L) ** 2) * (1 - (zeta_c[None, :] / T) ** 2)
    hz = np.tile(z_half, (n_x, 1))
    return _loft(x, _ring(hy, hz, D, n_deck))


def lewis_hull(length, beam, draft, depth, cb, cm=0.98, cwp=None, n_x=41, n_z=12, n_above=2,
               n_deck=1):
    """Monohull with Lewis-form sections from principal dimensions.

    Longitudinal distributions (a simple parametric form chosen here, documented because the
    sections' shapes follow from it): waterline half-beam and section area

        b(x) = B/2 (1 - |2x/L|^p_w),   A(x) = cm B T (1 - |2x/L|^p_a),

    with p_a = cb / (cm - cb) so that the integral of A gives cb L B T, and p_w = cwp / (1 - cwp)
    so that the waterplane coefficient is cwp. Each station is the Lewis form (Lewis 1929, via
    :func:`mjship.strip.lewis.lewis_coefficients`) of beam 2 b(x), draft T and area coefficient
    sigma = A / (2 b T), clamped into the valid range of Vredeveldt & Journee (1993). Where the
    clamp acts the section area changes, so the mesh's actual block coefficient can differ from
    ``cb`` (compute it from the mesh volume at draft T). Full Lewis forms (sigma near 1) bulge
    slightly below the keel point off the centreline; those points are flattened onto the
    baseline z = 0. Above the waterline the sides are vertical to the flat deck at ``depth``; the
    ends are zero-beam stem and stern lines.

    Parameters
    ----------
    length, beam, draft, depth : float
        L, B, T, D [m], > 0, with D > T.
    cb : float
        Block coefficient, 0 < cb < cm.
    cm : float, optional
        Midship coefficient in (0, 1].
    cwp : float, optional
        Waterplane coefficient in (cb, 1); default (1 + 2 cb) / 3, a usual design estimate.
    n_x : int, optional
        Stations, uniform in x, >= 3.
    n_z : int, optional
        Segments of each section below the waterline, >= 2.
    n_above : int, optional
        Segments of topside, >= 1.
    n_deck : int, optional
        Deck segments per half beam, >= 1.

    Returns
    -------
    trimesh.Trimesh
        Closed mesh in the hull frame (x forward from midships, y port, z up, keel at z = 0).
    """
    L, B, T, D, cb, cm, cwp = _lewis_parameters(length, beam, draft, depth, cb, cm, cwp)
    n_x, n_z = _count("n_x", n_x, 3), _count("n_z", n_z, 2)
    n_above, n_deck = _count("n_above", n_above, 1), _count("n_deck", n_deck, 1)
    x = np.linspace(-L / 2, L / 2, n_x)
    b, sigma = _lewis_distributions(x, L, B, T, cb, cm, cwp)
    hy, hz = _lewis_sections(b, sigma, T, n_z)
    hy, hz = _topside(hy, hz, T, D, n_above)
    return _loft(x, _ring(hy, hz, D, n_deck))


def _lewis_parameters(length, beam, draft, depth, cb, cm, cwp):
    """Checked L, B, T, D, cb, cm and cwp (default (1 + 2 cb) / 3) of :func:`lewis_hull`."""
    L, B, T, D = (_positive(n, v) for n, v in
                  (("length", length), ("beam", beam), ("draft", draft), ("depth", depth)))
    cb, cm = _positive("cb", cb), _positive("cm", cm)
    if D <= T:
        raise InputError(f"the depth must exceed the draft {T} m", field="depth", value=depth)
    if cm > 1:
        raise InputError("midship coefficient must be in (0, 1]", field="cm", value=cm)
    if cb >= cm:
        raise InputError(f"block coefficient must be below the midship coefficient cm = {cm}",
                         field="cb", value=cb)
    cwp = (1 + 2 * cb) / 3 if cwp is None else _positive("cwp", cwp)
    if not cb < cwp < 1:
        raise InputError(f"waterplane coefficient must lie in (cb, 1) = ({cb}, 1)", field="cwp",
                         value=cwp)
    return L, B, T, D, cb, cm, cwp


def _lewis_distributions(x, L, B, T, cb, cm, cwp):
    """Waterline half-beam b(x) and area coefficient sigma(x) (1 at zero-beam ends)."""
    p_a, p_w = cb / (cm - cb), cwp / (1 - cwp)
    xi = np.abs(2 * x / L)
    b = B / 2 * (1 - xi ** p_w)
    area = cm * B * T * (1 - xi ** p_a)
    inner = b > 0
    sigma = np.ones_like(b)
    sigma[inner] = area[inner] / (2 * b[inner] * T)
    return b, sigma


def _lewis_sections(b, sigma, T, n_z):
    """Port half-contours (y, z) keel -> waterline, (n_x, n_z + 1) each, of the Lewis forms."""
    from mjship.strip.lewis import lewis_coefficients, lewis_map

    inner = b > 0
    n_x = b.size
    theta = np.linspace(0.0, np.pi / 2, n_z + 1)                 # keel -> port waterline
    hy = np.zeros((n_x, n_z + 1))
    hz = np.tile(T * (1 - np.cos(theta)), (n_x, 1))               # zero-beam ends: a stem line
    a1, a3, ms, _ = lewis_coefficients(2 * b[inner], T, sigma[inner])
    y_l, z_l = lewis_map(a1[:, None], a3[:, None], ms[:, None], theta[None, :])
    y_l[:, 0] = 0.0
    # the clamped Lewis form keeps B and T; pin the waterline and keel rows exactly
    z_l[:, -1] = 0.0
    z_l[:, 0] = -T
    hy[inner], hz[inner] = y_l, T + z_l
    # full Lewis forms (high sigma) dip slightly below the keel point off the centreline (the
    # "twin-keel" bulge of the mapping); flatten them onto the baseline z = 0, as a real ship's
    # flat bottom, so the keel stays at z = 0 (changes the section area by << 1 % there)
    return hy, np.maximum(hz, 0.0)


def _topside(hy, hz, T, D, n_above):
    """Half-contours continued by vertical sides from the waterline T up to the deck D."""
    n_x = hy.shape[0]
    top = np.linspace(T, D, n_above + 1)[1:]
    hy = np.concatenate([hy, np.repeat(hy[:, -1:], n_above, axis=1)], axis=1)
    hz = np.concatenate([hz, np.tile(top, (n_x, 1))], axis=1)
    return hy, hz
