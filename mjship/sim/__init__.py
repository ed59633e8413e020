"""The simulation core: the MuJoCo model builder (:mod:`.builder`), the step loop
(:mod:`.simulation`), scenario files (:mod:`.scenario`), the plugin interface (:mod:`.plugin`,
:mod:`.params`) and plugin lookup (:mod:`.registry`), the recorder (:mod:`.recorder`).
It knows no force formula: every load comes from a plugin."""
from mjship.sim.params import Params
from mjship.sim.plugin import (LinearTerms, Parameter, Plugin, SetupContext, ShipState,
                               ShipStates, SpecContext)
from mjship.sim.scenario import PluginEntry, Scenario
from mjship.sim.simulation import Simulation, simulate

__all__ = ["Simulation", "simulate", "Scenario", "PluginEntry", "Plugin", "Parameter", "Params", "ShipState",
           "ShipStates", "LinearTerms", "SetupContext", "SpecContext"]
