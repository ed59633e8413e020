"""mjship: ship motions in waves (strip theory, Cummins time domain in MuJoCo, roll damping,
flooding). See README.md, docs/plugins.md and mjship/conventions.py.

The public API (imported on first use, so ``import mjship`` stays light):

- :class:`Ship` (ship files), :class:`Scenario` (scenario files), :func:`simulate` and
  :class:`Simulation` (the MuJoCo run), :func:`simulate_batch`, :class:`BatchSimulation` and
  :func:`seed_members` (N members in one model);
- the plugin interface: :class:`Plugin`, :class:`Parameter`, :class:`Params`, :class:`ShipState`,
  :class:`ShipStates`, :class:`LinearTerms`, :class:`SetupContext`, :class:`SpecContext`;
- files: :func:`load_record`, :func:`save_record`, :func:`load_hydrodb`, :func:`save_hydrodb`;
- :class:`Sea` (waves), :class:`InputError` (every input error names file, field and value).
"""
import importlib
import os

# mjship's dense algebra is small (6x6 to a few hundred unknowns) and called very often; BLAS
# thread pools only add synchronisation cost there (20-40x slower solves were measured on the
# 2-core machines here). Respect a user's own setting.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
# numba's compiled kernels are cached in the user's cache folder, not beside the installed
# modules (where a later uninstall would leave __pycache__ folders that shadow a new install)
os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(
    os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"),
    "mjship", "numba"))

__version__ = "0.1.0"

# Imported from a source checkout (the current folder on the path shadows an installed copy):
# pyproject maps mjship.plugins and mjship.assets to the top-level plugins/ and assets/ folders,
# so let the subpackages be found there too.
_here = os.path.dirname(os.path.abspath(__file__))
_root = os.path.dirname(_here)
if (not os.path.isdir(os.path.join(_here, "plugins"))
        and os.path.isfile(os.path.join(_root, "plugins", "__init__.py"))):
    __path__.append(_root)

_API = {
    "Ship": "mjship.ship", "Scenario": "mjship.sim.scenario",
    "simulate": "mjship.sim.simulation", "Simulation": "mjship.sim.simulation",
    "simulate_batch": "mjship.sim.batch", "BatchSimulation": "mjship.sim.batch",
    "seed_members": "mjship.sim.batch",
    "Plugin": "mjship.sim.plugin", "Parameter": "mjship.sim.plugin",
    "ShipState": "mjship.sim.plugin",
    "ShipStates": "mjship.sim.plugin", "LinearTerms": "mjship.sim.plugin",
    "SetupContext": "mjship.sim.plugin", "SpecContext": "mjship.sim.plugin",
    "Params": "mjship.sim.params",
    "load_record": "mjship.io.records", "save_record": "mjship.io.records",
    "load_hydrodb": "mjship.hydrodb", "save_hydrodb": "mjship.hydrodb",
    "Sea": "mjship.waves", "InputError": "mjship.errors",
}

__all__ = sorted(_API)


def __getattr__(name):
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module 'mjship' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(list(globals()) + __all__)
