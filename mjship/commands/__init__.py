"""The ``mjship`` subcommands, one module each with ``add_parser(subparsers)`` and ``run(args)``
(discovered by :mod:`mjship.cli`): simulate, render, plot, hydrostatics, section, coefficients,
rao, waves, rolldamping, decay, residual_gz, validate, plugins."""
