"""Hull geometry: meshes, parametric hulls, exact clipping at the free surface, section contours.

- :mod:`~mjship.geometry.mesh`: ``load_mesh`` (STL, OBJ, PLY, ...) and ``check_mesh``.
- :mod:`~mjship.geometry.hulls`: parametric hulls ``box``, ``wigley``, ``lewis_hull``.
- :mod:`~mjship.geometry.clip`: clipping of a closed mesh by a plane or z = eta(x, y):
  ``WettedSurface`` (precomputed, per time step), ``pressure_wrench``, ``hydrostatic_wrench``,
  ``Immersed`` (volume, centroid, waterplane), ``wet_triangles``, ``clip_mesh``.
- :mod:`~mjship.geometry.sections`: submerged section contours ``sections`` and
  ``section_properties`` for strip theory.
- ``mjship.geometry._kernels``: numba-compiled kernels of ``WettedSurface`` (private).

The package re-exports nothing: import the modules (``from mjship.geometry import hulls``).
"""
