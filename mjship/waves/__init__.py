"""Sea states for mjship: Airy components, spectra, kinematics, encounter frequency, statistics.

Main entry points (see each module's docstring for the equations and their sources):

- :mod:`~mjship.waves.config` / :mod:`~mjship.waves.sea`: :func:`sea_from_config`
  (``[waves]`` scenario table -> :class:`Sea`) and :class:`Sea` (vectorised elevation / velocity / acceleration / dynamic pressure, ramp, frame speed,
  Wheeler stretching, ``to_dataset`` / ``from_dataset``); elevation convention
  eta = sum a cos(k (x cos b + y sin b) - omega t + phase), Capytaine's directions and time sign.
- :mod:`~mjship.waves.spectra` (Pierson-Moskowitz, Bretschneider/ITTC, JONSWAP, tables; period
  conversions: :func:`make_spectrum`, :func:`convert_period`), :mod:`~mjship.waves.spreading`
  (:class:`Spreading`), :mod:`~mjship.waves.components` (:func:`discretise`,
  :func:`synthesise_fft`).
- :mod:`~mjship.waves.dispersion`: :func:`wavenumber`, :func:`phase_velocity`,
  :func:`group_velocity` (finite and infinite depth).
- :mod:`~mjship.waves.encounter`: :func:`encounter_frequency`, :func:`encounter_roots`,
  :func:`encounter_spectrum` (following-sea overlap), :func:`encounter_variance`.
- :mod:`~mjship.waves.statistics` (moments, periods, Rayleigh amplitudes, extremes, slamming),
  :mod:`~mjship.waves.groups`, :mod:`~mjship.waves.longterm` (:class:`ScatterDiagram`,
  :func:`read_scatter`, :func:`long_term_exceedance`), :mod:`~mjship.waves.record`
  (CSV records <-> components), :mod:`~mjship.waves.plots`.

Forward speed: ``Sea.frame_speed`` U (or ``frame_speed`` in the ``[waves]`` table, or
``sea.with_frame_speed(U)``) makes every method take coordinates of the frame moving with U
along +x, x_earth = x + U t; velocities stay earth-fixed water velocities.
"""
from mjship.waves.config import sea_from_config
from mjship.waves.dispersion import group_velocity, phase_velocity, wavenumber
from mjship.waves.components import discretise, synthesise_fft
from mjship.waves.encounter import (encounter_frequency, encounter_roots, encounter_spectrum,
                                    encounter_variance)
from mjship.waves.longterm import ScatterDiagram, long_term_exceedance, read_scatter
from mjship.waves.sea import Sea
from mjship.waves.spectra import (Bretschneider, Jonswap, PiersonMoskowitz, TabulatedSpectrum,
                                  convert_period, make_spectrum)
from mjship.waves.spreading import Spreading

__all__ = ["Sea", "sea_from_config", "wavenumber", "phase_velocity", "group_velocity",
           "encounter_frequency", "encounter_roots", "encounter_spectrum", "encounter_variance",
           "discretise", "synthesise_fft", "ScatterDiagram", "read_scatter",
           "long_term_exceedance", "make_spectrum", "Jonswap",
           "Bretschneider", "PiersonMoskowitz", "TabulatedSpectrum", "convert_period",
           "Spreading"]
