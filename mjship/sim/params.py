"""Reading a plugin's parameters: its ``[[plugins]]`` table of the scenario file, with errors
that name the scenario file and the field ``plugins.<name>.<key>``."""
from __future__ import annotations

from mjship.conventions import DOF_NAMES
from mjship.errors import InputError
from mjship.inputs import TableReader


class Params(TableReader):
    """A plugin's parameter table, read with typed accessors.

    ``number``, ``string``, ``vector``, ``array``, ``matrix6`` (from
    :class:`mjship.inputs.TableReader`) check type, shape and finiteness; keys outside
    ``allowed`` are refused at once.

    Parameters
    ----------
    plugin : str
        The plugin's name (used in field names).
    params : dict
        The table as parsed.
    scenario : mjship.sim.scenario.Scenario or None
        For the file name in errors and for paths relative to the scenario file.
    allowed : set of str
        The keys the plugin understands.
    """

    def __init__(self, plugin, params, scenario, allowed):
        super().__init__(params, getattr(scenario, "file", None), f"plugins.{plugin}", allowed)
        self.plugin = plugin
        self.params = self.table
        self.scenario = scenario

    def path(self, key):
        """A file path given under ``key``, relative to the scenario file's folder."""
        value = self.params.get(key)
        if not isinstance(value, str):
            raise InputError("must name a file", file=self.file, field=self.field(key),
                             value=value)
        scen = self.scenario
        return scen.resolve(value) if hasattr(scen, "resolve") else value

    def hydrodb(self, key="hydrodb"):
        """The HydroDB (:mod:`mjship.hydrodb`) named by ``key``, relative to the scenario file."""
        from mjship.hydrodb import load_hydrodb

        if not isinstance(self.params.get(key), str):
            raise InputError("must name a HydroDB netCDF file", file=self.file,
                             field=self.field(key), value=self.params.get(key))
        return load_hydrodb(self.path(key))

    def dofs(self, key="dofs"):
        """Indices (0-5) of a list of DOF names (default: all six)."""
        names = self.params.get(key, list(DOF_NAMES))
        if not isinstance(names, list) or any(n not in DOF_NAMES for n in names):
            raise InputError(f"must be a list of DOF names from {list(DOF_NAMES)}", file=self.file,
                             field=self.field(key), value=names)
        return [DOF_NAMES.index(n) for n in names]
