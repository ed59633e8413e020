"""The ``mjship`` command line. Each subcommand lives in its own module under
:mod:`mjship.commands` with ``add_parser(subparsers)``; the parser it makes sets ``func`` to a
callable taking the parsed args and returning an exit code. Modules are discovered, so adding a
command touches no shared file."""
from __future__ import annotations

import argparse
import contextlib
import importlib
import logging
import pkgutil
import sys
import warnings

from mjship.errors import InputError, MeshError


class _StderrHandler(logging.Handler):
    """Writes each record as one line on the current ``sys.stderr`` (looked up per record, so a
    redirected or captured stderr gets it)."""

    def emit(self, record):
        try:
            msg = " ".join(self.format(record).split("\n"))
            sys.stderr.write(msg + "\n")
            sys.stderr.flush()
        except Exception:
            self.handleError(record)


class _Format(logging.Formatter):
    """``mjship COMMAND: warning: message`` (the level in lower case, like the error lines)."""

    def __init__(self, command):
        super().__init__()
        self.prefix = f"mjship {command}" if command else "mjship"

    def format(self, record):
        return f"{self.prefix}: {record.levelname.lower()}: {record.getMessage()}"


@contextlib.contextmanager
def command_logging(command=None):
    """While the block runs, the ``mjship`` loggers' warnings and errors and Python's warnings
    go to stderr one line each, ``mjship COMMAND: warning: ...`` (like the error lines); on exit
    the handler, the logger's level and ``warnings.showwarning`` are as before, so library use
    after :func:`main` in the same process is unchanged.

    Parameters
    ----------
    command : str, optional
        The subcommand, named in each line.
    """
    logger = logging.getLogger("mjship")
    handler = _StderrHandler(logging.WARNING)
    handler.setFormatter(_Format(command))
    level = logger.level
    logger.addHandler(handler)
    if level == logging.NOTSET or level > logging.WARNING:
        logger.setLevel(logging.WARNING)
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """``warnings.showwarning`` while a command runs: the warning as one logged line (no source
    line); the category is named unless it is a plain UserWarning."""
    text = " ".join(str(message).split("\n"))
    if category is not UserWarning:
        text = f"{category.__name__}: {text}"
    logging.getLogger("mjship").warning("%s", text)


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
        with command_logging(args.command):
            return int(args.func(args) or 0)
    except (InputError, MeshError) as exc:
        print(f"mjship {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
