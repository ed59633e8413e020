"""Finding force plugins by name.

Lookup order for a scenario's ``name = "X"``:
  1. ``"module:Class"``: the module is imported from the scenario file's folder when it is
     there (``module.py`` or a package folder beside the scenario), else from the import path;
  2. an entry point ``X`` in the group ``mjship.plugins`` (third-party packages register there);
  3. the module ``mjship.plugins.X`` shipped with mjship (the top-level ``plugins/`` folder),
     whose ``PLUGIN`` attribute is the class.
"""
from __future__ import annotations

import functools
import importlib
import importlib.metadata as md
import pkgutil
import sys
from pathlib import Path

from mjship.errors import InputError

GROUP = "mjship.plugins"


def _entry_points():
    """The ``mjship.plugins`` entry points by name (read once per lookup function: scanning
    every installed distribution costs about 10 ms a call)."""
    return _read_entry_points(md.entry_points)


@functools.lru_cache(maxsize=2)
def _read_entry_points(lookup):
    return {ep.name: ep for ep in lookup(group=GROUP)}


def available():
    """Names of the shipped and registered plugins (sorted)."""
    import mjship.plugins as pkg
    names = {i.name for i in pkgutil.iter_modules(pkg.__path__) if not i.name.startswith("_")}
    names |= set(_entry_points())
    return sorted(names)


def _import_beside(module, folder):
    """Import ``module`` with ``folder`` first on the import path when the module lives there."""
    if folder is not None:
        base = Path(folder).joinpath(*module.split("."))
        if base.with_suffix(".py").is_file() or (base / "__init__.py").is_file():
            sys.path.insert(0, str(Path(folder)))
            try:
                return importlib.import_module(module)
            finally:
                sys.path.remove(str(Path(folder)))
    return importlib.import_module(module)


def _checked(cls, name, file, field):
    """``cls`` when it is a plugin class (a subclass of :class:`mjship.sim.plugin.Plugin`)."""
    from mjship.sim.plugin import Plugin

    if not (isinstance(cls, type) and issubclass(cls, Plugin)):
        raise InputError("is not a plugin class (a subclass of mjship.Plugin)", file=file,
                         field=field, value=name)
    return cls


def find(name, file=None, field="plugins.name"):
    """The plugin class for a scenario's plugin name.

    Parameters
    ----------
    name : str
        ``"module:Class"``, an entry-point name or a shipped plugin's name.
    file : str, optional
        The scenario file (its folder is searched for ``module``; errors name it).
    field : str
        The field named in errors.
    """
    if not isinstance(name, str) or not name:
        raise InputError("plugin name must be a non-empty string", file=file, field=field,
                         value=name)
    if ":" in name:
        mod, _, attr = name.partition(":")
        folder = None
        if file and not str(file).startswith("<"):
            folder = Path(file).resolve().parent
        try:
            cls = getattr(_import_beside(mod, folder), attr)
        except (ImportError, AttributeError) as exc:
            raise InputError(f"cannot load plugin: {exc}", file=file, field=field,
                             value=name) from None
        return _checked(cls, name, file, field)
    if name in _entry_points():
        return _checked(_entry_points()[name].load(), name, file, field)
    try:
        module = importlib.import_module(f"mjship.plugins.{name}")
    except ModuleNotFoundError as exc:
        if exc.name != f"mjship.plugins.{name}":
            raise
        raise InputError(f"no such plugin (available: {', '.join(available())})", file=file,
                         field=field, value=name) from None
    if not hasattr(module, "PLUGIN"):
        raise InputError("module has no PLUGIN class", file=file, field=field, value=name)
    return module.PLUGIN
