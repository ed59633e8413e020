"""Frequency domain (mjship.frequency with the equivalent-linear hook) against the time domain
(MuJoCo run with the roll_damping plugin) for harmonic roll excitation near resonance
(mjship.cases.harmonic_roll)."""
import numpy as np

from mjship.cases.harmonic_roll import frequency_domain_roll, roll_model, time_domain_roll


def test_frequency_vs_time_domain_near_resonance():
    ship, C, wn = roll_model()
    omegas = np.array([0.95, 1.0]) * wn
    fd = frequency_domain_roll(ship, C, omegas)
    td = np.array([time_domain_roll(w, C) for w in omegas])
    # quadratic damping makes the steady response weakly non-harmonic; harmonic balance (the
    # equivalent linearisation) is accurate to ~1 % for these damping levels
    np.testing.assert_allclose(td, fd, rtol=0.03)
    assert np.degrees(fd[1]) > 5.0
