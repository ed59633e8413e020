"""The time step against the ship's own fastest modes, checked before a run.

The wave plugins refuse a ``dt`` too long for the sea's shortest encounter period
(``plugins/wave_excitation.py``), but a calm-water run has no wave to check: a roll decay at
dt = 3 s would otherwise integrate a growing, meaningless oscillation to a "capsize". This module
bounds ``dt`` by the modes of the rigid hull itself:

* **Restoring** (one mode per degree of freedom i with C_ii > 0):
  omega_i = sqrt(C_ii / (M_ii + A_ii)), with M the rigid-body mass matrix about G
  (blockdiag(m I, I_G)), A the plugins' constant added mass A_inf (the sum of their
  ``added_mass()``) and C the sum of the stiffness K the plugins declare in their
  ``linear_terms()`` (``linear_hydrostatics``, a mooring, ...). When a plugin integrates the
  hydrostatic pressure on the hull instead (``nonlinear_hydrostatics``, ``froude_krylov``), its
  small-motion stiffness is the hull's hydrostatic stiffness
  :func:`mjship.hydrostatics.stiffness_matrix` (a few ms; cached per ship), used in heave, roll
  and pitch where no plugin declares one.
* **Linear damping** D_ii (the plugins' ``linear_terms()`` D): the force is evaluated at the
  start of the step (explicit), so the velocity decays as (1 - dt D/(M+A))^n, stable only for
  dt < 2 (M+A)/D. This matters for heavily damped modes (no or weak restoring); nonlinear
  damping (quadratic roll damping, ...) is not bounded here.
* **Floodwater sloshing** (plugin ``flooding`` with pendulum sloshing): the pendulum of each
  compartment has omega^2 = (pi g / b) tanh(pi h / b) (mjship.flooding.sloshing), at most
  pi g / b in deep water; b is taken as the compartment's breadth (its bounding box in y),
  exact for box compartments and the breadth of a shallow fill in a narrowing compartment is
  smaller, with a faster pendulum, which this bound does not see.

Criterion. MuJoCo's semi-implicit (symplectic) Euler is stable for omega dt < 2 (a period of
pi steps), but at that limit the period and amplitude are grossly wrong: the numerical
frequency follows from 2 sin(omega_num dt / 2) = omega dt, a relative period error of about
(omega dt)^2 / 24, so 10 steps per period (omega dt = 0.63) keep it under 2 % and well away
from the stability limit. This is the criterion the wave plugins already use for the shortest
encounter period (``SAMPLES_PER_PERIOD = 10``); the run is refused when
dt > T_i / 10 for a natural period T_i = 2 pi / omega_i. For the damping the limit is the
stability limit with a factor 2 of margin: dt <= (M+A)_ii / D_ii (the decay time), where the
velocity's one-step factor is >= 0 (no step-to-step sign flip).
"""
from __future__ import annotations

import math
import weakref

import numpy as np

from mjship.errors import InputError

#: time steps required per natural period (see the module docstring)
STEPS_PER_PERIOD = 10
#: plugins whose force integrates the hydrostatic pressure over the hull (their small-motion
#: stiffness is the hull's hydrostatic stiffness)
HULL_HYDROSTATICS = ("nonlinear_hydrostatics", "froude_krylov")
DOF = ("surge", "sway", "heave", "roll", "pitch", "yaw")

_PER = f"{STEPS_PER_PERIOD} steps per period"
_stiffness_cache = {}


def hull_stiffness(ship):
    """The hydrostatic stiffness (6x6 about G) of ``ship``'s hull, cached per Ship object."""
    key = id(ship)
    hit = _stiffness_cache.get(key)
    if hit is not None and hit[0]() is ship:
        return hit[1]
    from mjship.hydrostatics import stiffness_matrix

    C = np.asarray(stiffness_matrix(ship), dtype=float)
    try:
        ref = weakref.ref(ship, lambda _r, k=key: _stiffness_cache.pop(k, None))
    except TypeError:          # not weak-referenceable: no cache
        return C
    _stiffness_cache[key] = (ref, C)
    return C


def modes(sim):
    """The ship's fast modes in a :class:`mjship.sim.simulation.Simulation` (after its plugins
    are set up): a list of ``(description, dt_limit, rule)``, strictest first."""
    ship = sim.ship
    M = np.zeros((6, 6))
    M[:3, :3] = ship.mass * np.eye(3)
    M[3:, 3:] = np.asarray(ship.inertia, float)
    Mt = np.diag(M + sim.A_inf)
    C = np.zeros(6)
    D = np.zeros(6)
    for terms in sim._linear.values():
        C += np.diag(terms[1])
        D += np.diag(terms[2])
    names = {type(p).name for p in sim.plugins}
    if names & set(HULL_HYDROSTATICS):
        Ch = np.diag(hull_stiffness(ship))
        for i in (2, 3, 4):
            if C[i] <= 0.0:
                C[i] = Ch[i]
    out = []
    for i in range(6):
        if Mt[i] <= 0.0:
            continue
        if C[i] > 0.0:
            T = 2.0 * math.pi * math.sqrt(Mt[i] / C[i])
            out.append((f"{DOF[i]} natural period {T:.3g} s", T / STEPS_PER_PERIOD, _PER))
        if D[i] > 0.0:
            tau = Mt[i] / D[i]
            out.append((f"{DOF[i]} linear damping decay time (M+A)/D = {tau:.3g} s", tau,
                        f"half the explicit step's stability limit {2 * tau:.3g} s"))
    for p in sim.plugins:
        out += _sloshing(p)
    out.sort(key=lambda m: m[1])
    return out


def _sloshing(p):
    """The floodwater pendulums' deep-water bound, for the flooding plugin (duck-typed)."""
    bodies, cs = getattr(p, "bodies", None), getattr(p, "cs", None)
    if type(p).name != "flooding" or not getattr(bodies, "sloshing", False) or cs is None:
        return []
    g = float(getattr(p.ship, "g", 9.81))
    out = []
    for name, lo, hi in zip(cs.names, cs.lo, cs.hi):
        b = float(hi[1] - lo[1])
        if b > 0.0:
            T = 2.0 * math.pi / math.sqrt(math.pi * g / b)
            out.append((f"floodwater sloshing period {T:.3g} s in compartment {name!r}",
                        T / STEPS_PER_PERIOD, _PER))
    return out


def check_dt(sim):
    """Raise :class:`InputError` (file, field ``dt``, value, the limit and the mode that sets
    it) when the simulation's time step is too long for one of :func:`modes`."""
    dt = float(sim.dt)
    for what, lim, rule in modes(sim):
        if dt > lim * (1.0 + 1e-9):
            raise InputError(f"time step too large for the ship's own dynamics: {what} needs "
                             f"dt <= {lim:.3g} s ({rule})",
                             file=sim.scenario.file, field="dt", value=dt)
        break                                   # sorted: the first is the strictest
