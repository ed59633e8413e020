"""Generate the ONR-like frigate pair of Lin & Kuang (2008): the same underwater hull,
topsides tilted 10 deg inward (tumblehome) or outward (flared) above the calm waterline.

    python assets/meshes/make_frigates.py      # writes frigate_tumblehome.stl, frigate_flared.stl

Underwater form (not the ONR offsets, which the paper does not give): L = 154 m, B = 18.8 m,
T = 5.5 m (the ONR Tumblehome's main particulars), Lewis sections (mjship.strip.lewis) with the
sectional area A(x) = C_M B T (1 - |xi|^n), n = C_P/(1 - C_P), C_B = 0.535, C_M = 0.83, and waterline beam
B(x) = B (1 - |xi|^2.4) (xi = 2x/L), constant draft. Above the waterline each side runs straight
to the deck at z = D = 14.5 m, tilted 10 deg from the vertical (inward or outward); where a
tumblehome side would cross the centreline near the ends its deck half-breadth is limited to
10 % of the waterline half-breadth. Hull frame: x forward from midships, y port, z up from the
keel. The mesh is a closed ring-and-cap triangulation (watertight, outward normals).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from mjship.strip.lewis import lewis_coefficients, lewis_map

L, B, T, D = 154.0, 18.8, 5.5, 14.5
CB, CM = 0.535, 0.83
TILT_DEG = 10.0
N_STATIONS, N_LEWIS, N_SIDE, N_DECK = 40, 17, 5, 4  # even: no ring at x = 0
B_MIN = 0.3  # m, waterline beam of the end rings (the caps close them)


def section_ring(beam, sigma, tilt):
    """Closed contour (y, z) of one section: starboard deck edge, down the starboard topside, the
    Lewis underwater form from starboard to port, up the port topside, the deck back."""
    a1, a3, ms, _ = lewis_coefficients(beam, T, sigma)
    th = np.linspace(-np.pi / 2, np.pi / 2, N_LEWIS)
    y, z = lewis_map(a1, a3, ms, th)
    y[[0, -1]] = [-beam / 2, beam / 2]
    z = z + T
    z[[0, -1]] = T
    half_deck = max(beam / 2 + (D - T) * np.tan(np.radians(tilt)), 0.1 * beam / 2)
    s = np.linspace(0, 1, N_SIDE + 1)[1:]
    up_y = beam / 2 + s * (half_deck - beam / 2)
    up_z = T + s * (D - T)
    deck_y = np.linspace(half_deck, -half_deck, N_DECK + 2)[1:-1]
    ring_y = np.concatenate([-up_y[::-1][1:], [-half_deck], y, up_y, deck_y])
    ring_z = np.concatenate([up_z[::-1][1:], [D], z, up_z, np.full(deck_y.size, D)])
    # start the ring at the starboard deck edge; drop the duplicate (-half_deck, D)
    ring_y, ring_z = ring_y[1:], ring_z[1:]
    return ring_y, ring_z


def frigate(tilt):
    xi = np.linspace(-1, 1, N_STATIONS)
    cp = CB / CM
    area = CM * B * T * (1 - np.abs(xi) ** (cp / (1 - cp)))
    beam = np.maximum(B * (1 - np.abs(xi) ** 2.4), B_MIN)
    sigma = np.clip(area / (beam * T), 0.05, 0.999)
    rings = [section_ring(b, s, tilt) for b, s in zip(beam, sigma)]
    m = rings[0][0].size
    verts = np.concatenate([np.column_stack([np.full(m, x), y, z])
                            for x, (y, z) in zip(xi * L / 2, rings)])
    faces = []
    for i in range(N_STATIONS - 1):
        a = i * m + np.arange(m)
        b = a + m
        an, bn = np.roll(a, -1), np.roll(b, -1)
        faces.append(np.column_stack([a, b, bn]))
        faces.append(np.column_stack([a, bn, an]))
    centres = []
    for k, i in enumerate((0, N_STATIONS - 1)):
        c = verts[i * m:(i + 1) * m].mean(axis=0)
        centres.append(c)
        idx = len(verts) + k
        ring = i * m + np.arange(m)
        faces.append(np.column_stack([np.full(m, idx), ring, np.roll(ring, -1)]))
    verts = np.vstack([verts, centres])
    mesh = trimesh.Trimesh(verts, np.vstack(faces), process=True)
    mesh.fix_normals()
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def main(outdir=Path(__file__).parent):
    for name, tilt in (("frigate_tumblehome", -TILT_DEG), ("frigate_flared", TILT_DEG)):
        mesh = frigate(tilt)
        assert mesh.is_watertight and mesh.is_volume, name
        path = Path(outdir) / f"{name}.stl"
        mesh.export(path)
        print(f"{path}: {len(mesh.faces)} faces, volume {mesh.volume:.1f} m^3")


if __name__ == "__main__":
    main()
