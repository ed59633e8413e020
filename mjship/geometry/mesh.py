"""Hull mesh import and checks.

A hull mesh must be a closed (watertight) triangle surface with consistently oriented, outward
normals (positive enclosed volume) and no degenerate triangles, given in metres in the hull frame
(x forward, y port, z up, keel at z = 0). :func:`check_mesh` says what is wrong otherwise.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from mjship.errors import InputError, MeshError

_FORMATS = {".stl", ".obj", ".ply", ".off", ".glb", ".gltf"}

# Plausible extent of a floating hull or model in metres (a 0.05 m model to a 1000 m ship).
MIN_EXTENT, MAX_EXTENT = 0.05, 1000.0


def load_mesh(path, scale=1.0):
    """Read a triangle mesh (STL, OBJ, PLY, OFF, GLB, glTF) with trimesh and scale it.

    Vertices closer than 1e-9 of the mesh size are merged (STL stores each triangle's corners
    separately). The mesh is not checked here: call :func:`check_mesh`.

    Parameters
    ----------
    path : str or Path
        Mesh file.
    scale : float, optional
        Factor applied to the coordinates to give metres, > 0.

    Returns
    -------
    trimesh.Trimesh

    Raises
    ------
    InputError
        For an unsupported format or a bad scale.
    MeshError
        If the file cannot be read or holds no triangles.
    """
    path = Path(path)
    if path.suffix.lower() not in _FORMATS:
        raise InputError(f"unsupported mesh format (use one of {sorted(_FORMATS)})",
                         field="file", value=str(path))
    scale = float(scale)
    if not np.isfinite(scale) or scale <= 0:
        raise InputError("mesh scale must be positive", field="scale", value=scale)
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds for unreadable files
        raise MeshError(f"{path}: cannot read mesh: {exc}") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise MeshError(f"{path}: no triangles found")
    mesh = trimesh.Trimesh(np.asarray(loaded.vertices, float) * scale,
                           np.asarray(loaded.faces), process=False)
    size = float(np.ptp(mesh.vertices, axis=0).max())
    if size > 0:
        digits = max(0, int(np.ceil(-np.log10(size * 1e-9))))
        mesh.merge_vertices(digits_vertex=digits)
    return mesh


def check_mesh(mesh, name="mesh"):
    """Check that a hull mesh is usable; raise :class:`MeshError` naming what is wrong.

    Checks: finite vertices; degenerate (zero-area) triangles; open edges (edges used by only
    one triangle) and non-manifold edges (used by more than two); inconsistent winding (an edge
    traversed twice in the same direction); inward normals (negative enclosed volume); units
    (an extent over 1000 m or under 0.05 m suggests millimetres or kilometres).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        Hull mesh in metres.
    name : str, optional
        Name used in the messages.

    Returns
    -------
    trimesh.Trimesh
        ``mesh`` itself.
    """
    v = np.asarray(mesh.vertices, float)
    f = np.asarray(mesh.faces)
    if len(f) == 0:
        raise MeshError(f"{name}: the mesh has no triangles")
    if not np.all(np.isfinite(v)):
        raise MeshError(f"{name}: {int((~np.isfinite(v)).any(axis=1).sum())} vertices are not finite")
    tri = v[f]
    area2 = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    size = float(np.ptp(v, axis=0).max())
    n_degen = int(np.sum(area2 <= (1e-12 * size) ** 2))
    if n_degen:
        raise MeshError(f"{name}: {n_degen} degenerate (zero-area) triangles; remove them "
                        "(e.g. trimesh's update_faces(nondegenerate_faces()))")
    # directed edges: in a closed, consistently wound surface each undirected edge appears exactly
    # twice, once in each direction
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    key = np.sort(e, axis=1)
    _, inv, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    n_open = int(np.sum(counts == 1))
    n_nonmanifold = int(np.sum(counts > 2))
    if n_open or n_nonmanifold:
        msg = f"{name}: the mesh is not closed (watertight): {n_open} open edges"
        if n_nonmanifold:
            msg += f" and {n_nonmanifold} edges shared by more than two triangles"
        raise MeshError(msg + "; a hull mesh must enclose its volume (close the deck and ends)")
    forward = (e[:, 0] < e[:, 1]).astype(int)
    same_dir = np.bincount(inv, weights=forward, minlength=len(counts))
    n_bad = int(np.sum(same_dir != 1))
    if n_bad:
        raise MeshError(f"{name}: inconsistent normals: {n_bad} edges are traversed twice in the "
                        "same direction (neighbouring triangles wound oppositely); fix the winding")
    c = tri.mean(axis=1)
    volume = float(np.einsum("ij,ij->", c, np.cross(tri[:, 1] - tri[:, 0],
                                                     tri[:, 2] - tri[:, 0]))) / 6.0
    if volume <= 0:
        raise MeshError(f"{name}: normals point inward (enclosed volume {volume:.6g} m^3 is "
                        "negative); invert the face winding")
    if size > MAX_EXTENT:
        raise MeshError(f"{name}: the mesh is {size:.6g} m long, over {MAX_EXTENT:.0f} m: looks "
                        f"like millimetres (that would be {size / 1000:.6g} m, scale = 0.001); "
                        "give the mesh in metres or set the scale")
    if size < MIN_EXTENT:
        raise MeshError(f"{name}: the mesh is only {size:.6g} m long, under {MIN_EXTENT} m "
                        "(looks like kilometres or a wrong scale); give the mesh in metres")
    return mesh
