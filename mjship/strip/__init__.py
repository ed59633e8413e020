"""Strip theory: 2-D section hydrodynamics integrated along the hull (modules imported one by one).

- :mod:`~mjship.strip.section`: ``solve_section`` (the stable entry point), ``SectionHydro``,
  contour builders (``circle_contour``, ``semicircle_contour``, ``rectangle_contour``,
  ``mirror_half``), ``section_properties``, ``trapped_wave_omegas``.
- :mod:`~mjship.strip.closefit`: Frank close-fit pulsating-source method (Frank 1967),
  ``Panels``, ``solve``, ``solve_many``.
- :mod:`~mjship.strip.multipole`: Ursell-Tasai multipole method for Lewis forms,
  ``solve_lewis``.
- :mod:`~mjship.strip.lewis`: Lewis (1929) conformal mapping, ``lewis_coefficients``,
  ``lewis_map``, ``lewis_contour``, ``sigma_limits``.
- :mod:`~mjship.strip.contours`: waterline clipping, area properties, Gauss points.
- :mod:`~mjship.strip.sectiondata`: ``SectionData``, 2-D coefficients per station at G's height.
- :mod:`~mjship.strip.coefficients`: ``StripRadiation``, forward-speed radiation coefficients
  (Salvesen, Tuck & Faltinsen 1970).
- :mod:`~mjship.strip.waveloads`: ``StripWaveLoads``, Froude-Krylov and Haskind-type
  diffraction loads.
- :mod:`~mjship.strip.strip3d`: ``StripModel`` (6-DOF strip theory -> HydroDB),
  ``wigley_model``, ``box_model``.

The package re-exports nothing: import the modules.
"""
