"""The ``mjship`` command line. Each subcommand lives in its own module under
:mod:`mjship.commands` with ``add_parser(subparsers)``; the parser it makes sets ``func`` to a
callable taking the parsed args and returning an exit code. Modules are discovered, so adding a
command touches no shared file."""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from mjship.errors import InputError, MeshError


def build_parser():
    """The ``mjship`` argument parser with every discovered subcommand.

    Returns
    -------
    argparse.ArgumentParser
    """
    parser = argparse.ArgumentParser(prog="mjship", description="Ship motions in waves with MuJoCo.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    import mjship.commands as pkg
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        module = importlib.import_module(f"mjship.commands.{info.name}")
        if hasattr(module, "add_parser"):
            module.add_parser(sub)
    return parser


def main(argv=None):
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit code: 0 success, 1 a failed validation check, 2 bad input or usage.
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except (InputError, MeshError) as exc:
        print(f"mjship {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
