"""Radiation memory for the time domain (Cummins 1962; Ogilvie 1964).

F_rad(t) = -A_inf nu_dot - B_inf nu - C_U eta - int_0^inf K(tau) nu(t - tau) dtau, with K(t)
from the frequency-domain damping (:mod:`mjship.radiation.retardation`) and its state-space
form by vector fitting (:mod:`mjship.radiation.statespace`). Matrices are [influenced i,
radiating j], 6 DOF about G. Theory: docs/theory/radiation.md.
"""
from mjship.radiation.retardation import (REFINE, RadiationModel, added_mass_from_K,
                                          check_frequencies, damping_from_K, extend_damping,
                                          fit_infinite_terms, memory_response, radiation_model,
                                          retardation, tail_exponent)
from mjship.radiation.statespace import StateSpace, fit_state_space

__all__ = ["REFINE", "RadiationModel", "StateSpace", "added_mass_from_K", "check_frequencies",
           "damping_from_K", "extend_damping", "fit_infinite_terms", "fit_state_space",
           "memory_response", "radiation_model", "retardation", "tail_exponent"]
