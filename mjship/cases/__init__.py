"""Reference cases that run whole scenarios, shared by ``mjship validate``, the tests and the
benchmarks (libraries never import them):

- :mod:`mjship.cases.timedomain`: linear Cummins runs against the frequency domain, the DYNING
  pontoon with body-nonlinear Froude-Krylov loads;
- :mod:`mjship.cases.harmonic_roll`: nonlinear roll damping, equivalent-linear frequency domain
  against the time domain;
- :mod:`mjship.cases.frigates`: Lin & Kuang's (2008) tumblehome and flared frigates in beam seas;
- :mod:`mjship.cases.flooding_pontoon`: Vredeveldt & Journee's (1993) Table 6.2 sudden-ingress
  runs.
"""
