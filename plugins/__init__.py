"""The force plugins shipped with mjship, one concern a module, each exposing ``PLUGIN`` (its
class). Scenario files name them (``name = "radiation"``); ``mjship plugins`` and
``docs/plugins.md`` list their parameters. Write your own as a :class:`mjship.Plugin`."""
